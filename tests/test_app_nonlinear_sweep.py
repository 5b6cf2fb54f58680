"""``sweep:`` beside ``nonlinear:``: harmonic balance (or stepped sine) wired from the YAML
to ``sweep.csv``, ``summary.json`` and ``sweep_amplitude.png``; its refusals."""

from __future__ import annotations

import csv
import io
import json

import numpy as np
import pytest

from springmass.app.run import run_analyses, run_sweep
from springmass.app.sweep import sweep
from springmass.errors import ConfigError
from springmass.scenario import scenario_from_data

# m x'' + c x' + k x + k3 x^3 = F cos(omega t), a hardening Duffing (zeta = 0.05)
M, K, C, K3, F = 1.0, 1.0, 0.1, 1.0, 0.1
DUFFING = [{"type": "cubic_spring", "dof": 1, "coefficient": K3}]


def build(sweep_section=None, nonlinear=DUFFING, **sections):
    data = {
        "name": "hb",
        "system": {"mass": M, "stiffness": K, "damping": C},
        "forcing": {"amplitude": [F]},
        "sweep": sweep_section or {"ratio": {"start": 0.5, "stop": 2.0, "points": 200}},
        **sections,
    }
    if nonlinear is not None:
        data["nonlinear"] = nonlinear
    return scenario_from_data(data, "test.yaml")


def refusal(**kwargs) -> str:
    with pytest.raises(ConfigError) as info:
        build(**kwargs)
    (line,) = str(info.value).splitlines()[1:] or str(info.value).splitlines()
    return line


def test_one_harmonic_points_satisfy_the_closed_form_relation():
    """At H = 1 every point solves ((k - m w^2) A + 3/4 k3 A^3)^2 + (c w A)^2 = F^2."""
    nsw = sweep(build({"ratio": {"start": 0.5, "stop": 2.0, "points": 200}, "harmonics": 1}))
    w, A = nsw.curve.omega, nsw.curve.amplitude[:, 1, 0]
    lhs = ((K - M * w**2) * A + 0.75 * K3 * A**3) ** 2 + (C * w * A) ** 2
    np.testing.assert_allclose(lhs, F**2, rtol=1e-9, atol=0)
    assert nsw.curve.complete and nsw.harmonics == 1


def test_files_columns_rows_and_summary(tmp_path):
    paths = run_sweep(build(), tmp_path)
    folder = tmp_path / "hb"
    assert {p.name for p in paths} >= {"sweep.csv", "sweep_amplitude.png", "summary.json"}
    rows = list(csv.reader(io.StringIO((folder / "sweep.csv").read_text())))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    assert header[:5] == ["omega", "ratio", "amplitude_1", "peak_1", "stable"]
    assert header[5:] == [f"harmonic_{k}_1" for k in range(8)]
    omega = body[:, 0]
    assert np.any(np.diff(omega) < 0)  # the S-curve doubles back: rows in path order
    np.testing.assert_array_equal(body[:, 2], body[:, 6])  # fundamental = harmonic 1
    assert set(body[:, 4]) == {0.0, 1.0}
    doc = json.loads((folder / "summary.json").read_text())["nonlinear_sweep"]
    assert doc["method"] == "harmonic-balance" and doc["harmonics"] == 7
    assert doc["points"] == body.shape[0] and doc["complete"] is True
    up, down = doc["jump_up"], doc["jump_down"]
    assert len(up) == 1 and len(down) == 1 and down[0]["omega"] < up[0]["omega"]
    assert [p["sweep_direction"] for p in doc["turning_points"]] == ["up", "down"]
    assert doc["backbone"]["dof"] == 1


def test_outputs_are_deterministic(tmp_path):
    for out in ("a", "b"):
        run_sweep(build(), tmp_path / out)
    for name in ("sweep.csv", "sweep_amplitude.png", "summary.json"):
        assert (tmp_path / "a/hb" / name).read_bytes() == (tmp_path / "b/hb" / name).read_bytes()


def test_stepped_sine_runs_up_then_down_and_jumps_near_the_fold(tmp_path):
    """Heavier damping (zeta = 0.1) keeps the experiment short; the sweep up's jump lies
    within one grid step of harmonic balance's turning point."""
    nl = [{"type": "cubic_spring", "dof": 1, "coefficient": 4.0}]
    grid = {"ratio": {"start": 1.0, "stop": 2.0, "points": 6}}
    data = dict(
        name="ss",
        system={"mass": 1.0, "stiffness": 1.0, "damping": 0.2},
        forcing={"amplitude": [0.25]},
        nonlinear=nl,
    )
    fine = {"ratio": {**grid["ratio"], "points": 200}}  # points bound the continuation
    hb = sweep(scenario_from_data({**data, "sweep": fine}, "t.yaml"))
    scenario = scenario_from_data({**data, "sweep": {**grid, "method": "stepped-sine"}}, "t.yaml")
    run_sweep(scenario, tmp_path)
    rows = list(csv.reader(io.StringIO((tmp_path / "ss/sweep.csv").read_text())))
    assert rows[0] == [
        "direction",
        "omega",
        "ratio",
        "amplitude_1",
        "peak_1",
        "converged",
        "periods",
    ]
    body = np.array(rows[1:], dtype=float)
    assert list(body[:, 0]) == [1.0] * 6 + [-1.0] * 6
    doc = json.loads((tmp_path / "ss/summary.json").read_text())["nonlinear_sweep"]
    (fold,) = [p.omega for p in hb.curve.turning_points if p.sweep == 1]
    (jump,) = doc["jump_up"]  # the sweep up falls off the upper branch at the fold
    assert abs(jump["omega"] - fold) < 0.2
    assert doc["up"]["points"] == doc["down"]["points"] == 6


def test_stepped_sine_beside_harmonic_balance_agrees(tmp_path):
    """``sweep.stepped_sine``: the experiment up and down beside the curve, its jumps within
    1 % of the turning points and its amplitudes within 1e-3 away from them; its rows in
    ``stepped_sine.csv``; no warning."""
    grid = {"ratio": {"start": 0.5, "stop": 2.0, "points": 200}}
    scenario = build({**grid, "stepped_sine": {"points": 15}})
    paths, warnings = run_analyses(scenario, tmp_path, ("sweep",))
    assert warnings == []
    assert {p.name for p in paths} >= {"sweep.csv", "stepped_sine.csv", "sweep_amplitude.png"}
    doc = json.loads((tmp_path / "hb/summary.json").read_text())["nonlinear_sweep"]
    check = doc["stepped_sine_check"]
    assert check["agrees"] is True and check["problems"] == []
    for direction in ("up", "down"):
        (error,) = check["jumps"][direction]["relative_error"]
        (seen,) = check["jumps"][direction]["experiment"]
        (fold,) = check["jumps"][direction]["harmonic_balance"]
        assert error == pytest.approx(abs(seen - fold) / fold, rel=1e-12) and error <= 0.01
    (jump,) = doc["stepped_sine"]["jump_down"]  # the experiment's own record of its jump
    assert jump["omega"] == seen
    assert check["amplitude_error"] <= 1e-3 and check["steps_compared"] >= 20
    rows = list(csv.reader(io.StringIO((tmp_path / "hb/stepped_sine.csv").read_text())))
    assert rows[0][:2] == ["direction", "omega"] and len(rows) == 1 + 2 * 15
    assert doc["jump_up"][0]["omega"] == pytest.approx(check["jumps"]["up"]["harmonic_balance"][0])


def test_stepped_sine_that_disagrees_is_warned(tmp_path):
    """Five steps across the range bracket the jump down too coarsely (about 2 % off):
    the check fails, says why in summary.json, and the run warns."""
    scenario = build(
        {"ratio": {"start": 0.5, "stop": 2.0, "points": 200}, "stepped_sine": {"points": 5}}
    )
    _, warnings = run_analyses(scenario, tmp_path, ("sweep",))
    doc = json.loads((tmp_path / "hb/summary.json").read_text())["nonlinear_sweep"]
    check = doc["stepped_sine_check"]
    assert check["agrees"] is False
    (problem,) = check["problems"]
    assert problem.startswith("the sweep down jumps at") and "over 1%" in problem
    assert warnings == [f"stepped sine against harmonic balance: {problem}"]
    assert doc["warnings"] == warnings


@pytest.mark.parametrize(
    "kwargs, where, message",
    [
        (
            dict(sweep_section={"ratio": {"start": 0.5, "stop": 2.0}, "dofs": [1]}),
            "sweep -> dofs",
            "solves and writes every DOF",
        ),
        (
            dict(sweep_section={"ratio": {"start": 0.0, "stop": 2.0}}),
            "sweep -> ratio -> start",
            "must be > 0 for a nonlinear sweep",
        ),
        (
            dict(
                sweep_section={"ratio": {"start": 0.5, "stop": 2.0}, "harmonics": 1}, nonlinear=None
            ),
            "sweep",
            "harmonics is of a sweep with `nonlinear:` forces",
        ),
        (
            dict(sweep_section={"ratio": {"start": 0.5, "stop": 2.0}, "harmonics": 26}),
            "sweep -> harmonics",
            "must be <= 25, not 26",
        ),
        (
            dict(
                sweep_section={
                    "ratio": {"start": 0.5, "stop": 2.0, "points": 1000},
                    "method": "stepped-sine",
                }
            ),
            "sweep -> ratio -> points",
            "over the limit of 3,000,000",
        ),
        (
            dict(
                sweep_section={
                    "ratio": {"start": 0.5, "stop": 2.0},
                    "method": "stepped-sine",
                    "stepped_sine": {"points": 5},
                }
            ),
            "sweep -> stepped_sine",
            "with method: stepped-sine the experiment is the sweep itself",
        ),
        (
            dict(
                sweep_section={"ratio": {"start": 0.5, "stop": 2.0}, "stepped_sine": {"points": 5}},
                nonlinear=None,
            ),
            "sweep",
            "stepped_sine is of a sweep with `nonlinear:` forces",
        ),
        (
            dict(
                sweep_section={
                    "ratio": {"start": 0.5, "stop": 2.0},
                    "stepped_sine": {"points": 900},
                }
            ),
            "sweep -> stepped_sine -> points",
            "over the limit of 3,000,000",
        ),
        (
            dict(sweep_section={"ratio": {"start": 0.5, "stop": 2.0}, "method": "shooting"}),
            "sweep -> method",
            "harmonic-balance",
        ),
    ],
)
def test_refusals_name_the_field(kwargs, where, message):
    with pytest.raises(ConfigError) as info:
        build(**kwargs)
    text = str(info.value)
    (line,) = [x for x in text.splitlines() if message in x]
    assert where in line


def test_points_override_is_bounded_too():
    scenario = build({"ratio": {"start": 0.5, "stop": 2.0, "points": 10}, "method": "stepped-sine"})
    with pytest.raises(ConfigError, match="overridden to 5,000 points"):
        sweep(scenario, 5000)
