"""The figure of a nonlinear sweep: peak amplitude per DOF against the frequency ratio,
stable branches solid and unstable dashed, the turning points (where a sweep jumps)
marked, the backbone dotted; of a stepped-sine experiment the passes up and down as
markers, each jump as a vertical arrow. Beside harmonic balance (``sweep.stepped_sine``)
both are drawn on one axis, the experiment's jumps replacing the curve's jump arrows, and
the check's verdict is noted.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .style import (
    NEUTRAL,
    RATIO_LABEL,
    SEPARATOR,
    add_legend,
    add_note,
    dof_color,
    fmt_number,
    new_figure,
    style_axes,
)


def nonlinear_sweep_figure(nsw, title: str) -> Figure:
    """``sweep_amplitude.png`` of a :class:`~springmass.results.nonlinear_sweep.
    NonlinearFrequencySweep`."""
    ref = nsw.reference
    methods = []
    if nsw.curve is not None:
        methods.append("harmonic balance")
    if nsw.up is not None:
        methods.append("stepped sine (time domain), up then down")
    parts = [
        " + ".join(methods),
        f"H = {nsw.harmonics} harmonics",
        f"reference {fmt_number(ref)} rad/s",
    ]
    fig = new_figure(title, SEPARATOR.join(parts))
    ax = fig.add_subplot(1, 1, 1)
    handles = []
    if nsw.curve is not None:
        handles += _curve(ax, nsw.curve, ref, arrows=nsw.up is None)
    if nsw.up is not None:
        handles += _passes(ax, nsw, ref, dof_entries=nsw.curve is None)
    b = nsw.backbone
    if b is not None:
        ax.plot(b.omega / ref, b.peak[:, b.dof], color=NEUTRAL, lw=1.5, ls=":")
        handles.append(
            Line2D(
                [], [], color=NEUTRAL, lw=1.5, ls=":", label=f"backbone (undamped), DOF {b.dof + 1}"
            )
        )
    style_axes(ax, RATIO_LABEL, r"peak amplitude $\max_t |x_j(t)|$ [m]")
    ax.set_ylim(bottom=0.0)
    add_legend(ax, handles)
    notes = []
    if nsw.curve is not None and not nsw.curve.complete:
        notes.append(f"continuation stopped early: {nsw.curve.reason}")
    if nsw.up is not None:
        unconverged = sum(int(np.count_nonzero(~p.converged)) for p in (nsw.up, nsw.down))
        if unconverged:
            notes.append(
                f"{unconverged} steps did not reach their steady state in the period budget"
            )
    if nsw.check is not None:
        notes.append(_verdict(nsw.check))
    if notes:
        add_note(ax, "\n".join(notes))
    return fig


def _verdict(check) -> str:
    """One line: how the experiment agrees with harmonic balance."""
    errors = [e for j in check.jumps for e in j.relative_error]
    words = []
    if errors:
        words.append(f"jumps within {max(errors):.2%}")
    if np.isfinite(check.amplitude_error):
        words.append(f"amplitudes within {check.amplitude_error:.1e}")
    verdict = "agrees" if check.agrees else "DISAGREES"
    return f"stepped sine {verdict} with harmonic balance: " + ", ".join(words)


def _curve(ax, c, ref: float, arrows: bool = True) -> list:
    """The continuation's branches and turning points (with the jump a sweep makes from
    each when ``arrows``); the legend entries."""
    ratio = c.omega / ref
    n = c.peak.shape[1]
    for j in range(n):
        for start, stop, stable in c.segments():
            ax.plot(
                ratio[start:stop],
                c.peak[start:stop, j],
                color=dof_color(j),
                lw=2.2,
                ls="-" if stable else "--",
            )
    handles = [Line2D([], [], color=dof_color(j), lw=2.2, label=f"DOF {j + 1}") for j in range(n)]
    handles += [
        Line2D([], [], color=NEUTRAL, lw=2.2, ls="-", label="stable"),
        Line2D([], [], color=NEUTRAL, lw=2.2, ls="--", label="unstable (Hill)"),
    ]
    if c.turning_points:
        for p in c.turning_points:
            for j in range(n):
                ax.plot(p.omega / ref, p.peak[j], "o", ms=9, mfc="white", mec=dof_color(j), mew=2)
                landing = _landing(c, p, j) if arrows else None
                if landing is not None:  # the jump a sweep makes, onto the far stable branch
                    ax.annotate(
                        "",
                        xy=(p.omega / ref, landing),
                        xytext=(p.omega / ref, p.peak[j]),
                        arrowprops=dict(arrowstyle="->", color="0.2", lw=1.5, ls=":"),
                    )
            side = {1: "sweep up jumps", -1: "sweep down jumps", 0: "fold"}[p.sweep]
            ax.annotate(
                f"{side}\n{fmt_number(p.omega / ref)}",
                (p.omega / ref, float(p.peak.max())),
                xytext=(8, 8),
                textcoords="offset points",
                fontsize=11,
                color="0.25",
            )
        handles.append(
            Line2D(
                [],
                [],
                ls="",
                marker="o",
                ms=9,
                mfc="white",
                mec=NEUTRAL,
                mew=2,
                label="turning point (jump)",
            )
        )
        if arrows:
            handles.append(Line2D([], [], color="0.2", lw=1.5, ls=":", label="jump of a sweep"))
    return handles


def _landing(c, p, j: int) -> float | None:
    """The peak of DOF ``j`` [m] where a sweep leaving turning point ``p`` lands: on a
    stable stretch of the curve away from the fold at the same frequency, the farthest in
    amplitude; ``None`` when there is none (or neither side of the fold is stable)."""
    if p.sweep == 0:
        return None
    w, best = c.omega - p.omega, None
    for i in range(len(w) - 1):
        if abs(i - p.index) <= 1 or not (c.stable[i] and c.stable[i + 1]):
            continue
        if w[i] * w[i + 1] <= 0 and w[i] != w[i + 1]:
            s = w[i] / (w[i] - w[i + 1])
            peak = (1 - s) * c.peak[i, j] + s * c.peak[i + 1, j]
            if best is None or abs(peak - p.peak[j]) > abs(best - p.peak[j]):
                best = peak
    return None if best is None else float(best)


def _passes(ax, nsw, ref: float, dof_entries: bool = True) -> list:
    """The experiment's two passes and their jumps; the legend entries (the DOFs' colours
    too when ``dof_entries``)."""
    n = nsw.up.peak.shape[1]
    handles = []
    for p, marker, name in ((nsw.up, "^", "sweep up"), (nsw.down, "v", "sweep down")):
        for j in range(n):
            ax.plot(
                p.omega / ref,
                p.peak[:, j],
                marker=marker,
                ms=8,
                ls="",  # steady states only: no line across a jump
                color=dof_color(j),
                alpha=0.85,
            )
        for jump in p.jumps:
            x = jump.omega / ref
            ax.annotate(
                "",
                xy=(x, jump.amplitude_after),
                xytext=(x, jump.amplitude_before),
                arrowprops=dict(arrowstyle="->", color="0.2", lw=1.5),
            )
        handles.append(Line2D([], [], marker=marker, ms=8, ls="", color=NEUTRAL, label=name))
    if dof_entries:
        handles += [
            Line2D([], [], color=dof_color(j), lw=2.0, label=f"DOF {j + 1}") for j in range(n)
        ]
    handles.append(
        Line2D(
            [],
            [],
            color="0.2",
            lw=1.5,
            label="jump of the experiment (bracketed)",
        )
    )
    return handles
