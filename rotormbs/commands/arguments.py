"""Parsers of the command-line values that several sub-commands share.

Each parser takes the text and the flag it came from and returns SI values (m, rad/s, Hz as
named); bad text raises :class:`~rotormbs.errors.AnalysisError` with one line that names
the flag, what was expected and what was got, which the command line prints on stderr with
exit code 2. The ``*_count`` parsers are argparse ``type`` callables instead, so argparse
reports them.

A station is ``[BODY@]POS`` with POS in m: ``0.5`` on the shaft, ``turbo@0.34`` on the
turbo; :func:`rotormbs.linear.assembly.split_station` reads it, here and in the library.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from ..errors import AnalysisError, ModelError
from ..linear.assembly import split_station
from ..linear.dofs import DOF_NAMES
from ..units import rpm_to_rad_s


def parse_range(text: str, flag: str, minimum_count: int = 1) -> np.ndarray:
    """``START:STOP:N`` to N evenly spaced values (START alone: one value)."""
    parts = text.split(":")
    try:
        if len(parts) == 1:
            values = np.array([float(parts[0])])
        elif len(parts) == 3:
            start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
            if count < minimum_count or count < 1:
                raise ValueError
            if count > 1 and not stop > start:
                raise ValueError
            values = np.linspace(start, stop, count)
        else:
            raise ValueError
    except ValueError:
        raise AnalysisError(
            f"{flag}: expected START:STOP:N with STOP > START and N >= {max(minimum_count, 1)} "
            f"(e.g. 0:10000:51), got {text!r}"
        ) from None
    if not np.all(np.isfinite(values)):
        raise AnalysisError(f"{flag}: values must be finite, got {text!r}")
    return values


def _non_negative_speeds(values_rpm: np.ndarray, flag: str) -> np.ndarray:
    if np.any(values_rpm < 0):
        raise AnalysisError(f"{flag}: speeds must not be negative, got {values_rpm.min():g} rpm")
    return values_rpm


def parse_speed(text: str, flag: str) -> float:
    """One speed >= 0 (rpm) to rad/s."""
    try:
        value = float(text)
        if not math.isfinite(value):
            raise ValueError
    except ValueError:
        raise AnalysisError(f"{flag}: expected one speed >= 0 rpm, got {text!r}") from None
    _non_negative_speeds(np.array([value]), flag)
    return rpm_to_rad_s(value)


def parse_speeds(text: str, flag: str, minimum_count: int = 2) -> np.ndarray:
    """``START:STOP:N`` speeds >= 0 (rpm) to rad/s."""
    return rpm_to_rad_s(_non_negative_speeds(parse_range(text, flag, minimum_count), flag))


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


def parse_station(text: str, flag: str) -> float | tuple[str, float]:
    """``[BODY@]POS`` to a shaft position (m) or ``(body, position_m)``."""
    body, z = split_station(text, flag)
    return z if body == "shaft" else (body, z)


def parse_shaft_position(text: str, flag: str) -> float:
    """``POS`` (or ``shaft@POS``) to a position on the shaft (m); other bodies are refused,
    for the analyses that record the shaft only."""
    try:
        station = parse_station(text, flag)
    except AnalysisError:
        station = None
    if not isinstance(station, float):
        raise AnalysisError(f"{flag}: expected a shaft position in m (e.g. 0.5), got {text!r}")
    return station


def parse_point(text: str, flag: str) -> tuple[float | tuple[str, float], str]:
    """``[BODY@]POS:DOF`` (POS in m, DOF one of x, y, rx, ry) to ``(station, dof)``, the
    station as :func:`parse_station` returns it."""
    station, _, dof = text.rpartition(":")
    try:
        if dof not in DOF_NAMES:
            raise ValueError
        return parse_station(station, flag), dof
    except (ValueError, AnalysisError):
        raise AnalysisError(
            f"{flag}: expected [BODY@]POS:DOF with POS in m and DOF one of "
            f"{', '.join(DOF_NAMES)} (e.g. 0.5:x or turbo@0.34:x), got {text!r}"
        ) from None


def parse_unbalance(text: str, flag: str):
    """``POS:MASS_TIMES_ECC:PHASE_DEG`` to an :class:`~rotormbs.model.Unbalance`."""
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
        return Unbalance(position=position, mass_eccentricity=me, phase_deg=phase)
    except ModelError as err:
        raise AnalysisError(f"{flag}: {err}") from None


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
    """The ``--out`` folder, created if needed."""
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    return out
