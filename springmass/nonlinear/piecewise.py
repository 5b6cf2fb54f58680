"""Exact Fourier coefficients of the piecewise elements (stops, Coulomb friction) in harmonic
balance: the switching phases of a trigonometric polynomial instead of time samples.

Sampled AFT (:mod:`springmass.nonlinear.aft`) handles a force with a kink or a jump badly:
the samples alias for every ``N``, and a jump (friction's ``F sign(v)``) makes the sampled
residual piecewise constant in the unknowns, so Newton's method has no derivative to follow.
Both elements are a linear function times the indicator ``chi`` of the phases where a
trigonometric polynomial ``u(theta)`` (coefficients ``c``, layout of :mod:`.aft`) is positive:

- a stop on the positive side: ``k_c (d - gap) chi``, ``u = d - gap``; on the negative side
  ``k_c (d + gap) chi``, ``u = -d - gap``;
- Coulomb friction: ``F (2 chi - 1)`` with ``u = s / omega`` (the relative velocity).

The roots ``theta_i`` of ``u`` are found (a sign change between ``32 H`` phases, at least
256, and the extrema of ``u``, refined by safeguarded Newton to rounding) and give ``chi``'s
Fourier coefficients in closed form, ``c_q = sum_i J_i exp(-i q theta_i) / (2 pi i q)``
(``J_i = +1`` where ``u`` turns positive, ``-1`` where it turns negative), so the projection
is exact up to harmonic ``2H`` (no aliasing, whatever ``samples`` is). The Galerkin matrix
``P[chi]`` is read off them as in :meth:`FourierBasis.galerkin`. A stop's force is ``k_c
P[chi] u`` and its Jacobian ``k_c P[chi]``, exactly (its force vanishes at the switching
phases, so moving them costs nothing to first order). Friction's coefficients ``F (2
coef[chi] - e_0)`` move with the switching phases, ``d theta_i / dc = -Gamma(theta_i) /
u'(theta_i)``: a rank-one term per reversal, ``2 F w Gamma_i (Gamma_i D)^T / |u'(theta_i)|``
(``w`` the projection weights ``1 / 2 pi, 1 / pi, ...``), which blows up as a reversal turns
into a stop (``u' -> 0``).

A pair of extrema of ``u`` closer than about ``2 pi / (32 H)`` may be missed (a third-order
contact); the error is of the order of the interval between them.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .aft import _gather
from .forces import CoulombFriction, Stop


def basis_at(theta: np.ndarray, harmonics: int) -> np.ndarray:
    """``Gamma(theta)``, shape ``(len(theta), 2H + 1)``: ``[1, cos k theta, sin k theta]``."""
    k = np.arange(1, harmonics + 1)
    out = np.empty((len(theta), 2 * harmonics + 1))
    out[:, 0] = 1.0
    out[:, 1::2] = np.cos(np.outer(theta, k))
    out[:, 2::2] = np.sin(np.outer(theta, k))
    return out


def _derivative(c: np.ndarray) -> np.ndarray:
    """Coefficients of ``du/dtheta`` from those of ``u``."""
    H = (len(c) - 1) // 2
    k = np.arange(1, H + 1)
    out = np.zeros_like(c)
    out[1::2] = k * c[2::2]
    out[2::2] = -k * c[1::2]
    return out


@lru_cache(maxsize=16)
def _grid(harmonics: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``32 H`` (at least 256) search phases [rad] and the basis on them (built once)."""
    L = max(256, 32 * harmonics)
    grid = 2 * np.pi * np.arange(L) / L
    g = basis_at(grid, harmonics)
    g.setflags(write=False)
    return grid, g


def _roots(c: np.ndarray, extra: np.ndarray | None = None):
    """Sign changes of ``u`` (coefficients ``c``) between consecutive phases of the search
    grid and ``extra`` (in ``[0, 2 pi)``), refined; ``(theta, jump, positive_before)`` as
    :func:`sign_changes`."""
    H = (len(c) - 1) // 2
    grid, g = _grid(H)
    nodes_u = g @ c
    if extra is None:
        nodes, u = grid, nodes_u
    else:  # the grid (its basis is cached) merged with a few extra phases
        nodes = np.concatenate((grid, extra))
        order = np.argsort(nodes, kind="stable")
        nodes, u = nodes[order], np.concatenate((nodes_u, basis_at(extra, H) @ c))[order]
    nodes = np.append(nodes, 2 * np.pi)
    u = np.append(u, u[0])
    positive = u > 0
    left = np.flatnonzero(positive[:-1] != positive[1:])
    if len(left) == 0:
        return np.empty(0), np.empty(0), bool(positive[0])
    a, b, ua, ub = nodes[left], nodes[left + 1], u[left], u[left + 1]
    jump = np.where(ub > 0, 1.0, -1.0)
    dc = _derivative(c)
    theta = a - ua * (b - a) / (ub - ua)
    active = np.ones(len(theta), dtype=bool)
    for _ in range(60):  # Newton kept inside the shrinking bracket, else bisection
        g = basis_at(theta, H)
        value, slope = g @ c, g @ dc
        low = np.sign(value) == np.sign(ua)
        a, ua = np.where(low, theta, a), np.where(low, value, ua)
        b, ub = np.where(low, b, theta), np.where(low, ub, value)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = theta - value / slope
        inside = np.isfinite(newton) & (newton >= a) & (newton <= b)
        new = np.where(inside, newton, 0.5 * (a + b))
        new = np.where(active, new, theta)
        active &= np.abs(new - theta) > 1e-15 * 2 * np.pi
        theta = new
        if not active.any():
            break
    theta = np.mod(theta, 2 * np.pi)
    order = np.argsort(theta, kind="stable")
    return theta[order], jump[order], bool(jump[order][-1] > 0)


def sign_changes(c: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """Where the trigonometric polynomial ``u`` of coefficients ``c`` (shape ``(2H + 1,)``)
    changes sign on one period.

    ``u`` is monotonic between its extrema, so the search runs between the search grid's
    phases and the extrema (the sign changes of ``u'`` on the grid, refined): a pair of
    roots around a shallow maximum (a grazing contact) is found however close the two are.

    Returns
    -------
    theta : ndarray, shape (p,)
        The switching phases in ``[0, 2 pi)`` [rad], increasing.
    jump : ndarray, shape (p,)
        ``+1`` where ``u`` turns positive, ``-1`` where it turns negative.
    positive_before : bool
        Whether ``u > 0`` just before ``2 pi`` (so also just before 0).
    """
    c = np.asarray(c, dtype=float)
    return _roots(c, _roots(_derivative(c))[0])


def indicator_spectrum(theta, jump, positive_before: bool, harmonics: int) -> np.ndarray:
    """``c_q = (1 / 2 pi) int chi exp(-i q theta)``, ``q = 0 .. 2H``, of the indicator of
    ``u > 0`` (from :func:`sign_changes`), shape ``(2H + 1,)`` complex."""
    q = np.arange(1, 2 * harmonics + 1)
    c = np.empty(2 * harmonics + 1, dtype=complex)
    c[0] = float(positive_before) - jump @ theta / (2 * np.pi)
    c[1:] = (np.exp(-1j * np.outer(q, theta)) @ jump) / (2j * np.pi * q)
    return c


@lru_cache(maxsize=16)
def _cached_gather(harmonics: int):
    return _gather(harmonics, 4 * harmonics + 1)


class Indicator:
    """``chi`` (the phases where ``u > 0``) of the coefficients ``c`` of ``u``: its
    coefficients, its Galerkin matrix and its switching phases."""

    def __init__(self, c: np.ndarray):
        c = np.asarray(c, dtype=float)
        self.harmonics = H = (len(c) - 1) // 2
        self.theta, self.jump, before = sign_changes(c)
        self.spectrum = indicator_spectrum(self.theta, self.jump, before, H)
        self.slope = basis_at(self.theta, H) @ _derivative(c)

    def coefficients(self) -> np.ndarray:
        """``chi``'s coefficients, shape ``(2H + 1,)`` (layout of :mod:`.aft`)."""
        H, c = self.harmonics, self.spectrum
        out = np.empty(2 * H + 1)
        out[0] = c[0].real
        out[1::2] = 2 * c[1 : H + 1].real
        out[2::2] = -2 * c[1 : H + 1].imag
        return out

    def galerkin(self) -> np.ndarray:
        """``P[chi]``, shape ``(2H + 1, 2H + 1)``: ``coef(chi y) = P @ coef(y)``, exactly."""
        H = self.harmonics
        N = 4 * H + 1  # every index j +- k in -2H..2H has its own bin
        full = np.zeros(N, dtype=complex)
        full[: 2 * H + 1] = self.spectrum
        full[N - 2 * H :] = np.conj(self.spectrum[1:][::-1])
        v = np.concatenate((full.real, full.imag))
        first, second, w1, w2 = _cached_gather(H)
        return w1 * v[first] + w2 * v[second]

    def moving(self, right: np.ndarray) -> np.ndarray:
        """``d coef(chi) / dc`` times ``right``: ``sum_i w Gamma_i (Gamma_i right)^T /
        |u'(theta_i)|`` (shape ``(2H + 1, 2H + 1)``; ``right`` of that shape too, e.g. the
        identity, or ``D`` when ``c = D y``). Infinite where a reversal grazes (``u' = 0``)."""
        H = self.harmonics
        g = basis_at(self.theta, H)
        weights = np.full(2 * H + 1, 1 / np.pi)
        weights[0] = 1 / (2 * np.pi)
        with np.errstate(divide="ignore"):
            scale = 1.0 / np.abs(self.slope)
        return (weights[:, None] * (g.T * scale)) @ (g @ right)


def piecewise_terms(problem, z, omega, derivatives: bool):
    """The stops' and friction's part of a :class:`HarmonicBalance` ``problem``'s residual,
    ``(m n,)`` [N], and with ``derivatives`` of its ``dR/dz`` and velocity operator,
    ``(m n, m n)`` each (``None`` without), at ``z`` and ``omega`` [rad/s]."""
    m, n = problem.basis.size, problem.n_dof
    D = problem.basis.derivative
    Z = problem.shape(z)
    f = np.zeros((m, n))
    dz = np.zeros((m * n, m * n)) if derivatives else None
    dv = np.zeros((m * n, m * n)) if derivatives else None
    for e in problem._pieces:
        b = e.b
        y = Z @ b
        fb, jb, vb = np.zeros(m), np.zeros((m, m)), None
        if isinstance(e, Stop):
            for sign, side in ((1.0, "positive"), (-1.0, "negative")):
                if e.side not in (side, "both"):
                    continue
                u = sign * y
                u[0] -= e.gap
                P = Indicator(u).galerkin()
                fb += sign * e.stiffness * (P @ u)
                jb += e.stiffness * P
        else:
            u = D @ y  # the relative velocity / omega
            if np.any(u):
                chi = Indicator(u)
                fb = e.force_level * (2 * chi.coefficients() - np.eye(m)[0])
                if derivatives:
                    jb = 2 * e.force_level * chi.moving(D)
                    vb = 2 * e.force_level * chi.moving(np.eye(m)) / omega
        f += np.outer(fb, b)
        if derivatives:
            bb = np.outer(b, b)
            dz += np.kron(jb, bb)
            if vb is not None:
                dv += np.kron(vb, bb)
    return f.ravel(), dz, dv


def sticking(problem, z: np.ndarray, omega: float) -> str | None:
    """Why the solution ``z`` of ``problem`` at ``omega`` [rad/s] is not a motion of the
    system, or ``None``.

    Harmonic balance takes friction as ``F sign(s)``, which is right while it slides;
    at each reversal of its relative velocity ``s`` the force needed to hold it,
    ``lambda = b . M^-1 (f_load - K x - C v - f_other) / (b . M^-1 b)``, must exceed
    ``F``, else it sticks there and the periodic motion is another one (Den Hartog's
    motion with stops), which this harmonic balance does not represent.
    """
    frictions = [e for e in problem._pieces if isinstance(e, CoulombFriction)]
    if not frictions:
        return None
    S, Z = problem.system, problem.shape(z)
    D, H = problem.basis.derivative, problem.harmonics
    M_inv = np.linalg.inv(S.M)
    for e in frictions:
        b = e.b
        chi = Indicator(D @ (Z @ b))
        if len(chi.theta) == 0:
            return f"Coulomb friction at DOF {_dofs(e)} does not slide (it sticks throughout)"
        g = basis_at(chi.theta, H)
        x, v = g @ Z, omega * (g @ (D @ Z))
        other = problem.force.force(x, v) - e.force(x, v)
        load = np.outer(np.cos(chi.theta), problem.amplitude)
        free = (load - x @ S.K.T - v @ S.C.T - other) @ M_inv.T
        hold = free @ b / (b @ M_inv @ b)
        worst = int(np.argmin(np.abs(hold)))
        if abs(hold[worst]) <= e.force_level:
            return (
                f"Coulomb friction at DOF {_dofs(e)} sticks at omega = {omega:.6g} rad/s "
                f"(at a velocity reversal the force to hold it, "
                f"{abs(hold[worst]):.3g} N, is within its level {e.force_level:.3g} N): "
                "harmonic balance follows only motion that slides throughout"
            )
    return None


def _dofs(element) -> str:
    """An element's DOFs, numbered from 1 as in the scenario file."""
    return "-".join(str(i + 1) for i in element.dofs)
