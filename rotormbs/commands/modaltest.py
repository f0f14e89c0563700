"""``rotormbs modaltest``: simulated impact test, accelerance with peaks named by energy.

::

    rotormbs modaltest MODEL --input [BODY@]POS:DOF --output [BODY@]POS:DOF
        --freq-hz START:STOP:N --out DIR [--free-free] [--speed-rpm S] [--loss-factor ETA]

writes ``modaltest.json`` (the keys of ``frf.json`` plus ``"peaks"``:
``[{"frequency_hz", "label"}]``) and ``modaltest.png`` (accelerance Bode plot, peaks
labelled). ``POS`` alone is a shaft position (m); ``turbo@POS`` one on the turbo.
"""

from __future__ import annotations

from pathlib import Path

from .arguments import (
    output_folder,
    parse_frequencies,
    parse_non_negative,
    parse_point,
    parse_speed,
)


def parse_body_point(text: str, flag: str, model=None) -> tuple:
    """``[BODY@]POS:DOF`` to ``(position_m, dof)`` or ``(body, position_m, dof)``, the
    points of :func:`rotormbs.linear.modaltest.modal_test`."""
    station, dof = parse_point(text, flag, model)
    return (*station, dof) if isinstance(station, tuple) else (station, dof)


def _run(args) -> list[Path]:
    from ..linear.modaltest import modal_test
    from ..model import load_model
    from ..plot import plot_modal_test

    out = output_folder(args)
    model = load_model(args.model)
    speed = parse_speed(args.speed_rpm, "--speed-rpm")
    freqs = parse_frequencies(args.freq_hz, "--freq-hz")
    loss_factor = parse_non_negative(args.loss_factor, "--loss-factor", example="0.005")
    result = modal_test(model, parse_body_point(args.input, "--input", model),
                        parse_body_point(args.output, "--output", model), freqs,
                        speed_rad_s=speed, free_free=args.free_free, loss_factor=loss_factor)
    result.save(out / "modaltest.json")
    plot_modal_test(result, out / "modaltest.png",
                    title=f"{model.name}: modal test, "
                          f"{'free-free' if args.free_free else 'in its bearings'}, "
                          f"{args.speed_rpm} rpm")
    return [out / "modaltest.json", out / "modaltest.png"]


def register(command) -> None:
    """Add the ``modaltest`` sub-command (see the module docstring)."""
    from ..linear.modaltest import DEFAULT_LOSS_FACTOR

    sub = command("modaltest", _run,
                  "simulated impact test: accelerance with peaks named by energy share")
    sub.add_argument("--input", required=True,
                     help="impact POS:DOF or BODY@POS:DOF (e.g. turbo@0.34:x)")
    sub.add_argument("--output", required=True,
                     help="accelerometer POS:DOF or BODY@POS:DOF")
    sub.add_argument("--freq-hz", required=True, help="START:STOP:N (Hz)")
    sub.add_argument("--free-free", action="store_true",
                     help="remove the bearings (test on soft supports, as in seed 001)")
    sub.add_argument("--speed-rpm", default="0", help="rotor speed (rpm), default 0")
    sub.add_argument("--loss-factor", default=str(DEFAULT_LOSS_FACTOR),
                     help=f"structural loss factor (default {DEFAULT_LOSS_FACTOR})")
