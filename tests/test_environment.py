"""Matplotlib's environment on the command line: no folder left per run, no stray lines."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from springmass.output import environment

GOOD = """\
name: good
system: {mass: 1.0, damping: 0.1, stiffness: 4.0}
initial: {displacement: 0.1}
simulation: {duration: 2.0, step: 0.01, integrator: rk4}
"""

posix = pytest.mark.skipif(os.name != "posix", reason="a per-user folder by uid: POSIX")


def springmass(tmp_path: Path, *args, **env) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "springmass", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={**os.environ, **env},
        timeout=300,
    )


def only_house_lines(stderr: str) -> bool:
    return all(line.startswith(("error:", "warning:")) for line in stderr.splitlines())


@posix
def test_an_unwritable_matplotlib_folder_leaves_no_folder_per_run(tmp_path):
    """Regression: with HOME and MPLCONFIGDIR unwritable, every run left a matplotlib-*
    folder in the temporary folder and printed matplotlib's two-line warning."""
    config = tmp_path / "good.yaml"
    config.write_text(GOOD)
    temp = tmp_path / "tmp"  # this test's own temporary folder: no other process's folders
    temp.mkdir()
    blocker = tmp_path / "file"
    blocker.write_text("a file: nothing can be made below it, not even by root")
    unwritable = str(blocker / "sub")
    inodes = []
    for _ in range(2):
        done = springmass(
            tmp_path, "run", config, "--out", tmp_path / "out",
            HOME=unwritable, MPLCONFIGDIR=unwritable, TMPDIR=str(temp),
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        assert only_house_lines(done.stderr), done.stderr
        assert [p.name for p in temp.iterdir()] == [f"springmass-matplotlib-{os.getuid()}"]
        shared = temp / f"springmass-matplotlib-{os.getuid()}"
        assert shared.lstat().st_mode & 0o777 == 0o700
        inodes.append(shared.lstat().st_ino)
    assert inodes[0] == inodes[1]  # one folder, reused
    assert (tmp_path / "out" / "good" / "displacement.png").stat().st_size > 0


def test_a_bogus_mplbackend_does_not_matter_to_png_files(tmp_path):
    """Regression: MPLBACKEND=bogus stopped matplotlib's import: "internal error". The
    command line writes PNG files through Agg only, whatever the variable says."""
    config = tmp_path / "good.yaml"
    config.write_text(GOOD)
    done = springmass(tmp_path, "run", config, "--out", tmp_path / "out", MPLBACKEND="bogus")
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    clean = springmass(tmp_path, "run", config, "--out", tmp_path / "clean")
    assert clean.returncode == 0, clean.stderr
    for name in ("displacement.png", "phase_portrait.png", "energy.png"):
        assert (tmp_path / "out" / "good" / name).read_bytes() == (
            tmp_path / "clean" / "good" / name
        ).read_bytes()


@posix
@pytest.mark.parametrize("squat", ["open to others", "a link", "a file"])
def test_a_shared_folder_that_is_not_private_is_not_used(tmp_path, monkeypatch, squat):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    folder = tmp_path / f"springmass-matplotlib-{os.getuid()}"
    if squat == "open to others":
        folder.mkdir()
        folder.chmod(0o777)
    elif squat == "a link":
        (tmp_path / "elsewhere").mkdir(mode=0o700)
        folder.symlink_to(tmp_path / "elsewhere", target_is_directory=True)
    else:
        folder.write_text("")
    assert environment._shared_folder() is None


@posix
def test_a_writable_matplotlib_folder_is_left_as_it_is(tmp_path, monkeypatch):
    monkeypatch.setenv("MPLCONFIGDIR", str(tmp_path / "not" / "yet" / "made"))
    monkeypatch.setenv("MPLBACKEND", "bogus")
    monkeypatch.setattr(environment, "_route_log", lambda: None)  # this process's loggers
    environment.prepare_matplotlib()
    assert os.environ["MPLCONFIGDIR"] == str(tmp_path / "not" / "yet" / "made")
    assert os.environ["MPLBACKEND"] == "Agg"
    assert not (tmp_path / "not").exists()  # nothing made: matplotlib makes it if it draws


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs Linux's /proc")
def test_a_folder_that_os_access_calls_writable_but_is_not_leaves_no_folder(tmp_path):
    """Regression: as root, os.access says /proc is writable, but no folder can be made
    there: MPLCONFIGDIR=/proc/x left a matplotlib-* folder in TMPDIR per run."""
    config = tmp_path / "good.yaml"
    config.write_text(GOOD)
    temp = tmp_path / "tmp"
    temp.mkdir()
    for _ in range(2):
        done = springmass(
            tmp_path, "run", config, "--out", tmp_path / "out",
            MPLCONFIGDIR="/proc/springmass-nope", TMPDIR=str(temp),
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        assert only_house_lines(done.stderr), done.stderr
        assert [p.name for p in temp.iterdir()] == [f"springmass-matplotlib-{os.getuid()}"]
