"""Figures of a parameter study (a family of members): amplitude, phase and displacement.

One panel per DOF (the first :data:`MAX_FAMILY_PANELS`), one curve per member in ordered
"viridis" shades, so that the family reads as a progression; the legend is titled by the
varied fields.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .labels import infinite_entry, mark_point, marker_entry
from .run_text import error_text, method_text
from .style import (
    EXACT,
    NEUTRAL,
    RATIO_LABEL,
    SEPARATOR,
    add_legend,
    add_note,
    darker,
    fmt_count,
    new_figure,
    panels,
    sequence_colors,
    style_axes,
)
from .sweep import (
    amplitude_limits,
    break_jumps,
    drawable,
    grid_text,
    one_reference,
    phase_axis,
    ratio_axis,
    reference_text,
    through_extrema,
)
from .time import thin_curve

if TYPE_CHECKING:
    from ...results import TimeSeries

__all__ = [
    "amplitude_family_figure",
    "displacement_family_figure",
    "phase_family_figure",
]

#: Most DOF panels of a family figure: the first ones.
MAX_FAMILY_PANELS = 4
#: Line width [pt] of each member's curve.
FAMILY_LW = 2.4
#: Small markers of each member's resonance peaks, filled in the member's colour.
FAMILY_PEAK = dict(marker="o", ms=7.5, mew=1.2)
#: The line at ratio 1 (``omega = omega_ref``).
UNIT_RATIO = dict(color="0.25", lw=1.4, ls="-.")
#: A member's exact solution is drawn (dashed) only when its error is bigger than this
#: fraction of its largest exact displacement: otherwise the curves coincide on the page.
VISIBLE_ERROR = 0.005


def _check_members(members, n_dof) -> int:
    """The common number of DOF of the members (``n_dof(result)``); raises on a mismatch."""
    if not members:
        raise ValueError("`members` must hold at least one (label, result) pair")
    counts = sorted({n_dof(result) for _, result in members})
    if len(counts) > 1:
        raise ValueError(f"every member must have the same number of DOF; got {counts}")
    return counts[0]


def _family_figure(members, title: str, parts: list[str], n: int, xlabel: str, ylabel, draw):
    """One panel per DOF (the first :data:`MAX_FAMILY_PANELS` of ``n``), one colour per member.

    ``draw(ax, j, colors)`` fills the panel of DOF ``j`` (0-based), member ``m`` in
    ``colors[m]`` (ordered "viridis" shades: the family reads as a progression);
    ``ylabel(j)`` names its y axis. ``parts`` make the subtitle. Returns the figure, its axes,
    the legend's axes and one legend entry per member.
    """
    shown = min(n, MAX_FAMILY_PANELS)
    if shown < n:
        parts = [*parts, f"DOF 1 to {shown} of {n} shown"]
    fig = new_figure(title, SEPARATOR.join(parts))
    axes, bottom, legend_ax = panels(fig, shown, sharex=True)
    colors = sequence_colors(len(members))
    for j, (ax, is_bottom) in enumerate(zip(axes, bottom)):
        draw(ax, j, colors)
        style_axes(ax, xlabel if is_bottom else None, ylabel(j))
        if n > 1:
            add_note(ax, f"DOF {j + 1}")
    entries = [
        Line2D([], [], color=c, lw=3.0, label=label) for (label, _), c in zip(members, colors)
    ]
    return fig, axes, legend_ax, entries


def _unit_ratio_line(ax) -> list:
    """A line at ratio 1 (``omega = omega_ref``) when the axis shows it; its legend entry."""
    lo, hi = ax.get_xlim()
    if not lo < 1.0 < hi:
        return []
    ax.axvline(1.0, zorder=1, **UNIT_RATIO)
    return [Line2D([], [], label=r"ratio 1: $\omega = \omega_{ref}$", **UNIT_RATIO)]


def _sweep_family(members, title: str, varied: str, quantity: str, draw, extra=list) -> Figure:
    """The frame of the amplitude and phase families: panels, ratio axis, ratio-1 line,
    legend titled ``varied``. ``quantity`` is the y label with ``{}`` for the DOF's subscript;
    ``extra()`` gives legend entries that depend on what ``draw`` drew."""
    n = _check_members(members, lambda s: np.shape(s.amplitude)[1])
    references = [float(s.reference) for _, s in members]
    ratios = [np.asarray(s.ratio, dtype=float) for _, s in members]
    lo, hi = min(r[0] for r in ratios), max(r[-1] for r in ratios)
    parts = [
        fmt_count(len(members), "member"),
        reference_text(references),
        grid_text([r.size for r in ratios], lo, hi),
    ]
    xlabel = (
        RATIO_LABEL
        if one_reference(references)
        else RATIO_LABEL.replace(" [-]", ", to each member's own reference [-]")
    )
    fig, axes, legend_ax, entries = _family_figure(
        members,
        title,
        parts,
        n,
        xlabel,
        lambda j: quantity.format("" if n == 1 else f"_{{{j + 1}}}"),
        draw,
    )
    for ax in axes:
        ratio_axis(ax, ratios)
        guide = _unit_ratio_line(ax)  # the same entry for every panel
    add_legend(legend_ax, entries + guide + list(extra()), title=varied)
    return fig


def amplitude_family_figure(members, title: str, varied: str) -> Figure:
    """Amplitude ``|X|`` [m] against the frequency ratio of every member of a parameter study.

    The classic plot of dynamic amplification for several damping ratios, generalised: one
    curve per member on a log axis, each member's resonance peaks marked.

    Parameters
    ----------
    members : list of (str, FrequencySweep)
        ``(label, sweep)`` in order, ``label`` already formatted (``"damping_ratio = 0.1"``);
        every sweep has the same number of DOF. Each is drawn against its own ``ratio``
        (the subtitle and the x label say so when the references differ).
    title : str
        Study title.
    varied : str
        The varied fields (``"system.damping_ratio"``): the legend's title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel per DOF (the first :data:`MAX_FAMILY_PANELS`); infinite amplitudes
        (undamped, exactly at a resonance) leave gaps, their peaks are triangles on the top
        edge.
    """

    def draw(ax, j, colors):
        columns = [(s.ratio, np.asarray(s.amplitude)[:, j], s.resonances) for _, s in members]
        curves = [through_extrema(*c, j + 1) for c in columns]
        lims = amplitude_limits(np.concatenate([y for _, y in curves]))
        curves = [through_extrema(*c, j + 1, lims) for c in columns]
        ax.set_yscale("log")
        ax.set_ylim(*lims)
        for (_, s), (x, y), color in zip(members, curves, colors):
            ax.plot(x, y, color=color, lw=FAMILY_LW, zorder=3)
            for p in s.resonances:
                if p.dof == j + 1:
                    mark_point(ax, p, lims, {**FAMILY_PEAK, "mfc": color, "mec": darker(color)})

    def extra():
        peaks = [p for _, s in members for p in s.resonances]
        if not peaks:
            return []
        return [marker_entry("resonance peak", FAMILY_PEAK), *infinite_entry(peaks, FAMILY_PEAK)]

    return _sweep_family(members, title, varied, "amplitude $|X{}|$ [m]", draw, extra)


def phase_family_figure(members, title: str, varied: str, wrapped: bool = False) -> Figure:
    """Phase [deg] of the response against the frequency ratio of every member of a study.

    Parameters
    ----------
    members : list of (str, FrequencySweep)
        As for :func:`amplitude_family_figure`.
    title : str
        Study title.
    varied : str
        The varied fields: the legend's title.
    wrapped : bool
        Draw the phase in [-180, 180) deg (``plots.phase: wrapped``), not unwrapped.

    Returns
    -------
    matplotlib.figure.Figure
        Each member's unwrapped phase (``phase_unwrapped``); jumps of more than
        :data:`~.sweep.PHASE_JUMP` degrees (an undamped flip) break the lines; the phase is left
        out where the amplitude is infinite or zero (it is undefined there).
    """

    key = "phase" if wrapped else "phase_unwrapped"
    phases = [np.asarray(getattr(s, key), dtype=float) for _, s in members]  # once, not per DOF

    def draw(ax, j, colors):
        drawn = []
        for (_, s), whole, color in zip(members, phases, colors):
            amplitude = np.asarray(s.amplitude, dtype=float)[:, j]
            phase = np.where(drawable(amplitude), whole[:, j], np.nan)
            ax.plot(
                *break_jumps(np.asarray(s.ratio, dtype=float), phase), color=color, lw=FAMILY_LW
            )
            drawn.append(phase)
        phase_axis(ax, 45, drawn)

    return _sweep_family(members, title, varied, r"phase $\varphi{}$ [deg]", draw)


def _visibly_wrong(ts: TimeSeries) -> bool:
    """Whether the first initial state's numerical solution leaves the exact one on the page."""
    error = float(np.max(np.abs(ts.error[0])))
    return ts.integrator != "exact" and error > VISIBLE_ERROR * float(np.max(np.abs(ts.x_exact[0])))


def displacement_family_figure(members, title: str, varied: str) -> Figure:
    """Displacement against time of every member of a parameter study (first initial state).

    Parameters
    ----------
    members : list of (str, TimeSeries)
        ``(label, run)`` in order, ``label`` already formatted; every run has the same number
        of DOF.
    title : str
        Study title; the subtitle gives the methods, steps and the largest ``max_error``.
    varied : str
        The varied fields: the legend's title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel per DOF (the first :data:`MAX_FAMILY_PANELS`); each member's numerical
        solution is solid, its exact solution dashed on top only where the two differ by more
        than :data:`VISIBLE_ERROR` of its amplitude.
    """
    n = _check_members(members, lambda ts: ts.n_dof)
    runs = [ts for _, ts in members]
    parts = [fmt_count(len(members), "member"), "; ".join(dict.fromkeys(map(method_text, runs)))]
    if any(ts.integrator != "exact" for ts in runs):
        parts.append(error_text(max(ts.max_error for ts in runs)) + " (largest of the members)")
    if any(ts.n_initial > 1 for ts in runs):
        parts.append("first initial state of each member")
    dashed = [_visibly_wrong(ts) for ts in runs]

    def draw(ax, j, colors):
        for ts, wrong, color in zip(runs, dashed, colors):
            ax.plot(*thin_curve(ts.t, ts.x[0, :, j]), color=color, lw=FAMILY_LW, zorder=3)
            if wrong:
                ax.plot(
                    *thin_curve(ts.t, ts.x_exact[0, :, j]), color=darker(color), zorder=4, **EXACT
                )

    fig, axes, legend_ax, entries = _family_figure(
        members,
        title,
        parts,
        n,
        "time t [s]",
        lambda j: f"displacement {'x' if n == 1 else f'$x_{{{j + 1}}}$'} [m]",
        draw,
    )
    axes[0].set_xlim(min(ts.t[0] for ts in runs), max(ts.t[-1] for ts in runs))
    if any(dashed):
        entries.append(
            Line2D([], [], color=NEUTRAL, label="exact (where visibly different)", **EXACT)
        )
    add_legend(legend_ax, entries, title=varied)
    return fig
