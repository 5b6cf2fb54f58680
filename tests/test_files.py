"""Atomic result files: temporaries, their owners, and what a failed write leaves behind."""

from __future__ import annotations

import errno
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from springmass.app.compare import run_compare
from springmass.app.run import run
from springmass.errors import OutputError
from springmass.output import files as output_files
from springmass.scenario import scenario_from_data

posix_proc = pytest.mark.skipif(
    not Path("/proc/self/ns/pid").exists(), reason="owners are judged from Linux's /proc"
)


def me():
    return output_files._me(os.getpid())


def dead_pid() -> int:
    """The pid of a process that has exited (and been reaped)."""
    done = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    return int(done.stdout)


def temporary(folder: Path, name: str, token: str, age: float = 0.0) -> Path:
    """A leftover temporary of ``name`` as made by the owner ``token`` (``pid-start-ns-boot``)."""
    path = folder / f".{name}.{token}.r{len(list(folder.iterdir()))}.tmp"
    path.write_bytes(b"half")
    if age:
        stamp = time.time() - age
        os.utime(path, (stamp, stamp))
    return path


def token(pid: int, start: int | None = None, namespace: int | None = None, boot=None) -> str:
    mine = me()
    return (
        f"{pid}-{mine.start if start is None else start}-"
        f"{mine.namespace if namespace is None else namespace}-{boot or mine.boot}"
    )


@posix_proc
def test_a_temporary_of_another_pid_namespace_is_kept_until_a_day_old(tmp_path):
    """Regression: two batches on one --out in different PID namespaces (containers) deleted
    each other's live temporaries, judging them by a PID that means nothing here."""
    pid = dead_pid()  # dead here, maybe alive over there
    other_ns = temporary(tmp_path, "x.csv", token(pid, namespace=me().namespace + 1))
    other_host = temporary(tmp_path, "x.csv", token(pid, boot="0123456789abcdef"))
    pid_only = temporary(tmp_path, "x.csv", str(pid))  # an older springmass's name: pid alone
    output_files.write_files(tmp_path, {"x.csv": b"data"})
    assert other_ns.exists() and other_host.exists() and pid_only.exists()

    day = output_files.FOREIGN_AGE
    for path in (other_ns, other_host, pid_only):
        stamp = time.time() - day - 60
        os.utime(path, (stamp, stamp))
    fresh = temporary(tmp_path, "x.csv", token(pid, namespace=me().namespace + 1), age=day - 60)
    output_files.write_files(tmp_path, {"x.csv": b"data"})
    assert not other_ns.exists() and not other_host.exists() and not pid_only.exists()
    assert fresh.exists()


@posix_proc
def test_a_temporary_of_a_dead_process_of_our_namespace_is_removed(tmp_path):
    stale = temporary(tmp_path, "x.csv", token(dead_pid(), start=12345))
    other = temporary(tmp_path, "y.csv", token(dead_pid()))  # not a file being written: kept
    output_files.write_files(tmp_path, {"x.csv": b"data"})
    assert not stale.exists() and other.exists()
    assert (tmp_path / "x.csv").read_bytes() == b"data"


@posix_proc
def test_a_reused_pid_is_no_owner_but_the_live_writer_is(tmp_path):
    """A live process of our namespace owns a temporary only if it started when the
    temporary's owner did: otherwise its PID was reused after the writer died."""
    writer = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        start = output_files._start_time(writer.pid)
        assert start is not None and start > 0
        live = temporary(tmp_path, "x.csv", token(writer.pid, start=start))
        reused = temporary(tmp_path, "x.csv", token(writer.pid, start=start - 1))
        output_files.write_files(tmp_path, {"x.csv": b"data"})
        assert live.exists() and not reused.exists()
    finally:
        writer.kill()
        writer.wait()


@posix_proc
def test_temporaries_are_named_by_their_full_owner(tmp_path, monkeypatch):
    """The name written is the one judged: pid, start time, PID namespace and boot id."""
    seen = []
    real = output_files._temporary

    def spy(folder, name, data):
        tmp = real(folder, name, data)
        seen.append(Path(tmp).name)
        return tmp

    monkeypatch.setattr(output_files, "_temporary", spy)
    output_files.write_files(tmp_path, {"x.csv": b"data"})
    (name,) = seen
    owner = output_files._Owner.parse(name.split(".")[-3])
    boot = Path("/proc/sys/kernel/random/boot_id").read_text().strip().replace("-", "")
    namespace = os.stat("/proc/self/ns/pid").st_ino
    start = output_files._start_time(os.getpid())
    assert owner == output_files._Owner(os.getpid(), start, namespace, boot)
    assert owner.start > 0 and owner.namespace > 0


@posix_proc
def test_a_live_writer_in_another_pid_namespace_keeps_its_temporary(tmp_path):
    """The real thing: a writer in a new PID namespace (``unshare``, root only) is pid 1
    there; its temporary names that namespace and survives our writes of the same file."""
    code = (
        "import os, sys; from pathlib import Path; from springmass.output import files; "
        "print(Path(files._temporary(Path(sys.argv[1]), 'x.csv', b'half')).name, flush=True); "
        "sys.stdin.read()"
    )
    command = ["unshare", "--pid", "--fork", "--mount-proc", sys.executable, "-c", code]
    try:
        writer = subprocess.Popen(
            [*command, str(tmp_path)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
        )
    except OSError:
        pytest.skip("no unshare")
    try:
        name = writer.stdout.readline().strip()
        if not name:
            pytest.skip("unshare --pid needs privileges")
        owner = output_files._Owner.parse(name.split(".")[-3])
        assert owner.pid == 1 and owner.namespace != me().namespace and owner.boot == me().boot
        output_files.write_files(tmp_path, {"x.csv": b"data"})
        assert (tmp_path / name).read_bytes() == b"half"
    finally:
        writer.communicate("", timeout=30)


SCENARIO = {
    "system": {"mass": 1.0, "stiffness": 1.0, "damping": 0.1},
    "initial": {"displacement": 0.1},
    "simulation": {"duration": 1.0, "step": 0.1},
}


def full_disk(monkeypatch):
    def fsync(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(output_files.os, "fsync", fsync)


def test_a_full_disk_leaves_no_empty_scenario_folder(tmp_path, monkeypatch):
    """Regression: a write that failed (no space left) left OUT/<name>/ behind, empty."""
    full_disk(monkeypatch)
    out = tmp_path / "out"
    with pytest.raises(OutputError, match="No space left on device"):
        run(scenario_from_data(SCENARIO, default_name="case"), out)
    assert list(out.iterdir()) == []  # OUT is the user's choice: kept


def test_a_full_disk_leaves_no_empty_compare_folder(tmp_path, monkeypatch):
    full_disk(monkeypatch)
    out = tmp_path / "out"
    scenario = scenario_from_data(SCENARIO, default_name="case")
    with pytest.raises(OutputError, match="No space left on device"):
        run_compare(scenario, out, integrators=["euler"], steps=[0.1, 0.05], repeats=1)
    assert list(out.iterdir()) == []


def test_a_failed_write_keeps_folders_springmass_did_not_just_make(tmp_path, monkeypatch):
    out = tmp_path / "out"
    (out / "case").mkdir(parents=True)  # the user's (or an earlier run's), empty
    scenario = scenario_from_data(SCENARIO, default_name="case")
    run_compare(scenario, out, integrators=["euler"], steps=[0.1, 0.05], repeats=1)
    (out / "case" / "empty-but-mine").mkdir()
    full_disk(monkeypatch)
    with pytest.raises(OutputError, match="No space left on device"):
        run(scenario, out)  # OUT/case holds compare/: not empty, kept whole
    assert sorted(p.name for p in (out / "case").iterdir()) == ["compare", "empty-but-mine"]
    with pytest.raises(OutputError, match="No space left on device"):
        run_compare(scenario, out, integrators=["euler"], steps=[0.1, 0.05], repeats=1)
    assert len(list((out / "case" / "compare").iterdir())) > 1  # the earlier results
