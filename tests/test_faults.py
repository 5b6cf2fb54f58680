"""Faults: a failure while writing never costs earlier results; clear errors for the rest."""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np
import pytest
from cli_runner import invoke

from springmass.output import files as output_files

GOOD = """\
name: case
system: {mass: 1.0, damping: 0.1, stiffness: 4.0}
initial: {displacement: 0.1}
simulation: {duration: 5.0, step: 0.01, integrator: rk4}
"""


def hashes(folder: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir())}


@pytest.fixture
def done(tmp_path):
    """A scenario already run once into tmp_path/out/case."""
    config = tmp_path / "case.yaml"
    config.write_text(GOOD)
    assert invoke("run", config, "--out", tmp_path / "out").exit_code == 0
    return config, tmp_path / "out" / "case"


@pytest.fixture
def edited(done):
    """``done``, then its scenario edited: ``(config, folder, hashes before the rerun)``."""
    config, folder = done
    before = hashes(folder)
    config.write_text(GOOD.replace("damping: 0.1", "damping: 0.2"))
    return config, folder, before


def test_full_disk_mid_write_keeps_every_old_file(edited, monkeypatch):
    config, folder, before = edited
    real_fdopen = os.fdopen
    opened = []

    class FullDisk:
        def __init__(self, handle):
            self.handle = handle

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.handle.close()

        def write(self, data):
            self.handle.write(data[: len(data) // 2])  # half the file reaches the disk
            raise OSError(28, "No space left on device")

    def fdopen(fd, mode):
        opened.append(fd)
        handle = real_fdopen(fd, mode)
        return FullDisk(handle) if len(opened) == 3 else handle

    monkeypatch.setattr(output_files.os, "fdopen", fdopen)
    result = invoke("run", config, "--out", folder.parent)
    assert result.exit_code == 1
    assert "No space left on device" in result.output and "Traceback" not in result.output
    assert hashes(folder) == before  # every old file whole, no temporary left behind


def test_crash_during_renames_leaves_only_whole_files(edited, monkeypatch):
    config, folder, before = edited
    real_replace = os.replace
    calls = []

    def replace_then_crash(src, dst):
        calls.append(dst)
        if len(calls) == 3:
            raise OSError(5, "Input/output error")
        real_replace(src, dst)

    monkeypatch.setattr(output_files.os, "replace", replace_then_crash)
    assert invoke("run", config, "--out", folder.parent).exit_code == 1
    after = hashes(folder)
    assert set(after) == set(before)  # no temporary file left behind
    # the two files renamed before the crash are whole new versions (as a clean run of the
    # changed scenario writes them); every other file is the whole old version
    clean = folder.parent.parent / "clean"
    monkeypatch.setattr(output_files.os, "replace", real_replace)
    assert invoke("run", config, "--out", clean).exit_code == 0
    fresh = hashes(clean / "case")
    renamed = {Path(p).name for p in calls[:2]}
    for name, digest in after.items():
        assert digest == (fresh[name] if name in renamed else before[name]), name
    assert before["timeseries.csv"] != fresh["timeseries.csv"]


def test_interrupt_while_writing_leaves_no_partial_file(done, monkeypatch):
    config, folder = done
    before = hashes(folder)

    def interrupted(fd, data):
        raise KeyboardInterrupt

    monkeypatch.setattr(output_files.os, "fsync", lambda fd: interrupted(fd, None))
    result = invoke("run", config, "--out", folder.parent)
    assert result.exit_code == 130
    assert "interrupted" in result.output
    assert hashes(folder) == before


def test_render_failure_writes_nothing(done, monkeypatch):
    config, folder = done
    before = hashes(folder)
    from springmass.output import figures as plots

    def broken(*args, **kwargs):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(plots, "energy_figure", broken)
    config.write_text(GOOD.replace("damping: 0.1", "damping: 0.3"))
    result = invoke("run", config, "--out", folder.parent)
    assert result.exit_code != 0
    assert hashes(folder) == before  # everything is rendered before anything is written


def test_unwritable_output_folder_is_a_clear_error(tmp_path):
    config = tmp_path / "case.yaml"
    config.write_text(GOOD)
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    result = invoke("run", config, "--out", blocker / "out")
    assert result.exit_code == 1
    assert "cannot create output folder" in result.output
    assert "Traceback" not in result.output


def test_divergence_keeps_previous_outputs(done):
    config, folder = done
    before = hashes(folder)
    config.write_text(
        GOOD.replace("integrator: rk4", "integrator: euler")
        .replace("step: 0.01", "step: 0.9")
        .replace("duration: 5.0", "duration: 9000.0")
    )
    result = invoke("run", config, "--out", folder.parent)
    assert result.exit_code == 1
    assert "euler diverged: the state overflowed at t = " in result.output
    assert "stable here only for step < 0.9" in result.output or "step <" in result.output
    assert hashes(folder) == before


def test_adaptive_failure_is_a_warning_with_nan_after(tmp_path, monkeypatch):
    import scipy.integrate

    class GivesUpHalfWay(scipy.integrate.RK45):
        """RK45 failing as scipy's solvers do when the step underflows, half-way."""

        def step(self):
            if self.t > 0.5 * self.t_bound:
                self.status = "failed"
                return "Required step size is less than spacing between numbers."
            return super().step()

    monkeypatch.setattr(scipy.integrate, "RK45", GivesUpHalfWay)
    config = tmp_path / "case.yaml"
    config.write_text(GOOD.replace("integrator: rk4", "integrator: rk45"))
    result = invoke("run", config, "--out", tmp_path / "out")
    assert result.exit_code == 0
    assert "warning: case: rk45 failed at t = " in result.output
    summary = json.loads((tmp_path / "out" / "case" / "summary.json").read_text())
    assert any("rk45 failed" in w for w in summary["warnings"])
    assert np.isfinite(summary["max_error"])
    table = np.genfromtxt(tmp_path / "out" / "case" / "timeseries.csv", delimiter=",", names=True)
    assert np.isnan(table["x1"][-1]) and np.isfinite(table["x1_exact"][-1])


def test_atomic_write_leaves_no_temporary_on_error(tmp_path, monkeypatch):
    target = tmp_path / "x.csv"
    target.write_text("old")
    monkeypatch.setattr(
        output_files.os,
        "replace",
        lambda a, b: (_ for _ in ()).throw(OSError(13, "Permission denied")),
    )
    with pytest.raises(output_files.OutputError, match=r"cannot write .*: Permission denied"):
        output_files.atomic_write(target, b"new")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["x.csv"]


def test_written_files_have_ordinary_permissions(tmp_path):
    # regression: files kept mkstemp's owner-only mode 0600
    mask = os.umask(0o022)
    try:
        path = output_files.atomic_write(tmp_path / "x.csv", b"data")
    finally:
        os.umask(mask)
    assert path.stat().st_mode & 0o777 == 0o644


def test_adaptive_work_limit_stops_a_run_that_would_take_minutes(tmp_path):
    # regression (fuzz): rk45 on a 1e4 rad/s oscillator over 10 s ran for minutes
    config = tmp_path / "case.yaml"
    config.write_text(
        "system: {mass: 1, stiffness: 1.0e+8}\ninitial: {displacement: 1.0}\n"
        "simulation: {duration: 10.0, step: 0.01, integrator: rk45, "
        "max_evaluations: 20000}\n"
    )
    result = invoke("run", config, "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    assert "rk45 stopped at t = " in result.output
    assert "(simulation.max_evaluations = 20,000)" in result.output


def test_a_stopped_adaptive_run_keeps_the_values_it_reached(tmp_path):
    """Regression: the work limit was an exception out of solve_ivp, so every value of the
    run was nan, t = 0 included (the README promises nan only after the time reached), and
    the legend called the initial states 'x0 = nan m'."""
    import csv
    import math

    config = tmp_path / "case.yaml"
    config.write_text(
        "system: {mass: 1, stiffness: 1, damping: 0.1}\n"
        "initial: [{displacement: 1}, {velocity: 1}]\n"
        "simulation: {duration: 100, step: 0.01, integrator: rk45, "
        "max_evaluations: 500}\n"
    )
    result = invoke("run", config, "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    assert "its values after that time are nan" in result.output
    with open(tmp_path / "out" / "case" / "timeseries.csv") as f:
        rows = [r for r in csv.DictReader(f) if r["initial"] == "1"]
    x = [float(r["x1"]) for r in rows]
    assert x[0] == 1.0 and math.isnan(x[-1])
    reached = sum(1 for v in x if not math.isnan(v))
    assert reached > 100 and all(math.isnan(v) for v in x[reached:])
    exact = [float(r["x1_exact"]) for r in rows[:reached]]
    assert max(abs(a - b) for a, b in zip(x, exact)) < 1e-3  # rk45 at its default rtol


def test_timescale_beyond_double_precision_is_refused(tmp_path):
    config = tmp_path / "case.yaml"
    config.write_text(
        "system: {mass: 1.0e-20, stiffness: 1.0e+20}\nsimulation: {duration: 1.0, step: 0.5}\n"
    )
    result = invoke("validate", config)
    assert result.exit_code == 2
    assert "[simulation -> duration] covers 1e+20 rad" in result.output


@pytest.mark.skipif(os.name != "posix", reason="SIGTERM and process ids are POSIX")
def test_sigterm_stops_batch_and_its_workers(tmp_path):
    """Regression: SIGTERM (kill, docker stop) to ``batch`` killed only the main process;
    its pool workers lived on, holding stdout open, so a caller reading it hung forever."""
    import signal
    import subprocess
    import sys
    import time

    root = Path(__file__).parent.parent
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "springmass",
            "batch",
            str(root / "configs"),
            "--out",
            str(tmp_path / "out"),
            "--jobs",
            "2",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        cwd=tmp_path,
    )
    first = proc.stdout.readline()  # a scenario has finished: the pool is at work
    assert first.startswith("[1/"), first
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    try:
        rest, _ = proc.communicate(timeout=30)  # EOF: no worker holds the pipe any more
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("batch did not exit after SIGTERM")
    assert proc.returncode == 143
    assert "error: terminated; files already written are complete" in rest
    assert not list((tmp_path / "out").rglob("*.tmp"))


def test_interrupt_right_after_a_temporary_is_made_leaves_none(tmp_path, monkeypatch):
    """The window between mkstemp and recording the temporary: an interrupt there used to
    leave it behind."""
    real = output_files._temporary

    def made_then_interrupted(folder, name, data):
        real(folder, name, data)
        raise KeyboardInterrupt

    monkeypatch.setattr(output_files, "_temporary", made_then_interrupted)
    with pytest.raises(KeyboardInterrupt):
        output_files.write_files(tmp_path, {"x.csv": b"data"})
    assert list(tmp_path.iterdir()) == []
