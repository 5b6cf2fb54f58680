"""Backbone curves: the free, undamped periodic response's frequency against its amplitude.

For one mass on a cubic spring, ``m x'' + k x + k3 x^3 = 0``, the exact free motion of
amplitude ``A`` is ``x = A cn(w t | p)`` with ``w^2 = (k + k3 A^2) / m`` and
``p = k3 A^2 / (2 (k + k3 A^2))``; its period is ``4 K(p) / w``, so its angular frequency is
``pi w / (2 K(p))`` (:func:`duffing_backbone`; ``p < 0`` for a softening spring, whose motion is
bounded only for ``A < sqrt(k / |k3|)``). With one harmonic, harmonic balance gives
``omega^2 = (k + 3/4 k3 A^2) / m`` (:func:`duffing_backbone_first_harmonic`).

In general (:func:`backbone`) the free periodic solution is found by harmonic balance with
``H`` harmonics and ``C = 0``: unknowns ``z``, the frequency ``omega`` and a fictitious
damping ``xi`` (term ``xi omega D (x) M z``), with the two conditions that fix the phase
(no ``sin(omega t)`` term at the reference DOF, so ``x'_dof(0) = 0`` at the fundamental) and
the amplitude (``x_dof(0) = A``). A conservative system's periodic orbits come in one-
parameter families, which leaves the plain system singular; ``xi`` lifts that and is zero
at the solution (Munoz-Almaraz et al. 2003). Velocity-dependent forces are dissipative and
have no backbone: pass the conservative part of the force. Each amplitude starts from the
previous solution (the first from the linear mode).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.linalg import eigh
from scipy.special import ellipk

from ..results.nonlinear_sweep import Backbone
from ..system import LinearSystem, real_array
from .harmonic_balance import HarmonicBalance, NotConverged, peak_amplitudes

#: Amplitudes per backbone at most (checked before any work).
MAX_AMPLITUDES = 100_000


def duffing_backbone(mass: float, stiffness: float, cubic: float, amplitude: ArrayLike):
    """Exact angular frequency [rad/s] of ``m x'' + k x + k3 x^3 = 0`` at amplitude ``A`` [m].

    ``amplitude`` of any shape gives the same shape. ``ValueError`` for a softening spring
    (``cubic < 0``) at ``A >= sqrt(k / |k3|)``, where the motion is not periodic.
    """
    A = np.asarray(real_array("amplitude", amplitude))
    if mass <= 0 or stiffness <= 0:
        raise ValueError("`mass` and `stiffness` must be > 0")
    w2 = stiffness + cubic * A**2
    if np.any(w2 <= 0):
        raise ValueError(
            f"`amplitude` must be below sqrt(k / |k3|) = {np.sqrt(stiffness / -cubic):.6g} m "
            "for a softening spring (beyond it the motion escapes)"
        )
    p = cubic * A**2 / (2 * w2)
    return np.pi * np.sqrt(w2 / mass) / (2 * ellipk(p))


def duffing_backbone_first_harmonic(mass: float, stiffness: float, cubic: float, amplitude):
    """The one-harmonic backbone ``sqrt((k + 3/4 k3 A^2) / m)`` [rad/s] at amplitudes ``A`` [m]."""
    A = np.asarray(amplitude, dtype=float)
    return np.sqrt((stiffness + 0.75 * cubic * A**2) / mass)


def backbone(
    system: LinearSystem,
    force: Any,
    amplitudes: ArrayLike,
    *,
    mode: int = 1,
    dof: int | None = None,
    harmonics: int = 7,
    samples: int | None = None,
    tol: float = 1e-11,
    max_iter: int = 40,
) -> Backbone:
    """The harmonic-balance backbone of one mode of the undamped system.

    Parameters
    ----------
    system : LinearSystem
        ``M`` and ``K`` are used; ``C`` is ignored (the backbone is undamped).
    force : object
        The conservative nonlinear force (``force`` / ``jacobian`` methods).
    amplitudes : array_like, shape (k,)
        ``x_dof(0)`` [m], > 0 and increasing (each solve starts from the previous one).
    mode : int
        Which linear mode the backbone grows from, from 1 (lowest frequency).
    dof : int, optional
        Reference DOF (column from 0); default where that mode's shape is largest.
    harmonics, samples : int
        ``H`` and AFT samples (see :class:`HarmonicBalance`).
    tol, max_iter : float, int
        Newton: converged when ``|R| <= tol * |K| A``.

    Raises
    ------
    NotConverged
        At the first amplitude that Newton's method cannot solve (the message names it).
    """
    A = np.atleast_1d(real_array("amplitudes", amplitudes))
    if A.ndim != 1 or not 1 <= len(A) <= MAX_AMPLITUDES:
        raise ValueError(f"`amplitudes` must be a vector of 1..{MAX_AMPLITUDES} values")
    if not np.all(np.isfinite(A)) or np.any(A <= 0) or np.any(np.diff(A) <= 0):
        raise ValueError("`amplitudes` must be finite, > 0 and increasing")
    n = system.n_dof
    if not isinstance(mode, (int, np.integer)) or not 1 <= mode <= n:
        raise ValueError(f"`mode` must be a whole number in 1..{n}; got {mode!r}")
    undamped = LinearSystem(system.M, np.zeros((n, n)), system.K)
    problem = HarmonicBalance(undamped, force, np.zeros(n), harmonics, samples)
    zero = np.zeros(n)
    jx, _ = force.jacobian(zero, zero)
    w2, shapes = eigh(system.K + np.asarray(jx, dtype=float), system.M)
    if w2[mode - 1] <= 0:
        raise ValueError(f"mode {mode} has no positive natural frequency")
    shape = shapes[:, mode - 1]
    j = int(np.argmax(np.abs(shape))) if dof is None else dof
    if not isinstance(j, (int, np.integer)) or not 0 <= j < n:
        raise ValueError(f"`dof` must be a DOF column in 0..{n - 1}; got {dof!r}")
    if shape[j] == 0:
        raise ValueError(f"mode {mode} does not move DOF column {j}; choose another `dof`")
    m = problem.basis.size
    Z = np.zeros((m, n))
    Z[1] = shape / shape[j] * A[0]
    u = np.concatenate((Z.ravel(), [np.sqrt(w2[mode - 1]), 0.0]))
    scale = float(np.linalg.norm(system.K, 2))
    solutions = []
    for i, a in enumerate(A):
        if i >= 2:  # secant predictor in the amplitude
            u = u + (u - solutions[-2]) * (a - A[i - 1]) / (A[i - 1] - A[i - 2])
        elif i == 1:
            u = u * np.append(np.full(m * n, a / A[0]), [1.0, 1.0])
        try:
            u = _solve(problem, u, a, j, tol * scale * a, max_iter)
        except NotConverged:
            if i == 0:
                raise
            try:
                u = _substeps(problem, solutions[-1], A[i - 1], a, j, tol * scale, max_iter)
            except NotConverged:
                raise NotConverged(
                    f"backbone: no free periodic solution found at amplitude {a:.6g} m"
                ) from None
        solutions.append(u)
    U = np.array(solutions)
    coefficients = U[:, :-2].reshape(len(A), m, n)
    return Backbone(
        amplitude=A,
        omega=U[:, -2],
        coefficients=coefficients,
        peak=peak_amplitudes(coefficients),
        dof=j,
        harmonics=problem.harmonics,
    )


def _substeps(problem: HarmonicBalance, u, a0, a1, j, tol, max_iter, depth: int = 6):
    """From the solution ``u`` at amplitude ``a0`` to ``a1`` in halved amplitude steps (a
    contact onset between them bends the backbone beyond the secant's reach)."""
    middle = 0.5 * (a0 + a1)
    for a_from, a_to in ((a0, middle), (middle, a1)):
        guess = u * np.append(np.full(len(u) - 2, a_to / a_from), [1.0, 1.0])
        try:
            u = _solve(problem, guess, a_to, j, tol * a_to, max_iter)
        except NotConverged:
            if depth == 0:
                raise
            u = _substeps(problem, u, a_from, a_to, j, tol, max_iter, depth - 1)
    return u


def _solve(problem: HarmonicBalance, u, a, j, tol, max_iter):
    """Newton on ``[R + xi omega (D (x) M) z, b1_j, x_j(0) - a]`` in ``u = [z, omega, xi]``."""
    size, n = problem.size, problem.n_dof
    DM = np.kron(problem.basis.derivative, problem.system.M)
    phase = np.zeros(size)
    phase[2 * n + j] = 1.0  # the sin(omega t) coefficient of DOF j
    level = np.zeros(size)
    level[j::n] = problem.basis.synthesis[0]  # x_j(0) = sum of the cos coefficients and mean
    u = np.array(u, dtype=float)
    for _ in range(max_iter + 1):
        z, omega, xi = u[:-2], u[-2], u[-1]
        lin = problem.linearize(z, omega)
        R = np.concatenate((lin.residual + xi * omega * DM @ z, [phase @ z, level @ z - a]))
        if not np.all(np.isfinite(R)) or omega <= 0:
            break
        if np.linalg.norm(R) <= tol:
            return u
        J = np.zeros((size + 2, size + 2))
        J[:size, :size] = lin.jacobian + xi * omega * DM
        J[:size, size] = lin.omega_derivative + xi * DM @ z
        J[:size, size + 1] = omega * DM @ z
        J[size, :size], J[size + 1, :size] = phase, level
        step = np.linalg.solve(J, R)
        # halve the step while it does not reduce |R| (a stop's contact onset between two
        # amplitudes bends the backbone: the full step can leave the curve)
        for _ in range(12):
            trial = u - step
            z, omega, xi = trial[:-2], trial[-2], trial[-1]
            if omega > 0:
                r = problem.residual(z, omega) + xi * omega * DM @ z
                norm = np.linalg.norm(np.concatenate((r, [phase @ z, level @ z - a])))
                if np.isfinite(norm) and norm < np.linalg.norm(R):
                    break
            step = step / 2
        u = trial
    raise NotConverged(f"backbone: no free periodic solution found at amplitude {a:.6g} m")
