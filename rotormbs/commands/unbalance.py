"""``rotormbs unbalance MODEL --speeds-rpm START:STOP:N [--unbalance POS:ME:PHASE ...]
--output POS --out DIR``: synchronous unbalance response over speed at a shaft station;
writes ``unbalance.json`` and ``unbalance.png``."""

from __future__ import annotations

from pathlib import Path

from .arguments import output_folder, parse_shaft_position, parse_speeds, parse_unbalance


def _run(args) -> list[Path]:
    from ..linear.response import unbalance_response
    from ..model import load_model
    from ..plot import plot_unbalance

    model = load_model(args.model)
    speeds = parse_speeds(args.speeds_rpm, "--speeds-rpm")
    unbalances = [parse_unbalance(u, "--unbalance") for u in args.unbalance] or None
    output = parse_shaft_position(args.output, "--output")
    result = unbalance_response(model, speeds, output, unbalances)
    out = output_folder(args)
    result.save(out / "unbalance.json")
    plot_unbalance(result, out / "unbalance.png",
                   title=f"{model.name}: unbalance response at {output:g} m")
    return [out / "unbalance.json", out / "unbalance.png"]


def register(command) -> None:
    """Add the ``unbalance`` sub-command (see the module docstring)."""
    sub = command("unbalance", _run, "synchronous unbalance response over speed")
    sub.add_argument("--speeds-rpm", required=True, help="START:STOP:N (rpm)")
    sub.add_argument("--unbalance", action="append", default=[],
                     help="POS:MASS_TIMES_ECC:PHASE_DEG (m, kg m, deg); repeatable; "
                          "default: the model's [[unbalance]] items")
    sub.add_argument("--output", required=True, help="shaft station position (m)")
