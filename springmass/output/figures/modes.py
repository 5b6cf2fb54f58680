"""The figures of the mass-normalised undamped mode shapes: every mode, a grid of small
panels per page (:data:`MODES_PER_PAGE`), at most :data:`MAX_MODE_PAGES` pages.

A chain's walls are drawn as fixed ends: the shape is 0 there, so the line runs from the
wall to the first mass (and from the last mass to the right wall), as in a textbook's
string of beads. A matrix system says nothing of where its supports are: no walls, and
the subtitle says so.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from .style import (
    SEPARATOR,
    add_legend,
    add_note,
    fmt_number,
    new_figure,
    sequence_colors,
    style_axes,
)

if TYPE_CHECKING:
    from ...results import ModalResult
    from ...system import LinearSystem

__all__ = [
    "MAX_MODE_PAGES",
    "MODES_PER_PAGE",
    "mode_pages",
    "mode_shapes_figure",
    "walls_of",
]

#: Modes on one page (a grid of at most 4 rows of 3), and most pages: the lowest
#: ``MODES_PER_PAGE * MAX_MODE_PAGES`` modes are drawn, ``modes.csv`` has every one.
MODES_PER_PAGE, MAX_MODE_PAGES = 12, 4
#: Width of a wall's hatched block [DOF index units].
WALL_WIDTH = 0.22
#: Most panels whose modes a legend names; more panels name theirs in their notes.
LEGEND_MODES = 6


def walls_of(system: LinearSystem) -> tuple[bool, bool] | None:
    """``(left, right)``: whether a wall holds each end of a chain (a spring or dashpot joins
    it to the end mass) or of one DOF (its spring and dashpot, on the left); ``None`` for a
    matrix system of several DOF, whose supports are not known."""
    chain = system.elements
    n = system.n_dof
    if chain is None:
        return (bool(system.K[0, 0] > 0 or system.C[0, 0] > 0), False) if n == 1 else None

    def joined(i: int) -> bool:
        return bool(chain.springs[i] > 0 or chain.dampers[i] > 0)

    return joined(0), chain.springs.size == n + 1 and joined(n)


def mode_pages(n_modes: int) -> int:
    """How many pages draw ``n_modes`` modes (at most :data:`MAX_MODE_PAGES`)."""
    return min(MAX_MODE_PAGES, max(1, -(-n_modes // MODES_PER_PAGE)))


def _mode_label(modes: ModalResult, i: int) -> str:
    omega = float(modes.natural_frequencies[i])
    zeta = float(modes.damping_ratios[i])
    if omega == 0:
        return f"mode {i + 1}: rigid body (ω = 0)"
    text = f"mode {i + 1}: ω = {fmt_number(omega)} rad/s"
    return text + (f", ζ = {fmt_number(zeta, 3)}" if np.isfinite(zeta) else "")


def _grid(fig: Figure, count: int) -> tuple[list, list, object]:
    """``count`` panels, column by column: one column up to 3, two up to 8, else three.

    Returns the axes, whether each is the lowest of its column, and the top-right axes.
    """
    cols = 1 if count <= 3 else (2 if count <= 8 else 3)
    rows = -(-count // cols)
    grid = fig.add_gridspec(rows, cols)
    axes = []
    for p in range(count):
        axes.append(fig.add_subplot(grid[p % rows, p // rows], sharex=axes[0] if axes else None))
    bottom = [p % rows == rows - 1 or p == count - 1 for p in range(count)]
    return axes, bottom, axes[rows * (cols - 1)]


def _draw_wall(ax, x: float, side: int, limit: float) -> None:
    """A fixed end at ``x``: a thick line with a hatched block outside (``side`` -1 left)."""
    ax.add_patch(
        Rectangle(
            (x if side > 0 else x - WALL_WIDTH, -limit),
            WALL_WIDTH,
            2 * limit,
            facecolor="0.85",
            edgecolor="0.3",
            hatch="///",
            lw=0.0,
            zorder=1,
        )
    )
    ax.axvline(x, color="0.2", lw=2.5, zorder=2)


def mode_shapes_figure(
    modes: ModalResult,
    title: str,
    walls: tuple[bool, bool] | None = None,
    page: int = 1,
) -> Figure:
    """Mass-normalised undamped mode shapes across the DOF index, one small panel per mode.

    Parameters
    ----------
    modes : ModalResult
        Page ``p`` draws modes ``12 (p - 1) + 1`` to ``12 p`` (:data:`MODES_PER_PAGE`).
    title : str
        Scenario title.
    walls : (bool, bool), optional
        Whether a wall holds the left and the right end (:func:`walls_of`): drawn as fixed
        ends, the shape 0 there at DOF index 0 and ``n + 1``. ``None``: a matrix system
        (no walls drawn; the subtitle says so).
    page : int
        1 to :func:`mode_pages`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    phi = np.asarray(modes.mode_shapes, dtype=float)
    n, n_modes = phi.shape
    pages = mode_pages(n_modes)
    if not 1 <= page <= pages:
        raise ValueError(f"`page` must be 1 to {pages} for {n_modes} modes; got {page}")
    shown = np.arange((page - 1) * MODES_PER_PAGE, min(n_modes, page * MODES_PER_PAGE))
    damping = (
        "proportional damping: the modes diagonalise C"
        if modes.proportional
        else r"non-proportional damping: $\zeta$ from the state-space eigenvalues"
    )
    parts = [f"{n} DOF, mass-normalised ($\\Phi^T M \\Phi = I$)", damping, modes.regime]
    if walls is None:
        parts.append("matrix system: its supports are not known, no walls drawn")
    elif walls != (True, True):
        held = {
            (True, False): "a wall at the left end, the right end free",
            (False, True): "a wall at the right end, the left end free",
        }
        parts.append(held.get(tuple(walls), "no wall: both ends free"))
    if pages > 1 or n_modes > MODES_PER_PAGE:
        last = min(n_modes, pages * MODES_PER_PAGE)
        parts.append(
            f"modes {shown[0] + 1} to {shown[-1] + 1} of {n_modes}, page {page} of {pages}"
        )
        if last < n_modes:
            parts.append(f"the lowest {last} drawn; modes.csv has every one")
    fig = new_figure(title, SEPARATOR.join(parts))
    axes, bottom, legend_ax = _grid(fig, shown.size)
    dof = np.arange(1, n + 1)
    limit = 1.15 * float(np.max(np.abs(phi[:, shown])))
    limit = limit if limit > 0 else 1.0
    left, right = walls if walls is not None else (False, False)
    handles, legend = [], shown.size <= LEGEND_MODES
    for ax, is_bottom, i, color in zip(axes, bottom, shown, sequence_colors(shown.size)):
        ax.axhline(0.0, color="0.4", lw=1.0, zorder=1)
        ax.vlines(dof, 0.0, phi[:, i], color=color, lw=3.0, alpha=0.45, zorder=2)
        # the fixed ends: the shape is 0 at a wall, the line runs to it
        for held, x_wall, x_mass, side in ((left, 0, 0, -1), (right, n + 1, n - 1, 1)):
            if held:
                _draw_wall(ax, x_wall, side, limit)
                ax.plot([x_wall, dof[x_mass]], [0.0, phi[x_mass, i]], color=color, lw=2.4)
        handles += ax.plot(
            dof,
            phi[:, i],
            color=color,
            lw=2.4,
            marker="o",
            ms=10 if legend else 7,
            mec="k",
            mew=1.0,
            zorder=3,
            label=_mode_label(modes, i),
        )
        ax.set_ylim(-limit, limit)
        style_axes(
            ax,
            "degree of freedom j (mass index) [-]" if is_bottom else None,
            r"mode shape $\varphi_j$ [kg$^{-1/2}$]" if legend else r"$\varphi_j$ [kg$^{-1/2}$]",
        )
        # a legend of more than LEGEND_MODES entries would stretch its row: notes instead
        add_note(ax, f"mode {i + 1}" if legend else _mode_label(modes, i))
    lo = -WALL_WIDTH - 0.1 if left else 0.6
    hi = n + 1 + WALL_WIDTH + 0.1 if right else n + 0.4
    axes[0].set_xlim(lo, hi)
    axes[0].set_xticks(dof if n <= 20 else np.unique(np.linspace(1, n, 11).round()))
    if legend:
        add_legend(legend_ax, handles)
    return fig
