"""Checks shared by the model items and the model-file reader.

Every check raises :class:`~rotormbs.errors.ModelError` with a message that names the field,
what was expected and what was received; :func:`_where` prefixes the file and the item.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from contextlib import contextmanager

from ..errors import ModelError, _numerical_reason

#: Whole numbers beyond this are refused: numpy cannot hold them as 64-bit integers.
_LARGEST_INTEGER = 2**63 - 1


def _number(name: str, value, unit: str = "") -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ModelError(f"{name} must be a number{_in(unit)}, got {value!r}")
    if isinstance(value, int) and abs(value) > _LARGEST_INTEGER:
        raise ModelError(f"{name} must be a number{_in(unit)} written as a float (e.g. "
                         f"{float(value):g}) when it is this large, got the integer {value}")
    if not math.isfinite(value):
        raise ModelError(f"{name} must be finite, got {value!r}")
    return float(value)


def _in(unit: str) -> str:
    return f" (in {unit})" if unit else ""


def _positive(name: str, value, unit: str = "") -> float:
    value = _number(name, value, unit)
    if value <= 0.0:
        raise ModelError(f"{name} must be positive, got {value:g}{_sp(unit)}")
    return value


def _non_negative(name: str, value, unit: str = "") -> float:
    value = _number(name, value, unit)
    if value < 0.0:
        raise ModelError(f"{name} must not be negative, got {value:g}{_sp(unit)}")
    return value


def _sp(unit: str) -> str:
    return f" {unit}" if unit else ""


@contextmanager
def _where(prefix: str) -> Iterator[None]:
    """Prefix any ModelError raised inside with ``prefix: `` (file, item); an overflow or
    underflow of the item's derived quantities (areas, masses) becomes one too."""
    try:
        yield
    except ModelError as err:
        raise ModelError(f"{prefix}: {err}") from None
    except (OverflowError, ZeroDivisionError, FloatingPointError) as err:
        raise ModelError(f"{prefix}: {_numerical_reason(err)}") from None


def _whole(name: str, value, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise ModelError(f"{name} must be a whole number >= {minimum}, got {value!r}")
    return value


def _check_keys(table: Mapping, valid, required=()) -> None:
    if not isinstance(table, Mapping):
        raise ModelError(f"expected a table, got {table!r}")
    for key in table:
        if key not in valid:
            raise ModelError(f"unknown key '{key}'; valid keys: {', '.join(sorted(valid))}")
    for key in required:
        if key not in table:
            raise ModelError(f"missing field '{key}'")
