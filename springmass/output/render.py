"""File contents computed later, in parallel worker processes where the machine has cores.

A command first collects every file it will write, either as bytes or as a :class:`Deferred`
(a function and its arguments that return the bytes: a figure to draw, a long CSV to format).
:func:`render_files` then computes the deferred contents. Drawing one 1600 x 1000 figure is
~0.1 s of single-threaded matplotlib work, so with ``jobs > 1`` the deferred files are
shared out round-robin between this process and forked children (POSIX only), each child
sending its bytes back through a pipe.

The bytes never depend on ``jobs``: a child computes exactly what this process would, from
the same memory, and a child that fails for any reason (an exception, a signal, a short
pipe) is not trusted. Its share is computed again here, so the failure surfaces as the
ordinary exception of this process, or not at all.
"""

from __future__ import annotations

import io
import os
import pickle
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["Deferred", "available_cpus", "png", "render_files"]


@dataclass(frozen=True)
class Deferred:
    """A file's contents, computed later as ``make(*args) -> bytes``."""

    make: Callable[..., bytes]
    args: tuple = ()

    def __call__(self) -> bytes:
        return self.make(*self.args)


def png(build: Callable, *args) -> Deferred:
    """The PNG of the figure ``build(*args)`` (a matplotlib ``Figure``), drawn later."""
    return Deferred(_draw_png, (build, *args))


def _draw_png(build: Callable, *args) -> bytes:
    from .figures.style import save_figure

    buffer = io.BytesIO()
    save_figure(build(*args), buffer)
    return buffer.getvalue()


def available_cpus() -> int:
    """The CPUs this process may run on (its affinity mask where the OS has one), >= 1."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def render_files(files: dict[str, bytes | Deferred], jobs: int = 1) -> dict[str, bytes]:
    """``files`` with every :class:`Deferred` replaced by its bytes, in the same order.

    Parameters
    ----------
    files : dict of str to bytes or Deferred
    jobs : int
        Processes to share the deferred files between, this one included. Children are
        forked only where ``os.fork`` exists and this process runs no other thread (a fork
        copies only the calling thread, so a lock held elsewhere would never be released).
    """
    names = [name for name, content in files.items() if isinstance(content, Deferred)]
    workers = max(1, min(jobs, len(names)))
    if workers > 1 and (not hasattr(os, "fork") or threading.active_count() > 1):
        workers = 1
    shares = [names[i::workers] for i in range(workers)]
    done: dict[str, bytes] = {}
    children: list[_Child] = []
    try:
        children = [_Child.start(files, share) for share in shares[1:]]
        done.update(_compute(files, shares[0]))
        for child in children:
            result = child.collect()
            done.update(result if result is not None else _compute(files, child.share))
    finally:
        for child in children:
            child.stop()
    return {name: done.get(name, content) for name, content in files.items()}


def _compute(files, share: list[str]) -> dict[str, bytes]:
    return {name: files[name]() for name in share}


class _Child:
    """A forked process computing ``share``; its pickled ``{name: bytes}`` comes down a pipe."""

    def __init__(self, pid: int, fd: int, share: list[str]):
        self.pid: int | None = pid
        self.fd: int | None = fd
        self.share = share

    @classmethod
    def start(cls, files, share: list[str]) -> _Child:
        read, write = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: never returns, never runs the parent's exit handlers
            status = 1
            try:
                os.close(read)
                signal.signal(signal.SIGINT, signal.SIG_DFL)
                payload = pickle.dumps(_compute(files, share), protocol=pickle.HIGHEST_PROTOCOL)
                with os.fdopen(write, "wb") as pipe:
                    pipe.write(payload)
                status = 0
            finally:
                os._exit(status)
        os.close(write)
        return cls(pid, read, share)

    def collect(self) -> dict[str, bytes] | None:
        """The child's results, or ``None`` when it did not finish cleanly."""
        with os.fdopen(self.fd, "rb") as pipe:
            self.fd = None
            payload = pipe.read()
        _, status = os.waitpid(self.pid, 0)
        self.pid = None
        if status != 0:
            return None
        try:
            result = pickle.loads(payload)
        except Exception:
            return None
        return result if isinstance(result, dict) and set(result) == set(self.share) else None

    def stop(self) -> None:
        """Kill and reap the child if it is still there (this process was interrupted)."""
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None
        if self.pid is not None:
            try:
                os.kill(self.pid, signal.SIGKILL)
                os.waitpid(self.pid, 0)
            except OSError:
                pass
            self.pid = None
