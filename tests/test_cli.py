"""The command line: every command, exit codes, and bad input that writes nothing."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest
from cli_runner import invoke

ROOT = Path(__file__).parent.parent

GOOD = """\
name: good
system: {mass: 1.0, damping: 0.1, stiffness: 4.0}
forcing: {amplitude: 1.0, frequency_ratio: 0.5}
initial: {displacement: 0.1, velocity: 0.0}
simulation: {duration: 5.0, step: 0.01, integrator: rk4}
"""


def write(tmp_path: Path, text: str, name: str = "case.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_run_writes_every_file_and_says_where(tmp_path):
    result = invoke("run", write(tmp_path, GOOD), "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    folder = tmp_path / "out" / "good"
    names = {
        "timeseries.csv",
        "summary.json",
        "displacement.png",
        "phase_portrait.png",
        "energy.png",
        "fft.csv",
        "fft.png",
        "modes.csv",
    }
    assert {p.name for p in folder.iterdir()} == names
    for name in names:
        assert f"wrote {folder / name}" in result.output
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["integrator"] == "rk4" and summary["steps"] == 500
    assert summary["regime"] == "underdamped"
    assert 0 < summary["max_error"] < 1e-8
    header = (folder / "timeseries.csv").read_text().splitlines()[0]
    assert header.startswith("t,x1,v1")


@pytest.mark.parametrize("command", ["run", "sweep"])
def test_jobs_change_the_speed_not_the_bytes(tmp_path, command):
    """``--jobs 2`` draws in a forked child; every file is the same as with ``--jobs 1``."""
    config = ROOT / "configs" / "two-dof.yaml"
    for jobs in (1, 2):
        result = invoke(command, config, "--out", tmp_path / str(jobs), "--jobs", jobs)
        assert result.exit_code == 0, result.output
    one, two = tmp_path / "1" / "two-dof", tmp_path / "2" / "two-dof"
    names = sorted(p.name for p in one.iterdir())
    assert names == sorted(p.name for p in two.iterdir()) and len(names) >= 5
    assert all((one / n).read_bytes() == (two / n).read_bytes() for n in names)


def test_run_integrator_override(tmp_path):
    result = invoke("run", write(tmp_path, GOOD), "--out", tmp_path, "--integrator", "exact")
    assert result.exit_code == 0, result.output
    summary = json.loads((tmp_path / "good" / "summary.json").read_text())
    assert summary["integrator"] == "exact" and summary["max_error"] == 0.0


def test_unknown_integrator_option_is_bad_input(tmp_path):
    result = invoke("run", write(tmp_path, GOOD), "--out", tmp_path / "out", "--integrator", "rk5")
    assert result.exit_code == 2
    assert "--integrator: unknown integrator 'rk5'" in result.output
    assert not (tmp_path / "out").exists()


def test_validate(tmp_path):
    result = invoke("validate", write(tmp_path, GOOD))
    assert result.exit_code == 0 and "ok " in result.output


def test_integrators_table():
    result = invoke("integrators")
    assert result.exit_code == 0
    lines = result.output.splitlines()
    assert lines[0].split()[:5] == ["name", "order", "kind", "symplectic", "stepping"]
    rows = {line.split()[0]: line.split() for line in lines[1:]}
    assert rows["rk4"][1:5] == ["4", "explicit", "no", "fixed"]
    assert rows["verlet"][3] == "yes"
    assert rows["rk45"][4] == "adaptive"
    assert set(rows) >= {
        "euler",
        "euler-cromer",
        "rk2",
        "newmark",
        "dop853",
        "radau",
        "lsoda",
        "exact",
    }


BAD = {
    "malformed YAML": ("system: [1, 2\n", "is not valid YAML"),
    "wrong type": (
        "system: {mass: one, stiffness: 1}\nsimulation: {duration: 1, step: 0.1}\n",
        "[system -> mass] must be a number",
    ),
    "missing key": (
        "system: {mass: 1, stiffness: 1}\nsimulation: {step: 0.1}\n",
        "[simulation -> duration] is required",
    ),
    "unknown key": (
        "system: {mass: 1, stiffness: 1}\nsimulation: {duration: 1, stpe: 0.1}\n",
        "did you mean 'step'?",
    ),
    "negative mass": (
        "system: {mass: -1, stiffness: 1}\nsimulation: {duration: 1, step: 0.1}\n",
        "[system -> mass] must be > 0",
    ),
    "both frequency forms": (
        "system: {mass: 1, stiffness: 1}\nforcing: {amplitude: 1, frequency: 1, "
        "frequency_ratio: 1}\nsimulation: {duration: 1, step: 0.1}\n",
        "both given",
    ),
    "unknown integrator": (
        "system: {mass: 1, stiffness: 1}\nsimulation: {duration: 1, step: 0.1, "
        "integrator: runge}\n",
        "unknown integrator 'runge'",
    ),
    "no simulation": ("system: {mass: 1, stiffness: 1}\n", "needs a `simulation:` section"),
    "NaN": (
        "system: {mass: 1, stiffness: .nan}\nsimulation: {duration: 1, step: 0.1}\n",
        "must be a finite number",
    ),
    "python tag": ("system: !!python/object/apply:os.system ['true']\n", "is not valid YAML"),
    "escaping name": (
        "name: ../../x\nsystem: {mass: 1, stiffness: 1}\nsimulation: {duration: 1, step: 0.1}\n",
        "[name] must be letters",
    ),
    "step > duration": (
        "system: {mass: 1, stiffness: 1}\nsimulation: {duration: 1, step: 3}\n",
        "must not exceed duration",
    ),
}


@pytest.mark.parametrize("kind", BAD)
def test_bad_input_exit_2_message_and_nothing_written(tmp_path, kind):
    text, fragment = BAD[kind]
    path = write(tmp_path, text)
    out = tmp_path / "out"
    result = invoke("run", path, "--out", out)
    assert result.exit_code == 2, result.output
    assert fragment in result.output
    assert str(path) in result.output
    assert "Traceback" not in result.output
    assert not out.exists()


def test_one_bad_file_among_good_ones_writes_nothing(tmp_path):
    good = write(tmp_path, GOOD, "good.yaml")
    bad = write(tmp_path, BAD["negative mass"][0], "bad.yaml")
    result = invoke("run", good, bad, "--out", tmp_path / "out")
    assert result.exit_code == 2
    assert not (tmp_path / "out").exists()


def test_divergence_exit_1_with_time_and_stability_limit(tmp_path):
    text = GOOD.replace("integrator: rk4", "integrator: euler").replace("step: 0.01", "step: 1.2")
    text = text.replace("duration: 5.0", "duration: 5000.0")
    result = invoke("run", write(tmp_path, text), "--out", tmp_path / "out")
    assert result.exit_code == 1, result.output
    assert "euler diverged" in result.output and "at t = " in result.output
    assert "stable here only for step <" in result.output
    assert "Traceback" not in result.output


def test_coarse_step_warns(tmp_path):
    text = GOOD.replace("step: 0.01", "step: 0.2")
    result = invoke("run", write(tmp_path, text), "--out", tmp_path)
    assert result.exit_code == 0
    assert "steps per period" in result.output
    summary = json.loads((tmp_path / "good" / "summary.json").read_text())
    assert any("steps per period" in w for w in summary["warnings"])


def test_python_dash_m_and_console_script_help():
    out = subprocess.run(
        [sys.executable, "-m", "springmass", "--help"], capture_output=True, text=True, check=True
    )
    for command in ("run", "validate", "integrators"):
        assert command in out.stdout


def test_compare_command(tmp_path):
    path = write(tmp_path, GOOD)
    result = invoke(
        "compare",
        path,
        "--integrators",
        "euler,rk4",
        "--steps",
        "0.04,0.02,0.01",
        "--out",
        tmp_path / "out",
    )
    assert result.exit_code == 0, result.output
    assert "euler" in result.output and "rk4" in result.output
    folder = tmp_path / "out" / "good" / "compare"
    assert (
        (folder / "compare.csv")
        .read_text()
        .startswith("method,step,rtol,max_error,wall_time_s,evaluations")
    )
    summary = json.loads((folder / "summary.json").read_text())
    assert summary  # per-method results, checked in test_compare.py
    assert not (tmp_path / "out" / "good" / "summary.json").exists()  # run's is not touched


@pytest.mark.parametrize(
    ("option", "value", "fragment"),
    [
        ("--integrators", "euler,rk5", "unknown integrator 'rk5'"),
        ("--integrators", "exact", "'exact' is the reference"),
        ("--steps", "0.1,abc", "must be comma-separated numbers"),
        ("--steps", "-0.1", "must be finite numbers > 0"),
    ],
)
def test_compare_bad_options(tmp_path, option, value, fragment):
    result = invoke("compare", write(tmp_path, GOOD), option, value, "--out", tmp_path / "out")
    assert result.exit_code == 2, result.output
    assert fragment in result.output and "Traceback" not in result.output
    assert not (tmp_path / "out").exists()


def test_a_bug_in_figure_code_is_one_line_and_leaves_no_folder(tmp_path, monkeypatch):
    """Regression: an exception in figure code reached the user as a traceback, after an
    empty output folder had been created."""
    from springmass.output import figures as plots

    def broken(ts, title, *options):
        raise ValueError("figure code broke")

    monkeypatch.setattr(plots, "displacement_figure", broken)
    for jobs in (1, 2):  # in this process, and in a forked child that is then redone here
        result = invoke("run", write(tmp_path, GOOD), "--out", tmp_path / "out", "--jobs", jobs)
        assert result.exit_code == 1
        assert "internal error (ValueError: figure code broke)" in result.output
        assert "Traceback" not in result.output
        assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("command", ["run", "sweep", "validate"])
def test_two_scenarios_of_one_name_are_bad_input(tmp_path, command):
    """Regression: ``run a.yaml b.yaml`` with one ``name:`` wrote both into one folder, the
    second silently replacing the first (batch refused the pair)."""
    text = GOOD + "sweep: {ratio: {start: 0.5, stop: 2.0, points: 20}}\n"
    a = write(tmp_path, text, "a.yaml")
    b = write(tmp_path, text.replace("stiffness: 4.0", "stiffness: 9.0"), "b.yaml")
    result = (
        invoke(command, a, b, "--out", tmp_path / "out")
        if command != "validate"
        else invoke(command, a, b)
    )
    assert result.exit_code == 2
    assert "'good' is already the name of" in result.output
    assert not (tmp_path / "out").exists()
    again = invoke(
        command,
        a,
        tmp_path / "." / "a.yaml",
        *(["--out", tmp_path / "out"] if command != "validate" else []),
    )
    assert again.exit_code == 0, again.output  # one file given twice is one scenario


def test_sweep_points_option_has_the_files_limit(tmp_path):
    """Regression: --points skipped the 100,000-frequency limit a file is held to."""
    result = invoke(
        "sweep", ROOT / "configs" / "two-dof.yaml", "--out", tmp_path, "--points", 1_000_000
    )
    assert result.exit_code == 2
    assert "--points: 1,000,000 is over the limit of 100,000" in result.output
    assert not any(tmp_path.iterdir())


@pytest.mark.parametrize(
    ("command", "config", "family"),
    [
        ("sweep", "amplification-family.yaml", {"study_sweep.csv", "study_amplitude.png"}),
        ("run", "forcing-ratio-family.yaml", {"study_timeseries.csv"}),
    ],
)
def test_a_study_runs_under_run_and_sweep_as_under_batch(tmp_path, command, config, family):
    """Regression: ``run`` and ``sweep`` wrote the base scenario of a ``study:`` only (with
    a note that batch runs it); they write the family too, byte for byte as batch does."""
    path = ROOT / "configs" / config
    result = invoke(command, path, "--out", tmp_path / "one")
    assert result.exit_code == 0, result.output
    assert "note:" not in result.output
    assert invoke("batch", path, "--out", tmp_path / "all", "-j", 1).exit_code == 0
    name = path.stem
    written = {p.name for p in (tmp_path / "one" / name).iterdir()}
    assert family <= written
    for file in (f for f in written if f.startswith("study_")):
        one = (tmp_path / "one" / name / file).read_bytes()
        assert one == (tmp_path / "all" / name / file).read_bytes(), file
    summary = json.loads((tmp_path / "one" / name / "summary.json").read_text())
    batch_summary = json.loads((tmp_path / "all" / name / "summary.json").read_text())
    assert summary["study"] == batch_summary["study"]


@pytest.mark.parametrize("command", ["run", "sweep", "validate", "compare"])
def test_a_folder_of_scenarios_points_to_batch(tmp_path, command):
    """Regression: ``run configs/`` said only "is not a file"; folders are batch's input."""
    folder = tmp_path / "configs"
    folder.mkdir()
    write(folder, GOOD)
    out = ["--out", tmp_path / "out"] if command != "validate" else []
    result = invoke(command, folder, *out)
    assert result.exit_code == 2
    assert result.output == (
        f"error: {folder}: is a folder; give its scenario files ({folder}/*.yaml), "
        f"or run them all with `springmass batch {folder}`\n"
    )
    assert not (tmp_path / "out").exists()


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux's /proc")
def test_an_out_that_cannot_be_created_says_why(tmp_path):
    """Regression: ``-o /proc/x`` said "No such file or directory" of a folder to be made."""
    result = invoke("run", write(tmp_path, GOOD), "-o", "/proc/x")
    assert result.exit_code == 1
    assert result.output == (
        "error: cannot create output folder /proc/x (No such file or directory: /proc does "
        "not take new folders); choose another folder with --out\n"
    )


@pytest.mark.parametrize("integrator", ["rk4", "rk45"])
def test_validate_warns_as_run_does(tmp_path, integrator):
    """Regression: a coarse step (and a duration of no whole number of steps) was a warning
    of `run` only; `validate` said "ok" and nothing more."""
    path = write(
        tmp_path,
        "system: {mass: 1.0, stiffness: 4.0}\n"
        f"simulation: {{duration: 1.05, step: 0.5, integrator: {integrator}}}\n",
    )

    def warnings(result):
        return [line for line in result.output.splitlines() if line.startswith("warning: ")]

    checked = invoke("validate", path)
    ran = invoke("run", path, "--out", tmp_path / "out")
    assert checked.exit_code == 0 and ran.exit_code == 0, checked.output + ran.output
    # omega_n = 2 rad/s: 2 pi / (2 * 0.5) = 6.3 steps per period; step <= 2 pi / 40 = 0.157 s
    assert (
        warnings(checked)
        == warnings(ran)[:2]
        == [
            "warning: case: duration 1.05 s is not a whole number of steps of 0.5 s: the run ends "
            "at t = 1 s",
            "warning: case: step 0.5 s gives only 6.3 steps per period of the highest natural "
            "frequency (2 rad/s); use step <= 0.157 s "
            + (
                "for accurate results"
                if integrator == "rk4"
                else "for the output (CSV, plots) to resolve the motion"
            ),
        ]
    )


def test_a_library_warning_is_one_warning_line(tmp_path):
    """Regression: a title with a character the font lacks printed matplotlib's
    'UserWarning: Glyph ... missing from font(s)' and the source line that raised it."""
    path = write(
        tmp_path,
        'title: "tab\\tand \\x01 control"\nsystem: {mass: 1, stiffness: 1}\n'
        "initial: {displacement: 1}\nsimulation: {duration: 1, step: 0.1}\n",
    )
    result = invoke("run", path, "--out", tmp_path / "out", "--jobs", "1")
    assert result.exit_code == 0, result.output
    stray = [
        line for line in result.stderr.splitlines() if not line.startswith(("warning: ", "error: "))
    ]
    assert stray == []
    assert any("missing from font" in line for line in result.stderr.splitlines())


FORCED_FAST = """\
system: {mass: 1, stiffness: 1}
forcing: {amplitude: 1, frequency: 50}
simulation: {duration: 10, step: 0.1}
"""


def test_a_stable_step_too_coarse_for_the_forcing_is_warned_truly(tmp_path):
    """Issue 9, item 16. Before: `validate` said only ok (the coarse-step rule counted the
    1 rad/s mode, not the 50 rad/s forcing) and `run` said "rk4 is stable here only for step
    < 0.1 s (step is 0.1 s)", false: |R(0.1 i)| < 1 for RK4's R(z) = sum z^j / j!, j <= 4."""
    assert abs(sum((0.1j) ** j / math.factorial(j) for j in range(5))) < 1.0
    path = write(tmp_path, FORCED_FAST)
    coarse = (
        "warning: case: step 0.1 s gives only 1.3 steps per period of the forcing frequency "
        "(50 rad/s); use step <= 0.00628 s for accurate results"
    )
    checked = invoke("validate", path)
    assert checked.exit_code == 0, checked.output
    assert sorted(checked.output.splitlines()) == [f"ok {path} (case)", coarse]
    ran = invoke("run", path, "--out", tmp_path / "out")
    assert ran.exit_code == 0, ran.output
    warnings = [line for line in ran.output.splitlines() if line.startswith("warning: ")]
    assert warnings[0] == coarse
    assert re.fullmatch(
        r"warning: case: rk4's error \(\S+ m\) exceeds the motion itself \(largest \|x_exact\| "
        r"\S+ m\): the numerical result is meaningless; rk4 is stable at this step, but step "
        r"0\.1 s is too coarse for the forcing frequency \(50 rad/s, 1\.3 steps per period\); "
        r"use step <= 0\.00628 s",
        warnings[1],
    )
    assert len(warnings) == 2
    assert "stable here only" not in ran.output


@pytest.mark.parametrize(
    ("points", "sweep"),
    [
        (None, "frequency: {start: 1, stop: 1.0000000000000002, points: 3}"),
        (None, "ratio: {start: 0.5, stop: 0.5000000000000001, points: 3}"),
        (50, "frequency: {start: 1, stop: 1.000000000000001, points: 5}"),
    ],
)
def test_a_sweep_grid_no_double_separates_is_one_line_of_bad_input(tmp_path, points, sweep):
    """Issue 9, item 3 (the reviewer's F4): was "internal error (ValueError: `omega` must be
    strictly increasing)", exit 1, after `validate` said ok."""
    path = write(
        tmp_path,
        "system: {mass: [[1,0],[0,1]], stiffness: [[2,-1],[-1,2]], "
        "damping: [[0.01,0],[0,0.01]]}\nforcing: {amplitude: [1, 0]}\n"
        f"sweep:\n  {sweep}\n",
    )
    override = ["--points", points] if points else []
    result = invoke("sweep", path, "--out", tmp_path / "out", *override)
    assert result.exit_code == 2, result.output
    (line,) = result.output.splitlines()
    assert line.startswith(f"error: {path}") and "are too close for" in line
    assert "internal error" not in line
    assert not (tmp_path / "out").exists()
    if points:
        assert "overridden to 50 points" in line and "use at most 6 points" in line
    else:
        assert invoke("validate", path).exit_code == 2


def test_validate_gives_the_study_members_warnings_as_batch_does(tmp_path):
    """Regression: a study member's coarse step was warned by `batch` only."""
    path = write(
        tmp_path,
        "system: {natural_frequency: 1.0}\ninitial: {displacement: 1}\n"
        "simulation: {duration: 10, step: 0.1}\n"
        "study: {vary: {system.natural_frequency: [1.0, 10.0]}}\n",
    )
    expected = (
        "warning: case: study member natural_frequency = 10: step 0.1 s gives only 6.3 steps "
        "per period of the highest natural frequency (10 rad/s); use step <= 0.0314 s for "
        "accurate results"
    )
    checked = invoke("validate", path)
    assert checked.exit_code == 0
    assert checked.stderr.splitlines() == [expected]
    batched = invoke("batch", path, "--out", tmp_path / "out", "--jobs", "1")
    assert expected in batched.stderr.splitlines()


@pytest.mark.parametrize(
    ("command", "section", "other"), [("run", "simulation", "sweep"), ("sweep", "sweep", "run")]
)
def test_a_scenario_without_the_commands_section_points_to_the_other(
    tmp_path, command, section, other
):
    other_section = {
        "simulation": "forcing: {amplitude: 1}\nsweep: {ratio: {start: 0.5, stop: 2, points: 9}}\n",
        "sweep": "simulation: {duration: 1, step: 0.1}\n",
    }[section]
    path = write(tmp_path, "system: {mass: 1, stiffness: 1}\n" + other_section)
    result = invoke(command, path, "--out", tmp_path / "out")
    assert result.exit_code == 2
    assert result.output == (
        f"error: {path}: has no `{section}:` section; add one, or use `springmass {other}`\n"
    )
    assert not (tmp_path / "out").exists()
