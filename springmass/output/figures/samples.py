"""Figures of a Monte Carlo study: the histogram of each metric and its scatter against the
drawn values.

One panel per metric; DOF in their own colours (the first :data:`MAX_SAMPLE_DOF`). A
scatter draws at most :data:`MAX_SCATTER` members, evenly spread over the member order
(the draws are independent, so any subset is a fair sample), and says so.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ...results import SampleStudy
from ...scenario.sample import METRIC_UNITS, field_unit
from .style import (
    SEPARATOR,
    add_legend,
    add_note,
    dof_color,
    new_figure,
    panels,
    spread_indices,
    style_axes,
)

#: Most DOF drawn per panel.
MAX_SAMPLE_DOF = 4
#: Most members drawn in a scatter panel.
MAX_SCATTER = 5000
#: Bins of a histogram.
BINS = 60

_METRIC_LABELS = {
    "peak_amplitude": "peak amplitude |X|",
    "resonance_frequency": "resonance frequency ω",
    "max_displacement": "largest displacement |x|",
    "rms_displacement": "rms displacement",
}


def metric_label(metric: str) -> str:
    """An axis label with the metric's unit: ``peak amplitude |X| [m]``."""
    return f"{_METRIC_LABELS[metric]} [{METRIC_UNITS[metric]}]"


def _subtitle(study: SampleStudy, extra: str = "") -> str:
    parts = [f"{study.count:,} members", "drawn: " + ", ".join(study.fields)]
    if study.n_dof > MAX_SAMPLE_DOF:
        parts.append(f"DOF 1 to {MAX_SAMPLE_DOF} of {study.n_dof} shown")
    return SEPARATOR.join([*parts, extra] if extra else parts)


def _dof_entries(study: SampleStudy, style: dict) -> list:
    if study.n_dof == 1:
        return []
    return [
        Line2D([], [], color=dof_color(j), label=f"DOF {j + 1}", **style)
        for j in range(min(study.n_dof, MAX_SAMPLE_DOF))
    ]


def histogram_figure(study: SampleStudy, title: str) -> Figure:
    """The distribution of every metric: counts of members per bin, one panel per metric.

    A DOF's members whose metric is ``nan`` (no peak inside the sweep's range) are left out
    and counted in the panel's note.
    """
    fig = new_figure(title, _subtitle(study))
    names = list(study.metrics)
    axes, _, legend_ax = panels(fig, len(names), sharex=False)
    for ax, name in zip(axes, names):
        data = study.metrics[name]
        missing = []
        for j in range(min(study.n_dof, MAX_SAMPLE_DOF)):
            column = data[:, j]
            finite = column[np.isfinite(column)]
            if finite.size < column.size:
                missing.append(f"DOF {j + 1}: {column.size - finite.size:,} without a peak")
            if finite.size:
                ax.hist(finite, bins=BINS, color=dof_color(j), alpha=0.55, histtype="stepfilled")
                ax.hist(finite, bins=BINS, color=dof_color(j), histtype="step", lw=1.5)
        style_axes(ax, metric_label(name), "members per bin [-]")
        if missing:
            add_note(ax, "; ".join(missing))
    entries = _dof_entries(study, dict(lw=6))
    if entries:
        add_legend(legend_ax, entries)
    return fig


def scatter_figure(study: SampleStudy, title: str) -> Figure:
    """Every metric against the first drawn field, coloured by the second where there is
    one (its colour bar labelled with its unit)."""
    shown = spread_indices(study.count, MAX_SCATTER)
    note = f"{shown.size:,} of {study.count:,} members shown" if shown.size < study.count else ""
    fig = new_figure(title, _subtitle(study, note))
    names = list(study.metrics)
    axes, bottom, legend_ax = panels(fig, len(names), sharex=True)
    x = study.values[shown, 0]
    xlabel = f"{study.fields[0]} [{field_unit(study.fields[0])}]"
    shade = study.values[shown, 1] if len(study.fields) > 1 else None
    mappable = None
    for ax, name, is_bottom in zip(axes, names, bottom):
        for j in range(min(study.n_dof, MAX_SAMPLE_DOF)):
            y = study.metrics[name][shown, j]
            if shade is not None and study.n_dof == 1:
                mappable = ax.scatter(x, y, c=shade, s=6, cmap="viridis", linewidths=0)
            else:
                ax.scatter(x, y, s=6, color=dof_color(j), linewidths=0, alpha=0.6)
        style_axes(ax, xlabel if is_bottom else None, metric_label(name))
    if mappable is not None:
        bar = fig.colorbar(mappable, ax=axes)
        bar.set_label(f"{study.fields[1]} [{field_unit(study.fields[1])}]", fontsize=15)
    entries = _dof_entries(study, dict(ls="", marker="o", ms=8))
    if entries:
        add_legend(legend_ax, entries)
    return fig
