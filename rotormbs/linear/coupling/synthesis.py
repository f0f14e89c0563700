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
  direct model (:func:`assemble_direct`) have the same damping whatever the truncation.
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

import json
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la

from ...errors import AnalysisError, ModelError
from ...model import RotorModel
from ..assembly import LinearSystem, assemble
from ..dofs import DOF_INDEX, DOFS_PER_NODE, RX, RY, X, Y
from ..elements import disk_matrices
from ..structure import GROUND, RIGID_DOFS, LumpedStructure, rigid_body_rows
from ..structure_modes import StructureModes

SPIN_AXES = ("reference", "local")

#: S of seed 000 eq. (30) in this package's sign: the gyroscopic moment of a disk of polar
#: inertia I_p is -omega_s I_p S (r_x', r_y')' on the right-hand side (see ``dofs``).
SPIN_SKEW = np.array([[0.0, 1.0], [-1.0, 0.0]])


# --------------------------------------------------------------------------- damping
@dataclass(frozen=True)
class RayleighDamping:
    r"""Proportional damping :math:`C = \alpha M + \beta K`.

    Parameters
    ----------
    mass_coefficient
        :math:`\alpha` (1/s).
    stiffness_coefficient
        :math:`\beta` (s).
    """

    mass_coefficient: float = 0.0
    stiffness_coefficient: float = 0.0

    def __post_init__(self):
        if self.mass_coefficient < 0 or self.stiffness_coefficient < 0:
            raise AnalysisError("damping: Rayleigh coefficients must not be negative")

    @classmethod
    def from_ratio(cls, ratio: float, low_hz: float, high_hz: float) -> RayleighDamping:
        r"""Damping ratio ``ratio`` exactly at ``low_hz`` and ``high_hz`` (Hz), a little
        less between: :math:`\zeta(\omega) = \alpha/(2\omega) + \beta\omega/2`."""
        if not 0 < low_hz < high_hz:
            raise AnalysisError(f"damping: expected 0 < low < high, got {low_hz}, {high_hz} Hz")
        w1, w2 = 2 * np.pi * low_hz, 2 * np.pi * high_hz
        return cls(2 * ratio * w1 * w2 / (w1 + w2), 2 * ratio / (w1 + w2))

    def ratio_at(self, omega_rad_s):
        """Modal damping ratio at a natural frequency (rad/s)."""
        return self.mass_coefficient / (2 * omega_rad_s) + self.stiffness_coefficient * \
            omega_rad_s / 2

    def matrix(self, mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
        return self.mass_coefficient * mass + self.stiffness_coefficient * stiffness


# --------------------------------------------------------------------------- rotor
@dataclass(frozen=True, eq=False)
class RotorModes:
    r"""Free-free flexible modes of a rotor and its rigid-body transformation.

    Attributes
    ----------
    system
        The assembled rotor (free-free); its DOF layout is the rows of the shapes.
    frequencies_rad_s
        :math:`\Omega_r` (rad/s) of the flexible modes, ascending.
    generalised_masses
        :math:`\bar m^{RR}_r` (eq. 12) for modes scaled to a largest translation of 1 m.
    mode_shapes
        :math:`\Phi` (n_dofs, n_modes), over the system's free DOF.
    reference_position
        Axial position :math:`z_O` (m) of the rigid-body reference point (centre of mass).
    rigid_body_matrix
        :math:`A` (n_dofs, 4): the rotor's DOF for unit :math:`(x_O, y_O, r_x, r_y)`.
    """

    system: LinearSystem
    frequencies_rad_s: np.ndarray
    generalised_masses: np.ndarray
    mode_shapes: np.ndarray
    reference_position: float
    rigid_body_matrix: np.ndarray

    @property
    def n_modes(self) -> int:
        return len(self.frequencies_rad_s)

    @property
    def frequencies_hz(self) -> np.ndarray:
        return self.frequencies_rad_s / (2.0 * np.pi)

    @property
    def rigid_mass(self) -> np.ndarray:
        """Rigid-body mass matrix :math:`A' m^R A` (4x4) about the reference point."""
        a = self.rigid_body_matrix
        return a.T @ (self.system.mass @ a)

    @property
    def inertia_coupling(self) -> np.ndarray:
        r""":math:`A' m^R \Phi` (4, n_modes), zero for free-free modes (seed 000 eq. 14)."""
        return self.rigid_body_matrix.T @ (self.system.mass @ self.mode_shapes)

    def node_dofs(self, position: float, item: str = "station") -> np.ndarray:
        """Free-DOF indices of (x, y, rx, ry) at an axial position (m)."""
        return np.array([self.system.dof_at(position, d, item) for d in ("x", "y", "rx", "ry")])

    def shape_rows(self, position: float, item: str = "station") -> np.ndarray:
        """(4, n_modes): :math:`\\Phi` rows (x, y, rx, ry) at an axial position (m)."""
        return self.mode_shapes[self.node_dofs(position, item)]

    def truncated(self, n_modes: int) -> RotorModes:
        """The lowest ``n_modes`` flexible modes only (0: a rigid rotor)."""
        if not 0 <= n_modes <= self.n_modes:
            raise AnalysisError(f"rotor modes: asked for {n_modes}, have 0 to {self.n_modes}")
        return RotorModes(
            system=self.system,
            frequencies_rad_s=self.frequencies_rad_s[:n_modes],
            generalised_masses=self.generalised_masses[:n_modes],
            mode_shapes=self.mode_shapes[:, :n_modes],
            reference_position=self.reference_position,
            rigid_body_matrix=self.rigid_body_matrix,
        )


def check_free_free(model: RotorModel) -> None:
    """Refuse a rotor whose bearings would tie it to ground: the structure supports it."""
    for number, bearing in enumerate(model.bearings, start=1):
        coefficients = (bearing.kxx, bearing.kyy, bearing.kxy, bearing.kyx,
                        bearing.cxx, bearing.cyy, bearing.cxy, bearing.cyx)
        if bearing.type != "spring" or any(coefficients):
            raise ModelError(
                f"{model.source or model.name}: bearing {number}: the coupled analysis needs a "
                "free-free rotor; the supports are the [structure] springs (a bearing may "
                "only mark a station, with zero stiffness and damping)"
            )


def rigid_body_matrix(system: LinearSystem, reference_position: float) -> np.ndarray:
    """:math:`A` (n_dofs, 4) of seed 000 eq. (2) over a system's free DOF."""
    full = np.zeros((system.n_full_dofs, RIGID_DOFS))
    for node, z in enumerate(system.nodes_z):
        full[DOFS_PER_NODE * node:DOFS_PER_NODE * (node + 1)] = rigid_body_rows(
            z, reference_position)
    return full[system.free_dofs]


def centre_of_mass(system: LinearSystem) -> float:
    """Axial position (m) of a rotor's centre of mass, from its mass matrix."""
    a = rigid_body_matrix(system, 0.0)
    rigid = a.T @ (system.mass @ a)
    # x = x_O + z r_y: the x-r_y term of A' M A is the first moment of mass.
    return float(rigid[X, RY] / rigid[X, X])


def rotor_free_modes(
    model: RotorModel | LinearSystem,
    stations: Sequence[float] = (),
    n_modes: int | None = None,
) -> RotorModes:
    """Free-free flexible modes of a rotor model (bearings must be station markers only).

    The x–z and y–z planes are solved separately when they are uncoupled (an isotropic,
    non-spinning free rotor), so that each mode is planar.

    Parameters
    ----------
    model
        Rotor model (assembled here, with ``stations`` as extra nodes) or assembled system.
    stations
        Axial positions (m) that must be nodes: interface joints, force stations.
    n_modes
        Number of flexible modes kept (``None``: all).
    """
    if isinstance(model, RotorModel):
        check_free_free(model)
        system = assemble(model, stations=stations)
    else:
        check_free_free(model.model)
        system = model
    mass, stiffness = system.mass.toarray(), system.stiffness.toarray()
    if len(system.free_dofs) != system.n_full_dofs:
        raise ModelError("rotor: a rigid support fixes DOF; the rotor must be free-free")
    planes = [np.sort(np.concatenate([np.arange(X, system.n_dofs, 4),
                                      np.arange(RY, system.n_dofs, 4)])),
              np.sort(np.concatenate([np.arange(Y, system.n_dofs, 4),
                                      np.arange(RX, system.n_dofs, 4)]))]
    cross = np.ix_(planes[0], planes[1])
    if np.any(mass[cross]) or np.any(stiffness[cross]):
        planes = [np.arange(system.n_dofs)]
    values, shapes = [], []
    for dofs in planes:
        lam, vec = la.eigh(stiffness[np.ix_(dofs, dofs)], mass[np.ix_(dofs, dofs)])
        rigid = RIGID_DOFS // len(planes)  # rigid-body modes in this set of DOF
        # Round-off puts the rigid-body eigenvalues near eps * max(lam), not at zero.
        if lam[rigid] <= 1e3 * float(np.max(np.abs(lam[:rigid]))):
            raise ModelError("rotor: expected exactly 4 rigid-body modes of a free-free rotor")
        full = np.zeros((system.n_dofs, len(lam) - rigid))
        full[dofs] = vec[:, rigid:]
        values.append(lam[rigid:])
        shapes.append(full)
    values = np.concatenate(values)
    shapes = np.concatenate(shapes, axis=1)
    order = np.argsort(values, kind="stable")
    values, shapes = values[order], shapes[:, order]
    translations = np.concatenate([shapes[X::4], shapes[Y::4]])
    shapes = shapes / translations[np.argmax(np.abs(translations), axis=0),
                                   np.arange(shapes.shape[1])]
    if n_modes is not None:
        if not 0 <= n_modes <= len(values):
            raise AnalysisError(f"rotor modes: asked for {n_modes}, have 0 to {len(values)}")
        values, shapes = values[:n_modes], shapes[:, :n_modes]
    reference = centre_of_mass(system)
    return RotorModes(
        system=system,
        frequencies_rad_s=np.sqrt(values),
        generalised_masses=np.einsum("ij,ik,kj->j", shapes, mass, shapes),
        mode_shapes=shapes,
        reference_position=reference,
        rigid_body_matrix=rigid_body_matrix(system, reference),
    )


# --------------------------------------------------------------------------- coupled
class _HarmonicSystem:
    """Shared harmonic solution of M q'' + (C + Omega G) q' + K q = F e^{i w t}."""

    mass: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    stiffness: np.ndarray

    @property
    def n_dofs(self) -> int:
        return self.mass.shape[0]

    def harmonic_response(self, speed_rad_s: float, omegas_rad_s, load: np.ndarray,
                          gyroscopic: bool = True) -> np.ndarray:
        """Complex amplitudes (n_freq, n_dofs) for a load vector (n_dofs,) at each w (rad/s).

        The gyroscopic term is left out when ``gyroscopic`` is false.
        """
        w = np.asarray(omegas_rad_s, dtype=float)[:, None, None]
        spin = float(speed_rad_s) if gyroscopic else 0.0
        z = self.stiffness - w**2 * self.mass + 1j * w * (self.damping + spin * self.gyroscopic)
        try:
            return np.linalg.solve(z, np.broadcast_to(load.astype(complex)[:, None],
                                                      (len(w), self.n_dofs, 1)))[:, :, 0]
        except np.linalg.LinAlgError:
            raise AnalysisError(
                "coupled response: the dynamic stiffness is singular (an undamped natural "
                "frequency on the grid); add damping or move the grid"
            ) from None

    def member_load(self, member: str, speed_rad_s: float, frequencies_hz,
                    force_position: float, force=(1.0, 1.0), rotor: int = 0,
                    gyroscopic: bool = True) -> MemberLoad:
        """Load in a spring member (N) for point forces on a rotor, over frequency.

        Parameters
        ----------
        member
            Spring name.
        speed_rad_s
            Shaft speed :math:`\\omega_s` (rad/s).
        frequencies_hz
            Excitation frequencies (Hz).
        force_position
            Axial position (m) of the forces on the rotor.
        force
            Complex amplitudes (N) of the lateral (x) and vertical (y) forces.
        rotor
            Index of the rotor loaded.
        gyroscopic
            Include the gyroscopic matrix.
        """
        freqs = np.asarray(frequencies_hz, dtype=float)
        if freqs.ndim != 1 or len(freqs) == 0 or np.any(freqs < 0):
            raise AnalysisError("frequencies_hz must be a non-empty list of values >= 0")
        load = self.point_force(rotor, force_position, np.asarray(force, dtype=complex))
        rows = self.member_rows(member)
        omegas = 2 * np.pi * freqs
        member_load = self.harmonic_response(speed_rad_s, omegas, load, gyroscopic) @ rows.T
        static = np.linalg.solve(self.stiffness, load) @ rows.T
        return MemberLoad(member=member, speed_rad_s=float(speed_rad_s) if gyroscopic else 0.0,
                          frequency_hz=freqs, load=member_load, static_load=static)

    def member_rows(self, member: str) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def point_force(self, rotor: int, position: float, force) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError


@dataclass(frozen=True, eq=False)
class MemberLoad:
    """Load in a structural member over excitation frequency.

    Attributes
    ----------
    member
        Spring name.
    speed_rad_s
        Shaft speed used in the gyroscopic term (rad/s; 0 when it was left out).
    frequency_hz
        Excitation frequencies (Hz).
    load
        (n_freq, 2) complex member load, x (lateral) and y (vertical) components (N).
    static_load
        (2,) member load under the same forces applied statically (N).
    """

    member: str
    speed_rad_s: float
    frequency_hz: np.ndarray
    load: np.ndarray
    static_load: np.ndarray

    @property
    def amplification(self) -> np.ndarray:
        """(n_freq, 2) load amplification |F(w)| / |F_static| per direction (-)."""
        static = np.abs(self.static_load)
        if np.any(static == 0):
            raise AnalysisError(
                f"member {self.member!r}: its static load is zero in a direction; the load "
                "amplification is undefined there"
            )
        return np.abs(self.load) / static

    def to_dict(self) -> dict:
        amplification = self.amplification
        return {
            "member": self.member,
            "speed_rad_s": self.speed_rad_s,
            "static_load_n": {"x": abs(complex(self.static_load[0])),
                              "y": abs(complex(self.static_load[1]))},
            "lateral_amplification": amplification[:, 0].tolist(),
            "vertical_amplification": amplification[:, 1].tolist(),
        }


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


def _spinning(model: RotorModel, names: Sequence[str] | None):
    """(number, disk) of the disks that carry gyroscopic moments."""
    disks = list(enumerate(model.disks, start=1))
    if names is None:
        return disks
    known = [disk.name for disk in model.disks]
    for name in names:
        if name not in known:
            raise AnalysisError(f"spinning disk {name!r} is not a disk of the rotor; disks: "
                                f"{', '.join(repr(k) for k in known)}")
    return [(number, disk) for number, disk in disks if disk.name in names]


# --------------------------------------------------------------------------- direct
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

    The gyroscopic moment of every disk follows the same assumption as :func:`couple`:

    - ``"local"``: the disk's own matrix from :func:`~rotormbs.linear.elements.disk_matrices`;
    - ``"reference"``: :math:`\omega_s[(I_1 - I_2) S\dot\theta_f + I_2 S\dot\psi]` with
      :math:`\theta_f` the disk's rotation and :math:`\psi` the rotation of the rotor's mean
      axis, :math:`u^R = (A'MA)^{-1}A'M\eta` (the reference that free-free modes imply,
      eq. 14); this is eq. (30) with :math:`\beta = \theta_f - \psi`.

    ``spinning_disks`` selects the disks as in :func:`couple`.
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


# --------------------------------------------------------------------------- studies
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
        Name -> :class:`MemberLoad`: ``"rigid engine"`` (no rotor modes),
        ``"flexible engine"`` (with gyroscopic coupling), ``"flexible engine, no gyroscopic"``
        and ``"flexible engine, half speed"``.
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

    Parameters as in :func:`couple` and :meth:`CoupledSystem.member_load`; ``convergence``
    rows (from :func:`convergence_study`) are stored with the result.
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
