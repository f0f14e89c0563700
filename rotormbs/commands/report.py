"""``rotormbs report MODEL --operating-rpm MIN:MAX --out DIR [--probe POS ...]
[--clearance POS:DIAMETRAL_CLEARANCE_M ...]``: API unbalance response (amplification
factors, separation margins, vibration and clearance limits), undamped critical speed map
and level-1 stability (:func:`rotormbs.report.run`); writes ``report.json``, the PNGs and
``report.md``; exit code 1 if a criterion fails."""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import AnalysisError
from .arguments import output_folder, parse_positive, parse_shaft_position, positive_count


class CriteriaFailed(AnalysisError):
    """Some API criteria failed; the report was written."""

    def __init__(self, failed: int, written):
        super().__init__(f"{failed} criteria failed; see report.md")
        self.written = written


def parse_operating_range(text: str, flag: str) -> tuple[float, float]:
    """``MIN:MAX`` (rpm) with 0 < MIN <= MAX."""
    try:
        low, high = (float(v) for v in text.split(":"))
        if not (0 < low <= high and math.isfinite(high)):
            raise ValueError
    except ValueError:
        raise AnalysisError(
            f"{flag}: expected MIN:MAX in rpm with 0 < MIN <= MAX (e.g. 3000:4000), "
            f"got {text!r}") from None
    return low, high


def parse_clearance(text: str, flag: str) -> tuple[float, float]:
    """``POS:DIAMETRAL_CLEARANCE_M`` (m, m) on the shaft."""
    position, _, clearance = text.partition(":")
    try:
        return parse_shaft_position(position, flag), parse_positive(clearance, flag)
    except AnalysisError:
        raise AnalysisError(
            f"{flag}: expected POS:DIAMETRAL_CLEARANCE_M (m, m; e.g. 0.75:4e-4), "
            f"got {text!r}") from None


def _run(args) -> list[Path]:
    from ..model import load_model
    from ..model.stability import load_stability
    from ..report import run, write_report

    out = output_folder(args)
    operating = parse_operating_range(args.operating_rpm, "--operating-rpm")
    clearances = [parse_clearance(c, "--clearance") for c in args.clearance]
    fraction = parse_positive(args.clearance_fraction, "--clearance-fraction")
    multiple = parse_positive(args.unbalance_multiple, "--unbalance-multiple")
    max_rpm = parse_positive(args.max_rpm, "--max-rpm") if args.max_rpm else None
    model = load_model(args.model)
    probes = [parse_shaft_position(p, "--probe", model) for p in args.probe] or None
    stability = load_stability(args.model)
    report = run(model, operating, stability=stability, probes=probes, clearances=clearances,
                 clearance_fraction=fraction, n_modes=args.modes, max_rpm=max_rpm,
                 unbalance_multiple=multiple)
    command = " ".join(["rotormbs report", args.model, "--operating-rpm", args.operating_rpm,
                        "--out", args.out]
                       + [f"--probe {p}" for p in args.probe]
                       + [f"--clearance {c}" for c in args.clearance])
    written = write_report(report, out, command)
    if report.failures:
        raise CriteriaFailed(len(report.failures), written)
    return written


def register(command) -> None:
    """Add the ``report`` sub-command (see the module docstring)."""
    sub = command("report", _run, "API unbalance response, critical speed map, level-1 "
                                  "stability")
    sub.add_argument("--operating-rpm", required=True,
                     help="MIN:MAX, minimum operating and maximum continuous speed (rpm)")
    sub.add_argument("--probe", action="append", default=[],
                     help="probe position on the shaft (m); repeatable; default the bearings")
    sub.add_argument("--clearance", action="append", default=[],
                     help="POS:DIAMETRAL_CLEARANCE_M (m, m); repeatable")
    sub.add_argument("--clearance-fraction", default="0.75",
                     help="share of the diametral clearance allowed, peak-to-peak (0.75)")
    sub.add_argument("--modes", type=positive_count, default=2,
                     help="forward modes that get a test unbalance (2)")
    sub.add_argument("--max-rpm", default=None,
                     help="top of the speed sweep (rpm); default 1.5 x MAX")
    sub.add_argument("--unbalance-multiple", default="1",
                     help="multiple of the 6350 W/N g mm test unbalance (1)")
