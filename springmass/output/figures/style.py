"""The style every figure shares: sizes, fonts, colours, line styles, the title band,
panels, legends, short number labels and the PNG writer.

Every figure has the same fixed size (:data:`FIGSIZE` at :data:`DPI`: 1600 x 1000 px), a
title band (scenario title and a one-line subtitle), units on every axis and a legend
outside the data, on the right.

Colours mean the same in every figure: :func:`dof_color` gives DOF ``j`` its colour (time
plots of one initial state, amplitude and phase responses); several initial states, or
several modes, take ordered shades of "viridis" instead. Numerical results are wide, pale
and solid; the exact (analytic) solution is dashed on top in a darker shade of the same
colour; envelopes and natural frequencies are dotted.
"""

from __future__ import annotations

import numpy as np
from matplotlib import colormaps
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgb
from matplotlib.figure import Figure

__all__ = [
    "add_legend",
    "add_note",
    "darker",
    "dof_color",
    "fmt_count",
    "fmt_number",
    "fmt_vector",
    "log_limits",
    "new_figure",
    "panels",
    "positive_or_nan",
    "resize_figure",
    "save_figure",
    "sequence_colors",
    "spread_indices",
    "style_axes",
    "subscript",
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


def sequence_colors(count: int) -> list:
    """``count`` ordered colours (initial states, modes) from the "viridis" map."""
    return (
        [colormaps["viridis"](f) for f in np.linspace(0.0, 0.8, count)]
        if count > 1
        else [colormaps["viridis"](0.0)]
    )


def darker(color, share: float = 0.45) -> tuple:
    """``color`` mixed with ``share`` of black: the exact curve beside a numerical one."""
    return tuple((1.0 - share) * c for c in to_rgb(color))


def spread_indices(count: int, limit: int) -> np.ndarray:
    """At most ``limit`` indices of ``range(count)``, evenly spread, first and last included."""
    if count <= limit:
        return np.arange(count)
    return np.unique(np.round(np.linspace(0, count - 1, limit)).astype(int))


def fmt_number(value: float, digits: int = 4) -> str:
    """``value`` to ``digits`` significant figures."""
    return f"{value:.{digits}g}"


def fmt_count(count: int, noun: str) -> str:
    """``1 resonance``, ``2 resonances``."""
    return f"{count} {noun}{'' if count == 1 else 's'}"


def fmt_vector(values, unit: str) -> str:
    """``1 m`` or ``(1, 0, ...) m``: a short label for a value per DOF."""
    values = np.asarray(values, dtype=float).ravel()
    if values.size == 1:
        return f"{fmt_number(values[0])} {unit}"
    shown = ", ".join(fmt_number(v) for v in values[:4]) + (", ..." if values.size > 4 else "")
    return f"({shown}) {unit}"


def subscript(number: int) -> str:
    """``12`` as ``₁₂``: Unicode subscripts, drawn as plain text (no mathtext parsing)."""
    return str(number).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


# --- layout and style ----------------------------------------------------------------------


def new_figure(title: str, subtitle: str) -> Figure:
    """An empty figure on the Agg canvas with the title band filled in.

    The title is the user's text, drawn literally (no mathtext: ``$`` is a dollar). A title
    or subtitle wider than the figure is wrapped (the subtitle between its parts), and the
    band grows by :data:`LINE_BAND` per extra line, so that nothing is ever cut off.
    """
    fig = Figure(figsize=FIGSIZE, dpi=DPI, layout="constrained")
    head = fig.suptitle(
        title, va="top", fontsize=TITLE_SIZE, fontweight="bold", in_layout=False, parse_math=False
    )
    sub = fig.text(0.5, 0.0, subtitle, ha="center", va="top", fontsize=SUBTITLE_SIZE, color="0.3")
    fig._springmass_heading = (head, title, sub, subtitle)  # for resize_figure
    _place_heading(fig)
    return fig


def _place_heading(fig: Figure) -> None:
    """Wrap and place the title and subtitle of a :func:`new_figure` for its size: the band
    keeps its height in inches (the fractions of :data:`FIGSIZE`'s height)."""
    head, title, sub, subtitle = fig._springmass_heading
    head.set_text(title)
    sub.set_text(subtitle)
    scale = FIGSIZE[1] / fig.get_figheight()  # 1.0 at the default size: the same numbers
    renderer = FigureCanvasAgg(fig).get_renderer()
    top = 1.0 - 0.015 * scale if scale != 1.0 else 0.985
    head.set_y(top)
    title_lines = _fit(head, renderer, title.split(" "), " ")
    below = top - 0.5 * TITLE_BAND * scale - (title_lines - 1) * LINE_BAND * scale
    sub.set_y(below)
    sub_lines = _fit(sub, renderer, subtitle.split(SEPARATOR), SEPARATOR)
    band = (TITLE_BAND + (title_lines + sub_lines - 2) * LINE_BAND) * scale
    fig.get_layout_engine().set(rect=(0.0, 0.0, 1.0, 1.0 - band), h_pad=0.06, w_pad=0.08)


def resize_figure(fig: Figure, size: tuple[float, float]) -> None:
    """Give ``fig`` (of :func:`new_figure`) the ``size`` (width, height) [in], its title band
    wrapped and placed again for the new width and height."""
    fig.set_size_inches(*size)
    if hasattr(fig, "_springmass_heading"):
        _place_heading(fig)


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


def style_axes(ax, xlabel: str | None, ylabel: str) -> None:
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


def add_legend(ax, handles: list, title: str | None = None) -> None:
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


def add_note(ax, text: str) -> None:
    """A short remark above the top-left corner of a panel."""
    ax.set_title(text, loc="left", fontsize=NOTE_SIZE, color="0.3")


def panels(fig: Figure, count: int, sharex: bool) -> tuple[list, list, object]:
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


# --- log axes ------------------------------------------------------------------------------


def positive_or_nan(values: np.ndarray) -> np.ndarray:
    """``values`` with zeros and non-finite entries as ``nan`` (gaps on a log axis)."""
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values) & (values > 0), values, np.nan)


def log_limits(ax, arrays, top: float = np.inf, decades: float = 16.0) -> None:
    """Log y-limits around every finite positive value, at most ``top`` and at most
    ``decades`` below the highest value shown."""
    finite = np.concatenate([np.ravel(positive_or_nan(a)) for a in arrays] + [np.empty(0)])
    finite = finite[np.isfinite(finite)]
    if finite.size:
        hi = min(float(finite.max()), top)
        lo = min(max(float(finite.min()), hi * 10.0**-decades), hi / 10.0)
        ax.set_ylim(lo / 3.0, hi * 3.0)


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
