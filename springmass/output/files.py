"""Writing result files so that no reader ever sees a partial one.

Every file is written to a temporary file in its destination folder, flushed to disk and
renamed over the old file (``os.replace`` is atomic on POSIX and Windows). A crash, a
Ctrl-C or a full disk during a run leaves the previous file whole and no stray temporary.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from ..errors import OutputError


def ensure_folder(folder: Path) -> Path:
    """Create ``folder`` (and parents); :class:`OutputError` naming it when that fails."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create output folder {folder}: {exc.strerror or exc}") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise OutputError(f"output folder {folder} is not writable; choose another with --out")
    return folder


def atomic_write(path: Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically; return ``path``."""
    folder = ensure_folder(path.parent)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
        raise
    return path


def write_files(folder: Path, files: dict[str, bytes]) -> list[Path]:
    """Write each ``name -> bytes`` into ``folder`` atomically; return the paths in order."""
    ensure_folder(folder)
    return [atomic_write(folder / name, data) for name, data in files.items()]
