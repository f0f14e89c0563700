"""The four studies of seed 000 (the "STROM" method, Figs. 3-6) and the convergence of the
synthesis against the direct model as modes are added."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la

from ...errors import guard_numerics
from ..structure import LumpedStructure
from ..structure_modes import StructureModes
from .direct import assemble_direct
from .harmonic import MemberLoad, RayleighDamping, _HarmonicSystem
from .rotor import RotorModes
from .synthesis import couple


@dataclass(frozen=True, eq=False)
class CouplingStudy:
    """The seed's four studies (Figs. 3-6) for one structure, rotor and member.

    Attributes
    ----------
    speed_rad_s
        Shaft speed (rad/s).
    frequency_hz
        Excitation frequencies (Hz).
    member
        Reported spring.
    force_position
        Axial position (m) of the unit lateral and vertical forces on the rotor.
    cases
        Name -> :class:`~rotormbs.linear.coupling.MemberLoad`: ``"rigid engine"`` (no rotor
        modes), ``"flexible engine"`` (with gyroscopic coupling), ``"flexible engine, no
        gyroscopic"`` and ``"flexible engine, half speed"``.
    structure_frequencies_hz, rotor_frequencies_hz
        Natural frequencies of the modes used (Hz).
    coupled_frequencies_hz
        Undamped natural frequencies of the coupled system at rest (Hz).
    convergence
        Rows ``{"structure_modes", "rotor_modes", "relative_error"}`` against the direct
        physical model (empty when not computed).
    spin_axis
        Gyroscopic assumption.
    """

    speed_rad_s: float
    frequency_hz: np.ndarray
    member: str
    force_position: float
    cases: dict
    structure_frequencies_hz: np.ndarray
    rotor_frequencies_hz: np.ndarray
    coupled_frequencies_hz: np.ndarray
    convergence: tuple = ()
    spin_axis: str = "reference"

    def to_dict(self) -> dict:
        return {
            "speed_rad_s": self.speed_rad_s,
            "frequency_hz": self.frequency_hz.tolist(),
            "member": self.member,
            "force_position_m": self.force_position,
            "spin_axis": self.spin_axis,
            "structure_frequencies_hz": self.structure_frequencies_hz.tolist(),
            "rotor_frequencies_hz": self.rotor_frequencies_hz.tolist(),
            "coupled_frequencies_hz": self.coupled_frequencies_hz.tolist(),
            "cases": {name: case.to_dict() for name, case in self.cases.items()},
            "convergence": list(self.convergence),
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def save(self, path) -> None:
        from ...export import write_json

        write_json(path, self.to_dict())


def coupled_natural_frequencies(system: _HarmonicSystem) -> np.ndarray:
    """Undamped natural frequencies (Hz) at rest of a coupled or direct system."""
    values = la.eigh(system.stiffness, system.mass, eigvals_only=True)
    return np.sqrt(np.clip(values, 0.0, None)) / (2 * np.pi)


def relative_error(approximate: MemberLoad, reference: MemberLoad) -> float:
    """Largest member-load error over the grid relative to the largest reference load."""
    return float(np.max(np.abs(approximate.load - reference.load))
                 / np.max(np.abs(reference.load)))


@guard_numerics("structure-rotor convergence study")
def convergence_study(structure: LumpedStructure, rotor: RotorModes, speed_rad_s: float,
                      frequencies_hz, member: str, force_position: float,
                      spin_axis: str = "reference", damping: RayleighDamping | None = None,
                      mode_counts: Sequence[tuple[int, int]] | None = None,
                      spinning_disks: Sequence[str] | None = None) -> tuple:
    """Synthesis error against the direct model as modes are added (one rotor).

    Returns rows ``{"structure_modes", "rotor_modes", "relative_error"}``
    (:func:`relative_error` of the member load).
    """
    all_structure = structure_modes_for(structure, (rotor,))
    direct = assemble_direct(structure, rotor, spin_axis, damping, spinning_disks)
    reference = direct.member_load(member, speed_rad_s, frequencies_hz, force_position)
    if mode_counts is None:
        mode_counts = default_mode_counts(all_structure.n_modes, rotor.n_modes)
    rows = []
    for n_s, n_r in mode_counts:
        coupled = couple(all_structure.truncated(n_s), rotor.truncated(n_r), spin_axis,
                         damping, spinning_disks)
        load = coupled.member_load(member, speed_rad_s, frequencies_hz, force_position)
        rows.append({"structure_modes": int(n_s), "rotor_modes": int(n_r),
                     "relative_error": relative_error(load, reference)})
    return tuple(rows)


def default_mode_counts(n_structure: int, n_rotor: int) -> list[tuple[int, int]]:
    """(structure, rotor) mode counts of a convergence study, ending with all modes."""
    return sorted({(min(k, n_structure), min(k, n_rotor)) for k in (2, 4, 6)}
                  | {(n_structure, min(k, n_rotor)) for k in (6, 10, 20, 40, 60, 80)}
                  | {(n_structure, n_rotor)})


def structure_modes_for(structure: LumpedStructure, rotors: Sequence[RotorModes]):
    """Modes of a lumped structure carrying these rotors as rigid lumps."""
    from ..structure_modes import structure_modes

    return structure_modes(structure, [r.rigid_mass for r in rotors],
                           [r.reference_position for r in rotors])


@guard_numerics("structure-rotor coupling study")
def coupling_study(
    structure: StructureModes,
    rotor: RotorModes,
    speed_rad_s: float,
    frequencies_hz,
    member: str,
    force_position: float,
    spin_axis: str = "reference",
    damping: RayleighDamping | None = None,
    convergence: tuple = (),
    spinning_disks: Sequence[str] | None = None,
) -> CouplingStudy:
    """The four studies of seed 000 Figs. 3-6 for unit lateral and vertical forces.

    Parameters as in :func:`~rotormbs.linear.coupling.couple` and
    :meth:`~rotormbs.linear.coupling.CoupledSystem.member_load`; ``convergence`` rows (from
    :func:`convergence_study`) are stored with the result.
    """
    freqs = np.asarray(frequencies_hz, dtype=float)
    flexible = couple(structure, rotor, spin_axis, damping, spinning_disks)
    rigid = couple(structure, rotor.truncated(0), spin_axis, damping, spinning_disks)
    cases = {
        "rigid engine": rigid.member_load(member, speed_rad_s, freqs, force_position),
        "flexible engine": flexible.member_load(member, speed_rad_s, freqs, force_position),
        "flexible engine, no gyroscopic": flexible.member_load(
            member, speed_rad_s, freqs, force_position, gyroscopic=False),
        "flexible engine, half speed": flexible.member_load(
            member, 0.5 * speed_rad_s, freqs, force_position),
    }
    return CouplingStudy(
        speed_rad_s=float(speed_rad_s),
        frequency_hz=freqs,
        member=member,
        force_position=float(force_position),
        cases=cases,
        structure_frequencies_hz=structure.frequencies_hz,
        rotor_frequencies_hz=rotor.frequencies_hz,
        coupled_frequencies_hz=coupled_natural_frequencies(flexible),
        convergence=tuple(convergence),
        spin_axis=spin_axis,
    )
