"""Table files beside a scenario (springmass.scenario.tables): read exactly, refused clearly."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.errors import ConfigError
from springmass.scenario.tables import read_table

WHERE = ("forcing", 0, "file")


def scenario_beside(tmp_path, name: str, text: str) -> str:
    (tmp_path / name).write_text(text)
    return str(tmp_path / "case.yaml")  # the scenario file the table sits beside


def test_a_table_with_a_header_reads_back_exactly(tmp_path):
    source = scenario_beside(tmp_path, "f.csv", "t,f1,f2\n0,0.1,-1\n0.5,1e-3,2\n1.25,0,3\n")
    time, values = read_table("f.csv", source, WHERE)
    assert time.tolist() == [0.0, 0.5, 1.25]
    assert values.tolist() == [[0.1, -1.0], [1e-3, 2.0], [0.0, 3.0]]


def test_the_path_is_relative_to_the_scenario_file(tmp_path):
    (tmp_path / "loads").mkdir()
    source = scenario_beside(tmp_path, "loads/hammer.csv", "0,0\n1,2\n")
    _, values = read_table("loads/hammer.csv", source, WHERE)
    assert values[:, 0].tolist() == [0.0, 2.0]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("t,f\n0,1\n0,2\n", r"f.csv: row 2: time 0 s is not after the previous 0 s"),
        ("0,1\n1,nan\n", r"f.csv: row 2, column 2: nan is not a finite number"),
        ("0,1\n1,x\n", r"f.csv: row 2, column 2: 'x' is not a number"),
        ("0,1\n1,2,3\n", r"f.csv: row 2 has 3 columns, the first has 2"),
        ("t,f\n0,1\n", r"f.csv: needs at least 2 rows"),
        ("0\n1\n", r"f.csv: needs a time column and at least one value column"),
    ],
)
def test_a_bad_table_is_one_problem_naming_file_and_row(tmp_path, text, message):
    source = scenario_beside(tmp_path, "f.csv", text)
    with pytest.raises(ConfigError, match=message) as info:
        read_table("f.csv", source, WHERE)
    assert [p.path for p in info.value.problems] == [WHERE]


def test_a_missing_table_says_where_paths_start(tmp_path):
    with pytest.raises(ConfigError, match=r"nope.csv: cannot be read .*scenario file's folder"):
        read_table("nope.csv", str(tmp_path / "case.yaml"), WHERE)


def test_a_folder_is_no_table(tmp_path):
    (tmp_path / "d.csv").mkdir()
    with pytest.raises(ConfigError, match=r"d.csv: is not a regular file"):
        read_table("d.csv", str(tmp_path / "case.yaml"), WHERE)


def test_values_are_float64(tmp_path):
    source = scenario_beside(tmp_path, "f.csv", "0,1\n1,2\n")
    assert read_table("f.csv", source, WHERE)[1].dtype == np.float64
