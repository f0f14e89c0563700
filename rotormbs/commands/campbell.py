"""``rotormbs campbell MODEL --speeds-rpm START:STOP:N [--modes N] [--orders 1,2] --out
DIR``: Campbell diagram and critical speeds; writes ``campbell.json`` and
``campbell.png`` (modes labelled by kinetic energy)."""

from __future__ import annotations

from pathlib import Path

from .arguments import (
    output_folder,
    parse_orders,
    parse_speeds,
    positive_count,
    warn,
    warn_fewer_modes,
)


def _run(args) -> list[Path]:
    from ..linear.assembly import assemble
    from ..linear.campbell import campbell
    from ..linear.energy import mode_labels
    from ..model import load_model
    from ..plot import plot_campbell_labelled

    out = output_folder(args)
    model = load_model(args.model)
    speeds = parse_speeds(args.speeds_rpm, "--speeds-rpm")
    orders = parse_orders(args.orders, "--orders")
    system = assemble(model)
    result = campbell(system, speeds, n_modes=args.modes, orders=orders)
    warn_fewer_modes(args.command, args.modes, result.eigenvalues.shape[1])
    warn(args.command, result.instability())
    result.save(out / "campbell.json")
    _, labels, _ = mode_labels(system, speeds[0], args.modes)
    plot_campbell_labelled(result, labels, out / "campbell.png",
                           title=f"{model.name}: Campbell diagram")
    return [out / "campbell.json", out / "campbell.png"]


def register(command) -> None:
    """Add the ``campbell`` sub-command (see the module docstring)."""
    sub = command("campbell", _run, "Campbell diagram and critical speeds")
    sub.add_argument("--speeds-rpm", required=True, help="START:STOP:N (rpm)")
    sub.add_argument("--modes", type=positive_count, default=8, help="tracked modes (8)")
    sub.add_argument("--orders", default="1", help="excitation orders, e.g. 1,2 (1)")
