"""Writing result files so that no reader ever sees a partial one.

Every file is written to a temporary file in its destination folder, flushed to disk and
renamed over the old file (``os.replace`` is atomic on POSIX and Windows). A Ctrl-C, a
SIGTERM or a full disk during a run leaves the previous file whole and no stray temporary;
a process killed outright may leave one, which the next write of that file removes.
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


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _prefix(name: str, pid: int) -> str:
    """Temporaries of ``name`` made by process ``pid``: ``.<name>.<pid>.<random>.tmp``."""
    return f".{name}.{pid}."


def _temporary(folder: Path, name: str, data: bytes) -> str:
    """Write ``data`` to a new hidden temporary file in ``folder``, flushed to disk.

    ``mkstemp`` creates the file readable by its owner only; it gets the permissions an
    ordinary new file would have (``0o666`` less the umask), since it becomes the result.
    The name carries this process's id (see :func:`_sweep`).
    """
    fd, tmp = tempfile.mkstemp(prefix=_prefix(name, os.getpid()), suffix=".tmp", dir=folder)
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
    except BaseException:
        _discard([tmp])
        raise
    return tmp


def _discard(paths) -> None:
    for tmp in paths:
        try:
            os.unlink(tmp)
        except OSError:
            pass


def _sweep(folder: Path, names, mine: bool) -> None:
    """Remove temporaries of ``names`` left in ``folder``: this process's own (``mine``:
    an interruption between creating one and recording it), or else those of processes
    that no longer exist (killed outright, ``kill -9`` or a power cut). Another running
    process's temporaries are never touched. POSIX only (process ids are checked with
    ``kill(pid, 0)``)."""
    if os.name != "posix":
        return
    wanted = set(names)
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return
    for entry in entries:
        parts = entry.name.split(".")  # "", name..., pid, random, "tmp"
        if len(parts) < 5 or parts[0] or parts[-1] != "tmp" or not parts[-3].isdigit():
            continue
        name, pid = ".".join(parts[1:-3]), int(parts[-3])
        if name not in wanted:
            continue
        if mine != (pid == os.getpid()):
            continue
        if not mine and _alive(pid):
            continue
        _discard([entry.path])


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # PermissionError: it exists, as another user's
        return True
    return True


def write_files(folder: Path, files: dict[str, bytes]) -> list[Path]:
    """Write each ``name -> bytes`` into ``folder``; return the paths in order.

    Two phases: every file is first written in full to a temporary file beside its
    destination; only when all of them are on disk are they renamed into place, one
    ``os.replace`` each. A failure while writing (a full disk, Ctrl-C) therefore leaves every
    previous file as it was and removes the temporaries; the renames that follow are
    metadata operations that cannot run out of space.
    """
    folder = ensure_folder(folder)
    _sweep(folder, files, mine=False)
    staged: list[tuple[str, Path]] = []
    try:
        for name, data in files.items():
            staged.append((_temporary(folder, name, data), folder / name))
        for i, (tmp, path) in enumerate(staged):
            os.replace(tmp, path)
            staged[i] = ("", path)
    except BaseException as exc:
        _discard(tmp for tmp, _ in staged if tmp)
        _sweep(folder, files, mine=True)
        if isinstance(exc, OSError):
            raise OutputError(f"cannot write {folder}: {exc.strerror or exc}") from None
        raise
    return [path for _, path in staged]


def atomic_write(path: Path, data: bytes) -> Path:
    """Write one file atomically (see :func:`write_files`); return ``path``."""
    return write_files(path.parent, {path.name: data})[0]
