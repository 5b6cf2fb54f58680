"""Nonlinear force elements added to the left side of ``M a + C v + K x + f_nl(x, v) = f(t)``.

Every element acts along one direction ``b`` of the DOF space: ``b = e_i`` for an element
to the ground at DOF ``i``, ``b = e_i - e_j`` for a link between DOFs ``i`` and ``j``. Its
relative displacement and velocity are ``d = b . x`` [m] and ``s = b . v`` [m/s], and it adds
``g(d, s) b`` [N] to the left side, so its Jacobians are ``dg/dd b b^T`` and ``dg/ds b b^T``.

Array layout: ``x`` and ``v`` have shape ``(..., n_dof)`` (any leading axes, e.g. time or
trajectories), forces ``(..., n_dof)`` [N], Jacobians ``(..., n_dof, n_dof)`` [N/m, N s/m].

Friction and stops are not smoothed: friction is ``F sign(s)`` (0 at ``s = 0``, where it is
set-valued; the time references handle sticking by event location) and its Jacobian is 0
away from ``s = 0``; a stop's force has a kink at its gap.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

#: The sides a stop may act on.
STOP_SIDES = ("both", "positive", "negative")


class NonlinearForce(Protocol):
    """One element: cubic spring, quadratic damping, Coulomb friction or a stop."""

    def force(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The force the element adds to the left side, shape (..., n_dof) [N]."""
        ...

    def jacobian(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``dF/dx`` [N/m] and ``dF/dv`` [N s/m], each shape (..., n_dof, n_dof)."""
        ...


def direction(n_dof: int, dofs: tuple[int, ...]) -> np.ndarray:
    """``b`` of shape (n_dof,): ``e_i`` for ``dofs = (i,)``, ``e_i - e_j`` for ``(i, j)``
    (0-based DOF indices)."""
    if not isinstance(n_dof, (int, np.integer)) or n_dof < 1:
        raise ValueError(f"`n_dof` must be a whole number >= 1; got {n_dof!r}")
    if len(dofs) not in (1, 2) or len(set(dofs)) != len(dofs):
        raise ValueError(f"`dofs` must be one DOF or two different DOFs; got {dofs!r}")
    b = np.zeros(n_dof)
    for sign, i in zip((1.0, -1.0), dofs):
        if not isinstance(i, (int, np.integer)) or not 0 <= i < n_dof:
            raise ValueError(f"`dofs` must be DOF indices in 0..{n_dof - 1}; got {dofs!r}")
        b[i] = sign
    return b


def _finite(name: str, value: float, positive: bool = False) -> float:
    value = float(value)
    if not np.isfinite(value) or (positive and value <= 0):
        rule = "a finite number > 0" if positive else "a finite number"
        raise ValueError(f"`{name}` must be {rule}; got {value:g}")
    return value


@dataclass(frozen=True)
class _Element:
    """An element along ``b = direction(n_dof, dofs)``; subclasses give ``g`` and its slopes."""

    n_dof: int
    dofs: tuple[int, ...]

    @property
    def b(self) -> np.ndarray:
        """The element's direction, shape (n_dof,) (built once: a step asks for it often)."""
        b = self.__dict__.get("_b")
        if b is None:
            b = direction(self.n_dof, self.dofs)
            b.setflags(write=False)
            object.__setattr__(self, "_b", b)
        return b

    def _relative(self, x, v):
        b = self.b
        return np.asarray(x, dtype=float) @ b, np.asarray(v, dtype=float) @ b

    def force(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        d, s = self._relative(x, v)
        return self.g(d, s)[..., None] * self.b

    def potential(self, x: np.ndarray) -> np.ndarray:
        """Energy stored in the element at ``x`` (..., n_dof), shape (...) [J] (0 for a
        dissipative element)."""
        d = np.asarray(x, dtype=float) @ self.b
        return self.stored(d)

    def stored(self, d):
        return np.zeros_like(d)

    def jacobian(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d, s = self._relative(x, v)
        gd, gs = self.slopes(d, s)
        bb = np.outer(self.b, self.b)
        return gd[..., None, None] * bb, gs[..., None, None] * bb


@dataclass(frozen=True)
class CubicSpring(_Element):
    """``k3 d^3`` [N]; ``coefficient`` ``k3`` [N/m^3] (< 0: softening)."""

    coefficient: float = 0.0

    def __post_init__(self):
        _finite("coefficient", self.coefficient)
        direction(self.n_dof, self.dofs)

    def g(self, d, s):
        return self.coefficient * d**3

    def stored(self, d):
        return 0.25 * self.coefficient * d**4

    def slopes(self, d, s):
        return 3.0 * self.coefficient * d**2, np.zeros_like(s)


@dataclass(frozen=True)
class QuadraticDamping(_Element):
    """``c2 s |s|`` [N]; ``coefficient`` ``c2`` [N s^2/m^2], >= 0."""

    coefficient: float = 0.0

    def __post_init__(self):
        if _finite("coefficient", self.coefficient) < 0:
            raise ValueError(f"`coefficient` must be >= 0; got {self.coefficient:g}")
        direction(self.n_dof, self.dofs)

    def g(self, d, s):
        return self.coefficient * s * np.abs(s)

    def slopes(self, d, s):
        return np.zeros_like(d), 2.0 * self.coefficient * np.abs(s)


@dataclass(frozen=True)
class CoulombFriction(_Element):
    """``F sign(s)`` [N] while sliding; ``force`` ``F`` [N], > 0. Jacobian 0 (away from
    ``s = 0``, where the force is set-valued: ``|f| <= F`` while stuck)."""

    force_level: float = 0.0

    def __post_init__(self):
        _finite("force", self.force_level, positive=True)
        direction(self.n_dof, self.dofs)

    def g(self, d, s):
        return self.force_level * np.sign(s)

    def slopes(self, d, s):
        return np.zeros_like(d), np.zeros_like(s)


@dataclass(frozen=True)
class Stop(_Element):
    """A contact spring beyond a gap: ``k_c (d - gap)`` for ``d > gap`` (``side`` positive
    or both), ``k_c (d + gap)`` for ``d < -gap`` (negative or both), else 0 [N].
    ``gap`` [m] >= 0, ``stiffness`` ``k_c`` [N/m] > 0."""

    gap: float = 0.0
    stiffness: float = 0.0
    side: str = "both"

    def __post_init__(self):
        if _finite("gap", self.gap) < 0:
            raise ValueError(f"`gap` must be >= 0; got {self.gap:g}")
        _finite("stiffness", self.stiffness, positive=True)
        if self.side not in STOP_SIDES:
            raise ValueError(f"`side` must be one of {', '.join(STOP_SIDES)}; got {self.side!r}")
        direction(self.n_dof, self.dofs)

    def _active(self, d):
        upper = (d > self.gap) if self.side != "negative" else np.zeros_like(d, dtype=bool)
        lower = (d < -self.gap) if self.side != "positive" else np.zeros_like(d, dtype=bool)
        return upper, lower

    def g(self, d, s):
        upper, lower = self._active(d)
        k = self.stiffness
        return np.where(upper, k * (d - self.gap), 0.0) + np.where(lower, k * (d + self.gap), 0.0)

    def slopes(self, d, s):
        upper, lower = self._active(d)
        return np.where(upper | lower, self.stiffness, 0.0), np.zeros_like(s)

    def stored(self, d):
        upper, lower = self._active(d)
        over = np.where(upper, d - self.gap, 0.0) + np.where(lower, d + self.gap, 0.0)
        return 0.5 * self.stiffness * over**2


@dataclass(frozen=True)
class NonlinearForces:
    """A sum of elements acting on ``n_dof`` DOFs: the same two methods, vectorised over
    leading axes (``x``, ``v`` of shape (..., n_dof))."""

    n_dof: int
    elements: tuple[NonlinearForce, ...] = ()

    def __post_init__(self):
        for e in self.elements:
            if getattr(e, "n_dof", self.n_dof) != self.n_dof:
                raise ValueError(f"every element must act on {self.n_dof} DOF; got {e!r}")

    def force(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        if not self.elements:
            return np.zeros(np.broadcast_shapes(np.shape(x), np.shape(v)))
        out = self.elements[0].force(x, v)
        for e in self.elements[1:]:
            out = out + e.force(x, v)
        return out

    def jacobian(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        shape = np.broadcast_shapes(np.shape(x), np.shape(v))
        dx = np.zeros((*shape, self.n_dof))
        dv = np.zeros((*shape, self.n_dof))
        for e in self.elements:
            jx, jv = e.jacobian(x, v)
            dx, dv = dx + jx, dv + jv
        return dx, dv

    def potential(self, x: np.ndarray) -> np.ndarray:
        """Energy stored in the conservative elements at ``x`` (..., n_dof), shape (...) [J]."""
        out = np.zeros(np.shape(x)[:-1])
        for e in self.elements:
            out = out + e.potential(x)
        return out

    def of_type(self, kind: type) -> tuple:
        """The elements that are instances of ``kind``."""
        return tuple(e for e in self.elements if isinstance(e, kind))

    @property
    def velocity_free(self) -> bool:
        """Whether no element depends on velocity (no damping, no friction)."""
        return not self.of_type(QuadraticDamping) and not self.of_type(CoulombFriction)

    @property
    def smooth(self) -> bool:
        """Whether every element is smooth (no friction, no stop)."""
        return not self.of_type(CoulombFriction) and not self.of_type(Stop)
