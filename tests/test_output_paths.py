"""Result folders: never through a link under OUT, never outside OUT."""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest
from typer.testing import CliRunner

from springmass.app.compare import run_compare
from springmass.app.run import run
from springmass.cli import app
from springmass.errors import ConfigError, OutputError
from springmass.output.paths import check_output_folder, result_folder
from springmass.scenario import scenario_from_data

SCENARIO = {
    "system": {"mass": 1.0, "stiffness": 1.0, "damping": 0.1},
    "simulation": {"duration": 1.0, "step": 0.1},
}


def victim(tmp_path):
    """Somebody else's folder, holding files with the names springmass writes."""
    other = tmp_path / "theirs"
    other.mkdir()
    for name in ("sweep.csv", "mode_shapes.png", "study_timeseries.csv", "summary.json"):
        (other / name).write_text("precious")
    return other


def untouched(other) -> bool:
    return sorted(p.name for p in other.iterdir()) == sorted(
        ["sweep.csv", "mode_shapes.png", "study_timeseries.csv", "summary.json"]
    ) and all(p.read_text() == "precious" for p in other.iterdir())


def test_run_refuses_a_scenario_folder_that_is_a_link(tmp_path):
    other = victim(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "case").symlink_to(other, target_is_directory=True)
    scenario = scenario_from_data(SCENARIO, default_name="case")
    with pytest.raises(OutputError, match=r"case is a symbolic link"):
        run(scenario, out)
    assert untouched(other)


def test_cli_names_the_link_in_one_line_and_exits_1(tmp_path):
    other = victim(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "case").symlink_to(other, target_is_directory=True)
    path = tmp_path / "case.yaml"
    path.write_text("system: {mass: 1, stiffness: 1}\nsimulation: {duration: 1, step: 0.1}\n")
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 1
    assert "symbolic link" in result.output and str(out / "case") in result.output
    assert "Traceback" not in result.output
    assert untouched(other)


def test_compare_refuses_a_compare_folder_that_is_a_link(tmp_path):
    other = victim(tmp_path)
    out = tmp_path / "out"
    (out / "case").mkdir(parents=True)
    (out / "case" / "compare").symlink_to(other, target_is_directory=True)
    scenario = scenario_from_data(SCENARIO, default_name="case")
    with pytest.raises(OutputError, match=r"compare is a symbolic link"):
        run_compare(scenario, out, integrators=["euler"], steps=[0.1], repeats=1)
    assert untouched(other)


def test_a_name_that_skipped_validation_cannot_leave_out(tmp_path):
    scenario = scenario_from_data(SCENARIO, default_name="case")
    sneaky = scenario.model_copy(update={"name": "../../escaped"})
    out = tmp_path / "a" / "b" / "out"
    with pytest.raises(OutputError, match="cannot name an output folder"):
        run(sneaky, out)
    assert not (tmp_path / "a" / "escaped").exists()
    assert not (tmp_path / "escaped").exists()


@pytest.mark.parametrize("name", ["..", ".", "", "a/b", "/abs", "index.json", None, 3])
def test_result_folder_takes_one_safe_component_only(tmp_path, name):
    with pytest.raises(OutputError):
        result_folder(tmp_path, name)


def test_a_file_where_the_folder_belongs_is_a_clean_error(tmp_path):
    (tmp_path / "case").write_text("mine")
    with pytest.raises(OutputError, match="not a folder"):
        result_folder(tmp_path, "case")
    assert (tmp_path / "case").read_text() == "mine"


def test_index_json_is_no_scenario_name():
    with pytest.raises(ConfigError, match=r"index\.json"):
        scenario_from_data({**SCENARIO, "name": "index.json"})


def test_cleanup_removes_a_stale_link_but_not_its_target(tmp_path):
    out = tmp_path / "out"
    target = tmp_path / "precious.csv"
    target.write_text("precious")
    (out / "case").mkdir(parents=True)
    (out / "case" / "sweep.csv").symlink_to(target)
    summary = {"scenario_sha256": "x", "sweep": {}}  # a sweep once ran here
    (out / "case" / "summary.json").write_text(__import__("json").dumps(summary))
    run(scenario_from_data(SCENARIO, default_name="case"), out)
    assert target.read_text() == "precious"


def test_compare_refuses_an_unwritable_out_before_computing(tmp_path, monkeypatch):
    import springmass.app.compare as compare_runner
    import springmass.output.paths as paths

    out = tmp_path / "out"
    out.mkdir()

    def refused(*args, **kwargs):  # root writes anywhere: refuse as for another user
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(paths.tempfile, "mkdtemp", refused)
    monkeypatch.setattr(compare_runner, "compare_files", lambda *a, **k: pytest.fail("ran"))
    with pytest.raises(OutputError, match=r"cannot create output folder .*Permission denied"):
        run_compare(scenario_from_data(SCENARIO, default_name="case"), out)


def test_result_folder_check_creates_nothing(tmp_path):
    folder = result_folder(tmp_path / "out", "case", "compare", create=False)
    assert folder == tmp_path / "out" / "case" / "compare"
    assert not (tmp_path / "out").exists()


def test_a_folder_that_cannot_be_made_leaves_none_of_the_new_ones(tmp_path, monkeypatch):
    """A full disk at ``mkdir OUT/case/compare`` used to leave ``OUT/case`` behind, empty."""
    real = Path.mkdir

    def mkdir(self, *args, **kwargs):
        if self.name == "compare":
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "mkdir", mkdir)
    with pytest.raises(OutputError, match=r"compare \(No space left on device\); choose another"):
        result_folder(tmp_path / "out", "case", "compare")
    assert list((tmp_path / "out").iterdir()) == []


def test_an_out_below_a_file_names_the_file(tmp_path):
    (tmp_path / "notes").write_text("mine")
    with pytest.raises(OutputError, match=r"notes is a file, not a folder\); choose another"):
        result_folder(tmp_path / "notes" / "out", "case")
    assert (tmp_path / "notes").read_text() == "mine"


def test_a_name_is_at_most_100_characters():
    """Regression: a 256-character name validated, then failed to write with 'internal
    error (OSError: File name too long)'."""
    assert scenario_from_data({**SCENARIO, "name": "b" * 100}).name == "b" * 100
    with pytest.raises(ConfigError, match=r"\[name\] must be at most 100 characters"):
        scenario_from_data({**SCENARIO, "name": "b" * 256})


def test_a_long_name_that_skipped_validation_is_an_output_error(tmp_path):
    sneaky = scenario_from_data(SCENARIO, default_name="case").model_copy(
        update={"name": "a" * 300}
    )
    with pytest.raises(OutputError, match="at most 100"):
        run(sneaky, tmp_path)


def test_a_file_whose_stem_is_too_long_needs_a_name(tmp_path):
    from springmass.scenario import load_scenario

    path = tmp_path / ("s" * 150 + ".yaml")
    path.write_text("system: {mass: 1, stiffness: 1}\n")
    with pytest.raises(ConfigError, match="cannot be the scenario's name"):
        load_scenario(path)


@pytest.mark.parametrize("command", ["compare", "batch"])
def test_an_out_below_a_file_is_refused_before_any_work(tmp_path, monkeypatch, command):
    """Regression: `compare -o /etc/passwd/x` computed for seconds, and `batch -o /proc/x`
    ran every scenario, before finding that the folder cannot be made."""
    import springmass.app.compare as compare_runner
    import springmass.app.inputs as inputs

    monkeypatch.setattr(compare_runner, "compare_files", lambda *a, **k: pytest.fail("ran"))
    if command == "batch":  # batch checks --out before it reads a scenario
        monkeypatch.setattr(inputs, "load_file", lambda *a, **k: pytest.fail("ran"))
    blocker = tmp_path / "passwd"
    blocker.write_text("root:x:0:0\n")
    path = tmp_path / "case.yaml"
    path.write_text(
        "system: {mass: 1, stiffness: 1}\ninitial: {displacement: 1}\n"
        "simulation: {duration: 1, step: 0.1}\n"
    )
    result = CliRunner().invoke(app, [command, str(path), "--out", str(blocker / "x")])
    assert result.exit_code == 1
    assert result.output == (
        f"error: cannot create output folder {blocker / 'x'} ({blocker} is a file, not a "
        "folder); choose another folder with --out\n"
    )


def test_a_folder_that_refuses_new_folders_is_found_by_trying(tmp_path, monkeypatch):
    """os.access says yes to root on /proc; only making a folder tells the truth."""
    import springmass.output.paths as paths

    def refused(*args, **kwargs):
        raise FileNotFoundError(2, "No such file or directory")

    monkeypatch.setattr(paths.tempfile, "mkdtemp", refused)
    with pytest.raises(OutputError, match="does not take new folders"):
        check_output_folder(tmp_path / "x")
    assert not (tmp_path / "x").exists()
