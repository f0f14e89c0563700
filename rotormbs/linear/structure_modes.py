r"""Modes of a supporting structure with its rotors as rigid lumps (seed 000, "STROM").

The structure model and the rigid rotor lump are described in :mod:`rotormbs.linear.structure`.
:func:`structure_modes` solves a lumped structure; tabulated modes are read by
:mod:`rotormbs.linear.structure_input`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la

from ..errors import ModelError
from .structure import (
    GROUND,
    RIGID_DOF_NAMES,
    RIGID_DOFS,
    Joint,
    LumpedStructure,
    Spring,
    rigid_body_rows,
)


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
