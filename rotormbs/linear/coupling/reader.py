"""A model file with a ``[structure]`` table read for the coupled analysis: the rotor's
free-free modes, the structure's modes with the rotor as a rigid lump, and the settings."""

from __future__ import annotations

from dataclasses import dataclass

from ...errors import AnalysisError, ModelError
from ..structure import LumpedStructure
from ..structure_modes import StructureModes
from .harmonic import RayleighDamping
from .rotor import RotorModes, rigid_body_matrix, rotor_free_modes
from .study import structure_modes_for


@dataclass(frozen=True, eq=False)
class CouplingInput:
    """Everything a model file with a ``[structure]`` table gives the coupled analysis.

    Attributes
    ----------
    rotor
        Free-free modes of the rotor (all of them; truncate as ``settings`` says).
    structure
        Structure modes with the rotor as a rigid lump (all of them).
    lumped
        The lumped structure, or ``None`` when the modes were tabulated.
    settings
        Member, force station, mode counts, damping, spin axis.
    """

    rotor: RotorModes
    structure: StructureModes
    lumped: LumpedStructure | None
    settings: object

    @property
    def damping(self) -> RayleighDamping:
        low, high = self.settings.damping_band_hz
        return RayleighDamping.from_ratio(self.settings.damping_ratio, low, high)

    def modes_used(self) -> tuple[StructureModes, RotorModes]:
        """Structure and rotor modes truncated to the settings' counts."""
        n_s = self.settings.structure_modes or self.structure.n_modes
        n_r = self.rotor.n_modes if self.settings.rotor_modes is None else \
            self.settings.rotor_modes
        if n_s > self.structure.n_modes or n_r > self.rotor.n_modes:
            raise AnalysisError(
                f"asked for {n_s} structure and {n_r} rotor modes; the models have "
                f"{self.structure.n_modes} and {self.rotor.n_modes}"
            )
        return self.structure.truncated(n_s), self.rotor.truncated(n_r)


def load_coupling_input(path) -> CouplingInput:
    """Read a model file: the rotor (free-free) and its ``[structure]`` table."""
    from ...model import load_model
    from ..structure_input import load_structure

    model = load_model(path)
    structure, settings = load_structure(path)
    if isinstance(structure, LumpedStructure):
        interface = structure.interface_joints
        if structure.n_rotors != 1:
            raise ModelError(f"{path}: structure: a model file carries one rotor; interface "
                             "joints name more")
    else:
        interface = structure.interface
    stations = [joint.rotor_position for joint in interface] + [settings.force_position]
    for number, z in enumerate(stations, start=1):
        try:
            model._check_on_shaft("force" if number == len(stations) else
                                  f"interface joint {interface[number - 1].name!r}", z)
        except ModelError as err:
            raise ModelError(f"{path}: structure: {err}") from None
    rotor = rotor_free_modes(model, stations=stations)
    if isinstance(structure, LumpedStructure):
        return CouplingInput(rotor, structure_modes_for(structure, (rotor,)), structure,
                             settings)
    if structure.n_rotors != 1:
        raise ModelError(f"{path}: structure modes describe {structure.n_rotors} rotors")
    # Tabulated modes fix the rigid-body reference point; the rotor's A must use it.
    reference = float(structure.rotor_reference_positions[0])
    rotor = RotorModes(
        system=rotor.system,
        frequencies_rad_s=rotor.frequencies_rad_s,
        generalised_masses=rotor.generalised_masses,
        mode_shapes=rotor.mode_shapes,
        reference_position=reference,
        rigid_body_matrix=rigid_body_matrix(rotor.system, reference),
    )
    return CouplingInput(rotor, structure, None, settings)
