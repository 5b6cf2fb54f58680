"""The Poincaré section of a periodically forced run: its state once per forcing period.

A periodic response of period ``p T`` leaves ``p`` points in the section; a quasi-periodic
one a closed curve; a chaotic one a cloud with the folds of a strange attractor.
:func:`distinct_points` counts the points apart, which tells these regimes apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class PoincareSection:
    """The states at ``t_j = j T`` for the periods ``j`` after the transient.

    Attributes
    ----------
    period : float
        The forcing period ``T`` [s].
    transient_periods : int
        Periods left out before the first point.
    index : ndarray of int, shape (p,)
        The period numbers ``j``.
    t : ndarray, shape (p,)
        ``j T`` [s].
    x, v : ndarray, shape (m, p, n)
        The method's displacement [m] and velocity [m/s] (initial state, point, DOF).
    x_exact, v_exact : ndarray, shape (m, p, n)
        The reference's.
    """

    period: float
    transient_periods: int
    index: np.ndarray
    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    x_exact: np.ndarray
    v_exact: np.ndarray


def poincare_section(ts, period: float, transient_periods: int) -> PoincareSection:
    """The section of a :class:`~springmass.results.TimeSeries` whose step divides
    ``period`` [s] (to ``1e-6`` of a step): its samples at ``j T``, ``j > transient``.

    Raises ``ValueError`` when the step does not divide the period, or no period is left.
    """
    steps = period / ts.step
    per = round(steps)
    if per < 1 or abs(steps - per) > 1e-6 * steps:
        raise ValueError(
            f"the step ({ts.step:g} s) must divide the period ({period:g} s) for a section"
        )
    rows = np.arange(transient_periods + 1, ts.steps // per + 1) * per
    if rows.size == 0:
        raise ValueError(
            f"`transient_periods` ({transient_periods}) leaves no period of the run for a section"
        )
    return PoincareSection(
        period=float(period),
        transient_periods=int(transient_periods),
        index=rows // per,
        t=ts.t[rows],
        x=ts.x[:, rows],
        v=ts.v[:, rows],
        x_exact=ts.x_exact[:, rows],
        v_exact=ts.v_exact[:, rows],
    )


def distinct_points(x: np.ndarray, v: np.ndarray, rtol: float = 1e-4) -> int:
    """How many points of a section ``(x, v)`` (each shape (p, n)) are apart: greedy
    clusters of radius ``rtol`` times the largest ``|coordinate|`` (a periodic response's
    points coincide to far less). ``nan`` points (after a solver gave up) are left out."""
    points = np.concatenate((x, v), axis=1)
    points = points[np.all(np.isfinite(points), axis=1)]
    if points.shape[0] == 0:
        return 0
    scale = np.max(np.abs(points))
    radius = rtol * max(scale, 1e-300)
    centres = points[:1]
    for point in points[1:]:
        if np.min(np.max(np.abs(centres - point), axis=1)) > radius:
            centres = np.vstack((centres, point))
    return int(centres.shape[0])
