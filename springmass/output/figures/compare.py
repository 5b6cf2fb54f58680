"""Figures of ``springmass compare``: a :class:`springmass.comparison.Comparison` drawn five ways.

Same layout and style as the other figures (:mod:`.style`; the forcing and regime of the
run as in :mod:`.time`): every method has one colour in every figure (:func:`method_color`),
fixed-step methods are drawn with circles and solid lines, adaptive ones with squares and
dashed lines, and the exact solution is dashed in a darker shade. The convergence and
work-precision figures are in :mod:`.convergence`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ...comparison import DEFAULT_INTEGRATORS, error_history, relative_energy_error
from ...integrators import INTEGRATORS
from ...results import Comparison, MethodResult
from .run_text import forcing_and_regime
from .style import (
    DOF_PALETTE,
    EXACT,
    NUMERIC,
    SEPARATOR,
    add_legend,
    add_note,
    darker,
    fmt_number,
    log_limits,
    new_figure,
    panels,
    positive_or_nan,
    style_axes,
)

__all__ = [
    "comparison_subtitle",
    "energy_drift_figure",
    "error_figure",
    "method_color",
    "method_panels",
    "trajectories_figure",
]

#: Methods in colour order: the default set first, then the rest of the registry.
_ORDER = tuple(dict.fromkeys((*DEFAULT_INTEGRATORS, *INTEGRATORS)))
#: "tab10" without its grey, which would read as the neutral / exact colour.
_PALETTE = tuple(c for c in DOF_PALETTE if c != "#7f7f7f")
FIXED = dict(marker="o", ls="-")
ADAPTIVE = dict(marker="s", ls="--")
MARKER = dict(ms=9, mew=1.5, lw=2.4)
#: Errors above this many times the motion's size are off the scale (a diverged method).
OFF_SCALE_FACTOR = 1e3


def method_color(name: str) -> str:
    """The colour of method ``name`` in every comparison figure."""
    return _PALETTE[_ORDER.index(name) % len(_PALETTE)]


def comparison_subtitle(c: Comparison, topic: str) -> str:
    """``topic | forcing | regime | duration, initial states``."""
    run = c.methods[0].run
    parts = [topic, *forcing_and_regime(run)]
    states = "" if run.n_initial == 1 else f", {run.n_initial} initial states"
    parts.append(f"{fmt_number(float(run.t[-1]))} s{states}")
    return SEPARATOR.join(parts)


def _setting(c: Comparison, m: MethodResult) -> str:
    """How the method's trajectory was run: ``step 0.01 s`` or ``rtol 1e-09``."""
    return f"step {fmt_number(c.step)} s" if m.stepping == "fixed" else f"rtol {c.rtol:.0e}"


def method_panels(fig: Figure, count: int) -> tuple[list, list, object]:
    """``count`` panels with no empty cell: one column up to three, else two columns filled
    row by row, an odd last panel spanning both. Returns the axes, whether each is in the
    bottom row (carries the time axis), and the top-right axes (which carries the legend).
    """
    if count <= 3:
        return panels(fig, count, sharex=True)
    rows = -(-count // 2)
    grid = fig.add_gridspec(rows, 2)
    axes = []
    for p in range(count):
        cell = grid[rows - 1, :] if p == count - 1 and count % 2 else grid[p // 2, p % 2]
        axes.append(fig.add_subplot(cell, sharex=axes[0] if axes else None))
    bottom = [p // 2 == rows - 1 for p in range(count)]
    return axes, bottom, axes[1]


def trajectories_figure(c: Comparison, title: str) -> Figure:
    """Each method's displacement (one panel each) over the exact solution, dashed.

    DOF 1 of the first initial state, at the scenario's step (adaptive methods at the
    scenario's ``rtol``); each panel's note gives the method's largest error [m].
    """
    run0 = c.methods[0].run
    shown = "" if run0.n_dof == 1 and run0.n_initial == 1 else "DOF 1, initial state 1"
    fig = new_figure(
        title,
        comparison_subtitle(
            c, "Trajectories against the exact solution" + (f" ({shown})" if shown else "")
        ),
    )
    axes, bottom, legend_ax = method_panels(fig, len(c.methods))
    limit = 1.1 * max(float(np.max(np.abs(m.run.x_exact[0, :, 0]))) for m in c.methods)
    handles = []
    for ax, is_bottom, m in zip(axes, bottom, c.methods):
        color = method_color(m.name)
        ts = m.run
        ax.plot(ts.t, ts.x[0, :, 0], color=color, zorder=2, **NUMERIC)
        ax.plot(ts.t, ts.x_exact[0, :, 0], color=darker(color, 0.6), zorder=3, **EXACT)
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
        finite = np.abs(ts.x[0, :, 0])
        top = max(limit, min(float(np.nanmax(finite)) * 1.1, 3 * limit))
        ax.set_ylim(-top, top)
        style_axes(ax, "time t [s]" if is_bottom else None, "x [m]")
        add_note(
            ax, f"{m.name} ({_setting(c, m)}):  max $|x - x_{{exact}}|$ = {m.run.max_error:.2e} m"
        )
        handles.append(Line2D([], [], color=color, label=f"{m.name}, {_setting(c, m)}", **NUMERIC))
    axes[0].set_xlim(run0.t[0], run0.t[-1])
    handles.append(Line2D([], [], color="0.25", label="exact (matrix exponential)", **EXACT))
    add_legend(legend_ax, handles)
    return fig


def error_figure(c: Comparison, title: str) -> Figure:
    """``max |x - x_exact|`` [m] against time, log scale, one line per method."""
    fig = new_figure(title, comparison_subtitle(c, "Error against time"))
    ax = fig.subplots()
    handles = []
    histories = []
    for m in c.methods:
        error = positive_or_nan(error_history(m.run))
        histories.append(error)
        style = FIXED if m.stepping == "fixed" else ADAPTIVE
        handles += ax.plot(
            m.run.t,
            error,
            color=method_color(m.name),
            lw=2.2,
            ls=style["ls"],
            label=f"{m.name}, {_setting(c, m)}",
        )
    ax.set_yscale("log")
    log_limits(ax, histories, top=OFF_SCALE_FACTOR * c.scale)
    ax.set_xlim(c.methods[0].run.t[0], c.methods[0].run.t[-1])
    style_axes(ax, "time t [s]", r"error $\max\,|x - x_{exact}|$ [m]")
    add_note(
        ax,
        "largest over DOFs and initial states at each time; fixed-step methods at the "
        f"scenario's step {fmt_number(c.step)} s, adaptive ones (dashed) at rtol {c.rtol:.0e}, "
        f"atol {c.atol:.0e}",
    )
    add_legend(ax, handles)
    return fig


def energy_drift_figure(c: Comparison, title: str) -> Figure:
    """Relative energy error against time, magnitude on a log scale.

    ``|E - E0| / E0`` for undamped free vibration (symplectic methods stay bounded, Euler
    grows); otherwise ``|E - E_exact| / max E_exact``. The worst initial state at each time.
    """
    free = c.undamped_free
    fig = new_figure(
        title,
        comparison_subtitle(
            c, "Energy drift" if free else "Energy error against the exact solution"
        ),
    )
    ax = fig.subplots()
    handles, curves = [], []
    for m in c.methods:
        relative = relative_energy_error(m.run)  # (m, k)
        worst = np.argmax(np.abs(relative), axis=0)
        signed = relative[worst, np.arange(relative.shape[1])]
        magnitude = positive_or_nan(np.abs(signed))
        curves.append(magnitude)
        style = FIXED if m.stepping == "fixed" else ADAPTIVE
        peak = float(np.max(np.abs(signed)))
        label = f"{m.name}: max {peak:.1e}, at the end {signed[-1]:+.1e}"
        handles += ax.plot(
            m.run.t, magnitude, color=method_color(m.name), lw=2.2, ls=style["ls"], label=label
        )
    ax.set_yscale("log")
    log_limits(ax, curves, top=OFF_SCALE_FACTOR)
    ax.set_xlim(c.methods[0].run.t[0], c.methods[0].run.t[-1])
    if free:
        ylabel = r"relative energy drift $|E - E_0|\,/\,E_0$ [-]"
        note = (
            r"$E = (v^T M v + x^T K x)/2$ is conserved by the exact motion; symplectic "
            "methods keep it bounded, forward Euler gains energy"
        )
    else:
        ylabel = r"relative energy error $|E - E_{exact}|\,/\,\max E_{exact}$ [-]"
        note = (
            r"$E = (v^T M v + x^T K x)/2$ against the exact solution's at the same time "
            "(damped or forced: E is not conserved)"
        )
    style_axes(ax, "time t [s]", ylabel)
    add_note(
        ax, note + f"; at the scenario's step {fmt_number(c.step)} s (adaptive: rtol {c.rtol:.0e})"
    )
    add_legend(ax, handles)
    return fig
