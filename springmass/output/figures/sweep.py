"""Figures of a frequency sweep: amplitude (log axis) and phase of each DOF against the
frequency ratio, natural frequencies dotted; resonance and antiresonance markers come
from :mod:`.labels`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .labels import (
    choose_labelled,
    drop_colliding,
    group_points,
    infinite_entry,
    mark_group,
    marker_entry,
)
from .style import (
    ANTIRESONANCE,
    DOF_PALETTE,
    RATIO_LABEL,
    RESONANCE,
    SEPARATOR,
    TICK_SIZE,
    add_legend,
    add_note,
    dof_color,
    fmt_count,
    fmt_number,
    new_figure,
    spread_indices,
    style_axes,
    subscript,
)

__all__ = [
    "amplitude_figure",
    "amplitude_limits",
    "break_jumps",
    "drawable",
    "grid_text",
    "one_reference",
    "phase_axis",
    "phase_response_figure",
    "ratio_axis",
    "reference_text",
    "through_extrema",
]

#: DOF entries a sweep legend lists at most (evenly spread); the rest are named by count.
MAX_LEGEND_DOFS = 10
#: Most decades of amplitude shown below the highest finite amplitude of a sweep, unless a
#: finite notch (a refined antiresonance) lies deeper: the axis then reaches down to it,
#: since the curve must be drawn through every refined extremum (only an exact zero sits on
#: the bottom edge).
MAX_DECADES = 9.0
#: A phase jump bigger than this [deg] between neighbouring frequencies breaks the line.
#: The phase drawn is unwrapped (neighbours differ by at most 180): only the sign flips of
#: an undamped response at its poles and zeros (exactly 180) reach it; a damped curve,
#: however steep on a coarse grid, is continuous and drawn whole.
PHASE_JUMP = 175.0
#: Most ticks on a phase axis.
MAX_PHASE_TICKS = 13
#: Line styles of DOF 1-10, 11-20, ... (each ten share the palette's colours), then again.
DOF_LINESTYLES = ("-", "--", "-.", ":")


def _sweep_axes(sweep, title: str, reference: float | None):
    """Figure, axes, reference [rad/s] and ratio grid shared by the two sweep figures."""
    reference = float(sweep.reference if reference is None else reference)
    ratio = np.asarray(sweep.ratio, dtype=float)
    subtitle = SEPARATOR.join(
        [
            reference_text([reference]),
            grid_text([ratio.size], ratio[0], ratio[-1]),
            f"{fmt_count(len(sweep.resonances), 'resonance')}, "
            f"{fmt_count(len(sweep.antiresonances), 'antiresonance')}",
        ]
    )
    fig = new_figure(title, subtitle)
    ax = fig.add_subplot()
    ratio_axis(ax, [ratio])
    return fig, ax, reference, ratio


def one_reference(references) -> bool:
    """Whether the references [rad/s] of several sweeps are one (to rounding)."""
    return bool(np.isclose(np.min(references), np.max(references), rtol=1e-9, atol=0.0))


def reference_text(references) -> str:
    """The reference frequency [rad/s] of the ratio, or the range of them when they differ."""
    lo, hi = float(np.min(references)), float(np.max(references))
    if one_reference(references):
        return f"reference $\\omega_{{ref}}$ = {fmt_number(lo)} rad/s"
    return (
        f"ratio to each member's own reference $\\omega_{{ref}}$ = "
        f"{fmt_number(lo)} to {fmt_number(hi)} rad/s"
    )


def grid_text(sizes, lo: float, hi: float) -> str:
    """``300 frequencies, ratio 0.01 to 3`` (``200 to 300 frequencies`` for several grids)."""
    few, many = min(sizes), max(sizes)
    count = f"{few}" if few == many else f"{few} to {many}"
    return f"{count} frequencies, ratio {fmt_number(lo, 3)} to {fmt_number(hi, 3)}"


def ratio_axis(ax, grids) -> None:
    """The ratio axis over every grid of ``grids`` (ratios, one grid per sweep).

    Logarithmic when it spans more than 100x from a ratio > 0, unless every grid is evenly
    spaced: equal steps (the classic amplification plot from ratio ~0) read best on a
    linear axis.
    """
    lo, hi = min(g[0] for g in grids), max(g[-1] for g in grids)
    even = all(np.ptp(np.diff(g)) <= 1e-6 * np.max(np.diff(g)) for g in grids if g.size > 2)
    if lo > 0 and hi / lo > 100 and not even:
        ax.set_xscale("log")
    ax.set_xlim(lo, hi)


def _dof_curve(ax, j: int, n: int, ratio: np.ndarray, values: np.ndarray, dof: int | None = None):
    """The line of column ``j`` (0-based) of ``n``, DOF ``dof`` (default ``j + 1``), in its
    colour; ``nan`` values leave gaps.

    Lower DOFs are drawn wider, so that a line that coincides with a later one still shows;
    past the ten colours of the palette, the next ten repeat them with another line style
    (:data:`DOF_LINESTYLES`), so that no two of 40 DOFs look alike.
    """
    dof = j + 1 if dof is None else dof
    width = 2.0 + 1.6 * (n - 1 - j) / max(n - 1, 1)
    style = DOF_LINESTYLES[((dof - 1) // len(DOF_PALETTE)) % len(DOF_LINESTYLES)]
    color = dof_color(dof - 1)
    return ax.plot(ratio, values, color=color, lw=width, ls=style, label=f"DOF {dof}")[0]


def _drawn(sweep, n: int) -> list[int]:
    """The columns (0-based) drawn: the sweep's ``dofs`` (1-based), when it has them."""
    dofs = getattr(sweep, "dofs", None)
    if dofs is None:
        return list(range(n))
    return (
        [int(j) for j in sweep.dof_columns]
        if hasattr(sweep, "dof_columns")
        else [int(d) - 1 for d in dofs]
    )


def _dof_number(sweep, j: int) -> int:
    """The DOF number (from 1) of column ``j`` of the sweep's response."""
    columns = getattr(sweep, "columns", None)
    return j + 1 if columns is None else int(columns[j])


def _dof_entries(handles: list) -> list:
    """The legend's DOF entries: all of them, or :data:`MAX_LEGEND_DOFS` evenly spread and
    one line naming how many more are drawn, so that a long chain's legend fits."""
    if len(handles) <= MAX_LEGEND_DOFS:
        return handles
    shown = [handles[i] for i in spread_indices(len(handles), MAX_LEGEND_DOFS)]
    more = Line2D([], [], ls="none", label=f"… {len(handles) - len(shown)} more DOFs drawn")
    return [*shown, more]


def _natural_frequency_lines(ax, natural_frequencies, reference: float) -> list:
    """Dotted lines at ``omega_i / reference`` inside the sweep, named on a top axis.

    Returns the legend entry (none when no natural frequency lies in the sweep).
    """
    if natural_frequencies is None:
        return []
    lo, hi = ax.get_xlim()
    ratios = np.asarray(natural_frequencies, dtype=float) / reference
    inside = [(i, r) for i, r in enumerate(ratios) if lo <= r <= hi]
    if not inside:
        return []
    style = dict(color="0.35", lw=1.4, ls=":")
    for _, r in inside:
        ax.axvline(r, zorder=1, **style)
    top = ax.secondary_xaxis("top")
    names = [f"ω{subscript(i + 1)}" for i, _ in inside] if len(inside) <= 12 else None
    top.set_xticks([r for _, r in inside], labels=names or [""] * len(inside))
    top.tick_params(labelsize=TICK_SIZE + 3, length=6, color="0.35")
    return [Line2D([], [], label=r"natural frequencies $\omega_i\,/\,\omega_{ref}$", **style)]


def drawable(amplitude: np.ndarray) -> np.ndarray:
    """Where an amplitude can be drawn on a log axis: finite and positive (``inf`` at an
    undamped resonance, 0 at a true zero are left out: gaps in the curve)."""
    return np.isfinite(amplitude) & (amplitude > 0)


def through_extrema(ratio, amplitude, points, dof: int, lims=None):
    """The curve ``(ratio, amplitude)`` of DOF ``dof`` (1-based) with every refined peak and
    notch of ``points`` (objects with ``dof``, ``ratio``, ``amplitude``) inserted in order of
    ratio, so that the line drawn passes through each marker: a grid steps over the top of
    a sharp peak and the bottom of a notch.

    Without ``lims`` the values that a log axis cannot show (``inf`` at a pole, 0 at a true
    zero) are ``nan``, for :func:`amplitude_limits`; with the axis limits ``lims`` they lie
    beyond the top or the bottom edge, so that the line runs off the axes there, through
    the pole's or the zero's marker on the edge.
    """
    extra = [(float(p.ratio), float(p.amplitude)) for p in points if p.dof == dof]
    x = np.concatenate([np.asarray(ratio, dtype=float), [r for r, _ in extra]])
    y = np.concatenate([np.asarray(amplitude, dtype=float), [a for _, a in extra]])
    order = np.argsort(x, kind="stable")
    x, y = x[order], y[order]
    if lims is None:
        return x, np.where(drawable(y), y, np.nan)
    lo, hi = lims
    y = np.where(np.isposinf(y), hi * 1e3, np.where(y == 0.0, lo * 1e-3, y))
    return x, np.where(drawable(y), y, np.nan)


def amplitude_limits(amplitude: np.ndarray, notches=()) -> tuple[float, float]:
    """Log-axis limits [m]: all finite positive amplitudes (within MAX_DECADES of the
    highest), every finite positive amplitude of ``notches`` (however deep) and room for
    the labels."""
    finite = amplitude[drawable(amplitude)]
    if finite.size == 0:
        return 1e-3, 1.0
    hi = float(finite.max())
    lo = max(float(finite.min()), hi * 10.0**-MAX_DECADES)
    deep = np.asarray(notches, dtype=float)
    deep = deep[drawable(deep)]
    if deep.size:
        lo = min(lo, float(deep.min()))
    span = max(np.log10(hi / lo), 1.0)
    return lo * 10.0 ** (-0.12 * span), hi * 10.0 ** (0.2 * span)


def _omitted_note(kinds, kept: set) -> str:
    """``labels on 6 of 8 peak groups (the highest that fit) ...`` when some go unlabelled."""
    omitted = []
    for resonance, labels, groups in kinds:
        count = sum(id(label) in kept for label in labels)
        if count < len(groups):
            what = "peak" if resonance else "notch"
            omitted.append(
                f"{count} of {len(groups)} {what} groups "
                f"(the {'highest' if resonance else 'deepest'} that fit)"
            )
    return f"labels on {' and '.join(omitted)}; summary.json lists every one" if omitted else ""


def amplitude_figure(
    sweep, title: str, natural_frequencies=None, reference: float | None = None
) -> Figure:
    """Amplitude ``|X|`` [m] of each DOF (of ``sweep.dofs``, if any) against the frequency
    ratio, on a log axis.

    Parameters
    ----------
    sweep : FrequencySweep
        Anything with ``ratio`` (k,), ``amplitude`` (k, n) [m] (``inf`` and 0 allowed:
        left out of the curve), ``reference`` [rad/s] and lists ``resonances`` and
        ``antiresonances`` of objects with ``dof`` (1-based), ``ratio`` and ``amplitude``.
    title : str
        Scenario title.
    natural_frequencies : array_like, optional
        Undamped natural frequencies [rad/s], drawn dotted at ``omega_i / reference``.
    reference : float, optional
        Reference frequency [rad/s] of the ratio; default ``sweep.reference``.

    Returns
    -------
    matplotlib.figure.Figure
        Resonances are filled circles labelled with ratio and amplitude (a triangle on the
        top edge when the amplitude is infinite); antiresonances are hollow triangles.
    """
    fig, ax, reference, ratio = _sweep_axes(sweep, title, reference)
    amplitude = np.asarray(sweep.amplitude, dtype=float)
    n = amplitude.shape[1]
    drawn = _drawn(sweep, n)
    points = [*sweep.resonances, *sweep.antiresonances]
    curves = [through_extrema(ratio, amplitude[:, j], points, _dof_number(sweep, j)) for j in drawn]
    notches = [p.amplitude for p in sweep.antiresonances]
    lims = amplitude_limits(np.concatenate([y for _, y in curves]), notches)
    curves = [
        through_extrema(ratio, amplitude[:, j], points, _dof_number(sweep, j), lims) for j in drawn
    ]
    ax.set_yscale("log")
    ax.set_ylim(*lims)
    handles = _dof_entries(
        [_dof_curve(ax, j, n, x, y, _dof_number(sweep, j)) for j, (x, y) in zip(drawn, curves)]
    )
    handles += _natural_frequency_lines(ax, natural_frequencies, reference)
    width = 0.05 * (ratio[-1] - ratio[0])
    kinds = []  # (resonance, labels most important first, groups)
    for points, resonance in ((sweep.resonances, True), (sweep.antiresonances, False)):
        groups = group_points(points, width)
        labelled = choose_labelled(ax, groups, resonance)
        labels = [mark_group(ax, g, lims, resonance, label=id(g) in labelled) for g in groups]
        extreme = [(max if resonance else min)(p.amplitude for p in g) for g in groups]
        ranked = sorted(zip(extreme, labels), key=lambda e: -e[0] if resonance else e[0])
        kinds.append((resonance, [label for _, label in ranked if label is not None], groups))
    handles.append(marker_entry("resonance (ratio, |X|)", RESONANCE))
    handles.append(marker_entry("antiresonance (ratio, |X|)", ANTIRESONANCE, mfc="white"))
    handles += infinite_entry(sweep.resonances, RESONANCE)
    style_axes(ax, RATIO_LABEL, "amplitude |X| [m]")
    add_legend(ax, handles)
    # on the laid-out figure: labels that collide go; the note that says so takes room
    # above the axes, so the rest are checked once more after it (its text then changes
    # only in width)
    labels = drop_colliding(fig, [label for _, ranked, _ in kinds for label in ranked])
    note = _omitted_note(kinds, set(map(id, labels)))
    if note:
        add_note(ax, note)
        labels = drop_colliding(fig, labels)
        add_note(ax, _omitted_note(kinds, set(map(id, labels))))
    return fig


def break_jumps(ratio: np.ndarray, phase: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``ratio`` and ``phase`` [deg] with ``nan`` inserted where the phase jumps > PHASE_JUMP."""
    jumps = np.flatnonzero(np.abs(np.diff(phase)) > PHASE_JUMP) + 1
    return np.insert(ratio, jumps, np.nan), np.insert(phase, jumps, np.nan)


def phase_axis(ax, step: int, phases) -> None:
    """Phase axis over -180 to 180 degrees and every finite value of ``phases`` (unwrapped:
    it may run on below -180), with a margin; a tick every ``step`` degrees, or every
    multiple of it that keeps the ticks to :data:`MAX_PHASE_TICKS`."""
    values = np.concatenate([np.ravel(p) for p in phases] + [np.array([-180.0, 180.0])])
    values = values[np.isfinite(values)]
    lo = step * np.floor(values.min() / step)
    hi = step * np.ceil(values.max() / step)
    step *= max(1, int(np.ceil((hi - lo) / step / (MAX_PHASE_TICKS - 1))))
    lo, hi = step * np.floor(lo / step), step * np.ceil(hi / step)
    margin = (hi - lo) / 24.0
    ax.set_ylim(lo - margin, hi + margin)
    ax.set_yticks(np.arange(lo, hi + 0.5 * step, step))


def phase_response_figure(
    sweep,
    title: str,
    natural_frequencies=None,
    reference: float | None = None,
    wrapped: bool = False,
) -> Figure:
    """Phase [deg] of each DOF's response (of ``sweep.dofs``, if any) against the frequency
    ratio.

    Parameters
    ----------
    sweep : FrequencySweep
        Anything with ``ratio`` (k,), ``phase_unwrapped`` (k, n) [deg] (continuous over
        frequency, ``nan`` where undefined), ``reference`` [rad/s], ``resonances`` and
        ``antiresonances``.
    title : str
        Scenario title.
    natural_frequencies : array_like, optional
        Undamped natural frequencies [rad/s], drawn dotted at ``omega_i / reference``.
    reference : float, optional
        Reference frequency [rad/s] of the ratio; default ``sweep.reference``.
    wrapped : bool
        Draw ``sweep.phase``, in [-180, 180) deg (``plots.phase: wrapped``), instead.

    Returns
    -------
    matplotlib.figure.Figure
        The unwrapped phase, so that a damped curve passing -180 degrees goes on below it
        without a jump; the sudden 180-degree flips of an undamped system (jumps of more
        than :data:`PHASE_JUMP`) break the line rather than draw a vertical stroke.
    """
    fig, ax, reference, ratio = _sweep_axes(sweep, title, reference)
    phase = np.asarray(sweep.phase if wrapped else sweep.phase_unwrapped, dtype=float)
    n = phase.shape[1]
    handles = _dof_entries(
        [
            _dof_curve(ax, j, n, *break_jumps(ratio, phase[:, j]), _dof_number(sweep, j))
            for j in _drawn(sweep, n)
        ]
    )
    handles += _natural_frequency_lines(ax, natural_frequencies, reference)
    phase_axis(ax, 90, [phase])
    style_axes(ax, RATIO_LABEL, r"phase $\varphi$ [deg]")
    add_note(ax, r"phase of the response $X_j$ relative to the force")
    add_legend(ax, handles)
    return fig
