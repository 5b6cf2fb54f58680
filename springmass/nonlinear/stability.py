"""Stability of a harmonic-balance solution: Floquet exponents by Hill's method.

A perturbation ``y(t) = exp(lambda t) p(t)`` of the periodic orbit, ``p`` periodic and
expanded in the same harmonics, satisfies the quadratic eigenproblem

    (Delta0 + lambda Delta1 + lambda^2 Delta2) q = 0,
    Delta0 = dR/dz,  Delta1 = 2 omega D (x) M + I (x) C + P_v,  Delta2 = I (x) M,

with ``P_v`` the Galerkin matrix of ``dF/dv`` along the orbit. It is solved as a linear
eigenproblem of twice the size. Of its ``2 n (2H + 1)`` eigenvalues, copies ``lambda + i k
omega`` of the same exponent, the ``2 n`` with the smallest ``|Im lambda|`` are the Floquet
exponents (the fundamental strip ``|Im| <= omega / 2``); the orbit is stable when every real
part is negative. Multipliers are ``exp(lambda T)``, ``T = 2 pi / omega``.

Why Hill and not the monodromy matrix: Hill's method costs one dense eigenproblem built from
the Jacobian that harmonic balance already has (about 0.1 ms for one DOF at ``H = 7``), where
integrating the variational equation over a period costs an ODE solve per point; and at a
turning point ``dR/dz`` is singular, so ``lambda = 0`` is an exact Hill eigenvalue there: the
stability changes exactly at the continuation's turning points. :func:`monodromy_multipliers`
integrates the variational equation along the harmonic-balance orbit; the tests use it to
check Hill's exponents. With Coulomb friction ``P_v`` holds the delta of ``dF/dv`` at each
velocity reversal (:mod:`.piecewise`), the linearization the time-domain period map with
located reversals has too (tests: the multipliers agree within 1e-3 at ``H = 31``).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from .harmonic_balance import HarmonicBalance, Linearization, time_response

#: Real parts above ``STABILITY_TOL * omega`` count as growing (unstable).
STABILITY_TOL = 1e-9


def floquet_exponents(
    problem: HarmonicBalance,
    z: np.ndarray,
    omega: float,
    linearization: Linearization | None = None,
) -> np.ndarray:
    """The ``2 n`` Floquet exponents [1/s] of the solution ``z`` at ``omega`` [rad/s].

    ``linearization`` is ``problem.linearize(z, omega, hill=True)`` when the caller has it
    (the continuation does: :func:`~springmass.nonlinear.continuation.follow`'s ``at_point``).

    Returns
    -------
    ndarray, shape (2n,), complex
        Sorted by decreasing real part (the first decides the stability).
    """
    n, size = problem.n_dof, problem.size
    lin = linearization
    if lin is None or lin.velocity_operator is None:
        lin = problem.linearize(z, omega, hill=True)
    delta1 = omega * problem._DM2 + problem._Cb + lin.velocity_operator
    companion = np.zeros((2 * size, 2 * size))
    companion[:size, size:] = np.eye(size)
    if problem.unit_mass:  # M = I (most scenarios): no products with M^-1
        companion[size:, :size] = -lin.jacobian
        companion[size:, size:] = -delta1
    else:
        companion[size:, :size] = -problem._Minv @ lin.jacobian
        companion[size:, size:] = -problem._Minv @ delta1
    eigenvalues = np.linalg.eigvals(companion)
    chosen = eigenvalues[np.argsort(np.abs(eigenvalues.imag), kind="stable")[: 2 * n]]
    return chosen[np.argsort(-chosen.real, kind="stable")]


def is_stable(exponents: np.ndarray, omega: float) -> bool:
    """Whether every exponent's real part is ``<= STABILITY_TOL * omega``."""
    return bool(np.max(exponents.real) <= STABILITY_TOL * omega)


def multipliers(exponents: np.ndarray, omega: float) -> np.ndarray:
    """Floquet multipliers ``exp(lambda T)`` of exponents ``lambda`` [1/s], ``T = 2 pi / omega``."""
    return np.exp(exponents * (2 * np.pi / omega))


def monodromy_multipliers(
    problem: HarmonicBalance, z: np.ndarray, omega: float, rtol: float = 1e-10
) -> np.ndarray:
    """Floquet multipliers [-] by integrating the variational equation over one period.

    ``Phi' = A(t) Phi``, ``A = [[0, I], [-M^-1 (K + dF/dx), -M^-1 (C + dF/dv)]]`` along the
    harmonic-balance orbit ``x(t)`` (so it checks Hill's method, not the truncation), from
    ``Phi(0) = I`` to ``t = 2 pi / omega`` by DOP853.

    Returns
    -------
    ndarray, shape (2n,), complex
        Eigenvalues of ``Phi(T)``, by decreasing modulus.
    """
    S = problem.system
    n = problem.n_dof
    Z = problem.shape(z)
    dZ = omega * (problem.basis.derivative @ Z)
    M_inv = np.linalg.inv(S.M)

    def rhs(t, phi):
        theta = np.array([omega * t])
        x, v = time_response(Z, theta)[0], time_response(dZ, theta)[0]
        jx, jv = problem.force.jacobian(x, v)
        P = phi.reshape(2 * n, 2 * n)
        top = P[n:]
        bottom = -M_inv @ ((S.K + jx) @ P[:n] + (S.C + jv) @ P[n:])
        return np.concatenate((top, bottom)).ravel()

    T = 2 * np.pi / omega
    sol = solve_ivp(
        rhs, (0.0, T), np.eye(2 * n).ravel(), method="DOP853", rtol=rtol, atol=rtol * 1e-2
    )
    mu = np.linalg.eigvals(sol.y[:, -1].reshape(2 * n, 2 * n))
    return mu[np.argsort(-np.abs(mu), kind="stable")]
