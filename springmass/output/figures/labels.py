"""Markers and labels of the resonances and antiresonances on an amplitude axis.

Resonances are filled circles in their DOF's colour, antiresonances hollow triangles; a
point beyond the axis limits (an infinite peak, an exact zero) is a triangle pinned to the
edge. Points close in ratio form a group with one label; the highest peaks (deepest
notches) are labelled first, never closer than :data:`LABEL_SPACING`, so that labels
never pile up on a dense sweep.
"""

from __future__ import annotations

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.transforms import Bbox, blended_transform_factory

from .style import ANTIRESONANCE, NEUTRAL, NOTE_SIZE, RESONANCE, darker, dof_color, subscript

__all__ = [
    "choose_labelled",
    "drop_colliding",
    "group_points",
    "infinite_entry",
    "mark_group",
    "mark_point",
    "marker_entry",
]

#: Sweep labels: at most this many groups of peaks (and of notches) get one, with at most
#: this many ``|X_j|`` lines and this many ratios listed (beyond: a range, ``+ k more``).
MAX_LABELLED_GROUPS, MAX_LABEL_LINES, MAX_LABEL_RATIOS = 8, 3, 3
#: Least distance between two labels of one kind, as a fraction of the axes width.
LABEL_SPACING = 0.1
#: Least gap [px] between two label boxes on the drawn figure, and most layout passes spent
#: removing the labels that would collide (:func:`drop_colliding`).
LABEL_GAP, LAYOUT_PASSES = 2.0, 4


def group_points(points, width: float) -> list[list]:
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
        f"|X{subscript(p.dof)}| = {_amplitude_text(p.amplitude)}"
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


def mark_point(ax, point, lims, style: dict) -> tuple[tuple, object, int]:
    """A marker of ``style`` at ``point``, a triangle instead where it is pinned to an edge;
    returns its position as :func:`_position` does."""
    xy, transform, pinned = _position(ax, point, lims)
    if pinned:
        style = {**style, "marker": "^" if pinned > 0 else "v"}
    ax.plot(*xy, transform=transform, ls="none", clip_on=False, zorder=5, **style)
    return xy, transform, pinned


def marker_entry(label: str, style: dict, mfc="0.7") -> Line2D:
    """A legend entry for markers of ``style`` in every colour: drawn neutral."""
    return Line2D([], [], ls="none", mec=NEUTRAL, mfc=mfc, label=label, **style)


def infinite_entry(resonances, style: dict) -> list:
    """The legend entry of infinite peaks (on the top edge), if ``resonances`` have one."""
    if all(np.isfinite(p.amplitude) for p in resonances):
        return []
    return [marker_entry(r"$|X| = \infty$ (undamped): top edge", {**style, "marker": "^"})]


def _x_fraction(ax, x: float) -> float:
    """Where data ``x`` lies across the axes, 0 (left) to 1 (right), on any x scale."""
    return float((ax.transScale + ax.transLimits).transform((x, 1.0))[0])


def choose_labelled(ax, groups: list, resonance: bool) -> set[int]:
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


def mark_group(ax, group: list, lims, resonance: bool, label: bool = True):
    """A marker per point of ``group`` and, with ``label``, one label by its highest
    (resonances) or lowest (antiresonances) point: the label's Annotation (else ``None``)."""
    anchors = []
    for p in group:
        color = dof_color(p.dof - 1)
        style = (
            {**RESONANCE, "mfc": color, "mec": darker(color)}
            if resonance
            else {**ANTIRESONANCE, "mfc": "white", "mec": color}
        )
        xy, transform, pinned = mark_point(ax, p, lims, style)
        height = pinned * np.inf if pinned else np.log10(p.amplitude)
        anchors.append((height, xy, transform, pinned))
    if not label:
        return None
    _, xy, transform, pinned = (max if resonance else min)(anchors, key=lambda a: a[0])
    color = darker(dof_color(group[0].dof - 1)) if len(group) == 1 else "0.15"
    return ax.annotate(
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


def _box(label, renderer):
    """The window extent [px] of a label with its rounded box."""
    patch = label.get_bbox_patch()
    text = label.get_window_extent(renderer)
    return text if patch is None else Bbox.union([text, patch.get_window_extent(renderer)])


def drop_colliding(fig, labels: list) -> list:
    """Remove every label of ``labels`` (Annotations, most important first) whose box
    overlaps (within :data:`LABEL_GAP` px) that of a label kept before it, measured on the
    laid-out figure; the labels kept, in order.

    Removing a label can only give the axes more room (the layout is redone and checked
    again, at most :data:`LAYOUT_PASSES` times), so that the labels of the saved figure
    never collide, however dense the sweep.
    """
    kept = list(labels)
    for _ in range(LAYOUT_PASSES):
        if len(kept) < 2:
            break
        boxes = _measure(fig, kept)
        survivors, taken = [], []
        for label, box in zip(kept, boxes):
            if any(box.overlaps(b) for b in taken):
                label.remove()
            else:
                taken.append(box)
                survivors.append(label)
        if len(survivors) == len(kept):
            break
        kept = survivors
    return kept


def _measure(fig, labels: list) -> list:
    """The boxes [px] of ``labels`` on ``fig`` laid out as it will be saved, each padded by
    half of :data:`LABEL_GAP`.

    Constrained layout starts from the axes' current positions, so a figure laid out twice
    is not the figure laid out once: every axes (and child axes: the natural frequencies'
    top axis) gets its position back after the measure, and the saved figure is the one
    measured (and, where no label collides, the bytes of a figure never measured).
    """
    every = [a for ax in fig.axes for a in (ax, *ax.child_axes)]
    positions = [
        (a, a.get_position(original=True).frozen(), a.get_position().frozen()) for a in every
    ]
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = [_box(label, renderer).padded(LABEL_GAP / 2) for label in labels]
    for a, original, active in positions:  # the public set_position would fix them in place
        a._set_position(original, which="original")
        a._set_position(active, which="active")
    return boxes
