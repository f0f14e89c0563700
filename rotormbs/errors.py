"""Exceptions raised for bad input, and the one place that turns numerical failures into them.

Every message names where the problem is (file, item, field), what was expected and what
was received, so that the command line can print it as one line.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from contextlib import contextmanager


class ModelError(ValueError):
    """A model description (file or dataclass) is invalid."""


class AnalysisError(ValueError):
    """An analysis was asked for something the model cannot give (bad station, DOF, range),
    or its numbers failed (overflow, a matrix that is not positive definite, an eigen-solver
    that did not converge) on extreme but finite input."""


def _numerical_reason(err: BaseException) -> str | None:
    """One line saying why a numerical library failed, or None if ``err`` is not such a
    failure (a bug then, which must not be hidden)."""
    name = type(err).__name__
    text = str(err).splitlines()[0] if str(err) else ""
    if isinstance(err, OverflowError | FloatingPointError | ZeroDivisionError):
        return (f"the numbers overflow or underflow in double precision ({name}: {text}); "
                "a model value or option is far too large or too small")
    if name in ("ArpackNoConvergence", "ArpackError"):
        return (f"the sparse eigen-solver did not converge ({text}); the model's stiffness "
                "or mass values are extreme, or far apart")
    if name == "LinAlgError":
        what = ("a matrix is not positive definite" if "positive definite" in text
                else "a matrix is singular or ill-conditioned")
        return (f"{what} ({text}); a mass, inertia or stiffness is extreme or far apart from "
                "the others")
    if isinstance(err, MemoryError):
        return "not enough memory; ask for fewer points, speeds or modes"
    if isinstance(err, ValueError) and ("infs or NaNs" in text or "illegal value" in text):
        return (f"the numbers are no longer finite ({text}); a model value or option is far "
                "too large or too small")
    return None


@contextmanager
def numerical_failures(what: str) -> Iterator[None]:
    """Re-raise an overflow, a LAPACK/ARPACK failure or an out-of-memory inside as an
    :class:`AnalysisError` ``"{what}: {reason}"``; the package's own errors and anything
    else pass unchanged."""
    try:
        yield
    except (ModelError, AnalysisError):
        raise
    except Exception as err:
        reason = _numerical_reason(err)
        if reason is None:
            raise
        raise AnalysisError(f"{what}: {reason}") from None


def guard_numerics(what: str) -> Callable:
    """Decorator form of :func:`numerical_failures` for an analysis function; the message
    starts with the model file when the first argument has a ``source``."""

    def decorate(function: Callable) -> Callable:
        @functools.wraps(function)
        def guarded(*args, **kwargs):
            first = args[0] if args else None
            source = (getattr(first, "source", "")
                      or getattr(getattr(first, "model", None), "source", ""))
            with numerical_failures(f"{source}: {what}" if source else what):
                return function(*args, **kwargs)

        return guarded

    return decorate
