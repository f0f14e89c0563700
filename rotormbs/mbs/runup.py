"""Run-up (spin-up) transients of the multibody rotor, with progress and safe outputs.

:func:`simulate_runup` integrates the Exudyn model with generalised-alpha and returns a
:class:`RunupResult`; :func:`write_runup` writes it (each file atomically). A Ctrl-C or a
solver failure stops the integration after the current step: the result then covers the
time computed so far, says so (``complete = False`` and ``message``), and is written the
same way, so no file is ever half-written.
"""

from __future__ import annotations

import math
import signal
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import AnalysisError
from ..model import RotorModel
from ..profiles import SpeedProfile
from .rotor import MultibodyOptions, MultibodyRotor, build_multibody


@dataclass(frozen=True)
class IntegratorSettings:
    """Generalised-alpha settings (see DESIGN.md's Exudyn field notes).

    ``relative_tolerance`` 1e-6 and ``absolute_tolerance`` 1e-4 converge from rest without
    endless step halving; modified Newton was faster for spring-supported rotors; the sparse
    linear solver was about 20 % faster than the dense one on the Friswell beam rotor
    (200 coordinates). ``None`` for the relative tolerance and for Newton's variant means
    :func:`newton_defaults` of the model.
    """

    step: float
    spectral_radius: float = 0.9
    relative_tolerance: float | None = None
    absolute_tolerance: float = 1e-4
    modified_newton: bool | None = None
    sparse_solver: bool = True

    def __post_init__(self):
        if not self.step > 0:
            raise AnalysisError(f"step must be positive, got {self.step:g} s")


def newton_defaults(model: RotorModel) -> tuple[float, bool]:
    """Newton's relative tolerance and whether to use modified Newton, for ``model``.

    Rotors without blades: 1e-6 and modified Newton (fastest, measured; 1e-8 costs 15 %
    on the Friswell and Jeffcott run-ups for identical orbits). With blade rows: 1e-8 and
    full Newton. The blades' axial and lag modes (10-30 kHz) under centrifugal load collect
    the error a looser tolerance leaves: on the pump model at 36,000 rpm the orbit of the
    balanced rotor jumped from 1e-9 m to 2e-6 m after about 80 steps with 1e-6 or 1e-7
    and stayed at 5e-11 m over 600 steps with 1e-8; modified Newton, even at 2000 rad/s,
    left a spurious 1.8e-6 m orbit where full Newton gave 5e-10 m.
    """
    if model.blade_rows:
        return 1e-8, False
    return 1e-6, True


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
    shaft: str = "beam"
    blade_labels: tuple[str, ...] = ()
    blade_tip_deflection: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))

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
            "profile": {"kind": self.profile.kind, "final_speed_rad_s": self.profile.top_speed,
                        "ramp_time_s": self.profile.end_of_ramp},
            "end_time_s": self.end_time,
            "step_s": self.step,
            "steps": self.steps,
            "wall_time_s": self.wall_time,
            "steps_per_s": steps_per_s,
            "real_time_factor": self.end_time / self.wall_time if self.wall_time > 0 else None,
            "complete": self.complete,
            "message": self.message,
            "peaks": self.peaks(),
            "blade_tip_peaks": self.blade_peaks(),
        }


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
    setup
        Optional ``setup(rotor)`` called after the system is built and before it is
        assembled; it may add items and return a ``hook(mbs, t)`` run at every step start
        (e.g. to apply an impulse), or ``None``.
    """
    if not duration > 0:
        raise AnalysisError(f"duration must be positive, got {duration:g} s")
    import exudyn as exu

    speed0 = profile.speed(0.0) if initial_speed is None else initial_speed
    rotor = build_multibody(model, profile, stations, options, initial_speed=speed0,
                            node_sensors=node_sensors)
    mbs = rotor.mbs
    hook = setup(rotor) if setup is not None else None
    bar = _Progress(duration, progress)
    stop = {"requested": False}

    def pre_step(system, t):
        if hook is not None:
            hook(system, t)
        system.SetObjectParameter(rotor.drive, "offset", profile.angle(t))
        system.SetObjectParameter(rotor.drive, "velocityOffset", profile.speed(t))
        bar.update(t, profile.speed(t))
        return not stop["requested"]

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    simulation = exu.SimulationSettings()
    integration = simulation.timeIntegration
    integration.endTime = duration
    integration.numberOfSteps = max(1, int(round(duration / settings.step)))
    tolerance, modified = newton_defaults(model)
    if settings.relative_tolerance is not None:
        tolerance = settings.relative_tolerance
    if settings.modified_newton is not None:
        modified = settings.modified_newton
    integration.newton.relativeTolerance = tolerance
    integration.newton.absoluteTolerance = settings.absolute_tolerance
    integration.newton.useModifiedNewton = modified
    integration.generalizedAlpha.spectralRadius = settings.spectral_radius
    if settings.sparse_solver:
        simulation.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    integration.verboseMode = 0
    simulation.solution.file.write = solution_file is not None
    if solution_file is not None:
        simulation.solution.file.binary = True
        simulation.solution.file.name = solution_file
        simulation.solution.file.writePeriod = max(settings.step, duration / 2000.0)
        # positions only: the replay needs no more (the pump's 1.5 s run-up: 117 MB with
        # velocities and accelerations)
        export = simulation.solution.file.export
        export.velocities = export.accelerations = export.algebraicCoordinates = False
    simulation.solution.sensors.writePeriod = settings.step
    simulation.show.computationTime = False

    def interrupt(signum, frame):
        stop["requested"] = True

    previous = signal.signal(signal.SIGINT, interrupt)
    start = time.perf_counter()
    message = ""
    try:
        finished = mbs.SolveDynamic(simulation)
    except Exception as err:  # Exudyn raises plain exceptions when Newton fails for good
        finished, message = False, f"solver failed: {str(err).splitlines()[0][:200]}"
    finally:
        signal.signal(signal.SIGINT, previous)
        wall = time.perf_counter() - start
        bar.close()
    if stop["requested"]:
        message = "interrupted by the user"
    elif not finished and not message:
        message = "solver stopped before the end time"
    return _collect(rotor, profile, settings.step, wall, complete=not message, message=message)


def _collect(rotor: MultibodyRotor, profile, step, wall, complete, message) -> RunupResult:
    mbs = rotor.mbs
    stations = np.array(sorted(rotor.station_sensors))
    columns = [mbs.GetSensorStoredData(rotor.station_sensors[z]) for z in stations]
    n = min(len(c) for c in columns) if columns else 0
    speed_data = mbs.GetSensorStoredData(rotor.speed_sensor)
    n = min(n, len(speed_data))
    # a bearing's force may come from several connectors (an AMB's filter branch)
    forces = [sum(mbs.GetSensorStoredData(s)[:, :3] for s in sensors) for _, *sensors in
              rotor.bearing_sensors]  # time, x, y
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
        stations=stations, x=x, y=y, bearing_labels=tuple(label for label, *_ in
                                                         rotor.bearing_sensors),
        bearing_force_x=fx, bearing_force_y=fy, steps=max(n - 1, 0), wall_time=wall,
        step=step, complete=complete, message=message, shaft=rotor.shaft,
        blade_labels=tuple(label for label, *_ in rotor.blade_sensors),
        blade_tip_deflection=(np.column_stack([t[:n, 3] - r[:n, 3] for r, t in blades])
                              if blades else np.zeros((n, 0))))
    if rotor.node_sensors:
        data = [mbs.GetSensorStoredData(s) for s in rotor.node_sensors]
        m = min(len(d) for d in data)
        result.node_z = rotor.nodes_z
        result.node_x = np.column_stack([d[:m, 1] for d in data])
        result.node_y = np.column_stack([d[:m, 2] for d in data])
    return result


REPLAY_SCRIPT = '''"""Replay this run-up in Exudyn's SolutionViewer (needs a display with OpenGL).

    python replay.py

Rebuilds the multibody system from the model file and loads the solution file beside
this script. Written by `rotormbs runup`.
"""

from pathlib import Path

import exudyn.utilities as utilities
from exudyn.interactive import SolutionViewer

import rotormbs
from rotormbs.mbs.rotor import MultibodyOptions, build_multibody
from rotormbs.profiles import SpeedProfile

HERE = Path(__file__).resolve().parent
model = rotormbs.load_model({model_path!r})
rotor = build_multibody(model, SpeedProfile(**{profile!r}), stations={stations!r},
                        options=MultibodyOptions(shaft={shaft!r}))
rotor.mbs.Assemble()
solution = utilities.LoadSolutionFile(str(HERE / {solution!r}), safeMode=True)
SolutionViewer(rotor.mbs, solution)
'''


def write_runup(result: RunupResult, out_dir, model_path: str = "",
                solution_file: str | None = None, linear=None) -> list:
    """Write runup.npz, runup.csv, runup.json and the two PNGs into ``out_dir``.

    Each file is written atomically. ``solution_file`` (already complete) gets a
    ``replay.py`` beside it; ``linear`` is passed to the amplitude plot.
    """
    from pathlib import Path

    from ..export import write_atomic, write_json, write_text
    from ..plot_runup import plot_amplitude_vs_speed, plot_waterfall

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    arrays = {
        "time_s": result.time, "speed_rad_s": result.speed, "station_z_m": result.stations,
        "x_m": result.x, "y_m": result.y,
        "bearing_force_x_N": result.bearing_force_x, "bearing_force_y_N": result.bearing_force_y,
        "bearing_labels": np.array(result.bearing_labels, dtype=str),
        "blade_tip_deflection_m": result.blade_tip_deflection,
        "blade_labels": np.array(result.blade_labels, dtype=str),
    }

    def save_npz(path):
        with open(path, "wb") as handle:
            np.savez_compressed(handle, **arrays)

    written.append(write_atomic(out / "runup.npz", save_npz))
    header = ["time_s", "speed_rpm"]
    header += [f"x_{z:g}m_m" for z in result.stations] + [f"y_{z:g}m_m" for z in result.stations]
    header += [f"Fx_{b}_N" for b in result.bearing_labels]
    header += [f"Fy_{b}_N" for b in result.bearing_labels]
    header += [f"tip_{b}_m" for b in result.blade_labels]
    table = np.column_stack([result.time, result.speed * 30 / math.pi, result.x, result.y,
                             result.bearing_force_x, result.bearing_force_y,
                             result.blade_tip_deflection.reshape(len(result.time), -1)])

    def save_csv(path):
        np.savetxt(path, table, delimiter=",", header=",".join(h.replace(",", ";")
                                                              for h in header),
                   comments="", fmt="%.9g")

    written.append(write_atomic(out / "runup.csv", save_csv))
    written.append(write_json(out / "runup.json", result.summary()))
    if len(result.time) > 1:
        written.append(out / "amplitude_vs_speed.png")
        plot_amplitude_vs_speed(result, written[-1], linear=linear)
        main_station = int(np.argmax(np.max(result.orbit_radius, axis=0)))
        written.append(out / "waterfall.png")
        plot_waterfall(result, main_station, written[-1])
    if solution_file is not None and Path(solution_file).exists():
        profile = result.profile
        written.append(write_text(out / "replay.py", REPLAY_SCRIPT.format(
            model_path=str(Path(model_path).resolve()),
            profile={"kind": profile.kind, "final_speed": profile.final_speed,
                     "ramp_time": profile.ramp_time, "start_speed": profile.start_speed,
                     "times": tuple(profile.times), "speeds": tuple(profile.speeds)},
            stations=tuple(float(z) for z in result.stations),
            solution=Path(solution_file).name, shaft=result.shaft)))
    return written
