"""``rotormbs validate MODEL --out DIR [--speeds-rpm START:STOP:N] [--quick] [--jobs N]``:
the linear model against the Exudyn model (:func:`rotormbs.validate.run`); exit code 1 if
any check fails its tolerance."""

from __future__ import annotations

from pathlib import Path

from ..errors import AnalysisError
from ..mbs.options import BODY_FORMULATIONS
from .arguments import output_folder, parse_speeds, positive_count


class ChecksFailed(AnalysisError):
    """Some validation checks failed; the report was written."""

    def __init__(self, failed: int, total: int, written):
        super().__init__(f"{failed} of {total} validation checks failed; see the report")
        self.written = written


def _run(args) -> list[Path]:
    from ..mbs.options import MultibodyOptions
    from ..model import load_model
    from ..validate import run, write_validation

    out = output_folder(args)
    speeds = (parse_speeds(args.speeds_rpm, "--speeds-rpm", minimum_count=1)
              if args.speeds_rpm else None)
    model = load_model(args.model)
    validation = run(model, speeds, quick=args.quick, jobs=args.jobs,
                     options=MultibodyOptions(shaft=args.shaft, turbo=args.turbo))
    command = (f"rotormbs validate {args.model} --out {args.out}"
               + (f" --speeds-rpm {args.speeds_rpm}" if args.speeds_rpm else "")
               + (" --quick" if args.quick else "") + f" --shaft {args.shaft}"
               + (f" --turbo {args.turbo}" if args.turbo != "beam" else ""))
    written = write_validation(validation, out, command)
    if validation.failed:
        raise ChecksFailed(validation.failed, len(validation.checks), written)
    return written


def register(command) -> None:
    sub = command("validate", _run, "cross-validate the linear and the multibody model")
    sub.add_argument("--speeds-rpm", default=None,
                     help="START:STOP:N speeds for the Campbell check (rpm); default 0 to "
                          "1.5x the first natural frequency")
    sub.add_argument("--shaft", choices=BODY_FORMULATIONS, default="beam",
                     help="shaft formulation of the multibody model (beam)")
    sub.add_argument("--turbo", choices=BODY_FORMULATIONS, default="beam",
                     help="turbo formulation of the multibody model (beam)")
    sub.add_argument("--jobs", type=positive_count, default=1,
                     help="worker processes for the transients (1); the results do not "
                          "depend on it")
    sub.add_argument("--quick", action="store_true",
                     help="two speeds, two modes, no run-up check")
