"""springmass batch: parallel runs, failures that do not stop the rest, index, --check."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pytest
from cli_runner import invoke

from springmass.app import batch, inputs
from springmass.app import check as batch_check

QUICK = """\
title: quick {name}
system: {{mass: 1.0, damping: {c}, stiffness: 4.0}}
forcing: {{amplitude: 1.0, frequency_ratio: 0.8}}
simulation: {{duration: 4.0, step: 0.02, integrator: rk4}}
"""
SWEEP = """\
system: {mass: [[2, 0], [0, 3]], stiffness: [[2, -1], [-1, 1]], damping: {modal: 0.05}}
forcing: {amplitude: [1, 0]}
sweep: {ratio: {start: 0.2, stop: 3.0, points: 60}}
"""
STUDY = """\
system: {natural_frequency: 1.0}
forcing: {amplitude: 1.0}
sweep: {ratio: {start: 0.1, stop: 2.0, points: 50}}
study: {vary: {system.damping_ratio: [0.1, 0.3]}}
"""
BROKEN = "system: {mass: -1, stiffness: 1}\nsimulation: {duration: 1, step: 0.1}\n"


def make_project(folder: Path, names=("a", "b", "two", "family")) -> Path:
    folder.mkdir(parents=True)
    texts = {
        "a": QUICK.format(name="a", c=0.1),
        "b": QUICK.format(name="b", c=0.4),
        "two": SWEEP,
        "family": STUDY,
    }
    for name in names:
        (folder / f"{name}.yaml").write_text(texts[name])
    return folder


def batched(tmp_path: Path, names) -> tuple[Path, Path]:
    """A project of ``names`` under ``tmp_path / "configs"``, batched into ``tmp_path / "out"``."""
    project = make_project(tmp_path / "configs", names=names)
    out = tmp_path / "out"
    assert invoke("batch", project, "--out", out).exit_code == 0
    return project, out


def rewrite(out: Path, relative: str, text: str) -> None:
    """Change one file of ``out`` and its sha256 in ``index.json`` to match, as a batch on
    another platform would have written them."""
    path = out / relative
    path.write_text(text)
    index = json.loads((out / "index.json").read_text())
    for scenario in index["scenarios"]:
        for entry in scenario["files"]:
            if entry["path"] == relative:
                entry["sha256"] = hashlib.sha256(path.read_bytes()).hexdigest()
    (out / "index.json").write_text(json.dumps(index))


def tree_hashes(folder: Path) -> dict[str, str]:
    return {
        p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A four-scenario project (two runs, a sweep, a study) batched once with two jobs."""
    root = tmp_path_factory.mktemp("batch")
    project = make_project(root / "configs")
    out = root / "out"
    result = invoke("batch", project, "--out", out, "--jobs", "2")
    assert result.exit_code == 0, result.output
    return project, out, result.output


def test_batch_runs_everything_and_indexes_it(built):
    _, out, output = built
    assert "[4/4]" in output  # plain progress lines when not on a terminal
    index = json.loads((out / "index.json").read_text())
    names = [s["name"] for s in index["scenarios"]]
    assert names == ["a", "b", "family", "two"]
    for scenario in index["scenarios"]:
        for entry in scenario["files"]:
            data = (out / entry["path"]).read_bytes()
            assert hashlib.sha256(data).hexdigest() == entry["sha256"]
    assert (out / "two" / "sweep.csv").exists() and (out / "a" / "timeseries.csv").exists()
    assert (out / "family" / "study_amplitude.png").exists()
    header = (out / "family" / "study_sweep.csv").read_text().splitlines()[0]
    assert header.startswith("system.damping_ratio,omega,ratio,amplitude_1,phase_1")
    summary = json.loads((out / "family" / "summary.json").read_text())
    assert [m["values"] for m in summary["study"]["members"]] == [
        {"system.damping_ratio": 0.1},
        {"system.damping_ratio": 0.3},
    ]


def test_outputs_are_byte_identical_whatever_the_jobs(built, tmp_path):
    project, out, _ = built
    one = tmp_path / "one"
    assert invoke("batch", project, "--out", one, "--jobs", "1").exit_code == 0
    assert tree_hashes(one) == tree_hashes(out)


def test_one_broken_scenario_does_not_stop_the_others(tmp_path):
    project = make_project(tmp_path / "configs", names=("a", "two"))
    (project / "broken.yaml").write_text(BROKEN)
    out = tmp_path / "out"
    result = invoke("batch", project, "--out", out, "--jobs", "2")
    assert result.exit_code == 1
    assert "1 of 3 scenarios failed" in result.output
    assert "broken" in result.output and "[system -> mass] must be > 0" in result.output
    for name in ("a", "two"):
        assert (out / name / "summary.json").exists()
    assert not (out / "broken").exists()
    index = json.loads((out / "index.json").read_text())
    assert [s["error"] is not None for s in index["scenarios"]] == [False, True, False]


def test_check_passes_then_catches_a_changed_input(built, tmp_path):
    project, built_out, _ = built
    out = tmp_path / "out"
    shutil.copytree(built_out, out)
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 0, result.output
    assert "check: all" in result.output and "files match" in result.output

    before = tree_hashes(out)
    changed = tmp_path / "changed"
    shutil.copytree(project, changed)
    (changed / "b.yaml").write_text(QUICK.format(name="b", c=0.41))
    result = invoke("batch", changed, "--out", out, "--check")
    assert result.exit_code == 1
    assert f"differs: {out / 'b' / 'timeseries.csv'}" in result.output
    assert "summary.json" in result.output
    assert tree_hashes(out) == before  # --check changes nothing


def test_check_tolerates_last_bit_differences_only(tmp_path):
    project, out = batched(tmp_path, ("a",))
    lines = (out / "a" / "timeseries.csv").read_text().splitlines()
    cells = lines[5].split(",")
    cells[1] = repr(float(cells[1]) * (1 + 4e-16))  # a platform's last-bit difference
    lines[5] = ",".join(cells)
    rewrite(out, "a/timeseries.csv", "\n".join(lines) + "\n")
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 0, result.output
    cells[1] = repr(float(cells[1]) * (1 + 1e-6))  # a real change
    lines[5] = ",".join(cells)
    rewrite(out, "a/timeseries.csv", "\n".join(lines) + "\n")
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1 and "line 6, column x1" in result.output


def test_check_reports_missing_and_stale_files(tmp_path):
    project, out = batched(tmp_path, ("a", "b"))
    (out / "a" / "energy.png").unlink()
    (project / "b.yaml").unlink()  # b's results are now stale
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1
    assert "energy.png: missing" in result.output
    assert (
        f"{out / 'b' / 'summary.json'}: listed in index.json but no longer produced"
        in result.output
    )


def test_check_of_one_scenario_says_nothing_of_the_others(tmp_path):
    """Regression: checking one file of a project reported every other scenario's files as
    'listed in index.json but no longer produced'."""
    project, out = batched(tmp_path, ("a", "b"))
    result = invoke("batch", project / "a.yaml", "--out", out, "--check")
    assert result.exit_code == 0, result.output


def test_check_reports_a_damaged_csv_and_an_unreadable_file(tmp_path):
    """Regression: a row with a missing field, or a folder where a file was, was a traceback."""
    project, out = batched(tmp_path, ("a",))
    path = out / "a" / "timeseries.csv"
    lines = path.read_text().splitlines()
    lines[2] = lines[2].rsplit(",", 1)[0]
    path.write_text("\n".join(lines) + "\n")
    (out / "a" / "energy.png").unlink()
    (out / "a" / "energy.png").mkdir()
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1 and "Traceback" not in result.output
    assert f"differs: {path}: line 3 has 7 fields, the header 8" in result.output
    assert f"differs: {out / 'a' / 'energy.png'}: is a folder, not a file" in result.output


def test_png_comparison_tolerates_tiny_pixel_noise(tmp_path):
    import numpy as np
    from matplotlib.image import imsave

    image = np.random.default_rng(0).random((50, 80, 3))
    imsave(tmp_path / "a.png", image)
    noisy = image.copy()
    noisy[0, 0] = 1 - noisy[0, 0]  # 1 pixel of 4000: 0.025%
    imsave(tmp_path / "b.png", noisy)
    assert batch_check.file_difference(tmp_path / "a.png", tmp_path / "b.png") is None
    noisy[:10] = 0  # 20% of the pixels
    imsave(tmp_path / "c.png", noisy)
    assert "of the pixels differ" in batch_check.file_difference(
        tmp_path / "a.png", tmp_path / "c.png"
    )


def test_duplicate_names_fail_that_scenario(tmp_path):
    project = make_project(tmp_path / "configs", names=("a",))
    (project / "z.yaml").write_text("name: a\n" + QUICK.format(name="z", c=0.1))
    result = invoke("batch", project, "--out", tmp_path / "out")
    assert result.exit_code == 1
    assert "'a' is already the name of" in result.output


def test_a_folder_given_twice_runs_each_scenario_once(tmp_path):
    """Regression: ``batch configs ./configs`` clashed every scenario with itself: FAILED
    lines, a count past the total ("[2/1]"), and exit 0."""
    project = make_project(tmp_path / "configs", names=("a",))
    result = invoke(
        "batch", project, project.parent / "." / "configs", "--out", tmp_path / "o", "--jobs", "1"
    )
    assert result.exit_code == 0, result.output
    assert "FAILED" not in result.output and "[2/" not in result.output


def test_missing_path_is_bad_input(tmp_path):
    result = invoke("batch", tmp_path / "nowhere", "--out", tmp_path / "out")
    assert result.exit_code == 2 and "no such file or folder" in result.output


def test_progress_bar_on_a_terminal(tmp_path, monkeypatch):
    project = make_project(tmp_path / "configs", names=("a",))
    monkeypatch.setattr(batch, "is_terminal", lambda: True)
    result = invoke("batch", project, "--out", tmp_path / "out", "--jobs", "1")
    assert result.exit_code == 0, result.output
    assert "[1/1]" not in result.output  # the rich bar, not plain lines
    assert (tmp_path / "out" / "a" / "summary.json").exists()


# --------------------------------------------------------------------------- one bad file
# Issue 9, item 3: whatever one file holds, it is that file's clean refusal.


def _deep(path: Path) -> None:
    path.write_text("system: " + "[" * 500 + "]" * 500 + "\n")  # RecursionError in PyYAML


def _long_integer(path: Path) -> None:  # int() refuses more than 4,300 digits
    path.write_text(f"system: {{mass: 1{'0' * 5000}, stiffness: 1}}\n")


def _link_loop(path: Path) -> None:
    path.symlink_to(path.name)


def _unreadable(path: Path) -> None:
    import os

    if os.name == "posix" and os.geteuid() != 0:
        path.write_text(QUICK.format(name="x", c=0.1))
        path.chmod(0)
    elif Path("/proc/self/mem").exists():  # root reads anything, but not this: EIO
        path.symlink_to("/proc/self/mem")
    else:
        pytest.skip("no file this user cannot read")


BAD_FILES = {"deep": _deep, "long-integer": _long_integer, "loop": _link_loop}
BAD_FILES["unreadable"] = _unreadable


@pytest.fixture(params=list(BAD_FILES))
def bad_file(request, tmp_path) -> Path:
    path = tmp_path / "configs" / f"{request.param}.yaml"
    path.parent.mkdir()
    BAD_FILES[request.param](path)
    return path


def test_one_unreadable_file_fails_alone_in_a_batch(bad_file, tmp_path):
    (bad_file.parent / "a.yaml").write_text(QUICK.format(name="a", c=0.1))
    out = tmp_path / "out"
    result = invoke("batch", bad_file.parent, "--out", out, "--jobs", "1")
    assert result.exit_code == 1, result.output
    assert "internal error" not in result.output and "Traceback" not in result.output
    assert "1 of 2 scenarios failed" in result.output
    row = next(line for line in result.output.splitlines() if f"  {bad_file}:" in line)
    assert row.split()[0] == bad_file.stem
    assert (out / "a" / "summary.json").exists()
    index = json.loads((out / "index.json").read_text())
    errors = {s["name"]: s["error"] for s in index["scenarios"]}
    assert errors["a"] is None and errors[bad_file.stem].startswith(f"{bad_file}:")


@pytest.mark.parametrize("command", ["validate", "run"])
def test_one_unreadable_file_is_a_clean_refusal(bad_file, tmp_path, command):
    good = bad_file.parent / "a.yaml"
    good.write_text(QUICK.format(name="a", c=0.1))
    out = ["--out", tmp_path / "out"] if command == "run" else []
    result = invoke(command, good, bad_file, *out)
    assert result.exit_code == 2, result.output
    assert result.output.startswith(f"error: {bad_file}:")  # and the line, where known
    assert len(result.output.splitlines()) == 1  # one line, naming the file
    assert "internal error" not in result.output
    assert not (tmp_path / "out").exists()  # nothing runs when a file is bad


@pytest.mark.parametrize(
    ("raised", "message"),
    [
        (RecursionError("maximum recursion depth exceeded"), "is nested too deeply to be read"),
        (PermissionError(13, "Permission denied"), r"cannot be read \(Permission denied\)"),
        (
            ValueError("Exceeds the limit (4300 digits); use sys.set_int_max_str_digits()"),
            r"cannot be read as a scenario \(Exceeds the limit \(4300 digits\)\)$",
        ),
        (KeyError("x" * 1000), r"cannot be read as a scenario \('x{196}\.\.\.\)$"),
    ],
)
def test_any_failure_to_load_a_file_is_that_files_problem(tmp_path, monkeypatch, raised, message):
    """The per-file boundary holds whatever the loader raises (the loader itself refuses
    each input it knows; this is for the ones it does not)."""
    from springmass import scenario as config
    from springmass.errors import ConfigError

    def failing(path, overrides=()):
        raise raised

    monkeypatch.setattr(config, "load_scenario", failing)
    path = tmp_path / "x.yaml"
    path.write_text("system: {}\n")
    with pytest.raises(ConfigError, match=message) as caught:
        inputs.load_file(path)
    assert caught.value.source == str(path)


def test_a_link_loop_given_by_name_fails_that_file_only(tmp_path):
    """Regression: spotting a file given twice resolved the link loop and raised."""
    project = make_project(tmp_path / "configs", names=("a",))
    loop = project / "loop.yaml"
    _link_loop(loop)
    result = invoke("batch", project / "a.yaml", loop, "--out", tmp_path / "out", "--jobs", "1")
    assert result.exit_code == 1, result.output
    assert "1 of 2 scenarios failed" in result.output
    assert (tmp_path / "out" / "a" / "summary.json").exists()


# --------------------------------------------------------------------------- signals
# Issue 9, item 4: a signal stops the batch at once, and workers never outlive it.

SLOW = """\
system: {{mass: 1.0, damping: 0.1, stiffness: 4.0}}
initial: {{displacement: 1.0}}
simulation: {{duration: {duration}, step: 0.5, integrator: rk45, rtol: 1.0e-12, atol: 1.0e-14}}
"""


def slow_project(folder: Path) -> Path:
    """One quick scenario, then five that compute for a few seconds each: when the quick one
    is reported, the workers are busy computing, far from writing."""
    folder.mkdir(parents=True)
    (folder / "a-quick.yaml").write_text(SLOW.format(duration=20.0))
    for i in range(5):
        (folder / f"b-slow-{i}.yaml").write_text(SLOW.format(duration=1500.0))
    return folder


def start_batch(tmp_path: Path, *prefix: str, jobs: int = 2):
    """``springmass batch`` of :func:`slow_project` in its own session (as from a terminal:
    Ctrl-C reaches its whole process group), once its first scenario is reported."""
    import subprocess
    import sys

    project = slow_project(tmp_path / "configs")
    command = prefix or (sys.executable, "-m", "springmass")
    proc = subprocess.Popen(
        [*command, "batch", str(project), "--out", str(tmp_path / "out"), "--jobs", str(jobs)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    first = proc.stdout.readline()
    assert first.startswith("[1/6] a-quick: "), first + proc.stderr.read()
    return proc


def children(pid: int) -> list[int]:
    return [
        int(child)
        for task in Path(f"/proc/{pid}/task").iterdir()
        for child in (task / "children").read_text().split()
    ]


def alive(pid: int) -> bool:
    """Whether ``pid`` runs (a zombie left for a parent that does not reap it does not)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (FileNotFoundError, ProcessLookupError):
        return False


def wait_until(condition, seconds: float) -> bool:
    import time

    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


linux_only = pytest.mark.skipif(
    not Path("/proc/self/task").exists(), reason="finds the workers through /proc"
)


@linux_only
@pytest.mark.parametrize(("signal_name", "code"), [("SIGTERM", 143), ("SIGINT", 130)])
def test_a_signal_stops_the_batch_at_once(tmp_path, signal_name, code):
    """Regression: after SIGTERM or Ctrl-C, batch took 12-13 s to exit, started and wrote the
    queued scenarios, and Ctrl-C printed three workers' tracebacks."""
    import os
    import signal
    import subprocess
    import time

    proc = start_batch(tmp_path)
    workers = children(proc.pid)
    try:
        time.sleep(0.3)
        before = sorted(p.name for p in (tmp_path / "out").iterdir())
        sent = time.monotonic()
        if signal_name == "SIGINT":  # a terminal's Ctrl-C: the whole foreground group
            os.killpg(proc.pid, signal.SIGINT)
        else:  # kill, docker stop: the main process only
            proc.send_signal(signal.SIGTERM)
        try:
            out, err = proc.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            pytest.fail(f"batch still running 15 s after {signal_name}")
        took = time.monotonic() - sent
    finally:
        for pid in [proc.pid, *workers]:
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
    assert proc.returncode == code
    assert took < 2.0, f"exit {took:.1f} s after the signal"
    assert "Traceback" not in err and "Traceback" not in out
    assert err.endswith("files already written are complete, none is partial\n"), err
    assert len(err.splitlines()) == 1, err
    assert before == ["a-quick"]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == before  # none started since
    assert not list((tmp_path / "out").rglob("*.tmp"))
    assert len(workers) == 2 and not any(alive(pid) for pid in workers)


@linux_only
@pytest.mark.parametrize("watch", ["kernel", "thread"])
def test_workers_exit_when_the_parent_is_killed(tmp_path, watch):
    """Regression: after ``kill -9`` of batch, its workers were alive 7 minutes later. The
    kernel tells them on Linux (PR_SET_PDEATHSIG); elsewhere a thread watches for it."""
    import os
    import signal
    import sys

    prefix = ()
    if watch == "thread":
        prefix = (
            sys.executable,
            "-c",
            "import sys; from springmass import cli; from springmass.app import pool; "
            "pool._die_with_parent = lambda: False; sys.argv[0] = 'springmass'; cli.main()",
        )
    proc = start_batch(tmp_path, *prefix)
    workers = children(proc.pid)
    try:
        assert len(workers) == 2 and all(alive(pid) for pid in workers)
        proc.kill()
        proc.wait(timeout=5)
        assert wait_until(lambda: not any(alive(pid) for pid in workers), 10.0)
    finally:
        for pid in workers:
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
        proc.stdout.close()
        proc.stderr.close()


# --------------------------------------------------------------------------- output
# Issue 9, items 5 and 16: a closed pipe does not stop the work; a closing line says it all.


def test_a_closed_pipe_stops_the_output_not_the_work(tmp_path):
    """Regression: ``springmass batch | head -1`` ended with BrokenPipeError partway, with no
    index.json."""
    import subprocess
    import sys

    project = make_project(tmp_path / "configs", names=("a", "b", "two"))
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "springmass", "batch", str(project), "--out", str(out), "-j", "1"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout.readline().startswith("[1/3] ")
    proc.stdout.close()  # as `| head -1` does: every later line meets a closed pipe
    err = proc.stderr.read()
    assert proc.wait(timeout=60) == 0, err
    assert err == ""
    index = json.loads((out / "index.json").read_text())
    assert [s["name"] for s in index["scenarios"]] == ["a", "b", "two"]
    for scenario in index["scenarios"]:
        assert scenario["error"] is None and len(scenario["files"]) >= 5
        for entry in scenario["files"]:
            data = (out / entry["path"]).read_bytes()
            assert hashlib.sha256(data).hexdigest() == entry["sha256"]


@pytest.mark.parametrize("terminal", [True, False])
def test_batch_ends_with_a_closing_line(tmp_path, monkeypatch, terminal):
    """Regression: on a terminal the progress bar was erased and nothing followed."""
    import re

    project = make_project(tmp_path / "configs", names=("a",))
    (project / "broken.yaml").write_text(BROKEN)
    monkeypatch.setattr(batch, "is_terminal", lambda: terminal)
    out = tmp_path / "out"
    result = invoke("batch", project, "--out", out, "--jobs", "1")
    assert result.exit_code == 1, result.output
    last = result.output.splitlines()[-1]
    closing = rf"batch: 2 scenarios, 8 files, 1 failed; results in {re.escape(str(out))}"
    assert re.fullmatch(closing + r" \(\d+\.\d s\)", last), last


# --------------------------------------------------------------------------- --check
# Issue 9, item 8: --check checks everything, and says what differs.


def index_of(out: Path) -> dict:
    return json.loads((out / "index.json").read_text())


def test_check_verifies_the_index(tmp_path):
    """Regression: zeroed sha256s, a removed entry or no index.json at all still gave
    'all files match'."""
    project, out = batched(tmp_path, ("a", "b"))
    index = index_of(out)
    a, b = index["scenarios"]
    assert (a["name"], b["name"]) == ("a", "b")
    for entry in a["files"]:
        entry["sha256"] = "0" * 64
    index["scenarios"] = [a]  # b's entry removed
    (out / "index.json").write_text(json.dumps(index))
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1
    assert "files match" not in result.output
    for entry in a["files"]:
        digest = hashlib.sha256((out / entry["path"]).read_bytes()).hexdigest()
        assert (
            f"differs: {out / 'index.json'}: lists sha256 0000000000000000... for "
            f"{entry['path']}, the file's is {digest[:16]}..."
        ) in result.output
    for entry in b["files"]:
        assert f"differs: {out / entry['path']}: not listed in index.json" in result.output
    assert len([line for line in result.output.splitlines() if "differs" in line]) == 16

    (out / "index.json").unlink()
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1
    assert f"differs: {out / 'index.json'}: missing" in result.output
    assert "files match" not in result.output


def test_check_reports_an_index_it_cannot_read(tmp_path):
    project, out = batched(tmp_path, ("a",))
    (out / "index.json").write_text('{"scenarios": [{"name": "a"}]}')
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1 and "internal error" not in result.output
    assert f"differs: {out / 'index.json'}: is not laid out as springmass writes it" in (
        result.output
    )
    (out / "index.json").write_text("[" * 100_000)
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1 and "internal error" not in result.output
    assert f"differs: {out / 'index.json'}: is not valid JSON" in result.output


def _png(path: Path, mode: str) -> None:
    from PIL import Image

    Image.new(mode, (40, 20), "white").save(path)


def test_a_file_of_the_wrong_kind_where_a_png_belongs_is_a_difference(tmp_path):
    """Regression: text or a truncated PNG where a PNG belongs was an internal error."""
    good = tmp_path / "good.png"
    _png(good, "RGBA")
    text = tmp_path / "text.png"
    text.write_text("not an image")
    truncated = tmp_path / "truncated.png"
    truncated.write_bytes(good.read_bytes()[:60])
    assert batch_check.file_difference(text, good) == "is not a PNG (it starts with b'not an i')"
    assert batch_check.file_difference(truncated, good).startswith("is not a whole PNG (")


def test_png_modes_that_differ_are_named(tmp_path):
    """Regression: RGB vs RGBA was reported as 'image size 1600x1000 vs 1600x1000'."""
    _png(tmp_path / "rgb.png", "RGB")
    _png(tmp_path / "rgba.png", "RGBA")
    why = batch_check.file_difference(tmp_path / "rgb.png", tmp_path / "rgba.png")
    assert why == "image mode RGB (3 channels) vs RGBA (4 channels) regenerated"
    from PIL import Image

    Image.new("RGBA", (40, 21), "white").save(tmp_path / "taller.png")
    why = batch_check.file_difference(tmp_path / "taller.png", tmp_path / "rgba.png")
    assert why == "image size 40x21 vs 40x20 regenerated"


@pytest.mark.parametrize(
    ("old", "new", "why"),
    [
        ('{"converged": 1}', '{"converged": true}', "converged: 1 (number) vs true (boolean)"),
        ('{"x": [true]}', '{"x": [1.0]}', "x[0]: true (boolean) vs 1.0 (number)"),
        ('{"x": null}', '{"x": 0}', "x: null (null) vs 0 (number)"),
        ('{"x": "1"}', '{"x": 1}', 'x: "1" (string) vs 1 (number)'),
        ('{"x": {"y": 2}}', '{"x": [2]}', 'x: {"y": 2} (object) vs [2] (array)'),
        ("[1, 2]", '{"a": 1}', 'top level: [1, 2] (array) vs {"a": 1} (object)'),
        ('{"x": 1}', '{"x": 1.0000000000001}', None),  # one JSON type: numbers, in tolerance
        ('{"x": 1}', '{"x": 1.001}', "x: 1 vs 1.001"),
        ('{"x": "a"}', '{"x": "b"}', 'x: "a" vs "b"'),
    ],
)
def test_json_types_are_compared(tmp_path, old, new, why):
    """Regression: JSON ``true`` vs ``1`` passed (Python's True == 1)."""
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(old)
    b.write_text(new)
    assert batch_check.file_difference(a, b) == (why and f"{why} regenerated")


@pytest.mark.parametrize(
    ("old", "why"),
    [
        (b'{"x": tru', "is not valid JSON (Expecting value: line 1 column 7 (char 6))"),
        (b'{"x": "\xff"}', "is not UTF-8 text (0xff at offset 7)"),
        (b"[" * 100_000, "is not valid JSON (maximum recursion depth exceeded while decoding a "),
    ],
)
def test_a_json_file_that_cannot_be_read_says_why(tmp_path, old, why):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_bytes(old)
    b.write_text('{"x": true}')
    assert batch_check.file_difference(a, b).startswith(why)


def test_unreadable_and_wrong_type_files_are_differences(tmp_path):
    """Every file that cannot be compared says why: a pipe (which reading would wait on
    for ever), a folder, a cell that is not a number, bytes that are not text."""
    import os

    project, out = batched(tmp_path, ("a",))
    folder = out / "a"
    (folder / "energy.png").unlink()
    os.mkfifo(folder / "energy.png")
    (folder / "modes.csv").write_bytes(b"\xfe\xff")
    lines = (folder / "timeseries.csv").read_text().splitlines()
    lines[3] = lines[3].replace(lines[3].split(",")[2], "abc", 1)
    (folder / "timeseries.csv").write_text("\n".join(lines) + "\n")
    result = invoke("batch", project, "--out", out, "--check")
    assert result.exit_code == 1 and "internal error" not in result.output
    column = lines[0].split(",")[2]
    assert f"differs: {folder / 'energy.png'}: is not a regular file" in result.output
    assert f"differs: {folder / 'modes.csv'}: is not UTF-8 text (0xfe at offset 0)" in (
        result.output
    )
    assert f"differs: {folder / 'timeseries.csv'}: line 4, column {column}: 'abc' is not a " in (
        result.output
    )


def test_a_batch_that_fails_whole_still_writes_its_index(tmp_path):
    """Regression: when every scenario failed, no index.json said so."""
    (tmp_path / "bad.yaml").write_text("system: {mass: -1, stiffness: 1}\n")
    out = tmp_path / "out"
    result = invoke("batch", tmp_path / "bad.yaml", "--out", out, "--jobs", "1")
    assert result.exit_code == 1
    index = json.loads((out / "index.json").read_text())
    assert [(s["name"], s["files"]) for s in index["scenarios"]] == [("bad", [])]
    assert "[system -> mass] must be > 0" in index["scenarios"][0]["error"]


def test_a_batch_of_one_file_keeps_the_others_in_the_index(tmp_path):
    """Regression: `batch a.yaml` rewrote index.json with `a` alone, so a later `--check`
    of the whole project said every other scenario's files were not listed."""
    for name in ("a", "b"):
        (tmp_path / f"{name}.yaml").write_text(QUICK.format(name=name, c=0.1))
    out = tmp_path / "out"
    assert invoke("batch", tmp_path, "--out", out, "--jobs", "1").exit_code == 0
    (tmp_path / "a.yaml").write_text(QUICK.format(name="a", c=0.2))  # an edit, rerun alone
    assert invoke("batch", tmp_path / "a.yaml", "--out", out, "--jobs", "1").exit_code == 0
    index = json.loads((out / "index.json").read_text())
    assert [s["name"] for s in index["scenarios"]] == ["a", "b"]
    result = invoke("batch", tmp_path, "--out", out, "--jobs", "1", "--check")
    assert result.exit_code == 0, result.output
