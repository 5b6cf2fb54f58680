"""Explicit Runge-Kutta methods as data: a Butcher tableau and one shared step."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .problem import LinearProblem


@dataclass(frozen=True)
class ButcherTableau:
    """An explicit Runge-Kutta method ``(a, b, c)``.

    Parameters
    ----------
    a : tuple of tuples, shape (s, s)
        Stage coefficients; strictly lower triangular for an explicit method.
    b : tuple, shape (s,)
        Weights; they sum to 1.
    c : tuple, shape (s,)
        Nodes; ``c_i = sum_j a_ij``.
    order : int
        Classical order of accuracy.
    """

    a: tuple[tuple[float, ...], ...]
    b: tuple[float, ...]
    c: tuple[float, ...]
    order: int

    def __post_init__(self):
        a, b, c = np.array(self.a, dtype=float), np.array(self.b), np.array(self.c)
        s = b.size
        if a.shape != (s, s) or c.shape != (s,):
            raise ValueError(f"tableau shapes must be a ({s}, {s}), b ({s},), c ({s},)")
        if np.any(np.triu(a) != 0):
            raise ValueError("`a` must be strictly lower triangular for an explicit method")
        if not np.isclose(b.sum(), 1.0, rtol=0, atol=1e-14):
            raise ValueError(f"`b` must sum to 1; sums to {b.sum()}")
        if not np.allclose(a.sum(axis=1), c, rtol=0, atol=1e-14):
            raise ValueError("`c` must equal the row sums of `a`")

    @property
    def stages(self) -> int:
        return len(self.b)


def rk_step(
    tableau: ButcherTableau, p: LinearProblem, t: float, y: np.ndarray, h: float
) -> np.ndarray:
    """One explicit Runge-Kutta step of size ``h`` from ``(t, y)``; ``y`` shape (2n, m)."""
    k = []
    for a_i, c_i in zip(tableau.a, tableau.c):
        y_i = y
        for a_ij, k_j in zip(a_i, k):
            if a_ij:
                y_i = y_i + (h * a_ij) * k_j
        k.append(p.rhs(t + c_i * h, y_i))
    out = y
    for b_i, k_i in zip(tableau.b, k):
        if b_i:
            out = out + (h * b_i) * k_i
    return out


EULER = ButcherTableau(a=((0.0,),), b=(1.0,), c=(0.0,), order=1)

MIDPOINT = ButcherTableau(a=((0.0, 0.0), (0.5, 0.0)), b=(0.0, 1.0), c=(0.0, 0.5), order=2)

RK4 = ButcherTableau(
    a=((0.0, 0.0, 0.0, 0.0), (0.5, 0.0, 0.0, 0.0), (0.0, 0.5, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0)),
    b=(1 / 6, 1 / 3, 1 / 3, 1 / 6),
    c=(0.0, 0.5, 0.5, 1.0),
    order=4,
)
