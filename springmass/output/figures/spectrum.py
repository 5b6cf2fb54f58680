"""The response spectrum of a ground-acceleration record: PSA and Sd against period."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter

from .style import (
    RESONANCE,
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
    from ...results import ResponseSpectrum

__all__ = ["spectrum_figure"]


def spectrum_figure(rs: ResponseSpectrum, title: str, record: str, log_periods: bool) -> Figure:
    """Pseudo-spectral acceleration (top) and spectral displacement (bottom) against the
    oscillator period, one curve per damping ratio, the peak PSA of each marked.

    Parameters
    ----------
    rs : ResponseSpectrum
        ``psa`` [m/s^2] and ``sd`` [m] of shape (d, p) over ``periods`` [s].
    title : str
        Scenario title.
    record : str
        What the record is (its file and samples), for the subtitle.
    log_periods : bool
        Draw the period axis on a log scale (log-spaced periods).

    Returns
    -------
    matplotlib.figure.Figure
    """
    subtitle = SEPARATOR.join(
        [
            record,
            f"{rs.periods.size} periods from {fmt_number(rs.periods[0])} to "
            f"{fmt_number(rs.periods[-1])} s",
            "exact for the piecewise-linear record (Nigam and Jennings 1969)",
        ]
    )
    fig = new_figure(title, subtitle)
    (top, bottom), _, legend_ax = panels(fig, 2, sharex=True)
    colors = sequence_colors(rs.damping_ratios.size)
    handles = []
    for i, (zeta, color) in enumerate(zip(rs.damping_ratios, colors)):
        j = int(np.argmax(rs.psa[i]))
        label = (
            f"ζ = {fmt_number(zeta, 3)}: peak PSA {fmt_number(rs.psa[i, j])} m/s² "
            f"at T = {fmt_number(rs.periods[j])} s"
        )
        handles += top.plot(rs.periods, rs.psa[i], color=color, lw=2.2, label=label)
        top.plot(rs.periods[j], rs.psa[i, j], color=color, mec="k", ls="none", **RESONANCE)
        bottom.plot(rs.periods, rs.sd[i], color=color, lw=2.2)
    for ax in (top, bottom):
        if log_periods:
            ax.set_xscale("log")
            ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))  # 0.1, not 10^-1
        ax.set_ylim(bottom=0.0)
    style_axes(top, None, r"pseudo-acceleration $\omega^2 S_d$ [m/s$^2$]")
    style_axes(bottom, "oscillator period T [s]", r"spectral displacement $S_d$ [m]")
    add_note(top, "PSA: ω² times the peak relative displacement")
    add_note(bottom, "Sd: peak |z| of the oscillator relative to the ground")
    add_legend(legend_ax, handles, "damping ratio")
    return fig
