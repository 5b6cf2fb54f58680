"""A command's figure files under ``plots:``: the figures chosen, each in every format.

The analyses list their figures as ``name.png`` drawn by :func:`~.render.png`;
:func:`figure_files` keeps those that ``plots.figures`` names and writes each in every
format of ``plots.format``, drawn with the view of ``plots:`` (size, dpi, ranges, scales;
see :mod:`.figures.adjust`). Under the default options the files are returned as they
came, so that the bytes are those of a scenario without ``plots:``.
"""

from __future__ import annotations

import io
from pathlib import PurePosixPath

from .plot_options import PlotOptions
from .render import Deferred, _draw_png

__all__ = ["draw_figure", "figure_files"]


def figure_files(files: dict, options: PlotOptions) -> dict:
    """``files`` (name to bytes or :class:`~.render.Deferred`) with every ``*.png`` figure
    kept or dropped by ``options.figures`` and drawn once per ``options.formats``, in order."""
    if options.figures is None and options.formats == ("png",) and not options.changes_view:
        return files
    out = {}
    for name, content in files.items():
        path = PurePosixPath(name)
        figure = isinstance(content, Deferred) and content.make is _draw_png
        if not figure or path.suffix != ".png":
            out[name] = content
            continue
        if not options.draws(path.stem):
            continue
        build, *args = content.args
        for fmt in options.formats:
            key = str(path.with_suffix(f".{fmt}"))
            out[key] = Deferred(draw_figure, (fmt, options, path.stem, build, *args))
    return out


def draw_figure(fmt: str, options: PlotOptions, stem: str, build, *args) -> bytes:
    """The bytes of the figure ``build(*args)`` in ``fmt``, adjusted by ``options``."""
    from .figures.adjust import adjust, save_as

    fig = build(*args)
    adjust(fig, options, stem)
    buffer = io.BytesIO()
    save_as(fig, buffer, fmt)
    return buffer.getvalue()
