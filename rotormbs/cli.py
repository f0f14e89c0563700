"""Command line: ``rotormbs modal|campbell|frf|unbalance MODEL ... --out DIR``.

Bad input (model file, ranges, stations) ends with exit code 2 and one line on stderr that
names the file or flag, the item and the field; never a traceback.
"""

from __future__ import annotations

import argparse
import sys
from importlib import import_module
from pathlib import Path

from .commands.arguments import (
    output_folder,
    parse_frequencies,
    parse_orders,
    parse_point,
    parse_shaft_position,
    parse_speed,
    parse_speeds,
    parse_unbalance,
    positive_count,
)
from .errors import AnalysisError, ModelError

EXIT_BAD_INPUT = 2
EXIT_INCOMPLETE = 1  # a long run stopped early; its files cover what was computed

#: Further sub-commands, each a module ``rotormbs.commands.NAME`` with
#: ``register(command)``; ``command(name, handler, help)`` returns a sub-parser that already
#: has MODEL and ``--out``, and ``handler(args)`` returns the list of files it wrote.
COMMAND_MODULES: tuple[str, ...] = ("runup", "modaltest", "validate", "couple", "verify")


class _Parser(argparse.ArgumentParser):
    """Argument parser whose errors are one line on stderr."""

    def error(self, message):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


def _cmd_modal(args) -> list[Path]:
    from .linear.assembly import assemble
    from .linear.modal import modal
    from .model import load_model
    from .plot import plot_body_modes, plot_modes

    model = load_model(args.model)
    speed = parse_speed(args.speed_rpm, "--speed-rpm")
    system = assemble(model)
    result = modal(system, speed, n_modes=args.modes)
    _warn_divergence(result.diverging_roots, args.command)
    out = output_folder(args)
    result.save(out / "modal.json")
    title = f"{model.name}: mode shapes at {args.speed_rpm} rpm"
    if system.bodies is None:
        plot_modes(result, out / "modal.png", title=title)
    else:
        plot_body_modes(result, system.node_body, path=out / "modal.png", title=title)
    return [out / "modal.json", out / "modal.png"]


def _warn_divergence(roots, command: str) -> None:
    if len(roots):
        print(f"rotormbs {command}: warning: {len(roots)} real eigenvalue(s) > 0 "
              f"(largest {max(roots):.4g} 1/s): the rotor diverges statically; check the "
              f"bearing stiffness (an AMB needs k_i*kp > |k_s|)", file=sys.stderr)


def _cmd_campbell(args) -> list[Path]:
    from .linear.assembly import assemble
    from .linear.campbell import campbell
    from .linear.energy import mode_labels
    from .model import load_model
    from .plot import plot_campbell_labelled

    model = load_model(args.model)
    speeds = parse_speeds(args.speeds_rpm, "--speeds-rpm")
    orders = parse_orders(args.orders, "--orders")
    system = assemble(model)
    result = campbell(system, speeds, n_modes=args.modes, orders=orders)
    out = output_folder(args)
    result.save(out / "campbell.json")
    _, labels, _ = mode_labels(system, speeds[0], args.modes)
    plot_campbell_labelled(result, labels, out / "campbell.png",
                           title=f"{model.name}: Campbell diagram")
    return [out / "campbell.json", out / "campbell.png"]


def _cmd_frf(args) -> list[Path]:
    from .linear.response import frf
    from .model import load_model
    from .plot import plot_frf

    model = load_model(args.model)
    speed = parse_speed(args.speed_rpm, "--speed-rpm")
    result = frf(model, speed, parse_point(args.input, "--input"),
                 parse_point(args.output, "--output"),
                 parse_frequencies(args.freq_hz, "--freq-hz"))
    out = output_folder(args)
    result.save(out / "frf.json")
    plot_frf(result, out / "frf.png")
    return [out / "frf.json", out / "frf.png"]


def _cmd_unbalance(args) -> list[Path]:
    from .linear.response import unbalance_response
    from .model import load_model
    from .plot import plot_unbalance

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


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="rotormbs", description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def command(name, handler, help_text):
        sub = commands.add_parser(name, help=help_text, description=help_text)
        sub.add_argument("model", help="model file (TOML, SI units)")
        sub.add_argument("--out", required=True, help="output folder (created if needed)")
        sub.set_defaults(handler=handler)
        return sub

    sub = command("modal", _cmd_modal, "natural frequencies, damping and whirl at a speed")
    sub.add_argument("--speed-rpm", required=True, help="rotor speed (rpm)")
    sub.add_argument("--modes", type=positive_count, default=8, help="number of modes (8)")

    sub = command("campbell", _cmd_campbell, "Campbell diagram and critical speeds")
    sub.add_argument("--speeds-rpm", required=True, help="START:STOP:N (rpm)")
    sub.add_argument("--modes", type=positive_count, default=8, help="tracked modes (8)")
    sub.add_argument("--orders", default="1", help="excitation orders, e.g. 1,2 (1)")

    sub = command("frf", _cmd_frf, "frequency response between two stations")
    sub.add_argument("--speed-rpm", required=True, help="rotor speed (rpm)")
    sub.add_argument("--input", required=True, help="POS:DOF, DOF one of x, y, rx, ry")
    sub.add_argument("--output", required=True, help="POS:DOF, DOF one of x, y, rx, ry")
    sub.add_argument("--freq-hz", required=True, help="START:STOP:N (Hz)")

    sub = command("unbalance", _cmd_unbalance, "synchronous unbalance response over speed")
    sub.add_argument("--speeds-rpm", required=True, help="START:STOP:N (rpm)")
    sub.add_argument("--unbalance", action="append", default=[],
                     help="POS:MASS_TIMES_ECC:PHASE_DEG (m, kg m, deg); repeatable; "
                          "default: the model's [[unbalance]] items")
    sub.add_argument("--output", required=True, help="shaft station position (m)")

    for name in COMMAND_MODULES:
        import_module(f"rotormbs.commands.{name}").register(command)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        written = args.handler(args)
    except (ModelError, AnalysisError) as err:
        partial = getattr(err, "written", None)
        for path in partial or ():
            print(f"wrote {path}")
        print(f"rotormbs {args.command}: error: {err}", file=sys.stderr)
        return EXIT_INCOMPLETE if partial is not None else EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"rotormbs {args.command}: interrupted; files already written are complete",
              file=sys.stderr)
        return 130
    for path in written:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

