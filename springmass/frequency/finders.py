"""Batched root and minimum finders; no physics in them."""

from __future__ import annotations

import math

import numpy as np

#: Relative tolerance on the frequency at which the refinement of a peak or a notch stops;
#: the amplitude is then exact to rounding (its error is quadratic in the frequency error).
REFINE_RTOL = 1e-10

_EPS = np.finfo(float).eps

_CGOLD = 0.5 * (3.0 - math.sqrt(5.0))


# Not elementwise.find_minimum (scipy): peaks move ~1e-11, not byte-identical; sweeps 20% slower
def brent_minimum(fun, a, b, x, known=None):
    """Batched Brent minimisation (parabolic steps, golden-section fallback).

    Each task ``p`` is minimised on ``[a[p], b[p]]`` from the interior point ``x[p]``, whose
    value must not exceed those at the ends; the result is never worse than ``x[p]``.
    ``known``, the values ``(fun(a), fun(x), fun(b))`` when the caller has them (samples),
    saves their evaluation and makes the first step the parabola through the three points
    instead of a golden section (for evaluations that cost much). Converged tasks stop
    being evaluated. Returns the minimisers and minima.
    """
    a, b, x = (np.array(t, dtype=float) for t in (a, b, x))
    fx = fun(x) if known is None else np.array(known[1], dtype=float)
    if known is None:
        v, w, fv, fw = x.copy(), x.copy(), fx.copy(), fx.copy()
    else:  # the better end is w, the other v, as after two steps of the method
        fa, fb = (np.array(t, dtype=float) for t in (known[0], known[2]))
        a_better = fa <= fb
        w, fw = np.where(a_better, a, b), np.where(a_better, fa, fb)
        v, fv = np.where(a_better, b, a), np.where(a_better, fb, fa)
    d, e = np.zeros_like(x), np.zeros_like(x)
    if known is not None:  # the last two steps as long as the bracket: parabolas allowed
        d, e = b - a, b - a
    active = np.ones(x.size, dtype=bool)
    for _ in range(200):
        xm = 0.5 * (a + b)
        tol1 = REFINE_RTOL * np.abs(x) + 1e-300
        tol2 = 2.0 * tol1
        active &= np.abs(x - xm) > tol2 - 0.5 * (b - a)
        i = np.flatnonzero(active)
        if i.size == 0:
            break
        ai, bi, xi, wi, vi, xmi, t1, t2 = a[i], b[i], x[i], w[i], v[i], xm[i], tol1[i], tol2[i]
        fxi, fwi, fvi, di, ei = fx[i], fw[i], fv[i], d[i], e[i]
        with np.errstate(all="ignore"):
            r = (xi - wi) * (fxi - fvi)
            q = (xi - vi) * (fxi - fwi)
            p = (xi - vi) * q - (xi - wi) * r
            q = 2.0 * (q - r)
            p = np.where(q > 0, -p, p)
            q = np.abs(q)
            parabolic = (
                (np.abs(ei) > t1)
                & (np.abs(p) < np.abs(0.5 * q * ei))
                & (p > q * (ai - xi))
                & (p < q * (bi - xi))
            )
            step = p / q
        u = xi + step
        step = np.where((u - ai < t2) | (bi - u < t2), np.copysign(t1, xmi - xi), step)
        e_gold = np.where(xi >= xmi, ai - xi, bi - xi)
        d_new = np.where(parabolic, step, _CGOLD * e_gold)
        e[i] = np.where(parabolic, di, e_gold)
        d[i] = d_new
        u = np.where(np.abs(d_new) >= t1, xi + d_new, xi + np.copysign(t1, d_new))
        fu = fun(u, i)
        better = fu <= fxi
        a[i] = np.where(better, np.where(u >= xi, xi, ai), np.where(u < xi, u, ai))
        b[i] = np.where(better, np.where(u >= xi, bi, xi), np.where(u < xi, bi, u))
        to_w = ~better & ((fu <= fwi) | (wi == xi))
        to_v = ~better & ~to_w & ((fu <= fvi) | (vi == xi) | (vi == wi))
        v[i] = np.where(better | to_w, wi, np.where(to_v, u, vi))
        fv[i] = np.where(better | to_w, fwi, np.where(to_v, fu, fvi))
        w[i] = np.where(better, xi, np.where(to_w, u, wi))
        fw[i] = np.where(better, fxi, np.where(to_w, fu, fwi))
        x[i] = np.where(better, u, xi)
        fx[i] = np.where(better, fu, fxi)
    return x, fx


# Not elementwise.find_root (scipy): other last bits of the same roots; sweeps 8% slower
def illinois_root(fun, lo, hi, rtol=4.0 * _EPS, ends=None):
    """Batched Illinois (modified regula falsi) root finding in brackets ``[lo, hi]``
    (``ends``: ``(fun(lo), fun(hi))`` when the caller has them).

    ``fun`` changes sign in each bracket; the brackets shrink (superlinearly) to ``rtol``
    relative, by default to rounding. With a coarser ``rtol``, an estimate within half of it
    of the last is moved that far towards the bracket's other end (Brent's device), so that
    the bracket closes on the root rather than only its nearer end converging.
    """
    nudge = rtol > 4.0 * _EPS
    a, b = np.array(lo, dtype=float), np.array(hi, dtype=float)
    fa, fb = (fun(a), fun(b)) if ends is None else (np.array(t, dtype=float) for t in ends)
    done = (fa == 0) | (fb == 0)
    for _ in range(200):
        active = ~done & (np.abs(b - a) > rtol * np.maximum(np.abs(a), np.abs(b)))
        i = np.flatnonzero(active)
        if i.size == 0:
            break
        ai, bi, fai, fbi = a[i], b[i], fa[i], fb[i]
        with np.errstate(all="ignore"):
            c = bi - fbi * (bi - ai) / (fbi - fai)
        if nudge:
            step = 0.5 * rtol * np.abs(bi)
            c = np.where(np.abs(c - bi) < step, bi + np.copysign(step, ai - bi), c)
        inside = (c > np.minimum(ai, bi)) & (c < np.maximum(ai, bi))
        c = np.where(inside, c, 0.5 * (ai + bi))  # rounding: fall back to bisection
        fc = fun(c, i)
        flip = np.sign(fc) != np.sign(fbi)  # the root lies between b and c
        a[i] = np.where(flip, bi, ai)
        fa[i] = np.where(flip, fbi, 0.5 * fai)  # Illinois: halve the end kept twice
        b[i], fb[i] = c, fc
        done[i] |= fc == 0
    return np.where(np.abs(fb) <= np.abs(fa), b, a)
