"""Matplotlib's environment for the command line, set before matplotlib is first imported.

springmass draws every figure on a ``Figure`` with the Agg canvas and writes PNG files only:
it never opens a window, so the command line forces ``MPLBACKEND=Agg`` (a user's
``MPLBACKEND=bogus``, or one naming a GUI toolkit that is not installed, would otherwise
stop matplotlib's import). Matplotlib also needs a writable folder for its font cache; when
its own choice (``MPLCONFIGDIR``, else ``~/.config`` and ``~/.cache``) is not writable it
makes a new ``matplotlib-*`` folder in the temporary folder, which the command line's fast
exit (and batch's workers) never remove: one left behind per run. Instead one folder per
user is made and reused, ``<tmp>/springmass-matplotlib-<uid>`` (mode ``0o700``, used only
while it is a real folder of this user's that nobody else may enter). Matplotlib's log
warnings (about its caches and fonts, nothing a springmass user acts on) are dropped; its
errors are printed as ``warning: matplotlib: ...`` lines (they stop no figure).
"""

from __future__ import annotations

import logging
import os
import stat
import sys
import tempfile
from pathlib import Path

__all__ = ["prepare_matplotlib"]


def prepare_matplotlib() -> None:
    """Set ``MPLBACKEND`` and, where matplotlib's own folder is not writable,
    ``MPLCONFIGDIR``; route matplotlib's log. For a process that writes files only (the
    command line): library users keep their own matplotlib settings."""
    os.environ["MPLBACKEND"] = "Agg"
    if not all(_writable(folder) for folder in _matplotlib_folders()):
        folder = _shared_folder()
        if folder is not None:
            os.environ["MPLCONFIGDIR"] = str(folder)
    _route_log()


def _route_log() -> None:
    log = logging.getLogger("matplotlib")
    log.setLevel(logging.ERROR)
    log.addHandler(_AsWarning())
    log.propagate = False


def _matplotlib_folders() -> list[Path | None]:
    """The folders matplotlib would use for its configuration and cache (``None`` when the
    home folder cannot be found), as ``matplotlib._get_config_or_cache_dir`` chooses them."""
    if os.environ.get("MPLCONFIGDIR"):
        return [Path(os.environ["MPLCONFIGDIR"])]
    try:
        home = Path.home()
    except (RuntimeError, KeyError):
        return [None]
    if sys.platform.startswith(("linux", "freebsd")):
        config = os.environ.get("XDG_CONFIG_HOME") or home / ".config"
        cache = os.environ.get("XDG_CACHE_HOME") or home / ".cache"
        return [Path(config, "matplotlib"), Path(cache, "matplotlib")]
    if sys.platform == "win32":
        return [None]  # matplotlib's own rules there; its temporary folder is never made
    return [home / ".matplotlib"]


def _writable(folder: Path | None) -> bool:
    """Whether ``folder`` is, or can be made as, a writable folder (creating nothing)."""
    if sys.platform == "win32":
        return True
    if folder is None:
        return False
    try:
        folder = folder.resolve()
        nearest = next(p for p in (folder, *folder.parents) if p.exists())
        if not (nearest.is_dir() and os.access(nearest, os.W_OK | os.X_OK)):
            return False
        if nearest != folder:  # matplotlib must make it: try, since root's os.access says
            os.rmdir(tempfile.mkdtemp(prefix=".springmass-probe-", dir=nearest))  # yes to /proc
        return True
    except (OSError, RuntimeError, StopIteration):
        return False


def _shared_folder() -> Path | None:
    """This user's matplotlib folder in the temporary folder, made if need be; ``None``
    when it is not a private folder of this user's (somebody else made that name)."""
    folder = Path(tempfile.gettempdir(), f"springmass-matplotlib-{os.getuid()}")
    try:
        folder.mkdir(mode=0o700)
    except FileExistsError:
        pass
    except OSError:
        return None
    try:
        info = folder.lstat()
    except OSError:
        return None
    private = stat.S_ISDIR(info.st_mode) and info.st_mode & 0o077 == 0
    return folder if private and info.st_uid == os.getuid() else None


class _AsWarning(logging.Handler):
    def emit(self, record: logging.LogRecord) -> None:
        try:
            sys.stderr.write(f"warning: matplotlib: {record.getMessage()}\n")
        except (OSError, ValueError):
            pass
