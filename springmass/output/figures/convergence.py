"""The cost figures of ``springmass compare``: convergence (max error against the step,
with each fixed-step method's fitted order) and work-precision (max error against wall time
and right-hand-side evaluations), in the method colours and styles of :mod:`.compare`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import NullFormatter
from matplotlib.transforms import blended_transform_factory

from ...comparison import LOOP_TIMING_STEPS, ROUNDING_FLOOR
from ...results import Comparison
from .compare import ADAPTIVE, FIXED, MARKER, OFF_SCALE_FACTOR, comparison_subtitle, method_color
from .style import (
    add_legend,
    add_note,
    darker,
    fmt_number,
    log_limits,
    new_figure,
    positive_or_nan,
    style_axes,
)

__all__ = [
    "convergence_figure",
    "work_precision_figure",
]

OFF_SCALE = dict(ls="none", marker="^", ms=11, mew=1.2)


def _span(values, unit: str = "") -> str:
    """``0.08 ... 0.0025 s``: the first and last of a sweep."""
    values = np.asarray(values, dtype=float)
    end = f" {unit}" if unit else ""
    return (
        f"{fmt_number(values[0], 3)}{end}"
        if values.size == 1
        else f"{fmt_number(values[0], 3)} ... {fmt_number(values[-1], 3)}{end}"
    )


def _off_scale(ax, x, y, color) -> bool:
    """Up-triangles on the top edge for the points of ``y`` above the y-limits (a diverged
    run); whether there were any."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    above = ~(y <= ax.get_ylim()[1])  # inf and nan (diverged) included
    if np.any(above):
        edge = blended_transform_factory(ax.transData, ax.transAxes)
        ax.plot(
            x[above],
            np.full(int(above.sum()), 0.985),
            transform=edge,
            clip_on=False,
            zorder=5,
            **{**OFF_SCALE, "mfc": color, "mec": darker(color)},
        )
    return bool(np.any(above))


def _off_scale_entry() -> Line2D:
    return Line2D(
        [],
        [],
        mfc="0.6",
        mec="0.3",
        label=f"error > {OFF_SCALE_FACTOR:g} $\\times$ max $|x_{{exact}}|$ or diverged: top edge",
        **OFF_SCALE,
    )


def convergence_figure(c: Comparison, title: str) -> Figure:
    """Max error [m] against step [s], log-log, with each fixed-step method's fitted order.

    Filled markers entered the fit, hollow ones did not (rounding floor, diverged or no
    accuracy left); the dashed line is the fit. Adaptive methods have no step and are
    named in a note: their tolerance sweep is in :func:`work_precision_figure`.
    """
    fig = new_figure(title, comparison_subtitle(c, "Convergence: max error against step size"))
    ax = fig.subplots()
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(c.steps.min() / 1.4, c.steps.max() * 1.4)
    ax.set_xticks(c.steps, labels=[fmt_number(h, 3) for h in c.steps])
    ax.xaxis.set_minor_formatter(NullFormatter())
    fixed = [m for m in c.methods if m.stepping == "fixed"]
    adaptive = [m.name for m in c.methods if m.stepping != "fixed"]
    handles = []
    for m in fixed:
        color = method_color(m.name)
        errors = positive_or_nan(m.errors)
        used = np.array(m.fit.used)
        ax.plot(
            m.steps[used],
            errors[used],
            ls="none",
            marker="o",
            ms=10,
            color=color,
            mec=darker(color),
            mew=1.2,
            zorder=4,
        )
        ax.plot(
            m.steps[~used],
            errors[~used],
            ls="none",
            marker="o",
            ms=10,
            mfc="white",
            mec=color,
            mew=2.0,
            zorder=4,
        )
        expected = "" if m.expected_order is None else f" (expected {m.expected_order})"
        if m.fit.order is None:
            label = f"{m.name}: no fit, fewer than 2 usable points{expected}"
        else:
            h = m.steps[used]
            line = m.fit.constant * h**m.fit.order
            ax.plot(h, line, color=darker(color), lw=1.6, ls="--", zorder=3)
            count = int(used.sum())
            points = "" if count == used.size else f", from {count} of {used.size} steps"
            label = f"{m.name}: fitted order {m.fit.order:.2f}{expected}{points}"
        handles.append(
            Line2D([], [], color=color, marker="o", ms=10, mec=darker(color), lw=1.6, label=label)
        )
    floor = ROUNDING_FLOOR * c.scale
    values = [m.errors for m in fixed]
    lowest = np.nanmin(np.concatenate([positive_or_nan(e) for e in values] + [[np.inf]]))
    near_floor = lowest < 10 * floor  # draw the floor only when a point comes near it
    log_limits(
        ax, values + ([np.array([floor])] if near_floor else []), top=OFF_SCALE_FACTOR * c.scale
    )
    pinned = [_off_scale(ax, m.steps, m.errors, method_color(m.name)) for m in fixed]
    if any(pinned):
        handles.append(_off_scale_entry())
    if near_floor:
        ax.axhspan(ax.get_ylim()[0], floor, color="0.9", zorder=0)
        handles.append(
            Line2D(
                [],
                [],
                color="0.9",
                lw=10,
                label=f"rounding floor (< {ROUNDING_FLOOR:.0e} $\\times$ "
                f"max $|x_{{exact}}|$): not fitted",
            )
        )
    ax.axvline(c.step, color="0.35", zorder=1, lw=1.5, ls=":")
    handles.append(
        Line2D([], [], color="0.35", lw=1.5, ls=":", label=f"scenario step {fmt_number(c.step)} s")
    )
    handles.append(
        Line2D([], [], color="0.35", lw=1.6, ls="--", label="least-squares fit (log-log)")
    )
    if any(not all(m.fit.used) for m in fixed):
        handles.append(
            Line2D(
                [],
                [],
                ls="none",
                marker="o",
                ms=10,
                mfc="white",
                mec="0.35",
                mew=2.0,
                label="left out of the fit",
            )
        )
    style_axes(ax, "step size h [s]", r"max error $\max\,|x - x_{exact}|$ [m]")
    ax.grid(True, which="minor", axis="x", color="0.94", linewidth=0.5)
    note = "fixed-step methods at every step"
    if adaptive:
        note += (
            f"; adaptive methods ({', '.join(adaptive)}) have no step: their "
            "tolerance sweep is in compare_work_precision.png"
        )
    if not fixed:
        ax.text(
            0.5,
            0.5,
            "no fixed-step method chosen",
            transform=ax.transAxes,
            ha="center",
            va="center",
            fontsize=16,
            color="0.4",
        )
    add_note(ax, note)
    add_legend(ax, handles)
    return fig


#: The fixed-step fast path's points on the wall-time panel: hollow, on a thin dotted line.
FAST_PATH = dict(mfc="white", ls=":", lw=1.4, ms=8, mew=1.8)


def work_precision_figure(c: Comparison, title: str) -> Figure:
    """Max error [m] against wall time [s] (left) and right-hand-side evaluations (right).

    Fixed-step methods: one point per step (circles, solid); adaptive methods: one point
    per relative tolerance (squares, dashed). The wall time compared like for like is that
    of stepping one step at a time (``loop_times``: scipy's solvers do, and so does a
    fixed-step method's ``engine="loop"``), filled; a fixed-step method's fast path
    (``log2(N)`` products of its one-step map, what ``run`` does) is drawn too, hollow on a
    dotted line, and the axis label says which is which.
    """
    fig = new_figure(title, comparison_subtitle(c, "Work-precision"))
    time_ax, eval_ax = fig.subplots(1, 2, sharey=True)
    handles = []
    for m in c.methods:
        color = method_color(m.name)
        style = {**(FIXED if m.stepping == "fixed" else ADAPTIVE), **MARKER}
        ok = np.isfinite(m.errors) & (m.evaluations >= 0)
        errors = positive_or_nan(m.errors[ok])
        time_ax.plot(m.loop_times[ok], errors, color=color, mec=darker(color), **style)
        if m.stepping == "fixed" and m.run.nonlinear is None:
            time_ax.plot(
                m.times[ok], errors, color=color, mec=color, marker=style["marker"], **FAST_PATH
            )
        eval_ax.plot(
            np.maximum(m.evaluations[ok], 1), errors, color=color, mec=darker(color), **style
        )
        sweep = (
            f"steps {_span(m.steps, 's')}"
            if m.stepping == "fixed"
            else f"rtol {m.rtols[0]:.0e} ... {m.rtols[-1]:.0e}"
        )
        handles.append(
            Line2D([], [], color=color, mec=darker(color), label=f"{m.name} ({sweep})", **style)
        )
    for ax in (time_ax, eval_ax):
        ax.set_xscale("log")
        ax.set_yscale("log")
    log_limits(time_ax, [m.errors for m in c.methods], top=OFF_SCALE_FACTOR * c.scale)
    pinned = False
    for m in c.methods:
        ok = np.isfinite(m.loop_times) & (m.evaluations >= 0)
        for ax, x in ((time_ax, m.loop_times[ok]), (eval_ax, m.evaluations[ok])):
            pinned |= _off_scale(ax, x, m.errors[ok], method_color(m.name))
    if pinned:
        handles.append(_off_scale_entry())
    style_axes(
        time_ax,
        "wall time [s]  (filled: step by step; hollow: fast path)",
        r"max error $\max\,|x - x_{exact}|$ [m]",
    )
    style_axes(eval_ax, "right-hand-side (force) evaluations [-]", "")
    for ax in (time_ax, eval_ax):
        ax.grid(True, which="minor", axis="x", color="0.94", linewidth=0.5)
    eval_ax.tick_params(labelleft=True)
    add_note(
        time_ax,
        "filled: every method stepping one step at a time, like for like (a fixed-step loop\n"
        f"timed over at most {LOOP_TIMING_STEPS} steps, scaled to the run); hollow: a fixed-step "
        "method's\nfast path, log2(N) products of its one-step map; best of "
        f"{c.repeats}, reference not timed",
    )
    add_note(eval_ax, f"all initial states; adaptive: tolerance sweep at atol {c.atol:.0e}")
    handles += [
        Line2D([], [], color="0.35", label="fixed step: one point per step", **{**FIXED, **MARKER}),
        Line2D(
            [], [], color="0.35", label="adaptive: one point per rtol", **{**ADAPTIVE, **MARKER}
        ),
    ]
    if any(m.stepping == "fixed" and m.run.nonlinear is None for m in c.methods):
        handles.append(
            Line2D(
                [],
                [],
                color="0.35",
                mec="0.35",
                marker="o",
                label="fixed step, fast path",
                **FAST_PATH,
            )
        )
    add_legend(eval_ax, handles)
    return fig
