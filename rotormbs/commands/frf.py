"""``rotormbs frf MODEL --speed-rpm S --input [BODY@]POS:DOF --output [BODY@]POS:DOF
--freq-hz START:STOP:N --out DIR``: frequency response between two stations; writes
``frf.json`` and ``frf.png`` (Bode plot)."""

from __future__ import annotations

from pathlib import Path

from .arguments import output_folder, parse_frequencies, parse_point, parse_speed


def _run(args) -> list[Path]:
    from ..linear.response import frf
    from ..model import load_model
    from ..plot import plot_frf

    out = output_folder(args)
    model = load_model(args.model)
    speed = parse_speed(args.speed_rpm, "--speed-rpm")
    result = frf(model, speed, parse_point(args.input, "--input", model),
                 parse_point(args.output, "--output", model),
                 parse_frequencies(args.freq_hz, "--freq-hz"))
    result.save(out / "frf.json")
    plot_frf(result, out / "frf.png")
    return [out / "frf.json", out / "frf.png"]


def register(command) -> None:
    """Add the ``frf`` sub-command (see the module docstring)."""
    sub = command("frf", _run, "frequency response between two stations")
    sub.add_argument("--speed-rpm", required=True, help="rotor speed (rpm)")
    sub.add_argument("--input", required=True,
                     help="[BODY@]POS:DOF, DOF one of x, y, rx, ry (e.g. 0.5:x)")
    sub.add_argument("--output", required=True,
                     help="[BODY@]POS:DOF, DOF one of x, y, rx, ry (e.g. turbo@0.34:x)")
    sub.add_argument("--freq-hz", required=True, help="START:STOP:N (Hz)")
