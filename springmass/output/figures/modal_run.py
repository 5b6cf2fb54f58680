"""The displacement figure of a large model's modal run (:class:`~springmass.results.ModalRun`):
one panel per output DOF (at most :data:`~.time.MAX_PANELS`, evenly spread), no exact curve
(there is no full-model solution), the truncation in the subtitle."""

from __future__ import annotations

from typing import TYPE_CHECKING

from matplotlib.figure import Figure

from .style import (
    SEPARATOR,
    dof_color,
    fmt_number,
    new_figure,
    panels,
    spread_indices,
    style_axes,
    subscript,
)
from .time import MAX_PANELS, thin_curve

if TYPE_CHECKING:
    from ...results import ModalRun


def modal_displacement_figure(run: ModalRun, title: str) -> Figure:
    """Displacement [m] of each shown output DOF against time [s]."""
    shown = spread_indices(run.dofs.size, MAX_PANELS)
    tr = run.truncation
    parts = [
        run.integrator,
        f"step {fmt_number(run.step)} s",
        f"static residual {tr['static_residual']:.2g} at the output DOFs",
        f"forcing {fmt_number(run.force.omega)} rad/s",
    ]
    if shown.size < run.dofs.size:
        parts.append(f"{shown.size} of {run.dofs.size} output DOFs")
    fig = new_figure(title, SEPARATOR.join(parts))
    axes, bottom, _ = panels(fig, shown.size, sharex=True)
    for ax, c, is_bottom in zip(axes, shown, bottom):
        j = int(run.dofs[c])
        ax.plot(*thin_curve(run.t, run.x[:, c]), color=dof_color(j), lw=1.6)
        style_axes(ax, "time t [s]" if is_bottom else None, f"x{subscript(j + 1)} [m]")
    return fig
