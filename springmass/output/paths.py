"""Where result files go: ``OUT/<name>/`` and folders below it, never anywhere else.

The scenario file contract already limits a name to one safe path component; this module
checks it again for whatever object reaches the writers (``model_copy`` skips validation),
and refuses any folder under ``OUT`` that is a symbolic link, so that neither a write nor the
stale-file cleanup can ever reach a folder of somebody else's.
"""

from __future__ import annotations

import errno
import os
import re
import tempfile
from pathlib import Path

from ..errors import OutputError, shown

#: Scenario names: letters, digits, '-' and '_', and single dots inside (``ratio-1.5``), so
#: that a name is always one safe folder name: never ``..``, never a path.
NAME_PATTERN = r"^[A-Za-z0-9_-]+(\.[A-Za-z0-9_-]+)*$"

#: Names springmass itself writes at the top of ``OUT``; no scenario may take one.
RESERVED_NAMES = frozenset({"index.json"})

#: Longest scenario name: file systems take 255 bytes a name, and a name is also read in
#: tables and figure titles.
MAX_NAME_LENGTH = 100

#: Folders below ``OUT`` that this process created and has not yet written a file into. A
#: write that fails there (a full disk) removes them again: :func:`discard_if_empty`.
_made: set[Path] = set()


def is_safe_name(name: object) -> bool:
    """Whether ``name`` can name a scenario's output folder (see :data:`NAME_PATTERN`)."""
    return (
        isinstance(name, str)
        and len(name) <= MAX_NAME_LENGTH
        and re.fullmatch(NAME_PATTERN, name) is not None
        and name not in RESERVED_NAMES
    )


def result_folder(out: Path, name: str, *below: str, create: bool = True) -> Path:
    """Create (if need be) and return ``out / name / *below``.

    ``out`` itself is the user's choice and may be a link; every folder below it must be a
    real folder that springmass made. :class:`OutputError` when ``name`` is not one safe
    path component, when a folder on the way is a symbolic link or not a folder, or when
    it cannot be created or written. ``create=False`` checks all of that without creating
    anything (the nearest existing folder must be writable), so that a command can refuse
    before it computes rather than after.
    """
    if not is_safe_name(name):
        raise OutputError(
            f"scenario name {shown(name)} cannot name an output folder: it must be at most "
            f"{MAX_NAME_LENGTH} letters, digits, '-', '_' and single inner dots, and not "
            + ", ".join(sorted(RESERVED_NAMES))
        )
    out = Path(out)
    if not create:
        return _checked(out, (name, *below))
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise creation_error(out, exc) from None
    folder = out
    try:
        for part in (name, *below):
            folder = folder / part
            _refuse_link(folder)
            try:
                folder.mkdir()
            except FileExistsError as exc:
                if not folder.is_dir():
                    raise creation_error(folder, exc) from None
            except OSError as exc:
                raise creation_error(folder, exc) from None
            else:
                _made.add(folder)
            _refuse_link(folder)  # made by someone else between the check and mkdir
        if not os.access(folder, os.W_OK | os.X_OK):
            raise OutputError(f"output folder {folder} is not writable; choose another with --out")
    except OutputError:
        discard_if_empty(folder if folder in _made else folder.parent)
        raise
    return folder


def discard_if_empty(folder: Path) -> None:
    """Remove ``folder`` and the folders above it that this process made (with
    :func:`result_folder`) and left empty, nearest first: after a failed write, no empty
    scenario or compare folder stays behind. Any other folder is left alone."""
    folder = Path(folder)
    while folder in _made:
        _made.discard(folder)
        try:
            folder.rmdir()  # only ever succeeds on an empty folder
        except OSError:
            return
        folder = folder.parent


def keep(folder: Path) -> None:
    """``folder`` now holds results: it and the folders above it are no longer removed."""
    folder = Path(folder)
    for path in (folder, *folder.parents):
        _made.discard(path)


def creation_error(folder: Path, exc: OSError) -> OutputError:
    """:class:`OutputError` for an output folder that ``mkdir`` refused with ``exc``, saying
    what stands in the way where the reason alone does not (``/proc/x``, ``file/x``)."""
    if isinstance(exc, FileExistsError):
        return OutputError(
            f"{folder} exists and is not a folder; move it away or choose another --out"
        )
    reason = exc.strerror or str(exc)
    nearest = next((p for p in Path(folder).absolute().parents if p.exists()), None)
    if nearest is not None and not nearest.is_dir():
        reason += f": {nearest} is a file, not a folder"
    elif nearest is not None and exc.errno in (errno.ENOENT, errno.EPERM, errno.EROFS):
        reason += f": {nearest} does not take new folders"
    return OutputError(
        f"cannot create output folder {folder} ({reason}); choose another folder with --out"
    )


def check_output_folder(out: Path, *below: str) -> Path:
    """``out / *below`` as :func:`result_folder` would make it, checked without making it:
    no link or file on the way, and the nearest existing folder takes a new folder (tried
    for real, since ``os.access`` says yes to root on ``/proc``). Commands call it before
    they compute, so that a bad ``--out`` is refused in a moment, not after the work."""
    return _checked(Path(out), below)


def _checked(out: Path, parts: tuple[str, ...]) -> Path:
    folder = out
    for part in ("", *parts):
        folder = folder / part if part else folder
        if part:
            _refuse_link(folder)
        if folder.exists() and not folder.is_dir():
            raise OutputError(
                f"{folder} exists and is not a folder; move it away or choose another --out"
            )
    absolute = folder.absolute()
    nearest = next(p for p in (absolute, *absolute.parents) if os.path.lexists(p))
    if not nearest.is_dir():
        raise OutputError(
            f"cannot create output folder {out} ({nearest} is a file, not a folder); "
            "choose another folder with --out"
        )
    try:  # the one sure test of a folder that must take new ones
        os.rmdir(tempfile.mkdtemp(prefix=".springmass-probe-", dir=nearest))
    except OSError as exc:
        if nearest == absolute:
            raise OutputError(
                f"cannot write into {folder} ({exc.strerror or exc}); choose another folder "
                "with --out"
            ) from None
        raise creation_error(folder, exc) from None
    return folder


def _refuse_link(folder: Path) -> None:
    if folder.is_symlink():
        raise OutputError(
            f"{folder} is a symbolic link; springmass writes only into folders "
            "of its own under --out: remove the link or choose another --out"
        )
