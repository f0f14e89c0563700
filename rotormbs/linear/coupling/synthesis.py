r"""Coupled structure–rotor modal synthesis (seed 000, the "STROM" method).

The structure's modes are computed with every rotor attached as a *rigid* lump
(:mod:`rotormbs.linear.structure`); each rotor contributes its *free-free flexible* modes.
The coupled coordinates are :math:`q = (q^S, q^{R_1}, q^{R_2}, \dots)` (eq. 3; more than one
rotor by extending q, as the seed's closing remark says). A point of rotor r moves by

.. math::

    \eta = A\,u^R + \Phi\,q^R = [A\phi^R \mid \Phi]\,q \qquad\text{(eq. 2, 4, 5)}

with :math:`u^R = \phi^R q^S` (eq. 1) the rigid rotor's motion in the structure modes. The
equations of motion, in this package's sign convention (:mod:`rotormbs.linear.dofs`), are

.. math::

    \bar M\ddot q + (\bar C + \omega_s \bar G)\dot q + \bar K q = Q(t) \qquad\text{(eq. 47)}

- :math:`\bar M` (eq. 10–13): :math:`\bar m^{SS}` and :math:`\bar m^{RR}` are the two sets of
  generalised masses; the coupling :math:`\bar m^{SR} = \phi^{R\prime} A' m^R \Phi` vanishes
  for free-free modes (eq. 14–15) and is computed, not assumed.
- :math:`\bar K` (eq. 24–29): :math:`\bar k^{SS} = \mathrm{diag}(\omega_i^2 \bar m_i)`,
  :math:`\bar k^{RR} = \Phi^{I\prime} k^{II}\Phi^I + \mathrm{diag}(\Omega_r^2 \bar m_r)`,
  :math:`\bar k^{SR} = \phi^{A\prime} k^{AI}\Phi^I + (A^I\phi^R)' k^{II}\Phi^I`.
- :math:`\bar G` (eq. 30–42) from the spinning disks, the spin vector following the rotor's
  rigid-body reference axis (``spin_axis="reference"``, the seed's assumption) or each disk's
  own axis (``"local"``, the usual rotor-dynamics model).
- :math:`\bar C = \alpha\bar M + \beta\bar K`: Rayleigh damping, the exact image of
  :math:`C = \alpha M + \beta K` in physical coordinates, so that the synthesis and the
  direct model (:func:`~rotormbs.linear.coupling.direct.assemble_direct`) have the same
  damping whatever the truncation.
- :math:`Q` (eq. 44–46): :math:`Q = [A^{(a)}\phi^R \mid \Phi^{(a)}]' f`.

Findings on the printed equations (derivations in ``docs/coupling.md``):

1. Gyroscopic sign. For a spin :math:`+\omega_s` about :math:`+x_1` in a right-handed frame
   the moment the spinning fan exerts is :math:`f^G = \omega_s I_1 (-\dot\psi_3,
   +\dot\psi_2)`; eq. (30) prints the opposite sign. With eq. (47) the printed sign is a spin
   about :math:`-x_1`. Here the sign of :mod:`rotormbs.linear.dofs` is used (checked against
   the rotor FE disk matrix); the seed's literal sign is the same model at speed
   :math:`-\omega_s`.
2. Eq. (36) must read :math:`Q^G = [T^3\phi^R \mid B^{(f)}]' f^G` (the transpose of the
   matrix of eq. 35); then eq. (40) must carry :math:`J^R`, not :math:`J^S`:
   :math:`\bar G^{SR} = (T^3\phi^R)' J^R B^{(f)}`, and eq. (41), (42) have no :math:`T^3`
   after :math:`B^{(f)\prime}` (it would not conform): :math:`\bar G^{RS} = B^{(f)\prime} J^S
   T^3\phi^R`, :math:`\bar G^{RR} = B^{(f)\prime} J^R B^{(f)}`. With :math:`J^S` in eq. (40)
   the matrix would be skew and eq. (43) false.
3. With the reference spin axis :math:`\bar G` is not skew-symmetric:
   :math:`\bar G^{SR} + \bar G^{RS\prime} = (T^3\phi^R)'(J^R - J^S) B^{(f)} \ne 0`
   (eq. 43 in the form that matters); the instantaneous power of the gyroscopic forces,
   :math:`\dot q'\bar G\dot q = -I_2\,\dot\psi' S\dot\beta`, is not zero. In the example the
   undamped eigenvalues nevertheless stay on the imaginary axis (tested). With
   ``spin_axis="local"`` (:math:`J^R = J^S`) it is skew.
4. The rigid-body reference that free-free modes imply (eq. 14) is the rotor's mean axis:
   :math:`u^R = (A' m^R A)^{-1} A' m^R \eta`. The direct model uses exactly that to give the
   seed's spin-vector assumption a meaning in physical coordinates.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ...errors import AnalysisError
from ..structure import GROUND, RIGID_DOFS, rigid_body_rows
from ..structure_modes import StructureModes
from .harmonic import RayleighDamping, _HarmonicSystem
from .rotor import SPIN_AXES, SPIN_SKEW, RotorModes, _spinning


@dataclass(frozen=True, eq=False)
class CoupledSystem(_HarmonicSystem):
    r"""The synthesised equations (seed 000 eq. 47) in q = (q^S, q^R1, q^R2, ...).

    Attributes
    ----------
    structure
        Structure modes used (rotors as rigid lumps).
    rotors
        Free-free modes of each rotor used.
    mass, stiffness, damping
        :math:`\bar M`, :math:`\bar K`, :math:`\bar C` (n, n) (kg, N/m, N s/m per unit q).
    gyroscopic
        :math:`\bar G` per unit shaft speed, in this package's sign (eq. 47 reads
        :math:`\bar M\ddot q + (\bar C + \omega_s\bar G)\dot q + \bar K q = Q`).
    inertia_coupling
        :math:`\bar m^{SR}` (eq. 13), per rotor stacked along columns (n_S, n_R total).
    spin_axis
        ``"reference"`` or ``"local"``.
    """

    structure: StructureModes
    rotors: tuple[RotorModes, ...]
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    inertia_coupling: np.ndarray
    spin_axis: str
    rotor_slices: tuple[slice, ...] = field(default=())

    @property
    def n_structure_modes(self) -> int:
        return self.structure.n_modes

    def block(self, matrix: np.ndarray, rows: str, columns: str, rotor: int = 0) -> np.ndarray:
        """Sub-block ``"S"`` or ``"R"`` (of rotor ``rotor``) of a coupled matrix."""
        pick = {"S": slice(0, self.n_structure_modes), "R": self.rotor_slices[rotor]}
        return matrix[pick[rows], pick[columns]]

    def rigid_rows(self, rotor: int) -> np.ndarray:
        """(4, n): the rigid rotor's :math:`u^R` in q (eq. 1)."""
        rows = np.zeros((RIGID_DOFS, self.n_dofs))
        rows[:, :self.n_structure_modes] = self.structure.rigid_body_shapes[rotor]
        return rows

    def rotor_rows(self, rotor: int, position: float, item: str = "station") -> np.ndarray:
        """(4, n): rotor (x, y, rx, ry) at an axial position in q (eq. 5)."""
        modes = self.rotors[rotor]
        rows = rigid_body_rows(position, modes.reference_position) @ self.rigid_rows(rotor)
        rows[:, self.rotor_slices[rotor]] = modes.shape_rows(position, item)
        return rows

    def joint_rows(self, name: str) -> np.ndarray:
        """(2, n): a joint's (x, y) in q (eq. 19–22)."""
        if name == GROUND:
            return np.zeros((2, self.n_dofs))
        for joint in self.structure.interface:
            if joint.name == name:
                return self.rotor_rows(joint.rotor, joint.rotor_position, f"joint {name}")[:2]
        rows = np.zeros((2, self.n_dofs))
        rows[:, :self.n_structure_modes] = self.structure.joint_shape(name)
        return rows

    def member_rows(self, member: str) -> np.ndarray:
        """(2, n): member load (N) per unit q."""
        spring = self.structure.spring(member)
        stretch = self.joint_rows(spring.joints[0]) - self.joint_rows(spring.joints[1])
        return spring.stiffness @ stretch

    def point_force(self, rotor: int, position: float, force) -> np.ndarray:
        """Generalised force Q (eq. 46) of lateral/vertical forces (N) at a rotor station."""
        return self.rotor_rows(rotor, position, "force")[:2].T @ np.asarray(force)


def _support_blocks(structure: StructureModes):
    """k^II, k^AI (eq. 18) from the springs that touch interface joints, with the joints."""
    interface = [joint.name for joint in structure.interface]
    adjacent: list[str] = []
    touching = [s for s in structure.springs if set(s.joints) & set(interface)]
    for spring in touching:
        for end in spring.joints:
            if end not in interface and end != GROUND and end not in adjacent:
                adjacent.append(end)
    names = adjacent + interface
    stiffness = np.zeros((2 * len(names), 2 * len(names)))
    for spring in touching:
        ends = [names.index(end) if end != GROUND else None for end in spring.joints]
        for a, sign_a in zip(ends, (1.0, -1.0), strict=True):
            for b, sign_b in zip(ends, (1.0, -1.0), strict=True):
                if a is not None and b is not None:
                    stiffness[2 * a:2 * a + 2, 2 * b:2 * b + 2] += sign_a * sign_b * \
                        spring.stiffness
    n_a = 2 * len(adjacent)
    return stiffness[n_a:, n_a:], stiffness[:n_a, n_a:], adjacent


def couple(
    structure: StructureModes,
    rotors: RotorModes | Sequence[RotorModes],
    spin_axis: str = "reference",
    damping: RayleighDamping | None = None,
    spinning_disks: Sequence[str] | None = None,
) -> CoupledSystem:
    r"""Assemble the synthesised matrices of seed 000 (eq. 10–15, 24–29, 38–42).

    Parameters
    ----------
    structure
        Structure modes with the rotors as rigid lumps (their number of rotors must match).
    rotors
        Free-free modes of each rotor (``truncated(0)`` for a rigid rotor), in the order of
        the structure's rotor indices.
    spin_axis
        ``"reference"`` (seed 000: :math:`J^S = I_1 S`, :math:`J^R = (I_1 - I_2) S`) or
        ``"local"`` (:math:`J^R = J^S = I_1 S`, spin about each disk's own axis).
    damping
        Rayleigh damping (default none).
    spinning_disks
        Names of the disks whose gyroscopic moments count (seed 000 takes the fan only);
        ``None``: every disk.
    """
    rotors = (rotors,) if isinstance(rotors, RotorModes) else tuple(rotors)
    if spin_axis not in SPIN_AXES:
        raise AnalysisError(f"spin_axis must be one of {', '.join(SPIN_AXES)}, got {spin_axis!r}")
    if len(rotors) != structure.n_rotors:
        raise AnalysisError(f"the structure carries {structure.n_rotors} rotor(s), "
                            f"got modes of {len(rotors)}")
    for number, modes in enumerate(rotors):
        if not np.isclose(modes.reference_position, structure.rotor_reference_positions[number],
                          rtol=0, atol=1e-9 * max(1.0, modes.system.mesh.length)):
            raise AnalysisError(
                f"rotor {number}: the structure modes use the reference point "
                f"z = {structure.rotor_reference_positions[number]:g} m, the rotor modes "
                f"z = {modes.reference_position:g} m"
            )
    n_s = structure.n_modes
    sizes = [modes.n_modes for modes in rotors]
    starts = np.cumsum([n_s] + sizes)
    slices = tuple(slice(int(a - b), int(a)) for a, b in zip(starts[1:], sizes, strict=True))
    n = int(starts[-1])

    # Inertia (eq. 10-13): the two generalised-mass sets and the coupling of eq. 13.
    mass = np.zeros((n, n))
    mass[:n_s, :n_s] = np.diag(structure.generalised_masses)
    coupling_blocks = []
    for rotor, (modes, block) in enumerate(zip(rotors, slices, strict=True)):
        mass[block, block] = modes.mode_shapes.T @ (modes.system.mass @ modes.mode_shapes)
        # eq. (13): m^SR = phi^R' A' m^R Phi
        m_sr = structure.rigid_body_shapes[rotor].T @ modes.inertia_coupling
        mass[:n_s, block] = m_sr
        mass[block, :n_s] = m_sr.T
        coupling_blocks.append(m_sr)

    # Stiffness (eq. 24-29), from the local support blocks only.
    k_ii, k_ai, adjacent = _support_blocks(structure)
    phi_a = (np.concatenate([structure.joint_shape(name) for name in adjacent])
             if adjacent else np.zeros((0, n_s)))
    a_phi_r = np.zeros((2 * len(structure.interface), n_s))
    phi_i = np.zeros((2 * len(structure.interface), n - n_s))
    for k, joint in enumerate(structure.interface):
        modes = rotors[joint.rotor]
        a_phi_r[2 * k:2 * k + 2] = (rigid_body_rows(joint.rotor_position,
                                                    modes.reference_position)[:2]
                                    @ structure.rigid_body_shapes[joint.rotor])
        block = slices[joint.rotor]
        phi_i[2 * k:2 * k + 2, block.start - n_s:block.stop - n_s] = modes.shape_rows(
            joint.rotor_position, f"joint {joint.name}")[:2]
    stiffness = np.zeros((n, n))
    stiffness[:n_s, :n_s] = np.diag(structure.frequencies_rad_s**2
                                    * structure.generalised_masses)  # eq. (29)
    k_rr = phi_i.T @ k_ii @ phi_i  # eq. (27), first term
    for modes, block in zip(rotors, slices, strict=True):
        local = slice(block.start - n_s, block.stop - n_s)
        k_rr[local, local] += modes.mode_shapes.T @ (modes.system.stiffness @ modes.mode_shapes)
    stiffness[n_s:, n_s:] = k_rr
    k_sr = phi_a.T @ k_ai @ phi_i + a_phi_r.T @ k_ii @ phi_i  # eq. (28)
    stiffness[:n_s, n_s:] = k_sr
    stiffness[n_s:, :n_s] = k_sr.T

    # Gyroscopic (eq. 30-42, corrected as in the module docstring), one term per disk.
    gyroscopic = np.zeros((n, n))
    for rotor, (modes, block) in enumerate(zip(rotors, slices, strict=True)):
        psi = structure.rigid_body_shapes[rotor][[2, 3]]  # T^3 phi^R (eq. 32)
        for number, disk in _spinning(modes.system.model, spinning_disks):
            beta = modes.shape_rows(disk.position, f"disk {number}")[[2, 3]]  # B^(f)
            j_s = disk.Ip * SPIN_SKEW
            j_r = (disk.Ip - disk.Id) * SPIN_SKEW if spin_axis == "reference" else j_s
            rotation = np.zeros((2, n))  # eq. (35): delta gamma = [T^3 phi^R | B] delta q
            rotation[:, :n_s] = psi
            rotation[:, block] = beta
            rate = np.zeros((2, n))  # eq. (33): f^G = omega_s [J^S T^3 phi^R | J^R B] q'
            rate[:, :n_s] = j_s @ psi
            rate[:, block] = j_r @ beta
            gyroscopic += rotation.T @ rate  # eq. (36)-(37)
    damping_matrix = (damping or RayleighDamping()).matrix(mass, stiffness)
    return CoupledSystem(
        structure=structure,
        rotors=rotors,
        mass=mass,
        stiffness=stiffness,
        damping=damping_matrix,
        gyroscopic=gyroscopic,
        inertia_coupling=(np.concatenate(coupling_blocks, axis=1) if coupling_blocks
                          else np.zeros((n_s, 0))),
        spin_axis=spin_axis,
        rotor_slices=slices,
    )
