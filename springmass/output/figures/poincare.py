"""The Poincaré section of a periodically forced run: one dot per forcing period."""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .style import (
    add_legend,
    add_note,
    darker,
    dof_color,
    fmt_count,
    new_figure,
    panels,
    sequence_colors,
    style_axes,
    subscript,
)


def poincare_figure(section, integrator: str, distinct: list[int], title: str) -> Figure:
    """Velocity against displacement at ``t = j T``, one panel per DOF: the method's points
    as dots, the reference's as small crosses (a periodic response leaves as many points as
    periods it spans, a chaotic one a folded cloud).

    Parameters
    ----------
    section : springmass.nonlinear.poincare.PoincareSection
    integrator : str
        The method's name (``"exact"``: the reference alone).
    distinct : list of int
        The method's distinct points per initial state, for the subtitle.
    title : str
        Scenario title.
    """
    m, p, n = section.x.shape
    counts = ", ".join(str(c) for c in distinct)
    subtitle = (
        f"state once per forcing period T = {section.period:.6g} s after "
        f"{fmt_count(section.transient_periods, 'period')}: {fmt_count(p, 'point')}, "
        f"{counts} distinct"
    )
    fig = new_figure(title, subtitle)
    axes, _, legend_ax = panels(fig, n, sharex=False)
    colors = [dof_color(0)] if m == 1 else sequence_colors(m)
    for j, ax in enumerate(axes):
        for i in range(m):
            color = colors[i] if m > 1 else dof_color(j)
            if integrator != "exact":
                ax.plot(
                    section.x[i, :, j],
                    section.v[i, :, j],
                    ls="none",
                    marker="o",
                    ms=4,
                    color=color,
                    alpha=0.8,
                    zorder=3,
                )
            ax.plot(
                section.x_exact[i, :, j],
                section.v_exact[i, :, j],
                ls="none",
                marker="x",
                ms=4,
                color=darker(color),
                zorder=4,
            )
        x, v = ("x", "v") if n == 1 else (f"x{subscript(j + 1)}", f"v{subscript(j + 1)}")
        style_axes(ax, f"displacement {x} [m]", f"velocity {v} [m/s]")
        if n > 1:
            add_note(ax, f"DOF {j + 1}")
    color = dof_color(0)
    handles = []
    if integrator != "exact":
        handles.append(Line2D([], [], ls="none", marker="o", color=color, label=integrator))
    handles.append(Line2D([], [], ls="none", marker="x", color=darker(color), label="reference"))
    if m > 1:
        handles += [
            Line2D([], [], color=c, lw=3.0, label=f"initial state {i + 1}")
            for i, c in enumerate(colors)
        ]
    add_legend(legend_ax, handles)
    return fig
