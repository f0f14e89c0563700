"""Run-up (spin-up) transients of the multibody rotor, with progress and safe outputs.

:func:`simulate_runup` integrates the Exudyn model with generalised-alpha and returns a
:class:`RunupResult` (:func:`rotormbs.mbs.output.write_runup` writes it, each file
atomically); :func:`kicked_transient` is the constant-speed free response to a force
pulse, from which the validation identifies the multibody model's poles. A Ctrl-C or a
solver failure stops the integration after the current step, a journal that reaches its
bearing (:func:`rotormbs.mbs.journal.bound_check`) at the step where it does: the result
then covers the time computed so far and says so (``complete = False`` and ``message``).
"""

from __future__ import annotations

import math
import signal
import sys
import threading
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import AnalysisError
from ..model import RotorModel
from ..profiles import SpeedProfile
from .drive import follow_profile
from .journal import bound_check, start_at_equilibrium
from .options import MultibodyOptions
from .predictor import solve_dynamic
from .settings import (
    IDENTIFICATION_SPECTRAL_RADIUS,
    IntegratorSettings,
    quiet_allocation_check,
    simulation_settings,
)
from .start import set_start_accelerations
from .system import MultibodyRotor, build_multibody

__all__ = ["LateralPulse", "RunupResult", "kicked_transient", "simulate_runup"]


@dataclass(frozen=True)
class LateralPulse:
    """A half-sine force pulse in x at a shaft station, starting at ``start`` (s).

    Parameters
    ----------
    station
        Axial position (m); it is recorded.
    impulse
        Time integral of the force (N s).
    duration
        Length of the pulse (s).
    start
        When it begins (s after the start of the run).
    """

    station: float
    impulse: float
    duration: float
    start: float = 0.0

    def force(self, t: float) -> float:
        """The x force (N) at time ``t`` (s)."""
        t = t - self.start
        if not 0.0 <= t < self.duration:
            return 0.0
        return self.impulse * math.pi / (2.0 * self.duration) * math.sin(
            math.pi * t / self.duration)


@dataclass(eq=False)
class RunupResult:
    """Time series of a run-up (SI units) and its run statistics."""

    model_name: str
    profile: SpeedProfile
    time: np.ndarray
    speed: np.ndarray
    stations: np.ndarray
    x: np.ndarray
    y: np.ndarray
    bearing_labels: tuple[str, ...]
    bearing_force_x: np.ndarray
    bearing_force_y: np.ndarray
    steps: int
    wall_time: float
    step: float
    complete: bool
    message: str = ""
    node_z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    node_x: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    node_y: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    turbo_node_z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    turbo_node_x: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    turbo_node_y: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    node_rotation_x: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    node_rotation_y: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    turbo_node_rotation_x: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    turbo_node_rotation_y: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    shaft: str = "beam"
    turbo: str | None = None
    beam_nodes: str = "euler"
    blade_labels: tuple[str, ...] = ()
    blade_tip_deflection: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    blade_group_tip_deflection: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    blade_group_row: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    blade_group_number: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    newton_iterations_per_step: float = float("nan")
    jacobians_per_step: float = float("nan")
    time_split: dict | None = None

    @property
    def end_time(self) -> float:
        return float(self.time[-1]) if len(self.time) else 0.0

    @property
    def orbit_radius(self) -> np.ndarray:
        """(n_times, n_stations) distance of the shaft centre from the axis (m)."""
        return np.hypot(self.x, self.y)

    def peaks(self) -> list[dict]:
        """Largest orbit radius per station, with the time and speed where it occurred."""
        out = []
        radius = self.orbit_radius
        for k, z in enumerate(self.stations):
            if not len(self.time):
                continue
            i = int(np.argmax(radius[:, k]))
            out.append({"station_m": float(z), "amplitude_m": float(radius[i, k]),
                        "time_s": float(self.time[i]), "speed_rad_s": float(self.speed[i]),
                        "speed_rpm": float(self.speed[i] * 30.0 / math.pi)})
        return out

    def blade_peaks(self) -> list[dict]:
        """Largest flap deflection of each recorded blade tip (relative to its root, along
        the shaft axis), with the time and speed where it occurred."""
        out = []
        for k, label in enumerate(self.blade_labels):
            if not len(self.time):
                continue
            i = int(np.argmax(np.abs(self.blade_tip_deflection[:, k])))
            out.append({"blade_row": label,
                        "tip_deflection_m": float(self.blade_tip_deflection[i, k]),
                        "time_s": float(self.time[i]), "speed_rad_s": float(self.speed[i]),
                        "speed_rpm": float(self.speed[i] * 30.0 / math.pi)})
        return out

    def summary(self) -> dict:
        steps_per_s = self.steps / self.wall_time if self.wall_time > 0 else float("nan")
        return {
            "model": self.model_name,
            "shaft": self.shaft,
            "turbo": self.turbo,
            "beam_nodes": self.beam_nodes,
            "profile": {"kind": self.profile.kind, "final_speed_rad_s": self.profile.top_speed,
                        "ramp_time_s": self.profile.end_of_ramp},
            "end_time_s": self.end_time,
            "step_s": self.step,
            "steps": self.steps,
            "wall_time_s": self.wall_time,
            "steps_per_s": steps_per_s,
            "real_time_factor": self.end_time / self.wall_time if self.wall_time > 0 else None,
            "newton_iterations_per_step": _finite_or_none(self.newton_iterations_per_step),
            "jacobians_per_step": _finite_or_none(self.jacobians_per_step),
            "complete": self.complete,
            "message": self.message,
            "peaks": self.peaks(),
            "blade_tip_peaks": self.blade_peaks(),
            **({"time_split": self.time_split} if self.time_split is not None else {}),
        }


def _finite_or_none(value: float):
    return float(value) if math.isfinite(value) else None


class _Progress:
    """One status line on stderr: simulated time, speed, ETA (at most twice a second)."""

    def __init__(self, duration: float, enabled: bool):
        self.duration, self.enabled = duration, enabled
        self.start = time.perf_counter()
        self.last = -1.0

    def update(self, t: float, speed: float, force: bool = False) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if not force and now - self.last < 0.5:
            return
        self.last = now
        elapsed = now - self.start
        eta = elapsed * (self.duration - t) / t if t > 0 else float("nan")
        fraction = min(t / self.duration, 1.0)
        bar = "#" * int(30 * fraction) + "." * (30 - int(30 * fraction))
        sys.stderr.write(f"\r[{bar}] t {t:8.3f}/{self.duration:.3f} s  "
                         f"speed {speed * 30 / math.pi:8.0f} rpm  ETA {eta:6.0f} s ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()


def simulate_runup(
    model: RotorModel,
    profile: SpeedProfile,
    duration: float,
    settings: IntegratorSettings,
    stations: tuple[float, ...] = (),
    options: MultibodyOptions | None = None,
    progress: bool = True,
    solution_file: str | None = None,
    node_sensors: bool = False,
    initial_speed: float | None = None,
    pulse: LateralPulse | None = None,
    setup=None,
) -> RunupResult:
    """Integrate a run-up of ``model`` under ``profile`` for ``duration`` seconds.

    Parameters
    ----------
    model, profile
        The rotor and its prescribed speed.
    duration
        Simulated time (s).
    settings
        Step size and Newton settings.
    stations
        Extra axial positions (m) to record (disks and bearings always are).
    options
        Multibody formulation choices.
    progress
        Show the status line on stderr.
    solution_file
        Exudyn solution file to write (binary), or ``None``.
    node_sensors
        Record every node (for animations).
    initial_speed
        Spin at t = 0 (rad/s); default ``profile.speed(0)``.
    pulse
        A force pulse on the shaft (its station is recorded).
    setup
        Optional ``setup(rotor)`` called with the built
        :class:`~rotormbs.mbs.system.MultibodyRotor` before it is assembled; it may add
        items (sensors, loads) or change parameters, and return a ``hook(mbs, t)`` run
        before every step, or None.
    """
    if not duration > 0:
        raise AnalysisError(f"duration must be positive, got {duration:g} s")
    speed0 = profile.speed(0.0) if initial_speed is None else initial_speed
    if pulse is not None:
        stations = (*stations, float(pulse.station))
    rotor = build_multibody(model, stations, options, initial_speed=speed0,
                            node_sensors=node_sensors)
    mbs = rotor.mbs
    load = rotor.add_lateral_load(float(pulse.station)) if pulse is not None else None
    hook = setup(rotor) if setup is not None else None
    bar = _Progress(duration, progress)
    stop = {"requested": False, "bound": None}
    on_bearing = bound_check(mbs, rotor.journals, rotor.speed_sensor) if rotor.journals else None

    def pre_step(system, t):
        if on_bearing is not None:
            stop["bound"] = on_bearing()
            if stop["bound"] is not None:
                return False
        if hook is not None:
            hook(system, t)
        if load is not None:
            system.SetLoadParameter(load, "loadVector", [pulse.force(t), 0.0, 0.0])
        follow_profile(system, rotor.drive, profile, t)
        rotor.follow_spin(t)
        bar.update(t, profile.speed(t))
        return not stop["requested"]

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    if rotor.journals:
        start_at_equilibrium(rotor, speed0)
    given_start = set_start_accelerations(rotor, speed0)
    # by the nodes the rotor has: an FFRF rotor without beams has no Lie-group node, and its
    # numerically differentiated FFRF Jacobian is better kept over steps (measured on the
    # Jeffcott rotor's FFRF shaft, beside another job: 8.9 s kept against 9.3-9.9 s)
    nodes = "lie_group" if rotor.has_lie_group_nodes else "euler"
    tolerance, modified, every_step = settings.newton_for(model, nodes)
    simulation = simulation_settings(
        duration, settings.step,
        spectral_radius=settings.spectral_radius_for(rotor.options),
        relative_tolerance=tolerance, absolute_tolerance=settings.absolute_tolerance,
        modified_newton=modified, jacobian_every_step=every_step,
        numerical_jacobian=settings.numerical_jacobian,
        newton_contractivity=settings.newton_contractivity,
        max_modified_newton_iterations=settings.max_modified_newton_iterations,
        adapt_initial_residual=settings.adapt_initial_residual,
        adaptive_step=settings.adaptive_step,
        sparse_solver=settings.sparse_solver, jacobian_shortcuts=settings.jacobian_shortcuts,
        timers=settings.timers,
        solution_file=solution_file,
        solution_period=max(settings.step, duration / 2000.0),
        initial_accelerations=not given_start)

    def interrupt(signum, frame):
        stop["requested"] = True

    # Only the main thread may set a signal handler; a run in another thread (a Dask
    # worker runs its tasks in one) is stopped by its caller instead.
    in_main_thread = threading.current_thread() is threading.main_thread()
    if in_main_thread:
        previous = signal.signal(signal.SIGINT, interrupt)
    quiet_allocation_check()
    start = time.perf_counter()
    message = ""
    try:
        solve_dynamic(rotor, simulation, settings.turned_blade_start)
    except Exception as err:  # Exudyn raises plain exceptions when Newton fails for good
        message = f"solver failed: {str(err).splitlines()[0][:200]}"
    finally:
        if in_main_thread:
            signal.signal(signal.SIGINT, previous)
        wall = time.perf_counter() - start
        bar.close()
    if stop["bound"] is None and on_bearing is not None and not message:
        stop["bound"] = on_bearing(after_last_step=True)  # no step comes after the last
    until = None
    if stop["requested"]:
        message = "interrupted by the user"
    elif stop["bound"] is not None:
        # Exudyn still takes the step whose pre-step function said stop: cut it off, so
        # that the files end at the step the reason names
        until, message = stop["bound"]
    return _collect(rotor, profile, settings.step, wall, complete=not message, message=message,
                    until=until)


def kicked_transient(model: RotorModel, speed: float, pulse: LateralPulse, duration: float,
                     step: float, options: MultibodyOptions | None = None,
                     progress: bool = False) -> RunupResult:
    """Free response of ``model`` spinning at a constant ``speed`` (rad/s) from t = 0 to a
    force pulse, for ``duration`` s in steps of ``step`` s; the pulse's station and the
    model's stations are recorded. Generalised-alpha with the least numerical damping
    (:data:`~rotormbs.mbs.settings.IDENTIFICATION_SPECTRAL_RADIUS`): the transient's modal
    damping is what it is for."""
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    settings = IntegratorSettings(step=step, spectral_radius=IDENTIFICATION_SPECTRAL_RADIUS,
                                  jacobian_shortcuts=False)
    return simulate_runup(model, profile, duration, settings, progress=progress, pulse=pulse,
                          options=options)


def _collect(rotor: MultibodyRotor, profile, step, wall, complete, message,
             until: float | None = None) -> RunupResult:
    """The run's result from its sensors; with ``until`` (s), only the samples up to it."""
    mbs = rotor.mbs
    stations = np.array(sorted(rotor.station_sensors))
    columns = [mbs.GetSensorStoredData(rotor.station_sensors[z]) for z in stations]
    n = min(len(c) for c in columns) if columns else 0
    if until is not None and columns:
        n = min(n, int(np.searchsorted(columns[0][:n, 0], until * (1.0 + 1e-12) + 1e-15,
                                       side="right")))
    speed_data = mbs.GetSensorStoredData(rotor.speed_sensor)
    n = min(n, len(speed_data))
    # a bearing's force may come from several connectors (an AMB's filter branch)
    forces = [sum(mbs.GetSensorStoredData(s)[:, :3] for s in bearing.sensors)
              for bearing in rotor.bearing_sensors]  # time, x, y
    if forces:
        n = min(n, *(len(f) for f in forces))
    blades = [(mbs.GetSensorStoredData(root), mbs.GetSensorStoredData(tip))
              for _, root, tip in rotor.blade_sensors]
    if blades:
        n = min(n, *(min(len(r), len(t)) for r, t in blades))
    time_s = columns[0][:n, 0] if columns else np.zeros(0)
    x = np.column_stack([c[:n, 1] for c in columns]) if columns else np.zeros((n, 0))
    y = np.column_stack([c[:n, 2] for c in columns]) if columns else np.zeros((n, 0))
    fx = np.column_stack([f[:n, 1] for f in forces]) if forces else np.zeros((n, 0))
    fy = np.column_stack([f[:n, 2] for f in forces]) if forces else np.zeros((n, 0))
    result = RunupResult(
        model_name=rotor.model.name, profile=profile, time=time_s, speed=speed_data[:n, 3],
        stations=stations, x=x, y=y,
        bearing_labels=tuple(bearing.label for bearing in rotor.bearing_sensors),
        bearing_force_x=fx, bearing_force_y=fy, steps=max(n - 1, 0), wall_time=wall,
        step=step, complete=complete, message=message, shaft=rotor.shaft,
        turbo=rotor.options.turbo if rotor.model.turbo is not None else None,
        beam_nodes=rotor.options.beam_nodes,
        blade_labels=tuple(label for label, *_ in rotor.blade_sensors),
        blade_tip_deflection=(np.column_stack([t[:n, 3] - r[:n, 3] for r, t in blades])
                              if blades else np.zeros((n, 0))))
    solver = mbs.sys.get("dynamicSolver")
    if solver is not None and result.steps > 0:
        result.newton_iterations_per_step = solver.it.newtonStepsCount / result.steps
        result.jacobians_per_step = solver.it.newtonJacobiCount / result.steps
    if solver is not None and solver.timer.useTimer:
        result.time_split = _time_split(solver, result.steps)
    if rotor.node_sensors:
        result.node_z = rotor.nodes_z
        result.node_x, result.node_y = _lateral(mbs, rotor.node_sensors, n)
    if rotor.turbo_node_sensors:
        result.turbo_node_z = rotor.turbo_nodes_z
        result.turbo_node_x, result.turbo_node_y = _lateral(mbs, rotor.turbo_node_sensors, n)
    if rotor.blade_group_sensors:
        result.blade_group_row = np.array([g[0] for g in rotor.blade_group_sensors])
        result.blade_group_number = np.array([g[1] for g in rotor.blade_group_sensors])
        result.blade_group_tip_deflection = np.column_stack([
            mbs.GetSensorStoredData(tip)[:n, 3] - mbs.GetSensorStoredData(root)[:n, 3]
            for _, _, root, tip in rotor.blade_group_sensors])
    if rotor.node_rotation_sensors:
        result.node_rotation_x, result.node_rotation_y = _lateral(
            mbs, rotor.node_rotation_sensors, n)
    if rotor.turbo_node_rotation_sensors:
        result.turbo_node_rotation_x, result.turbo_node_rotation_y = _lateral(
            mbs, rotor.turbo_node_rotation_sensors, n)
    return result


#: Exudyn's solver timers whose sum is ``CSolverTimer.Sum()`` (the Jacobian's sub-timers
#: jacobianODE2, jacobianODE1 and jacobianAE are inside totalJacobian and reported apart).
TIMER_PARTS = ("factorization", "newtonIncrement", "integrationFormula", "ODE2RHS", "ODE1RHS",
               "AERHS", "totalJacobian", "massMatrix", "reactionForces", "postNewton",
               "errorEstimator", "writeSolution", "overhead", "python", "visualization")


def _time_split(solver, steps: int) -> dict:
    """Seconds per part of the solver's work (wall-clock timers) and the counts to divide
    them by.

    Where each timer runs (Exudyn 1.13.6, implicit second-order solver): each Newton call
    (one per step and discontinuous iteration, ``newton_calls``) evaluates one residual
    before its first iteration and one after each iteration (``residuals``); a residual
    is ``massMatrix`` (the GE beams' mass matrix is rebuilt every time), ``ODE2RHS``,
    ``reactionForces``, ``ODE1RHS`` and ``AERHS``; each iteration adds a back-substitution
    (``newtonIncrement``) and the update of the integration formulas
    (``integrationFormula``); each Jacobian (``jacobians``, full or modified Newton) is
    ``totalJacobian`` followed by one sparse ``factorization``. The ``massMatrix`` timer
    also covers adding M into each Jacobian, about ``totalJacobian`` less its sub-timers
    ``jacobianODE2``, ``jacobianODE1`` and ``jacobianAE``; that share is counted twice in
    ``measured``, the sum of the parts. ``python`` is the pre-step function,
    ``writeSolution`` the sensors and solution file, ``total`` the solver's whole run."""
    timer, it = solver.timer, solver.it
    split = {name: float(getattr(timer, name)) for name in TIMER_PARTS}
    for name in ("jacobianODE2", "jacobianODE1", "jacobianAE"):  # inside totalJacobian
        split[name] = float(getattr(timer, name))
    split["measured"] = float(timer.Sum())
    split["total"] = float(timer.total)
    split["steps"] = int(steps)
    split["newton_calls"] = int(it.discontinuousIterationsCount)
    split["newton_iterations"] = int(it.newtonStepsCount)
    split["jacobians"] = int(it.newtonJacobiCount)
    split["residuals"] = split["newton_iterations"] + split["newton_calls"]
    return split


def _lateral(mbs, sensors, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(n_times, n_sensors) columns 1 and 2 of sensors (displacement x and y, m; or
    rotation about x and y, rad), at most ``n`` samples."""
    data = [mbs.GetSensorStoredData(s) for s in sensors]
    m = min(n, *(len(d) for d in data))
    return (np.column_stack([d[:m, 1] for d in data]),
            np.column_stack([d[:m, 2] for d in data]))
