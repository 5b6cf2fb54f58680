"""Modal analysis: natural frequencies, mode shapes, damping ratios and damping regime.

All arrays are ordered by mode from the lowest undamped natural frequency up.
Pure core: numpy/scipy only.
"""

from __future__ import annotations

import numpy as np

from .results.modes import ModalResult
from .system import LinearSystem, require_system

#: Relative tolerance within which a damping ratio counts as exactly 1 (critical) or 0.
CRITICAL_RTOL = 1e-12
#: Relative tolerance on off-diagonal modal damping for damping to count as proportional.
PROPORTIONAL_RTOL = 1e-9
#: An undamped eigenvalue ``omega_n^2`` at most this fraction of the largest is zero: a
#: rigid-body mode. The eigenvalue of an exactly rigid mode comes out below ``eps`` times
#: the largest (measured on free-free chains and dense matrices of 2-1000 DOF), so 16 eps
#: keeps a 20-fold margin while a soft mount 1e-12 as stiff as its links still counts.
RIGID_RTOL = 16 * np.finfo(float).eps
#: A mode shape is untouched by the damping when ``max|C phi|`` is at most this fraction of
#: ``max|C| max|phi|`` (see :func:`damping_free`).
DAMPING_FREE_RTOL = 1e-10
#: Non-proportional damping: a mode counts as damped when ``|s1 + s2|`` exceeds this
#: fraction of the largest ``|s|`` (64 times the rounding of the state-space eigenvalues).
DAMPED_RTOL = 64 * np.finfo(float).eps
#: Eigenvalues below this fraction of the largest are recomputed from the inverse problem
#: (see :func:`undamped_modes`).
SOFT_RTOL = np.sqrt(np.finfo(float).eps)

REGIMES = ("undamped", "underdamped", "critically damped", "overdamped")


def _classify(zeta: float, damped: bool) -> str:
    if not damped:
        return "undamped"
    if np.isnan(zeta) or zeta > 1 + CRITICAL_RTOL:
        return "overdamped"
    if zeta < 1 - CRITICAL_RTOL:
        return "underdamped"
    return "critically damped"


def _pair_roots(omega_n: float, zeta: float) -> tuple[complex, complex]:
    """``s = -zeta omega_n +/- omega_n sqrt(zeta^2 - 1)``, the root with ``Im s >= 0`` first."""
    disc = omega_n * np.emath.sqrt(zeta * zeta - 1.0)
    return complex(-zeta * omega_n + disc), complex(-zeta * omega_n - disc)


def undamped_modes(K: np.ndarray, M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Solve ``K phi = lambda M phi``: ``(lambda, Phi)``, ascending, ``Phi.T M Phi = I``.

    Parameters
    ----------
    K : ndarray, shape (n, n)
        Symmetric stiffness [N/m].
    M : ndarray, shape (n, n)
        Symmetric positive definite mass [kg].

    Returns
    -------
    lam : ndarray, shape (n,)
        ``omega_n^2`` [rad^2/s^2], ascending.
    Phi : ndarray, shape (n, n)
        Mass-normalised mode shapes as columns [kg^-1/2].

    Notes
    -----
    The textbook reduction LAPACK's ``sygv`` also uses: with ``M = L L^T`` (Cholesky),
    ``L^-1 K L^-T y = lambda y`` is an ordinary symmetric problem and ``Phi = L^-T y``.
    Its eigenvalues carry an absolute error of about ``eps * lambda_max``, which wipes out a
    soft mode of a stiff structure (a 1 N/m mount under 1e12 N/m links). Eigenvalues below
    ``sqrt(eps) * lambda_max`` are therefore recomputed, when ``K`` is positive definite,
    from the inverse problem ``M phi = mu K phi`` (``mu = 1 / lambda``), whose largest
    ``mu`` it gives to full relative accuracy. Done with numpy so that the run path need
    not import scipy.linalg (~0.1 s).
    """
    L = np.linalg.cholesky(M)
    lam, y = np.linalg.eigh(_congruence(L, K))
    phi = np.linalg.solve(L.T, y)
    soft = int(np.count_nonzero(lam < SOFT_RTOL * lam[-1]))
    if soft and lam[-1] > 0:
        try:
            LK = np.linalg.cholesky(K)
        except np.linalg.LinAlgError:  # K is singular: its near-zero modes stay as they are
            return lam, phi
        mu, z = np.linalg.eigh(_congruence(LK, M))
        mu, z = mu[::-1][:soft], z[:, ::-1][:, :soft]  # largest mu = smallest lambda first
        lam[:soft] = 1.0 / mu
        phi[:, :soft] = np.linalg.solve(LK.T, z) / np.sqrt(mu)
    return lam, phi


def _congruence(L: np.ndarray, A: np.ndarray) -> np.ndarray:
    """``L^-1 A L^-T``, symmetrised."""
    S = np.linalg.solve(L, np.linalg.solve(L, A).T)
    return 0.5 * (S + S.T)


def modes_without_damping(system: LinearSystem) -> ModalResult:
    """The undamped modes of ``system`` (its ``M`` and ``K``; ``C`` set aside): the
    symmetric problem only, never the ``2n x 2n`` state-space eigenvalues."""
    return modal_analysis(LinearSystem(system.M, np.zeros_like(system.C), system.K))


def damping_free(C: np.ndarray, shapes: np.ndarray) -> bool:
    """Whether the damping leaves the mode shapes ``shapes`` (n, g) alone: ``C phi = 0`` to
    :data:`DAMPING_FREE_RTOL` of ``max|C| max|phi|``. Such a mode is undamped whatever
    ``C`` is: a pole of the frequency response, or a free drift when rigid."""
    scale = float(np.max(np.abs(C))) * float(np.max(np.abs(shapes), initial=0.0))
    return bool(np.max(np.abs(C @ shapes), initial=0.0) <= DAMPING_FREE_RTOL * scale)


def modal_analysis(system: LinearSystem) -> ModalResult:
    """Undamped modes and damped eigenvalues of ``system``.

    Proportional damping uses the modal damping ``phi_i^T C phi_i = 2 zeta_i omega_i``
    exactly. Otherwise (the paper's 2-DOF ``C`` is not proportional to ``K``) the damping
    ratio of each mode comes from the eigenvalues ``s`` of the state matrix, paired into
    modes: ``omega_n = sqrt(s1 s2)`` and ``zeta = -(s1 + s2) / (2 omega_n)``.

    ``ValueError`` when ``system`` is not a :class:`LinearSystem` (build one from the
    matrices with ``LinearSystem(M, C, K)``).
    """
    require_system(system)
    M, C, K = system.M, system.C, system.K
    n = system.n_dof
    lam, phi = undamped_modes(K, M)
    # an eigenvalue is zero (a rigid-body mode) when it is rounding noise relative to the
    # largest one: a relative cutoff, so that the answer does not depend on the units
    lam = np.where(np.abs(lam) <= RIGID_RTOL * float(np.max(np.abs(lam))), 0.0, lam)
    omega = np.sqrt(np.clip(lam, 0.0, None))
    biggest = np.argmax(np.abs(phi), axis=0)
    phi = phi * np.sign(phi[biggest, np.arange(n)])

    modal_c = phi.T @ C @ phi
    c_scale = max(float(np.max(np.abs(modal_c))), np.finfo(float).tiny)
    off = modal_c - np.diag(np.diag(modal_c))
    proportional = bool(np.max(np.abs(off)) <= PROPORTIONAL_RTOL * c_scale)
    has_damping = bool(np.any(C != 0))

    if proportional or n == 1:
        c_ii = np.diag(modal_c)
        with np.errstate(divide="ignore", invalid="ignore"):
            zeta = np.where(omega > 0, c_ii / (2.0 * np.where(omega > 0, omega, 1.0)), np.nan)
        damped = np.abs(c_ii) > 0
        if n == 1:  # zeta = c / (2 sqrt(k m)) directly, so that c = 2 sqrt(km) is exactly 1
            m, c, k = M[0, 0], C[0, 0], K[0, 0]
            zeta = np.array([c / (2.0 * np.sqrt(k * m)) if k > 0 else np.nan])
        roots = np.array(
            [_pair_roots(w, z if np.isfinite(z) else 0.0) for w, z in zip(omega, zeta)]
        )
        for i in np.flatnonzero(omega == 0):
            roots[i] = (0.0, -c_ii[i])  # rigid-body mode: s = 0 and s = -c_ii
    else:
        A, _ = system.state_matrices()
        roots, zeta, damped = _state_space_modes(A, n)
    omega_d = np.abs(roots[:, 0].imag)
    regimes = tuple(_classify(float(z), has_damping and bool(d)) for z, d in zip(zeta, damped))
    return ModalResult(
        natural_frequencies=omega,
        mode_shapes=phi,
        damping_ratios=np.asarray(zeta, dtype=float),
        eigenvalues=roots,
        damped_frequencies=omega_d,
        proportional=proportional,
        regimes=regimes,
    )


def _state_space_modes(A: np.ndarray, n: int):
    """Pair the ``2n`` eigenvalues of the state matrix into ``n`` modes.

    Complex eigenvalues pair with their conjugates; real eigenvalues (overdamped modes) are
    sorted and paired neighbour with neighbour, which is exact for one overdamped mode and a
    documented heuristic for several. Modes come out ordered by ``omega_n = sqrt(s1 s2)``,
    ascending, like the undamped modes they belong to.

    Returns
    -------
    roots : ndarray, shape (n, 2), complex
    zeta : ndarray, shape (n,)
    damped : ndarray of bool, shape (n,)
    """
    return pair_eigenvalues(np.linalg.eigvals(A), n)


def pair_eigenvalues(s: np.ndarray, n: int, scale: float | None = None):
    """Pair state-space eigenvalues ``s`` (shape (2n,), or the ``2n`` of the lowest ``n``
    modes) into ``n`` modes as :func:`_state_space_modes` describes; ``scale`` is the
    largest ``|s|`` of the whole system (default ``max|s|``), for the damped test."""
    # LAPACK returns the eigenvalues of a real matrix as exactly real values and exact
    # conjugate pairs, so the sign of the imaginary part splits them with no tolerance (a
    # tolerance relative to the largest |s| once took a slow oscillating mode of a stiff
    # system for two real roots). A split double root (critical damping) pairs either way.
    complex_s = np.sort_complex(s[s.imag > 0])
    real_s = np.sort(s[s.imag == 0].real)
    pairs = [(z, np.conj(z)) for z in complex_s]
    pairs += [(complex(real_s[i]), complex(real_s[i + 1])) for i in range(0, real_s.size - 1, 2)]
    roots = np.array(pairs[:n], dtype=complex).reshape(-1, 2)
    prod = (roots[:, 0] * roots[:, 1]).real
    total = (roots[:, 0] + roots[:, 1]).real
    omega_n = np.sqrt(np.clip(prod, 0.0, None))
    # a mode is damped when s1 + s2 = -2 zeta omega_n stands out of the eigenvalues'
    # absolute rounding error, about eps times the largest |s|
    scale = float(np.max(np.abs(s))) if scale is None else scale
    damped = np.abs(total) > DAMPED_RTOL * scale
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = np.where(omega_n > 0, -total / (2 * np.where(omega_n > 0, omega_n, 1.0)), np.nan)
    zeta = np.where(damped | np.isnan(zeta), zeta, 0.0)
    order = np.argsort(omega_n, kind="stable")
    return roots[order], zeta[order], damped[order]
