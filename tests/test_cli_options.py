"""What every command shares: --version, -h, completion, metavars, --set, --json,
--quiet and --verbose."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from cli_runner import invoke

import springmass

ROOT = Path(__file__).parent.parent
COMMANDS = ["run", "sweep", "spectrum", "batch", "compare", "validate", "integrators", "schema"]

GOOD = """\
name: good
system: {mass: 1.0, damping: 0.1, stiffness: 4.0}
forcing: {amplitude: 1.0, frequency_ratio: 0.5}
simulation: {duration: 2.0, step: 0.01, integrator: rk4}
sweep: {ratio: {start: 0.5, stop: 2.0, points: 20}}
"""


def write(folder: Path, text: str = GOOD, name: str = "case.yaml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


# --------------------------------------------------------------------------- conventions


def test_version():
    result = invoke("--version")
    assert result.exit_code == 0
    assert result.stdout == f"springmass {springmass.__version__}\n"


@pytest.mark.parametrize("command", [[], *([c] for c in COMMANDS)])
def test_dash_h_is_help_everywhere(command):
    short, long = invoke(*command, "-h"), invoke(*command, "--help")
    assert short.exit_code == long.exit_code == 0
    assert short.stdout == long.stdout
    assert "-h, --help" in long.stdout


@pytest.mark.parametrize("command", COMMANDS)
def test_metavars_read_well(command):
    text = invoke(command, "--help").stdout
    for typer_style in ("<list", "<path>", "<int", "<str>", "{"):
        assert typer_style not in text.split("Options:")[0]  # the usage and the arguments
    for option in ("--out DIR", "--jobs N", "--set KEY=VALUE"):
        if option.split()[0] in text:
            assert option in text


def test_usage_lines():
    assert "Usage: springmass run [OPTIONS] CONFIG...\n" in invoke("run", "-h").stdout
    assert "Usage: springmass batch [OPTIONS] [PATH]...\n" in invoke("batch", "-h").stdout
    assert "Usage: springmass compare [OPTIONS] CONFIG\n" in invoke("compare", "-h").stdout


def test_shell_completion_is_typers_own():
    result = invoke("--show-completion", "bash")
    assert result.exit_code == 0
    assert "_SPRINGMASS_COMPLETE=complete_bash" in result.stdout
    assert "--install-completion" in invoke("--help").stdout
    env = {**os.environ, "_SPRINGMASS_COMPLETE": "complete_bash"}
    for words, cword, expected in (
        ("springmass ru", "1", "run"),
        ("springmass run --s", "2", "--set"),
    ):
        out = subprocess.run(
            [Path(sys.executable).parent / "springmass"],  # the console script's name
            env={**env, "COMP_WORDS": words, "COMP_CWORD": cword},
            capture_output=True,
            text=True,
            check=True,
        )
        assert out.stdout.split() == [expected]


def test_help_of_a_command_imports_no_numpy():
    """(typer itself imports pydantic, when it is installed, to read the signature.)"""
    code = (
        "import sys\nfrom typer.testing import CliRunner\nfrom springmass.cli import app\n"
        "for command in ('run', 'batch', 'schema'):\n"
        "    assert CliRunner().invoke(app, [command, '--help']).exit_code == 0\n"
        "print(','.join(m for m in ('numpy', 'scipy', 'matplotlib', 'yaml') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


# --------------------------------------------------------------------------- --set


def test_set_overrides_fields_before_validation(tmp_path):
    path = write(tmp_path, GOOD.split("sweep:")[0])
    result = invoke(
        "run",
        path,
        "--out",
        tmp_path / "out",
        "--set",
        "system.damping=0",
        "--set",
        "forcing=[{type: step, amplitude: 2}]",
        "--set",
        "simulation.integrator=exact",
    )
    assert result.exit_code == 0, result.output
    summary = json.loads((tmp_path / "out" / "good" / "summary.json").read_text())
    assert summary["damping_ratios"] == [0.0]
    assert summary["forcing"] == [{"type": "step", "amplitude": [2.0], "start": 0.0}]
    assert summary["integrator"] == "exact"
    assert summary["overrides"] == [
        "system.damping=0",
        "forcing=[{type: step, amplitude: 2}]",
        "simulation.integrator=exact",
    ]
    assert invoke("run", path, "--out", tmp_path / "plain").exit_code == 0
    summary = json.loads((tmp_path / "plain" / "good" / "summary.json").read_text())
    assert "overrides" not in summary  # a run without --set writes what it always did


@pytest.mark.parametrize(
    ("option", "message"),
    [
        ("system.damping=-1", "{path}: --set system.damping=-1: [system -> damping] must be >= 0"),
        (
            "forcing.frequency_ratio=fast",
            "{path}: --set forcing.frequency_ratio=fast: [forcing -> frequency_ratio] must be a "
            "number, not the string 'fast'",
        ),
        (
            "forcing.0.amplitude=1",
            "{path}: --set forcing.0.amplitude=1: forcing.0: there is no list entry 0 to set",
        ),
        (
            "system.mass.x=1",
            "{path}: --set system.mass.x=1: system.mass.x: the scenario has no mapping here "
            "to set a key in",
        ),
        (
            "system.springs=4",
            "{path}: --set system.springs=4: [system -> springs] unknown key 'springs'",
        ),
        ("system.damping", "--set system.damping: must be KEY=VALUE"),
        ("system.damping=", "--set system.damping=: needs a value after '='"),
        ("system..damping=1", "--set system..damping=1: 'system..damping' is not a field path"),
        ("title=[1,", "--set title=[1,: the value is not valid YAML"),
    ],
)
@pytest.mark.parametrize("command", ["run", "sweep", "spectrum", "compare", "validate"])
def test_set_errors_name_the_option(tmp_path, command, option, message):
    path = write(tmp_path)
    out = ["--out", tmp_path / "out"] if command != "validate" else []
    result = invoke(command, path, "--set", option, *out)
    assert result.exit_code == 2
    assert result.stderr.startswith("error: " + message.format(path=path)), result.stderr
    assert len(result.stderr.splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_set_of_a_field_the_study_varies_is_refused(tmp_path):
    path = ROOT / "configs" / "amplification-family.yaml"
    result = invoke("sweep", path, "--set", "system.damping_ratio=0.3", "--out", tmp_path)
    assert result.exit_code == 2
    assert result.stderr == (
        f"error: {path}: --set system.damping_ratio=0.3: the study varies "
        "system.damping_ratio, which would replace this value in every member; change "
        "study.vary instead, or drop the study with --set study=null\n"
    )
    dropped = invoke(
        "sweep", path, "--set", "study=null", "--set", "system.damping_ratio=0.3", "--out", tmp_path
    )
    assert dropped.exit_code == 0, dropped.output
    summary = json.loads((tmp_path / "amplification-family" / "summary.json").read_text())
    assert summary["damping_ratios"] == [0.3] and "study" not in summary


def test_set_applies_to_every_file_of_a_batch_and_a_misfit_is_that_files_failure(tmp_path):
    write(tmp_path, GOOD, "a.yaml")
    free = "name: other\nsystem: {mass: 1, stiffness: 4}\nsimulation: {duration: 1, step: 0.01}\n"
    write(tmp_path, free, "b.yaml")  # no forcing: the override makes one of a phase alone
    result = invoke(
        "batch", tmp_path / "a.yaml", tmp_path / "b.yaml", "-o", tmp_path / "out",
        "--set", "forcing.phase=30", "-j", 1,
    )  # fmt: skip
    assert result.exit_code == 1
    assert "1 of 2 scenarios failed" in result.stderr
    assert f"{tmp_path / 'b.yaml'}: --set forcing.phase=30: [forcing -> amplitude]" in result.stderr
    summary = json.loads((tmp_path / "out" / "good" / "summary.json").read_text())
    assert summary["forcing"]["phase_rad"] == pytest.approx(0.5235987755982988, rel=1e-15)


# --------------------------------------------------------------------------- --json, -q, -v


@pytest.mark.parametrize("command", ["run", "sweep"])
def test_json_is_the_summary_and_files_alone_on_stdout(tmp_path, command):
    path = write(tmp_path)
    result = invoke(command, path, "--out", tmp_path / "out", "--json")
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)  # nothing else on stdout
    assert document["command"] == command
    (entry,) = document["scenarios"]
    folder = tmp_path / "out" / "good"
    assert entry["summary"] == json.loads((folder / "summary.json").read_text())
    assert sorted(entry["files"]) == sorted(str(p) for p in folder.iterdir())
    assert entry["error"] is None
    assert f"wrote {folder / 'summary.json'}" in result.stderr  # the messages: on stderr


def test_json_of_batch_and_compare(tmp_path):
    path = write(tmp_path)
    result = invoke("batch", path, "--out", tmp_path / "out", "--json", "-j", 1)
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    assert document["failed"] == 0
    (entry,) = document["scenarios"]
    summary = json.loads((tmp_path / "out" / "good" / "summary.json").read_text())
    assert entry["summary"] == summary and "resonances" in summary and "max_error" in summary
    check = invoke("batch", path, "--out", tmp_path / "out", "--json", "--check", "-j", 1)
    assert check.exit_code == 0, check.output
    assert json.loads(check.stdout)["differences"] == []
    assert json.loads(check.stdout)["scenarios"][0]["summary"] == summary
    compared = invoke(
        "compare", path, "--integrators", "rk4", "--steps", "0.02,0.01", "-o", tmp_path / "c",
        "--json",
    )  # fmt: skip
    assert compared.exit_code == 0, compared.output
    (entry,) = json.loads(compared.stdout)["scenarios"]
    folder = tmp_path / "c" / "good" / "compare"
    assert entry["summary"] == json.loads((folder / "summary.json").read_text())
    assert "rk4" in compared.stderr  # the table, on stderr


def test_quiet_and_verbose(tmp_path):
    path = write(tmp_path)
    quiet = invoke("run", path, "--out", tmp_path / "out", "-q")
    assert quiet.exit_code == 0 and quiet.output == ""
    coarse = invoke("run", path, "-o", tmp_path / "out", "-q", "--set", "simulation.step=0.5")
    assert coarse.stdout == "" and "warning: good:" in coarse.stderr  # warnings stay
    verbose = invoke("run", path, "--out", tmp_path / "out", "-v")
    assert "wrote" in verbose.stdout
    assert verbose.stderr.startswith("good: 8 files in ")
    both = invoke("run", path, "-q", "-v")
    assert both.exit_code == 2
    assert both.stderr == "error: --quiet and --verbose exclude each other; give one\n"
    assert invoke("batch", path, "-o", tmp_path / "b", "-q", "-j", 1).output == ""


def test_json_stays_alone_on_stdout_beside_the_progress_bar(tmp_path, monkeypatch):
    """On a terminal batch draws a progress bar: on stderr, so that stdout is the JSON."""
    from springmass.app import batch

    monkeypatch.setattr(batch, "is_terminal", lambda: True)
    result = invoke("batch", write(tmp_path), "-o", tmp_path / "out", "--json", "-j", 1)
    assert result.exit_code == 0, result.output
    assert result.stdout.startswith("{")  # not even a blank line of the bar before it
    assert json.loads(result.stdout)["scenarios"][0]["name"] == "good"
