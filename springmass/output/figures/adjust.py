"""A drawn figure adjusted by ``plots:`` (size, resolution, x range, axis scales) and
written as PNG, SVG or PDF with bytes that depend on the figure only.

The figure functions draw as they always do; :func:`adjust` then changes what a reader
chose, on every panel of the figure at once, so that one rule serves every figure:

- ``size``: the figure's width and height [in] (fonts keep their size in points, the
  title band its height in inches); ``dpi``: the pixels per inch of a PNG;
- ``time_range`` / ``frequency_range``: the x limits of the figures whose x axis is time
  [s] or a frequency (:data:`~springmass.output.plot_options.TIME_X`, ``FREQUENCY_X``;
  rad/s, divided by the scenario's reference on a ratio axis); each value axis is then
  narrowed to the curves inside that range, never widened past the figure's own limits;
- ``x_scale``: the scale of those time and frequency axes; a log axis starts at the first
  positive x of the curves (t = 0 cannot be drawn on it);
- ``y_scale``: the scale of every value axis. Data of one sign take a log axis (zeros are
  gaps); signed data (displacement, phase) a symmetric log axis, linear within 1e-3 of
  the largest value each side of zero (matplotlib's "symlog"), since a log axis would
  drop every negative value without a trace. ``linear`` unrolls a log axis.
"""

from __future__ import annotations

import numpy as np
from matplotlib import rc_context
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.text import Annotation
from matplotlib.ticker import LogFormatter, NullFormatter, NullLocator

from ..plot_options import FREQUENCY_X, TIME_X, PlotOptions
from .style import add_note, resize_figure, save_figure

__all__ = ["SVG_SALT", "adjust", "save_as"]

#: matplotlib's ``svg.hashsalt``: the ids of an SVG's clip paths are hashes salted with it
#: (a random salt by default, so that two saves differ).
SVG_SALT = "springmass"
#: Share of the largest |value| within which a symmetric log axis is linear.
SYMLOG_SHARE = 1e-3


def adjust(fig: Figure, options: PlotOptions, stem: str) -> None:
    """Apply ``options`` to ``fig``, the figure of the file ``stem`` (``"displacement"``)."""
    if options.size is not None:
        resize_figure(fig, options.size)
    if options.dpi is not None:
        fig.set_dpi(options.dpi)
    x_range = None
    if stem in TIME_X:
        x_range = options.time_range
    elif stem in FREQUENCY_X and options.frequency_range is not None:
        scale = 1.0 if stem == "fft" or not options.reference else 1.0 / options.reference
        x_range = tuple(scale * w for w in options.frequency_range)
    axes = [ax for ax in fig.axes if _curves(ax)]
    for ax in axes:
        limits = ax.get_ylim()
        if stem in TIME_X + FREQUENCY_X:
            _x_axis(ax, options.x_scale, x_range)
        if options.y_scale is not None:
            _y_scale(ax, options.y_scale)
        if x_range is not None or options.y_scale is not None:
            _fit_y(ax, limits)


def _curves(ax) -> list:
    """The data curves of ``ax``: lines in data coordinates (not ``axhline``/``axvline``)."""
    return [line for line in ax.get_lines() if line.get_transform() == ax.transData]


def _points(ax) -> tuple[np.ndarray, np.ndarray]:
    """Every finite ``(x, y)`` point of the curves of ``ax``."""
    xs, ys = [np.empty(0)], [np.empty(0)]
    for line in _curves(ax):
        x = np.asarray(line.get_xdata(), dtype=float).ravel()
        y = np.asarray(line.get_ydata(), dtype=float).ravel()
        if x.shape == y.shape:
            keep = np.isfinite(x) & np.isfinite(y)
            xs.append(x[keep])
            ys.append(y[keep])
    return np.concatenate(xs), np.concatenate(ys)


def _x_axis(ax, scale: str | None, x_range) -> None:
    """The x scale and limits: ``x_range`` within the figure's own x range."""
    x, _ = _points(ax)
    lo, hi = own = ax.get_xlim()
    if x_range is not None:
        lo, hi = max(lo, x_range[0]), min(hi, x_range[1])
        if lo >= hi:  # the range misses what this figure draws: keep its own
            lo, hi = own
    if scale is not None and scale != ax.get_xscale():
        named = [  # the named ticks of a secondary axis (omega_i), set again after
            (c, c.xaxis.get_major_locator(), c.xaxis.get_major_formatter()) for c in ax.child_axes
        ]
        ax.set_xscale(scale)
        for child, locator, formatter in named:
            child._set_scale()
            child.xaxis.set_major_locator(locator)
            child.xaxis.set_major_formatter(formatter)
            child.xaxis.set_minor_locator(NullLocator())
            child.xaxis.set_minor_formatter(NullFormatter())
    if ax.get_xscale() == "log" and lo <= 0:
        positive = x[(x > 0) & (x <= hi)]
        lo = float(positive.min()) if positive.size else hi / 1e3
    ax.set_xlim(lo, hi)
    if scale == "log" and hi / lo < 1e3:  # few decades: plain numbers at 2, 3, 5 too
        for axis in (ax.xaxis.set_major_formatter, ax.xaxis.set_minor_formatter):
            axis(LogFormatter(labelOnlyBase=False))
    data = ax.transData
    for artist in ax.get_children():  # labels and markers of points outside the range
        where = getattr(artist, "xycoords", None)
        if isinstance(artist, Annotation) and getattr(where, "_x", where) in ("data", data):
            inside = lo <= artist.xy[0] <= hi
        elif isinstance(artist, Line2D) and not artist.get_clip_on():
            xs = np.asarray(artist.get_xdata(), dtype=float)
            inside = bool(np.any((xs >= lo) & (xs <= hi))) or xs.size == 0
        else:
            continue
        if not inside:
            artist.set_visible(False)


def _y_scale(ax, scale: str) -> None:
    _, y = _points(ax)
    if scale == "log" and y.size and y.min() < 0:
        linear = SYMLOG_SHARE * float(np.abs(y).max())
        ax.set_yscale("symlog", linthresh=linear)
        note = ax.get_title(loc="left")  # the reader is told where the axis is linear
        join = "   " if note else ""
        add_note(ax, f"{note}{join}(symmetric log axis: linear within ±{linear:.2g})")
    else:
        ax.set_yscale(scale)


def _fit_y(ax, limits: tuple[float, float]) -> None:
    """Narrow the value axis to the curves inside the x limits, within ``limits``."""
    x, y = _points(ax)
    lo, hi = sorted(ax.get_xlim())
    y = y[(x >= lo) & (x <= hi)]
    log = ax.get_yscale() == "log"
    if log:
        y = y[y > 0]
    if y.size == 0:
        return
    a, b = float(y.min()), float(y.max())
    if log:
        span = max(np.log10(b / a), 1.0)
        a, b = a * 10.0 ** (-0.08 * span), b * 10.0 ** (0.08 * span)
    else:
        pad = 0.05 * (b - a) or 0.05 * abs(b) or 1.0
        a, b = a - pad, b + pad
    floor, top = sorted(limits)
    if not log or floor > 0:
        a, b = max(a, floor), min(b, top)
    if a < b:
        ax.set_ylim(a, b)


def save_as(fig: Figure, file, fmt: str) -> None:
    """Write ``fig`` as ``fmt`` (``png``, ``svg``, ``pdf``) to the binary ``file``.

    PNG: :func:`~.style.save_figure` (no metadata). SVG: no date, clip-path ids salted with
    :data:`SVG_SALT`, text as paths (no font needed to view it). PDF: no creation or
    modification date. Saving the same figure twice gives the same bytes in each format.
    """
    if fmt == "png":
        save_figure(fig, file)
    elif fmt == "svg":
        with rc_context({"svg.hashsalt": SVG_SALT, "svg.fonttype": "path"}):
            fig.savefig(file, format="svg", metadata={"Date": None})
    elif fmt == "pdf":
        fig.savefig(file, format="pdf", metadata={"CreationDate": None, "ModDate": None})
    else:
        raise ValueError(f"`fmt` must be png, svg or pdf; got {fmt!r}")
