"""The process pool of ``batch``: workers that start at once, stop at once, and die with
their parent.

The terminal sends Ctrl-C's SIGINT to every process of the group: workers ignore it, and the
parent alone stops the batch. A worker stops on SIGTERM, which the parent sends when it is
interrupted or terminated, and the kernel sends when the parent dies (PR_SET_PDEATHSIG on
Linux; elsewhere a thread watches for a new parent id). A worker in a task unwinds first,
so that the file writer removes its temporaries, with :data:`STOP_GRACE` to do it.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from concurrent.futures import Future, ProcessPoolExecutor

#: Seconds a stopping worker has to unwind its task before it exits regardless.
STOP_GRACE = 0.5


#: Seconds between two looks at the parent's id, where the kernel cannot watch it.
PARENT_POLL = 0.5


_HELD = {signal.SIGINT, signal.SIGTERM}


class _Stopped(BaseException):
    """Raised in a worker's task by SIGTERM; ends the worker (see :class:`worker_task`)."""


_busy = False  # this worker is inside a task


_stopping = False  # this worker received SIGTERM


def _worker_stop(signum, frame) -> None:
    global _stopping
    _stopping = True
    if not _busy:
        os._exit(128 + signum)
    threading.Timer(STOP_GRACE, os._exit, (128 + signum,)).start()
    raise _Stopped(128 + signum)


class worker_task:
    """Around a task in a worker: none starts once stopping; a stopped one ends the process
    (left to the pool, the exception would be sent back and the next task taken)."""

    def __enter__(self):
        global _busy
        if _stopping:
            os._exit(128 + signal.SIGTERM)
        _busy = True

    def __exit__(self, kind, exc, tb):
        global _busy
        _busy = False
        if isinstance(exc, _Stopped):
            os._exit(exc.args[0])
        return False


def _worker_init(parent: int) -> None:
    """A pool worker's first act: its signal handling, and to die with ``parent``."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _worker_stop)
    watched = _die_with_parent()
    if hasattr(signal, "pthread_sigmask"):  # held by the parent around the fork
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _HELD)
    if os.getppid() != parent:  # the parent died before the kernel watched it
        os._exit(128 + signal.SIGTERM)
    if not watched:
        threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()


def _die_with_parent() -> bool:
    """Ask the kernel for SIGTERM when the parent dies; whether it will."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        pr_set_pdeathsig = 1
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(pr_set_pdeathsig, int(signal.SIGTERM), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(PARENT_POLL)
    os.kill(os.getpid(), signal.SIGTERM)


class _signals_held:
    """Hold SIGINT and SIGTERM in this thread (a fork inherits the mask: the workers are
    born with them held until :func:`_worker_init` sets their handling)."""

    def __enter__(self):
        if hasattr(signal, "pthread_sigmask"):
            self.before = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD)

    def __exit__(self, *exc):
        if hasattr(signal, "pthread_sigmask"):
            signal.pthread_sigmask(signal.SIG_SETMASK, self.before)
        return False


class _InlinePool:
    """The pool's interface, run in this process (``--jobs 1``: no fork, same results)."""

    def submit(self, fn, *args) -> Future:
        future: Future = Future()
        future.set_result(fn(*args))
        return future

    def stop(self):
        pass

    def shutdown(self):
        pass


class _Pool:
    """A process pool whose workers all start at once (forked while signals are held) and
    that can be stopped at once."""

    def __init__(self, jobs: int):
        import multiprocessing

        # Imported before forking, so that no worker pays for them again.
        import matplotlib.backends.backend_agg  # noqa: F401
        import scipy.integrate  # noqa: F401

        from .. import frequency  # noqa: F401
        from ..output import figures  # noqa: F401
        from . import run  # noqa: F401

        methods = multiprocessing.get_all_start_methods()
        context = multiprocessing.get_context("fork" if "fork" in methods else None)
        self.executor = ProcessPoolExecutor(
            max_workers=jobs, mp_context=context, initializer=_worker_init, initargs=(os.getpid(),)
        )
        self.processes = []
        try:
            with _signals_held():
                self.executor.submit(int)  # a forking pool starts every worker at the first
                self.processes = list(self.executor._processes.values())
        except BaseException:  # a signal held during the fork arrives as the hold ends
            self.stop()
            raise

    def submit(self, fn, *args) -> Future:
        return self.executor.submit(fn, *args)

    def stop(self) -> None:
        """Cancel every queued task and end the workers now (a SIGTERM or Ctrl-C reaches
        this process only; left alone, workers would finish their tasks and take more)."""
        self.executor.shutdown(wait=False, cancel_futures=True)
        for process in self.processes:
            process.terminate()
        deadline = time.monotonic() + STOP_GRACE + 0.2
        for process in self.processes:
            process.join(max(deadline - time.monotonic(), 0.0))
        for process in self.processes:
            if process.is_alive():
                process.kill()
                process.join(0.5)

    def shutdown(self) -> None:
        self.executor.shutdown()


def make_pool(jobs: int):
    return _InlinePool() if jobs <= 1 else _Pool(jobs)
