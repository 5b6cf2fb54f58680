"""The animation's clock, ``t = 12.34 s``, drawn from pieces rendered once.

A Text artist lays out and renders its string at every draw (~1.5 ms here, a third of a
frame's drawing), and the clock's string is new every frame. Its label ``t =`` and unit
``s`` are still, so they are drawn into the background; the number is right-aligned in
slots one character wide (the digits of DejaVu Sans share one advance), and each slot
keeps the pixels of every character it has shown: rendered the first time (on a clean
background, so that no neighbour's pixels are kept with it), restored afterwards. Over an
animation some 30 characters are rendered instead of one string a frame; every frame is
made of the same patches, so the bytes stay deterministic.
"""

from __future__ import annotations

import math

from matplotlib.transforms import Bbox


class Clock:
    """The clock at figure point ``(x, y)`` (top left, figure fractions), ``decimals``
    after the point, wide enough for ``t_max`` [s]."""

    def __init__(self, fig, x: float, y: float, decimals: int, t_max: float, fontsize=11):
        self.fig = fig
        renderer = fig.canvas.get_renderer()
        width_px = fig.bbox.width
        style = dict(va="top", ha="left", fontsize=fontsize)
        probe = fig.text(x, y, "", **style)

        def width(s: str) -> float:
            probe.set_text(s)
            return probe.get_window_extent(renderer).width

        self.format = f"{{:.{decimals}f}}"
        digit = width("00") - width("0")
        point = width("0.0") - width("00") if decimals else 0.0
        left = x * width_px + width("t = 0") - width("0")
        widest = self.format.format(max(t_max, 0.0))
        right = left + sum(point if c == "." else digit for c in widest)
        probe.set_text("0123456789.")
        extent = probe.get_window_extent(renderer)
        bottom, top = math.floor(extent.y0) - 1, math.ceil(extent.y1) + 1
        probe.remove()
        fig.text(x, y, "t =", **style)
        fig.text(right / width_px, y, " s", **style)
        # slot i from the right: its left edge [px] and box (whole pixels, edges shared)
        self.slots = []
        edge = right
        for c in reversed(widest):
            start = edge - (point if c == "." else digit)
            box = Bbox.from_extents(math.floor(start), bottom, math.floor(edge), top)
            self.slots.append((start / width_px, box))
            edge = start
        self.pen = fig.text(0.0, y, "", animated=True, **style)
        self.patches: dict[tuple[int, str], object] = {}

    def _characters(self, t: float) -> list[tuple[int, str]]:
        s = self.format.format(t)[-len(self.slots) :]
        return list(enumerate(reversed(s)))

    def prepare(self, canvas, background, t: float) -> None:
        """Render the characters of time ``t`` [s] that no slot has shown yet; leaves the
        canvas in any state (the frame restores its background next)."""
        renderer = canvas.get_renderer()
        for slot, c in self._characters(t):
            if (slot, c) in self.patches:
                continue
            canvas.restore_region(background)
            x, box = self.slots[slot]
            self.pen.set_x(x)
            self.pen.set_text(c)
            self.pen.draw(renderer)
            self.patches[slot, c] = canvas.copy_from_bbox(box)

    def draw(self, canvas, t: float) -> None:
        """Paste time ``t`` [s] (prepared) into the canvas."""
        for key in self._characters(t):
            canvas.restore_region(self.patches[key])
