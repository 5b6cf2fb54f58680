"""The compare figures' layout (no orphan panel) and the work-precision figure's wall times:
every method stepping one step at a time (like for like), and the fixed-step fast path."""

from __future__ import annotations

import numpy as np
import pytest

from springmass import comparison
from springmass.comparison import DEFAULT_INTEGRATORS, LOOP_TIMING_STEPS, compare
from springmass.output import figures as plots
from springmass.system import LinearSystem

SDOF = LinearSystem.single(1.0, 0.1, 1.0)


def _compare(names, duration=4.0, step=0.05):
    return compare(
        SDOF, None, [[1.0]], [[0.0]], duration, step, names, repeats=1, rtols=[1e-4, 1e-6]
    )


@pytest.fixture(scope="module")
def seven():
    return _compare(DEFAULT_INTEGRATORS)


def _cells(ax) -> set:
    spec = ax.get_subplotspec()
    return {(r, c) for r in spec.rowspan for c in spec.colspan}


@pytest.mark.parametrize("count", [1, 2, 3, 4, 5, 6, 7])
def test_method_panels_fill_their_grid(count, seven):
    names = DEFAULT_INTEGRATORS[:count]
    c = _compare(names) if count < 7 else seven
    fig = plots.trajectories_figure(c, "t")
    assert len(fig.axes) == count
    rows, cols = fig.axes[0].get_subplotspec().get_gridspec().get_geometry()
    covered = set().union(*(_cells(ax) for ax in fig.axes))
    assert covered == {(r, q) for r in range(rows) for q in range(cols)}  # no empty cell
    for ax, name in zip(fig.axes, names):
        assert ax.get_lines(), "no empty axes"
        assert ax.get_title(loc="left").startswith(name)
    labelled = [ax for ax in fig.axes if ax.get_xlabel()]
    assert labelled and all(ax.get_xlabel() == "time t [s]" for ax in labelled)


def test_seven_methods_put_the_last_one_across_the_bottom(seven):
    fig = plots.trajectories_figure(seven, "t")
    last = fig.axes[-1].get_subplotspec()
    assert last.colspan == range(0, 2) and last.rowspan == range(3, 4)
    assert [bool(ax.get_xlabel()) for ax in fig.axes] == [False] * 6 + [True]


def test_work_precision_shows_loop_and_fast_path_times(seven):
    fig = plots.work_precision_figure(seven, "t")
    time_ax, eval_ax = fig.axes
    assert "step by step" in time_ax.get_xlabel() and "fast path" in time_ax.get_xlabel()
    assert time_ax.get_xlabel().startswith("wall time [s]")
    assert eval_ax.get_xlabel() == "right-hand-side (force) evaluations [-]"
    lines = time_ax.get_lines()
    for m in seven.methods:
        assert np.all(np.isfinite(m.loop_times) & (m.loop_times > 0))
        filled = [ln for ln in lines if np.array_equal(ln.get_xdata(), m.loop_times)]
        assert len(filled) == 1
        hollow = [ln for ln in lines if np.array_equal(ln.get_xdata(), m.times)]
        if m.stepping == "fixed":
            assert any(ln.get_markerfacecolor() == "white" for ln in hollow)
        else:  # solve_ivp is a step loop already: its loop time is its time
            np.testing.assert_array_equal(m.loop_times, m.times)
    legend = [t.get_text() for t in eval_ax.get_legend().get_texts()]
    assert "fixed step, fast path" in legend


def test_a_fixed_step_loop_is_timed_over_a_bounded_prefix(monkeypatch):
    """The loop's cost per step is the same every step: at most LOOP_TIMING_STEPS are run
    (so a million-step comparison stays bounded) and the time is scaled to the run."""
    timed = []
    clock = iter(np.arange(0.0, 100.0, 0.5))  # each timed call takes 0.5 s
    monkeypatch.setattr(comparison.time, "perf_counter", lambda: float(next(clock)))

    class Method:
        stepping = "fixed"

        def integrate(self, problem, **kwargs):
            timed.append((problem.t.size - 1, kwargs["engine"]))

    problem = comparison.initial_value_problem(SDOF, None, [[1.0]], [[0.0]], 50.0, 0.01)[0]
    seconds = comparison._loop_time(Method(), problem, 0.1, repeats=1)
    assert timed == [(LOOP_TIMING_STEPS, "loop")]
    assert seconds == pytest.approx(0.5 * 5000 / LOOP_TIMING_STEPS)


def test_compare_csv_and_summary_carry_the_loop_times(seven):
    from springmass.output.tables import comparison_csv

    lines = comparison_csv(seven).decode().splitlines()
    assert lines[0] == "method,step,rtol,max_error,wall_time_s,evaluations,loop_wall_time_s"
    assert all(float(line.split(",")[-1]) > 0 for line in lines[1:])
