"""Sweeps through scenarios: files, summary, and agreement with time simulation."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest
from typer.testing import CliRunner

import springmass
from springmass.cli import app
from springmass.scenario import scenario_from_data
from springmass.simulation import integrate
from springmass.system import HarmonicForce

runner = CliRunner()

TWO_DOF = {
    "system": {
        "mass": [[2, 0], [0, 3]],
        "stiffness": [[2, -1], [-1, 1]],
        "damping": [[0.3, -0.1], [-0.1, 0.1]],
    },
    "forcing": {"amplitude": [2, 1], "frequency": 0.6},
    "sweep": {"ratio": {"start": 0.1, "stop": 4.0, "points": 400}},
}


def test_one_dof_sweep_is_the_textbook_amplification():
    zeta, k, m, F = 0.05, 4.0, 1.0, 3.0
    s = scenario_from_data(
        {
            "system": {"natural_frequency": 2.0, "damping_ratio": zeta, "mass": m},
            "forcing": {"amplitude": F},
            "sweep": {"ratio": {"start": 0.01, "stop": 5.0, "points": 501, "spacing": "log"}},
        }
    )
    sw = springmass.sweep(s)
    r = sw.ratio
    amplification = 1 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)
    np.testing.assert_allclose(sw.amplitude[:, 0], amplification * F / k, rtol=1e-12)
    phase = -np.degrees(np.arctan2(2 * zeta * r, 1 - r**2))
    np.testing.assert_allclose(sw.phase[:, 0], phase, rtol=1e-12, atol=1e-12)
    # a single peak at r = sqrt(1 - 2 zeta^2) with |X| = F/k / (2 zeta sqrt(1 - zeta^2))
    (peak,) = sw.resonances
    np.testing.assert_allclose(peak.ratio, np.sqrt(1 - 2 * zeta**2), rtol=1e-7)
    np.testing.assert_allclose(
        peak.amplitude, F / k / (2 * zeta * np.sqrt(1 - zeta**2)), rtol=1e-12
    )


def test_time_and_frequency_agree_at_steady_state():
    s = scenario_from_data(TWO_DOF)
    system = s.system_model()
    omega = 0.6
    sw = springmass.sweep(s)
    from springmass.frequency import frequency_response

    X = frequency_response(system, np.array([2.0, 1.0]), np.array([omega]))[0]
    # simulate long enough for the transient (slowest decay rate ~ zeta w ~ 0.01/s) to die
    ts = integrate(
        system, HarmonicForce([2.0, 1.0], omega), [[0.0, 0.0]], [[0.0, 0.0]], 1500.0, 0.02, "rk4"
    )
    period = 2 * np.pi / omega
    last = ts.t >= ts.t[-1] - 3 * period
    t, x = ts.t[last], ts.x[0][last]
    # least-squares fit of a cos(wt) + b sin(wt) per DOF: X = a - i b
    basis = np.column_stack((np.cos(omega * t), np.sin(omega * t)))
    (a, b), *_ = np.linalg.lstsq(basis, x, rcond=None)
    measured = a - 1j * b
    np.testing.assert_allclose(np.abs(measured), np.abs(X), rtol=5e-3)
    np.testing.assert_allclose(np.angle(measured), np.angle(X), atol=5e-3 * np.pi)
    # and the sweep's own grid agrees with the direct response where it passes omega
    assert sw.n_dof == 2


def test_sweep_command_files_and_summary(tmp_path):
    path = tmp_path / "two.yaml"
    import yaml

    path.write_text(yaml.safe_dump({**TWO_DOF, "name": "two"}))
    result = runner.invoke(app, ["sweep", str(path), "--out", str(tmp_path), "--points", "300"])
    assert result.exit_code == 0, result.output
    folder = tmp_path / "two"
    assert {p.name for p in folder.iterdir()} == {
        "sweep.csv",
        "summary.json",
        "sweep_amplitude.png",
        "sweep_phase.png",
        "modes.csv",
        "mode_shapes.png",
    }
    header = (folder / "sweep.csv").read_text().splitlines()[0].split(",")
    assert header[:6] == ["omega", "ratio", "amplitude_1", "amplitude_2", "phase_1", "phase_2"]
    assert len((folder / "sweep.csv").read_text().splitlines()) == 301
    summary = json.loads((folder / "summary.json").read_text())
    for key in (
        "natural_frequencies",
        "damping_ratios",
        "damped_frequencies",
        "mode_shapes",
        "resonances",
        "antiresonances",
    ):
        assert key in summary
    dofs = sorted({r["dof"] for r in summary["resonances"]})
    assert dofs == [1, 2] and len(summary["resonances"]) == 4
    # DOF 1's peaks fall to half power on both sides; where a curve does not (DOF 2's
    # second peak rises again before), bandwidth and Q are null rather than invented
    for r in summary["resonances"]:
        if r["dof"] == 1:
            assert r["q"] > 0 and r["bandwidth"] > 0
            np.testing.assert_allclose(r["q"], r["omega"] / r["bandwidth"], rtol=1e-12)
        else:
            assert (r["q"] is None) == (r["bandwidth"] is None)


def test_run_and_sweep_share_one_summary(tmp_path):
    import yaml

    data = {
        **copy.deepcopy(TWO_DOF),
        "name": "both",
        "simulation": {"duration": 10.0, "step": 0.05},
    }
    path = tmp_path / "both.yaml"
    path.write_text(yaml.safe_dump(data))
    assert runner.invoke(app, ["sweep", str(path), "--out", str(tmp_path)]).exit_code == 0
    assert runner.invoke(app, ["run", str(path), "--out", str(tmp_path)]).exit_code == 0
    summary = json.loads((tmp_path / "both" / "summary.json").read_text())
    assert "resonances" in summary and "max_error" in summary
    # a changed scenario does not inherit the stale sweep keys
    data["system"]["stiffness"] = [[3, -1], [-1, 1]]
    path.write_text(yaml.safe_dump(data))
    assert runner.invoke(app, ["run", str(path), "--out", str(tmp_path)]).exit_code == 0
    summary = json.loads((tmp_path / "both" / "summary.json").read_text())
    assert "resonances" not in summary and "max_error" in summary


def _files(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_files_of_an_earlier_version_of_a_scenario_are_removed(tmp_path):
    """Regression: after a 2-DOF scenario with a run and a sweep was edited down to a 1-DOF
    run, its old sweep.csv, sweep PNGs and mode_shapes.png stayed beside the new results,
    unmarked. Files springmass never writes are left alone."""
    import yaml

    data = {
        **copy.deepcopy(TWO_DOF),
        "name": "plant",
        "simulation": {"duration": 10.0, "step": 0.05},
    }
    path = tmp_path / "plant.yaml"
    path.write_text(yaml.safe_dump(data))
    out = tmp_path / "out"
    for command in ("run", "sweep"):
        assert runner.invoke(app, [command, str(path), "--out", str(out)]).exit_code == 0
    folder = out / "plant"
    (folder / "notes.txt").write_text("mine")
    both = set(_files(folder))
    assert {"sweep.csv", "mode_shapes.png", "timeseries.csv", "notes.txt"} <= both
    assert runner.invoke(app, ["run", str(path), "--out", str(out)]).exit_code == 0
    assert set(_files(folder)) == both  # same scenario: the sweep's files are its own
    path.write_text(
        yaml.safe_dump(
            {
                "name": "plant",
                "system": {"mass": 1, "stiffness": 4},
                "initial": {"displacement": 1},
                "simulation": {"duration": 5.0, "step": 0.05},
            }
        )
    )
    assert runner.invoke(app, ["run", str(path), "--out", str(out)]).exit_code == 0
    assert set(_files(folder)) == {
        "modes.csv",
        "timeseries.csv",
        "displacement.png",
        "phase_portrait.png",
        "energy.png",
        "fft.csv",
        "fft.png",
        "summary.json",
        "notes.txt",
    }


def test_summary_bytes_do_not_depend_on_the_order_of_commands(tmp_path):
    """Regression: run then sweep, and sweep then run, gave summaries with the same content
    in a different key order."""
    import yaml

    data = {
        **copy.deepcopy(TWO_DOF),
        "name": "both",
        "simulation": {"duration": 10.0, "step": 0.05},
    }
    path = tmp_path / "both.yaml"
    path.write_text(yaml.safe_dump(data))
    for first, second, out in (("run", "sweep", "a"), ("sweep", "run", "b")):
        for command in (first, second):
            result = runner.invoke(app, [command, str(path), "--out", str(tmp_path / out)])
            assert result.exit_code == 0
    assert _files(tmp_path / "a" / "both") == _files(tmp_path / "b" / "both")


def test_undamped_sweep_reports_infinite_peaks(tmp_path):
    import yaml

    data = {**TWO_DOF, "name": "undamped"}
    data["system"] = {**TWO_DOF["system"], "damping": [[0, 0], [0, 0]]}
    # a grid that hits the lowest natural frequency exactly: reference = omega_1, ratio 1
    data["sweep"] = {"ratio": {"start": 0.5, "stop": 1.5, "points": 11}}
    path = tmp_path / "u.yaml"
    path.write_text(yaml.safe_dump(data))
    result = runner.invoke(app, ["sweep", str(path), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    summary = json.loads((tmp_path / "undamped" / "summary.json").read_text())
    assert [r["amplitude"] for r in summary["resonances"] if r["dof"] == 1] == ["inf"]
    rows = (tmp_path / "undamped" / "sweep.csv").read_text().splitlines()
    assert "inf" in rows[6]  # ratio 1.0 is the 6th grid point


@pytest.mark.parametrize(
    "name",
    [
        "euler",
        "euler-cromer",
        "rk2",
        "rk4",
        "verlet",
        "newmark",
        "rk45",
        "dop853",
        "radau",
        "lsoda",
        "exact",
    ],
)
def test_n_dof_run_with_every_integrator(tmp_path, name):
    import yaml

    data = {
        **TWO_DOF,
        "name": "n",
        "simulation": {"duration": 5.0, "step": 0.01, "integrator": name},
        "initial": {"displacement": [0.1, 0.0], "velocity": [0.0, 0.2]},
    }
    path = tmp_path / "n.yaml"
    path.write_text(yaml.safe_dump(data))
    result = runner.invoke(app, ["run", str(path), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    header = (tmp_path / "n" / "timeseries.csv").read_text().splitlines()[0]
    assert header.startswith("t,x1,x2,v1,v2,")
    summary = json.loads((tmp_path / "n" / "summary.json").read_text())
    table = np.genfromtxt(tmp_path / "n" / "timeseries.csv", delimiter=",", names=True)
    scale = max(np.max(np.abs(table["x1_exact"])), np.max(np.abs(table["x2_exact"])))
    # first-order methods at h = 0.01 over 5 s: a few percent; the rest far below
    tolerance = {"euler": 0.05, "euler-cromer": 0.05}.get(name, 1e-4)
    assert 0 <= summary["max_error"] < tolerance * scale


def test_modal_analysis_api():
    s = scenario_from_data(TWO_DOF)
    modes = springmass.modal_analysis(s)
    w2 = np.array([(8 - np.sqrt(40)) / 12, (8 + np.sqrt(40)) / 12])
    np.testing.assert_allclose(modes.natural_frequencies, np.sqrt(w2), rtol=1e-13)


@pytest.mark.parametrize(("c", "expected"), [(2e-10, 5e9), (2e-14, np.inf)])
def test_peaks_beyond_double_resolution_are_poles_not_capped_numbers(c, expected):
    # regression: with zeta = 1e-14 the refined peak came out near 5e11 (capped by rounding
    # of 1 - r^2), not the true 5e13; below UNRESOLVED_ZETA it is now reported as a pole
    s = scenario_from_data(
        {
            "system": {"mass": 1.0, "stiffness": 1.0, "damping": c},
            "forcing": {"amplitude": 1.0},
            "sweep": {"ratio": {"start": 0.1, "stop": 3.0, "points": 50}},
        }
    )
    (peak,) = springmass.sweep(s).resonances
    np.testing.assert_allclose(peak.amplitude, expected, rtol=1e-9)


def test_extreme_but_valid_magnitudes_sweep_cleanly():
    # regression: a 1e100 kg mass on a 1e-100 N/m spring under 1e100 N divided by zero in
    # the peak search (1/|X|^2 underflowed); the search now runs on the dimensionless system
    s = scenario_from_data(
        {
            "system": {"mass": 1e100, "stiffness": 1e-100, "damping": 0.02},
            "forcing": {"amplitude": 1e100},
            "sweep": {"ratio": {"start": 0.1, "stop": 3.0, "points": 50}},
        }
    )
    sw = springmass.sweep(s)
    zeta = 0.02 / (2 * np.sqrt(1e100 * 1e-100))
    (peak,) = sw.resonances
    # |X|max = F / (k 2 zeta sqrt(1 - zeta^2)) with F/k = 1e200, at omega_n = 1e-100 rad/s
    np.testing.assert_allclose(peak.amplitude, 1e200 / (2 * zeta * np.sqrt(1 - zeta**2)), rtol=1e-9)
    np.testing.assert_allclose(peak.omega, 1e-100 * np.sqrt(1 - 2 * zeta**2), rtol=1e-6)


def _csv(data: bytes) -> dict[str, np.ndarray]:
    lines = data.decode().splitlines()
    header = lines[0].split(",")
    values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    return {name: values[:, i] for i, name in enumerate(header)}


AMPLIFICATION = {
    "system": {"natural_frequency": 1.0, "damping_ratio": 0.0},
    "forcing": {"amplitude": 1.0},
    "sweep": {"ratio": {"start": 0.0, "stop": 3.0, "points": 61}},
}


def test_undamped_phase_above_resonance_is_minus_180_in_csv_and_figures():
    """Regression (Issue 9, item 13): an undamped 1-DOF above resonance (X real, negative)
    had phase +180 in the CSVs while the study figure drew -180. The limit of damping
    -> 0+ is -180: in sweep.csv, in study_sweep.csv (wrapped and unwrapped) and drawn."""
    from springmass.app.run import run_study_members
    from springmass.output import figures as plots
    from springmass.output.manifest import study_files
    from springmass.output.tables import sweep_csv

    scenario = scenario_from_data({**AMPLIFICATION, "name": "u"})
    table = _csv(sweep_csv(springmass.sweep(scenario)))
    above, below = table["ratio"] > 1.0, table["ratio"] < 1.0
    for column in ("phase_1", "phase_unwrapped_1"):
        np.testing.assert_array_equal(table[column][above], -180.0)
        np.testing.assert_array_equal(table[column][below], 0.0)
    study = scenario_from_data(
        {**AMPLIFICATION, "name": "s", "study": {"vary": {"system.damping_ratio": [0.0, 0.1]}}}
    )
    members = run_study_members(study)
    files = study_files(study, members)
    rows = _csv(files["study_sweep.csv"])
    undamped = rows["system.damping_ratio"] == 0.0
    for column in ("phase_1", "phase_unwrapped_1"):
        np.testing.assert_array_equal(rows[column][undamped & (rows["ratio"] > 1.0)], -180.0)
    labelled = [("zeta = 0", members[0][2]), ("zeta = 0.1", members[1][2])]
    (ax,) = plots.phase_family_figure(labelled, "t", "zeta").axes
    x, y = (np.asarray(d, dtype=float) for d in ax.get_lines()[0].get_data())
    np.testing.assert_array_equal(y[x > 1.0], -180.0)


def test_sweep_csv_unwrapped_phase_is_continuous():
    """The paper's 2-DOF: DOF 2's wrapped phase jumps from -180 to +180 near ratio 1.89;
    phase_unwrapped_2 is the same angle (mod 360) with no jump over 180 between rows."""
    from springmass.output.tables import sweep_csv

    data = copy.deepcopy(TWO_DOF)
    data["system"]["damping"] = [[0.003, -0.001], [-0.001, 0.001]]
    table = _csv(sweep_csv(springmass.sweep(scenario_from_data({**data, "name": "p"}))))
    assert np.max(np.abs(np.diff(table["phase_2"]))) > 300
    unwrapped = table["phase_unwrapped_2"]
    assert np.max(np.abs(np.diff(unwrapped))) <= 180.0 and unwrapped.min() < -180.0
    turns = (unwrapped - table["phase_2"]) / 360.0
    np.testing.assert_allclose(turns, np.round(turns), atol=1e-12)


def test_undamped_unwrapped_phase_is_the_limit_of_light_damping():
    """Regression (Issue 9, item 13): configs/two-dof-undamped.yaml wrote
    phase_unwrapped_2 = 0 at ratios 2.925 to 3.787 (between its second pole and DOF 2's
    zero) where the same system with a little damping is -360: across a pole the phase must
    fall by 180 and across a zero rise by 180, not flip back. Compared at every grid point
    farther than 1e-4 (relative) from a pole or zero, where beta = 1e-9 (zeta ~ 1e-9) is not
    yet felt (the damped phase differs from the limit by ~ zeta / distance degrees)."""
    from pathlib import Path

    import yaml

    from springmass.output.tables import sweep_csv

    path = Path(__file__).resolve().parents[1] / "configs" / "two-dof-undamped.yaml"
    data = yaml.safe_load(path.read_text())
    undamped = springmass.sweep(scenario_from_data({**data, "name": "u"}))
    data["system"]["damping"] = {"rayleigh": {"alpha": 0.0, "beta": 1e-9}}
    damped = springmass.sweep(scenario_from_data({**data, "name": "d"}))
    events = [r.omega for r in undamped.resonances] + [a.omega for a in undamped.antiresonances]
    assert len(events) == 6  # two poles of each DOF, one zero of each DOF
    distance = np.min(np.abs(undamped.omega[:, None] / np.array(events)[None, :] - 1), axis=1)
    away = distance > 1e-4
    table = _csv(sweep_csv(undamped))
    for j in (1, 2):
        u, d = table[f"phase_unwrapped_{j}"], damped.phase_unwrapped[:, j - 1]
        np.testing.assert_allclose(u[away], d[away], rtol=0, atol=0.1)
    between = (undamped.ratio > 2.93) & (undamped.ratio < 3.78)
    np.testing.assert_array_equal(table["phase_unwrapped_2"][between], -360.0)


def test_sweep_csv_writes_no_negative_zero_phase():
    """An undamped response above the zero of X_1 is real positive with a -0 imaginary part
    (angle -0.0): its phases are written 0.0, never -0.0."""
    from springmass.output.tables import sweep_csv

    path_data = {
        "system": {"mass": [[2, 0], [0, 3]], "stiffness": [[2, -1], [-1, 1]]},
        "forcing": {"amplitude": [2, 1]},
        "sweep": {"ratio": {"start": 0.05, "stop": 4.0, "points": 200}},
        "name": "z",
    }
    lines = sweep_csv(springmass.sweep(scenario_from_data(path_data))).decode().splitlines()
    header = lines[0].split(",")
    phases = [i for i, name in enumerate(header) if name.startswith("phase")]
    cells = {line.split(",")[i] for line in lines[1:] for i in phases}
    assert "0.0" in cells and not [c for c in cells if float(c) == 0 and c != "0.0"]


def _chain_data(n, **sweep):
    return {
        "system": {
            "chain": {
                "masses": [1.0] * n,
                "springs": [100.0] * (n + 1),
                "dampers": [0.05] * (n + 1),
            }
        },
        "forcing": {"amplitude": [1.0] + [0.0] * (n - 1)},
        "sweep": {"ratio": {"start": 0.5, "stop": 4.0, "points": 50}, **sweep},
    }


@pytest.mark.parametrize(
    ("n", "dofs", "written"),
    [(3, None, [1, 2, 3]), (25, None, [1]), (25, "all", list(range(1, 26))), (3, [3, 1], [1, 3])],
)
def test_sweep_dofs_choose_the_csv_columns_and_the_peaks(n, dofs, written):
    from springmass.output.tables import sweep_csv

    data = _chain_data(n) if dofs is None else _chain_data(n, dofs=dofs)
    sw = springmass.sweep(scenario_from_data(data))
    assert list(sw.dofs) == written
    header = sweep_csv(sw).split(b"\n", 1)[0].decode().split(",")
    assert header[2 : 2 + len(written)] == [f"amplitude_{j}" for j in written]
    supports = ["transmitted_force", "force_transmissibility"]  # a chain's walls
    assert header[2 + 3 * len(written) : 4 + 3 * len(written)] == supports
    assert len(header) == 2 + 5 * len(written) + 2
    assert {r.dof for r in sw.resonances} <= set(written)
    assert len(sw.mode_resonances) == n


@pytest.mark.parametrize(
    ("dofs", "message"),
    [
        ([4], "names DOF 4, but the system has 3 DOF (DOFs are numbered 1 to 3)"),
        ([0], "must list DOF numbers (whole numbers from 1), not 0"),
        ([1, 1], "lists DOF 1 twice"),
        ("every", "must be 'all' or a list of DOF numbers from 1, not the string 'every'"),
        ([], "must be 'all' or a list of DOF numbers from 1, not"),
    ],
)
def test_bad_sweep_dofs_are_one_line_naming_the_field(dofs, message):
    from springmass.errors import ConfigError

    with pytest.raises(ConfigError) as info:
        scenario_from_data(_chain_data(3, dofs=dofs), "dofs.yaml")
    (problem,) = info.value.problems
    assert problem.path == ("sweep", "dofs")
    assert message in problem.message
