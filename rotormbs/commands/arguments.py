"""Parsers of the command-line values that several sub-commands share, and their vocabulary.

Each parser takes the text and the flag it came from and returns SI values (m, rad/s, Hz as
named); bad text raises :class:`~rotormbs.errors.AnalysisError` with one line that names
the flag, what was expected and what was got, which the command line prints on stderr with
exit code 2. The ``*_count`` parsers are argparse ``type`` callables instead, so argparse
reports them.

The vocabulary, the same in every command (the README's "Command line" states it once):

- ``--speed-rpm S``: one speed (rpm); a range given to it is refused with a hint.
- ``--speeds-rpm S`` or ``--speeds-rpm START:STOP:N``: speeds (rpm), N evenly spaced.
- ``--to-rpm N``: the final speed of a run-up profile (rpm).
- ``--freq-hz START:STOP:N``: frequencies (Hz). Negative numbers are values, not options:
  ``--freq-hz -5:100:50`` reaches the parser (and is refused as a negative frequency).
- A station is ``[BODY@]POS`` with POS in m: ``0.5`` on the shaft, ``turbo@0.34`` on the
  turbo (:func:`rotormbs.linear.assembly.split_station` reads it, here and in the library);
  ``--station`` takes one. A point is ``STATION:DOF`` with DOF one of x, y, rx, ry; the
  ``--input`` and ``--output`` of frf and modaltest take one.
- ``--out DIR``: the output folder, checked (and created) before any computation.
- ``--animation every:N|strobe``: the frames of a run-up animation, one every N recorded
  samples or once per revolution at equal rotor angle (:mod:`rotormbs.runup_frames`).

A flag of the wrong form for a command (``--speeds-rpm`` to modal, ``--speed-rpm`` to
campbell) is refused with the form that command takes.
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
from pathlib import Path

import numpy as np

from ..errors import AnalysisError, ModelError
from ..linear.assembly import check_station, split_station
from ..linear.dofs import DOF_NAMES
from ..units import rpm_to_rad_s

#: Largest number of points in a START:STOP:N range: more would not fit in memory for the
#: analyses that hold a response or a mode set per point.
MAX_RANGE_POINTS = 100_000

#: Largest speed accepted on the command line (rpm): ten times the fastest machine rotors
#: (about 1e6 rpm); beyond it the analyses only overflow.
MAX_SPEED_RPM = 1e7

#: The speed options and what each takes; :func:`add_wrong_form_hints` refuses the ones a
#: command does not have, naming the ones it has.
SPEED_FLAGS = {
    "--speed-rpm": "one speed S (rpm)",
    "--speeds-rpm": "speeds S or START:STOP:N (rpm)",
    "--to-rpm": "the final speed N of the run-up profile (rpm)",
}


def parse_range(text: str, flag: str, minimum_count: int = 1) -> np.ndarray:
    """``START:STOP:N`` to N evenly spaced values (START alone: one value)."""
    parts = text.split(":")
    try:
        if len(parts) == 1:
            values = np.array([float(parts[0])])
        elif len(parts) == 3:
            start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
            if count < minimum_count or count < 1 or count > MAX_RANGE_POINTS:
                raise ValueError
            if count > 1 and not stop > start:
                raise ValueError
            values = np.linspace(start, stop, count)
        else:
            raise ValueError
    except ValueError:
        raise AnalysisError(
            f"{flag}: expected START:STOP:N with STOP > START and {max(minimum_count, 1)} <= N "
            f"<= {MAX_RANGE_POINTS} (e.g. 0:10000:51), got {text!r}"
        ) from None
    if not np.all(np.isfinite(values)):
        raise AnalysisError(f"{flag}: values must be finite, got {text!r}")
    return values


def check_speeds_rpm(values_rpm: np.ndarray, flag: str) -> np.ndarray:
    """Speeds (rpm) that are neither negative nor above :data:`MAX_SPEED_RPM`."""
    values_rpm = np.asarray(values_rpm, dtype=float)
    if np.any(values_rpm < 0):
        raise AnalysisError(f"{flag}: speeds must not be negative, got {values_rpm.min():g} rpm")
    if np.any(values_rpm > MAX_SPEED_RPM):
        raise AnalysisError(f"{flag}: expected speeds up to {MAX_SPEED_RPM:g} rpm (faster than "
                            f"any machine rotor), got {values_rpm.max():g} rpm")
    return values_rpm


def parse_speed(text: str, flag: str) -> float:
    """One speed >= 0 (rpm) to rad/s; a range is refused with a hint to ``--speeds-rpm``."""
    if ":" in text:
        raise AnalysisError(f"{flag}: expected one speed >= 0 rpm, got the range {text!r}; "
                            "START:STOP:N speeds are --speeds-rpm, of campbell, unbalance "
                            "and validate")
    try:
        value = float(text)
        if not math.isfinite(value):
            raise ValueError
    except ValueError:
        raise AnalysisError(f"{flag}: expected one speed >= 0 rpm, got {text!r}") from None
    check_speeds_rpm(np.array([value]), flag)
    return rpm_to_rad_s(value)


def parse_speeds(text: str, flag: str, minimum_count: int = 2) -> np.ndarray:
    """``START:STOP:N`` speeds >= 0 (rpm) to rad/s."""
    return rpm_to_rad_s(check_speeds_rpm(parse_range(text, flag, minimum_count), flag))


def parse_frequencies(text: str, flag: str) -> np.ndarray:
    """``START:STOP:N`` frequencies >= 0 (Hz), N >= 2; returned in Hz."""
    frequencies = parse_range(text, flag, minimum_count=2)
    if np.any(frequencies < 0):
        raise AnalysisError(f"{flag}: frequencies must not be negative, got {text!r}")
    return frequencies


def parse_orders(text: str, flag: str) -> tuple[float, ...]:
    """Excitation orders, positive numbers separated by commas (``1,2``)."""
    try:
        orders = tuple(float(o) for o in text.split(","))
        if not all(o > 0 and math.isfinite(o) for o in orders):
            raise ValueError
    except ValueError:
        raise AnalysisError(
            f"{flag}: expected positive numbers separated by commas (e.g. 1,2), got {text!r}"
        ) from None
    return orders


def parse_positive(text: str, flag: str) -> float:
    """A finite number > 0."""
    try:
        value = float(text)
        if not (value > 0 and math.isfinite(value)):
            raise ValueError
    except ValueError:
        raise AnalysisError(f"{flag}: expected a positive number, got {text!r}") from None
    return value


def parse_non_negative(text: str, flag: str, example: str) -> float:
    """A finite number >= 0; ``example`` is a typical value shown in the message."""
    try:
        value = float(text)
        if not (value >= 0 and math.isfinite(value)):
            raise ValueError
    except ValueError:
        raise AnalysisError(
            f"{flag}: expected a number >= 0 (e.g. {example}), got {text!r}"
        ) from None
    return value


def parse_station(text: str, flag: str, model=None) -> float | tuple[str, float]:
    """``[BODY@]POS`` to a shaft position (m) or ``(body, position_m)``; with ``model``, the
    station must lie on one of its bodies (the message names ``flag``)."""
    body, z = split_station(text, flag)
    if model is not None:
        check_station(model, (body, z), flag)
    return z if body == "shaft" else (body, z)


def parse_shaft_position(text: str, flag: str, model=None) -> float:
    """``POS`` (or ``shaft@POS``) to a position on the shaft (m); other bodies are refused,
    for the analyses that record the shaft only. With ``model``, POS must be on its shaft."""
    try:
        station = parse_station(text, flag)
    except AnalysisError:
        station = None
    if not isinstance(station, float):
        raise AnalysisError(f"{flag}: expected a shaft position in m (e.g. 0.5), got {text!r}")
    if model is not None:
        check_station(model, station, flag)
    return station


def parse_point(text: str, flag: str, model=None) -> tuple[float | tuple[str, float], str]:
    """``[BODY@]POS:DOF`` (POS in m, DOF one of x, y, rx, ry) to ``(station, dof)``, the
    station as :func:`parse_station` returns it (on ``model``'s bodies when given)."""
    station, _, dof = text.rpartition(":")
    try:
        if dof not in DOF_NAMES:
            raise ValueError
        station = parse_station(station, flag)
    except (ValueError, AnalysisError):
        raise AnalysisError(
            f"{flag}: expected [BODY@]POS:DOF with POS in m and DOF one of "
            f"{', '.join(DOF_NAMES)} (e.g. 0.5:x or turbo@0.34:x), got {text!r}"
        ) from None
    if model is not None:
        check_station(model, station, flag)
    return station, dof


def parse_unbalance(text: str, flag: str, model=None):
    """``POS:MASS_TIMES_ECC:PHASE_DEG`` to an :class:`~rotormbs.model.Unbalance` (POS on
    ``model``'s shaft when given)."""
    from ..model import Unbalance

    parts = text.split(":")
    try:
        if len(parts) != 3:
            raise ValueError
        position = parse_shaft_position(parts[0], flag)
        me, phase = float(parts[1]), float(parts[2])
    except (ValueError, AnalysisError):
        raise AnalysisError(
            f"{flag}: expected POS:MASS_TIMES_ECC:PHASE_DEG (m, kg m, deg; e.g. 0.5:1e-4:0), "
            f"got {text!r}"
        ) from None
    try:
        unbalance = Unbalance(position=position, mass_eccentricity=me, phase_deg=phase)
    except ModelError as err:
        raise AnalysisError(f"{flag}: {err}") from None
    if model is not None:
        check_station(model, position, flag)
    return unbalance


def parse_animation(text: str, flag: str):
    """``every:N`` (N a whole number >= 1) or ``strobe`` to a
    :class:`~rotormbs.runup_frames.FrameSampling`."""
    from ..runup_frames import FrameSampling

    kind, _, count = text.partition(":")
    try:
        if kind == "strobe" and not count:
            return FrameSampling("strobe")
        if kind != "every" or not count.isdigit():
            raise ValueError
        return FrameSampling("every", int(count))
    except ValueError:
        raise AnalysisError(f"{flag}: expected every:N (one frame every N recorded samples, "
                            f"N >= 1) or strobe (one frame per revolution), got {text!r}"
                            ) from None


def _count(value: str, minimum: int) -> int:
    try:
        count = int(value)
    except ValueError:
        count = minimum - 1
    if count < minimum:
        raise argparse.ArgumentTypeError(f"expected a whole number >= {minimum}, got {value!r}")
    return count


def positive_count(value: str) -> int:
    """argparse type: a whole number >= 1."""
    return _count(value, 1)


def non_negative_count(value: str) -> int:
    """argparse type: a whole number >= 0."""
    return _count(value, 0)


def output_folder(args: argparse.Namespace) -> Path:
    """The ``--out`` folder, created if needed and checked to be writable; every command
    calls it before it computes anything, so that a bad folder costs no computation."""
    text = args.out
    if not text or not text.strip():
        raise AnalysisError(f"--out: expected a folder path, got {text!r}")
    out = Path(text)
    for parent in (out, *out.parents):
        if parent.exists() and not parent.is_dir():
            what = "is" if parent == out else f"is under {str(parent)!r}, which is"
            raise AnalysisError(f"--out {text}: expected a folder, but it {what} a file")
    try:
        out.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as err:
        raise AnalysisError(f"--out {text}: expected a writable folder, got "
                            f"{err.strerror or type(err).__name__}") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise AnalysisError(f"--out {text}: expected a writable folder, got one without "
                            "write permission")
    return out


class _WrongForm(argparse.Action):
    """An option a command does not take: refused with the form it takes instead."""

    def __init__(self, option_strings, dest, hint: str, **kwargs):
        super().__init__(option_strings, dest, nargs="?", help=argparse.SUPPRESS, **kwargs)
        self.hint = hint

    def __call__(self, parser, namespace, values, option_string=None):
        parser.error(f"{option_string}: {self.hint}")


def refuse_option(sub: argparse.ArgumentParser, flag: str, hint: str) -> None:
    """Make ``flag`` an error on ``sub`` whose message is ``"{flag}: {hint}"``."""
    sub.add_argument(flag, action=_WrongForm, hint=hint, dest=f"refused_{flag.strip('-')}")


def add_wrong_form_hints(sub: argparse.ArgumentParser, command: str) -> None:
    """Refuse each speed option of :data:`SPEED_FLAGS` that ``sub`` does not have, naming
    the ones it has."""
    present = {flag for action in sub._actions for flag in action.option_strings}
    own = [f"{flag} takes {what}" for flag, what in SPEED_FLAGS.items() if flag in present]
    for flag in SPEED_FLAGS:
        if flag not in present:
            takes = "; ".join(own) if own else "no speed options"
            refuse_option(sub, flag, f"{command} has no {flag}; {takes}")


def join_negative_values(argv: list[str]) -> list[str]:
    """``--flag -5:100:50`` to ``--flag=-5:100:50``, so that argparse reads a value that
    starts with a minus sign (a negative number or range) as the value, not as an option."""
    joined: list[str] = []
    for token in argv:
        previous = joined[-1] if joined else ""
        if (len(token) > 1 and token[0] == "-" and (token[1].isdigit() or token[1] == ".")
                and previous.startswith("--") and "=" not in previous and previous != "--"):
            joined[-1] = f"{previous}={token}"
        else:
            joined.append(token)
    return joined


def warn(command: str, message: str) -> None:
    """One warning line on stderr: ``rotormbs COMMAND: warning: MESSAGE``."""
    import sys

    if message:
        print(f"rotormbs {command}: warning: {message}", file=sys.stderr, flush=True)


def warn_fewer_modes(command: str, asked: int, found: int) -> None:
    """Say so when the model has fewer oscillating modes than ``--modes`` asked for."""
    if found < asked:
        warn(command, f"--modes {asked}: the model has {found} oscillating modes; "
                      f"{found} are reported")
