"""springmass.comparison and the compare files: fitted orders, energy drift, work counts,
validation messages, and what compare_files / run_compare produce."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from springmass.app.compare import compare_files, run_compare
from springmass.comparison import (
    ROUNDING_FLOOR,
    compare,
    default_steps,
    error_history,
    fit_order,
    fitted_order,
    relative_energy_error,
)
from springmass.integrators import INTEGRATORS
from springmass.output import figures as compare_plots
from springmass.output.manifest import COMPARE_FOLDER
from springmass.scenario import load_scenario
from springmass.system import LinearSystem

CONFIGS = Path(__file__).resolve().parent.parent / "configs"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
PAPER_ORDERS = {"euler": 1, "euler-cromer": 1, "rk4": 4, "verlet": 2, "newmark": 2}
UNDAMPED = LinearSystem.single(1.0, 0.0, 1.0)


def scenario_file(tmp_path: Path, duration: float = 10.0, step: float = 0.05) -> Path:
    path = tmp_path / "short.yaml"
    path.write_text(
        "name: short\n"
        "title: Short underdamped run\n"
        "system: {mass: 1.0, damping: 0.2, stiffness: 1.01}\n"
        "initial: [{displacement: 1.0}, {velocity: 0.5}]\n"
        f"simulation: {{duration: {duration}, step: {step}}}\n",
        encoding="utf-8",
    )
    return path


@pytest.fixture(scope="module")
def paper_comparison():
    """The paper's underdamped case x'' + 0.2x' + 1.01x = 0, x0 = 1, v0 = 0, default steps."""
    scenario = load_scenario(CONFIGS / "underdamped.yaml")
    system = scenario.system_model()
    x0, v0 = scenario.initial_arrays(system)
    sim = scenario.simulation
    return compare(
        system,
        scenario.force_model(system),
        x0,
        v0,
        sim.duration,
        sim.step,
        list(PAPER_ORDERS),
        repeats=1,
    )


@pytest.fixture(scope="module")
def undamped_comparison():
    """Undamped free x'' + x = 0 from x0 = 1: 20 s at 0.02 s."""
    return compare(
        UNDAMPED,
        None,
        [[1.0]],
        [[0.0]],
        20.0,
        0.02,
        ["euler", "euler-cromer", "verlet", "newmark", "rk45"],
        repeats=1,
        rtols=[1e-4, 1e-6],
    )


# --- convergence ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(PAPER_ORDERS))
def test_fitted_orders_on_the_paper_underdamped_case(paper_comparison, name):
    m = paper_comparison[name]
    assert m.expected_order == PAPER_ORDERS[name]
    assert m.fitted_order == pytest.approx(PAPER_ORDERS[name], abs=0.2)
    assert all(m.fit.used), f"{name}: every default step is in the asymptotic range"


def test_default_steps_halve_around_the_scenario_step():
    steps = default_steps(0.01)
    np.testing.assert_allclose(steps, [0.08, 0.04, 0.02, 0.01, 0.005, 0.0025], rtol=1e-15)
    assert steps.size >= 6  # five halvings


def test_fit_order_is_the_log_log_slope():
    h = np.array([0.4, 0.2, 0.1, 0.05])
    fit = fit_order(h, 3.0 * h**4)
    assert fit.order == pytest.approx(4.0, abs=1e-12)
    assert fit.constant == pytest.approx(3.0, rel=1e-12)
    assert fitted_order(h, 3.0 * h**4) == pytest.approx(4.0, abs=1e-12)


def test_fit_order_leaves_out_rounding_floor_and_diverged_points():
    h = np.array([0.8, 0.4, 0.2, 0.1, 0.05, 0.025])
    errors = np.array([np.inf, 2.0, 0.2**2, 0.1**2, 0.05**2, 0.5 * ROUNDING_FLOOR])
    fit = fit_order(h, errors, scale=1.0)
    # inf (diverged), 2.0 (>= scale: no accuracy left) and the floor point are ignored
    assert fit.used == (False, False, True, True, True, False)
    assert fit.order == pytest.approx(2.0, abs=1e-12)


def test_fit_order_needs_two_points():
    assert fitted_order([0.1, 0.05], [1e-20, 1e-21]) is None
    assert fit_order([0.1], [1e-3]).order is None
    with pytest.raises(ValueError, match="`steps` and `errors`"):
        fit_order([0.1, 0.05], [1e-3])


def test_errors_and_evaluations_match_integrate(paper_comparison):
    rk4 = paper_comparison["rk4"]
    n_steps = np.round(50.0 / rk4.steps).astype(int)
    np.testing.assert_array_equal(rk4.evaluations, 4 * n_steps)
    assert rk4.run.max_error == pytest.approx(rk4.errors[list(rk4.steps).index(0.01)], rel=0, abs=0)
    assert np.all(rk4.times > 0)
    assert error_history(rk4.run).max() == rk4.run.max_error


# --- energy --------------------------------------------------------------------------------


def test_energy_drift_bounded_for_symplectic_methods_growing_for_euler(undamped_comparison):
    c = undamped_comparison
    assert c.undamped_free
    for name in ("verlet", "euler-cromer", "newmark"):
        drift = relative_energy_error(c[name].run)
        assert np.max(np.abs(drift)) < 0.05, name
    euler = relative_energy_error(c["euler"].run)[0]
    k = euler.size
    assert euler[-1] > euler[k // 2] > euler[k // 4] > 0  # grows, and keeps growing
    assert euler[-1] > 0.1  # (1 + h^2)^(t / h) - 1 = 0.49 at t = 20 s, h = 0.02 s


def test_relative_energy_error_is_against_e0_when_undamped_free(undamped_comparison):
    ts = undamped_comparison["euler"].run
    e0 = ts.energy[:, :1]
    np.testing.assert_allclose(relative_energy_error(ts), (ts.energy - e0) / e0, rtol=0, atol=1e-12)


# --- adaptive, divergence, validation -------------------------------------------------------


def test_adaptive_methods_sweep_tolerances_not_steps(undamped_comparison):
    rk45 = undamped_comparison["rk45"]
    assert rk45.stepping == "adaptive" and rk45.fit is None and rk45.fitted_order is None
    assert rk45.steps.size == 0
    np.testing.assert_array_equal(rk45.rtols, [1e-4, 1e-6])
    assert rk45.errors[1] < rk45.errors[0]
    assert rk45.evaluations[1] > rk45.evaluations[0]


def test_a_diverging_step_is_recorded_not_raised():
    stiff = LinearSystem.single(1.0, 0.0, 1e4)  # omega 100 rad/s: rk4 unstable above 0.028 s
    c = compare(
        stiff, None, [[1.0]], [[0.0]], 20.0, 0.01, ["rk4"], steps=[0.2, 0.01, 0.005], repeats=1
    )
    rk4 = c["rk4"]
    assert rk4.errors[0] == np.inf and np.isnan(rk4.times[0]) and rk4.evaluations[0] == -1
    assert rk4.fit.used[0] is False
    assert any(w.startswith("rk4 at step 0.2 s") for w in c.warnings)


def test_unknown_integrator_is_named_with_the_known_ones():
    with pytest.raises(ValueError, match=r"unknown integrator 'rk5'; choose one of: .*euler"):
        compare(UNDAMPED, None, [[1.0]], [[0.0]], 1.0, 0.1, ["rk4", "rk5"])


def test_exact_is_the_reference_not_a_contender():
    with pytest.raises(ValueError, match="'exact' is the reference"):
        compare(UNDAMPED, None, [[1.0]], [[0.0]], 1.0, 0.1, ["exact"])


@pytest.mark.parametrize(
    ("steps", "match"),
    [
        ([1e-7], r"--steps.*more than 1,000,000"),
        ([0.1, -0.01], r"`steps` \(--steps\) must be finite numbers > 0"),
        ([2.0], r"must not exceed the duration"),
    ],
)
def test_bad_steps_name_the_option(steps, match):
    with pytest.raises(ValueError, match=match):
        compare(UNDAMPED, None, [[1.0]], [[0.0]], 1.0, 0.1, ["rk4"], steps=steps)


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"repeats": "a"}, r"`repeats` must be a whole number >= 1; got 'a'"),
        ({"repeats": 0}, r"`repeats` must be a whole number >= 1; got 0"),
        ({"integrators": [5]}, r"`integrators` must be integrator names \(text\); got 5"),
        ({"integrators": 5}, r"`integrators` must be a list of integrator names; got 5"),
        ({"rtols": ["a"]}, r"`rtols` must hold real numbers"),
        ({"steps": ["a"]}, r"`steps` must hold real numbers"),
        ({"x0": [[[1.0]]]}, r"`x0` must have shape \(m, 1\)"),
        ({"rtol": -1}, r"`rtol` must be a finite number > 0; got -1"),
    ],
)
def test_invalid_arguments_are_named(changes, match):
    """Issue 9, item 9: compare's own arguments gave int()'s and float()'s messages."""
    arguments = {"integrators": ["rk4", "rk45"], "repeats": 1, "x0": [[1.0]], **changes}
    x0 = arguments.pop("x0")
    with pytest.raises(ValueError, match=match):
        compare(UNDAMPED, None, x0, [[0.0]], 1.0, 0.1, **arguments)


def test_one_integrator_name_is_not_its_letters():
    c = compare(UNDAMPED, None, [[1.0]], [[0.0]], 1.0, 0.1, "rk4", repeats=1)
    assert [m.name for m in c.methods] == ["rk4"]


def test_core_imports_no_edge_library():
    code = (
        "import sys\nimport springmass.comparison\n"
        "print(','.join(m for m in ('yaml', 'pydantic', 'matplotlib', 'typer') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


# --- files ---------------------------------------------------------------------------------

FILES = {
    "compare.csv",
    "summary.json",
    "compare_trajectories.png",
    "compare_error.png",
    "compare_convergence.png",
    "compare_energy.png",
    "compare_work_precision.png",
}


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    scenario = load_scenario(scenario_file(tmp_path_factory.mktemp("compare")))
    return compare_files(scenario, ["euler", "rk4", "rk45"], None, repeats=1)


def test_compare_files_produces_every_file(rendered):
    files, _, _ = rendered
    assert set(files) == FILES
    for name, data in files.items():
        if name.endswith(".png"):
            assert data.startswith(PNG_MAGIC), name


def test_compare_csv_is_tidy(rendered):
    lines = rendered[0]["compare.csv"].decode().splitlines()
    assert lines[0] == "method,step,rtol,max_error,wall_time_s,evaluations,loop_wall_time_s"
    rows = [line.split(",") for line in lines[1:]]
    assert len(rows) == 6 + 6 + 8  # two fixed methods at 6 steps, rk45 at 8 tolerances
    assert rows[0][:3] == ["euler", "0.4", "nan"]
    assert rows[-1][0] == "rk45" and rows[-1][1] == "nan" and float(rows[-1][2]) == 1e-10
    assert all(int(r[5]) > 0 for r in rows)


def test_summary_has_orders_errors_times_per_method(rendered):
    summary = json.loads(rendered[0]["summary.json"])
    assert {
        "name",
        "scenario_sha256",
        "duration",
        "step",
        "steps",
        "rtols",
        "timing",
        "methods",
        "warnings",
    } <= set(summary)
    methods = summary["methods"]
    assert list(methods) == ["euler", "rk4", "rk45"]
    for name, entry in methods.items():
        assert entry["expected_order"] == INTEGRATORS[name].order
        assert {
            "fitted_order",
            "max_errors",
            "wall_times_s",
            "evaluations",
            "loop_wall_times_s",
            "at_scenario_step",
        } <= set(entry)
    assert methods["rk4"]["fitted_order"] == pytest.approx(4, abs=0.3)
    assert methods["rk45"]["fitted_order"] is None
    assert len(methods["rk45"]["rtols"]) == len(methods["rk45"]["max_errors"]) == 8


def test_table_lists_every_method(rendered):
    table = rendered[1]
    for name in ("euler", "rk4", "rk45"):
        assert any(line.startswith(name + " ") for line in table.splitlines()), name
    assert "fitted" in table and "best of 1" in table


def test_run_compare_writes_into_the_compare_folder(tmp_path):
    scenario = load_scenario(scenario_file(tmp_path, duration=2.0, step=0.1))
    paths, table, _ = run_compare(
        scenario, tmp_path / "out", ["verlet"], steps=[0.2, 0.1], repeats=1
    )
    folder = tmp_path / "out" / "short" / COMPARE_FOLDER
    assert {p.name for p in paths} == FILES
    assert all(p.parent == folder and p.stat().st_size > 0 for p in paths)
    assert "verlet" in table


def test_figures_label_every_axis_with_units(paper_comparison):
    for draw in (
        compare_plots.trajectories_figure,
        compare_plots.error_figure,
        compare_plots.convergence_figure,
        compare_plots.energy_drift_figure,
        compare_plots.work_precision_figure,
    ):
        fig = draw(paper_comparison, "t")
        labelled = [ax for ax in fig.axes if ax.get_xlabel()]
        assert labelled, draw.__name__
        for ax in labelled:
            assert "[" in ax.get_xlabel(), (draw.__name__, ax.get_xlabel())
        assert any("[" in ax.get_ylabel() for ax in fig.axes), draw.__name__
        assert fig.axes[0].get_legend() is not None or any(
            ax.get_legend() is not None for ax in fig.axes
        ), draw.__name__


@pytest.mark.parametrize(("integrators", "steps"), [(["rk45"], None), (["rk4", "dop853"], [0.1])])
def test_edge_cases_still_render(tmp_path, integrators, steps):
    """Only adaptive methods (an empty convergence plot), or one step (no order to fit)."""
    scenario = load_scenario(scenario_file(tmp_path, duration=2.0, step=0.1))
    files, table, _ = compare_files(scenario, integrators, steps, repeats=1)
    assert set(files) == FILES
    summary = json.loads(files["summary.json"])
    assert all(m["fitted_order"] is None for m in summary["methods"].values())
    assert all(name in table for name in integrators)


def test_compare_of_a_system_at_rest_is_the_scenarios_problem(tmp_path):
    """Regression: a scenario at rest failed in the log-scaled figures, and the error was
    blamed on --integrators because compare searched the message for "steps"."""
    from typer.testing import CliRunner

    from springmass.cli import app

    path = tmp_path / "rest.yaml"
    path.write_text("system: {mass: 1, stiffness: 1}\nsimulation: {duration: 5, step: 0.1}\n")
    result = CliRunner().invoke(app, ["compare", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert result.output == (
        f"error: {path}: the system stays at rest (no initial displacement or velocity, no "
        "forcing): give it an initial state or a forcing to compare integrators\n"
    )
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("--integrators", "rk4,bogus", "error: --integrators: unknown integrator 'bogus'"),
        ("--integrators", "exact", "error: --integrators: `integrators`: 'exact' is the"),
        ("--steps", "0.1,-1", "error: --steps: `steps` (--steps) must be finite numbers > 0"),
        ("--steps", "50", "error: --steps: `steps` (--steps) must not exceed the duration"),
    ],
)
def test_each_compare_option_is_checked_on_its_own(tmp_path, option, value, message):
    from typer.testing import CliRunner

    from springmass.cli import app

    path = tmp_path / "free.yaml"
    path.write_text(
        "system: {mass: 1, stiffness: 1}\ninitial: {displacement: 1}\n"
        "simulation: {duration: 5, step: 0.1}\n"
    )
    args = ["compare", str(path), "--out", str(tmp_path / "out"), option, value]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2
    assert result.output.startswith(message), result.output
