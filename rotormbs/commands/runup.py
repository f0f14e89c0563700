"""``rotormbs runup MODEL --profile ramp|smooth|table --to-rpm N --duration T [--step S]
[--shaft beam|ffrf] --out DIR``: a nonlinear run-up of the multibody model."""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

from ..errors import AnalysisError
from ..units import rpm_to_rad_s
from .arguments import output_folder, parse_positive, parse_shaft_position

#: Values of ``--shaft`` (``rotormbs.mbs.rotor.SHAFT_FORMULATIONS``, kept here so that
#: the parser is built without importing the multibody package).
SHAFT_CHOICES = ("ffrf", "beam")


def _table(path: str) -> list[tuple[float, float]]:
    """Two columns, time (s) and speed (rpm), comma or blank separated; '#' comments."""
    import numpy as np

    try:
        data = np.loadtxt(path, delimiter=None if "," not in Path(path).read_text() else ",",
                          comments="#", ndmin=2)
    except (OSError, ValueError) as err:
        raise AnalysisError(f"--table {path}: expected two columns time_s, speed_rpm ({err})"
                            ) from None
    if data.shape[1] != 2:
        raise AnalysisError(f"--table {path}: expected two columns time_s, speed_rpm, got "
                            f"{data.shape[1]}")
    return [(float(t), float(rpm_to_rad_s(w))) for t, w in data]


def _run(args) -> list[Path]:
    from ..linear.response import unbalance_response
    from ..mbs.rotor import MultibodyOptions
    from ..mbs.runup import IntegratorSettings, simulate_runup, write_runup
    from ..model import load_model
    from ..plot_runup import write_animation
    from ..profiles import profile_from_cli

    model = load_model(args.model)
    duration = parse_positive(args.duration, "--duration")
    if args.profile == "table":
        if not args.table:
            raise AnalysisError("--table: a table profile needs --table FILE (time_s, speed_rpm)")
        profile = profile_from_cli("table", 0.0, 1.0, _table(args.table))
    else:
        if args.to_rpm is None:
            raise AnalysisError(f"--to-rpm: the {args.profile} profile needs a final speed")
        ramp = parse_positive(args.ramp_time, "--ramp-time") if args.ramp_time else duration
        top_speed = rpm_to_rad_s(parse_positive(args.to_rpm, "--to-rpm"))
        profile = profile_from_cli(args.profile, top_speed, ramp)
    top_hz = max(profile.top_speed / (2 * math.pi), 1.0)
    step = (parse_positive(args.step, "--step") if args.step
            else min(1e-3, 1.0 / (40.0 * top_hz)))
    stations = tuple(parse_shaft_position(s, "--station") for s in args.station)
    out = output_folder(args)
    # The solver writes its solution file progressively: it goes under a temporary name and
    # is renamed only once the run has ended, complete or not.
    handle, partial = tempfile.mkstemp(prefix=".solution.", suffix=".sol", dir=out)
    os.close(handle)
    try:
        result = simulate_runup(model, profile, duration, IntegratorSettings(step=step),
                                stations=stations,
                                options=MultibodyOptions(shaft=args.shaft, drive=args.drive),
                                progress=not args.quiet,
                                solution_file=partial, node_sensors=True)
        solution = out / "solution.sol"
        os.replace(partial, solution)
    finally:
        Path(partial).unlink(missing_ok=True)
    linear = None
    if model.unbalances and len(result.speed):
        import numpy as np

        speeds = np.linspace(max(float(result.speed.min()), 1.0), float(result.speed.max()), 200)
        linear = {}
        for z in result.stations:
            response = unbalance_response(model, speeds, float(z))
            linear[float(z)] = (speeds, response.major_semi_axis)
    written = write_runup(result, out, args.model, str(solution), linear=linear)
    written.append(solution)
    if len(result.time) > 1:
        written.append(out / "animation.gif")
        write_animation(result, written[-1])
    if not result.complete:
        raise _Incomplete(result.message, written)
    return written


class _Incomplete(AnalysisError):
    """The run ended early; its files are complete for the time computed."""

    def __init__(self, message, written):
        super().__init__(f"run-up ended early ({message}); the files in the output folder "
                         "cover the time computed so far")
        self.written = written


def register(command) -> None:
    sub = command("runup", _run, "nonlinear run-up transient of the multibody model")
    sub.add_argument("--profile", choices=("ramp", "smooth", "table"), default="ramp",
                     help="speed profile (ramp)")
    sub.add_argument("--to-rpm", default=None, help="final speed (rpm)")
    sub.add_argument("--duration", required=True, help="simulated time (s)")
    sub.add_argument("--ramp-time", default=None,
                     help="duration of the ramp (s); default: the whole duration")
    sub.add_argument("--table", default=None, help="time_s, speed_rpm table for --profile table")
    sub.add_argument("--step", default=None,
                     help="time step (s); default 1/40 of a revolution at top speed, <= 1 ms")
    sub.add_argument("--station", action="append", default=[],
                     help="extra shaft position (m) to record; repeatable")
    sub.add_argument("--drive", choices=("speed", "torque"), default="speed",
                     help="speed: prescribed speed; torque: motor torque from a proportional "
                          "speed controller (5 Hz bandwidth) following the profile")
    sub.add_argument("--shaft", choices=SHAFT_CHOICES, default="beam",
                     help="shaft formulation: geometrically exact beam (beam, default) or "
                          "flexible FFRF body of a 3-D mesh (ffrf)")
    sub.add_argument("--quiet", action="store_true", help="no progress line")
