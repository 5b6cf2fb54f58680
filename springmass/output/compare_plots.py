"""Figures of ``springmass compare``: a :class:`springmass.comparison.Comparison` drawn five ways.

Same layout and style as :mod:`.plots` (its figure, axes and legend helpers are reused):
every method has one colour in every figure (:func:`method_color`), fixed-step methods are
drawn with circles and solid lines, adaptive ones with squares and dashed lines, and the
exact solution is dashed in a darker shade.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import NullFormatter
from matplotlib.transforms import blended_transform_factory

from ..comparison import (
    DEFAULT_INTEGRATORS,
    ROUNDING_FLOOR,
    Comparison,
    MethodResult,
    error_history,
    relative_energy_error,
)
from ..integrators import INTEGRATORS
from .plots import (
    DOF_PALETTE,
    EXACT,
    NUMERIC,
    SEPARATOR,
    _darker,
    _forcing_and_regime,
    _g,
    _legend,
    _new_figure,
    _note,
    _panels,
    _style,
)

__all__ = [
    "convergence_figure",
    "energy_drift_figure",
    "error_figure",
    "method_color",
    "trajectories_figure",
    "work_precision_figure",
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
OFF_SCALE = dict(ls="none", marker="^", ms=11, mew=1.2)


def method_color(name: str) -> str:
    """The colour of method ``name`` in every comparison figure."""
    return _PALETTE[_ORDER.index(name) % len(_PALETTE)]


def _span(values, unit: str = "") -> str:
    """``0.08 ... 0.0025 s``: the first and last of a sweep."""
    values = np.asarray(values, dtype=float)
    end = f" {unit}" if unit else ""
    return (
        f"{_g(values[0], 3)}{end}"
        if values.size == 1
        else f"{_g(values[0], 3)} ... {_g(values[-1], 3)}{end}"
    )


def _subtitle(c: Comparison, topic: str) -> str:
    """``topic | forcing | regime | duration, initial states``."""
    run = c.methods[0].run
    parts = [topic, *_forcing_and_regime(run)]
    states = "" if run.n_initial == 1 else f", {run.n_initial} initial states"
    parts.append(f"{_g(float(run.t[-1]))} s{states}")
    return SEPARATOR.join(parts)


def _setting(c: Comparison, m: MethodResult) -> str:
    """How the method's trajectory was run: ``step 0.01 s`` or ``rtol 1e-09``."""
    return f"step {_g(c.step)} s" if m.stepping == "fixed" else f"rtol {c.rtol:.0e}"


def _positive(values: np.ndarray) -> np.ndarray:
    """``values`` with zeros and non-finite entries as ``nan`` (gaps on a log axis)."""
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values) & (values > 0), values, np.nan)


def _log_limits(ax, arrays, top: float = np.inf, decades: float = 16.0) -> None:
    """Log y-limits around every finite positive value, at most ``top`` and at most
    ``decades`` below the highest value shown."""
    finite = np.concatenate([np.ravel(_positive(a)) for a in arrays] + [np.empty(0)])
    finite = finite[np.isfinite(finite)]
    if finite.size:
        hi = min(float(finite.max()), top)
        lo = min(max(float(finite.min()), hi * 10.0**-decades), hi / 10.0)
        ax.set_ylim(lo / 3.0, hi * 3.0)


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
            **{**OFF_SCALE, "mfc": color, "mec": _darker(color)},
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


# --- trajectories ---------------------------------------------------------------------------


def trajectories_figure(c: Comparison, title: str) -> Figure:
    """Each method's displacement (one panel each) over the exact solution, dashed.

    DOF 1 of the first initial state, at the scenario's step (adaptive methods at the
    scenario's ``rtol``); each panel's note gives the method's largest error [m].
    """
    run0 = c.methods[0].run
    shown = "" if run0.n_dof == 1 and run0.n_initial == 1 else "DOF 1, initial state 1"
    fig = _new_figure(
        title,
        _subtitle(c, "Trajectories against the exact solution" + (f" ({shown})" if shown else "")),
    )
    axes, bottom, legend_ax = _panels(fig, len(c.methods), sharex=True)
    limit = 1.1 * max(float(np.max(np.abs(m.run.x_exact[0, :, 0]))) for m in c.methods)
    handles = []
    for ax, is_bottom, m in zip(axes, bottom, c.methods):
        color = method_color(m.name)
        ts = m.run
        ax.plot(ts.t, ts.x[0, :, 0], color=color, zorder=2, **NUMERIC)
        ax.plot(ts.t, ts.x_exact[0, :, 0], color=_darker(color, 0.6), zorder=3, **EXACT)
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
        finite = np.abs(ts.x[0, :, 0])
        top = max(limit, min(float(np.nanmax(finite)) * 1.1, 3 * limit))
        ax.set_ylim(-top, top)
        _style(ax, "time t [s]" if is_bottom else None, "x [m]")
        _note(
            ax, f"{m.name} ({_setting(c, m)}):  max $|x - x_{{exact}}|$ = {m.run.max_error:.2e} m"
        )
        handles.append(Line2D([], [], color=color, label=f"{m.name}, {_setting(c, m)}", **NUMERIC))
    axes[0].set_xlim(run0.t[0], run0.t[-1])
    handles.append(Line2D([], [], color="0.25", label="exact (matrix exponential)", **EXACT))
    _legend(legend_ax, handles)
    return fig


# --- error against time --------------------------------------------------------------------


def error_figure(c: Comparison, title: str) -> Figure:
    """``max |x - x_exact|`` [m] against time, log scale, one line per method."""
    fig = _new_figure(title, _subtitle(c, "Error against time"))
    ax = fig.subplots()
    handles = []
    histories = []
    for m in c.methods:
        error = _positive(error_history(m.run))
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
    _log_limits(ax, histories, top=OFF_SCALE_FACTOR * c.scale)
    ax.set_xlim(c.methods[0].run.t[0], c.methods[0].run.t[-1])
    _style(ax, "time t [s]", r"error $\max\,|x - x_{exact}|$ [m]")
    _note(
        ax,
        "largest over DOFs and initial states at each time; fixed-step methods at the "
        f"scenario's step {_g(c.step)} s, adaptive ones (dashed) at rtol {c.rtol:.0e}, "
        f"atol {c.atol:.0e}",
    )
    _legend(ax, handles)
    return fig


# --- convergence ---------------------------------------------------------------------------


def convergence_figure(c: Comparison, title: str) -> Figure:
    """Max error [m] against step [s], log-log, with each fixed-step method's fitted order.

    Filled markers entered the fit, hollow ones did not (rounding floor, diverged or no
    accuracy left); the dashed line is the fit. Adaptive methods have no step and are
    named in a note: their tolerance sweep is in :func:`work_precision_figure`.
    """
    fig = _new_figure(title, _subtitle(c, "Convergence: max error against step size"))
    ax = fig.subplots()
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(c.steps.min() / 1.4, c.steps.max() * 1.4)
    ax.set_xticks(c.steps, labels=[_g(h, 3) for h in c.steps])
    ax.xaxis.set_minor_formatter(NullFormatter())
    fixed = [m for m in c.methods if m.stepping == "fixed"]
    adaptive = [m.name for m in c.methods if m.stepping != "fixed"]
    handles = []
    for m in fixed:
        color = method_color(m.name)
        errors = _positive(m.errors)
        used = np.array(m.fit.used)
        ax.plot(
            m.steps[used],
            errors[used],
            ls="none",
            marker="o",
            ms=10,
            color=color,
            mec=_darker(color),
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
            ax.plot(h, line, color=_darker(color), lw=1.6, ls="--", zorder=3)
            count = int(used.sum())
            points = "" if count == used.size else f", from {count} of {used.size} steps"
            label = f"{m.name}: fitted order {m.fit.order:.2f}{expected}{points}"
        handles.append(
            Line2D([], [], color=color, marker="o", ms=10, mec=_darker(color), lw=1.6, label=label)
        )
    floor = ROUNDING_FLOOR * c.scale
    values = [m.errors for m in fixed]
    lowest = np.nanmin(np.concatenate([_positive(e) for e in values] + [[np.inf]]))
    near_floor = lowest < 10 * floor  # draw the floor only when a point comes near it
    _log_limits(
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
        Line2D([], [], color="0.35", lw=1.5, ls=":", label=f"scenario step {_g(c.step)} s")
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
    _style(ax, "step size h [s]", r"max error $\max\,|x - x_{exact}|$ [m]")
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
    _note(ax, note)
    _legend(ax, handles)
    return fig


# --- energy --------------------------------------------------------------------------------


def energy_drift_figure(c: Comparison, title: str) -> Figure:
    """Relative energy error against time, magnitude on a log scale.

    ``|E - E0| / E0`` for undamped free vibration (symplectic methods stay bounded, Euler
    grows); otherwise ``|E - E_exact| / max E_exact``. The worst initial state at each time.
    """
    free = c.undamped_free
    fig = _new_figure(
        title, _subtitle(c, "Energy drift" if free else "Energy error against the exact solution")
    )
    ax = fig.subplots()
    handles, curves = [], []
    for m in c.methods:
        relative = relative_energy_error(m.run)  # (m, k)
        worst = np.argmax(np.abs(relative), axis=0)
        signed = relative[worst, np.arange(relative.shape[1])]
        magnitude = _positive(np.abs(signed))
        curves.append(magnitude)
        style = FIXED if m.stepping == "fixed" else ADAPTIVE
        peak = float(np.max(np.abs(signed)))
        label = f"{m.name}: max {peak:.1e}, at the end {signed[-1]:+.1e}"
        handles += ax.plot(
            m.run.t, magnitude, color=method_color(m.name), lw=2.2, ls=style["ls"], label=label
        )
    ax.set_yscale("log")
    _log_limits(ax, curves, top=OFF_SCALE_FACTOR)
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
    _style(ax, "time t [s]", ylabel)
    _note(ax, note + f"; at the scenario's step {_g(c.step)} s (adaptive: rtol {c.rtol:.0e})")
    _legend(ax, handles)
    return fig


# --- work-precision ------------------------------------------------------------------------


def work_precision_figure(c: Comparison, title: str) -> Figure:
    """Max error [m] against wall time [s] (left) and right-hand-side evaluations (right).

    Fixed-step methods: one point per step (circles, solid); adaptive methods: one point
    per relative tolerance (squares, dashed).
    """
    fig = _new_figure(title, _subtitle(c, "Work-precision"))
    time_ax, eval_ax = fig.subplots(1, 2, sharey=True)
    handles = []
    for m in c.methods:
        color = method_color(m.name)
        style = {**(FIXED if m.stepping == "fixed" else ADAPTIVE), **MARKER}
        ok = np.isfinite(m.errors) & (m.evaluations >= 0)
        errors = _positive(m.errors[ok])
        time_ax.plot(m.times[ok], errors, color=color, mec=_darker(color), **style)
        eval_ax.plot(
            np.maximum(m.evaluations[ok], 1), errors, color=color, mec=_darker(color), **style
        )
        sweep = (
            f"steps {_span(m.steps, 's')}"
            if m.stepping == "fixed"
            else f"rtol {m.rtols[0]:.0e} ... {m.rtols[-1]:.0e}"
        )
        handles.append(
            Line2D([], [], color=color, mec=_darker(color), label=f"{m.name} ({sweep})", **style)
        )
    for ax in (time_ax, eval_ax):
        ax.set_xscale("log")
        ax.set_yscale("log")
    _log_limits(time_ax, [m.errors for m in c.methods], top=OFF_SCALE_FACTOR * c.scale)
    pinned = False
    for m in c.methods:
        ok = np.isfinite(m.times) & (m.evaluations >= 0)
        for ax, x in ((time_ax, m.times[ok]), (eval_ax, m.evaluations[ok])):
            pinned |= _off_scale(ax, x, m.errors[ok], method_color(m.name))
    if pinned:
        handles.append(_off_scale_entry())
    _style(time_ax, "wall time [s]", r"max error $\max\,|x - x_{exact}|$ [m]")
    _style(eval_ax, "right-hand-side (force) evaluations [-]", "")
    for ax in (time_ax, eval_ax):
        ax.grid(True, which="minor", axis="x", color="0.94", linewidth=0.5)
    eval_ax.tick_params(labelleft=True)
    _note(
        time_ax,
        f"best of {c.repeats}, the method alone (exact reference not timed);\n"
        "fixed-step runs are log2(N) products of the one-step map",
    )
    _note(eval_ax, f"all initial states; adaptive: tolerance sweep at atol {c.atol:.0e}")
    handles += [
        Line2D([], [], color="0.35", label="fixed step: one point per step", **{**FIXED, **MARKER}),
        Line2D(
            [], [], color="0.35", label="adaptive: one point per rtol", **{**ADAPTIVE, **MARKER}
        ),
    ]
    _legend(eval_ax, handles)
    return fig
