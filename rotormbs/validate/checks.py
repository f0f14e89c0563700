"""The cross-validation checks at rest and at constant speed: standstill frequencies,
Campbell frequencies and higher modes identified from kicked transients
(:mod:`rotormbs.validate`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import AnalysisError
from ..identify import matrix_pencil
from ..model import COEFFICIENT_NAMES, RotorModel
from ..units import rad_s_to_rpm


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


#: Largest relative distance (in signed damped frequency) at which an identified pole of a
#: Campbell overlay counts as the linear mode of the same whirl: above the 1 % of the
#: checks, for the untracked and the heavily damped modes, whose identification is looser.
MATCH_TOLERANCE = 0.03

#: Largest angle (rad) a pole may turn per step of its transient and still be resolved:
#: generalised-alpha's period error, about (omega h)^2 / 12, reaches the checks' 1 % at
#: sqrt(0.12) = 0.35 rad. The angle is taken at the larger of the pole's rate in space and
#: in the spinning frame, |omega| and |omega - Omega| (omega signed by whirl): the beam
#: nodes' tilts are integrated in their body frame, where a backward whirl turns at
#: |omega| + Omega. Measured on the Jeffcott rotor's backward conical mode (identified from
#: the validation's transients at 1284 and 2569 rpm, steps h to h/8): -3.24 / -3.87 % at
#: 0.61 / 0.64 rad per step in the spinning frame, -0.81 / -0.97 % at half of that, the
#: error falling about fourfold per halving onto the linear mode; the checked modes turn
#: by at most 0.28 rad under the transients' step rule.
STEP_RESOLUTION_ANGLE = 0.35


@dataclass(frozen=True)
class IdentifiedPoint:
    """One pole identified from a kicked transient at constant speed.

    ``frequency_rad_s`` is signed by whirl (positive forward); ``amplitude_m`` is the
    modulus of the pole's complex amplitude of x + i y at the start of the fitted record
    (m, the radius of its whirl orbit there), ``relative_amplitude`` the same over the
    strongest pole's.
    """

    speed_rad_s: float
    frequency_rad_s: float
    damping_ratio: float
    amplitude_m: float
    relative_amplitude: float
    step_s: float = 0.0  #: the transient's time step (s); 0: not known

    @property
    def angle_per_step_rad(self) -> float:
        """The angle the pole turns per step (:data:`STEP_RESOLUTION_ANGLE`)."""
        w = self.frequency_rad_s
        return max(abs(w), abs(w - self.speed_rad_s)) * self.step_s


def conservative(model: RotorModel) -> RotorModel:
    """The model without damping: bearing damping zero (a speed table's too), AMBs reduced
    to their position stiffness k_s + k_i K_p (no derivative term, hence no filter)."""
    bearings = []
    for bearing in model.bearings:
        law = bearing.amb
        if law is not None:
            law = replace(law, kd=0.0, derivative_filter_time_constant=0.0)
        table = bearing.table
        if table is not None:
            table = replace(table, values=tuple(
                row if name.startswith("k") else (0.0,) * len(row)
                for name, row in zip(COEFFICIENT_NAMES, table.values, strict=True)))
        bearings.append(replace(bearing, cxx=0.0, cyy=0.0, cxy=0.0, cyx=0.0, amb=law,
                                table=table))
    return replace(model, bearings=tuple(bearings))


def standstill_checks(model: RotorModel, n_modes: int = 6, tolerance: float = 0.01,
                      options=None, max_frequency: float | None = None):
    """Undamped natural frequencies at rest: the linear model's against the multibody
    system's (``ComputeODE2Eigenvalues`` uses mass and stiffness only), for the modes
    below ``max_frequency`` (rad/s; the first pair always). The damped behaviour is
    compared by the Campbell checks (identified from transients, 0 rpm included)."""
    from ..linear.modal import modal
    from ..mbs.system import natural_frequencies_at_rest

    linear = modal(conservative(model), 0.0, n_modes=n_modes).natural_frequency_rad_s
    multibody = natural_frequencies_at_rest(model, options)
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


def _pulse_mass(model: RotorModel) -> float:
    """Mass (kg) the kick's impulse is scaled by: the shaft and its disks (1e-3 m/s)."""
    return sum(s.material.rho * s.area * s.length for s in model.shaft) + sum(
        d.mass for d in model.disks)


def _generic_station(model: RotorModel) -> float:
    return round(0.37 * model.length, 6)


def identify_at_speed(model: RotorModel, speed: float, top_frequency: float, record: float,
                      station: float, step: float, options=None, progress: bool = False):
    """Kicked constant-speed transient; poles of r = x + i y (1/s), strongest first.

    The pulse (a quarter period of ``top_frequency`` long) excites the modes below it; every
    lateral mode below the sampling Nyquist frequency gets a pole pair in the fit so that
    none of them leaks into the others.
    """
    from ..linear.modal import modal
    from ..mbs.runup import LateralPulse, kicked_transient

    pulse = 1.0 / (4.0 * top_frequency / (2 * math.pi))
    # Free vibration only: an unbalance would add its synchronous orbit (a pole at +speed).
    model = replace(model, unbalances=())
    result = kicked_transient(model, speed, LateralPulse(station, 1e-3 * _pulse_mass(model),
                                                         pulse),
                              record + 2 * pulse, step, options, progress)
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
    from ..linear.campbell import campbell

    speeds = np.asarray(speeds, dtype=float)
    return campbell(model, speeds if len(speeds) > 1 else np.r_[speeds, speeds + 1.0],
                    n_modes=n_modes)


def campbell_checks(model: RotorModel, speeds, n_modes: int = 4, tolerance: float = 0.01,
                    record: float | None = None, step: float | None = None, options=None,
                    max_frequency: float | None = None, progress: bool = False):
    """Linear Campbell vs identified whirl frequencies at each speed, for the tracked modes
    below ``max_frequency`` (rad/s) at the first speed (the first pair always).

    Returns the checks, the linear diagram and the overlay: every pole identified at any
    speed stronger than 1e-3 of the strongest, as :class:`IdentifiedPoint`."""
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
        overlay += [IdentifiedPoint(float(speed), float(w), float(zeta), float(a),
                                    float(a / strength.max()), float(step))
                    for w, zeta, a in zip(found, fit.damping_ratio[strong], strength[strong],
                                          strict=True)]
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
    from ..linear.modal import modal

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


def match_identified(model: RotorModel, points, max_frequency: float,
                     tolerance: float = MATCH_TOLERANCE) -> list[dict]:
    """Each identified point up to ``max_frequency`` (rad/s; the range of the overlay
    figure) with the linear mode at its speed nearest to it in signed damped frequency
    (same whirl; a mixed mode either sign), or none within ``tolerance`` (relative): then
    ``"linear_mode"`` is None and the point is one the linear model does not have (a pole
    of the fit, a drive or numerical mode), or one its transient's step does not resolve
    (``"beyond_step_resolution"``: it turns by more than :data:`STEP_RESOLUTION_ANGLE` per
    step; ``"nearest_linear_mode"`` then names the nearest linear mode of its whirl and
    its distance). Dicts for ``validation.json``; frequencies in Hz, speeds in rad/s and
    rpm."""
    from ..linear.modal import modal

    rows, linear = [], {}
    for point in points:
        if abs(point.frequency_rad_s) > max_frequency:
            continue
        if point.speed_rad_s not in linear:
            modes = modal(model, point.speed_rad_s, n_modes=60)
            linear[point.speed_rad_s] = [
                (sign * w, k + 1, whirl)
                for k, (w, whirl) in enumerate(zip(modes.damped_frequency_rad_s, modes.whirl,
                                                   strict=True))
                for sign in ((1, -1) if whirl == "mixed" else
                             (1,) if whirl == "forward" else (-1,))]
        candidates = [(abs(point.frequency_rad_s - w) / abs(w), w, k, whirl)
                      for w, k, whirl in linear[point.speed_rad_s]
                      if np.sign(w) == np.sign(point.frequency_rad_s)]
        best = min(candidates, default=None)
        nearest = None if best is None else {
            "mode": best[2], "whirl": best[3], "frequency_hz": abs(best[1]) / (2 * math.pi),
            "relative_distance": best[0]}
        match = nearest if best is not None and best[0] <= tolerance else None
        angle = point.angle_per_step_rad
        row = {"speed_rad_s": point.speed_rad_s,
               "speed_rpm": rad_s_to_rpm(point.speed_rad_s),
               "frequency_hz": abs(point.frequency_rad_s) / (2 * math.pi),
               "whirl": "forward" if point.frequency_rad_s > 0 else "backward",
               "damping_ratio": point.damping_ratio, "amplitude_m": point.amplitude_m,
               "relative_amplitude": point.relative_amplitude, "linear_mode": match,
               "angle_per_step_rad": angle,
               "beyond_step_resolution": bool(angle > STEP_RESOLUTION_ANGLE)}
        if match is None and row["beyond_step_resolution"]:
            row["nearest_linear_mode"] = nearest
        rows.append(row)
    return rows
