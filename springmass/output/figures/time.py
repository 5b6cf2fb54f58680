"""Figures of one time run: displacement and phase portrait per DOF, energy against time.

One panel per DOF (at most :data:`MAX_PANELS`, evenly spread), one colour per initial
state (at most :data:`MAX_STATES`) or, for one state, per DOF. The run's subtitle (method,
step, error, forcing and regime) is made here and reused by the study and compare figures.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..decimate import decimate
from .envelopes import envelope
from .run_text import error_text, forcing_and_regime, method_text, reference_label
from .style import (
    DOTTED,
    EXACT,
    NEUTRAL,
    NUMERIC,
    SEPARATOR,
    add_legend,
    add_note,
    darker,
    dof_color,
    fmt_vector,
    new_figure,
    panels,
    sequence_colors,
    spread_indices,
    style_axes,
    subscript,
)

if TYPE_CHECKING:
    from ...results import TimeSeries

__all__ = [
    "displacement_figure",
    "draw_envelope",
    "energy_figure",
    "phase_figure",
    "thin_curve",
]

#: Most DOF panels and initial states in one figure; beyond that an even spread.
MAX_PANELS, MAX_STATES = 6, 8
#: Longest series a time figure draws point for point (fast, and the shipped figures stay
#: as they were); a longer one is drawn from a min-max decimated copy (:func:`thin_curve`).
MAX_DRAWN_POINTS = 50_000
#: A time panel spans at least this share of the run's largest value on each side of its
#: middle, so that rounding (1e-15 of the motion) is drawn as the flat line it is.
MIN_RELATIVE_SPAN = 1e-9


def _run_subtitle(ts: TimeSeries, extra: tuple[str, ...] = (), ground=None, applied=None) -> str:
    """Method, step, error against the exact solution, forcing and regime of a run (the
    ground's motion and ``forcing:``'s load for a base-excited one, see
    :func:`~.run_text.forcing_and_regime`)."""
    parts = [method_text(ts)]
    if ts.integrator != "exact":
        parts.append(error_text(ts.max_error))
    return SEPARATOR.join(parts + forcing_and_regime(ts, ground, applied) + list(extra))


def _time_layout(ts: TimeSeries, chosen=None) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """The initial states and DOFs a time figure shows (the ``chosen`` DOFs, 1-based, when
    given: ``plots.dofs``), and a note when some are left out."""
    states, dofs = spread_indices(ts.n_initial, MAX_STATES), spread_indices(ts.n_dof, MAX_PANELS)
    if chosen is not None:
        dofs = np.asarray(chosen, dtype=int)[spread_indices(len(chosen), MAX_PANELS)] - 1
    notes = []
    if dofs.size < ts.n_dof:
        notes.append(f"DOF {', '.join(str(j + 1) for j in dofs)} of {ts.n_dof}")
    if states.size < ts.n_initial:
        notes.append(f"{states.size} of {ts.n_initial} initial states")
    return states, dofs, tuple(notes)


def thin_curve(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The points of the curve ``(x, y)`` a figure draws: all of them up to
    :data:`MAX_DRAWN_POINTS`, else those :func:`~springmass.output.decimate.decimate` keeps
    of both coordinates, so that every extreme of each (the envelope a reader sees) is the
    true one."""
    if len(x) <= MAX_DRAWN_POINTS:
        return x, y
    index = decimate(len(x), np.column_stack((x, y)))
    return x[index], y[index]


def _numeric_and_exact(ax, ts: TimeSeries, x, y, x_exact, y_exact, color) -> None:
    """A numerical curve (wide, pale) with the exact one (dashed, darker) on top of it."""
    if ts.integrator != "exact":
        ax.plot(*thin_curve(x, y), color=color, zorder=2, **NUMERIC)
    ax.plot(*thin_curve(x_exact, y_exact), color=darker(color), zorder=3, **EXACT)


def _time_legend(ax, ts: TimeSeries, states: np.ndarray, color, extra: tuple = ()) -> None:
    """Line styles (numerical, exact, ``extra``) and, for several states, their colours.

    ``color`` draws the style entries: the colour of the only curve, else neutral.
    """
    handles = []
    if ts.integrator != "exact":
        handles.append(Line2D([], [], color=color, label=ts.integrator, **NUMERIC))
    handles.append(Line2D([], [], color=darker(color), label=reference_label(ts), **EXACT))
    handles += list(extra)
    if ts.n_initial > 1:
        for i, c in zip(states, sequence_colors(states.size)):
            x0, v0 = ts.x_exact[i, 0], ts.v_exact[i, 0]  # the initial state, never nan
            label = f"x₀ = {fmt_vector(x0, 'm')},  v₀ = {fmt_vector(v0, 'm/s')}"
            handles.append(Line2D([], [], color=c, lw=3.0, label=label))
    add_legend(ax, handles)


def draw_envelope(ax, ts: TimeSeries, i: int, color) -> bool:
    """``+/- A(t)`` dotted in ``color``, the exact envelope of initial state ``i`` of a 1-DOF
    run where one is known (:func:`~.envelopes.envelope`); whether there was one."""
    found = envelope(ts, i)
    if found is not None:
        ax.plot(*thin_curve(ts.t, found[0]), color=color, zorder=1, **DOTTED)
        ax.plot(*thin_curve(ts.t, -found[0]), color=color, zorder=1, **DOTTED)
    return found is not None


def _dof_figure(
    ts: TimeSeries,
    title: str,
    labels,
    draw,
    share_time: bool,
    chosen=None,
    ground=None,
    applied=None,
):
    """One panel per shown DOF, one colour per shown initial state.

    ``draw(ax, i, j, color)`` adds initial state ``i`` to the panel of DOF ``j``;
    ``labels(j, bottom)`` gives that panel's axis labels (``bottom``: lowest of its column).
    Returns the figure, its axes, the legend's axes, the shown states and the colour of the
    legend's style entries.
    """
    states, dofs, notes = _time_layout(ts, chosen)
    fig = new_figure(title, _run_subtitle(ts, notes, ground, applied))
    axes, bottom, legend_ax = panels(fig, dofs.size, sharex=share_time)
    for ax, j, is_bottom in zip(axes, dofs, bottom):
        colors = [dof_color(j)] if ts.n_initial == 1 else sequence_colors(states.size)
        for i, color in zip(states, colors):
            draw(ax, i, j, color)
        style_axes(ax, *labels(j, is_bottom))
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
        if ts.n_dof > 1:
            add_note(ax, f"DOF {j + 1}")
    color = dof_color(0) if ts.n_initial == 1 and ts.n_dof == 1 else NEUTRAL
    return fig, axes, legend_ax, states, color


def _floor_span(axes, which: str, values) -> None:
    """Widen each axis ``which`` ('x' or 'y') of ``axes`` to span at least
    :data:`MIN_RELATIVE_SPAN` of the largest finite ``|values|`` each side of its middle."""
    finite = np.abs(np.asarray(values, dtype=float))
    finite = finite[np.isfinite(finite)]
    if finite.size == 0 or finite.max() == 0:
        return
    half = MIN_RELATIVE_SPAN * float(finite.max())
    for ax in axes:
        lo, hi = ax.get_ylim() if which == "y" else ax.get_xlim()
        if hi - lo < 2 * half:
            middle = 0.5 * (lo + hi)
            limits = (middle - half, middle + half)
            ax.set_ylim(*limits) if which == "y" else ax.set_xlim(*limits)


def displacement_figure(
    ts: TimeSeries,
    title: str,
    relative: bool = False,
    dofs: tuple[int, ...] | None = None,
    ground=None,
    applied=None,
) -> Figure:
    """Displacement against time: numerical solid, exact dashed, exact envelope dotted.

    Parameters
    ----------
    ts : TimeSeries
        The run: one panel per DOF (at most :data:`MAX_PANELS`, evenly spread), one colour
        per initial state (at most :data:`MAX_STATES`) or, for one state, per DOF.
    title : str
        Scenario title; the subtitle gives the method, step and largest error [m].
    relative : bool
        Whether the states are relative to a moving ground (``base:``): the axes say so.
    dofs : tuple of int, optional
        The DOFs (1-based) to draw (``plots.dofs``); default an even spread of all.
    ground, applied : BaseExcitation, load or None, optional
        ``base:`` and ``forcing:``'s own load, named in the subtitle in place of the
        ground's equivalent load (:func:`~.run_text.forcing_and_regime`).

    Returns
    -------
    matplotlib.figure.Figure
        A 1-DOF run with an exact envelope (free underdamped decay, undamped beats or
        resonance from rest: :mod:`.envelopes`) also shows ``+/- A(t)``, dotted.
    """

    def draw(ax, i, j, color):
        _numeric_and_exact(ax, ts, ts.t, ts.x[i, :, j], ts.t, ts.x_exact[i, :, j], color)
        draw_envelope(ax, ts, i, color)

    def labels(j, bottom):
        name = "x" if ts.n_dof == 1 else f"x{subscript(j + 1)}"
        quantity = f"{name} − y" if relative else name  # y: the ground's displacement
        return ("time t [s]" if bottom else None), f"displacement {quantity} [m]"

    fig, axes, legend_ax, states, color = _dof_figure(
        ts, title, labels, draw, True, dofs, ground, applied
    )
    axes[0].set_xlim(ts.t[0], ts.t[-1])
    _floor_span(axes, "y", (ts.x, ts.x_exact))
    extra = ()
    first = envelope(ts, 0)
    if first is not None:
        extra = (Line2D([], [], color=color, label=first[1], **DOTTED),)
    _time_legend(legend_ax, ts, states, color, extra)
    return fig


def phase_figure(
    ts: TimeSeries,
    title: str,
    relative: bool = False,
    dofs: tuple[int, ...] | None = None,
    ground=None,
    applied=None,
) -> Figure:
    """Phase portrait: velocity against displacement, exact dashed, start point marked.

    Parameters
    ----------
    ts : TimeSeries
        The run: one panel per DOF, colours as in :func:`displacement_figure`.
    title : str
        Scenario title.
    relative : bool
        Whether the states are relative to a moving ground (``base:``): the axes say so.
    dofs : tuple of int, optional
        The DOFs (1-based) to draw (``plots.dofs``); default an even spread of all.
    ground, applied : BaseExcitation, load or None, optional
        ``base:`` and ``forcing:``'s own load, named in the subtitle in place of the
        ground's equivalent load (:func:`~.run_text.forcing_and_regime`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    start = dict(ls="none", marker="o", ms=11, mec="k", mew=1.5)

    def draw(ax, i, j, color):
        _numeric_and_exact(
            ax, ts, ts.x[i, :, j], ts.v[i, :, j], ts.x_exact[i, :, j], ts.v_exact[i, :, j], color
        )
        ax.plot(ts.x_exact[i, 0, j], ts.v_exact[i, 0, j], mfc=color, zorder=4, **start)

    def labels(j, bottom):
        x, v = ("x", "v") if ts.n_dof == 1 else (f"x{subscript(j + 1)}", f"v{subscript(j + 1)}")
        if relative:
            return f"displacement {x} − y [m]", f"velocity {v} − y′ [m/s]"
        return f"displacement {x} [m]", f"velocity {v} [m/s]"

    fig, axes, legend_ax, states, color = _dof_figure(
        ts, title, labels, draw, False, dofs, ground, applied
    )
    for ax in axes:
        ax.axvline(0.0, color="0.5", lw=0.8, zorder=1)
    _floor_span(axes, "x", (ts.x, ts.x_exact))
    _floor_span(axes, "y", (ts.v, ts.v_exact))
    marker = Line2D([], [], mfc=color, label="start (x₀, v₀)", **start)
    _time_legend(legend_ax, ts, states, color, (marker,))
    return fig


def energy_figure(ts: TimeSeries, title: str, ground=None, applied=None) -> Figure:
    """Mechanical energy ``(v'Mv + x'Kx)/2`` [J] against time, numerical and exact.

    A second panel shows the relative energy error ``(E - E_exact) / max E_exact`` of each
    initial state: its magnitude on a log scale when it keeps one sign (a drift), else
    signed on a linear scale. The exact method (no error) has only the first panel.

    Parameters
    ----------
    ts : TimeSeries
    title : str
        Scenario title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    states, _, notes = _time_layout(ts)
    fig = new_figure(title, _run_subtitle(ts, notes, ground, applied))
    numeric = ts.integrator != "exact"
    axes = np.atleast_1d(
        fig.subplots(2 if numeric else 1, 1, sharex=True, height_ratios=[3, 2] if numeric else None)
    )
    colors = sequence_colors(states.size)
    energy, exact = ts.energy[states], ts.energy_exact[states]
    ax = axes[0]
    for row, row_exact, color in zip(energy, exact, colors):
        _numeric_and_exact(ax, ts, ts.t, row, ts.t, row_exact, color)
    top = max(float(np.max(energy)), float(np.max(exact)))
    ax.set_xlim(ts.t[0], ts.t[-1])
    ax.set_ylim(0.0, 1.08 * top if top > 0 else 1.0)
    ax.ticklabel_format(axis="y", useOffset=False)
    style_axes(ax, None if numeric else "time t [s]", "mechanical energy E [J]")
    stored = "" if ts.nonlinear is None else " + energy of the nonlinear springs and stops"
    add_note(ax, "E = (vᵀMv + xᵀKx) / 2" + stored)
    if numeric:
        _energy_error_panel(axes[1], ts.t, energy, exact, colors)
    _time_legend(ax, ts, states, colors[0] if ts.n_initial == 1 else NEUTRAL)
    return fig


def _bounded_log_axis(ax, values: np.ndarray) -> None:
    """Fix the limits and decade ticks of a log axis whose ``values`` reach past 1e200.

    matplotlib's own margins and decade stride then run past the largest double, and a
    tick at ``inf`` ends the drawing in an OverflowError (a diverging run's energy drift).
    """
    finite = np.abs(values[np.isfinite(values) & (values != 0)])
    if not finite.size or finite.max() <= 1e200:
        return
    from matplotlib.ticker import FixedLocator, NullLocator

    low, high = np.floor(np.log10(finite.min())), np.ceil(np.log10(finite.max()))
    stride = max(1, int(np.ceil((high - low) / 8)))
    ax.set_ylim(10.0**low, min(10.0 ** min(high, 308.0), np.finfo(float).max))
    ax.yaxis.set_major_locator(FixedLocator(10.0 ** np.arange(low, min(high, 308.0) + 1, stride)))
    ax.yaxis.set_minor_locator(NullLocator())


def _energy_error_panel(ax, t, energy: np.ndarray, exact: np.ndarray, colors: list) -> None:
    """Relative energy error of each initial state (rows of ``energy``) against time."""
    scale = np.max(np.abs(exact), axis=1, keepdims=True)
    relative = (energy - exact) / np.where(scale > 0, scale, 1.0)
    nonzero = relative[relative != 0]
    if nonzero.size and (np.all(nonzero > 0) or np.all(nonzero < 0)):
        sign = 1.0 if nonzero[0] > 0 else -1.0
        relative = np.where(relative != 0, sign * relative, np.nan)
        ax.set_yscale("log")
        _bounded_log_axis(ax, relative)
        verb = "gains" if sign > 0 else "loses"
        add_note(ax, f"|E − E_exact| / max E_exact: the numerical solution {verb} energy")
        ylabel = "relative energy drift [-]"
    else:
        add_note(ax, "(E − E_exact) / max E_exact")
        ylabel = "relative energy error [-]"
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useMathText=False)
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
    for row, color in zip(relative, colors):
        ax.plot(*thin_curve(t, row), color=color, lw=2.2)
    style_axes(ax, "time t [s]", ylabel)
