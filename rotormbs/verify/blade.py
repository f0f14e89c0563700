r"""Flapwise frequencies of a rotating cantilever blade: nonlinear Exudyn beam vs tables.

Source: Wright, Smith, Thresher & Wang (1982), J. Appl. Mech. 49:197, as tabulated by
Bir (2009), AIAA-2009-1035, Table 3a (REFERENCES.md).  A uniform Euler-Bernoulli
cantilever, L = 31.623 m, m = 100 kg/m, EI = 1e8 N m^2, is clamped at radius 0 to a hub
spinning at Omega about an axis normal to the beam; sqrt(EI/(m L^4)) = 1 1/s, so the
dimensionless speed gamma equals Omega in rad/s and the dimensionless flap frequencies
equal rad/s.  REFERENCES.md quotes gamma = 0..5; for gamma = 6..12 the reference here is
the Chebyshev collocation of the strong form (``tests/test_blade.py``,
``_chebyshev_flap_frequencies``, converged to 1e-7), which reproduces the printed table
for gamma = 0..5 within 1e-3 rad/s.  Those values are marked ``"collocation"`` in every
output, the printed ones ``"Wright 1982"``.

Three sides are compared at each speed:

- the nonlinear Exudyn model (:func:`simulate_exudyn_blade`): ``ObjectBeamGeometricallyExact``
  elements on ``NodeRigidBodyEP`` nodes, root clamped by a ``GenericJoint`` to a hub whose
  rotation is prescribed (smooth spin-up to Omega, then held), a short flapwise force pulse
  at the tip, and a matrix-pencil fit (:func:`rotormbs.identify.matrix_pencil`) of the
  free flap response.  The flap direction is the spin axis z, which the hub's rotation
  leaves fixed, so the inertial z coordinate is the flap displacement in the hub frame;
- the linear centrifugal-stiffness model (:func:`linear_flap_frequencies`):
  :func:`rotormbs.linear.blade.assemble_blade` with (K + Omega^2 K_c) q = omega^2 M q;
- the reference table (:data:`WRIGHT_TABLE`, :data:`COLLOCATION_TABLE`).

The Exudyn beam is shear deformable and extensible; its section makes both effects
negligible for the Euler-Bernoulli reference: EA = GA = 1e11 N (so EI/(GA L^2) = 1e-6 and
the centrifugal root strain is < 1e-4 at Omega = 12 rad/s) and rotary inertia
rho I = m EI/EA = 0.1 kg m (r^2/L^2 = 1e-6).  The element interpolates linearly, so its
frequencies converge at second order in the element length (measured by
:func:`mesh_convergence`: orders 1.9-2.2 over 8-32 elements).  The error is positive and
largest in flap-2: +0.94 % with 16 elements at rest, +0.41 % with 24, +0.22 % with 32
(docs/notes/geometric_stiffness.md), so 24 elements are used for the 1 % target.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "WRIGHT_TABLE",
    "COLLOCATION_TABLE",
    "WrightBlade",
    "BladeFrequencies",
    "reference_frequencies",
    "linear_flap_frequencies",
    "simulate_exudyn_blade",
    "identify_flap_frequencies",
    "blade_frequency_sweep",
    "mesh_convergence",
]

#: Wright et al. (1982) via Bir (2009) Table 3a: gamma (= Omega, rad/s) ->
#: (flap-1, flap-2) (rad/s), as quoted in REFERENCES.md.
WRIGHT_TABLE: dict[int, tuple[float, float]] = {
    0: (3.516, 22.035),
    1: (3.682, 22.181),
    2: (4.137, 22.615),
    3: (4.797, 23.320),
    4: (5.585, 24.273),
    5: (6.450, 25.446),
}

#: gamma = 6..12 (rad/s): Chebyshev collocation of the strong form (tests/test_blade.py),
#: not the printed table; (flap-1, flap-2) in rad/s.  The collocation with 40 points gives
#: flap-2 lower by up to 1.7e-4 rad/s (gamma = 11: 35.5888, 12: 37.6029; 5e-6 relative),
#: far below the 1 % target.
COLLOCATION_TABLE: dict[int, tuple[float, float]] = {
    6: (7.3603, 26.8089),
    7: (8.2996, 28.3339),
    8: (9.2568, 29.9952),
    9: (10.2257, 31.7704),
    10: (11.2023, 33.6402),
    11: (12.1843, 35.5889),
    12: (13.1702, 37.6031),
}


def reference_frequencies(speed: float) -> tuple[np.ndarray, str]:
    """Reference flap-1, flap-2 (rad/s) at integer ``speed`` gamma (rad/s) and its source.

    Returns the printed table for gamma = 0..5 (``"Wright 1982"``) and the collocation
    values for 6..12 (``"collocation"``).
    """
    key = int(round(speed))
    if abs(speed - key) > 1e-12 or not 0 <= key <= 12:
        raise ValueError(f"reference_frequencies: speed must be an integer 0..12 rad/s, "
                         f"got {speed!r}")
    if key in WRIGHT_TABLE:
        return np.array(WRIGHT_TABLE[key]), "Wright 1982"
    return np.array(COLLOCATION_TABLE[key]), "collocation"


@dataclass(frozen=True)
class WrightBlade:
    """Beam data of the Wright et al. (1982) rotating cantilever.

    Parameters
    ----------
    length : float
        L (m).
    mass_per_length : float
        m = rho A (kg/m).
    bending_stiffness : float
        EI (N m^2), the same in flap and lag.
    axial_stiffness, shear_stiffness : float
        EA and GA (N) of the Exudyn beam, large so that stretch and shear are negligible
        (module docstring); the reference beam is inextensible Euler-Bernoulli.
    """

    length: float = 31.623
    mass_per_length: float = 100.0
    bending_stiffness: float = 1e8
    axial_stiffness: float = 1e11
    shear_stiffness: float = 1e11

    def __post_init__(self) -> None:
        for name in ("length", "mass_per_length", "bending_stiffness", "axial_stiffness",
                     "shear_stiffness"):
            value = getattr(self, name)
            if not value > 0:
                raise ValueError(f"WrightBlade: {name} must be positive, got {value!r}")


def linear_flap_frequencies(speed: float, n_elements: int = 40, n_modes: int = 2,
                            blade: WrightBlade | None = None) -> np.ndarray:
    """Flap frequencies (rad/s) of the linear centrifugal-stiffness model at ``speed`` (rad/s).

    Hermite elements of :func:`rotormbs.linear.blade.assemble_blade`, root clamped at
    radius 0; (K + Omega^2 K_c) q = omega^2 M q.  40 elements agree with the collocation to
    1e-5 (tests/test_blade.py).
    """
    from scipy.linalg import eigh

    from rotormbs.linear.blade import assemble_blade

    blade = WrightBlade() if blade is None else blade
    # only the products rho*A and E*I enter; split them with an arbitrary modulus
    modulus = 1e11
    matrices = assemble_blade(n_elements, 0.0, blade.length, area=blade.mass_per_length / 1e3,
                              second_moment=blade.bending_stiffness / modulus,
                              youngs_modulus=modulus, density=1e3, bending="flap")
    values = eigh(matrices.stiffness_at(speed), matrices.mass, eigvals_only=True,
                  subset_by_index=[0, n_modes - 1])
    return np.sqrt(values)


@dataclass
class BladeFrequencies:
    """Flap response of the Exudyn blade at one speed and its identified frequencies.

    Attributes
    ----------
    speed : float
        Hub speed Omega (rad/s) during the record.
    n_elements : int
        Number of geometrically exact beam elements.
    step_size : float
        Time step (s).
    time : ndarray
        Sample times of the free record (s), starting after the pulse.
    flap : ndarray
        Flap (z) displacement (m) of the recorded nodes, one column per node.
    node_radii : ndarray
        Undeformed radii of the recorded nodes (m).
    frequencies : ndarray
        Identified flap frequencies, lowest first (rad/s).
    growth_rates : ndarray
        Real parts of the identified poles (1/s), same order.
    wall_time : float
        Exudyn integration time (s).
    info : dict
        Solver details (steps, Newton iterations, lag amplitude).
    """

    speed: float
    n_elements: int
    step_size: float
    time: np.ndarray
    flap: np.ndarray
    node_radii: np.ndarray
    frequencies: np.ndarray = field(default_factory=lambda: np.zeros(0))
    growth_rates: np.ndarray = field(default_factory=lambda: np.zeros(0))
    wall_time: float = 0.0
    info: dict = field(default_factory=dict)


def identify_flap_frequencies(time_s: np.ndarray, signals: np.ndarray, n_modes: int = 2,
                              order: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """Lowest ``n_modes`` flap frequencies (rad/s) and growth rates (1/s) of a free record.

    Multichannel matrix pencil (:func:`rotormbs.identify.matrix_pencil`) on the real
    displacement signals with ``order`` complex poles (conjugate pairs, so order/2
    oscillating modes: the higher modes excited by the pulse get their own poles instead of
    biasing the two that are compared).  Of the poles with Im > 0 and |Re| < 0.05 Im, the
    ``n_modes`` with the largest amplitudes are returned, lowest frequency first.
    """
    from rotormbs.identify import matrix_pencil

    signals = np.atleast_2d(np.asarray(signals, dtype=float).T).T
    dt = float(np.mean(np.diff(time_s)))
    # scale channels to equal weight so a small mid-span signal still counts
    scaled = signals / np.maximum(np.abs(signals).max(axis=0), 1e-300)
    fit = matrix_pencil(scaled - scaled.mean(axis=0), dt, order)
    poles = fit.poles  # strongest first
    keep = (poles.imag > 1e-6) & (np.abs(poles.real) < 0.05 * poles.imag)
    # the strongest lightly damped poles are the modes; weaker ones fit the rest
    poles = poles[keep][:n_modes]
    poles = poles[np.argsort(poles.imag)]
    return poles.imag, poles.real


def simulate_exudyn_blade(speed: float, n_elements: int = 16, step_size: float = 2e-3,
                          spinup_time: float | None = None, settle_time: float = 0.5,
                          record_time: float = 6.0, pulse_duration: float = 0.04,
                          pulse_impulse: float = 20.0, spectral_radius: float = 0.9,
                          output_step: float = 0.01, blade: WrightBlade | None = None,
                          n_modes: int = 2, order: int = 8,
                          absolute_tolerance: float = 1e-2) -> BladeFrequencies:
    """Nonlinear blade in Exudyn: spin up, hold, flap pulse, identify (rad/s).

    The hub is a rigid body on a ``NodeRigidBodyRxyz`` node whose six coordinates are set
    by ``CoordinateConstraint``s, the rotation about z following the smooth spin-up law
    (:class:`rotormbs.profiles.SpeedProfile` of kind ``"smooth"``, final speed ``speed``,
    duration ``spinup_time``) and then Omega t (an Rxyz node is safe because its motion is fully
    prescribed).  The beam (:class:`WrightBlade`, ``n_elements`` GE elements on EP nodes)
    lies along x and is clamped to the hub at radius 0 by a ``GenericJoint`` on all six
    axes.  After ``settle_time`` at constant speed a half-sine force pulse along z (total
    ``pulse_impulse`` N s over ``pulse_duration`` s) hits the tip; the flap (z)
    displacements of the tip and of the node nearest mid-span are then recorded for
    ``record_time`` and fitted by :func:`identify_flap_frequencies`.

    The spin-up bends the blade only in the plane of rotation (lag); by symmetry of the
    section it does not excite flap, so the record is the pulse's free response.

    Parameters
    ----------
    speed : float
        Final hub speed Omega (rad/s); 0 skips the spin-up.
    n_elements : int
        Number of beam elements.
    step_size : float
        Generalised-alpha time step (s).
    spinup_time, settle_time, record_time : float
        Durations (s) of the spin-up, of the hold before the pulse and of the free record.
        The default spin-up time, 10 s (several lag periods), keeps the residual lag
        (in-plane) vibration small: a 5 s spin-up to 12 rad/s left 1.1 m at the tip and
        shifted the flap frequencies by 4e-4, and a 2.5 s spin-up to 3 rad/s modulated the
        flap response with the lag vibration (side bands at flap +- lag frequency).
    pulse_duration : float
        Length of the half-sine tip force (s).
    pulse_impulse : float
        Time integral of the tip force (N s); 20 N s gives a flap tip amplitude of about
        1 cm at rest (3e-4 L, linear range).
    spectral_radius : float
        Generalised-alpha spectral radius at infinity.
    output_step : float
        Sampling interval of the record (s).
    blade : WrightBlade or None
        Beam data (default: Wright et al. 1982).
    n_modes, order : int
        Frequencies returned and matrix-pencil order (:func:`identify_flap_frequencies`).
    absolute_tolerance : float
        Newton absolute tolerance (N).  The axial stiffness EA/h ~ 1e10 N/m turns round-off
        in the positions into residual noise of ~1e-4 N, so the field notes' 1e-4 makes
        Newton iterate on noise (5-14 iterations per step instead of 2-3).

    Returns
    -------
    BladeFrequencies
    """
    import exudyn as exu
    from exudyn import itemInterface as items

    from rotormbs.mbs.settings import simulation_settings
    from rotormbs.profiles import SpeedProfile
    from rotormbs.verify.kane import add_spinning_cantilever

    if n_elements < 2:
        raise ValueError(f"simulate_exudyn_blade: n_elements must be >= 2, got {n_elements}")
    blade = WrightBlade() if blade is None else blade
    if spinup_time is None:
        spinup_time = 10.0
    spinup = SpeedProfile(kind="smooth", final_speed=speed, ramp_time=spinup_time)
    start_hold = spinup_time if speed > 0 else 0.0
    pulse_start = start_hold + settle_time
    record_start = pulse_start + pulse_duration
    end_time = record_start + record_time

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    nodes = add_spinning_cantilever(mbs, blade, n_elements,
                                    spinup.angle if speed > 0 else None)

    peak_force = 0.5 * math.pi * pulse_impulse / pulse_duration

    def tip_force(mbs_, t, load_vector):
        if pulse_start <= t <= record_start:
            return [0.0, 0.0, peak_force * math.sin(math.pi * (t - pulse_start)
                                                    / pulse_duration)]
        return [0.0, 0.0, 0.0]

    tip_marker = mbs.AddMarker(items.MarkerNodePosition(nodeNumber=nodes[-1]))
    mbs.AddLoad(items.LoadForceVector(markerNumber=tip_marker, loadVector=[0.0, 0.0, 0.0],
                                      loadVectorUserFunction=tip_force))
    recorded = [n_elements // 2, n_elements]
    sensors = [mbs.AddSensor(items.SensorNode(nodeNumber=nodes[i], storeInternal=True,
                                              outputVariableType=exu.OutputVariableType.Position))
               for i in recorded]
    mbs.Assemble()

    # full Newton: fewer iterations per step than modified Newton on a spinning beam
    settings = simulation_settings(end_time, step_size, spectral_radius=spectral_radius,
                                   relative_tolerance=1e-6,
                                   absolute_tolerance=absolute_tolerance,
                                   modified_newton=False, sparse_solver=True,
                                   sensor_period=output_step)

    start = time.perf_counter()
    success = mbs.SolveDynamic(settings)
    wall = time.perf_counter() - start
    if not success:
        raise RuntimeError(f"simulate_exudyn_blade: Exudyn time integration failed at "
                           f"Omega = {speed} rad/s, {n_elements} elements")
    data = [mbs.GetSensorStoredData(s) for s in sensors]
    t = data[0][:, 0]
    window = t >= record_start - 1e-9
    flap = np.column_stack([d[window, 3] for d in data])
    tip = data[-1]
    theta = np.array([spinup.angle(ti) if speed > 0 else 0.0 for ti in tip[window, 0]])
    # lag: tip displacement along the hub's y axis, a check that the hold is quiet
    lag = -np.sin(theta) * tip[window, 1] + np.cos(theta) * tip[window, 2]
    solver = mbs.sys["dynamicSolver"]
    steps = int(settings.timeIntegration.numberOfSteps)
    info = {"steps": steps, "newton_iterations_per_step":
            float(solver.it.newtonStepsCount) / steps,
            "steps_per_second": steps / wall,
            "flap_tip_amplitude_m": float(np.abs(flap[:, -1]).max()),
            "lag_tip_amplitude_m": float(np.abs(lag - lag.mean()).max()),
            "end_time_s": end_time}
    result = BladeFrequencies(speed=speed, n_elements=n_elements, step_size=step_size,
                              time=t[window] - t[window][0], flap=flap,
                              node_radii=np.array(recorded) * (blade.length / n_elements),
                              wall_time=wall, info=info)
    result.frequencies, result.growth_rates = identify_flap_frequencies(
        result.time, result.flap, n_modes=n_modes, order=order)
    return result


def blade_frequency_sweep(speeds=tuple(range(13)), n_elements: int = 16,
                          step_size: float = 2e-3, record_time: float = 6.0,
                          spinup_time: float | None = None, progress=None) -> list[dict]:
    """Exudyn vs linear model vs reference at each speed (rad/s), one dict per speed.

    Each row has the identified and linear frequencies (rad/s), the reference and its
    source, the relative errors of the identified values against the reference and the
    linear model, and the wall time (s).  ``progress(text)`` is called after each speed.
    """
    rows = []
    for speed in speeds:
        speed = float(speed)
        result = simulate_exudyn_blade(speed, n_elements, step_size=step_size,
                                       record_time=record_time, spinup_time=spinup_time)
        reference, source = reference_frequencies(speed)
        linear = linear_flap_frequencies(speed)
        identified = result.frequencies
        row = {"speed_rad_s": speed, "n_elements": n_elements, "step_size_s": step_size,
               "identified_rad_s": identified.tolist(),
               "identified_growth_rate_1_s": result.growth_rates.tolist(),
               "linear_rad_s": linear.tolist(), "reference_rad_s": reference.tolist(),
               "reference_source": source,
               "error_vs_reference": (identified / reference - 1.0).tolist()
               if identified.size == 2 else None,
               "error_vs_linear": (identified / linear - 1.0).tolist()
               if identified.size == 2 else None,
               "linear_vs_reference": (linear / reference - 1.0).tolist(),
               "wall_time_s": result.wall_time, **result.info}
        rows.append(row)
        if progress is not None:
            progress(f"blade Omega = {speed:g} rad/s: {identified.round(4).tolist()} rad/s "
                     f"({result.wall_time:.1f} s)")
    return rows


def mesh_convergence(speed: float, element_counts=(4, 8, 16, 32), step_size: float = 2e-3,
                     record_time: float = 6.0, spinup_time: float | None = None,
                     progress=None) -> dict:
    """Identified flap frequencies (rad/s) against the number of elements at one speed.

    Returns the counts, frequencies, errors against the linear 40-element model and the
    observed convergence rate p of each mode (error ~ n^-p, fitted over the counts).
    """
    linear = linear_flap_frequencies(speed)
    frequencies, walls = [], []
    for n in element_counts:
        result = simulate_exudyn_blade(speed, n, step_size=step_size, record_time=record_time,
                                       spinup_time=spinup_time)
        frequencies.append(result.frequencies)
        walls.append(result.wall_time)
        if progress is not None:
            progress(f"blade mesh {n} elements, Omega = {speed:g} rad/s: "
                     f"{result.frequencies.round(4).tolist()} rad/s ({result.wall_time:.1f} s)")
    frequencies = np.array(frequencies)
    errors = frequencies / linear - 1.0
    rates = [float(-np.polyfit(np.log(element_counts), np.log(np.abs(errors[:, k])), 1)[0])
             for k in range(errors.shape[1])]
    return {"speed_rad_s": speed, "element_counts": list(element_counts),
            "step_size_s": step_size, "identified_rad_s": frequencies.tolist(),
            "linear_rad_s": linear.tolist(), "error_vs_linear": errors.tolist(),
            "convergence_rate": rates, "wall_time_s": walls}
