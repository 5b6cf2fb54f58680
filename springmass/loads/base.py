"""What every load offers, the checks their parameters pass, and the exact pieces of a load.

A load is a force history ``f(t)`` [N] on an n-DOF system. Evaluated at a scalar time it
gives shape (n,); at times of shape (k,) it gives (k, n). At a jump the value is the right
limit (the value just after it); :meth:`Load.left_limit` gives the value just before.

Pure core: numpy only.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..system import HarmonicForce, real_array


def number(name: str, value: ArrayLike, rule: str = "", ok=None) -> float:
    """``value`` as one finite float obeying ``ok``; ``ValueError`` naming ``name`` and
    ``rule`` (e.g. ``"> 0"``) otherwise: "`duration` must be a finite number > 0; got -1"."""
    a = real_array(name, value)
    if a.ndim != 0:
        raise ValueError(f"`{name}` must be one number; got shape {a.shape}")
    x = float(a)
    if not np.isfinite(x) or (ok is not None and not ok(x)):
        raise ValueError(f"`{name}` must be a finite number {rule}".rstrip() + f"; got {x:g}")
    return x


def vector(name: str, value: ArrayLike) -> np.ndarray:
    """``value`` as a read-only finite float vector of shape (n,), n >= 1 (a scalar is one
    DOF, as in :class:`~springmass.system.HarmonicForce`)."""
    a = np.atleast_1d(real_array(name, value))
    if a.ndim != 1 or a.size == 0:
        raise ValueError(f"`{name}` must be a vector of shape (n,); got shape {a.shape}")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise ValueError(f"`{name}` must be finite; {name}[{bad[0]}] is {a[bad[0]]}")
    a.setflags(write=False)
    return a


def set_fields(obj: object, **values) -> None:
    """Store checked values on a frozen dataclass (its ``__post_init__`` normalises them)."""
    for name, value in values.items():
        object.__setattr__(obj, name, value)


@dataclass(frozen=True, eq=False)
class HarmonicTerm:
    """``f(t) = quadrature @ [cos omega (t - origin), sin omega (t - origin)]`` [N] on the
    pieces where ``active`` holds, zero elsewhere.

    Attributes
    ----------
    omega : float
        Angular frequency [rad/s].
    quadrature : ndarray, shape (n, 2)
        ``[Fc, Fs]`` [N].
    origin : float
        Time [s] the phase is measured from (a half-sine pulse's start, else 0).
    active : ndarray of bool, shape (p,)
        One flag per piece.
    """

    omega: float
    quadrature: np.ndarray
    origin: float
    active: np.ndarray


@dataclass(frozen=True, eq=False)
class Pieces:
    """A load on ``p`` intervals ``[t0_i, t1_i]`` free of interior breakpoints, exactly:

        f(t) = start_i + (end_i - start_i) (t - t0_i) / (t1_i - t0_i) + harmonic terms.

    Attributes
    ----------
    start, end : ndarray, shape (p, n)
        The piecewise-linear part just after ``t0_i`` and just before ``t1_i`` [N].
    harmonics : tuple of HarmonicTerm
    """

    start: np.ndarray
    end: np.ndarray
    harmonics: tuple[HarmonicTerm, ...] = ()


def harmonic_pieces(force: HarmonicForce, t0: np.ndarray) -> Pieces:
    """A :class:`HarmonicForce` as :class:`Pieces` on intervals starting at ``t0`` (p,)."""
    zeros = np.zeros((t0.size, force.amplitude.size))
    active = np.ones(t0.size, dtype=bool)
    return Pieces(zeros, zeros, (HarmonicTerm(force.omega, force.quadrature, 0.0, active),))


class Load:
    """Base of the load types: a subclass defines ``n_dof`` and ``_evaluate``, and overrides
    ``breakpoints``, ``impulses`` and ``pieces`` where it has them."""

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom ``n``."""
        raise NotImplementedError

    def _evaluate(self, t: np.ndarray, right: bool) -> np.ndarray:
        """The right (or left) limit of ``f`` at ``t`` (any shape): shape ``t.shape + (n,)``."""
        raise NotImplementedError

    def __call__(self, t: ArrayLike) -> np.ndarray:
        """Force at times ``t`` [s] (scalar or shape (k,)): shape (n,) or (k, n) [N]; at a
        jump, the value just after it."""
        return self._evaluate(np.asarray(t, dtype=float), right=True)

    def left_limit(self, t: ArrayLike) -> np.ndarray:
        """As :meth:`__call__`, but the value just before a jump."""
        return self._evaluate(np.asarray(t, dtype=float), right=False)

    def breakpoints(self) -> np.ndarray:
        """Sorted unique finite times [s] where the load or its slope jumps, shape (b,)."""
        return np.empty(0)

    def impulses(self) -> tuple[tuple[float, np.ndarray], ...]:
        """Ideal impulses ``(time [s], vector (n,) [N s])``; empty except for ``Impulse``."""
        return ()

    def along(self, direction: ArrayLike) -> Load:
        """This one-DOF load's history times ``direction`` (n,) [-]: the same load on n DOF
        (a ground acceleration as the equivalent load ``-M r a_g(t)``)."""
        if self.n_dof != 1:
            raise ValueError(f"`along` needs a load of one DOF; this one has {self.n_dof}")
        d = vector("direction", direction)
        for name in ("amplitude", "magnitude"):
            if hasattr(self, name):
                return dataclasses.replace(self, **{name: d * getattr(self, name)[0]})
        raise NotImplementedError(f"{type(self).__name__} has no `along`")

    def pieces(self, t0: ArrayLike, t1: ArrayLike) -> Pieces:
        """The load on the intervals ``[t0_i, t1_i]`` (each shape (p,)), which the caller
        guarantees hold no breakpoint strictly inside; see :class:`Pieces`."""
        t0, t1 = np.atleast_1d(np.asarray(t0, float)), np.atleast_1d(np.asarray(t1, float))
        return Pieces(self._evaluate(t0, right=True), self._evaluate(t1, right=False))


def profile(t: np.ndarray, g: np.ndarray, amplitude: np.ndarray) -> np.ndarray:
    """``g(t) * amplitude``: shape ``t.shape + (n,)`` from a profile ``g`` of ``t``'s shape."""
    return np.multiply.outer(g, amplitude)


def evaluate(load: Load | HarmonicForce, t: np.ndarray, right: bool) -> np.ndarray:
    """A load's right (or left) limit at ``t``; a HarmonicForce is continuous."""
    if isinstance(load, HarmonicForce):
        return load(t)
    return load._evaluate(t, right)
