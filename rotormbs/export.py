"""Writing results: every file is written to a temporary name beside it and renamed into
place, so that an interrupted run never leaves a half-written file that looks whole."""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def ordinary_permissions(path) -> None:
    """Give a file made by ``tempfile.mkstemp`` (mode 0600) the mode of an ordinary file,
    0666 less the umask, as every result file has."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, 0o666 & ~umask)


def write_atomic(path, write: Callable[[Path], None]) -> Path:
    """Call ``write(temporary_path)`` and rename the result to ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix,
                                         dir=path.parent)
    os.close(handle)
    ordinary_permissions(temporary)
    try:
        write(Path(temporary))
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path


def write_text(path, text: str) -> Path:
    """Write text atomically (UTF-8)."""
    return write_atomic(path, lambda p: p.write_text(text, encoding="utf-8"))


def write_json(path, data) -> Path:
    """Write JSON atomically, indented, with a trailing newline."""
    return write_text(path, json.dumps(data, indent=2) + "\n")
