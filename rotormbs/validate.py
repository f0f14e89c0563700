r"""Cross-validation: the same quantities from the linear model and the Exudyn model.

Checks (each with error, tolerance and verdict):

- **standstill frequencies**: the linear model's natural frequencies at rest against the
  eigenvalues of the multibody system linearised at rest (Exudyn ``ComputeODE2Eigenvalues``;
  at rest the linearisation has no frame mixing);
- **Campbell at speed**: the linear Campbell frequencies, forward and backward, against
  poles identified from kicked constant-speed transients of the nonlinear model: a short
  half-sine force pulse, then a matrix-pencil fit of :math:`r = x + i y` at all recorded
  stations, whose sign of :math:`\operatorname{Im}\lambda` gives the whirl direction
  (:mod:`rotormbs.identify`). Identification from transients is the reliable multibody-side
  Campbell (DESIGN.md field notes: a snapshot linearisation of a spinning beam or FFRF body
  mixes frames);
- **higher modes at speed** (bladed rotors, every speed above rest): bending and blade-row
  modes up to three times the top speed against poles identified from a short kicked
  transient, every pole above the fit's residual taken, closest pairs matched first;
- **run-up peak vs critical speed**: constant-acceleration run-ups through the first forward
  critical speed at two dimensionless sweep rates :math:`a = \dot\Omega/\omega_c^2` (1e-3) and
  :math:`a/4`. The peak lags the steady-state peak by about :math:`c\sqrt a` (Lewis 1932;
  Markert & Seidler 2001, Meccanica 36:49), so ``2 peak(a/4) - peak(a)`` extrapolates to zero
  sweep rate; that value must lie within 2 % of the speed of the linear model's steady
  unbalance-response peak, which (third check) is the critical speed for light damping.
  The slower rate's own peak is reported with its rate.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from .errors import AnalysisError
from .identify import matrix_pencil
from .model import RotorModel
from .profiles import SpeedProfile
from .units import rad_s_to_rpm


@dataclass(frozen=True)
class Check:
    """One comparison: the same quantity from both models."""

    name: str
    quantity: str
    linear: float
    multibody: float
    error: float
    tolerance: float
    passed: bool

    @classmethod
    def relative(cls, name, quantity, linear, multibody, tolerance) -> Check:
        error = abs(multibody - linear) / abs(linear) if linear else abs(multibody)
        return cls(name, quantity, float(linear), float(multibody), float(error),
                   float(tolerance), bool(error <= tolerance))


def conservative(model: RotorModel) -> RotorModel:
    """The model without damping: bearing damping zero, AMBs reduced to their position
    stiffness k_s + k_i K_p (no derivative term, hence no filter)."""
    bearings = []
    for bearing in model.bearings:
        law = bearing.amb
        if law is not None:
            law = replace(law, kd=0.0, derivative_filter_time_constant=0.0)
        bearings.append(replace(bearing, cxx=0.0, cyy=0.0, cxy=0.0, cyx=0.0, amb=law))
    return replace(model, bearings=tuple(bearings))


def standstill_checks(model: RotorModel, n_modes: int = 6, tolerance: float = 0.01,
                      options=None, max_frequency: float | None = None):
    """Undamped natural frequencies at rest: the linear model's against the multibody
    system's (``ComputeODE2Eigenvalues`` uses mass and stiffness only), for the modes
    below ``max_frequency`` (rad/s; the first pair always). The damped behaviour is
    compared by the Campbell checks (identified from transients, 0 rpm included)."""
    from .linear.modal import modal
    from .mbs.rotor import build_multibody

    linear = modal(conservative(model), 0.0, n_modes=n_modes).natural_frequency_rad_s
    rotor = build_multibody(model, SpeedProfile(kind="ramp", final_speed=0.0, ramp_time=1.0),
                            options=options)
    rotor.mbs.Assemble()
    values, _ = rotor.mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=False,
                                                 useAbsoluteValues=True)
    multibody = np.sqrt(np.abs(values))
    checks = []
    if max_frequency is not None:
        linear = linear[(linear <= max_frequency) | (np.arange(len(linear)) < 2)]
    for k, w in enumerate(linear, start=1):
        nearest = multibody[np.argmin(np.abs(multibody - w))]
        checks.append(Check.relative(f"standstill mode {k}", "natural frequency (rad/s)",
                                     w, nearest, tolerance))
    return checks


def _require_complete(result, what: str) -> None:
    if not result.complete:
        raise AnalysisError(f"validation: the {what} stopped at t = {result.end_time:.4g} s "
                            f"({result.message})")


def _kick(station: float, impulse: float, duration: float):
    """Setup for :func:`simulate_runup`: a half-sine x force pulse at ``station``."""

    def setup(rotor):
        import exudyn.utilities as ut

        markers = getattr(rotor, "station_markers", {})
        if station in markers:
            marker = markers[station]
        else:
            marker = rotor.mbs.AddMarker(ut.MarkerNodePosition(
                nodeNumber=rotor.station_nodes[station]))
        load = rotor.mbs.AddLoad(ut.LoadForceVector(markerNumber=marker,
                                                    loadVector=[0.0, 0.0, 0.0]))
        peak = impulse * math.pi / (2.0 * duration)

        def hook(mbs, t):
            force = peak * math.sin(math.pi * t / duration) if t < duration else 0.0
            mbs.SetLoadParameter(load, "loadVector", [force, 0.0, 0.0])

        return hook

    return setup


def _generic_station(model: RotorModel) -> float:
    return round(0.37 * model.length, 6)


def identify_at_speed(model: RotorModel, speed: float, top_frequency: float, record: float,
                      station: float, step: float, options=None, progress: bool = False):
    """Kicked constant-speed transient; poles of r = x + i y (1/s), strongest first.

    The pulse (a quarter period of ``top_frequency`` long) excites the modes below it; every
    lateral mode below the sampling Nyquist frequency gets a pole pair in the fit so that
    none of them leaks into the others.
    """
    from .linear.modal import modal
    from .mbs.runup import IntegratorSettings, simulate_runup

    pulse = 1.0 / (4.0 * top_frequency / (2 * math.pi))
    mass = sum(s.material.rho * s.area * s.length for s in model.shaft) + sum(
        d.mass for d in model.disks)
    # Free vibration only: an unbalance would add its synchronous orbit (a pole at +speed).
    model = replace(model, unbalances=())
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(model, profile, record + 2 * pulse, IntegratorSettings(step=step),
                            progress=progress, setup=_kick(station, 1e-3 * mass, pulse),
                            stations=(station,), options=options)
    _require_complete(result, "kicked transient")
    keep = result.time > 2 * pulse
    signal = (result.x + 1j * result.y)[keep]
    nyquist = math.pi / step
    below = modal(model, speed, n_modes=60).damped_frequency_rad_s < nyquist
    order = min(2 * int(np.sum(below)) + 6, len(signal) // 4)
    return matrix_pencil(signal, step, order=order)


def campbell_diagram(model: RotorModel, speeds, n_modes: int):
    """The linear Campbell diagram the Campbell checks compare with (a single speed gets a
    second one 1 rad/s above it)."""
    from .linear.campbell import campbell

    speeds = np.asarray(speeds, dtype=float)
    return campbell(model, speeds if len(speeds) > 1 else np.r_[speeds, speeds + 1.0],
                    n_modes=n_modes)


def campbell_checks(model: RotorModel, speeds, n_modes: int = 4, tolerance: float = 0.01,
                    record: float | None = None, step: float | None = None, options=None,
                    max_frequency: float | None = None, progress: bool = False):
    """Linear Campbell vs identified whirl frequencies at each speed, for the tracked modes
    below ``max_frequency`` (rad/s) at the first speed (the first pair always)."""
    speeds = np.asarray(speeds, dtype=float)
    diagram = campbell_diagram(model, speeds, n_modes)
    if max_frequency is not None:
        first = diagram.damped_frequency_rad_s[0]
        n_modes = max(2, int(np.sum(first <= max_frequency)))
    top = float(np.max(diagram.damped_frequency_rad_s[: len(speeds), :n_modes])) * 1.3
    lowest = float(np.min(diagram.damped_frequency_rad_s[: len(speeds), :n_modes]))
    record = record or 12 * 2 * math.pi / lowest
    step = step or min(2 * math.pi / top / 40, 2 * math.pi / max(speeds.max(), 1.0) / 40)
    # A generic point (not a disk, not mid-span) is a node of no low mode, so the kick
    # excites them all; the mesher puts a node there.
    station = _generic_station(model)
    checks, overlay = [], []
    for i, speed in enumerate(speeds):
        fit = identify_at_speed(model, float(speed), top, record, station, step, options,
                                progress)
        strength = np.linalg.norm(fit.amplitudes, axis=1)
        strong = strength > 1e-3 * strength.max()
        found = fit.frequency_rad_s[strong]
        overlay.append((float(speed), found.tolist()))
        for k in range(n_modes):
            w_lin = diagram.damped_frequency_rad_s[i, k]
            whirl = diagram.whirl[i][k]
            if whirl == "mixed":
                continue
            target = w_lin if whirl == "forward" else -w_lin
            candidates = found[np.sign(found) == np.sign(target)]
            if not len(candidates):
                w_mb = float("nan")
            else:
                w_mb = abs(float(candidates[np.argmin(np.abs(candidates - target))]))
            check = Check.relative(
                f"Campbell mode {k + 1} ({whirl}) at {rad_s_to_rpm(speed):.0f} rpm",
                "damped natural frequency (rad/s)", w_lin, w_mb, tolerance)
            if not math.isfinite(w_mb):
                check = Check(check.name, check.quantity, check.linear, w_mb, float("inf"),
                              tolerance, False)
            checks.append(check)
    return checks, diagram, overlay


def high_mode_checks(model: RotorModel, speed: float, low: float, high: float,
                     station: float | None = None, record: float = 0.03,
                     tolerance: float = 0.01, options=None, progress: bool = False):
    """Every linear mode with a damped frequency in [low, high] (rad/s) at ``speed`` against
    the nearest pole of the same whirl identified from a kicked transient of the
    nonlinear model (each pole matched once).

    For bladed rotors these are the bending and blade-row modes, whose centrifugal
    stiffening comes from a matrix in the linear model and from the nonlinear strain of
    the beams in the multibody one. The pulse excites up to ``high``; the record (s) holds
    many periods of these modes, not of the low ones, which the fit still carries as poles.
    Returns the checks and the identified frequencies (rad/s, signed by whirl).
    """
    from .linear.modal import modal

    station = float(station if station is not None else
                    (model.joints[0].shaft_position if model.joints else
                     _generic_station(model)))
    top = 1.05 * high
    step = min(2 * math.pi / top / 40, 2 * math.pi / max(speed, 1.0) / 40)
    fit = identify_at_speed(model, speed, top, record, station, step, options, progress)
    # A weakly observed blade-row mode can be 1e-4 of the AMB modes' amplitude and still be
    # resolved: keep every pole well above the fit's residual (spurious poles of the fit
    # lie below it).
    strength = np.linalg.norm(fit.amplitudes, axis=1)
    found = fit.frequency_rad_s[strength > 10.0 * fit.residual]
    modes = modal(model, speed, 60)
    targets = [(w, whirl) for w, whirl, zeta in zip(
        modes.damped_frequency_rad_s, modes.whirl, modes.damping_ratio, strict=True)
        if low <= w <= high and whirl != "mixed" and zeta <= 0.5]
    matched = _match_poles([w if whirl == "forward" else -w for w, whirl in targets], found)
    checks = []
    for (w, whirl), pole in zip(targets, matched, strict=True):
        name = (f"mode at {w / (2 * math.pi):.0f} Hz ({whirl}) at "
                f"{rad_s_to_rpm(speed):.0f} rpm")
        if pole is None:
            checks.append(Check(name, "damped natural frequency (rad/s)", float(w),
                                float("nan"), float("inf"), tolerance, False))
        else:
            checks.append(Check.relative(name, "damped natural frequency (rad/s)", w,
                                         abs(pole), tolerance))
    return checks, fit.frequency_rad_s


def _match_poles(targets, found) -> list:
    """Each signed target frequency paired with one identified pole of the same sign, the
    closest pairs (relative distance) first, each pole used once; None where none is left.

    Closest-first keeps one missing pole from shifting every later mode onto its
    neighbour's pole, as matching the modes in frequency order would.
    """
    pairs = sorted((abs(f - t) / abs(t), i, j) for i, t in enumerate(targets)
                   for j, f in enumerate(found) if np.sign(f) == np.sign(t))
    matched, used = [None] * len(targets), set()
    for _, i, j in pairs:
        if matched[i] is None and j not in used:
            matched[i] = float(found[j])
            used.add(j)
    return matched


def frf_checks(model: RotorModel, speed: float, station: float | None = None,
               record: float | None = None, step: float | None = None,
               frequency_tolerance: float = 0.01, magnitude_tolerance: float = 0.10,
               options=None, progress: bool = False):
    r"""FRF x/x at a station from a kicked transient of the nonlinear model vs the linear one.

    The response to a half-sine force pulse and the pulse itself are both multiplied by
    :math:`e^{-\sigma t}` (so the record need not decay, an undamped rotor included) and
    Fourier transformed; their ratio is then exactly the transfer function on the line
    :math:`s = \sigma + i\omega` (the exponential window shifts the Laplace variable), which
    the linear model evaluates from its modes. Peaks (local maxima above 5 % of the
    largest) are compared in frequency and magnitude, and the phase at each peak.
    """
    from .linear.assembly import assemble
    from .linear.modal import modal
    from .linear.response import transfer_function
    from .mbs.runup import IntegratorSettings, simulate_runup

    station = float(station if station is not None else
                    (model.disks[0].position if model.disks else _generic_station(model)))
    modes = modal(model, speed, 8)
    # the record must resolve the lowest mode that rings (not a nearly critically damped
    # precession of an AMB rotor at speed, damping ratio ~1)
    ringing = modes.damped_frequency_rad_s[modes.damping_ratio < 0.9]
    lowest = float(ringing[0] if len(ringing) else modes.damped_frequency_rad_s[0])
    top = float(modes.damped_frequency_rad_s[min(5, len(modes.eigenvalues) - 1)])
    record = record or 40 * 2 * math.pi / lowest
    step = step or min(2 * math.pi / top / 30, 2 * math.pi / max(speed, 1.0) / 40)
    pulse = 20 * step
    impulse = 1e-3 * (sum(s.material.rho * s.area * s.length for s in model.shaft)
                      + sum(d.mass for d in model.disks))
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(replace(model, unbalances=()), profile, record,
                            IntegratorSettings(step=step), progress=progress,
                            setup=_kick(station, impulse, pulse), stations=(station,),
                            options=options)
    _require_complete(result, "FRF transient")
    k = int(np.argmin(np.abs(result.stations - station)))
    t = result.time
    peak_force = impulse * math.pi / (2 * pulse)
    force = np.where(t < pulse, peak_force * np.sin(math.pi * t / pulse), 0.0)
    sigma = 9.2 / record  # window decays to 1e-4 at the end of the record
    window = np.exp(-sigma * t)
    n_fft = 4 * len(t)
    omegas = 2 * math.pi * np.fft.rfftfreq(n_fft, step)
    measured = np.fft.rfft(result.x[:, k] * window, n_fft) / np.fft.rfft(force * window, n_fft)
    keep = (omegas > 0.3 * lowest) & (omegas < 1.1 * top)
    omegas, measured = omegas[keep], measured[keep]
    system = assemble(model, stations=(station,))
    dof = system.dof_at(station, "x")
    linear = transfer_function(system, speed, sigma + 1j * omegas, dof, dof)
    checks = []
    magnitude = np.abs(linear)
    peaks = [i for i in range(1, len(omegas) - 1) if magnitude[i] >= magnitude[i - 1]
             and magnitude[i] > magnitude[i + 1] and magnitude[i] > 0.05 * magnitude.max()]
    for number, i in enumerate(peaks, start=1):
        window_i = slice(max(i - 8, 0), i + 9)
        j = window_i.start + int(np.argmax(np.abs(measured[window_i])))
        where = f"FRF peak {number} at {rad_s_to_rpm(speed):.0f} rpm"
        checks.append(Check.relative(f"{where}: frequency", "frequency (rad/s)",
                                     omegas[i], omegas[j], frequency_tolerance))
        checks.append(Check.relative(f"{where}: magnitude", "magnitude of x/F (m/N)",
                                     magnitude[i], abs(measured[j]), magnitude_tolerance))
        phase_error = abs(np.angle(measured[j] / linear[i]))
        checks.append(Check(f"{where}: phase", "phase (deg)",
                            float(np.degrees(np.angle(linear[i]))),
                            float(np.degrees(np.angle(measured[j]))),
                            float(np.degrees(phase_error)), 10.0,
                            bool(np.degrees(phase_error) <= 10.0)))
    return checks, (omegas, linear, measured, sigma)


def steady_peak_speed(model: RotorModel, station: float, low: float, high: float,
                      points: int = 601) -> float:
    """Speed (rad/s) in [low, high] of the largest steady unbalance orbit at ``station``
    (the orbit's major semi-axis; parabolic refinement of the grid maximum)."""
    from .linear.response import unbalance_response

    speeds = np.linspace(low, high, points)
    response = unbalance_response(model, speeds, station)
    phase = np.exp(1j * np.linspace(0.0, np.pi, 90, endpoint=False))
    radius = np.max(np.hypot(np.real(np.outer(response.x, phase)),
                             np.real(np.outer(response.y, phase))), axis=1)
    i = int(np.clip(np.argmax(radius), 1, points - 2))
    a, b, c = radius[i - 1: i + 2]
    shift = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c != 0 else 0.0
    return float(speeds[i] + shift * (speeds[1] - speeds[0]))


def runup_peak_check(model: RotorModel, sweep_rate: float = 1e-3, tolerance: float = 0.02,
                     station: float | None = None, options=None, progress: bool = False):
    """Run-up peak speed (extrapolated to zero sweep rate) vs the speed of the linear
    steady-state unbalance peak, and that speed vs the first forward critical speed.

    A slow run-up converges to the steady-state response, whose peak lies at the critical
    speed only for light damping: for a single mode of damping ratio zeta the orbit peaks
    at w_c / sqrt(1 - 2 zeta^2) (7 % above it for zeta = 0.25, as on a PD-controlled
    magnetic bearing). Both speeds are returned with the data (and printed in the report).
    """
    from .linear.campbell import campbell
    from .mbs.runup import IntegratorSettings, simulate_runup

    if not model.unbalances:
        return [], None
    from .linear.modal import modal

    lowest = float(modal(model, 0.0, n_modes=1).natural_frequency_rad_s[0])
    first = campbell(model, np.linspace(0.2 * lowest, 2.0 * lowest, 200), n_modes=4)
    forward = [c for c in first.critical_speeds if c.whirl == "forward"]
    if not forward:
        return [], None
    critical = forward[0].speed_rad_s
    station = station if station is not None else float(model.unbalances[0].position)
    steady = steady_peak_speed(model, station, 0.7 * critical, 1.3 * critical)
    peaks = []
    for rate in (sweep_rate, sweep_rate / 4):
        acceleration = rate * critical**2
        start, stop = 0.7 * critical, 1.3 * critical
        duration = (stop - start) / acceleration
        profile = SpeedProfile(kind="ramp", start_speed=start, final_speed=stop,
                               ramp_time=duration)
        result = simulate_runup(model, profile, duration,
                                IntegratorSettings(step=2 * math.pi / stop / 60),
                                progress=progress, stations=(station,), options=options)
        _require_complete(result, f"run-up at sweep rate {rate:.1e}")
        k = int(np.argmin(np.abs(result.stations - station)))
        peaks.append(float(result.speed[np.argmax(result.orbit_radius[:, k])]))
    extrapolated = 2 * peaks[1] - peaks[0]
    checks = [
        Check.relative("run-up peak (zero sweep rate extrapolation) vs steady-state peak",
                       "speed of largest orbit (rad/s)", steady, extrapolated, tolerance),
        Check.relative(f"run-up peak at sweep rate {sweep_rate / 4:.1e} (dOmega/dt / w_c^2)"
                       " vs steady-state peak",
                       "speed of largest orbit (rad/s)", steady, peaks[1], 2 * tolerance),
    ]
    return checks, {"critical_rad_s": critical, "steady_peak_rad_s": steady,
                    "peaks_rad_s": peaks,
                    "sweep_rates": [sweep_rate, sweep_rate / 4]}


def runup_note(data) -> str:
    """One report line on the run-up reference speeds (``runup_peak_check`` data)."""
    critical, steady = data["critical_rad_s"], data["steady_peak_rad_s"]
    return (f"Run-up: first forward critical speed {critical:.2f} rad/s "
            f"({rad_s_to_rpm(critical):.0f} rpm); the linear steady unbalance orbit peaks at "
            f"{steady:.2f} rad/s ({100 * (steady / critical - 1):+.2f} %, the shift by "
            f"damping), which a slow run-up converges to. Peaks at sweep rates "
            + ", ".join(f"{r:.1e}" for r in data["sweep_rates"]) + " (dOmega/dt / w_c^2): "
            + ", ".join(f"{p:.2f}" for p in data["peaks_rad_s"]) + " rad/s.")


def report_markdown(model_name: str, checks, figures, command: str = "",
                    notes=()) -> str:
    lines = [f"# Validation: {model_name}", "",
             "Linear beam FE model vs the geometrically nonlinear Exudyn model, written by "
             f"`{command}`." if command else "Linear beam FE model vs the geometrically "
             "nonlinear Exudyn model (`rotormbs validate`).", "",
             "| check | quantity | linear | multibody | error | tolerance | verdict |",
             "|---|---|---|---|---|---|---|"]
    for c in checks:
        lines.append(f"| {c.name} | {c.quantity} | {c.linear:.6g} | {c.multibody:.6g} | "
                     f"{c.error:.2e} | {c.tolerance:.0e} | {'pass' if c.passed else 'FAIL'} |")
    passed = sum(c.passed for c in checks)
    lines += ["", f"{passed} of {len(checks)} checks pass.", ""]
    lines += [line for note in notes for line in (note, "")]
    for title, name in figures:
        lines += [f"## {title}", "", f"![{title}]({name})", ""]
    return "\n".join(lines)


def validation_dict(checks) -> dict:
    return {"checks": [asdict(c) for c in checks]}
