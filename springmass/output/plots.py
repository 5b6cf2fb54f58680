"""Figures of time runs, frequency sweeps and modes: matplotlib ``Figure`` objects on Agg.

An edge module: it imports matplotlib (never pyplot, so there is no global figure state)
and is itself imported lazily by the runner and the CLI. Every figure has the same fixed
size (:data:`FIGSIZE` at :data:`DPI`: 1600 x 1000 px), a title band (scenario title and a
one-line subtitle), units on every axis and a legend outside the data, on the right.

Colours mean the same in every figure: :func:`dof_color` gives DOF ``j`` its colour (time
plots of one initial state, amplitude and phase responses); several initial states, or
several modes, take ordered shades of "viridis" instead. Numerical results are wide, pale
and solid; the exact (analytic) solution is dashed on top in a darker shade of the same
colour; envelopes and natural frequencies are dotted.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib import colormaps
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgb
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.transforms import blended_transform_factory

from .decimate import decimate

if TYPE_CHECKING:
    from ..results import ModalResult, TimeSeries

__all__ = [
    "amplitude_family_figure",
    "amplitude_figure",
    "displacement_family_figure",
    "displacement_figure",
    "dof_color",
    "energy_figure",
    "mode_shapes_figure",
    "phase_family_figure",
    "phase_figure",
    "phase_response_figure",
    "save_figure",
]

#: Figure size [in] and resolution [dots per inch]: 1600 x 1000 px.
FIGSIZE = (16.0, 10.0)
DPI = 100
#: zlib level of the PNGs: 1 is ~3x faster to write than the default 6, ~15% larger.
PNG_COMPRESSION = 1
#: Font sizes [pt].
TITLE_SIZE, SUBTITLE_SIZE, LABEL_SIZE, TICK_SIZE, LEGEND_SIZE, NOTE_SIZE = 20, 13, 15, 12, 12, 11
#: Fraction of the figure height kept for a one-line title and a one-line subtitle, and
#: added for each further line of either; the widest a line of them may be.
TITLE_BAND, LINE_BAND, TEXT_WIDTH = 0.095, 0.03, 0.96
#: Most DOF panels, initial states and modes in one figure; beyond that an even spread.
MAX_PANELS, MAX_STATES, MAX_MODES = 6, 8, 6
#: DOF entries a sweep legend lists at most (evenly spread); the rest are named by count.
MAX_LEGEND_DOFS = 10
#: Longest series a time figure draws point for point (fast, and the shipped figures stay
#: as they were); a longer one is drawn from a min-max decimated copy (:func:`_thin`).
MAX_DRAWN_POINTS = 50_000
#: Most decades of amplitude shown below the highest finite amplitude of a sweep, unless a
#: finite notch (a refined antiresonance) lies deeper: the axis then reaches down to it,
#: since the curve must be drawn through every refined extremum (only an exact zero sits on
#: the bottom edge).
MAX_DECADES = 9.0
#: A time panel spans at least this share of the run's largest value on each side of its
#: middle, so that rounding (1e-15 of the motion) is drawn as the flat line it is.
MIN_RELATIVE_SPAN = 1e-9
#: Sweep labels: at most this many groups of peaks (and of notches) get one, with at most
#: this many ``|X_j|`` lines and this many ratios listed (beyond: a range, ``+ k more``).
MAX_LABELLED_GROUPS, MAX_LABEL_LINES, MAX_LABEL_RATIOS = 8, 3, 3
#: Least distance between two labels of one kind, as a fraction of the axes width.
LABEL_SPACING = 0.1
#: A phase jump bigger than this [deg] between neighbouring frequencies breaks the line.
#: The phase drawn is unwrapped (neighbours differ by at most 180): only the sign flips of
#: an undamped response at its poles and zeros (exactly 180) reach it; a damped curve,
#: however steep on a coarse grid, is continuous and drawn whole.
PHASE_JUMP = 175.0
#: Most ticks on a phase axis.
MAX_PHASE_TICKS = 13

#: One colour per DOF (matplotlib's "tab10"), repeated after ten DOF.
DOF_PALETTE = (
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)
#: Numerical curves: wide and pale; exact curves: thin, dashed, darker, drawn on top.
NUMERIC = dict(lw=5.0, alpha=0.4, solid_capstyle="butt")
EXACT = dict(lw=1.7, ls="--")
DOTTED = dict(lw=1.5, ls=":")
#: Markers of resonances (filled in the DOF colour) and antiresonances (hollow).
RESONANCE = dict(marker="o", ms=10, mew=1.5)
ANTIRESONANCE = dict(marker="v", ms=11, mew=2.2)
#: Colour of legend entries that stand for every colour of the figure.
NEUTRAL = "0.35"
SEPARATOR = "   |   "
#: x label of every frequency sweep.
RATIO_LABEL = r"frequency ratio $\omega\,/\,\omega_{ref}$ [-]"


def dof_color(j: int) -> str:
    """The colour of DOF ``j`` (0-based) in every figure."""
    return DOF_PALETTE[j % len(DOF_PALETTE)]


def _sequence_colors(count: int) -> list:
    """``count`` ordered colours (initial states, modes) from the "viridis" map."""
    return (
        [colormaps["viridis"](f) for f in np.linspace(0.0, 0.8, count)]
        if count > 1
        else [colormaps["viridis"](0.0)]
    )


def _darker(color, share: float = 0.45) -> tuple:
    """``color`` mixed with ``share`` of black: the exact curve beside a numerical one."""
    return tuple((1.0 - share) * c for c in to_rgb(color))


def _spread(count: int, limit: int) -> np.ndarray:
    """At most ``limit`` indices of ``range(count)``, evenly spread, first and last included."""
    if count <= limit:
        return np.arange(count)
    return np.unique(np.round(np.linspace(0, count - 1, limit)).astype(int))


def _g(value: float, digits: int = 4) -> str:
    """``value`` to ``digits`` significant figures."""
    return f"{value:.{digits}g}"


def _count(count: int, noun: str) -> str:
    """``1 resonance``, ``2 resonances``."""
    return f"{count} {noun}{'' if count == 1 else 's'}"


def _vector(values, unit: str) -> str:
    """``1 m`` or ``(1, 0, ...) m``: a short label for a value per DOF."""
    values = np.asarray(values, dtype=float).ravel()
    if values.size == 1:
        return f"{_g(values[0])} {unit}"
    shown = ", ".join(_g(v) for v in values[:4]) + (", ..." if values.size > 4 else "")
    return f"({shown}) {unit}"


# --- layout and style ----------------------------------------------------------------------


def _new_figure(title: str, subtitle: str) -> Figure:
    """An empty figure on the Agg canvas with the title band filled in.

    The title is the user's text, drawn literally (no mathtext: ``$`` is a dollar). A title
    or subtitle wider than the figure is wrapped (the subtitle between its parts), and the
    band grows by :data:`LINE_BAND` per extra line, so that nothing is ever cut off.
    """
    fig = Figure(figsize=FIGSIZE, dpi=DPI, layout="constrained")
    renderer = FigureCanvasAgg(fig).get_renderer()
    top = 0.985
    head = fig.suptitle(
        title,
        y=top,
        va="top",
        fontsize=TITLE_SIZE,
        fontweight="bold",
        in_layout=False,
        parse_math=False,
    )
    title_lines = _fit(head, renderer, title.split(" "), " ")
    below = top - 0.5 * TITLE_BAND - (title_lines - 1) * LINE_BAND
    sub = fig.text(0.5, below, subtitle, ha="center", va="top", fontsize=SUBTITLE_SIZE, color="0.3")
    sub_lines = _fit(sub, renderer, subtitle.split(SEPARATOR), SEPARATOR)
    band = TITLE_BAND + (title_lines + sub_lines - 2) * LINE_BAND
    fig.get_layout_engine().set(rect=(0.0, 0.0, 1.0, 1.0 - band), h_pad=0.06, w_pad=0.08)
    return fig


def _fit(text, renderer, pieces: list[str], joiner: str) -> int:
    """Wrap ``text`` (a matplotlib Text made of ``pieces`` joined by ``joiner``) into lines
    no wider than :data:`TEXT_WIDTH` of the figure; the number of lines.

    Lines are filled greedily to a length in characters estimated from the measured width
    (one text layout each time; a proportional font makes the estimate a little off, so
    it is narrowed until the wrapped text fits).
    """
    limit = TEXT_WIDTH * text.figure.bbox.width
    whole = text.get_text()
    width = text.get_window_extent(renderer).width
    if width <= limit:
        return 1
    chars = max(1, int(len(whole) * limit / width))
    while True:
        lines = [pieces[0]]
        for piece in pieces[1:]:
            if len(lines[-1]) + len(joiner) + len(piece) <= chars:
                lines[-1] += joiner + piece
            else:
                lines.append(piece.strip())
        text.set_text("\n".join(line.rstrip() for line in lines))
        if chars <= 1 or text.get_window_extent(renderer).width <= limit:
            return len(lines)
        chars = int(chars * 0.9)


def _style(ax, xlabel: str | None, ylabel: str) -> None:
    """Labels, grid and font sizes of one axes (``xlabel=None``: an inner panel)."""
    if xlabel is None:
        ax.tick_params(labelbottom=False)
    else:
        ax.set_xlabel(xlabel, fontsize=LABEL_SIZE)
    ax.set_ylabel(ylabel, fontsize=LABEL_SIZE)
    ax.tick_params(labelsize=TICK_SIZE)
    ax.grid(True, which="major", color="0.85", linewidth=0.8)
    if ax.get_yscale() == "log":
        ax.grid(True, which="minor", axis="y", color="0.94", linewidth=0.5)
    ax.set_axisbelow(True)


def _legend(ax, handles: list, title: str | None = None) -> None:
    """The figure's one legend, outside ``ax`` (the top-right panel) on its right, under an
    optional bold ``title``."""
    heading = (
        {}
        if title is None
        else dict(
            title=title,
            title_fontproperties=dict(size=LEGEND_SIZE, weight="bold"),
            alignment="left",
        )
    )
    ax.legend(
        handles=handles,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        borderaxespad=0.0,
        fontsize=LEGEND_SIZE,
        framealpha=0.95,
        **heading,
    )


def _note(ax, text: str) -> None:
    """A short remark above the top-left corner of a panel."""
    ax.set_title(text, loc="left", fontsize=NOTE_SIZE, color="0.3")


def _panels(fig: Figure, count: int, sharex: bool) -> tuple[list, list, object]:
    """``count`` panels filled column by column: one column up to three, else two.

    Returns the axes, whether each is the lowest of its column, and the top-right axes
    (which carries the legend).
    """
    cols = 1 if count <= 3 else 2
    rows = -(-count // cols)
    grid = fig.add_gridspec(rows, cols)
    axes = []
    for p in range(count):
        share = axes[0] if axes and sharex else None
        axes.append(fig.add_subplot(grid[p % rows, p // rows], sharex=share))
    bottom = [p % rows == rows - 1 or p == count - 1 for p in range(count)]
    return axes, bottom, axes[rows * (cols - 1)]


# --- time runs -----------------------------------------------------------------------------


def _method_text(ts: TimeSeries) -> str:
    """``rk4, step 0.05 s``: the method and the step of a run."""
    name = "exact solution (matrix exponential)" if ts.integrator == "exact" else ts.integrator
    return f"{name}, step {_g(ts.step)} s"


def _subscript(number: int) -> str:
    """``12`` as ``₁₂``: Unicode subscripts, drawn as plain text (no mathtext parsing)."""
    return str(number).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def _error_text(error: float) -> str:
    """The largest displacement error [m] against the exact solution."""
    return f"max |x − x_exact| = {error:.2e} m"


def _forcing_and_regime(ts: TimeSeries) -> list[str]:
    """``["forced: F = .. at ω = ..", "underdamped (ωₙ = .., ζ = ..)"]`` of a run."""
    if ts.force is None:
        forcing = "free vibration"
    else:
        forcing = (
            f"forced: F = {_vector(ts.force.amplitude, 'N')} at ω = {_g(ts.force.omega)} rad/s"
        )
    regime = ts.modes.regime
    if ts.n_dof == 1 and ts.modes.natural_frequencies[0] > 0:
        regime += (
            f" (ωₙ = {_g(ts.modes.natural_frequencies[0])} rad/s, "
            f"ζ = {_g(ts.modes.damping_ratios[0], 3)})"
        )
    return [forcing, regime]


def _run_subtitle(ts: TimeSeries, extra: tuple[str, ...] = ()) -> str:
    """Method, step, error against the exact solution, forcing and regime of a run."""
    parts = [_method_text(ts)]
    if ts.integrator != "exact":
        parts.append(_error_text(ts.max_error))
    return SEPARATOR.join(parts + _forcing_and_regime(ts) + list(extra))


def _time_layout(ts: TimeSeries) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """The initial states and DOFs a time figure shows, and a note when some are left out."""
    states, dofs = _spread(ts.n_initial, MAX_STATES), _spread(ts.n_dof, MAX_PANELS)
    notes = []
    if dofs.size < ts.n_dof:
        notes.append(f"DOF {', '.join(str(j + 1) for j in dofs)} of {ts.n_dof}")
    if states.size < ts.n_initial:
        notes.append(f"{states.size} of {ts.n_initial} initial states")
    return states, dofs, tuple(notes)


def _thin(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
        ax.plot(*_thin(x, y), color=color, zorder=2, **NUMERIC)
    ax.plot(*_thin(x_exact, y_exact), color=_darker(color), zorder=3, **EXACT)


def _time_legend(ax, ts: TimeSeries, states: np.ndarray, color, extra: tuple = ()) -> None:
    """Line styles (numerical, exact, ``extra``) and, for several states, their colours.

    ``color`` draws the style entries: the colour of the only curve, else neutral.
    """
    handles = []
    if ts.integrator != "exact":
        handles.append(Line2D([], [], color=color, label=ts.integrator, **NUMERIC))
    handles.append(Line2D([], [], color=_darker(color), label="exact", **EXACT))
    handles += list(extra)
    if ts.n_initial > 1:
        for i, c in zip(states, _sequence_colors(states.size)):
            x0, v0 = ts.x_exact[i, 0], ts.v_exact[i, 0]  # the initial state, never nan
            label = f"x₀ = {_vector(x0, 'm')},  v₀ = {_vector(v0, 'm/s')}"
            handles.append(Line2D([], [], color=c, lw=3.0, label=label))
    _legend(ax, handles)


def _envelope(ts: TimeSeries, i: int) -> np.ndarray | None:
    """``A exp(-zeta omega_n t)`` [m] of free underdamped 1-DOF motion, else ``None``.

    ``A = sqrt(x0^2 + ((v0 + zeta omega_n x0) / omega_d)^2)`` is the amplitude of the free
    response ``x = A exp(-zeta omega_n t) cos(omega_d t - psi)`` from ``(x0, v0)``.
    """
    if ts.force is not None or ts.n_dof != 1 or ts.modes.regimes[0] != "underdamped":
        return None
    zeta = float(ts.modes.damping_ratios[0])
    omega_n = float(ts.modes.natural_frequencies[0])
    omega_d = float(ts.modes.damped_frequencies[0])
    x0, v0 = float(ts.x_exact[i, 0, 0]), float(ts.v_exact[i, 0, 0])
    amplitude = np.hypot(x0, (v0 + zeta * omega_n * x0) / omega_d)
    return amplitude * np.exp(-zeta * omega_n * ts.t)


def _dof_figure(ts: TimeSeries, title: str, labels, draw, share_time: bool):
    """One panel per shown DOF, one colour per shown initial state.

    ``draw(ax, i, j, color)`` adds initial state ``i`` to the panel of DOF ``j``;
    ``labels(j, bottom)`` gives that panel's axis labels (``bottom``: lowest of its column).
    Returns the figure, its axes, the legend's axes, the shown states and the colour of the
    legend's style entries.
    """
    states, dofs, notes = _time_layout(ts)
    fig = _new_figure(title, _run_subtitle(ts, notes))
    axes, bottom, legend_ax = _panels(fig, dofs.size, sharex=share_time)
    for ax, j, is_bottom in zip(axes, dofs, bottom):
        colors = [dof_color(j)] if ts.n_initial == 1 else _sequence_colors(states.size)
        for i, color in zip(states, colors):
            draw(ax, i, j, color)
        _style(ax, *labels(j, is_bottom))
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
        if ts.n_dof > 1:
            _note(ax, f"DOF {j + 1}")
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


def displacement_figure(ts: TimeSeries, title: str) -> Figure:
    """Displacement against time: numerical solid, exact dashed, decay envelope dotted.

    Parameters
    ----------
    ts : TimeSeries
        The run: one panel per DOF (at most :data:`MAX_PANELS`, evenly spread), one colour
        per initial state (at most :data:`MAX_STATES`) or, for one state, per DOF.
    title : str
        Scenario title; the subtitle gives the method, step and largest error [m].

    Returns
    -------
    matplotlib.figure.Figure
        Free underdamped 1-DOF motion also shows ``+/- A exp(-zeta omega_n t)``, dotted.
    """

    def draw(ax, i, j, color):
        _numeric_and_exact(ax, ts, ts.t, ts.x[i, :, j], ts.t, ts.x_exact[i, :, j], color)
        envelope = _envelope(ts, i)
        if envelope is not None:
            ax.plot(*_thin(ts.t, envelope), color=color, zorder=1, **DOTTED)
            ax.plot(*_thin(ts.t, -envelope), color=color, zorder=1, **DOTTED)

    def labels(j, bottom):
        name = "x" if ts.n_dof == 1 else f"x{_subscript(j + 1)}"
        return ("time t [s]" if bottom else None), f"displacement {name} [m]"

    fig, axes, legend_ax, states, color = _dof_figure(ts, title, labels, draw, share_time=True)
    axes[0].set_xlim(ts.t[0], ts.t[-1])
    _floor_span(axes, "y", (ts.x, ts.x_exact))
    extra = ()
    if _envelope(ts, 0) is not None:
        extra = (Line2D([], [], color=color, label="envelope ±A·exp(−ζωₙt)", **DOTTED),)
    _time_legend(legend_ax, ts, states, color, extra)
    return fig


def phase_figure(ts: TimeSeries, title: str) -> Figure:
    """Phase portrait: velocity against displacement, exact dashed, start point marked.

    Parameters
    ----------
    ts : TimeSeries
        The run: one panel per DOF, colours as in :func:`displacement_figure`.
    title : str
        Scenario title.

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
        x, v = ("x", "v") if ts.n_dof == 1 else (f"x{_subscript(j + 1)}", f"v{_subscript(j + 1)}")
        return f"displacement {x} [m]", f"velocity {v} [m/s]"

    fig, axes, legend_ax, states, color = _dof_figure(ts, title, labels, draw, share_time=False)
    for ax in axes:
        ax.axvline(0.0, color="0.5", lw=0.8, zorder=1)
    _floor_span(axes, "x", (ts.x, ts.x_exact))
    _floor_span(axes, "y", (ts.v, ts.v_exact))
    marker = Line2D([], [], mfc=color, label="start (x₀, v₀)", **start)
    _time_legend(legend_ax, ts, states, color, (marker,))
    return fig


def energy_figure(ts: TimeSeries, title: str) -> Figure:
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
    fig = _new_figure(title, _run_subtitle(ts, notes))
    numeric = ts.integrator != "exact"
    axes = np.atleast_1d(
        fig.subplots(2 if numeric else 1, 1, sharex=True, height_ratios=[3, 2] if numeric else None)
    )
    colors = _sequence_colors(states.size)
    energy, exact = ts.energy[states], ts.energy_exact[states]
    ax = axes[0]
    for row, row_exact, color in zip(energy, exact, colors):
        _numeric_and_exact(ax, ts, ts.t, row, ts.t, row_exact, color)
    top = max(float(np.max(energy)), float(np.max(exact)))
    ax.set_xlim(ts.t[0], ts.t[-1])
    ax.set_ylim(0.0, 1.08 * top if top > 0 else 1.0)
    ax.ticklabel_format(axis="y", useOffset=False)
    _style(ax, None if numeric else "time t [s]", "mechanical energy E [J]")
    _note(ax, "E = (vᵀMv + xᵀKx) / 2")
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
        _note(ax, f"|E − E_exact| / max E_exact: the numerical solution {verb} energy")
        ylabel = "relative energy drift [-]"
    else:
        _note(ax, "(E − E_exact) / max E_exact")
        ylabel = "relative energy error [-]"
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useMathText=False)
        ax.axhline(0.0, color="0.5", lw=0.8, zorder=1)
    for row, color in zip(relative, colors):
        ax.plot(*_thin(t, row), color=color, lw=2.2)
    _style(ax, "time t [s]", ylabel)


# --- frequency sweeps ----------------------------------------------------------------------


def _sweep_axes(sweep, title: str, reference: float | None):
    """Figure, axes, reference [rad/s] and ratio grid shared by the two sweep figures."""
    reference = float(sweep.reference if reference is None else reference)
    ratio = np.asarray(sweep.ratio, dtype=float)
    subtitle = SEPARATOR.join(
        [
            _reference_text([reference]),
            _grid_text([ratio.size], ratio[0], ratio[-1]),
            f"{_count(len(sweep.resonances), 'resonance')}, "
            f"{_count(len(sweep.antiresonances), 'antiresonance')}",
        ]
    )
    fig = _new_figure(title, subtitle)
    ax = fig.add_subplot()
    _ratio_axis(ax, [ratio])
    return fig, ax, reference, ratio


def _one_reference(references) -> bool:
    """Whether the references [rad/s] of several sweeps are one (to rounding)."""
    return bool(np.isclose(np.min(references), np.max(references), rtol=1e-9, atol=0.0))


def _reference_text(references) -> str:
    """The reference frequency [rad/s] of the ratio, or the range of them when they differ."""
    lo, hi = float(np.min(references)), float(np.max(references))
    if _one_reference(references):
        return f"reference $\\omega_{{ref}}$ = {_g(lo)} rad/s"
    return f"ratio to each member's own reference $\\omega_{{ref}}$ = {_g(lo)} to {_g(hi)} rad/s"


def _grid_text(sizes, lo: float, hi: float) -> str:
    """``300 frequencies, ratio 0.01 to 3`` (``200 to 300 frequencies`` for several grids)."""
    few, many = min(sizes), max(sizes)
    count = f"{few}" if few == many else f"{few} to {many}"
    return f"{count} frequencies, ratio {_g(lo, 3)} to {_g(hi, 3)}"


def _ratio_axis(ax, grids) -> None:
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


def _dof_curve(ax, j: int, n: int, ratio: np.ndarray, values: np.ndarray):
    """The line of DOF ``j`` (0-based) of ``n`` in its colour; ``nan`` values leave gaps.

    Lower DOFs are drawn wider, so that a line that coincides with a later one still shows.
    """
    width = 2.0 + 1.6 * (n - 1 - j) / max(n - 1, 1)
    return ax.plot(ratio, values, color=dof_color(j), lw=width, label=f"DOF {j + 1}")[0]


def _dof_entries(handles: list) -> list:
    """The legend's DOF entries: all of them, or :data:`MAX_LEGEND_DOFS` evenly spread and
    one line naming how many more are drawn, so that a long chain's legend fits."""
    if len(handles) <= MAX_LEGEND_DOFS:
        return handles
    shown = [handles[i] for i in _spread(len(handles), MAX_LEGEND_DOFS)]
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
    names = [f"ω{_subscript(i + 1)}" for i, _ in inside] if len(inside) <= 12 else None
    top.set_xticks([r for _, r in inside], labels=names or [""] * len(inside))
    top.tick_params(labelsize=TICK_SIZE + 3, length=6, color="0.35")
    return [Line2D([], [], label=r"natural frequencies $\omega_i\,/\,\omega_{ref}$", **style)]


def _shown(amplitude: np.ndarray) -> np.ndarray:
    """Where an amplitude can be drawn on a log axis: finite and positive (``inf`` at an
    undamped resonance, 0 at a true zero are left out: gaps in the curve)."""
    return np.isfinite(amplitude) & (amplitude > 0)


def _through_extrema(ratio, amplitude, points, dof: int, lims=None):
    """The curve ``(ratio, amplitude)`` of DOF ``dof`` (1-based) with every refined peak and
    notch of ``points`` (objects with ``dof``, ``ratio``, ``amplitude``) inserted in order of
    ratio, so that the line drawn passes through each marker: a grid steps over the top of
    a sharp peak and the bottom of a notch.

    Without ``lims`` the values that a log axis cannot show (``inf`` at a pole, 0 at a true
    zero) are ``nan``, for :func:`_amplitude_limits`; with the axis limits ``lims`` they lie
    beyond the top or the bottom edge, so that the line runs off the axes there, through
    the pole's or the zero's marker on the edge.
    """
    extra = [(float(p.ratio), float(p.amplitude)) for p in points if p.dof == dof]
    x = np.concatenate([np.asarray(ratio, dtype=float), [r for r, _ in extra]])
    y = np.concatenate([np.asarray(amplitude, dtype=float), [a for _, a in extra]])
    order = np.argsort(x, kind="stable")
    x, y = x[order], y[order]
    if lims is None:
        return x, np.where(_shown(y), y, np.nan)
    lo, hi = lims
    y = np.where(np.isposinf(y), hi * 1e3, np.where(y == 0.0, lo * 1e-3, y))
    return x, np.where(_shown(y), y, np.nan)


def _amplitude_limits(amplitude: np.ndarray, notches=()) -> tuple[float, float]:
    """Log-axis limits [m]: all finite positive amplitudes (within MAX_DECADES of the
    highest), every finite positive amplitude of ``notches`` (however deep) and room for
    the labels."""
    finite = amplitude[_shown(amplitude)]
    if finite.size == 0:
        return 1e-3, 1.0
    hi = float(finite.max())
    lo = max(float(finite.min()), hi * 10.0**-MAX_DECADES)
    deep = np.asarray(notches, dtype=float)
    deep = deep[_shown(deep)]
    if deep.size:
        lo = min(lo, float(deep.min()))
    span = max(np.log10(hi / lo), 1.0)
    return lo * 10.0 ** (-0.12 * span), hi * 10.0 ** (0.2 * span)


def _groups(points, width: float) -> list[list]:
    """Resonances (or antiresonances) by ratio, grouped when closer than ``width``."""
    groups = []
    for p in sorted(points, key=lambda p: (p.ratio, p.dof)):
        if groups and p.ratio - groups[-1][-1].ratio < width:
            if all((q.dof, q.ratio) != (p.dof, p.ratio) for q in groups[-1]):
                groups[-1].append(p)
        else:
            groups.append([p])
    return groups


def _amplitude_text(amplitude: float) -> str:
    if amplitude == 0.0:
        return "0"  # an exact zero: no unit needed
    return "∞" if not np.isfinite(amplitude) else f"{amplitude:.3g} m"


def _group_label(group: list, highest: bool) -> str:
    """``ratio r`` and ``|X_j| = ...`` lines for the highest (``highest``: peaks) or lowest
    (notches) points of ``group`` (at most :data:`MAX_LABEL_LINES`, then ``+ k more``), in
    Unicode (no mathtext: a chain can carry a hundred such labels); an exact zero is
    ``|X_j| = 0``."""
    ratios = sorted({f"{p.ratio:.3g}" for p in group}, key=float)
    head = (
        f"ratio {', '.join(ratios)}"
        if len(ratios) <= MAX_LABEL_RATIOS
        else f"ratio {ratios[0]} to {ratios[-1]}"
    )
    lines = [head]
    ranked = sorted(group, key=lambda p: -p.amplitude if highest else p.amplitude)
    shown = ranked[:MAX_LABEL_LINES]
    lines += [
        f"|X{_subscript(p.dof)}| = {_amplitude_text(p.amplitude)}"
        + (f" at {p.ratio:.3g}" if len(ratios) > 1 else "")
        for p in shown
    ]
    if len(ranked) > len(shown):
        lines.append(f"+ {len(ranked) - len(shown)} more")
    return "\n".join(lines)


def _position(ax, point, lims) -> tuple[tuple, object, int]:
    """Where to draw ``point``: ``(xy, transform, pinned)``.

    ``pinned`` is 0 inside the amplitude limits (data coordinates), +1 on the top edge for
    an infinite or too large amplitude, -1 on the bottom edge for a too small one.
    """
    lo, hi = lims
    if np.isfinite(point.amplitude) and lo < point.amplitude < hi:
        return (point.ratio, point.amplitude), ax.transData, 0
    pinned = 1 if not np.isfinite(point.amplitude) or point.amplitude >= hi else -1
    edge = blended_transform_factory(ax.transData, ax.transAxes)
    return (point.ratio, 0.985 if pinned > 0 else 0.015), edge, pinned


def _placement(ax, x: float, pinned: int, above: bool) -> dict:
    """Offset and alignment of a label at ratio ``x``: above or below its marker, or beside
    it when the marker is pinned to an edge; kept inside the axes near the left and right."""
    x_frac = _x_fraction(ax, x)
    if pinned:
        ha = "right" if x_frac > 0.7 else "left"
        return dict(
            xytext=(-14 if ha == "right" else 14, -4 * pinned),
            ha=ha,
            va="top" if pinned > 0 else "bottom",
        )
    ha = "left" if x_frac < 0.08 else ("right" if x_frac > 0.92 else "center")
    return dict(xytext=(0, 14 if above else -14), ha=ha, va="bottom" if above else "top")


def _mark_point(ax, point, lims, style: dict) -> tuple[tuple, object, int]:
    """A marker of ``style`` at ``point``, a triangle instead where it is pinned to an edge;
    returns its position as :func:`_position` does."""
    xy, transform, pinned = _position(ax, point, lims)
    if pinned:
        style = {**style, "marker": "^" if pinned > 0 else "v"}
    ax.plot(*xy, transform=transform, ls="none", clip_on=False, zorder=5, **style)
    return xy, transform, pinned


def _marker_entry(label: str, style: dict, mfc="0.7") -> Line2D:
    """A legend entry for markers of ``style`` in every colour: drawn neutral."""
    return Line2D([], [], ls="none", mec=NEUTRAL, mfc=mfc, label=label, **style)


def _infinite_entry(resonances, style: dict) -> list:
    """The legend entry of infinite peaks (on the top edge), if ``resonances`` have one."""
    if all(np.isfinite(p.amplitude) for p in resonances):
        return []
    return [_marker_entry(r"$|X| = \infty$ (undamped): top edge", {**style, "marker": "^"})]


def _x_fraction(ax, x: float) -> float:
    """Where data ``x`` lies across the axes, 0 (left) to 1 (right), on any x scale."""
    return float((ax.transScale + ax.transLimits).transform((x, 1.0))[0])


def _labelled(ax, groups: list, resonance: bool) -> set[int]:
    """``id`` of the groups that get a label: the highest peaks (deepest notches) first,
    each at least :data:`LABEL_SPACING` of the axes width from those already taken, at
    most :data:`MAX_LABELLED_GROUPS`, so that labels never pile up on a dense sweep."""
    ranked = sorted(
        groups,
        key=lambda g: -max(p.amplitude for p in g) if resonance else min(p.amplitude for p in g),
    )
    taken: list[float] = []
    chosen = set()
    for group in ranked:
        best = (max if resonance else min)(group, key=lambda p: p.amplitude)
        x = _x_fraction(ax, best.ratio)
        if len(chosen) < MAX_LABELLED_GROUPS and all(abs(x - t) >= LABEL_SPACING for t in taken):
            taken.append(x)
            chosen.add(id(group))
    return chosen


def _mark_group(ax, group: list, lims, resonance: bool, label: bool = True) -> None:
    """A marker per point of ``group`` and, with ``label``, one label by its highest
    (resonances) or lowest (antiresonances) point."""
    anchors = []
    for p in group:
        color = dof_color(p.dof - 1)
        style = (
            {**RESONANCE, "mfc": color, "mec": _darker(color)}
            if resonance
            else {**ANTIRESONANCE, "mfc": "white", "mec": color}
        )
        xy, transform, pinned = _mark_point(ax, p, lims, style)
        height = pinned * np.inf if pinned else np.log10(p.amplitude)
        anchors.append((height, xy, transform, pinned))
    if not label:
        return
    _, xy, transform, pinned = (max if resonance else min)(anchors, key=lambda a: a[0])
    color = _darker(dof_color(group[0].dof - 1)) if len(group) == 1 else "0.15"
    ax.annotate(
        _group_label(group, highest=resonance),
        xy,
        xycoords=transform,
        textcoords="offset points",
        fontsize=NOTE_SIZE,
        color=color,
        zorder=6,
        bbox=dict(boxstyle="round,pad=0.25", fc="white", ec="0.8", alpha=0.9),
        annotation_clip=False,
        **_placement(ax, xy[0], pinned, above=resonance),
    )


def amplitude_figure(
    sweep, title: str, natural_frequencies=None, reference: float | None = None
) -> Figure:
    """Amplitude ``|X|`` [m] of each DOF against the frequency ratio, on a log axis.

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
    points = [*sweep.resonances, *sweep.antiresonances]
    curves = [_through_extrema(ratio, amplitude[:, j], points, j + 1) for j in range(n)]
    notches = [p.amplitude for p in sweep.antiresonances]
    lims = _amplitude_limits(np.concatenate([y for _, y in curves]), notches)
    curves = [_through_extrema(ratio, amplitude[:, j], points, j + 1, lims) for j in range(n)]
    ax.set_yscale("log")
    ax.set_ylim(*lims)
    handles = _dof_entries([_dof_curve(ax, j, n, x, y) for j, (x, y) in enumerate(curves)])
    handles += _natural_frequency_lines(ax, natural_frequencies, reference)
    width = 0.05 * (ratio[-1] - ratio[0])
    omitted = []
    for points, resonance in ((sweep.resonances, True), (sweep.antiresonances, False)):
        groups = _groups(points, width)
        labelled = _labelled(ax, groups, resonance)
        for group in groups:
            _mark_group(ax, group, lims, resonance, label=id(group) in labelled)
        if len(labelled) < len(groups):
            what = "peak" if resonance else "notch"
            omitted.append(
                f"{len(labelled)} of {len(groups)} {what} groups "
                f"(the {'highest' if resonance else 'deepest'} that fit)"
            )
    if omitted:
        _note(ax, f"labels on {' and '.join(omitted)}; summary.json lists every one")
    handles.append(_marker_entry("resonance (ratio, |X|)", RESONANCE))
    handles.append(_marker_entry("antiresonance (ratio, |X|)", ANTIRESONANCE, mfc="white"))
    handles += _infinite_entry(sweep.resonances, RESONANCE)
    _style(ax, RATIO_LABEL, "amplitude |X| [m]")
    _legend(ax, handles)
    return fig


def _break_jumps(ratio: np.ndarray, phase: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``ratio`` and ``phase`` [deg] with ``nan`` inserted where the phase jumps > PHASE_JUMP."""
    jumps = np.flatnonzero(np.abs(np.diff(phase)) > PHASE_JUMP) + 1
    return np.insert(ratio, jumps, np.nan), np.insert(phase, jumps, np.nan)


def _phase_axis(ax, step: int, phases) -> None:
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
    sweep, title: str, natural_frequencies=None, reference: float | None = None
) -> Figure:
    """Phase [deg] of each DOF's response against the frequency ratio.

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

    Returns
    -------
    matplotlib.figure.Figure
        The unwrapped phase, so that a damped curve passing -180 degrees goes on below it
        without a jump; the sudden 180-degree flips of an undamped system (jumps of more
        than :data:`PHASE_JUMP`) break the line rather than draw a vertical stroke.
    """
    fig, ax, reference, ratio = _sweep_axes(sweep, title, reference)
    phase = np.asarray(sweep.phase_unwrapped, dtype=float)
    n = phase.shape[1]
    handles = _dof_entries(
        [_dof_curve(ax, j, n, *_break_jumps(ratio, phase[:, j])) for j in range(n)]
    )
    handles += _natural_frequency_lines(ax, natural_frequencies, reference)
    _phase_axis(ax, 90, [phase])
    _style(ax, RATIO_LABEL, r"phase $\varphi$ [deg]")
    _note(ax, r"phase of the response $X_j$ relative to the force")
    _legend(ax, handles)
    return fig


# --- modes ---------------------------------------------------------------------------------


def _mode_label(modes: ModalResult, i: int) -> str:
    omega = float(modes.natural_frequencies[i])
    zeta = float(modes.damping_ratios[i])
    if omega == 0:
        return f"mode {i + 1}: rigid body (ω = 0)"
    text = f"mode {i + 1}: ω = {_g(omega)} rad/s"
    return text + (f", ζ = {_g(zeta, 3)}" if np.isfinite(zeta) else "")


def mode_shapes_figure(modes: ModalResult, title: str) -> Figure:
    """Mass-normalised undamped mode shapes across the DOF index, one panel per mode.

    Parameters
    ----------
    modes : ModalResult
        At most :data:`MAX_MODES` modes are drawn: the lowest ones.
    title : str
        Scenario title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    phi = np.asarray(modes.mode_shapes, dtype=float)
    n = phi.shape[0]
    shown = np.arange(min(n, MAX_MODES))
    damping = (
        "proportional damping: the modes diagonalise C"
        if modes.proportional
        else r"non-proportional damping: $\zeta$ from the state-space eigenvalues"
    )
    parts = [f"{n} DOF, mass-normalised ($\\Phi^T M \\Phi = I$)", damping, modes.regime]
    if shown.size < n:
        parts.append(f"lowest {shown.size} of {n} modes")
    fig = _new_figure(title, SEPARATOR.join(parts))
    axes, bottom, legend_ax = _panels(fig, shown.size, sharex=True)
    dof = np.arange(1, n + 1)
    limit = 1.15 * float(np.max(np.abs(phi[:, shown])))
    handles = []
    for ax, is_bottom, i, color in zip(axes, bottom, shown, _sequence_colors(shown.size)):
        ax.axhline(0.0, color="0.4", lw=1.0, zorder=1)
        ax.vlines(dof, 0.0, phi[:, i], color=color, lw=3.0, alpha=0.45, zorder=2)
        handles += ax.plot(
            dof,
            phi[:, i],
            color=color,
            lw=2.4,
            marker="o",
            ms=10,
            mec="k",
            mew=1.0,
            zorder=3,
            label=_mode_label(modes, i),
        )
        ax.set_ylim(-limit, limit)
        _style(
            ax,
            "degree of freedom j (mass index) [-]" if is_bottom else None,
            r"mode shape $\varphi_j$ [kg$^{-1/2}$]",
        )
        _note(ax, f"mode {i + 1}")
    axes[0].set_xlim(0.6, n + 0.4)
    axes[0].set_xticks(dof if n <= 20 else np.unique(np.linspace(1, n, 11).round()))
    _legend(legend_ax, handles)
    return fig


# --- files ---------------------------------------------------------------------------------


def save_figure(fig: Figure, path) -> None:
    """Save ``fig`` as a PNG of fixed size whose bytes depend only on the figure.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str, os.PathLike or binary file object
        Where to write; a file object (``io.BytesIO``, or a temporary file opened ``"wb"``)
        lets the caller write atomically.

    Notes
    -----
    The figure is drawn once by Agg and its opaque RGB pixels are encoded by Pillow
    (matplotlib's own image library) with no metadata at all: ``savefig`` would draw the
    whole figure a second time and store RGBA, which is ~2x slower for the same picture.
    Building and saving the same figure twice gives identical bytes.
    """
    from PIL import Image

    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    size = canvas.get_width_height(physical=True)
    image = Image.frombuffer("RGBA", size, canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    image.convert("RGB").save(path, format="PNG", compress_level=PNG_COMPRESSION)


# --- parameter studies (families) ----------------------------------------------------------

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
    fig = _new_figure(title, SEPARATOR.join(parts))
    axes, bottom, legend_ax = _panels(fig, shown, sharex=True)
    colors = _sequence_colors(len(members))
    for j, (ax, is_bottom) in enumerate(zip(axes, bottom)):
        draw(ax, j, colors)
        _style(ax, xlabel if is_bottom else None, ylabel(j))
        if n > 1:
            _note(ax, f"DOF {j + 1}")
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
        _count(len(members), "member"),
        _reference_text(references),
        _grid_text([r.size for r in ratios], lo, hi),
    ]
    xlabel = (
        RATIO_LABEL
        if _one_reference(references)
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
        _ratio_axis(ax, ratios)
        guide = _unit_ratio_line(ax)  # the same entry for every panel
    _legend(legend_ax, entries + guide + list(extra()), title=varied)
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
        curves = [_through_extrema(*c, j + 1) for c in columns]
        lims = _amplitude_limits(np.concatenate([y for _, y in curves]))
        curves = [_through_extrema(*c, j + 1, lims) for c in columns]
        ax.set_yscale("log")
        ax.set_ylim(*lims)
        for (_, s), (x, y), color in zip(members, curves, colors):
            ax.plot(x, y, color=color, lw=FAMILY_LW, zorder=3)
            for p in s.resonances:
                if p.dof == j + 1:
                    _mark_point(ax, p, lims, {**FAMILY_PEAK, "mfc": color, "mec": _darker(color)})

    def extra():
        peaks = [p for _, s in members for p in s.resonances]
        if not peaks:
            return []
        return [_marker_entry("resonance peak", FAMILY_PEAK), *_infinite_entry(peaks, FAMILY_PEAK)]

    return _sweep_family(members, title, varied, "amplitude $|X{}|$ [m]", draw, extra)


def phase_family_figure(members, title: str, varied: str) -> Figure:
    """Phase [deg] of the response against the frequency ratio of every member of a study.

    Parameters
    ----------
    members : list of (str, FrequencySweep)
        As for :func:`amplitude_family_figure`.
    title : str
        Study title.
    varied : str
        The varied fields: the legend's title.

    Returns
    -------
    matplotlib.figure.Figure
        Each member's unwrapped phase (``phase_unwrapped``); jumps of more than
        :data:`PHASE_JUMP` degrees (an undamped flip) break the lines; the phase is left
        out where the amplitude is infinite or zero (it is undefined there).
    """

    phases = [np.asarray(s.phase_unwrapped, dtype=float) for _, s in members]  # once, not per DOF

    def draw(ax, j, colors):
        drawn = []
        for (_, s), whole, color in zip(members, phases, colors):
            amplitude = np.asarray(s.amplitude, dtype=float)[:, j]
            phase = np.where(_shown(amplitude), whole[:, j], np.nan)
            ax.plot(
                *_break_jumps(np.asarray(s.ratio, dtype=float), phase), color=color, lw=FAMILY_LW
            )
            drawn.append(phase)
        _phase_axis(ax, 45, drawn)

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
    parts = [_count(len(members), "member"), "; ".join(dict.fromkeys(map(_method_text, runs)))]
    if any(ts.integrator != "exact" for ts in runs):
        parts.append(_error_text(max(ts.max_error for ts in runs)) + " (largest of the members)")
    if any(ts.n_initial > 1 for ts in runs):
        parts.append("first initial state of each member")
    dashed = [_visibly_wrong(ts) for ts in runs]

    def draw(ax, j, colors):
        for ts, wrong, color in zip(runs, dashed, colors):
            ax.plot(*_thin(ts.t, ts.x[0, :, j]), color=color, lw=FAMILY_LW, zorder=3)
            if wrong:
                ax.plot(*_thin(ts.t, ts.x_exact[0, :, j]), color=_darker(color), zorder=4, **EXACT)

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
    _legend(legend_ax, entries, title=varied)
    return fig
