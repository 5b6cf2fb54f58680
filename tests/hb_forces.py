"""Small nonlinear force objects for the harmonic-balance tests (the ``NonlinearForce``
protocol: ``force(x, v)`` and ``jacobian(x, v)`` on arrays of shape ``(..., n)``)."""

from __future__ import annotations

import numpy as np


class Cubic:
    """``k3 (b . x)^3 b``: a cubic spring along ``b`` (``e_i``: to the ground; ``e_i - e_j``: a
    link)."""

    def __init__(self, k3: float, b):
        self.k3, self.b = k3, np.asarray(b, dtype=float)

    def force(self, x, v):
        d = x @ self.b
        return (self.k3 * d**3)[..., None] * self.b

    def jacobian(self, x, v):
        d = x @ self.b
        bb = np.outer(self.b, self.b)
        return (3 * self.k3 * d**2)[..., None, None] * bb, np.zeros((*x.shape, len(self.b)))


class QuadraticDamping:
    """``c2 s |s| b`` with ``s = b . v``."""

    def __init__(self, c2: float, b):
        self.c2, self.b = c2, np.asarray(b, dtype=float)

    def force(self, x, v):
        s = v @ self.b
        return (self.c2 * s * np.abs(s))[..., None] * self.b

    def jacobian(self, x, v):
        s = v @ self.b
        bb = np.outer(self.b, self.b)
        return np.zeros((*x.shape, len(self.b))), (2 * self.c2 * np.abs(s))[..., None, None] * bb


class Sum:
    """The sum of several forces."""

    def __init__(self, *parts):
        self.parts = parts

    def force(self, x, v):
        return sum(p.force(x, v) for p in self.parts)

    def jacobian(self, x, v):
        pairs = [p.jacobian(x, v) for p in self.parts]
        return sum(a for a, _ in pairs), sum(b for _, b in pairs)


def duffing(k3: float) -> Cubic:
    """One DOF, cubic spring to the ground."""
    return Cubic(k3, [1.0])
