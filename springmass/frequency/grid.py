"""Grids of frequencies and frequency ratios."""

from __future__ import annotations

import operator

import numpy as np


def _checked_points(points, spacing: str) -> int:
    """``points`` as an int, after checking it and ``spacing``."""
    if spacing not in ("linear", "log"):
        raise ValueError(f"`spacing` must be 'linear' or 'log'; got {spacing!r}")
    try:
        points = operator.index(points)
    except TypeError:
        raise ValueError(f"`points` must be an integer >= 2; got {points!r}") from None
    if points < 2:
        raise ValueError(f"`points` must be an integer >= 2; got {points}")
    return points


def spaced_grid(start: float, stop: float, points: int, spacing: str = "linear") -> np.ndarray:
    """``points`` values from ``start`` to ``stop``, both included.

    Parameters
    ----------
    start, stop : float
        First and last value, finite, ``start < stop`` (``start > 0`` for log spacing); in
        the caller's unit.
    points : int
        Number of points, >= 2.
    spacing : {"linear", "log"}
        Equal steps, or equal steps of ``log(value)``.

    Returns
    -------
    ndarray, shape (points,)
        Strictly increasing values, ``start`` and ``stop`` included.
    """
    points = _checked_points(points, spacing)
    start, stop = float(start), float(stop)
    if not np.isfinite(start):
        raise ValueError(f"`start` must be finite; got {start}")
    if spacing == "log" and start <= 0:
        raise ValueError(f"`start` must be > 0 for log spacing; got {start}")
    if not np.isfinite(stop) or stop <= start:
        raise ValueError(f"`stop` must be finite and greater than `start` ({start}); got {stop}")
    if spacing == "log":
        return np.geomspace(start, stop, points)
    return np.linspace(start, stop, points)


def ratio_grid(start: float, stop: float, points: int, spacing: str = "linear") -> np.ndarray:
    """Grid of frequency ratios ``omega / reference``: :func:`spaced_grid` of ratios >= 0.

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
    _checked_points(points, spacing)  # first, as spaced_grid does: the same error wins
    if not np.isfinite(float(start)) or float(start) < 0:
        raise ValueError(f"`start` must be finite and >= 0; got {float(start)}")
    return spaced_grid(start, stop, points, spacing)
