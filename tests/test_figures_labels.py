"""Sweep labels never collide on the drawn figure (measured with ``get_window_extent``),
and the DOF curves of a long chain stay distinguishable."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from springmass import frequency
from springmass.app.sweep import sweep as scenario_sweep
from springmass.output import figures as plots
from springmass.output.figures import labels as label_plots
from springmass.output.figures import sweep as sweep_plots
from springmass.scenario import load_scenario
from springmass.system import LinearSystem

CONFIGS = Path(__file__).resolve().parent.parent / "configs"


def _label_boxes(fig: Figure) -> list:
    """The window extents [px] of the peak and notch labels of the saved figure."""
    plots.save_figure(fig, io.BytesIO())  # the figure as it is written: laid out and drawn
    renderer = fig.canvas.get_renderer()
    texts = [t for t in fig.axes[0].texts if t.get_text().startswith("ratio")]
    return [t.get_window_extent(renderer) for t in texts]


@pytest.mark.parametrize("config", ["chain-10", "fe-beam"])
def test_shipped_dense_sweeps_have_no_overlapping_labels(config):
    scenario = load_scenario(CONFIGS / f"{config}.yaml")
    sw = scenario_sweep(scenario)
    fig = plots.amplitude_figure(
        sw, scenario.title, scenario.case.modes.natural_frequencies, sw.reference
    )
    boxes = _label_boxes(fig)
    assert len(boxes) >= 4  # the highest peaks and deepest notches are still labelled
    for i, a in enumerate(boxes):
        for b in boxes[i + 1 :]:
            assert not a.overlaps(b), f"{config}: labels at {a} and {b} collide"
    assert "summary.json lists every one" in fig.axes[0].get_title(loc="left")


def test_drop_colliding_keeps_the_first_of_labels_on_one_spot():
    fig = Figure()
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    same = [ax.annotate(f"label {k}", (0.5, 0.5), bbox=dict(fc="w")) for k in range(3)]
    apart = ax.annotate("far away", (0.05, 0.05), bbox=dict(fc="w"))
    kept = label_plots.drop_colliding(fig, [*same, apart])
    assert kept == [same[0], apart]
    assert list(ax.texts) == [same[0], apart]  # the others are removed from the axes


def test_a_sparse_sweep_keeps_every_label():
    system = LinearSystem([[2, 0], [0, 3]], [[0.003, -0.001], [-0.001, 0.001]], [[2, -1], [-1, 1]])
    sw = frequency.sweep(system, [2.0, 1.0], np.linspace(0.02, 1.5, 400))
    fig = plots.amplitude_figure(sw, "t")
    width = 0.05 * (sw.ratio[-1] - sw.ratio[0])
    groups = sum(
        len(label_plots.group_points(k, width)) for k in (sw.resonances, sw.antiresonances)
    )
    assert groups >= 4
    assert len(_label_boxes(fig)) == groups  # nothing collides: nothing dropped
    assert not fig.axes[0].get_title(loc="left")


def test_more_dofs_than_colours_repeat_them_in_another_line_style():
    n = 24
    system = LinearSystem.chain(np.ones(n), np.ones(n + 1), np.full(n + 1, 0.02))
    force = np.zeros(n)
    force[0] = 1.0
    sw = frequency.sweep(system, force, np.linspace(0.05, 2.0, 200), dofs=range(1, n + 1))
    (ax,) = plots.amplitude_figure(sw, "chain").axes
    lines = {
        line.get_label(): line for line in ax.get_lines() if line.get_label().startswith("DOF")
    }
    looks = {(line.get_color(), line.get_linestyle()) for line in lines.values()}
    assert len(lines) == n and len(looks) == n  # no two DOFs alike
    assert lines["DOF 1"].get_linestyle() == "-" and lines["DOF 11"].get_linestyle() == "--"
    assert lines["DOF 21"].get_linestyle() == "-."
    assert lines["DOF 1"].get_color() == lines["DOF 11"].get_color()
    assert sweep_plots.DOF_LINESTYLES[:3] == ("-", "--", "-.")
