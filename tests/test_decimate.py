"""springmass.output.decimate: a short copy of a long series with the same envelope."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from springmass.output.decimate import decimate


def bucket_edges(k: int, buckets: int) -> np.ndarray:
    return np.linspace(0, k, buckets + 1).astype(int)


@pytest.mark.parametrize("k, buckets", [(10_001, 100), (1_000_000, 2000), (5003, 7)])
def test_every_bucket_keeps_its_exact_min_and_max(k, buckets):
    rng = np.random.default_rng(k)
    y = np.cumsum(rng.standard_normal(k)) + 50 * np.sin(np.arange(k) / 300)
    index = decimate(k, y, buckets)
    assert np.all(np.diff(index) > 0)  # distinct, in time order
    assert index[0] == 0 and index[-1] == k - 1  # first and last point kept
    assert index.size <= 2 * buckets + 2
    assert y[index].max() == y.max() and y[index].min() == y.min()  # global extremes, exact
    edges = bucket_edges(k, buckets)
    for lo, hi in itertools.pairwise(edges):
        kept = index[(index >= lo) & (index < hi)]
        assert y[kept].max() == y[lo:hi].max()
        assert y[kept].min() == y[lo:hi].min()


def test_each_column_keeps_its_extremes():
    """Several columns (a phase portrait's x and v) share one index set with all extremes."""
    t = np.linspace(0.0, 400.0, 200_001)
    xy = np.column_stack((np.cos(t) * np.exp(-t / 300), np.sin(1.3 * t)))
    index = decimate(t.size, xy, 500)
    edges = bucket_edges(t.size, 500)
    for lo, hi in itertools.pairwise(edges):
        kept = index[(index >= lo) & (index < hi)]
        np.testing.assert_array_equal(xy[kept].max(axis=0), xy[lo:hi].max(axis=0))
        np.testing.assert_array_equal(xy[kept].min(axis=0), xy[lo:hi].min(axis=0))


def test_a_short_series_is_kept_whole():
    np.testing.assert_array_equal(decimate(11, np.arange(11.0), buckets=5), np.arange(11))


def test_nan_is_ignored_unless_a_bucket_is_all_nan():
    y = np.arange(1000.0)
    y[100:200] = np.nan  # a whole bucket of 100 samples
    y[305] = np.nan
    index = decimate(1000, y, buckets=10)
    assert np.nanmax(y[index]) == 999.0 and np.nanmin(y[index]) == 0.0
    assert {300, 399} <= set(index.tolist())  # the bucket with one nan keeps its extremes


def test_buckets_must_be_positive():
    with pytest.raises(ValueError, match="`buckets` must be >= 1"):
        decimate(10, np.zeros(10), 0)
