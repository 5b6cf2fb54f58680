"""render_files: deferred file contents, shared between forked processes, never trusted blindly."""

from __future__ import annotations

import os
import signal
import threading

import numpy as np
import pytest

from springmass.output.render import Deferred, available_cpus, png, render_files

PARENT = os.getpid()


@pytest.fixture
def single_threaded():
    """render_files forks only when no other thread runs; a thread another test left
    finishing (rich's progress refresh, a daemon) is given a moment to end."""
    for thread in threading.enumerate():
        if thread is not threading.main_thread():
            thread.join(timeout=2.0)
    if threading.active_count() > 1:
        pytest.skip("another thread is still running")


def forks(test):
    """Marks a test that needs render_files to fork."""
    test = pytest.mark.usefixtures("single_threaded")(test)
    return pytest.mark.skipif(not hasattr(os, "fork"), reason="needs os.fork")(test)


def _pid(tag: str) -> bytes:
    """Which process computed this (the pid), and what (the tag)."""
    return f"{tag}:{os.getpid()}".encode()


def _only_here(tag: str) -> bytes:
    """Fails in any process but the test's own, as a child that breaks would."""
    if os.getpid() != PARENT:
        raise RuntimeError("a child that fails")
    return tag.encode()


def _killed_in_child(tag: str) -> bytes:
    if os.getpid() != PARENT:
        os.kill(os.getpid(), signal.SIGKILL)
    return tag.encode()


def _always_fails(tag: str) -> bytes:
    raise ValueError(f"cannot make {tag}")


def _files(make, count: int = 5) -> dict:
    files: dict = {"head.txt": b"plain bytes stay as they are"}
    files.update({f"f{i}": Deferred(make, (f"f{i}",)) for i in range(count)})
    files["tail.txt"] = b"and keep their place"
    return files


def _computed_by(result: dict) -> set[int]:
    return {int(v.split(b":")[1]) for k, v in result.items() if k.startswith("f")}


def test_jobs_one_computes_everything_here_in_order():
    result = render_files(_files(_pid), jobs=1)
    assert list(result) == ["head.txt", *(f"f{i}" for i in range(5)), "tail.txt"]
    assert result["head.txt"] == b"plain bytes stay as they are"
    assert _computed_by(result) == {PARENT}


@forks
def test_jobs_share_the_work_and_keep_the_order():
    result = render_files(_files(_pid), jobs=3)
    assert list(result) == ["head.txt", *(f"f{i}" for i in range(5)), "tail.txt"]
    pids = _computed_by(result)
    assert PARENT in pids and len(pids) == 3  # round-robin: this process and two children
    assert [v.split(b":")[0] for k, v in result.items() if k.startswith("f")] == [
        f"f{i}".encode() for i in range(5)
    ]


@forks
@pytest.mark.parametrize("make", [_only_here, _killed_in_child], ids=["raises", "killed"])
def test_a_failing_child_is_redone_here(make):
    result = render_files(_files(make), jobs=3)
    assert {k: v for k, v in result.items() if k.startswith("f")} == {
        f"f{i}": f"f{i}".encode() for i in range(5)
    }


@forks
def test_an_error_everywhere_is_raised_here_and_no_child_is_left():
    with pytest.raises(ValueError, match="cannot make f0"):
        render_files(_files(_always_fails), jobs=3)
    with pytest.raises(ChildProcessError):  # every child was reaped
        os.waitpid(-1, os.WNOHANG)


@forks
def test_no_fork_while_another_thread_runs():
    stop = threading.Event()
    thread = threading.Thread(target=stop.wait)
    thread.start()
    try:
        result = render_files(_files(_pid), jobs=3)
    finally:
        stop.set()
        thread.join()
    assert _computed_by(result) == {PARENT}


@forks
def test_figures_are_the_same_bytes_whichever_process_draws_them():
    from matplotlib.figure import Figure

    def build(phase: float) -> Figure:
        fig = Figure(figsize=(3, 2), dpi=50)
        t = np.linspace(0.0, 10.0, 200)
        fig.add_subplot().plot(t, np.sin(t + phase))
        return fig

    files = {f"{p}.png": png(build, p) for p in (0.0, 0.5, 1.0)}
    serial, parallel = render_files(files, jobs=1), render_files(files, jobs=3)
    assert serial == parallel
    assert all(v.startswith(b"\x89PNG\r\n\x1a\n") for v in serial.values())


def test_available_cpus_follows_the_affinity_mask(monkeypatch):
    """A process pinned to 3 CPUs of many gets 3 jobs by default, not os.cpu_count()."""
    import os

    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 2, 5}, raising=False)
    assert available_cpus() == 3
    monkeypatch.delattr(os, "sched_getaffinity")
    monkeypatch.setattr(os, "cpu_count", lambda: None)  # unknown: one job, never zero
    assert available_cpus() == 1
