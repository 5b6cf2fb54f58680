"""The FFT of a run: amplitude spectra of each DOF's response and of the load, and, for an
impact test, the estimated frequency response over the analytic receptance.

Panels with a log amplitude axis sharing one linear frequency axis [rad/s] (the bins are
evenly spaced, and a linear axis shows them so), from 0 to :data:`BAND_FACTOR` times the
highest natural frequency (or a narrow-band load's strongest frequency, when higher), at
most the Nyquist frequency; natural frequencies dotted as in the sweep figures. A broadband
load's spectrum runs on beyond that: ``fft.csv`` has every bin.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..decimate import decimate
from .run_text import method_text
from .style import (
    EXACT,
    NEUTRAL,
    NUMERIC,
    SEPARATOR,
    TICK_SIZE,
    add_legend,
    add_note,
    darker,
    dof_color,
    fmt_number,
    log_limits,
    new_figure,
    panels,
    positive_or_nan,
    spread_indices,
    style_axes,
    subscript,
)

if TYPE_CHECKING:
    from ...results import TimeSeries
    from ...run_fft import RunSpectra

__all__ = ["fft_figure", "frequency_band"]

#: The axis reaches this factor above the highest frequency of interest.
BAND_FACTOR = 3.0
#: Decades of amplitude shown below the highest value drawn in a panel.
DECADES = 6.0
#: Bins up to which each bin of a curve is marked.
MAX_MARKED_BINS = 80
#: Most DOF curves a panel draws (evenly spread).
MAX_CURVES = 10
FREQUENCY_LABEL = r"angular frequency $\omega$ [rad/s]"


def frequency_band(spectra: RunSpectra, natural_frequencies) -> tuple[int, int]:
    """Bins ``[first, last)`` the figure draws: from bin 0 to :data:`BAND_FACTOR` times the
    highest natural frequency or, unless the load is broadband (flat far beyond the modes),
    the load's strongest bin above 0, whichever is higher (every bin when both are 0), at
    most the Nyquist bin."""
    omega = spectra.omega
    top = float(np.max(natural_frequencies, initial=0.0))
    if spectra.load.size and omega.size > 1 and not spectra.broadband:
        strongest = int(np.argmax(np.max(spectra.load[1:], axis=1))) + 1
        top = max(top, float(omega[strongest]))
    last = omega.size
    if top > 0:
        last = min(last, int(np.searchsorted(omega, BAND_FACTOR * top, side="right")))
    return 0, max(last, min(3, omega.size))


def _curve(ax, omega, values, **style):
    """``values`` against ``omega`` on a log amplitude axis: zeros as gaps, a long curve
    min-max thinned, the bins of a short one marked (a coarse spectrum is a few points)."""
    if omega.size <= MAX_MARKED_BINS and "ls" not in style:
        style = {"marker": "o", "ms": 4.0, **style}
    index = decimate(omega.size, values)
    return ax.plot(omega[index], positive_or_nan(values[index]), **style)[0]


def _natural_frequencies(axes, natural_frequencies, lo: float, hi: float) -> list:
    """Dotted lines at the natural frequencies inside ``[lo, hi]``, named on the top axis of
    the first panel; the legend entry (none when no frequency is inside)."""
    inside = [(i, w) for i, w in enumerate(np.asarray(natural_frequencies)) if lo <= w <= hi]
    if not inside:
        return []
    style = dict(color="0.35", lw=1.4, ls=":")
    for ax in axes:
        for _, w in inside:
            ax.axvline(w, zorder=1, **style)
    top = axes[0].secondary_xaxis("top")
    names = [f"ω{subscript(i + 1)}" for i, _ in inside] if len(inside) <= 12 else None
    top.set_xticks([w for _, w in inside], labels=names or [""] * len(inside))
    top.tick_params(labelsize=TICK_SIZE + 3, length=6, color="0.35")
    return [Line2D([], [], label=r"natural frequencies $\omega_i$", **style)]


def _frf_panel(ax, frf, band: slice, w: np.ndarray, dofs) -> list:
    """The estimate ``|X_j / F_k|`` (wide, pale) over the analytic ``|H_jk|`` (dashed) of
    each DOF, and a note with the median of ``|H_est / H - 1|`` over the bins drawn (a load
    spanning too few steps reads high: by ``(dt^2 / 12)(pi / tau)^2`` for a half-sine of
    ``tau``); the legend entries."""
    k = frf.dof + 1
    estimate = np.full(frf.H_exact.shape, np.nan, dtype=complex)
    estimate[frf.keep] = frf.H
    estimate, exact = estimate[band], frf.H_exact[band]
    for j in dofs:
        color = dof_color(j)
        _curve(ax, w, np.abs(estimate[:, j]), color=color, zorder=2, **NUMERIC)
        _curve(ax, w, np.abs(exact[:, j]), color=darker(color), zorder=3, **EXACT)
    log_limits(ax, [np.abs(estimate), np.abs(exact)], decades=DECADES)
    with np.errstate(divide="ignore", invalid="ignore"):
        deviation = np.abs(estimate / exact - 1.0)
    deviation = deviation[np.isfinite(deviation)]
    note = f"load on DOF {k} alone, run from rest: H estimated from the run"
    if deviation.size:
        note += f"; median |estimate / analytic − 1| = {np.median(deviation):.2g}"
    add_note(ax, note)
    return [
        Line2D([], [], color=NEUTRAL, label=f"estimate $X_j / F_{k}$ (the run)", **NUMERIC),
        Line2D([], [], color=darker(NEUTRAL), label=f"analytic $H_{{j{k}}}$", **EXACT),
    ]


def fft_figure(
    spectra: RunSpectra,
    ts: TimeSeries,
    title: str,
    natural_frequencies,
    chosen: tuple[int, ...] | None = None,
) -> Figure:
    """Amplitude spectra of a run, one panel (log amplitude) per quantity.

    Parameters
    ----------
    spectra : RunSpectra
        :func:`springmass.run_fft.run_spectra` of ``ts``.
    ts : TimeSeries
        The run (for its method and step).
    title : str
        Scenario title.
    natural_frequencies : array_like
        Undamped natural frequencies [rad/s], dotted.
    chosen : tuple of int, optional
        The DOFs (1-based) whose spectra are drawn (``plots.dofs``); default an even spread
        of at most :data:`MAX_CURVES`.

    Returns
    -------
    matplotlib.figure.Figure
        The displacement spectrum [m] of each DOF; the load's [N] on each loaded DOF; for
        an impact test the estimate ``|X_j / F_k|`` (wide, pale) over the analytic
        receptance ``|H_jk|`` (dashed) [m/N].
    """
    omega, frf = spectra.omega, spectra.frf
    first, last = frequency_band(spectra, natural_frequencies)
    band = slice(first, last)
    w = omega[band]
    step = omega[1] - omega[0]
    parts = [
        method_text(ts),
        f"{ts.t.size} samples, bins of {fmt_number(step)} rad/s "
        f"({fmt_number(step / (2 * np.pi))} Hz), no window",
    ]
    if spectra.n_initial > 1:
        parts.append(f"initial state 1 of {spectra.n_initial}")
    fig = new_figure(title, SEPARATOR.join(parts))
    count = 1 + (len(spectra.loaded) > 0) + (frf is not None)
    axes, bottom, legend_ax = panels(fig, count, sharex=True)
    for ax in axes:
        ax.set_yscale("log")
    dofs = spread_indices(spectra.response.shape[1], MAX_CURVES)
    if chosen is not None:
        dofs = np.asarray(chosen, dtype=int) - 1
    handles = []
    ax = axes[0]
    for j in dofs:
        handles.append(
            _curve(
                ax, w, spectra.response[band, j], color=dof_color(j), lw=2.0, label=f"DOF {j + 1}"
            )
        )
    log_limits(ax, [spectra.response[band][:, dofs]], decades=DECADES)
    panel_labels = [r"displacement $|X_j|$ [m]"]
    if spectra.loaded:
        ax = axes[1]
        for column, j in enumerate(spectra.loaded):
            _curve(ax, w, spectra.load[band, column], color=dof_color(j), lw=2.0)
        log_limits(ax, [spectra.load[band]], decades=DECADES)
        panel_labels.append(r"load $|F_j|$ [N]")
    if frf is not None:
        handles += _frf_panel(axes[-1], frf, band, w, dofs)
        panel_labels.append(f"receptance $|H_{{j{frf.dof + 1}}}|$ [m/N]")
    for ax in axes:
        ax.set_xlim(w[0], w[-1])
    handles += _natural_frequencies(axes, natural_frequencies, w[0], w[-1])
    for ax, label, lowest in zip(axes, panel_labels, bottom):
        style_axes(ax, FREQUENCY_LABEL if lowest else None, label)
    note = "one-sided amplitude spectrum of the numerical x(t) (fft.csv has every bin)"
    if spectra.n_initial > 1:
        note = note.replace("x(t)", "x(t) of initial state 1")
    add_note(axes[0], note)
    add_legend(legend_ax, handles)
    return fig
