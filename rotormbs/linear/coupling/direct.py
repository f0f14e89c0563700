r"""The structure and its rotors assembled in physical coordinates, without modes.

The reference model of the synthesis (:mod:`rotormbs.linear.coupling.synthesis`): the
lumped structure's joints and springs and each rotor's full beam model, with the same
gyroscopic assumption and the same Rayleigh damping, so that the synthesis must agree with it
to round-off once all modes are kept (seed 000, the "STROM" method, eq. 14 and 30).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ...errors import AnalysisError
from ..assembly import LinearSystem
from ..dofs import DOF_INDEX
from ..elements import disk_matrices
from ..structure import GROUND, LumpedStructure
from .harmonic import RayleighDamping, _HarmonicSystem
from .rotor import SPIN_AXES, SPIN_SKEW, RotorModes, _spinning, centre_of_mass, rigid_body_matrix


def _direct_joint_rows(structure: LumpedStructure, systems, offsets, n_dofs: int,
                       name: str) -> np.ndarray:
    rows = np.zeros((2, n_dofs))
    if name == GROUND:
        return rows
    joint = structure.joint(name)
    if joint.fixed:
        return rows
    if joint.is_interface:
        system, offset = systems[joint.rotor], offsets[joint.rotor]
        for k, dof in enumerate(("x", "y")):
            rows[k, offset + system.dof_at(joint.rotor_position, dof, f"joint {name}")] = 1.0
        return rows
    k = [j.name for j in structure.free_joints].index(name)
    rows[:, 2 * k:2 * k + 2] = np.eye(2)
    return rows


@dataclass(frozen=True, eq=False)
class DirectSystem(_HarmonicSystem):
    """The same structure and rotors assembled in physical coordinates (no modes).

    DOF: x, y of every free structure joint, then each rotor's beam DOF; interface joints
    are the rotor's nodes. Used as the ground truth of the synthesis.
    """

    structure: LumpedStructure
    rotors: tuple[LinearSystem, ...]
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    rotor_offsets: tuple[int, ...]
    spin_axis: str

    def joint_rows(self, name: str) -> np.ndarray:
        """(2, n): a joint's (x, y) in the physical DOF."""
        return _direct_joint_rows(self.structure, self.rotors, self.rotor_offsets, self.n_dofs,
                                  name)

    def member_rows(self, member: str) -> np.ndarray:
        spring = self.structure.spring(member)
        stretch = self.joint_rows(spring.joints[0]) - self.joint_rows(spring.joints[1])
        return spring.stiffness @ stretch

    def point_force(self, rotor: int, position: float, force) -> np.ndarray:
        load = np.zeros(self.n_dofs, dtype=complex)
        system, offset = self.rotors[rotor], self.rotor_offsets[rotor]
        for k, dof in enumerate(("x", "y")):
            load[offset + system.dof_at(position, dof, "force")] += force[k]
        return load


def assemble_direct(
    structure: LumpedStructure,
    rotors: LinearSystem | RotorModes | Sequence[LinearSystem | RotorModes],
    spin_axis: str = "reference",
    damping: RayleighDamping | None = None,
    spinning_disks: Sequence[str] | None = None,
) -> DirectSystem:
    r"""Structure springs and masses plus full rotor FE models, in physical coordinates.

    The gyroscopic moment of every disk follows the same assumption as
    :func:`~rotormbs.linear.coupling.couple`:

    - ``"local"``: the disk's own matrix from :func:`~rotormbs.linear.elements.disk_matrices`;
    - ``"reference"``: :math:`\omega_s[(I_1 - I_2) S\dot\theta_f + I_2 S\dot\psi]` with
      :math:`\theta_f` the disk's rotation and :math:`\psi` the rotation of the rotor's mean
      axis, :math:`u^R = (A'MA)^{-1}A'M\eta` (the reference that free-free modes imply,
      eq. 14); this is eq. (30) with :math:`\beta = \theta_f - \psi`.

    ``spinning_disks`` selects the disks as in :func:`~rotormbs.linear.coupling.couple`.
    """
    if spin_axis not in SPIN_AXES:
        raise AnalysisError(f"spin_axis must be one of {', '.join(SPIN_AXES)}, got {spin_axis!r}")
    items = (rotors,) if isinstance(rotors, LinearSystem | RotorModes) else tuple(rotors)
    systems = tuple(r.system if isinstance(r, RotorModes) else r for r in items)
    if len(systems) != structure.n_rotors:
        raise AnalysisError(f"the structure carries {structure.n_rotors} rotor(s), "
                            f"got {len(systems)}")
    n_free = 2 * len(structure.free_joints)
    offsets = tuple(int(o) for o in n_free + np.cumsum([0] + [s.n_dofs for s in systems[:-1]]))
    n = n_free + sum(s.n_dofs for s in systems)
    mass = np.zeros((n, n))
    stiffness = np.zeros((n, n))
    gyroscopic = np.zeros((n, n))
    for k, joint in enumerate(structure.free_joints):
        mass[2 * k:2 * k + 2, 2 * k:2 * k + 2] = joint.mass * np.eye(2)
    for system, offset in zip(systems, offsets, strict=True):
        block = slice(offset, offset + system.n_dofs)
        mass[block, block] = system.mass.toarray()
        stiffness[block, block] = system.stiffness.toarray()
        a = rigid_body_matrix(system, centre_of_mass(system))
        m = system.mass.toarray()
        mean_axis = np.linalg.solve(a.T @ m @ a, a.T @ m)[[2, 3]]  # psi = P eta
        for number, disk in _spinning(system.model, spinning_disks):
            dofs = offset + np.array([system.dof_at(disk.position, d, f"disk {number}")
                                      for d in ("x", "y", "rx", "ry")])
            if spin_axis == "local":
                gyroscopic[np.ix_(dofs, dofs)] += disk_matrices(disk.mass, disk.Ip,
                                                                disk.Id).gyroscopic
            else:
                rotation = dofs[[DOF_INDEX["rx"], DOF_INDEX["ry"]]]
                gyroscopic[np.ix_(rotation, rotation)] += (disk.Ip - disk.Id) * SPIN_SKEW
                gyroscopic[rotation, block] += disk.Id * SPIN_SKEW @ mean_axis
    for spring in structure.springs:
        stretch = (_direct_joint_rows(structure, systems, offsets, n, spring.joints[0])
                   - _direct_joint_rows(structure, systems, offsets, n, spring.joints[1]))
        stiffness += stretch.T @ spring.stiffness @ stretch
    return DirectSystem(structure=structure, rotors=systems, mass=mass, stiffness=stiffness,
                        damping=(damping or RayleighDamping()).matrix(mass, stiffness),
                        gyroscopic=gyroscopic, rotor_offsets=offsets, spin_axis=spin_axis)
