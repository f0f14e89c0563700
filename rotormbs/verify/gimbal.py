r"""Likins' spring-restrained gimbal in a spinning housing (seed 002, eq. 3-21).

Source: P. W. Likins, "Geometric stiffness characteristics of a rotating elastic
appendage", seed ``002_08142ad95492be8a.txt``.  A rigid body B (principal inertias
I_1, I_2, I_3 along b_1, b_2, b_3) hangs in two massless gimbals inside a housing A that
spins at the constant inertial angular velocity Omega, fixed in A.  Hinge 1 (axis a_1)
joins A and gimbal A', hinge 2 (axis a_2' = b_2') joins A' and gimbal B', hinge 3
(axis b_3' = b_3) joins B' and B; each hinge carries a torsional spring k_i.  In the steady
state all frames are aligned and the springs are deflected by Delta_i from their unstressed
angles; theta_i are the hinge rotations from that steady state.

The gimbal kinematics are the body-fixed x-y-z (Tait-Bryan) sequence: the orientation of B
in A is R = R_x(phi_1) R_y(phi_2) R_z(phi_3), phi = hinge angles, and the relative angular
velocity is phi_1' a_1 + phi_2' a_2' + phi_3' b_3 (seed eq. 4, 9).

What the seed gives, and what is checked here
---------------------------------------------
- eq. (19): Delta = -k_0^{-1} Omega~ I Omega (:func:`steady_state_deflection`); it is exact
  when the springs' unstressed angles are -Delta (frames aligned in the steady state) and
  only the first-order estimate when the unstressed state has all frames aligned;
  :func:`solve_steady_state` solves the exact nonlinear steady state of either case.
- eq. (13), (20): the asymmetric geometric stiffness k_Delta (:func:`geometric_stiffness`).
- eq. (18): I theta'' + G theta' + (K_14 + k_0 + k_Delta) theta = 0 with
  K_14 = Omega~ I Omega~ - 1/2 [Omega~ (I Omega)~ + (I Omega)~ Omega~] - 1/2 (Omega~ I Omega)~
  from eq. (14) (:func:`likins_linear_matrices`).  With k_Delta the coefficient of theta is
  symmetric, without it it is not: that part of the seed is confirmed.
- eq. (21) as printed is NOT what eq. (18) reduces to.  The skew part of k_Delta is exactly
  +1/2 (Omega~ I Omega)~ (eq. 20 entries, 1-based: k_Delta[2,1] - k_Delta[1,2] =
  (I_2 - I_1) Omega_1 Omega_2 = (Omega x I Omega)_3, etc.), so it cancels the last term
  of K_14 and leaves

      K = Omega~ I Omega~ - 1/2 [Omega~ (I Omega)~ + (I Omega)~ Omega~]
          + 1/2 (k_Delta + k_Delta^T) + k_0,

  which is symmetric.  The printed eq. (21) has -[Omega~ (I Omega)~ + (I Omega)~ Omega~]
  (factor 1 instead of 1/2) and no 1/2 (k_Delta + k_Delta^T).  The difference has the
  diagonal Omega^T I Omega - I_i Omega_i^2 = sum_{j != i} I_j Omega_j^2 > 0 (use
  a~ b~ = b a^T - (a.b) U); it cannot come from k_Delta, which is strictly lower
  triangular (its symmetric part has a zero diagonal), so printed eq. (21) is too stiff
  for every nonzero Omega.  (For Omega = Omega e_1 the correct stiffness about b_2 is
  k_2 + (I_1 - I_3) Omega^2, the classical spinning-body result; printed eq. (21) gives
  k_2 + (2 I_1 - I_3) Omega^2.)  The exact linearisation of the nonlinear gimbal
  equations (:func:`linearize_gimbal`, central differences) reproduces eq. (18) with
  k_Delta to round-off, and the Exudyn transient (:func:`simulate_exudyn_gimbal`)
  confirms it.  The coefficient of theta' in eq. (18)/(21),
  G = Omega~ I - (I Omega)~ + I Omega~, is right and skew.
- eq. (17) as printed, k_Delta theta = [(d omega^T/d theta)^{-1} - U] Omega~ I Omega, has a
  sign error: the line above it gives k_Delta theta = [(...)^{-1} - U] k_0 Delta and eq. (16)
  gives k_0 Delta = -Omega~ I Omega, hence k_Delta theta = -[(...)^{-1} - U] Omega~ I Omega.
  (Check: (d omega^T / d theta)^{-1} - U = [[0,0,0],[0,0,-theta_1],[-theta_2,theta_1,0]]
  by eq. (10); with the minus sign its product with Omega~ I Omega = -k_0 Delta returns
  eq. (13).)
- eq. (9) prints theta_i where the rates theta_i' are meant (omega is linear in the rates).
- eq. (14) is the rotation equation with the torque T resolved in the housing basis a_i
  (eq. 7); in the body basis the last term would be +1/2 (Omega~ I Omega)~.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.optimize import root

__all__ = [
    "GimbalParameters",
    "GimbalLinearModel",
    "GimbalTransient",
    "skew",
    "steady_state_deflection",
    "geometric_stiffness",
    "likins_linear_matrices",
    "linearize_gimbal",
    "gimbal_residual",
    "solve_steady_state",
    "first_order_steady_state",
    "eigenfrequencies",
    "identify_frequencies",
    "simulate_exudyn_gimbal",
    "compare_gimbal_frequencies",
]


def skew(vector: np.ndarray) -> np.ndarray:
    """Cross-product matrix (seed eq. 15): ``skew(a) @ b == np.cross(a, b)``."""
    a1, a2, a3 = vector
    return np.array([[0.0, -a3, a2], [a3, 0.0, -a1], [-a2, a1, 0.0]])


def _rot_x(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_y(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class GimbalParameters:
    """Data of the gimbal example.

    Parameters
    ----------
    principal_inertia : tuple of float
        I_1, I_2, I_3 of body B about b_1, b_2, b_3 (kg m^2).
    spring_stiffness : tuple of float
        k_1, k_2, k_3 of the hinge springs (N m/rad).
    spin_vector : tuple of float
        Omega resolved in the housing basis a_1, a_2, a_3 (rad/s); not parallel to a hinge.
    gimbal_inertia : float
        Isotropic moment of inertia of each gimbal A', B' (kg m^2).  The seed's gimbals are
        massless; a multibody model needs a small positive value.  Isotropic, so that the
        gimbals need no steady torque and Delta is unchanged.
    spring_preset : bool
        True: the springs' unstressed angles are -Delta (eq. 19), so that the steady state
        has all frames aligned as the seed assumes.  False: unstressed with all frames
        aligned; the steady state then deflects by the exact nonlinear Delta.

    The defaults make k_Delta change the first frequency by about 9 % (see
    :func:`compare_gimbal_frequencies`).
    """

    principal_inertia: tuple[float, float, float] = (4.0, 2.0, 1.0)
    spring_stiffness: tuple[float, float, float] = (40.0, 30.0, 20.0)
    spin_vector: tuple[float, float, float] = (3.0, 2.0, 1.0)
    gimbal_inertia: float = 0.0
    spring_preset: bool = True

    def __post_init__(self) -> None:
        for name in ("principal_inertia", "spring_stiffness", "spin_vector"):
            if len(getattr(self, name)) != 3:
                raise ValueError(f"GimbalParameters: {name} needs 3 values, "
                                 f"got {getattr(self, name)!r}")
        if min(self.principal_inertia) <= 0 or min(self.spring_stiffness) <= 0:
            raise ValueError("GimbalParameters: inertias and spring constants must be positive, "
                             f"got {self.principal_inertia!r}, {self.spring_stiffness!r}")
        if self.gimbal_inertia < 0:
            raise ValueError(f"GimbalParameters: gimbal_inertia must be >= 0, "
                             f"got {self.gimbal_inertia!r}")
        if np.count_nonzero(self.spin_vector) < 2:
            raise ValueError(f"GimbalParameters: spin_vector {self.spin_vector!r} must not be "
                             "parallel to a hinge axis")

    @property
    def inertia_matrix(self) -> np.ndarray:
        """Inertia matrix I of B in its own basis (kg m^2)."""
        return np.diag(self.principal_inertia)

    @property
    def stiffness_matrix(self) -> np.ndarray:
        """k_0 = diag(k_1, k_2, k_3) (N m/rad), seed eq. (13)."""
        return np.diag(self.spring_stiffness)

    @property
    def omega(self) -> np.ndarray:
        """Omega in the housing basis (rad/s)."""
        return np.asarray(self.spin_vector, dtype=float)


@dataclass(frozen=True)
class GimbalLinearModel:
    """M theta'' + G theta' + K theta = 0 (kg m^2, kg m^2/s, N m/rad)."""

    mass: np.ndarray
    gyroscopic: np.ndarray
    stiffness: np.ndarray
    label: str

    def frequencies(self) -> np.ndarray:
        """Damped natural frequencies (rad/s), see :func:`eigenfrequencies`."""
        return eigenfrequencies(self.mass, self.gyroscopic, self.stiffness)[0]


def steady_state_deflection(params: GimbalParameters) -> np.ndarray:
    """Spring deflections Delta of the steady state, seed eq. (19) (rad).

    Delta = -k_0^{-1} Omega~ I Omega, i.e. Delta_1 = (I_2 - I_3) Omega_2 Omega_3 / k_1, ...
    Exact for ``spring_preset=True``; first order otherwise.
    """
    omega = params.omega
    return -np.cross(omega, params.inertia_matrix @ omega) / np.asarray(params.spring_stiffness)


def geometric_stiffness(params: GimbalParameters, deflection: np.ndarray | None = None
                        ) -> np.ndarray:
    """Asymmetric geometric stiffness k_Delta, seed eq. (13) (N m/rad).

    With the default ``deflection`` (eq. 19) it equals eq. (20):
    [[0, 0, 0], [(I_2-I_1) Omega_1 Omega_2, 0, 0],
    [-(I_1-I_3) Omega_3 Omega_1, (I_3-I_2) Omega_2 Omega_3, 0]].
    """
    delta = steady_state_deflection(params) if deflection is None else np.asarray(deflection)
    k1, k2, k3 = params.spring_stiffness
    return np.array([[0.0, 0.0, 0.0],
                     [-k3 * delta[2], 0.0, 0.0],
                     [k2 * delta[1], -k1 * delta[0], 0.0]])


def likins_linear_matrices(params: GimbalParameters, form: str) -> GimbalLinearModel:
    """Linear vibration equations of the seed.

    Parameters
    ----------
    params : GimbalParameters
        Gimbal data (gimbal inertia ignored: the seed's gimbals are massless).
    form : str
        ``"eq18"``: eq. (18) with k_Delta (the correct linearisation);
        ``"eq18_without_geometric_stiffness"``: eq. (18) with k_Delta dropped, as an
        analysis with rotations about permanently orthogonal axes would have it;
        ``"eq21_printed"``: the coefficient of theta exactly as printed in eq. (21).

    Returns
    -------
    GimbalLinearModel
        M = I, G = Omega~ I - (I Omega)~ + I Omega~ and the form's K.
    """
    inertia, omega = params.inertia_matrix, params.omega
    omega_t, i_omega_t = skew(omega), skew(inertia @ omega)
    gyroscopic = omega_t @ inertia - i_omega_t + inertia @ omega_t
    k0 = params.stiffness_matrix
    # seed eq. (14): coefficient of theta in the housing-basis rotation equation
    k14 = (omega_t @ inertia @ omega_t - 0.5 * (omega_t @ i_omega_t + i_omega_t @ omega_t)
           - 0.5 * skew(omega_t @ inertia @ omega))
    forms = {
        "eq18": k14 + k0 + geometric_stiffness(params),
        "eq18_without_geometric_stiffness": k14 + k0,
        "eq21_printed": (omega_t @ inertia @ omega_t - omega_t @ i_omega_t
                         - i_omega_t @ omega_t + k0),
    }
    if form not in forms:
        raise ValueError(f"likins_linear_matrices: form {form!r} unknown; "
                         f"valid: {', '.join(forms)}")
    return GimbalLinearModel(mass=inertia.copy(), gyroscopic=gyroscopic, stiffness=forms[form],
                             label=form)


def _body_angular_velocities(params: GimbalParameters, angles: np.ndarray,
                             rates: np.ndarray) -> list[np.ndarray]:
    """Angular velocities of A', B', B, each in its own basis (rad/s)."""
    omega_gimbal_a = _rot_x(angles[0]).T @ params.omega + np.array([rates[0], 0.0, 0.0])
    omega_gimbal_b = _rot_y(angles[1]).T @ omega_gimbal_a + np.array([0.0, rates[1], 0.0])
    omega_body = _rot_z(angles[2]).T @ omega_gimbal_b + np.array([0.0, 0.0, rates[2]])
    return [omega_gimbal_a, omega_gimbal_b, omega_body]


def _spring_neutral(params: GimbalParameters) -> np.ndarray:
    return -steady_state_deflection(params) if params.spring_preset else np.zeros(3)


def gimbal_residual(params: GimbalParameters, angles: np.ndarray, rates: np.ndarray,
                    accelerations: np.ndarray, derivative_step: float = 1e-6) -> np.ndarray:
    r"""Residual of the exact nonlinear gimbal equations (N m).

    Lagrange's equations in the hinge angles phi (Kane's form: the generalised inertia
    torque of each body is (d omega_b / d phi')^T (I_b omega_b' + omega_b x I_b omega_b),
    omega_b and omega_b' in the body's own basis; Omega is constant in A, so omega_b
    depends on time only through phi, phi'), plus the springs k_i (phi_i - phi_i0), with
    phi_i0 = -Delta_i if ``params.spring_preset``.  The partial velocities and omega_b'
    are taken by central differences of step ``derivative_step``.
    """
    angles, rates, accelerations = (np.asarray(a, dtype=float)
                                    for a in (angles, rates, accelerations))
    inertias = [params.gimbal_inertia * np.eye(3)] * 2 + [params.inertia_matrix]
    omegas = _body_angular_velocities(params, angles, rates)
    h = derivative_step
    plus = _body_angular_velocities(params, angles + h * rates, rates + h * accelerations)
    minus = _body_angular_velocities(params, angles - h * rates, rates - h * accelerations)
    residual = np.asarray(params.spring_stiffness) * (angles - _spring_neutral(params))
    for j in range(3):
        unit = np.zeros(3)
        unit[j] = 1.0
        # omega_b is affine in the rates: the partial velocity is an exact difference
        partial = [w1 - w0 for w1, w0 in zip(_body_angular_velocities(params, angles, unit),
                                              _body_angular_velocities(params, angles,
                                                                       np.zeros(3)),
                                              strict=True)]
        for inertia, omega, omega_p, omega_m, partial_b in zip(inertias, omegas, plus, minus,
                                                                partial, strict=True):
            omega_dot = (omega_p - omega_m) / (2.0 * h)
            residual[j] += partial_b @ (inertia @ omega_dot + np.cross(omega, inertia @ omega))
    return residual


def solve_steady_state(params: GimbalParameters, tolerance: float = 1e-13) -> np.ndarray:
    """Exact steady hinge angles phi (rad): B fixed in the spinning housing.

    Solves gimbal_residual(phi, 0, 0) = 0 (scipy ``root``, hybrid Powell) from the
    first-order estimate.  The spring deflections are phi - phi_0 (phi_0 the unstressed
    angles): with ``spring_preset=True`` phi = 0 and the deflection is eq. (19) exactly;
    without, phi is the exact Delta to compare with eq. (19).
    """
    zero = np.zeros(3)
    guess = zero if params.spring_preset else steady_state_deflection(params)
    sol = root(lambda phi: gimbal_residual(params, phi, zero, zero), guess, tol=tolerance)
    if not sol.success:
        raise RuntimeError(f"solve_steady_state: no convergence: {sol.message}")
    return sol.x


def first_order_steady_state(params: GimbalParameters, step: float = 1e-6) -> np.ndarray:
    """One Newton step from the aligned state: phi = -J(0)^{-1} r(0) (rad).

    J(0) is the stiffness of the unloaded, aligned gimbal including the centrifugal
    (inertial) stiffness, so this first-order estimate differs from eq. (19), which omits
    it; for ``spring_preset=True`` it returns 0.
    """
    zero = np.zeros(3)
    residual0 = gimbal_residual(params, zero, zero, zero)
    jacobian = np.column_stack([
        (gimbal_residual(params, step * e, zero, zero)
         - gimbal_residual(params, -step * e, zero, zero)) / (2.0 * step) for e in np.eye(3)])
    return -np.linalg.solve(jacobian, residual0)


def linearize_gimbal(params: GimbalParameters, step: float = 1e-5) -> GimbalLinearModel:
    """Linearise the exact nonlinear equations about the exact steady state.

    M, G, K are central-difference Jacobians of :func:`gimbal_residual` with respect to
    accelerations, rates and angles.  Independent of the seed's algebra, this is the
    reference for eq. (18) and (21).
    """
    steady = solve_steady_state(params)
    zero = np.zeros(3)

    def jacobian(func) -> np.ndarray:
        return np.column_stack([(func(step * e) - func(-step * e)) / (2.0 * step)
                                for e in np.eye(3)])

    mass = jacobian(lambda x: gimbal_residual(params, steady, zero, x))
    gyroscopic = jacobian(lambda x: gimbal_residual(params, steady, x, zero))
    stiffness = jacobian(lambda x: gimbal_residual(params, steady + x, zero, zero))
    return GimbalLinearModel(mass=mass, gyroscopic=gyroscopic, stiffness=stiffness,
                             label="exact linearisation")


def eigenfrequencies(mass: np.ndarray, gyroscopic: np.ndarray, stiffness: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (rad/s) and growth rates (1/s) of M x'' + G x' + K x = 0.

    Returns the imaginary parts of the eigenvalues with positive imaginary part, ascending,
    and the matching real parts (zero for a conservative gyroscopic system; nonzero when the
    stiffness is not symmetric).  Real (non-oscillating) eigenvalues are dropped.
    """
    n = mass.shape[0]
    state = np.block([[np.zeros((n, n)), np.eye(n)],
                      [-np.linalg.solve(mass, stiffness), -np.linalg.solve(mass, gyroscopic)]])
    values = np.linalg.eigvals(state)
    values = values[values.imag > 1e-9]
    order = np.argsort(values.imag)
    return values.imag[order], values.real[order]


def identify_frequencies(time_s: np.ndarray, signals: np.ndarray, n_frequencies: int,
                         pencil_fraction: float = 0.4) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (rad/s) and growth rates (1/s) of a free response: matrix pencil.

    Multichannel matrix pencil (:func:`rotormbs.identify.matrix_pencil`) of order
    2*n_frequencies on uniformly sampled real ``signals`` (n_samples x n_channels): the
    poles with positive imaginary part, ascending.  Exact for a sum of damped sinusoids;
    unlike an FFT peak it has no resolution limit set by the record length.
    """
    from rotormbs.identify import matrix_pencil

    signals = np.atleast_2d(np.asarray(signals, dtype=float).T).T
    dt = float(np.mean(np.diff(time_s)))
    if not np.allclose(np.diff(time_s), dt, rtol=1e-6, atol=1e-9):
        raise ValueError("identify_frequencies: time_s must be uniformly sampled")
    s = matrix_pencil(signals, dt, 2 * n_frequencies, pencil_fraction=pencil_fraction).poles
    s = s[s.imag > 0]
    order = np.argsort(s.imag)
    return s.imag[order], s.real[order]


def _housing_frame(omega: np.ndarray) -> np.ndarray:
    """Rotation A0 from the housing basis a_i to the spinning frame H whose z is Omega.

    H spins about the inertial z axis, so the third row of A0 is Omega/|Omega| and
    Omega_a = A0^T (0, 0, |Omega|).
    """
    row3 = omega / np.linalg.norm(omega)
    helper = np.array([1.0, 0.0, 0.0]) if abs(row3[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    row1 = np.cross(helper, row3)
    row1 /= np.linalg.norm(row1)
    row2 = np.cross(row3, row1)
    return np.vstack([row1, row2, row3])


@dataclass
class GimbalTransient:
    """Hinge rotations theta (rad) from the aligned steady state versus time (s)."""

    time: np.ndarray
    hinge_angles: np.ndarray
    step_size: float
    wall_time: float
    info: dict = field(default_factory=dict)


def simulate_exudyn_gimbal(params: GimbalParameters, end_time: float = 60.0,
                           step_size: float = 2e-3, perturbation_rates=(0.01, -0.01, 0.01),
                           spring_damping: float = 0.0, spectral_radius: float = 0.9,
                           output_step: float = 0.02, verbose: int = 0) -> GimbalTransient:
    """Nonlinear gimbal in Exudyn: three rigid bodies, revolute joints, torsional springs.

    The housing is a rigid body on a ``NodeRigidBodyRxyz`` node spinning about the inertial
    z axis: five coordinates are held at zero and the rate of the sixth at |Omega| by
    velocity-level coordinate constraints (no user function).  The hinge frame A is fixed
    in it, rotated by :func:`_housing_frame` so that Omega has the components
    ``params.spin_vector`` in A.  Gimbals A', B' and body B are ``ObjectRigidBody`` on
    Euler-parameter nodes (their orientation is unbounded), all centred at the fixed point
    C; ``ObjectJointRevoluteZ`` joins housing-A', A'-B', B'-B about a_1, a_2', b_3 (the
    marker rotations turn each joint's z onto its hinge axis), and
    ``ObjectConnectorTorsionalSpringDamper`` on the same frames gives the springs, their
    ``offset`` the unstressed angle -Delta_i when ``params.spring_preset``.

    A single node with Rxyz angles would reproduce the gimbal sequence only relative to the
    inertial frame; here the gimbals sit in a spinning housing, so the chain of bodies is
    the direct model of the mechanism.

    The motion starts in the aligned steady state with B spinning at Omega, plus the hinge
    rates ``perturbation_rates`` (rad/s).

    Parameters
    ----------
    params : GimbalParameters
        Gimbal data; ``gimbal_inertia`` must be > 0 (it is set to 1e-3 kg m^2 if zero).
    end_time, step_size, output_step : float
        Simulated time, integrator step and sampling interval (s).
    perturbation_rates : sequence of float
        Initial hinge rates theta_i' (rad/s).
    spring_damping : float
        Damping of each hinge spring (N m s/rad); 0 for the free response.
    spectral_radius : float
        Generalised-alpha spectral radius.  With 1 (no numerical damping) Newton's
        convergence on these index-3 joints degraded after ~9 s (contraction 0.45 per
        iteration) until the step size was halved without end; 0.9 damps only the
        constraint modes: at omega*h = 0.014 the physical frequencies shift by < 1e-4.
    verbose : int
        Exudyn solver verbosity (0 silent).

    Returns
    -------
    GimbalTransient
        The three hinge angles, read from the springs' relative rotation, minus their
        steady value 0.
    """
    import exudyn as exu
    from exudyn import itemInterface as items

    from rotormbs.mbs.settings import simulation_settings

    gimbal_inertia = params.gimbal_inertia if params.gimbal_inertia > 0 else 1e-3
    omega_a = params.omega
    spin = float(np.linalg.norm(omega_a))
    frame_a = _housing_frame(omega_a)  # columns: a_1, a_2, a_3 in the housing frame
    spin_global = np.array([0.0, 0.0, spin])

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    ground_node = mbs.AddNode(items.NodePointGround())
    ground_coordinate = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=ground_node,
                                                                 coordinate=0))
    housing_node = mbs.AddNode(items.NodeRigidBodyRxyz(
        referenceCoordinates=[0.0] * 6, initialVelocities=[0.0] * 5 + [spin]))
    housing = mbs.AddObject(items.ObjectRigidBody(
        mass=1.0, inertia=[1.0, 1.0, 1.0, 0, 0, 0], nodeNumber=housing_node))
    for coordinate in range(6):
        marker = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=housing_node,
                                                          coordinate=coordinate))
        mbs.AddObject(items.CoordinateConstraint(markerNumbers=[ground_coordinate, marker],
                                                 velocityLevel=coordinate == 5,
                                                 offset=spin if coordinate == 5 else 0.0))

    def rigid_body(inertia_diagonal, angular_velocity):
        from exudyn.rigidBodyUtilities import (
            AngularVelocity2EulerParameters_t,
            RotationMatrix2EulerParameters,
        )
        ep0 = RotationMatrix2EulerParameters(frame_a)
        ep_t = AngularVelocity2EulerParameters_t(angular_velocity, ep0)
        node = mbs.AddNode(items.NodeRigidBodyEP(
            referenceCoordinates=[0.0, 0.0, 0.0] + list(ep0),
            initialVelocities=[0.0, 0.0, 0.0] + list(ep_t)))
        return mbs.AddObject(items.ObjectRigidBody(
            mass=1.0, inertia=list(inertia_diagonal) + [0, 0, 0],
            nodeNumber=node))

    theta_rate = np.asarray(perturbation_rates, dtype=float)
    # at the aligned start a_2' = a_2 and b_3' = a_3 (global frame = housing frame at t = 0)
    hinge_axes_global = [frame_a[:, 0], frame_a[:, 1], frame_a[:, 2]]
    omega_gimbal_a = spin_global + theta_rate[0] * hinge_axes_global[0]
    omega_gimbal_b = omega_gimbal_a + theta_rate[1] * hinge_axes_global[1]
    omega_body = omega_gimbal_b + theta_rate[2] * hinge_axes_global[2]
    gimbal_a = rigid_body([gimbal_inertia] * 3, omega_gimbal_a)
    gimbal_b = rigid_body([gimbal_inertia] * 3, omega_gimbal_b)
    body = rigid_body(params.principal_inertia, omega_body)

    def hinge_marker(body_number, rotation):
        # the marker frame's z axis is the hinge axis (Exudyn >= 1.12 puts joint rotations
        # into the marker's local homogeneous transformation)
        return mbs.AddMarker(items.MarkerBodyRigid(
            bodyNumber=body_number,
            localHT=exu.HT(rotation=rotation.tolist(), translation=[0.0, 0.0, 0.0])))

    z_to_x = _rot_y(0.5 * math.pi)   # joint z onto body x
    z_to_y = _rot_x(-0.5 * math.pi)  # joint z onto body y
    hinges = [(housing, gimbal_a, frame_a @ z_to_x, z_to_x),
              (gimbal_a, gimbal_b, z_to_y, z_to_y),
              (gimbal_b, body, np.eye(3), np.eye(3))]
    neutral = _spring_neutral(params)
    springs = []
    for (outer, inner, rotation0, rotation1), stiffness, angle0 in zip(
            hinges, params.spring_stiffness, neutral, strict=True):
        markers = [hinge_marker(outer, rotation0), hinge_marker(inner, rotation1)]
        mbs.AddObject(items.ObjectJointRevoluteZ(markerNumbers=markers))
        springs.append(mbs.AddObject(items.ObjectConnectorTorsionalSpringDamper(
            markerNumbers=markers, stiffness=stiffness, damping=spring_damping,
            offset=float(angle0))))
    sensors = [mbs.AddSensor(items.SensorObject(objectNumber=s, storeInternal=True,
                                                outputVariableType=exu.OutputVariableType.Rotation))
               for s in springs]
    mbs.Assemble()

    # Exudyn's own defaults: modified Newton, tolerances 1e-8 and 1e-10, dense solver
    settings = simulation_settings(end_time, step_size, spectral_radius=spectral_radius,
                                   relative_tolerance=1e-8, absolute_tolerance=1e-10,
                                   modified_newton=True, sparse_solver=False,
                                   sensor_period=output_step, verbose=verbose)
    start = time.perf_counter()
    if not mbs.SolveDynamic(settings):
        raise RuntimeError("simulate_exudyn_gimbal: Exudyn time integration failed")
    wall = time.perf_counter() - start
    data = [mbs.GetSensorStoredData(s) for s in sensors]
    t = data[0][:, 0]
    # the spring's rotation is the relative rotation of the hinge about its joint axis
    angles = np.column_stack([d[:, -1] for d in data])
    return GimbalTransient(time=t, hinge_angles=angles, step_size=step_size, wall_time=wall,
                           info={"steps": int(settings.timeIntegration.numberOfSteps)})


def compare_gimbal_frequencies(params: GimbalParameters | None = None, end_time: float = 60.0,
                               step_size: float = 2e-3) -> dict:
    """Frequencies of the Exudyn transient against eq. (18), printed (21) and no k_Delta.

    The gimbals get 1e-3 kg m^2 if ``params.gimbal_inertia`` is 0; the exact linearisation
    includes it, the seed's equations (massless gimbals) do not.  Returns a dict of
    frequency arrays (rad/s), growth rates (1/s) and relative errors of the identified
    frequencies against each linear model.
    """
    params = GimbalParameters() if params is None else params
    if params.gimbal_inertia == 0:
        # the multibody gimbals need mass; the exact linearisation must see the same value
        params = replace(params, gimbal_inertia=1e-3)
    transient = simulate_exudyn_gimbal(params, end_time=end_time, step_size=step_size)
    identified, growth = identify_frequencies(transient.time, transient.hinge_angles, 3)
    out = {"identified": identified, "identified_growth_rate": growth,
           "wall_time_s": transient.wall_time, "max_hinge_angle_rad":
           float(np.abs(transient.hinge_angles).max())}
    models = {"exact_linearisation": linearize_gimbal(params)}
    for form in ("eq18", "eq21_printed", "eq18_without_geometric_stiffness"):
        models[form] = likins_linear_matrices(params, form)
    for name, model in models.items():
        freq, rate = eigenfrequencies(model.mass, model.gyroscopic, model.stiffness)
        out[name] = freq
        out[name + "_growth_rate"] = rate
        if freq.size == identified.size:
            out[name + "_relative_error"] = identified / freq - 1.0
    return out
