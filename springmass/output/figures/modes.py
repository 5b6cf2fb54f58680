"""The figure of the mass-normalised undamped mode shapes, one panel per mode."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure

from .style import (
    SEPARATOR,
    add_legend,
    add_note,
    fmt_number,
    new_figure,
    panels,
    sequence_colors,
    style_axes,
)

if TYPE_CHECKING:
    from ...results import ModalResult

__all__ = [
    "mode_shapes_figure",
]

#: Most modes in one figure: the lowest ones.
MAX_MODES = 6


def _mode_label(modes: ModalResult, i: int) -> str:
    omega = float(modes.natural_frequencies[i])
    zeta = float(modes.damping_ratios[i])
    if omega == 0:
        return f"mode {i + 1}: rigid body (ω = 0)"
    text = f"mode {i + 1}: ω = {fmt_number(omega)} rad/s"
    return text + (f", ζ = {fmt_number(zeta, 3)}" if np.isfinite(zeta) else "")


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
    fig = new_figure(title, SEPARATOR.join(parts))
    axes, bottom, legend_ax = panels(fig, shown.size, sharex=True)
    dof = np.arange(1, n + 1)
    limit = 1.15 * float(np.max(np.abs(phi[:, shown])))
    handles = []
    for ax, is_bottom, i, color in zip(axes, bottom, shown, sequence_colors(shown.size)):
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
        style_axes(
            ax,
            "degree of freedom j (mass index) [-]" if is_bottom else None,
            r"mode shape $\varphi_j$ [kg$^{-1/2}$]",
        )
        add_note(ax, f"mode {i + 1}")
    axes[0].set_xlim(0.6, n + 0.4)
    axes[0].set_xticks(dof if n <= 20 else np.unique(np.linspace(1, n, 11).round()))
    add_legend(legend_ax, handles)
    return fig
