"""CSV and JSON bytes (springmass.output.tables): formats that read back exactly."""

from __future__ import annotations

import csv
import io
import json

import numpy as np

from springmass.output.tables import clean, csv_bytes, json_bytes, timeseries_csv, timeseries_header
from springmass.simulation import integrate
from springmass.system import LinearSystem


def test_csv_numbers_read_back_bit_for_bit():
    x = np.array([0.1, 1 / 3, -2.5e-300, np.pi * 1e17])
    data = csv_bytes(["x", "k"], [x, np.arange(4)])
    rows = list(csv.reader(io.StringIO(data.decode("ascii"))))
    assert rows[0] == ["x", "k"]
    assert [float(r[0]) for r in rows[1:]] == x.tolist()  # exact: shortest round-trip repr
    assert [r[1] for r in rows[1:]] == ["0", "1", "2", "3"]  # integers stay integers
    assert data.endswith(b"\n") and b"\r" not in data


def test_csv_writes_non_finite_values_as_words():
    data = csv_bytes(["x"], [np.array([np.inf, -np.inf, np.nan])]).decode()
    assert data == "x\ninf\n-inf\nnan\n"


def test_timeseries_csv_is_tidy_one_row_per_state_and_time():
    system = LinearSystem.single(1.0, 0.1, 4.0)
    ts = integrate(system, None, [[1.0], [0.5]], [[0.0], [0.0]], 1.0, 0.25, "rk4")
    rows = list(csv.reader(io.StringIO(timeseries_csv(ts).decode())))
    assert rows[0] == timeseries_header(1)
    assert rows[0] == ["t", "x1", "v1", "x1_exact", "v1_exact", "energy", "energy_exact", "initial"]
    assert len(rows) == 1 + 2 * 5  # 2 initial states x 5 times
    second = [r for r in rows[1:] if r[-1] == "2"]
    assert [float(r[0]) for r in second] == ts.t.tolist()
    assert [float(r[1]) for r in second] == ts.x[1, :, 0].tolist()


def test_json_is_strict_and_deterministic():
    document = {"b": np.float64(0.1), "a": [1.0, np.inf], "n": np.int64(3), "ok": np.bool_(True)}
    data = json_bytes(document)
    assert data == json_bytes(dict(document))
    parsed = json.loads(data)  # strict JSON: no bare Infinity or NaN
    assert parsed == {"b": 0.1, "a": [1.0, "inf"], "n": 3, "ok": True}
    assert list(parsed) == ["b", "a", "n", "ok"]  # the document's order, not sorted
    assert b'"a": [1.0, "inf"]' in data  # a list of numbers stays on one line


def test_clean_keeps_the_sign_of_an_infinity_and_nan_as_text():
    assert clean([float("-inf"), float("nan"), 2]) == ["-inf", "nan", 2]
