"""Figures of the force a system's walls carry: the transmitted force and the force
transmissibility against the frequency ratio, for one sweep and for a parameter study.

Isolation is where the transmissibility is below 1: the line at 1 and each crossing of it
are drawn, since that is what the figure is read for.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .style import (
    NEUTRAL,
    RATIO_LABEL,
    SEPARATOR,
    add_legend,
    fmt_count,
    fmt_number,
    log_limits,
    new_figure,
    panels,
    positive_or_nan,
    sequence_colors,
    style_axes,
)
from .sweep import grid_text, one_reference, ratio_axis, reference_text

__all__ = ["transmissibility_family_figure", "transmitted_force_figure"]

#: The line where the walls carry exactly the load (transmissibility 1).
UNITY = dict(color=NEUTRAL, lw=1.4, ls="-.")
#: The crossings of transmissibility 1: isolation begins (or ends) there.
CROSSING = dict(marker="D", ms=9, mew=1.5, mfc="white", ls="none", zorder=5)
#: Line width [pt] of each curve.
CURVE_LW = 2.6


def _unity(ax) -> Line2D:
    ax.axhline(1.0, zorder=1, **UNITY)
    return Line2D([], [], label="transmissibility 1: the walls carry the whole load", **UNITY)


def _crossings(ax, sw, color) -> None:
    ratios = np.asarray(sw.supports.crossings) / sw.reference
    ax.plot(ratios, np.ones_like(ratios), color=color, mec=color, **CROSSING)


def _crossing_entry() -> Line2D:
    return Line2D(
        [], [], color="k", mec="k", label="crossing of 1 (isolation above it)", **CROSSING
    )


def transmitted_force_figure(sw, title: str) -> Figure:
    """The force amplitude the walls carry [N] and the force transmissibility [-] of one
    sweep (:class:`~springmass.results.FrequencySweep` with ``supports``), log axes."""
    s = sw.supports
    ratio = np.asarray(sw.ratio, dtype=float)
    isolation = (
        "no isolation in the sweep"
        if s.isolation_from is None
        else f"isolation from ratio {fmt_number(s.isolation_from / sw.reference)}"
        f" ({fmt_number(s.isolation_from)} rad/s)"
    )
    grows = r", the load growing as $\omega^2$ (unbalance)" if sw.force_power == 2 else ""
    fig = new_figure(
        title,
        SEPARATOR.join(
            [
                reference_text([sw.reference]),
                grid_text([ratio.size], ratio[0], ratio[-1]),
                isolation,
            ]
        ),
    )
    axes, _, legend_ax = panels(fig, 2, sharex=True)
    color = sequence_colors(1)[0]
    top, bottom = axes
    top.plot(ratio, positive_or_nan(s.force), color=color, lw=CURVE_LW, zorder=3)
    top.set_yscale("log")
    log_limits(top, [s.force], decades=8.0)
    style_axes(top, None, "transmitted force $|F_T|$ [N]")
    bottom.plot(ratio, positive_or_nan(s.transmissibility), color=color, lw=CURVE_LW, zorder=3)
    bottom.set_yscale("log")
    log_limits(bottom, [s.transmissibility, [1.0]], decades=8.0)
    unity = _unity(bottom)
    _crossings(bottom, sw, color)
    style_axes(bottom, RATIO_LABEL, "force transmissibility $|F_T|\\,/\\,|F|$ [-]")
    for ax in axes:
        ratio_axis(ax, [ratio])
    curve = Line2D([], [], color=color, lw=CURVE_LW, label=f"force the walls carry{grows}")
    add_legend(legend_ax, [curve, unity, _crossing_entry()])
    return fig


def transmissibility_family_figure(members, title: str, varied: str) -> Figure:
    """The force transmissibility [-] of every member of a parameter study, one curve each,
    with the line at 1 and each member's crossings of it.

    Parameters
    ----------
    members : list of (str, FrequencySweep)
        ``(label, sweep)`` in order, each sweep with ``supports``.
    title : str
        Study title.
    varied : str
        The varied fields: the legend's title.
    """
    references = [float(s.reference) for _, s in members]
    ratios = [np.asarray(s.ratio, dtype=float) for _, s in members]
    lo, hi = min(r[0] for r in ratios), max(r[-1] for r in ratios)
    fig = new_figure(
        title,
        SEPARATOR.join(
            [
                fmt_count(len(members), "member"),
                reference_text(references),
                grid_text([r.size for r in ratios], lo, hi),
            ]
        ),
    )
    ax = fig.add_subplot()
    colors = sequence_colors(len(members))
    for (_, s), ratio, color in zip(members, ratios, colors):
        ax.plot(ratio, positive_or_nan(s.supports.transmissibility), color=color, lw=CURVE_LW)
        _crossings(ax, s, color)
    ax.set_yscale("log")
    log_limits(ax, [s.supports.transmissibility for _, s in members] + [[1.0]], decades=6.0)
    unity = _unity(ax)
    ratio_axis(ax, ratios)
    xlabel = (
        RATIO_LABEL
        if one_reference(references)
        else RATIO_LABEL.replace(" [-]", ", to each member's own reference [-]")
    )
    style_axes(ax, xlabel, "force transmissibility $|F_T|\\,/\\,|F|$ [-]")
    entries = [
        Line2D([], [], color=c, lw=3.0, label=label) for (label, _), c in zip(members, colors)
    ]
    add_legend(ax, [*entries, unity, _crossing_entry()], title=varied)
    return fig
