"""The lowest modes of a large or sparse system by shift-invert Lanczos/Arnoldi (ARPACK).

Undamped modes: ``K phi = lambda M phi`` for the ``k`` smallest ``lambda`` by
:func:`scipy.sparse.linalg.eigsh` in shift-invert mode about ``sigma`` slightly below 0 (so
that ``K - sigma M`` is positive definite even with rigid-body modes, and factors once with
SuperLU); the ``k`` eigenvalues nearest ``sigma`` are then the lowest ``k``.

Damping: when the modes diagonalise ``C`` (proportional damping), ``zeta_i =
phi_i^T C phi_i / (2 omega_i)``. Otherwise the damped eigenvalues ``s`` of the lowest modes
come from the state-space pencil ``A z = s B z`` (``A = [[0, I], [-K, -C]]``,
``B = [[I, 0], [0, M]]``) by :func:`scipy.sparse.linalg.eigs` in shift-invert mode: one
application of ``(A - sigma B)^-1 B`` is one solve with the ``n x n`` matrix
``K + sigma C + sigma^2 M``, so nothing of size ``2n`` is factored.

Pure core: numpy/scipy only.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import LinearOperator, eigs, eigsh, splu
from scipy.sparse.linalg import norm as sparse_norm

from .modal import PROPORTIONAL_RTOL, RIGID_RTOL, _classify, _pair_roots, pair_eigenvalues
from .results.modes import ModalResult
from .sparse_system import SparseSystem, positive_pivots, symmetric_factor
from .system import LinearSystem

#: The shift is ``-SHIFT_RTOL * max|K| / max|M|``: far below any elastic eigenvalue that
#: double precision resolves, and enough to make ``K - sigma M`` definite with rigid modes.
SHIFT_RTOL = 1e-10
#: Most modes asked of the sparse eigensolver (ARPACK keeps ~2k vectors of length n).
MAX_SPARSE_MODES = 500
#: A state-space eigenvalue whose imaginary part is at most this fraction of ``|s|`` is real
#: (ARPACK's complex arithmetic leaves a rounding-level imaginary part on real roots).
REAL_RTOL = 1e-10
#: Fixed seed of ARPACK's start vector: the same model gives the same bytes.
START_SEED = 20_260_101


def as_sparse_system(system: SparseSystem | LinearSystem) -> SparseSystem:
    """A :class:`SparseSystem` of ``system`` (a dense one is converted, not re-checked
    beyond the sparse rules)."""
    if isinstance(system, SparseSystem):
        return system
    if isinstance(system, LinearSystem):
        return SparseSystem(
            sp.csc_matrix(system.M), sp.csc_matrix(system.C), sp.csc_matrix(system.K)
        )
    raise ValueError(
        f"`system` must be a SparseSystem or a LinearSystem; got {type(system).__name__}"
    )


def _count(k, n: int) -> int:
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= k:
        raise ValueError(f"`k` must be a whole number >= 1; got {k!r}")
    if k > min(n, MAX_SPARSE_MODES):
        raise ValueError(
            f"`k` must be at most {min(n, MAX_SPARSE_MODES)} (the system's {n} DOF and the "
            f"limit of {MAX_SPARSE_MODES} modes); got {k}"
        )
    return int(k)


def shifted_factor(system: SparseSystem):
    """``(sigma, lu)``: the shift [rad^2/s^2] and the SuperLU factor of ``K - sigma M``."""
    M, K = system.M, system.K
    scale = max(float(np.max(np.abs(K.data), initial=0.0)), np.finfo(float).tiny)
    sigma = -SHIFT_RTOL * scale / float(np.max(np.abs(M.data)))
    for _ in range(4):  # a semi-definite K may need a larger shift to factor definitely
        lu = symmetric_factor((K - sigma * M).tocsc())
        if positive_pivots(lu):
            return sigma, lu
        sigma *= 1e3
    raise ValueError("`K` is not positive semi-definite: `K - sigma M` does not factor")


def undamped_lowest(system: SparseSystem, k: int):
    """``(lam (k,), Phi (n, k), sigma, factor)``: the lowest ``k`` eigenpairs of ``K phi =
    lambda M phi``, ascending, ``Phi^T M Phi = I``, each column signed so that its largest
    entry is > 0; the shift and the factor of ``K - sigma M`` (:func:`shifted_factor`)."""
    n = system.n_dof
    k = _count(k, n)
    sigma, lu = shifted_factor(system)
    if k >= n - 1:  # ARPACK needs k < n: the whole (small) problem, densely
        from .modal import undamped_modes

        lam, phi = undamped_modes(system.K.toarray(), system.M.toarray())
        lam, phi = lam[:k], phi[:, :k]
    else:
        v0 = np.random.default_rng(START_SEED).standard_normal(n)
        M = system.M
        if M.nnz == np.count_nonzero(M.diagonal()):  # lumped (diagonal) mass: D
            # the standard symmetric problem D^1/2 (K - sigma D)^-1 D^1/2 y = nu y: no
            # M-inner products in ARPACK (a third less time on a 100,000-DOF lattice)
            root = np.sqrt(M.diagonal())
            op = LinearOperator((n, n), matvec=lambda x: root * lu.solve(root * x), dtype=float)
            nu, y = eigsh(op, k, which="LM", v0=v0)
            lam, phi = sigma + 1.0 / nu, y / root[:, None]
        else:
            op = LinearOperator((n, n), matvec=lu.solve, dtype=float)
            lam, phi = eigsh(system.K, k, M, sigma=sigma, which="LM", OPinv=op, v0=v0)
        order = np.argsort(lam)
        lam, phi = lam[order], phi[:, order]
        # ARPACK's vectors are M-orthonormal to its tolerance; make them so to rounding
        phi = phi / np.sqrt(np.einsum("ij,ij->j", phi, system.M @ phi))
    biggest = np.argmax(np.abs(phi), axis=0)
    phi = phi * np.sign(phi[biggest, np.arange(phi.shape[1])])
    return lam, phi, sigma, lu


def lowest_modes(system: SparseSystem | LinearSystem, k: int) -> ModalResult:
    """The lowest ``k`` modes of ``system`` (sparse or dense) as a :class:`ModalResult`
    whose arrays have ``k`` modes (``mode_shapes`` of shape (n, k)).

    Raises
    ------
    ValueError
        ``k`` not a whole number from 1 to ``min(n, MAX_SPARSE_MODES)``; a system that is
        neither a :class:`SparseSystem` nor a :class:`LinearSystem`.
    """
    system = as_sparse_system(system)
    lam, phi, sigma, _ = undamped_lowest(system, k)
    return modal_result(system, lam, phi, sigma)


def modal_result(system: SparseSystem, lam: np.ndarray, phi: np.ndarray, sigma: float):
    """The :class:`ModalResult` of the eigenpairs ``lam``, ``phi`` of :func:`undamped_lowest`."""
    # rigid-body modes: an eigenvalue at rounding level of the stiffness' scale is zero
    k_scale = float(np.max(np.abs(system.K.data), initial=0.0)) / float(
        np.max(np.abs(system.M.data))
    )
    lam = np.where(np.abs(lam) <= RIGID_RTOL * k_scale, 0.0, lam)
    omega = np.sqrt(np.clip(lam, 0.0, None))
    modal_c = phi.T @ (system.C @ phi)
    c_scale = max(float(np.max(np.abs(modal_c))), np.finfo(float).tiny)
    off = modal_c - np.diag(np.diag(modal_c))
    proportional = bool(np.max(np.abs(off), initial=0.0) <= PROPORTIONAL_RTOL * c_scale)
    if proportional or not system.damped:
        c_ii = np.diag(modal_c)
        with np.errstate(divide="ignore", invalid="ignore"):
            zeta = np.where(omega > 0, c_ii / (2.0 * np.where(omega > 0, omega, 1.0)), np.nan)
        damped = np.abs(c_ii) > 0
        roots = np.array(
            [_pair_roots(w, z if np.isfinite(z) else 0.0) for w, z in zip(omega, zeta)]
        ).reshape(-1, 2)
        for i in np.flatnonzero(omega == 0):
            roots[i] = (0.0, -c_ii[i])
    else:
        roots, zeta, damped = damped_lowest(system, phi.shape[1], sigma)
    regimes = tuple(_classify(float(z), system.damped and bool(d)) for z, d in zip(zeta, damped))
    return ModalResult(
        natural_frequencies=omega,
        mode_shapes=phi,
        damping_ratios=np.asarray(zeta, dtype=float),
        eigenvalues=roots,
        damped_frequencies=np.abs(roots[:, 0].imag),
        proportional=proportional,
        regimes=regimes,
    )


def damped_lowest(system: SparseSystem, k: int, sigma: float):
    """``(roots (k, 2), zeta (k,), damped (k,))`` of the ``k`` damped modes nearest the
    shift, by shift-invert Arnoldi on the state-space pencil (see the module docstring)."""
    n = system.n_dof
    M, C, K = system.M, system.C, system.K
    if 2 * k >= 2 * n - 1:  # ARPACK needs 2k < 2n - 1: the small problem, densely
        from .modal import _state_space_modes

        return _state_space_modes(system.dense().state_matrices()[0], n)
    # (A - sigma B)^-1 B [p; q]: u from (K + sigma C + sigma^2 M) u = -(M q + (C + sigma M) p)
    lu = splu((K + sigma * C + sigma * sigma * M).tocsc(), permc_spec="MMD_AT_PLUS_A")
    CsM = (C + sigma * M).tocsr()

    def apply(z: np.ndarray) -> np.ndarray:
        p, q = z[:n], z[n:]
        u = lu.solve(-(M @ q + CsM @ p))
        return np.concatenate((u, p + sigma * u))

    op = LinearOperator((2 * n, 2 * n), matvec=apply, dtype=float)
    v0 = np.random.default_rng(START_SEED).standard_normal(2 * n)
    nu = eigs(op, 2 * k, which="LM", v0=v0, return_eigenvectors=False)
    s = sigma + 1.0 / nu
    real = np.abs(s.imag) <= REAL_RTOL * np.abs(s)
    s = np.where(real, s.real + 0j, s)
    # the rounding of s is relative to the largest |s| of the whole system, ~ omega_max:
    # estimated by sqrt(||K||_1 / max|M|) (the dense check uses the largest computed |s|)
    scale = float(sparse_norm(K, 1)) if K.nnz else 0.0
    scale = max(float(np.max(np.abs(s))), np.sqrt(scale / float(np.max(np.abs(M.data)))))
    roots, zeta, damped = pair_eigenvalues(s, k, scale)
    if roots.shape[0] < k:
        raise ValueError(
            f"the {2 * k} state-space eigenvalues nearest 0 make only {roots.shape[0]} of the "
            f"{k} modes (heavily overdamped modes); ask for fewer modes"
        )
    return roots, zeta, damped
