"""``rotormbs runup MODEL --profile ramp|smooth|table --to-rpm N --duration T [--step S]
[--shaft beam|ffrf] [--turbo beam|ffrf] --out DIR``: a nonlinear run-up of the multibody
model (:func:`rotormbs.mbs.output.run_to_folder`)."""

from __future__ import annotations

from pathlib import Path

from ..errors import AnalysisError
from ..mbs.options import BODY_FORMULATIONS, DRIVES
from ..units import rpm_to_rad_s
from .arguments import output_folder, parse_positive, parse_shaft_position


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


def _profile(args, duration: float):
    from ..profiles import profile_from_cli

    if args.profile == "table":
        if not args.table:
            raise AnalysisError("--table: a table profile needs --table FILE (time_s, speed_rpm)")
        return profile_from_cli("table", 0.0, 1.0, _table(args.table))
    if args.to_rpm is None:
        raise AnalysisError(f"--to-rpm: the {args.profile} profile needs a final speed")
    ramp = parse_positive(args.ramp_time, "--ramp-time") if args.ramp_time else duration
    top_speed = rpm_to_rad_s(parse_positive(args.to_rpm, "--to-rpm"))
    return profile_from_cli(args.profile, top_speed, ramp)


def _run(args) -> list[Path]:
    from ..model import load_model

    duration = parse_positive(args.duration, "--duration")
    profile = _profile(args, duration)
    step = parse_positive(args.step, "--step") if args.step else None
    stations = tuple(parse_shaft_position(s, "--station") for s in args.station)
    model = load_model(args.model)
    out = output_folder(args)

    from ..mbs.options import MultibodyOptions
    from ..mbs.output import run_to_folder

    result, written = run_to_folder(
        model, args.model, profile, duration, out, step=step, stations=stations,
        options=MultibodyOptions(shaft=args.shaft, turbo=args.turbo, drive=args.drive),
        progress=not args.quiet)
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
    sub.add_argument("--drive", choices=DRIVES, default="speed",
                     help="speed: prescribed speed; torque: motor torque from a proportional "
                          "speed controller (5 Hz bandwidth) following the profile")
    sub.add_argument("--shaft", choices=BODY_FORMULATIONS, default="beam",
                     help="shaft formulation: geometrically exact beam (beam, default) or "
                          "flexible FFRF body of a 3-D mesh (ffrf)")
    sub.add_argument("--turbo", choices=BODY_FORMULATIONS, default="beam",
                     help="turbo formulation, as for --shaft (beam); blade rows are always "
                          "geometrically exact beams")
    sub.add_argument("--quiet", action="store_true", help="no progress line")
