"""The animation's figure: the system drawn moving above its displacement trace.

One :class:`AnimationFigure` draws every frame. What does not move (title, axes, ticks,
labels, the whole run's faint trace, walls and ground when they stand still) is drawn once;
each frame restores that background and draws only the moving artists on it (blitting, as
``matplotlib.animation`` does on screen), ~10x less work than drawing the whole figure; the
clock is pasted from characters rendered once (:mod:`.clock`).
The geometry comes from :mod:`springmass.output.scene`; the frames from
:class:`springmass.app.animate.Motion`.
"""

from __future__ import annotations

import math
import textwrap

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from .. import scene
from ..decimate import decimate
from .clock import Clock
from .style import darker, dof_color, fmt_number

#: Frame size [in] and resolution [dots per inch]: 800 x 450 px.
FIGSIZE, DPI = (8.0, 4.5), 100
#: Longest line of the title [characters] (two lines at the most).
TITLE_WIDTH = 85
#: Spacing of the ground's hatch marks [drawing units].
HATCH = 0.12
INK = "0.15"
#: Buckets of the decimated trace (two points each): ~1 per pixel column of the trace.
TRACE_BUCKETS = 400


def _hatch(x0: float, x1: float, y: float, shift: float, down: bool = True) -> np.ndarray:
    """Slanted hatch marks below (``down``) the line ``y`` from ``x0`` to ``x1``, moved by
    ``shift``: segments of shape (k, 2, 2)."""
    start = math.floor((x0 - shift) / HATCH) * HATCH + shift
    xs = np.arange(start, x1, HATCH)
    xs = xs[xs >= x0 - 1e-12]
    depth = -0.07 if down else 0.07
    return np.stack(
        [
            np.column_stack([xs, np.full_like(xs, y)]),
            np.column_stack([xs - 0.07, np.full_like(xs, y + depth)]),
        ],
        axis=1,
    )


def _length(metres: float) -> str:
    """``metres`` in m, mm or um, to 3 significant figures."""
    for unit, factor in (("m", 1.0), ("mm", 1e-3), ("um", 1e-6)):
        if abs(metres) >= factor or unit == "um":
            return f"{fmt_number(metres / factor, 3)} {unit}"
    raise AssertionError


def _strokes(segments) -> tuple[np.ndarray, np.ndarray]:
    """``(xs, ys)`` of separate strokes (arrays of shape (k, 2)) as one line, split by nan."""
    if not segments:
        return np.empty(0), np.empty(0)
    gap = np.full((1, 2), np.nan)
    points = np.concatenate([part for seg in segments for part in (seg, gap)])
    return points[:, 0], points[:, 1]


def _wall_marks(x: float, y0: float, y1: float, right: bool) -> np.ndarray:
    ys = np.arange(y0, y1 + 1e-9, HATCH)
    dx = 0.07 if right else -0.07
    return np.stack(
        [
            np.column_stack([np.full_like(ys, x), ys]),
            np.column_stack([np.full_like(ys, x + dx), ys - 0.07]),
        ],
        axis=1,
    )


class AnimationFigure:
    """The figure of an animation and its frames.

    Parameters
    ----------
    lay : scene.Layout
    motion : springmass.app.animate.Motion
        Frame times, displacements and ground motion.
    title, subtitle : str
    """

    def __init__(self, lay: scene.Layout, motion, title: str, subtitle: str):
        self.lay, self.motion = lay, motion
        self.scale, self.ground_scale = scene.drawing_scales(
            motion.x, motion.ground, motion.absolute
        )
        self.fig = fig = Figure(figsize=FIGSIZE, dpi=DPI)
        self.canvas = FigureCanvasAgg(fig)
        lines = textwrap.wrap(title, TITLE_WIDTH, max_lines=2, placeholder=" ...") or [""]
        fig.text(
            0.5,
            0.98,
            "\n".join(lines),
            ha="center",
            va="top",
            fontsize=11,
            fontweight="bold",
            parse_math=False,
            linespacing=1.15,
        )
        fig.text(
            0.5,
            0.98 - 0.047 * len(lines),
            subtitle,
            ha="center",
            va="top",
            fontsize=8.5,
            color="0.3",
            parse_math=False,
        )
        # the clock and the notes on a band of their own above the scene, never over it
        self.band = 0.98 - 0.047 * len(lines) - 0.05
        self.ax = ax = fig.add_axes((0.03, 0.45, 0.94, self.band - 0.46))
        self.trace = tr = fig.add_axes((0.1, 0.1, 0.86, 0.3))
        self.animated: list = []
        # the clock shows as many decimals as one frame's step of simulated time needs
        self._decimals = min(4, max(0, math.ceil(-math.log10(motion.interval))))
        moving_ground = bool(np.any(motion.ground))
        self._scene_axes(ax, moving_ground)
        self._trace_axes(tr)
        for artist in self.animated:
            artist.set_animated(True)
        self._update(0)  # the still artists' places, drawn once into the background
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(fig.bbox)

    # --- building ---------------------------------------------------------------------

    def _scene_axes(self, ax, moving_ground: bool) -> None:
        lay = self.lay
        ax.set_axis_off()
        ax.set_aspect("equal", adjustable="box", anchor="C")
        travel = scene.TRAVEL * scene.PITCH
        half_h = 0.5 * scene.BLOCK_HEIGHT
        self.floor = -half_h - 0.02
        if moving_ground:
            travel *= 2  # the ground's own travel on top of the masses'
        if lay.chain:
            right = lay.wall_x[1] if lay.right_wall else lay.rest[-1, 0] + 0.6
            x0, x1 = -0.25 - travel, right + 0.25 + travel
            ax.set_xlim(x0, x1)
            ax.set_ylim(self.floor - 0.15, half_h + 0.2)
        else:
            bottom = float(lay.rest[-1, 1])
            x0, x1 = scene.PITCH - 0.5 - travel, scene.PITCH + 0.5 + travel
            ax.set_xlim(x0, x1)
            ax.set_ylim(bottom + self.floor - 0.15, half_h + 0.2)
        self.ground_span = (x0, x1)
        # ground, tracks and walls, then their hatching: two lines, strokes split by nan
        self.moving_ground = moving_ground
        self.frame_lines = [
            self._add(ax.add_line(Line2D([], [], color=INK, lw=width)), moving_ground)
            for width in (1.4, 0.8)
        ]
        self.rows = np.unique(lay.rest[:, 1]) if not lay.chain else np.zeros(1)
        self.wall_sides = [
            (x, side == 1)
            for side, x in enumerate(lay.wall_x)
            if lay.chain and (side == 0 or lay.right_wall)
        ]
        # springs and dashpots: one line, its strokes separated by nan
        self.link_line = self._add(ax.add_line(Line2D([], [], color=INK, lw=1.1)), True)
        pairs = {(link.left, link.right) for link in lay.springs} & {
            (link.left, link.right) for link in lay.dampers
        }
        self.links = []
        for kind, links in (("spring", lay.springs), ("dashpot", lay.dampers)):
            for link in links:
                both = (link.left, link.right) in pairs
                y = (scene.OFFSET if kind == "spring" else -scene.OFFSET) if both else 0.0
                self.links.append((kind, link, y))
        self.blocks = []
        for j, (x, y) in enumerate(lay.rest):
            colour = dof_color(j)
            block = Rectangle(
                (0, 0),
                scene.BLOCK_WIDTH,
                scene.BLOCK_HEIGHT,
                facecolor=colour,
                edgecolor=darker(colour),
                lw=1.2,
                zorder=3,
            )
            ax.add_patch(block)
            self.blocks.append(self._add(block, True))
            # the name at the rest position, still (text is the dearest thing to redraw)
            ax.text(
                x,
                y + self.floor - 0.1,
                f"m{j + 1}",
                ha="center",
                va="top",
                fontsize=8,
                color=darker(colour),
                fontweight="bold",
            )
        self.clock = Clock(self.fig, 0.03, self.band, self._decimals, float(self.motion.t[-1]))
        self.fig.text(
            0.97,
            self.band,
            self._note(),
            ha="right",
            va="top",
            fontsize=7.5,
            color="0.3",
            parse_math=False,
        )

    def _note(self) -> str:
        lay, motion = self.lay, self.motion
        share = f"{scene.TRAVEL:g} of the spacing"
        if self.scale == self.ground_scale:
            peak = scene.TRAVEL * scene.PITCH / self.scale
            lines = [f"largest displacement {_length(peak)} drawn as {share}"]
        else:
            peaks = [scene.TRAVEL * scene.PITCH / s for s in (self.scale, self.ground_scale)]
            lines = [
                f"relative motion: {_length(peaks[0])} drawn as {share}",
                f"ground, to its own scale: {_length(peaks[1])} drawn as {share}",
            ]
        if not lay.chain:
            lines.append("not a chain: one track per mass, springs not drawn")
        elif not lay.damping_drawn:
            lines.append("damping not drawn (C is not a chain of dashpots)")
        if np.any(motion.ground):
            lines.append("walls and ground move with the base: y(t)")
        return "\n".join(lines)

    def _add(self, artist, moving: bool):
        """``artist`` (already in its axes), kept for every frame when ``moving``."""
        if moving:
            self.animated.append(artist)
        return artist

    def _trace_axes(self, tr) -> None:
        m = self.motion
        base = bool(np.any(m.ground)) or m.base
        self.curves = []
        n = self.lay.n_dof
        # the run's points drawn: as many as the trace is wide, with every extreme kept
        self.shown = decimate(m.run_t.size, m.run_x, buckets=TRACE_BUCKETS)
        for j in range(self.lay.n_dof):
            colour = dof_color(j)
            tr.plot(m.run_t[self.shown], m.run_x[self.shown, j], color=colour, lw=0.8, alpha=0.25)
            self.curves.append(
                self._add(tr.plot([], [], color=colour, lw=1.4, label=f"x{j + 1}")[0], True)
            )
        self.dots = self._add(
            tr.scatter(
                np.zeros(n), np.zeros(n), s=16, c=[dof_color(j) for j in range(n)], zorder=3
            ),
            True,
        )
        self.cursor = self._add(tr.axvline(0.0, color="0.4", lw=0.8), True)
        tr.set_xlim(m.run_t[0], m.run_t[-1])
        tr.set_xlabel("time t [s]", fontsize=9)
        tr.set_ylabel(
            "z = x - y [m]\n(relative to ground)" if base else "displacement x [m]", fontsize=9
        )
        tr.tick_params(labelsize=8)
        tr.grid(True, color="0.88", lw=0.6)
        if n <= 10:
            tr.legend(loc="upper right", fontsize=7, ncols=min(n, 5), framealpha=0.9)

    # --- frames -----------------------------------------------------------------------

    def geometry(self, i: int) -> tuple[np.ndarray, float]:
        """Block centres, shape (n, 2) [drawing units], and the ground's drawn shift, of
        frame ``i``."""
        m = self.motion
        return (
            scene.block_centres(
                self.lay, self.scale * m.x[i] + self.ground_scale * m.ground[i] * m.influence
            ),
            self.ground_scale * float(m.ground[i]),
        )

    def _frame_paths(self, shift: float) -> list[tuple[np.ndarray, np.ndarray]]:
        """``(xs, ys)`` of the ground, tracks and walls, and of their hatch marks, moved by
        ``shift`` [drawing units]."""
        x0, x1 = self.ground_span
        top = 0.5 * scene.BLOCK_HEIGHT + 0.12
        lines, marks = [], []
        for y in self.rows + self.floor:
            lines.append(np.array([[x0, y], [x1, y]]))
            marks.append(_hatch(x0, x1, y, shift))
        for x, right in self.wall_sides:
            lines.append(np.array([[x + shift, self.floor], [x + shift, top]]))
            marks.append(_wall_marks(x + shift, self.floor + 0.07, top, right))
        return [_strokes(lines), _strokes([m for part in marks for m in part])]

    def _link_path(self, centres: np.ndarray, shift: float) -> tuple[np.ndarray, np.ndarray]:
        xs, ys = [], []
        for kind, link, y in self.links:
            a, b = scene.link_ends(self.lay, link, centres, shift)
            if kind == "spring":
                px, py = scene.zigzag(a, b, y)
            else:
                px, py = scene.dashpot(a, b, y, scene.PITCH - scene.BLOCK_WIDTH)
            xs += [px, [np.nan]]
            ys += [py, [np.nan]]
        return (np.concatenate(xs), np.concatenate(ys)) if xs else (np.empty(0), np.empty(0))

    def _update(self, i: int) -> None:
        m = self.motion
        centres, shift = self.geometry(i)
        if self.moving_ground or i == 0:
            for line, path in zip(self.frame_lines, self._frame_paths(shift)):
                line.set_data(*path)
        self.link_line.set_data(*self._link_path(centres, shift))
        for block, (cx, cy) in zip(self.blocks, centres):
            block.set_xy((cx - 0.5 * scene.BLOCK_WIDTH, cy - 0.5 * scene.BLOCK_HEIGHT))
        t = float(m.t[i])
        shown = self.shown
        k = int(np.searchsorted(m.run_t[shown], t, side="right"))
        for j, curve in enumerate(self.curves):
            curve.set_data(
                np.append(m.run_t[shown[:k]], t), np.append(m.run_x[shown[:k], j], m.x[i, j])
            )
        self.dots.set_offsets(np.column_stack([np.full(m.x.shape[1], t), m.x[i]]))
        self.cursor.set_xdata([t, t])

    def frame(self, i: int) -> np.ndarray:
        """Frame ``i`` as RGBA pixels, shape (height, width, 4), uint8: a view of the
        canvas, valid until the next frame is drawn (copy it to keep it)."""
        t = float(self.motion.t[i])
        self.clock.prepare(self.canvas, self.background, t)
        self.canvas.restore_region(self.background)
        self._update(i)
        renderer = self.canvas.get_renderer()
        for artist in self.animated:
            artist.draw(renderer)
        self.clock.draw(self.canvas, t)
        return np.asarray(self.canvas.buffer_rgba())

    def pixel_of(self, xy) -> np.ndarray:
        """Pixel (column, row from the top) of scene point ``xy`` [drawing units]."""
        col, row = self.ax.transData.transform(np.asarray(xy, dtype=float))
        return np.array([col, self.fig.bbox.height - row])
