r"""Linear floating-frame models of the Kane, Ryan & Banerjee (1987) spin-up beam.

Beam data (:class:`KaneBeam`), the spin-up law of the case (:func:`kane_spinup`), the
result of a spin-up (:class:`SpinupResult`) and models (b) and (c) of
:mod:`rotormbs.verify.kane`; no Exudyn.  Source: T. R. Kane, R. R. Ryan, A. K. Banerjee,
"Dynamics of a cantilever beam attached to a moving base", J. Guidance 10(2):139-151
(1987).

Floating-frame equations (b), (c)
---------------------------------
Hub frame (x along the undeformed beam, y in the plane of rotation, z the spin axis);
the hub turns by theta(t) about z with rate Omega = theta'.  A material point at x has
displacement (u, v) in the hub frame, so its hub-frame position is p = p0 + N q with
p0 = (x, 0), where q holds the nodal coordinates and N = [N_u; N_v] the shape functions:
linear for the axial displacement u and cubic Hermite for the transverse displacement v
(nodal DOF per node: u, v, dv/dx).  With J = [[0, -1], [1, 0]] the inertial velocity is
R(theta) (p' + Omega J p), so the kinetic energy is

.. math::

    \mathcal{T} = \tfrac12 \int \rho A\,\lvert \dot p + \Omega J p\rvert^2\,dx
      = \tfrac12\dot q^T M \dot q + \Omega\,\dot q^T (f_J + A q)
        + \tfrac12\Omega^2 \int\rho A\lvert p_0 + N q\rvert^2 dx,

with M = int rho A N^T N dx, A = int rho A N^T J N dx (skew), f_J = int rho A x N_v^T dx.
The linear strain energy is U = 1/2 q^T K q, K = int (EA N_u'^T N_u' + EI N_v''^T N_v'') dx.
Lagrange's equations (d/dt of the momentum term gives Omega' (f_J + A q) + Omega A q',
the derivative of the coupling term with respect to q gives A^T Omega q' = -Omega A q') give

.. math::

    M\ddot q + 2\Omega A\dot q + \left(K - \Omega^2 M + \dot\Omega A\right) q
        = \Omega^2 f_c - \dot\Omega f_J,
    \qquad f_c = \int \rho A\, x\, N_u^T dx,

the Coriolis term (2 Omega A), the centrifugal softening (-Omega^2 M), the Euler force of
the hub acceleration (Omega' A q and the load -Omega' f_J that bends the beam backwards
during spin-up) and the centrifugal load f_c.  This is model (b).

The linear strain drops the term 1/2 v'^2 of the axial strain
eps = u' + 1/2 v'^2; kept to second order under the centrifugal tension
N(x) = rho A Omega^2 (L^2 - x^2)/2 (the steady axial force of the spinning cantilever, its
own stretch of about 5e-4 m neglected) it adds 1/2 int N v'^2 dx to the strain energy, i.e.
the geometric stiffness

.. math::

    \Omega^2 K_g, \qquad K_g = \int \rho A\,\frac{L^2 - x^2}{2}\, N_v'^T N_v'\,dx,

which is model (c) (cf. P. W. Likins, "Geometric stiffness characteristics of a rotating
elastic appendage", eq. 26-27: the nonlinear strain terms that a linear floating-frame
model omits).  At low speed an in-plane mode has
omega^2 = omega_0^2 + (S - 1) Omega^2 with the Southwell coefficient S = 1.19 (mode 1);
without K_g every mode has omega^2 = omega_0^2 - Omega^2 exactly (K - Omega^2 M).

All element integrals are evaluated by 5-point Gauss quadrature, exact for these
polynomial integrands.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import cho_factor, cho_solve, eigh

from rotormbs.profiles import SpeedProfile

__all__ = [
    "KaneBeam",
    "KANE_SPINUP_TIME",
    "kane_spinup",
    "SpinupResult",
    "FloatingFrameMatrices",
    "assemble_floating_frame",
    "first_bending_frequency",
    "floating_frame_frequencies",
    "simulate_floating_frame_spinup",
]

#: Euler-Bernoulli clamped-free eigenvalue (beta_1 L)^2 = 1.875104^2.
CANTILEVER_FIRST_EIGENVALUE = 1.8751040687119611**2

NODE_DOF = 3  # u (axial), v (transverse), dv/dx (slope)

#: Spin-up time T (s) of the Kane et al. (1987) case.
KANE_SPINUP_TIME = 15.0


@dataclass(frozen=True)
class KaneBeam:
    """Beam and section data of the Kane, Ryan & Banerjee (1987) cantilever.

    Parameters
    ----------
    length : float
        Beam length L (m).
    axial_stiffness : float
        EA (N).
    bending_stiffness : float
        EI (N m^2), bending in the plane of rotation.
    mass_per_length : float
        rho*A (kg/m).
    shear_stiffness : float
        G*A*k_s (N), used only by the shear-deformable Exudyn beam; the value corresponds
        to aluminium (G = 26.3 GPa, A = 4e-4 m^2, k_s = 5/6) and makes shear negligible.
    """

    length: float = 10.0
    axial_stiffness: float = 2.8e7
    bending_stiffness: float = 1.4e4
    mass_per_length: float = 1.2
    shear_stiffness: float = 26.3e9 * 4e-4 * 5.0 / 6.0

    def __post_init__(self) -> None:
        for name in ("length", "axial_stiffness", "bending_stiffness", "mass_per_length",
                     "shear_stiffness"):
            value = getattr(self, name)
            if not value > 0:
                raise ValueError(f"KaneBeam: {name} must be positive, got {value!r}")


def kane_spinup(final_speed: float = 6.0, duration: float = KANE_SPINUP_TIME) -> SpeedProfile:
    """The smooth spin-up law of Kane et al. (1987) to ``final_speed`` (rad/s) in
    ``duration`` (s): :class:`rotormbs.profiles.SpeedProfile` of kind ``"smooth"``."""
    return SpeedProfile(kind="smooth", final_speed=final_speed, ramp_time=duration)


@dataclass(frozen=True)
class FloatingFrameMatrices:
    """Hub-frame matrices of the clamped beam (clamped node removed).

    Attributes
    ----------
    mass, stiffness, geometric_stiffness, coriolis : ndarray
        M (kg), K (N/m), K_g at unit speed (kg), A (kg, skew); the geometric stiffness
        at speed Omega is Omega^2 K_g.
    centrifugal_load, euler_load : ndarray
        f_c and f_J (kg m): load vectors multiplied by Omega^2 and -dOmega/dt.
    tip_transverse_index : int
        Index of the tip's transverse displacement v(L) in q.
    """

    mass: np.ndarray
    stiffness: np.ndarray
    geometric_stiffness: np.ndarray
    coriolis: np.ndarray
    centrifugal_load: np.ndarray
    euler_load: np.ndarray
    tip_transverse_index: int


def _element_shape_functions(xi: float, h: float) -> tuple[np.ndarray, ...]:
    """Axial and transverse shape functions of one element and their x-derivatives.

    Element DOF order [u0, v0, psi0, u1, v1, psi1]; xi in [0, 1], element length h (m).
    Returns N_u, N_u', N_v, N_v', N_v'' as 6-vectors.
    """
    n_u = np.array([1.0 - xi, 0, 0, xi, 0, 0])
    dn_u = np.array([-1.0, 0, 0, 1.0, 0, 0]) / h
    n_v = np.array([0, 1 - 3 * xi**2 + 2 * xi**3, h * (xi - 2 * xi**2 + xi**3),
                    0, 3 * xi**2 - 2 * xi**3, h * (-(xi**2) + xi**3)])
    dn_v = np.array([0, -6 * xi + 6 * xi**2, h * (1 - 4 * xi + 3 * xi**2),
                     0, 6 * xi - 6 * xi**2, h * (-2 * xi + 3 * xi**2)]) / h
    ddn_v = np.array([0, -6 + 12 * xi, h * (-4 + 6 * xi), 0, 6 - 12 * xi, h * (-2 + 6 * xi)]) / h**2
    return n_u, dn_u, n_v, dn_v, ddn_v


def assemble_floating_frame(beam: KaneBeam, n_elements: int) -> FloatingFrameMatrices:
    """Assemble the hub-frame matrices of the clamped beam (see the module docstring).

    Parameters
    ----------
    beam : KaneBeam
        Beam data.
    n_elements : int
        Number of equal elements along the beam.

    Returns
    -------
    FloatingFrameMatrices
        Matrices on the 3*n_elements free coordinates (node 0 clamped).
    """
    if n_elements < 1:
        raise ValueError(f"assemble_floating_frame: n_elements must be >= 1, got {n_elements}")
    n_dof = NODE_DOF * (n_elements + 1)
    mass = np.zeros((n_dof, n_dof))
    stiffness = np.zeros_like(mass)
    geometric = np.zeros_like(mass)
    coriolis = np.zeros_like(mass)
    f_centrifugal = np.zeros(n_dof)
    f_euler = np.zeros(n_dof)
    h = beam.length / n_elements
    rho_a = beam.mass_per_length
    gauss_xi, gauss_w = np.polynomial.legendre.leggauss(5)
    gauss_xi = 0.5 * (gauss_xi + 1.0)
    gauss_w = 0.5 * gauss_w * h
    for e in range(n_elements):
        dofs = slice(NODE_DOF * e, NODE_DOF * (e + 2))
        x0 = e * h
        for xi, w in zip(gauss_xi, gauss_w, strict=True):
            x = x0 + xi * h
            n_u, dn_u, n_v, dn_v, ddn_v = _element_shape_functions(xi, h)
            mass[dofs, dofs] += w * rho_a * (np.outer(n_u, n_u) + np.outer(n_v, n_v))
            stiffness[dofs, dofs] += w * (beam.axial_stiffness * np.outer(dn_u, dn_u)
                                          + beam.bending_stiffness * np.outer(ddn_v, ddn_v))
            # centrifugal tension per unit Omega^2: N(x)/Omega^2 = rho A (L^2 - x^2)/2
            tension = rho_a * 0.5 * (beam.length**2 - x**2)
            geometric[dofs, dofs] += w * tension * np.outer(dn_v, dn_v)
            # N^T J N with J = [[0, -1], [1, 0]]: axial row gets -v, transverse row gets +u
            coriolis[dofs, dofs] += w * rho_a * (np.outer(n_v, n_u) - np.outer(n_u, n_v))
            f_centrifugal[dofs] += w * rho_a * x * n_u
            f_euler[dofs] += w * rho_a * x * n_v
    free = slice(NODE_DOF, None)
    return FloatingFrameMatrices(
        mass=mass[free, free], stiffness=stiffness[free, free],
        geometric_stiffness=geometric[free, free], coriolis=coriolis[free, free],
        centrifugal_load=f_centrifugal[free], euler_load=f_euler[free],
        tip_transverse_index=n_dof - NODE_DOF - 2,
    )


def first_bending_frequency(beam: KaneBeam) -> float:
    """Non-rotating first bending frequency of the cantilever (rad/s).

    omega_1 = (beta_1 L)^2 sqrt(EI / (rho A L^4)) with (beta_1 L) = 1.875104
    (Euler-Bernoulli clamped-free beam).  For the Kane beam this is 3.7975 rad/s.
    """
    return CANTILEVER_FIRST_EIGENVALUE * math.sqrt(
        beam.bending_stiffness / (beam.mass_per_length * beam.length**4))


def floating_frame_frequencies(beam: KaneBeam, n_elements: int, speed: float,
                               geometric_stiffness: bool, n_modes: int = 3) -> np.ndarray:
    """Lowest squared-frequency eigenvalues omega^2 of the hub-frame stiffness (rad^2/s^2).

    Coriolis coupling is ignored (it couples the transverse modes only to the far stiffer
    axial ones); the sign of the first value tells whether the model is stable at constant
    ``speed`` (rad/s).
    """
    mats = assemble_floating_frame(beam, n_elements)
    k_eff = mats.stiffness - speed**2 * mats.mass
    if geometric_stiffness:
        k_eff = k_eff + speed**2 * mats.geometric_stiffness
    return eigh(k_eff, mats.mass, eigvals_only=True)[:n_modes]


@dataclass
class SpinupResult:
    """Time history of the tip deflection in the hub frame.

    Attributes
    ----------
    model : str
        Which model produced it.
    time : ndarray
        Time (s).
    tip_deflection : ndarray
        Tip displacement normal to the undeformed beam, in the plane of rotation,
        measured in the hub frame (m).
    profile : SpeedProfile
        Spin-up law used.
    n_elements : int
        Number of beam elements.
    step_size : float
        Time step (s) for the Exudyn model; 0 for adaptive integration.
    wall_time : float
        Run time (s).
    info : dict
        Solver details (steps, tolerances).
    """

    model: str
    time: np.ndarray
    tip_deflection: np.ndarray
    profile: SpeedProfile
    n_elements: int
    step_size: float
    wall_time: float
    info: dict = field(default_factory=dict)

    def value_at(self, t: float) -> float:
        """Tip deflection (m) at time ``t`` (s), linearly interpolated."""
        return float(np.interp(t, self.time, self.tip_deflection))

    def peak(self, t_end: float | None = None) -> tuple[float, float]:
        """Largest-magnitude tip deflection (m) up to ``t_end`` (s) and its time (s)."""
        mask = self.time <= (self.time[-1] if t_end is None else t_end) + 1e-12
        i = int(np.argmax(np.abs(self.tip_deflection[mask])))
        return float(self.tip_deflection[mask][i]), float(self.time[mask][i])

    def to_dict(self) -> dict:
        """Summary (peak, value at the end of spin-up) as plain numbers."""
        peak, t_peak = self.peak()
        return {"model": self.model, "final_speed_rad_s": self.profile.final_speed,
                "n_elements": self.n_elements, "step_size_s": self.step_size,
                "peak_tip_deflection_m": peak, "peak_time_s": t_peak,
                "tip_deflection_at_T_m": self.value_at(self.profile.end_of_ramp),
                "wall_time_s": self.wall_time, **self.info}


def simulate_floating_frame_spinup(beam: KaneBeam, profile: SpeedProfile, n_elements: int = 10,
                                   geometric_stiffness: bool = True, end_time: float = 20.0,
                                   n_modes: int | None = 16, output_step: float = 0.01,
                                   rtol: float = 1e-10, atol: float = 1e-12) -> SpinupResult:
    """Integrate the linear floating-frame model (b) or (c) through the spin-up.

    Parameters
    ----------
    beam : KaneBeam
        Beam data.
    profile : SpeedProfile
        Hub spin-up law.
    n_elements : int
        Number of Hermite/linear elements.
    geometric_stiffness : bool
        True: model (c) with Omega^2 K_g; False: model (b), the conventional model.
    end_time : float
        Simulated time (s).
    n_modes : int or None
        Number of mass-normalised non-rotating modes of (K, M) kept as coordinates, which
        removes the stiff axial element modes so that an explicit 8th-order Runge-Kutta
        (DOP853) can be used; None keeps all FE coordinates and integrates with Radau
        (the stiff axial DOF then make it very slow beyond a few elements).
    output_step : float
        Output sampling interval (s).
    rtol, atol : float
        Integrator tolerances.

    Returns
    -------
    SpinupResult
        Tip deflection v(L, t) (m) in the hub frame.
    """
    mats = assemble_floating_frame(beam, n_elements)
    n_fe = mats.mass.shape[0]
    if n_modes is None or n_modes >= n_fe:
        basis = np.eye(n_fe)
        mass_factor = cho_factor(mats.mass)

        def inv_mass(a: np.ndarray) -> np.ndarray:
            return cho_solve(mass_factor, a)
        method = "Radau"
    else:
        _, basis = eigh(mats.stiffness, mats.mass, subset_by_index=[0, n_modes - 1])

        def inv_mass(a: np.ndarray) -> np.ndarray:  # modes are mass-normalised
            return a
        method = "DOP853"

    def project(matrix: np.ndarray) -> np.ndarray:
        return basis.T @ matrix @ basis if basis.shape[1] < n_fe else matrix

    def project_load(vector: np.ndarray) -> np.ndarray:
        return basis.T @ vector if basis.shape[1] < n_fe else vector

    minv_k = inv_mass(project(mats.stiffness))
    minv_kg = inv_mass(project(mats.geometric_stiffness)) if geometric_stiffness else 0.0
    minv_a = inv_mass(project(mats.coriolis))
    minv_fc = inv_mass(project_load(mats.centrifugal_load))
    minv_fj = inv_mass(project_load(mats.euler_load))
    n = minv_k.shape[0]
    identity = np.eye(n)
    tip_row = basis[mats.tip_transverse_index]

    def system_matrix(t: float) -> np.ndarray:
        omega, omega_dot = profile.speed(t), profile.acceleration(t)
        stiff = minv_k + omega**2 * (minv_kg - identity) + omega_dot * minv_a
        return np.block([[np.zeros((n, n)), identity], [-stiff, -2.0 * omega * minv_a]])

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        omega, omega_dot = profile.speed(t), profile.acceleration(t)
        q, q_dot = y[:n], y[n:]
        q_ddot = (omega**2 * (minv_fc + q - minv_kg @ q if geometric_stiffness
                              else minv_fc + q)
                  - omega_dot * (minv_fj + minv_a @ q) - minv_k @ q
                  - 2.0 * omega * (minv_a @ q_dot))
        return np.concatenate([q_dot, q_ddot])

    t_eval = np.arange(0.0, end_time + 0.5 * output_step, output_step)
    t_eval = t_eval[t_eval <= end_time]
    options = {"jac": lambda t, y: system_matrix(t)} if method == "Radau" else {}
    start = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, end_time), np.zeros(2 * n), method=method, t_eval=t_eval,
                    rtol=rtol, atol=atol, **options)
    wall = time.perf_counter() - start
    if sol.status < 0:
        raise RuntimeError(f"simulate_floating_frame_spinup: integration failed: {sol.message}")
    name = "linear floating frame + geometric stiffness" if geometric_stiffness else \
        "linear floating frame (no geometric stiffness)"
    return SpinupResult(model=name, time=sol.t, tip_deflection=tip_row @ sol.y[:n],
                        profile=profile, n_elements=n_elements, step_size=0.0, wall_time=wall,
                        info={"method": method, "coordinates": n, "rtol": rtol, "atol": atol,
                              "n_rhs_evaluations": int(sol.nfev)})
