"""A recorded load: samples linearly interpolated, zero outside their time range.

Pure core: numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..system import real_array
from .base import Load, set_fields

#: Most samples a table may hold (a minute at 16 kHz is 960,000).
MAX_SAMPLES = 1_000_000


@dataclass(frozen=True, eq=False)
class Table(Load):
    """``f(t)`` interpolated linearly between samples ``(time[i], values[i])``, zero before
    ``time[0]`` and from ``time[-1]`` on (the right limit at the last sample is 0; its left
    limit is ``values[-1]``).

    Parameters
    ----------
    time : array_like, shape (k,)
        Sample times [s]: finite, strictly increasing, ``2 <= k <=`` :data:`MAX_SAMPLES`.
    values : array_like, shape (k, n) or (k,)
        Forces [N] at the sample times, finite; shape (k,) is one DOF.
    """

    time: np.ndarray
    values: np.ndarray

    def __post_init__(self):
        time = real_array("time", self.time)
        values = real_array("values", self.values)
        if time.ndim != 1 or not 2 <= time.size <= MAX_SAMPLES:
            raise ValueError(
                f"`time` must be a vector of 2 to {MAX_SAMPLES:,} samples; got shape {time.shape}"
            )
        bad = np.flatnonzero(~np.isfinite(time))
        if bad.size:
            raise ValueError(f"`time` must be finite; time[{bad[0]}] is {time[bad[0]]}")
        bad = np.flatnonzero(np.diff(time) <= 0)
        if bad.size:
            i = bad[0] + 1
            raise ValueError(
                f"`time` must be strictly increasing; time[{i}] = {time[i]:g} follows "
                f"time[{i - 1}] = {time[i - 1]:g}"
            )
        if values.ndim not in (1, 2) or values.shape[0] != time.size or values.size == 0:
            raise ValueError(
                f"`values` must have shape ({time.size}, n), one row per time; "
                f"got shape {values.shape}"
            )
        if values.ndim == 1:
            values = values[:, None]
        bad = np.argwhere(~np.isfinite(values))
        if bad.size:
            i, j = bad[0]
            raise ValueError(f"`values` must be finite; values[{i}, {j}] is {values[i, j]}")
        time.setflags(write=False)
        values.setflags(write=False)
        set_fields(self, time=time, values=values)
        # A uniformly sampled record (the usual case) is located by division, not search.
        spacing = (time[-1] - time[0]) / (time.size - 1)
        uniform = np.all(np.abs(time - (time[0] + spacing * np.arange(time.size))) <= spacing / 8)
        object.__setattr__(self, "_spacing", spacing if uniform else None)

    @property
    def n_dof(self) -> int:
        return self.values.shape[1]

    def _evaluate(self, t, right):
        time, values = self.time, self.values
        # Sample i and weight w on [time[i], time[i+1]]; at a sample the right limit takes
        # the interval it starts (w = 0), the left limit the one it ends (w = 1): both exact.
        i = self._interval(t, right)
        inside = (i >= 0) & (i < time.size - 1)
        i = np.clip(i, 0, time.size - 2)
        w = np.where(inside, (t - time[i]) / (time[i + 1] - time[i]), 0.0)
        f = values[i] * (1.0 - w)[..., None] + values[i + 1] * w[..., None]
        return np.where(inside[..., None], f, 0.0)

    def breakpoints(self) -> np.ndarray:
        return self.time

    def _interval(self, t: np.ndarray, right: bool) -> np.ndarray:
        """``searchsorted(time, t, side) - 1``: the sample starting (right limit) or ending
        (left limit) the interval of each ``t``; -1 before the record, k - 1 after it."""
        time, last = self.time, self.time.size - 1
        if self._spacing is None:
            return np.searchsorted(time, t, side="right" if right else "left") - 1
        i = np.floor(np.clip((t - time[0]) / self._spacing, -1, last)).astype(int)
        below = np.clip(i, 0, last)  # division is within one sample of the truth: correct it
        above = np.clip(i + 1, 0, last)
        if right:
            i = i - ((i >= 0) & (time[below] > t)) + ((i < last) & (time[above] <= t))
        else:
            i = i - ((i >= 0) & (time[below] >= t)) + ((i < last) & (time[above] < t))
        return i


@dataclass(frozen=True, eq=False)
class TableRate(Load):
    """The rate of a recorded history as a load: the first or second time derivative of a
    :class:`Table`'s piecewise-linear ``g(t)``, exactly.

    The first derivative is the slope of each interval (piecewise constant) with an ideal
    impulse wherever ``g`` jumps: at the first sample (from 0) and at the last (back to 0,
    unless ``held``). The second derivative is a train of impulses at the samples, each the
    change of slope there; it exists only where ``g`` does not jump, so the record must start
    at 0 and, unless ``held``, end at 0. A ground velocity record gives its acceleration as
    ``TableRate(v, 1)``; a ground displacement record, which the ground holds after it ends,
    as ``TableRate(y, 2, held=True)``.

    Parameters
    ----------
    table : Table
        ``g(t)``, zero before its first sample.
    order : int
        1 or 2.
    held : bool
        Whether ``g`` keeps its last value after the record, instead of dropping to 0.
    """

    table: Table
    order: int = 1
    held: bool = False

    def __post_init__(self):
        if not isinstance(self.table, Table):
            raise ValueError(f"`table` must be a Table; got {type(self.table).__name__}")
        if self.order not in (1, 2):
            raise ValueError(f"`order` must be 1 or 2; got {self.order!r}")
        values = self.table.values
        if self.order == 2:
            ends = [("first", 0)] + ([] if self.held else [("last", -1)])
            for which, row in ends:
                if np.any(values[row] != 0.0):
                    raise ValueError(
                        f"`table` must be 0 at its {which} sample to be differentiated twice "
                        f"(a jump there has no acceleration); got {values[row].tolist()}"
                    )
        slopes = np.diff(values, axis=0) / np.diff(self.table.time)[:, None]
        slopes.setflags(write=False)
        object.__setattr__(self, "_slopes", slopes)

    @property
    def n_dof(self) -> int:
        return self.table.n_dof

    def _evaluate(self, t, right):
        if self.order == 2:
            return np.zeros(t.shape + (self.n_dof,))
        i = self.table._interval(t, right)
        inside = (i >= 0) & (i < self.table.time.size - 1)
        rate = self._slopes[np.clip(i, 0, self._slopes.shape[0] - 1)]
        return np.where(inside[..., None], rate, 0.0)

    def breakpoints(self) -> np.ndarray:
        return self.table.time

    def impulses(self) -> tuple[tuple[float, np.ndarray], ...]:
        time, values = self.table.time, self.table.values
        zero = np.zeros((1, self.n_dof))
        if self.order == 1:  # g jumps from 0 at the start, and back to 0 at the end
            jumps = {0: values[0]}
            if not self.held:
                jumps[time.size - 1] = -values[-1]
            return tuple((float(time[i]), j) for i, j in jumps.items() if np.any(j != 0.0))
        after = np.vstack((self._slopes, zero))  # held (or back at 0): no slope after
        before = np.vstack((zero, self._slopes))
        change = after - before
        keep = np.flatnonzero(np.any(change != 0.0, axis=1))
        return tuple((float(time[i]), change[i]) for i in keep)
