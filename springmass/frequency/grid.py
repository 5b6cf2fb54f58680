"""Grids of frequency ratios."""

from __future__ import annotations

import operator

import numpy as np


def ratio_grid(start: float, stop: float, points: int, spacing: str = "linear") -> np.ndarray:
    """Grid of frequency ratios ``omega / reference``.

    Parameters
    ----------
    start, stop : float
        First and last ratio [-]; ``0 <= start < stop`` (``start > 0`` for log spacing).
    points : int
        Number of points, >= 2.
    spacing : {"linear", "log"}
        Equal steps, or equal steps of ``log(ratio)``.

    Returns
    -------
    ndarray, shape (points,)
        Strictly increasing ratios, ``start`` and ``stop`` included.
    """
    if spacing not in ("linear", "log"):
        raise ValueError(f"`spacing` must be 'linear' or 'log'; got {spacing!r}")
    try:
        points = operator.index(points)
    except TypeError:
        raise ValueError(f"`points` must be an integer >= 2; got {points!r}") from None
    if points < 2:
        raise ValueError(f"`points` must be an integer >= 2; got {points}")
    start, stop = float(start), float(stop)
    if not np.isfinite(start) or start < 0:
        raise ValueError(f"`start` must be finite and >= 0; got {start}")
    if spacing == "log" and start <= 0:
        raise ValueError(f"`start` must be > 0 for log spacing; got {start}")
    if not np.isfinite(stop) or stop <= start:
        raise ValueError(f"`stop` must be finite and greater than `start` ({start}); got {stop}")
    if spacing == "log":
        return np.geomspace(start, stop, points)
    return np.linspace(start, stop, points)
