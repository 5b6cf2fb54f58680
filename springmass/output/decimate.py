"""A short copy of a long series that draws the same envelope (the min-max decimation).

A figure is a few thousand pixels wide, so a line of 10^6 points is drawn many points per
pixel column (and matplotlib's path renderer refuses it: "Exceeded cell block limit").
Split the samples into ``buckets`` runs of consecutive indices and keep, of each run, the
sample with the smallest and the one with the largest value, in time order, plus the first
and last sample of the series. What a reader sees in each column, the span from the lowest
to the highest value, is then exactly that of the full series: every local extreme that
makes the envelope is kept, and the global minimum and maximum are kept exactly. The CSV
files keep every point; only the drawing uses the copy.
"""

from __future__ import annotations

import numpy as np

#: Buckets of a decimated line: two points each, a few per pixel column of a figure.
BUCKETS = 2000


def decimate(k: int, series: np.ndarray, buckets: int = BUCKETS) -> np.ndarray:
    """Indices (ascending) into ``k`` samples to draw ``series`` with.

    Parameters
    ----------
    k : int
        Number of samples (the length of the time axis).
    series : ndarray, shape (k,) or (k, s)
        The values drawn against the samples; with ``s`` columns, each column's extremes are
        kept (for one index set that serves several lines drawn against one axis).
    buckets : int
        Number of runs the samples are split into (at least 1).

    Returns
    -------
    ndarray of int
        ``arange(k)`` when ``k <= 2 * buckets + 2`` (nothing to gain); otherwise the first
        and last index and, for every run and column, the indices of its smallest and largest
        value (NaN is ignored unless the whole run is NaN): at most ``2 + 2 s buckets``.
    """
    if buckets < 1:
        raise ValueError(f"`buckets` must be >= 1; got {buckets}")
    values = np.asarray(series, dtype=float).reshape(k, -1)
    if k <= 2 * buckets + 2:
        return np.arange(k)
    edges = np.linspace(0, k, buckets + 1).astype(int)  # runs of k / buckets samples
    size = int(np.max(np.diff(edges)))
    # pad every run to one length, then take the extremes of each row: no Python loop
    index = edges[:-1, None] + np.arange(size)[None, :]
    index = np.minimum(index, edges[1:, None] - 1)  # short runs repeat their last sample
    keep = [np.array([0, k - 1])]
    for column in values.T:
        block = column[index]
        finite = ~np.isnan(block)
        low = np.where(finite, block, np.inf).argmin(axis=1)
        high = np.where(finite, block, -np.inf).argmax(axis=1)
        rows = np.arange(buckets)
        keep += [index[rows, low], index[rows, high]]
    return np.unique(np.concatenate(keep))
