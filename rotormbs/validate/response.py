"""The cross-validation checks of forced response: the FRF from a kicked transient, and
the run-up peak against the steady unbalance peak (:mod:`rotormbs.validate`)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..model import RotorModel
from ..profiles import SpeedProfile
from ..units import rad_s_to_rpm
from .checks import Check, _generic_station, _pulse_mass, _require_complete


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
    largest) are compared in frequency and magnitude, and the phase at each peak; the
    measured peak is the largest measured magnitude within ``frequency_tolerance`` of the
    linear peak's frequency.
    """
    from ..linear.assembly import assemble
    from ..linear.modal import modal
    from ..linear.response import transfer_function
    from ..mbs.runup import LateralPulse, kicked_transient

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
    pulse = LateralPulse(station, 1e-3 * _pulse_mass(model), 20 * step)
    result = kicked_transient(replace(model, unbalances=()), speed, pulse, record, step,
                              options, progress)
    _require_complete(result, "FRF transient")
    k = int(np.argmin(np.abs(result.stations - station)))
    t = result.time
    force = np.array([pulse.force(float(time)) for time in t])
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
        j = measured_peak(omegas, measured, i, frequency_tolerance)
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


def measured_peak(omegas, measured, i: int, frequency_tolerance: float) -> int:
    """Index of the measured FRF peak that answers the linear peak at ``omegas[i]``: the
    largest ``|measured|`` within ``frequency_tolerance`` (relative) of that frequency.
    A search over 8 bins either side, narrower than the tolerance, took a point on the
    flank of the pump's 572 Hz peak at 36,000 rpm on Lie-group nodes, which lies 0.9 %
    below the linear one, and compared magnitude and phase there, 23 % and 36 degrees off,
    instead of at the peak (2.9 % and 3 degrees). That 0.9 % is the transient's step, not
    the rotor: at 1/40 revolution (0.15 rad per step for that mode) generalised-alpha's
    frequency error puts the peak low, and with half the step it lies 0.22 % below (a
    quarter: second order; the mode's pole, identified from a transient at a third of the
    step, is within 0.09 %; docs/notes/rotation_parametrisation.md)."""
    omegas = np.asarray(omegas, dtype=float)
    band = np.flatnonzero(np.abs(omegas - omegas[i]) <= frequency_tolerance * omegas[i])
    return int(band[np.argmax(np.abs(np.asarray(measured)[band]))])


def steady_peak_speed(model: RotorModel, station: float, low: float, high: float,
                      points: int = 601) -> float:
    """Speed (rad/s) in [low, high] of the largest steady unbalance orbit at ``station``
    (the orbit's major semi-axis; parabolic refinement of the grid maximum)."""
    from ..linear.response import unbalance_response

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
    Like the kicked transients, the run-ups take the least numerical damping (spectral
    radius 0.9); their step of 1/60 revolution at the top speed (0.105 rad) is within its
    limit (:func:`rotormbs.mbs.settings.largest_rotation_per_step`).
    """
    from ..linear.campbell import campbell
    from ..mbs.runup import IntegratorSettings, simulate_runup
    from ..mbs.settings import IDENTIFICATION_SPECTRAL_RADIUS as identification

    if not model.unbalances:
        return [], None
    from ..linear.modal import modal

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
                                IntegratorSettings(step=2 * math.pi / stop / 60,
                                                   spectral_radius=identification,
                                                   jacobian_shortcuts=False),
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
