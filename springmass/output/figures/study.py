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
    DOTTED,
    EXACT,
    NEUTRAL,
    RATIO_LABEL,
    SEPARATOR,
    add_legend,
    add_note,
    darker,
    dof_color,
    fmt_count,
    fmt_number,
    new_figure,
    panels,
    sequence_colors,
    spread_indices,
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
from .time import draw_envelope, thin_curve

if TYPE_CHECKING:
    from ...results import TimeSeries

__all__ = [
    "amplitude_family_figure",
    "displacement_family_figure",
    "phase_family_figure",
    "small_multiples",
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
#: A time-domain family whose members' amplitudes differ by more than this factor is drawn
#: one panel per member (at most MAX_MEMBER_PANELS): on one axis the small ones are flat.
AMPLITUDE_SPREAD = 10.0
MAX_MEMBER_PANELS = 8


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


def _amplitude_spread(runs, shown: int) -> tuple[float, float]:
    """The smallest and largest member amplitude [m]: ``max |x|`` of the first initial state
    over time and the first ``shown`` DOFs."""
    peaks = [float(np.max(np.abs(ts.x[0, :, :shown]), initial=0.0)) for ts in runs]
    return min(peaks), max(peaks)


def small_multiples(runs, shown: int) -> bool:
    """Whether a time-domain family is drawn one panel per member: when the members'
    amplitudes differ by more than :data:`AMPLITUDE_SPREAD` (a shared axis would flatten the
    smaller ones), or one member stays at rest while another moves."""
    lo, hi = _amplitude_spread(runs, shown)
    return len(runs) > 1 and hi > AMPLITUDE_SPREAD * lo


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
        One panel per DOF (the first :data:`MAX_FAMILY_PANELS`), each member's curve in its
        colour; or, when the members' amplitudes differ by more than
        :data:`AMPLITUDE_SPREAD` (:func:`small_multiples`), one panel per member (at most
        :data:`MAX_MEMBER_PANELS`, evenly spread), each on its own scale with the exact
        envelope where one is known (:mod:`.envelopes`). Each member's numerical solution
        is solid, its exact solution dashed on top only where the two differ by more than
        :data:`VISIBLE_ERROR` of its amplitude.
    """
    n = _check_members(members, lambda ts: ts.n_dof)
    runs = [ts for _, ts in members]
    parts = [fmt_count(len(members), "member"), "; ".join(dict.fromkeys(map(method_text, runs)))]
    if any(ts.integrator != "exact" for ts in runs):
        parts.append(error_text(max(ts.max_error for ts in runs)) + " (largest of the members)")
    if any(ts.n_initial > 1 for ts in runs):
        parts.append("first initial state of each member")
    dashed = [_visibly_wrong(ts) for ts in runs]
    shown = min(n, MAX_FAMILY_PANELS)
    if small_multiples(runs, shown):
        return _member_panels(members, title, varied, parts, dashed, n)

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


def _member_panels(members, title: str, varied: str, parts, dashed, n: int) -> Figure:
    """One panel per member (the small multiples of :func:`displacement_family_figure`)."""
    runs = [ts for _, ts in members]
    shown = min(n, MAX_FAMILY_PANELS)
    lo, hi = _amplitude_spread(runs, shown)
    picked = spread_indices(len(members), MAX_MEMBER_PANELS)
    parts = [
        *parts,
        f"one panel per member, each on its own scale: amplitudes {fmt_number(lo, 3)} to "
        f"{fmt_number(hi, 3)} m differ by more than {AMPLITUDE_SPREAD:g}x",
    ]
    if picked.size < len(members):
        parts.append(f"{picked.size} of {len(members)} members shown")
    if shown < n:
        parts.append(f"DOF 1 to {shown} of {n} shown")
    fig = new_figure(title, SEPARATOR.join(parts))
    axes, bottom, legend_ax = panels(fig, picked.size, sharex=True)
    colors = sequence_colors(len(members))
    enveloped = False
    for ax, is_bottom, m in zip(axes, bottom, picked):
        (label, ts), wrong = members[m], dashed[m]
        for j in range(shown):
            color = colors[m] if n == 1 else dof_color(j)
            ax.plot(*thin_curve(ts.t, ts.x[0, :, j]), color=color, lw=FAMILY_LW, zorder=3)
            if wrong:
                ax.plot(
                    *thin_curve(ts.t, ts.x_exact[0, :, j]), color=darker(color), zorder=4, **EXACT
                )
        enveloped |= draw_envelope(ax, ts, 0, darker(colors[m]))
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
        quantity = "x" if n == 1 else "x_j"
        style_axes(ax, "time t [s]" if is_bottom else None, f"displacement {quantity} [m]")
        add_note(ax, label)
    axes[0].set_xlim(min(ts.t[0] for ts in runs), max(ts.t[-1] for ts in runs))
    if n == 1:
        entries = [Line2D([], [], color=colors[m], lw=3.0, label=members[m][0]) for m in picked]
    else:
        entries = [
            Line2D([], [], color=dof_color(j), lw=3.0, label=f"DOF {j + 1}") for j in range(shown)
        ]
    if enveloped:
        entries.append(Line2D([], [], color=NEUTRAL, label="exact envelope ±A(t)", **DOTTED))
    if any(dashed):
        entries.append(
            Line2D([], [], color=NEUTRAL, label="exact (where visibly different)", **EXACT)
        )
    add_legend(legend_ax, entries, title=varied)
    return fig
