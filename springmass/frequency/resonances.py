"""Resonances and anti-resonances of every DOF, found on the exact response.

The sweep grid gains points around each natural frequency (:func:`_seed_frequencies`); each
local maximum of ``|X_j|`` on it is refined by the batched Brent of
:mod:`~springmass.frequency.finders`, and its half-power points are roots of
``|X_j|^2 - peak^2 / 2`` (Illinois). Undamped natural frequencies are poles that split each
curve into segments searched separately. Anti-resonances start from the zeros of the
undamped numerator (:mod:`~springmass.frequency.antiresonances`).
"""

from __future__ import annotations

import math

import numpy as np

from ..results.sweep import Antiresonance, Resonance
from .antiresonances import cancel_poles, notch_brackets, numerator_zeros, zero_brackets
from .finders import brent_minimum, illinois_root
from .modes import SweepModes
from .stiffness import POLE_RTOL
from .tasks import Goal, MinimumTask, Objective, RootTask

#: A suspect finite peak within this relative distance of an undamped pole is rounding
#: noise beside the pole, not a resonance (see :func:`find_extrema`).
ROUNDING_ZONE = 1e-2
#: DOFs whose largest finite amplitude is below this fraction of the largest amplitude of all
#: DOFs are rounding noise (e.g. a DOF decoupled from the load) and get no peaks or notches.
NOISE_RTOL = 1e-12

#: Relative tolerance of the half-power frequencies of a large chain (``Q`` then to about
#: ``HALF_POWER_RTOL / zeta``); smaller systems refine them to rounding.
HALF_POWER_RTOL = 1e-13

_EPS = np.finfo(float).eps


def _seed_frequencies(omega: np.ndarray, modes: SweepModes) -> np.ndarray:
    """Extra frequencies around each natural frequency inside the sweep.

    A coarse grid can step over a lightly damped peak, or hold a peak and a notch between two
    samples. Damped modes get ``omega_i`` and ``omega_i (1 +/- 4^m zeta_i)``; undamped modes
    (poles) get ``omega_i (1 +/- 10^-e)``, e = 2, 4, ..., 12, so that zeros near a pole are
    bracketed (a zero closer than 1e-12 to a pole is indistinguishable from it). Only
    offsets smaller than the local grid spacing are added.
    """
    lo, hi = omega[0], omega[-1]
    seeds = []
    for w_i, undamped, zeta in zip(modes.omega, modes.undamped, modes.zeta):
        if not lo < w_i < hi:
            continue
        j = int(np.searchsorted(omega, w_i))
        spacing = (omega[j] - omega[j - 1]) / w_i
        if undamped:
            offsets = 10.0 ** -np.arange(12.0, 0.0, -2.0)
        else:
            seeds.append(w_i)
            offsets = max(zeta, 1e-12) * 4.0 ** np.arange(0.0, 30.0)
        offsets = offsets[offsets < spacing]
        seeds.extend(w_i * (1.0 - offsets))
        seeds.extend(w_i * (1.0 + offsets))
    seeds = np.unique(np.asarray(seeds, dtype=float))
    return seeds[(seeds > lo) & (seeds < hi) & ~np.isin(seeds, omega)]


def _half_power_bracket(g, a, seg, omega_p, amp_p, side):
    """Bracket of the first crossing of ``amp_p / sqrt(2)`` on one side of a peak, with the
    amplitudes at its ends, ``(lo, hi, a_lo, a_hi)``, or None."""
    target = amp_p / math.sqrt(2.0)
    segment = seg[min(int(np.searchsorted(g, omega_p)), g.size - 1)]
    if side < 0:
        s = int(np.searchsorted(g, omega_p, side="left")) - 1
    else:
        s = int(np.searchsorted(g, omega_p, side="right"))
    prev_w, prev_a = omega_p, amp_p
    while 0 <= s < g.size and seg[s] == segment:
        if a[s] <= target:
            return (g[s], prev_w, a[s], prev_a) if side < 0 else (prev_w, g[s], prev_a, a[s])
        if a[s] > prev_a:
            return None  # rises again into another peak before reaching half power
        prev_w, prev_a = g[s], a[s]
        s += side
    return None


def find_extrema(engine, omega, response, modes, ref, dofs):
    """Resonances and antiresonances of the DOFs ``dofs`` (0-based columns, ascending) of
    the response ``(k, n)`` on ``omega``; sorted by DOF, then frequency."""
    F = engine.force
    resonances, antiresonances = [], []
    if engine.force_norm == 0.0:
        return (), ()
    seeds = _seed_frequencies(omega, modes)
    grid = np.concatenate([omega, seeds])
    seed_values, seed_biggest = engine.solve_columns(seeds, dofs)
    values = np.concatenate([response[:, dofs], seed_values])
    order = np.argsort(grid, kind="stable")
    grid, values = grid[order], values[order]

    iref = int(np.argmax(np.abs(F)))
    rot = np.conj(F[iref]) / abs(F[iref])
    real = not engine.damped and bool(np.all(np.abs((F * rot).imag) <= 16 * _EPS * abs(F[iref])))
    lo, hi = omega[0], omega[-1]
    # closed: a sweep that ends on an undamped natural frequency ends on its pole (inf)
    inside = (
        (modes.omega >= lo * (1.0 - POLE_RTOL))
        & (modes.omega <= hi * (1.0 + POLE_RTOL))
        & modes.undamped
    )
    with np.errstate(invalid="ignore"):
        amplitude = np.abs(values)
        everywhere = np.concatenate([np.abs(response).ravel(), seed_biggest])
    # over every DOF, asked for or not: a DOF is noise against the largest response
    finite_max = float(np.max(everywhere, where=np.isfinite(everywhere), initial=0.0))

    samples = {}
    minimise: list[MinimumTask] = []
    zeros: list[RootTask] = []
    candidates = []  # (dof, omega): the real zeros of the undamped response, off the poles
    at_poles = []  # (dof, omega): zeros that outnumber the poles they meet (exact omega_p)
    barriers = {}  # dof: the natural frequencies a notch search may not cross
    for column, j in enumerate(dofs):
        j = int(j)
        poles = modes.omega[inside & modes.participates[:, j]]
        resonances.extend(Resonance(j + 1, float(p), float(p / ref), math.inf) for p in poles)
        ok = np.isfinite(values[:, column])
        g, a = grid[ok], amplitude[ok, column]
        if a.size == 0 or a.max() <= NOISE_RTOL * finite_max:
            continue
        samples[j] = (g, a, np.searchsorted(poles, g))
        free, cancelled = cancel_poles(numerator_zeros(engine, j, rot, lo, hi), modes, j)
        candidates.extend((j, w_z) for w_z in free)
        at_poles.extend((j, float(modes.omega[g_p])) for g_p in cancelled)
        barriers[j] = np.delete(modes.omega, cancelled)
        if g.size < 3:
            continue
        seg = samples[j][2]
        inner = (seg[1:-1] == seg[:-2]) & (seg[1:-1] == seg[2:])
        left, mid, right = a[:-2], a[1:-1], a[2:]
        for i in np.flatnonzero(inner & (mid > left) & (mid >= right)) + 1:
            sampled = (float(a[i - 1]), float(a[i]), float(a[i + 1]))
            minimise.append(MinimumTask(j, g[i - 1], g[i + 1], g[i], Goal.PEAK, sampled))
    if real:
        zeros = zero_brackets(engine, rot, candidates, modes.omega)
    else:
        minimise += notch_brackets(engine, candidates + at_poles, samples, barriers)
    peaks, half_power = [], []
    notches = at_poles if real else []
    exact = set(at_poles) if real else set()  # the zeros of an undamped response: |X_j| = 0
    if minimise:
        # a large chain's evaluations are its cost: from the samples' values and parabola
        known = zip(*(t.sampled_values() for t in minimise)) if engine.by_fractions else None
        best_x, best_f = brent_minimum(
            Objective(engine, rot, minimise),
            [t.lo for t in minimise],
            [t.hi for t in minimise],
            [t.start for t in minimise],
            None if known is None else tuple(known),
        )
        for task, w_p, f_p in zip(minimise, best_x, best_f):
            j, w_p, f_p = task.dof, float(w_p), float(f_p)
            if task.goal == Goal.PEAK:
                peaks.append((j, w_p, f_p**-0.5))
            else:
                notches.append((j, w_p))
    # A finite maximum beside an undamped pole, where the response is rounding (suspect)
    # rather than the pole's 1 / (omega_p^2 - omega^2) rising to it, is noise: the stiff
    # links of a soft mount put such noise 1e-4 from the pole.
    if peaks and modes.undamped.any():
        where = np.array([w_p for _, w_p, _ in peaks])
        size = np.array([f_p for _, _, f_p in peaks])
        noise = engine.suspect(where, size) & engine._at_pole(where, ROUNDING_ZONE)
        peaks = [peak for peak, drop in zip(peaks, noise) if not drop]
    for p, (j, w_p, f_p) in enumerate(peaks):
        g, a, seg = samples[j]
        for side in (-1, 1):
            bracket = _half_power_bracket(g, a, seg, w_p, f_p, side)
            if bracket is not None:
                if engine.by_fractions:  # a large chain: fewer evaluations, each costly
                    task = RootTask(j, *bracket[:2], Goal.HALF_POWER, f_p, bracket[2:])
                else:
                    level = f_p / math.sqrt(2.0)
                    task = RootTask(j, bracket[0], bracket[1], Goal.LEVEL, level)
                half_power.append(((p, side), task))

    roots = zeros + [task for _, task in half_power]
    edges = {}  # (peak index, side): the half-power frequency on that side
    if roots:
        lows, highs = [t.lo for t in roots], [t.hi for t in roots]
        rtol, ends = 4.0 * _EPS, None
        if engine.by_fractions:  # half-power tasks only (no zeros: damped)
            rtol, ends = HALF_POWER_RTOL, tuple(zip(*(t.sampled_values() for t in roots)))
        found = illinois_root(Objective(engine, rot, roots), lows, highs, rtol, ends)
        for task, w_z in zip(zeros, found[: len(zeros)]):
            notches.append((task.dof, float(w_z)))
            exact.add((task.dof, float(w_z)))
        for (edge, _), w_h in zip(half_power, found[len(zeros) :]):
            edges[edge] = float(w_h)

    for p, (j, w_p, f_p) in enumerate(peaks):
        bandwidth = q = None
        if (p, -1) in edges and (p, 1) in edges:
            bandwidth = edges[p, 1] - edges[p, -1]
            q = w_p / bandwidth if bandwidth > 0 else None
        resonances.append(Resonance(j + 1, w_p, w_p / ref, f_p, bandwidth, q))
    notches = sorted(set(notches))  # two zeros that damping merges into one notch: one
    if notches:
        dof = np.array([j for j, _ in notches])
        where = np.array([w_n for _, w_n in notches])
        depth = np.abs(engine.entries(where, dof))
        for j, w_n, amp in zip(dof, where, depth):
            amp = 0.0 if (int(j), float(w_n)) in exact else float(amp)
            antiresonances.append(Antiresonance(int(j) + 1, float(w_n), float(w_n / ref), amp))
    resonances.sort(key=lambda r: (r.dof, r.omega))
    antiresonances.sort(key=lambda r: (r.dof, r.omega))
    return tuple(resonances), tuple(antiresonances)
