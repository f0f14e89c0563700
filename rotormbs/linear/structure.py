r"""Supporting structure for the structure–rotor modal synthesis (seed 000, "STROM").

A structure is given either as a small lumped spring–mass model (the ``[structure]`` table
of a model file, :class:`LumpedStructure`) or as tabulated modes in a JSON file. Both become
:class:`StructureModes`: the modes of the structure *with each rotor attached as a rigid
mass lump* (seed 000, eq. 1, 11, 19, 29), plus the local support springs that tie the
interface joints to the rest of the structure (eq. 18).

Joints move in the rotor's lateral plane: two translations ``(x, y)`` (m), the axes of
:mod:`rotormbs.linear.dofs` (x lateral, y vertical, shaft axis z). A joint is

- *free* (it carries a lumped mass, kg),
- *fixed* (ground), or
- an *interface* joint: it sits on rotor ``rotor`` at axial position ``rotor_position`` (m)
  and moves with the rotor there (seed 000 eq. 20, :math:`u^I = \eta^{(I)}`); its mass, if
  any, belongs to the rotor, so it must have none.

A spring joins two joints (or a joint and ground) with stiffnesses ``kx``, ``ky`` (N/m); its
*member load* is ``(kx (x_a - x_b), ky (y_a - y_b))`` (N), ``a`` the first joint named.
Springs that touch an interface joint form the support stiffness blocks :math:`k^{II}` and
:math:`k^{AI}`; the joints they reach are the adjacent joints :math:`u^A`.

Rigid rotor lump
----------------
Rotor ``r`` is represented in the structure model by its rigid-body motion about a
reference point on its axis at :math:`z_O` (its centre of mass):
:math:`u^R = (x_O, y_O, r_x, r_y)` (m, m, rad, rad). A point at axial position :math:`z` of
the rigid rotor moves by

.. math::

    x = x_O + (z - z_O)\,r_y, \qquad y = y_O - (z - z_O)\,r_x

(the slopes of :mod:`rotormbs.linear.dofs`); :func:`rigid_body_rows` is this matrix
:math:`A` of seed 000 eq. (2).
"""

from __future__ import annotations

import json
import math
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.linalg as la

from ..errors import ModelError
from ..model.validators import _check_keys

#: Number of rigid-body DOF of a rotor in the lateral model: x_O, y_O, r_x, r_y.
RIGID_DOFS = 4
RIGID_DOF_NAMES = ("x", "y", "rx", "ry")
GROUND = "ground"


def rigid_body_rows(position: float, reference_position: float) -> np.ndarray:
    """Rows of the rigid-body transformation A (seed 000 eq. 2) at an axial position (m).

    Returns the 4x4 map from :math:`u^R = (x_O, y_O, r_x, r_y)` at the reference point
    ``reference_position`` (m) to the beam-node DOF ``(x, y, r_x, r_y)`` at ``position``.
    """
    arm = float(position) - float(reference_position)
    rows = np.eye(RIGID_DOFS)
    rows[0, 3] = arm  # x = x_O + (z - z_O) r_y
    rows[1, 2] = -arm  # y = y_O - (z - z_O) r_x
    return rows


# --------------------------------------------------------------------------- checks
def _number(name: str, value, unit: str = "") -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ModelError(f"{name} must be a number{f' (in {unit})' if unit else ''}, "
                         f"got {value!r}")
    if not math.isfinite(value):
        raise ModelError(f"{name} must be finite, got {value!r}")
    return float(value)


def _non_negative(name: str, value, unit: str) -> float:
    value = _number(name, value, unit)
    if value < 0.0:
        raise ModelError(f"{name} must not be negative, got {value:g} {unit}")
    return value


# --------------------------------------------------------------------------- items
@dataclass(frozen=True)
class Joint:
    """A structure joint in the lateral plane.

    Parameters
    ----------
    name
        Unique label (``"ground"`` is reserved).
    mass
        Lumped mass (kg), acting in x and y; zero for fixed and interface joints.
    fixed
        True for a grounded joint.
    rotor_position
        Axial position (m) on the rotor where an interface joint is attached; ``None`` for
        a structure joint.
    rotor
        Index of the rotor it is attached to (0 for the first), for interface joints.
    """

    name: str
    mass: float = 0.0
    fixed: bool = False
    rotor_position: float | None = None
    rotor: int = 0

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ModelError(f"name must be a non-empty string, got {self.name!r}")
        if self.name == GROUND:
            raise ModelError(f"name {GROUND!r} is reserved for the fixed frame")
        _non_negative("mass", self.mass, "kg")
        if not isinstance(self.fixed, bool):
            raise ModelError(f"fixed must be true or false, got {self.fixed!r}")
        if self.rotor_position is not None:
            _number("rotor_position", self.rotor_position, "m")
            if self.fixed:
                raise ModelError("a joint attached to the rotor (rotor_position) cannot be fixed")
            if self.mass > 0.0:
                raise ModelError(
                    f"mass {self.mass:g} kg on an interface joint: its mass belongs to the "
                    "rotor model, give it there (a disk) or on an adjacent joint"
                )
        if isinstance(self.rotor, bool) or not isinstance(self.rotor, int) or self.rotor < 0:
            raise ModelError(f"rotor must be a whole number >= 0, got {self.rotor!r}")
        if not self.fixed and self.rotor_position is None and self.mass <= 0.0:
            raise ModelError(
                "mass must be positive for a joint that is neither fixed nor attached to the "
                f"rotor, got {self.mass:g} kg"
            )

    @property
    def is_interface(self) -> bool:
        """True if the joint moves with a rotor (u^I)."""
        return self.rotor_position is not None


@dataclass(frozen=True)
class Spring:
    """A translational spring (structural member) between two joints.

    Parameters
    ----------
    name
        Unique label, used to pick the member whose load is reported.
    joints
        ``(a, b)`` joint names; ``b = "ground"`` ties ``a`` to the fixed frame.
    kx, ky
        Stiffness in x and y (N/m).
    """

    name: str
    joints: tuple[str, str]
    kx: float = 0.0
    ky: float = 0.0

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ModelError(f"name must be a non-empty string, got {self.name!r}")
        if (not isinstance(self.joints, tuple) or len(self.joints) != 2
                or not all(isinstance(j, str) for j in self.joints)):
            raise ModelError(f"joints must be two joint names, got {self.joints!r}")
        if self.joints[0] == self.joints[1]:
            raise ModelError(f"joints must differ, got {self.joints[0]!r} twice")
        _non_negative("kx", self.kx, "N/m")
        _non_negative("ky", self.ky, "N/m")
        if self.kx == 0.0 and self.ky == 0.0:
            raise ModelError("kx and ky are both zero: the spring does nothing")

    @property
    def stiffness(self) -> np.ndarray:
        """2x2 stiffness diag(kx, ky) (N/m)."""
        return np.diag([self.kx, self.ky])


@dataclass(frozen=True)
class LumpedStructure:
    """A lumped spring–mass structure that carries one or more rotors.

    Parameters
    ----------
    name
        Label for plots and reports.
    joints
        The joints (:class:`Joint`).
    springs
        The springs (:class:`Spring`).
    source
        Where it was read from (for messages).
    """

    name: str
    joints: tuple[Joint, ...]
    springs: tuple[Spring, ...]
    source: str = field(default="", compare=False)

    def __post_init__(self):
        names = [joint.name for joint in self.joints]
        for number, joint in enumerate(self.joints, start=1):
            if names.index(joint.name) != number - 1:
                raise ModelError(f"joint {number}: name {joint.name!r} is used twice")
        spring_names = [spring.name for spring in self.springs]
        for number, spring in enumerate(self.springs, start=1):
            if spring_names.index(spring.name) != number - 1:
                raise ModelError(f"spring {number}: name {spring.name!r} is used twice")
            for end in spring.joints:
                if end != GROUND and end not in names:
                    raise ModelError(
                        f"spring {number}: joints: unknown joint {end!r}; known: "
                        f"{', '.join(names + [GROUND])}"
                    )
        if not self.interface_joints:
            raise ModelError("no joint is attached to the rotor (give one a rotor_position)")
        rotors = sorted({joint.rotor for joint in self.interface_joints})
        if rotors != list(range(len(rotors))):
            raise ModelError(f"interface joints name rotors {rotors}; expected 0, 1, ... in turn")

    @property
    def interface_joints(self) -> tuple[Joint, ...]:
        """Joints attached to a rotor (u^I), in the order given."""
        return tuple(joint for joint in self.joints if joint.is_interface)

    @property
    def free_joints(self) -> tuple[Joint, ...]:
        """Joints with their own DOF (mass, not fixed, not on a rotor)."""
        return tuple(j for j in self.joints if not j.fixed and not j.is_interface)

    @property
    def n_rotors(self) -> int:
        """Number of rotors carried."""
        return 1 + max(joint.rotor for joint in self.interface_joints)

    def joint(self, name: str) -> Joint:
        """The joint called ``name``."""
        for joint in self.joints:
            if joint.name == name:
                return joint
        raise ModelError(f"unknown joint {name!r}; known: "
                         f"{', '.join(j.name for j in self.joints)}")

    def spring(self, name: str) -> Spring:
        """The spring called ``name``."""
        for spring in self.springs:
            if spring.name == name:
                return spring
        raise ModelError(f"unknown spring {name!r}; known: "
                         f"{', '.join(s.name for s in self.springs)}")


# --------------------------------------------------------------------------- modes
@dataclass(frozen=True, eq=False)
class StructureModes:
    r"""Modes of the structure with its rotors as rigid lumps (seed 000 eq. 1, 19, 29).

    Attributes
    ----------
    frequencies_rad_s
        Natural frequencies :math:`\omega_i` (rad/s), ascending.
    generalised_masses
        :math:`\bar m^{SS}_i` (kg for a mode normalised to 1 m; eq. 11).
    joint_names
        Joints whose mode shapes are tabulated (at least the adjacent joints and the ends
        of the reported members; fixed joints may be omitted).
    joint_shapes
        (n_joints, 2, n_modes): x and y of each tabulated joint per unit modal coordinate
        (m); :math:`\phi^A` and :math:`\phi^S` rows.
    rigid_body_shapes
        (n_rotors, 4, n_modes): :math:`\phi^R`, the rigid rotor's
        :math:`(x_O, y_O, r_x, r_y)` per unit modal coordinate (m, m, rad, rad).
    rotor_reference_positions
        (n_rotors,): axial position :math:`z_O` (m) of each rotor's reference point.
    interface
        The interface joints (name, rotor index, rotor position).
    springs
        The springs: at least those touching an interface joint (they give
        :math:`k^{II}`, :math:`k^{AI}`) and the members to be reported.
    name
        Label.
    """

    frequencies_rad_s: np.ndarray
    generalised_masses: np.ndarray
    joint_names: tuple[str, ...]
    joint_shapes: np.ndarray
    rigid_body_shapes: np.ndarray
    rotor_reference_positions: np.ndarray
    interface: tuple[Joint, ...]
    springs: tuple[Spring, ...]
    name: str = "structure"

    def __post_init__(self):
        n = len(self.frequencies_rad_s)
        if self.generalised_masses.shape != (n,) or np.any(self.generalised_masses <= 0):
            raise ModelError("structure modes: generalised masses must be n_modes positive "
                             "numbers")
        if self.joint_shapes.shape != (len(self.joint_names), 2, n):
            raise ModelError(
                f"structure modes: joint shapes have shape {self.joint_shapes.shape}, "
                f"expected ({len(self.joint_names)}, 2, {n})"
            )
        n_rotors = len(self.rotor_reference_positions)
        if self.rigid_body_shapes.shape != (n_rotors, RIGID_DOFS, n):
            raise ModelError(
                f"structure modes: rigid-body shapes have shape {self.rigid_body_shapes.shape},"
                f" expected ({n_rotors}, {RIGID_DOFS}, {n})"
            )
        interface_names = {joint.name for joint in self.interface}
        for spring in self.springs:
            for end in spring.joints:
                if (end != GROUND and end not in interface_names
                        and end not in self.joint_names):
                    raise ModelError(
                        f"structure modes: spring {spring.name!r} reaches joint {end!r}, whose "
                        "mode shape is not tabulated"
                    )

    @property
    def n_modes(self) -> int:
        return len(self.frequencies_rad_s)

    @property
    def n_rotors(self) -> int:
        return len(self.rotor_reference_positions)

    @property
    def frequencies_hz(self) -> np.ndarray:
        return self.frequencies_rad_s / (2.0 * np.pi)

    def truncated(self, n_modes: int) -> StructureModes:
        """The lowest ``n_modes`` modes only."""
        if not 0 < n_modes <= self.n_modes:
            raise ModelError(
                f"structure modes: asked for {n_modes}, have 1 to {self.n_modes}"
            )
        keep = slice(0, n_modes)
        return StructureModes(
            frequencies_rad_s=self.frequencies_rad_s[keep],
            generalised_masses=self.generalised_masses[keep],
            joint_names=self.joint_names,
            joint_shapes=self.joint_shapes[:, :, keep],
            rigid_body_shapes=self.rigid_body_shapes[:, :, keep],
            rotor_reference_positions=self.rotor_reference_positions,
            interface=self.interface,
            springs=self.springs,
            name=self.name,
        )

    def joint_shape(self, name: str) -> np.ndarray:
        """(2, n_modes) x, y of a structure joint per modal coordinate (m)."""
        if name not in self.joint_names:
            raise ModelError(f"structure modes: no tabulated shape for joint {name!r}")
        return self.joint_shapes[self.joint_names.index(name)]

    def spring(self, name: str) -> Spring:
        for spring in self.springs:
            if spring.name == name:
                return spring
        raise ModelError(f"structure: unknown member {name!r}; known: "
                         f"{', '.join(s.name for s in self.springs)}")

    def to_dict(self) -> dict:
        """The tabulated-modes file format (see ``docs/coupling.md``)."""
        return {
            "name": self.name,
            "frequencies_hz": self.frequencies_hz.tolist(),
            "generalised_masses_kg": self.generalised_masses.tolist(),
            "joints": {
                name: {"x": shape[0].tolist(), "y": shape[1].tolist()}
                for name, shape in zip(self.joint_names, self.joint_shapes, strict=True)
            },
            "rotors": [
                {
                    "reference_position_m": float(z),
                    **{dof: rows.tolist() for dof, rows in zip(RIGID_DOF_NAMES, shapes,
                                                                 strict=True)},
                }
                for z, shapes in zip(self.rotor_reference_positions, self.rigid_body_shapes,
                                     strict=True)
            ],
            "interface": [
                {"joint": j.name, "rotor": j.rotor, "rotor_position_m": j.rotor_position}
                for j in self.interface
            ],
            "springs": [
                {"name": s.name, "joints": list(s.joints), "kx": s.kx, "ky": s.ky}
                for s in self.springs
            ],
        }

    def save(self, path) -> None:
        """Write the tabulated-modes JSON file, atomically."""
        from ..export import write_json

        write_json(path, self.to_dict())


def structure_modes(
    structure: LumpedStructure,
    rotor_rigid_masses: Sequence[np.ndarray],
    rotor_reference_positions: Sequence[float],
) -> StructureModes:
    r"""Modes of a lumped structure with its rotors as rigid lumps (seed 000 eq. 1, 11, 29).

    Parameters
    ----------
    structure
        The lumped structure.
    rotor_rigid_masses
        Per rotor, the 4x4 rigid-body mass matrix :math:`A' m^R A` about its reference
        point (kg, kg m, kg m^2), e.g. :attr:`~rotormbs.linear.coupling.RotorModes.rigid_mass`.
    rotor_reference_positions
        Per rotor, the reference point's axial position :math:`z_O` (m).

    Returns
    -------
    StructureModes
        All modes, each scaled so that its largest joint or rotor translation is 1 m.
    """
    n_rotors = structure.n_rotors
    if len(rotor_rigid_masses) != n_rotors or len(rotor_reference_positions) != n_rotors:
        raise ModelError(
            f"structure {structure.name!r} carries {n_rotors} rotor(s), got rigid data for "
            f"{len(rotor_rigid_masses)}"
        )
    layout = _StructureLayout(structure, rotor_reference_positions)
    mass = np.zeros((layout.n_dofs, layout.n_dofs))
    for number, joint in enumerate(structure.free_joints):
        mass[2 * number:2 * number + 2, 2 * number:2 * number + 2] = joint.mass * np.eye(2)
    for rotor, rigid_mass in enumerate(rotor_rigid_masses):
        dofs = layout.rigid_dofs(rotor)
        mass[dofs, dofs[:, None]] = np.asarray(rigid_mass, dtype=float)
    stiffness = layout.spring_stiffness(structure.springs)
    try:
        values, vectors = la.eigh(stiffness, mass)
    except la.LinAlgError:
        raise ModelError(
            f"structure {structure.name!r}: the mass matrix is not positive definite"
        ) from None
    tolerance = 1e-8 * max(float(np.max(np.abs(values))), 1.0)
    if np.any(values < -tolerance):
        raise ModelError(f"structure {structure.name!r}: negative stiffness eigenvalue")
    if np.any(values < tolerance):
        raise ModelError(
            f"structure {structure.name!r}: {int(np.sum(values < tolerance))} rigid-body "
            "mode(s); tie the structure to ground with springs (the synthesis needs "
            "oscillating structure modes)"
        )
    rows = layout.joint_rows()
    joint_names = tuple(joint.name for joint in structure.joints if not joint.is_interface)
    joint_shapes = np.stack([rows[name] @ vectors for name in joint_names]) if joint_names \
        else np.zeros((0, 2, layout.n_dofs))
    rigid = np.stack([vectors[layout.rigid_dofs(r)] for r in range(n_rotors)])
    translations = np.concatenate(
        [joint_shapes.reshape(-1, layout.n_dofs), rigid[:, :2].reshape(-1, layout.n_dofs)]
    )
    scale = translations[np.argmax(np.abs(translations), axis=0), np.arange(layout.n_dofs)]
    vectors = vectors / scale
    joint_shapes = joint_shapes / scale
    rigid = rigid / scale
    generalised = np.einsum("ij,ik,kj->j", vectors, mass, vectors)
    return StructureModes(
        frequencies_rad_s=np.sqrt(values),
        generalised_masses=generalised,
        joint_names=joint_names,
        joint_shapes=joint_shapes,
        rigid_body_shapes=rigid,
        rotor_reference_positions=np.asarray(rotor_reference_positions, dtype=float),
        interface=structure.interface_joints,
        springs=structure.springs,
        name=structure.name,
    )


class _StructureLayout:
    """DOF of the structure-with-rigid-rotors model: 2 per free joint, then 4 per rotor."""

    def __init__(self, structure: LumpedStructure, reference_positions: Sequence[float]):
        self.structure = structure
        self.reference_positions = [float(z) for z in reference_positions]
        self.n_free = len(structure.free_joints)
        self.n_dofs = 2 * self.n_free + RIGID_DOFS * structure.n_rotors

    def rigid_dofs(self, rotor: int) -> np.ndarray:
        start = 2 * self.n_free + RIGID_DOFS * rotor
        return np.arange(start, start + RIGID_DOFS)

    def joint_rows(self) -> dict[str, np.ndarray]:
        """(2, n_dofs) map from the DOF to each joint's (x, y); ground included."""
        rows = {GROUND: np.zeros((2, self.n_dofs))}
        free = {joint.name: k for k, joint in enumerate(self.structure.free_joints)}
        for joint in self.structure.joints:
            row = np.zeros((2, self.n_dofs))
            if joint.name in free:
                k = free[joint.name]
                row[:, 2 * k:2 * k + 2] = np.eye(2)
            elif joint.is_interface:
                # seed 000 eq. (20) with q^R = 0: u^I = A^(I) u^R
                row[:, self.rigid_dofs(joint.rotor)] = rigid_body_rows(
                    joint.rotor_position, self.reference_positions[joint.rotor])[:2]
            rows[joint.name] = row
        return rows

    def spring_stiffness(self, springs: Sequence[Spring]) -> np.ndarray:
        rows = self.joint_rows()
        stiffness = np.zeros((self.n_dofs, self.n_dofs))
        for spring in springs:
            stretch = rows[spring.joints[0]] - rows[spring.joints[1]]
            stiffness += stretch.T @ spring.stiffness @ stretch
        return stiffness


# --------------------------------------------------------------------------- input
_STRUCTURE_KEYS = (
    "name", "joint", "spring", "modes_file", "member", "force_position", "structure_modes",
    "rotor_modes", "damping_ratio", "damping_band_hz", "spin_axis", "spinning_disks",
)
_JOINT_KEYS = ("name", "mass", "fixed", "rotor_position")
_SPRING_KEYS = ("name", "joints", "kx", "ky")


@dataclass(frozen=True)
class CouplingSettings:
    """Analysis choices read from the ``[structure]`` table (defaults in brackets).

    Parameters
    ----------
    member
        Spring whose load is reported.
    force_position
        Axial position (m) on the rotor of the unit lateral and vertical forces.
    structure_modes, rotor_modes
        Numbers of modes kept (``None``: all).
    damping_ratio
        Target damping ratio of the Rayleigh damping [0.02].
    damping_band_hz
        The two frequencies (Hz) where the Rayleigh damping has exactly ``damping_ratio``.
    spin_axis
        ``"reference"`` (seed 000: spin vector along the rotor's rigid-body reference axis)
        or ``"local"`` (spin about each disk's own deflected axis) ["reference"].
    spinning_disks
        Names of the rotor's disks whose gyroscopic moments count (seed 000: the fan);
        ``None``: all disks.
    """

    member: str
    force_position: float
    structure_modes: int | None = None
    rotor_modes: int | None = None
    damping_ratio: float = 0.02
    damping_band_hz: tuple[float, float] = (1.0, 20.0)
    spin_axis: str = "reference"
    spinning_disks: tuple[str, ...] | None = None


def _where(prefix: str, func, *args, **kwargs):
    try:
        return func(*args, **kwargs)
    except ModelError as err:
        raise ModelError(f"{prefix}: {err}") from None


def _array(table: Mapping, key: str) -> list:
    value = table.get(key, [])
    if not isinstance(value, list):
        raise ModelError(f"'{key}' must be an array of tables ([[structure.{key}]]), "
                         f"got {value!r}")
    return value


def _parse_joint(entry) -> Joint:
    _check_keys(entry, _JOINT_KEYS, required=("name",))
    return Joint(
        name=entry["name"],
        mass=entry.get("mass", 0.0),
        fixed=entry.get("fixed", False),
        rotor_position=entry.get("rotor_position"),
    )


def _parse_spring(entry) -> Spring:
    _check_keys(entry, _SPRING_KEYS, required=("name", "joints"))
    joints = entry["joints"]
    if isinstance(joints, list):
        joints = tuple(joints)
    return Spring(name=entry["name"], joints=joints, kx=entry.get("kx", 0.0),
                  ky=entry.get("ky", 0.0))


def _parse_settings(table: Mapping) -> CouplingSettings:
    for key in ("member", "force_position"):
        if key not in table:
            raise ModelError(f"missing field '{key}'")
    member = table["member"]
    if not isinstance(member, str):
        raise ModelError(f"member must be a spring name, got {member!r}")
    counts = {}
    for key in ("structure_modes", "rotor_modes"):
        value = table.get(key)
        if value is not None and (isinstance(value, bool) or not isinstance(value, int)
                                  or value < 0 or (key == "structure_modes" and value == 0)):
            raise ModelError(f"{key} must be a whole number >= "
                             f"{1 if key == 'structure_modes' else 0}, got {value!r}")
        counts[key] = value
    ratio = _non_negative("damping_ratio", table.get("damping_ratio", 0.02), "-")
    band = table.get("damping_band_hz", [1.0, 20.0])
    if (not isinstance(band, list) or len(band) != 2
            or not 0 < _number("damping_band_hz", band[0], "Hz")
            < _number("damping_band_hz", band[1], "Hz")):
        raise ModelError(f"damping_band_hz must be [LOW, HIGH] with 0 < LOW < HIGH (Hz), "
                         f"got {band!r}")
    spin_axis = table.get("spin_axis", "reference")
    if spin_axis not in ("reference", "local"):
        raise ModelError(f"spin_axis must be 'reference' or 'local', got {spin_axis!r}")
    spinning = table.get("spinning_disks")
    if spinning is not None and (not isinstance(spinning, list)
                                 or not all(isinstance(n, str) for n in spinning)):
        raise ModelError(f"spinning_disks must be a list of disk names, got {spinning!r}")
    return CouplingSettings(
        spinning_disks=None if spinning is None else tuple(spinning),
        member=member,
        force_position=_number("force_position", table["force_position"], "m"),
        structure_modes=counts["structure_modes"],
        rotor_modes=counts["rotor_modes"],
        damping_ratio=ratio,
        damping_band_hz=(float(band[0]), float(band[1])),
        spin_axis=spin_axis,
    )


def structure_from_dict(document: Mapping, source: str = "<model>"):
    """Read the ``[structure]`` table of a parsed model file.

    Returns
    -------
    (LumpedStructure | StructureModes, CouplingSettings)
        A lumped model, or tabulated modes when the table names a ``modes_file`` (read
        relative to the model file's folder).
    """
    prefix = f"{source}: structure"
    table = document.get("structure")
    if table is None:
        raise ModelError(f"{source}: no [structure] table; the coupling needs one")
    _where(prefix, _check_keys, table, _STRUCTURE_KEYS)
    settings = _where(prefix, _parse_settings, table)
    if "modes_file" in table:
        for key in ("joint", "spring"):
            if key in table:
                raise ModelError(f"{prefix}: give either modes_file or [[structure.{key}]] "
                                 "items, not both")
        path = Path(source).parent / str(table["modes_file"])
        return load_structure_modes(path), settings
    joints = tuple(
        _where(f"{prefix}: joint {n}", _parse_joint, entry)
        for n, entry in enumerate(_where(prefix, _array, table, "joint"), start=1)
    )
    springs = tuple(
        _where(f"{prefix}: spring {n}", _parse_spring, entry)
        for n, entry in enumerate(_where(prefix, _array, table, "spring"), start=1)
    )
    structure = _where(prefix, LumpedStructure, name=str(table.get("name", "structure")),
                       joints=joints, springs=springs, source=source)
    _where(prefix, structure.spring, settings.member)
    return structure, settings


def load_structure(path):
    """Read the ``[structure]`` table of a model file (TOML).

    Returns ``(structure, settings)`` as :func:`structure_from_dict`.
    """
    path = Path(path)
    try:
        document = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise ModelError(f"{path}: cannot read model file ({err.strerror})") from None
    except tomllib.TOMLDecodeError as err:
        raise ModelError(f"{path}: not valid TOML: {err}") from None
    return structure_from_dict(document, source=str(path))


def _vector(name: str, value, length: int | None = None) -> np.ndarray:
    if not isinstance(value, list) or not all(
        isinstance(v, int | float) and not isinstance(v, bool) for v in value
    ):
        raise ModelError(f"{name} must be a list of numbers, got {value!r}")
    array = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(array)):
        raise ModelError(f"{name} must be finite")
    if length is not None and len(array) != length:
        raise ModelError(f"{name} has {len(array)} values, expected {length} (one per mode)")
    return array


def structure_modes_from_dict(data: Mapping, source: str = "<modes>") -> StructureModes:
    """Tabulated structure modes from a parsed JSON document (format in docs/coupling.md)."""
    _where(source, _check_keys, data,
           ("name", "frequencies_hz", "generalised_masses_kg", "joints", "rotors",
            "interface", "springs"),
           required=("frequencies_hz", "generalised_masses_kg", "rotors", "interface",
                     "springs"))
    frequencies = _where(source, _vector, "frequencies_hz", data["frequencies_hz"])
    n = len(frequencies)
    if n == 0 or np.any(frequencies <= 0) or np.any(np.diff(frequencies) < 0):
        raise ModelError(f"{source}: frequencies_hz must be positive and ascending")
    masses = _where(source, _vector, "generalised_masses_kg", data["generalised_masses_kg"], n)
    names, shapes = [], []
    joints = data.get("joints", {})
    if not isinstance(joints, Mapping):
        raise ModelError(f"{source}: joints must be a table of joint name -> {{x, y}}")
    for name, entry in joints.items():
        where = f"{source}: joint {name!r}"
        _where(where, _check_keys, entry, ("x", "y"), required=("x", "y"))
        names.append(name)
        shapes.append([_where(where, _vector, d, entry[d], n) for d in ("x", "y")])
    rotors = data["rotors"]
    if not isinstance(rotors, list) or not rotors:
        raise ModelError(f"{source}: rotors must be a non-empty list")
    references, rigid = [], []
    for number, entry in enumerate(rotors, start=1):
        where = f"{source}: rotor {number}"
        _where(where, _check_keys, entry, ("reference_position_m",) + RIGID_DOF_NAMES,
               required=("reference_position_m",) + RIGID_DOF_NAMES)
        references.append(_where(where, _number, "reference_position_m",
                                 entry["reference_position_m"], "m"))
        rigid.append([_where(where, _vector, d, entry[d], n) for d in RIGID_DOF_NAMES])
    interface = []
    for number, entry in enumerate(_where(source, _array, data, "interface"), start=1):
        where = f"{source}: interface {number}"
        _where(where, _check_keys, entry, ("joint", "rotor", "rotor_position_m"),
               required=("joint", "rotor_position_m"))
        interface.append(_where(where, Joint, name=entry["joint"],
                                rotor_position=entry["rotor_position_m"],
                                rotor=entry.get("rotor", 0)))
    springs = tuple(
        _where(f"{source}: spring {number}", _parse_spring, entry)
        for number, entry in enumerate(_where(source, _array, data, "springs"), start=1)
    )
    return _where(
        source, StructureModes,
        frequencies_rad_s=2.0 * np.pi * frequencies,
        generalised_masses=masses,
        joint_names=tuple(names),
        joint_shapes=np.asarray(shapes, dtype=float).reshape(len(names), 2, n),
        rigid_body_shapes=np.asarray(rigid, dtype=float),
        rotor_reference_positions=np.asarray(references),
        interface=tuple(interface),
        springs=springs,
        name=str(data.get("name", Path(source).stem)),
    )


def load_structure_modes(path) -> StructureModes:
    """Read a tabulated-modes JSON file (format in ``docs/coupling.md``)."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise ModelError(f"{path}: cannot read structure modes file ({err.strerror})") from None
    except json.JSONDecodeError as err:
        raise ModelError(f"{path}: not valid JSON: {err}") from None
    return structure_modes_from_dict(data, source=str(path))
