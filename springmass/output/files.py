"""Writing result files so that no reader ever sees a partial one.

Every file is written to a temporary file in its destination folder, flushed to disk and
renamed over the old file (``os.replace`` is atomic on POSIX and Windows). A Ctrl-C, a
SIGTERM or a full disk during a run leaves the previous file whole and no stray temporary;
a process killed outright may leave one, which the next write of that file removes once its
owner is known to be gone (:func:`_sweep`).
"""

from __future__ import annotations

import functools
import os
import re
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from ..errors import OutputError
from .paths import creation_error, discard_if_empty, keep


def ensure_folder(folder: Path) -> Path:
    """Create ``folder`` (and parents); :class:`OutputError` naming it when that fails."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise creation_error(folder, exc) from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise OutputError(f"output folder {folder} is not writable; choose another with --out")
    return folder


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: Age [s] after which a temporary whose owner cannot be judged from here (another PID
#: namespace or host, or an older springmass) is taken as abandoned (see :func:`_sweep`).
FOREIGN_AGE = 24 * 3600


@dataclass(frozen=True)
class _Owner:
    """The process that made a temporary, as written in its name: ``pid-start-ns-boot``.

    ``start`` is the process's start time (field 22 of ``/proc/PID/stat``, clock ticks
    since boot), ``namespace`` its PID namespace (the inode of ``/proc/self/ns/pid``) and
    ``boot`` the kernel's boot id: a PID means a process only on one boot of one host, in
    one namespace, and names one process only together with its start time. Each is 0
    where ``/proc`` does not tell (then the PID is judged alone, as on macOS).
    """

    pid: int
    start: int
    namespace: int
    boot: str

    def token(self) -> str:
        return f"{self.pid}-{self.start}-{self.namespace}-{self.boot}"

    @classmethod
    def parse(cls, token: str) -> _Owner | None:
        match = re.fullmatch(r"(\d+)-(\d+)-(\d+)-([0-9a-f]+)", token)
        if match is None:
            return None
        pid, start, namespace, boot = match.groups()
        return cls(int(pid), int(start), int(namespace), boot)


def _read(path: str) -> bytes | None:
    try:
        with open(path, "rb") as handle:
            return handle.read()
    except OSError:
        return None


def _start_time(pid: int) -> int | None:
    """Field 22 of ``/proc/PID/stat`` (after the parenthesised command, which may hold
    spaces), or ``None`` where there is no such process or no ``/proc``."""
    stat = _read(f"/proc/{pid}/stat")
    if stat is None:
        return None
    try:
        return int(stat[stat.rindex(b")") + 2 :].split()[19])
    except (ValueError, IndexError):
        return None


@functools.lru_cache(maxsize=4)
def _me(pid: int) -> _Owner:
    """This process as an :class:`_Owner` (keyed by ``pid``: a forked child is another).

    Start times are read only from a ``/proc`` of our own PID namespace (where
    ``/proc/self`` is our pid): one mounted from another namespace numbers other processes.
    """
    boot = _read("/proc/sys/kernel/random/boot_id") or b""
    boot = re.sub(rb"[^0-9a-f]", b"", boot.lower()).decode() or "0"
    try:
        namespace = os.stat("/proc/self/ns/pid").st_ino
        ours = os.readlink("/proc/self") == str(pid)
    except OSError:
        namespace, ours = 0, False
    return _Owner(pid, (_start_time(pid) or 0) if ours else 0, namespace, boot)


def _prefix(name: str, owner: _Owner) -> str:
    """Temporaries of ``name`` made by ``owner``: ``.<name>.<owner token>.<random>.tmp``."""
    return f".{name}.{owner.token()}."


def _temporary(folder: Path, name: str, data: bytes) -> str:
    """Write ``data`` to a new hidden temporary file in ``folder``, flushed to disk.

    ``mkstemp`` creates the file readable by its owner only; it gets the permissions an
    ordinary new file would have (``0o666`` less the umask), since it becomes the result.
    The name says which process made it (see :func:`_sweep`).
    """
    prefix = _prefix(name, _me(os.getpid()))
    fd, tmp = tempfile.mkstemp(prefix=prefix, suffix=".tmp", dir=folder)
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
    an interruption between creating one and recording it), or else abandoned ones.

    Abandoned: made in our PID namespace on this boot by a process that no longer runs
    (``kill -9``, a power cut), or whose PID now names a process started at another time.
    A temporary from another namespace or host may belong to a live writer whose PID means
    nothing here: it is removed only once untouched for :data:`FOREIGN_AGE`.
    """
    if os.name != "posix":
        return
    wanted = set(names)
    me = _me(os.getpid())
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return
    for entry in entries:
        parts = entry.name.split(".")  # "", name..., owner, random, "tmp"
        if len(parts) < 5 or parts[0] or parts[-1] != "tmp":
            continue
        if ".".join(parts[1:-3]) not in wanted:
            continue
        owner = _Owner.parse(parts[-3])
        if (owner == me) if mine else (owner != me and _abandoned(owner, me, entry)):
            _discard([entry.path])


def _abandoned(owner: _Owner | None, me: _Owner, entry: os.DirEntry) -> bool:
    if owner is None or (owner.namespace, owner.boot) != (me.namespace, me.boot):
        try:
            return time.time() - entry.stat(follow_symlinks=False).st_mtime > FOREIGN_AGE
        except OSError:
            return False
    if not _alive(owner.pid):
        return True
    if not (owner.start and me.start):  # a start time not known: the live pid is the owner
        return False
    start = _start_time(owner.pid)
    return start is not None and start != owner.start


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
    previous file as it was and removes the temporaries (and the result folders this
    process just made for them, left empty); the renames that follow are metadata
    operations that cannot run out of space.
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
        keep(folder)
    except BaseException as exc:
        _discard(tmp for tmp, _ in staged if tmp)
        _sweep(folder, files, mine=True)
        discard_if_empty(folder)
        if isinstance(exc, OSError):
            raise OutputError(f"cannot write {folder}: {exc.strerror or exc}") from None
        raise
    return [path for _, path in staged]


def atomic_write(path: Path, data: bytes) -> Path:
    """Write one file atomically (see :func:`write_files`); return ``path``."""
    return write_files(path.parent, {path.name: data})[0]
