"""The dynamic stiffness ``K - omega^2 M + i omega C`` and the steady-state response."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..system import HarmonicForce, LinearSystem
from . import refinement
from .banded import band_storage, matrix_bandwidth, solve_banded
from .chain import solve_chain
from .chain_entries import chain_entries, chain_response
from .chain_modes import LARGE_CHAIN_DOF, band_norm, tridiagonal_bands
from .checks import as_force, as_omega, check_system
from .double_double import complex_array
from .modes import SweepModes, chain_floats, sweep_modes
from .rows import row_bound, row_max_abs
from .tridiagonal import solve_tridiagonal

#: A frequency is suspected singular when
#: ``max|X| * (||K|| + omega^2 ||M|| + omega ||C||) * SINGULAR_RTOL > max|F|``, i.e. when the
#: response amplifies the load by more than ``1 / SINGULAR_RTOL`` relative to the size of the
#: terms of the dynamic stiffness, a normwise bound beyond which the solution may carry no
#: significant digit. It is singular (response ``inf``) only if it is also at a pole (see
#: :data:`POLE_RTOL`): the bound is far too pessimistic for a soft mount under stiff links,
#: whose large responses the elimination computes to ~1e-11.
SINGULAR_RTOL = 1e3 * np.finfo(float).eps
#: ``A(omega) = K - omega^2 M + i omega C`` is singular only at ``omega = 0`` with a
#: rigid-body mode and at the natural frequency of a mode with ``C phi = 0``
#: (``x^H A x = 0`` needs ``x^H C x = 0``, ``C`` being positive semi-definite). A suspect
#: frequency is at such a pole when within ``POLE_RTOL`` of it (relative; for ``omega = 0``,
#: relative to the highest natural frequency).
POLE_RTOL = 1e-6
#: Fewest frequencies of one :meth:`DynamicStiffness.entries` call computed by continued
#: fractions: a step costs about 1 us per mass whatever their number, one LAPACK solve about
#: 50 ns per mass and frequency.
FRACTIONS_MIN_BATCH = 128

_EPS = np.finfo(float).eps
#: Memory budget (number of complex entries) of one batch of frequencies.
_CHUNK_ENTRIES = 1 << 20


class DynamicStiffness:
    """``A(omega) = K - omega^2 M + i omega C`` of one system, and ``A(omega)^-1 F``.

    The structure is detected once: 1 DOF is solved in closed form (vectorised over
    frequency); diagonal and tridiagonal systems (2 DOF among them) by division and by
    tridiagonal elimination with partial pivoting (vectorised over frequency, or one LAPACK
    ``zgtsv`` per frequency, whichever the cost model favours); other banded systems with
    ``n >= 64`` by ``scipy.linalg.solve_banded`` per frequency; everything else by batched
    dense LU (``np.linalg.solve``). Systems whose natural frequencies span more than
    :data:`~springmass.frequency.refinement.REFINE_SPREAD` (stiff links on a soft
    mount) are then refined with residuals computed in twice the working precision
    (:meth:`residual`), to the digits of the exact solution of the system's own numbers.
    For a chain (``system.elements``) those numbers are its masses, springs and dampers,
    not ``K[i, i] = k_i + k_{i+1}`` rounded: it is solved and its residual computed from
    them (:mod:`springmass.frequency.chain`). A large chain under one load, never singular
    (:attr:`by_fractions`), has its response and entries by continued fractions of its
    elements instead (:mod:`springmass.frequency.chain_entries`): each entry relatively
    accurate, nothing to refine.

    A force that grows with the frequency, ``F omega^p`` (``force_power`` p = 2: a rotating
    unbalance's ``m_e omega^2``), scales every response by ``omega^p`` after the solve.
    """

    def __init__(
        self,
        system: LinearSystem,
        force: np.ndarray,
        modes: SweepModes | None = None,
        force_power: int = 0,
    ):
        self.system = system
        self.force_power = int(force_power)
        self._modes = modes  # computed when first needed, when not given
        self._refines = None  # see refines
        self._by_fractions = None  # see by_fractions
        self._diagonal_list = None  # see _offsets
        self.elements = system.elements  # a chain's masses, springs, dampers, or None
        self.n = n = system.n_dof
        self.force = force = np.asarray(force, dtype=complex)
        self.force_norm = float(np.max(np.abs(force)))
        bands = tridiagonal_bands(system)
        self.chain_like = bands is not None
        if bands is None:
            M, C, K = system.M, system.C, system.K
            self.damped = bool(np.any(C != 0))
            self.norms = tuple(  # infinity norms of K, M, C
                float(np.max(np.sum(np.abs(a), axis=1))) for a in (K, M, C)
            )
            p = matrix_bandwidth(M, C, K)
        else:  # from the bands: no n x n array for a large chain
            mb, cb, kb = bands
            self.damped = bool(np.any(cb.main != 0) or np.any(cb.off != 0))
            self.norms = tuple(band_norm(b) for b in (kb, mb, cb))
            p = int(np.any(kb.off != 0) or np.any(cb.off != 0))
        if n == 1:
            self.kind = "scalar"
        elif p == 0:
            self.kind = "diagonal"
        elif p == 1 or n == 2:  # 2 x 2 too: Cramer's a d - b^2 cancels (1e24 - 1e24 + 1e12)
            self.kind = "tridiagonal"
        elif n >= 64 and p <= n // 8:
            self.kind = "banded"
        else:
            self.kind = "dense"
        if self.kind in ("diagonal", "tridiagonal"):
            if bands is None:  # (sub, main, super) x (K, M, C); symmetric: super is sub
                off, main = (tuple(np.diagonal(a, o).copy() for a in (K, M, C)) for o in (-1, 0))
                self.diagonals = (off, main, off)
            else:
                mb, cb, kb = bands
                off = (kb.off, mb.off, cb.off)
                self.diagonals = (off, (kb.main, mb.main, cb.main), off)
        if self.kind == "banded":
            self.p = p
            self.bands = tuple(band_storage(a, p) for a in (K, M, C))

    @property
    def M(self) -> np.ndarray:
        """The system's ``M`` [kg], shape (n, n) (assembled on first use for a chain)."""
        return self.system.M

    @property
    def C(self) -> np.ndarray:
        """The system's ``C`` [N s/m], shape (n, n)."""
        return self.system.C

    @property
    def K(self) -> np.ndarray:
        """The system's ``K`` [N/m], shape (n, n)."""
        return self.system.K

    # -- batches ---------------------------------------------------------------------------
    def solve(self, omega: np.ndarray) -> np.ndarray:
        """Response ``X``, shape (k, n) [m], at ``omega`` of shape (k,) [rad/s]."""
        return self.solve_columns(omega)[0]

    def solve_columns(
        self, omega: np.ndarray, columns: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(X[:, columns], max_j |X[:, j]|)``, shapes (k, c) [m] and (k,) [m], at
        ``omega`` of shape (k,) [rad/s]; ``columns`` (0-based, default all) are the DOFs
        kept, the largest amplitude is over every DOF (``inf`` at a singular frequency;
        over the columns kept where :attr:`by_fractions`, which computes no other DOF).
        Frequencies are solved in batches, so memory grows as ``k c``, not ``k n``."""
        omega = np.asarray(omega, dtype=float).ravel()
        k, n = omega.size, self.n
        if columns is not None and self.by_fractions:
            return self._columns_by_fractions(omega, np.asarray(columns, dtype=int))
        width = n if columns is None else len(columns)
        out = np.zeros((k, width), dtype=complex)
        biggest = np.zeros(k)
        if k == 0 or self.force_norm == 0.0:
            return out, biggest
        chunk = max(1, _CHUNK_ENTRIES // (n * n if self.kind == "dense" else n))
        with np.errstate(all="ignore"):
            for start in range(0, k, chunk):
                sl = slice(start, start + chunk)
                x = self._response(omega[sl])
                if self.force_power:  # part by part: inf + 0j stays inf + 0j
                    gain = omega[sl, None] ** self.force_power
                    x.real, x.imag = x.real * gain, x.imag * gain
                biggest[sl] = row_max_abs(x)
                out[sl] = x if columns is None else x[:, columns]
            singular = ~np.isfinite(biggest)
            suspect = ~singular & self.suspect(omega, biggest)
        if suspect.any():
            singular |= suspect & self._at_pole(omega)
        out[singular] = complex(np.inf, 0.0)
        biggest[singular] = np.inf
        return out, biggest

    def _response(self, omega: np.ndarray) -> np.ndarray:
        """The whole response (k, n) at ``omega`` (k,): by continued fractions where
        :attr:`by_fractions` (each entry relatively accurate, so nothing to refine), else
        solved and, where :attr:`refines`, refined."""
        if self.by_fractions:
            load = int(np.flatnonzero(self.force)[0])
            x, ok = chain_response(self.elements, load, self.force[load], omega)
            if ok.all():
                return x
            x = np.array(x)  # an exact zero pivot: those frequencies with row exchanges
            x[~ok] = self._response_solved(omega[~ok])
            return x
        return self._response_solved(omega)

    def _response_solved(self, omega: np.ndarray) -> np.ndarray:
        """:meth:`_response` by the solves, refined where :attr:`refines`."""
        x = self._solve(omega)
        return self._refined(omega, x) if self.refines else x

    def suspect(self, omega: np.ndarray, amplitude: np.ndarray) -> np.ndarray:
        """Whether a response of size ``amplitude`` [m] at ``omega`` (of the force
        ``F omega^p``) passes the normwise bound of :data:`SINGULAR_RTOL` (it may then carry
        no significant digit)."""
        norm_k, norm_m, norm_c = self.norms
        terms = norm_k + omega * omega * norm_m + omega * norm_c
        with np.errstate(all="ignore"):
            force = self.force_norm * omega**self.force_power
            return amplitude * terms * SINGULAR_RTOL > force

    def _at_pole(self, omega: np.ndarray, rtol: float = POLE_RTOL) -> np.ndarray:
        """Whether each ``omega`` is within :data:`POLE_RTOL` of a pole of ``A(omega)^-1``."""
        if self._modes is None:
            self._modes = sweep_modes(self.system, self.force)
        modes = self._modes
        poles = modes.omega[modes.undamped]
        near = np.zeros(omega.shape, dtype=bool)
        if modes.rigid:
            near |= omega <= rtol * modes.highest
        for pole in poles:
            near |= np.abs(omega - pole) <= rtol * pole
        return near

    @property
    def by_fractions(self) -> bool:
        """Whether :meth:`entries` come from the continued fractions of
        :func:`~springmass.frequency.chain_entries.chain_entries`: a chain of more than
        :data:`~springmass.frequency.chain_modes.LARGE_CHAIN_DOF` masses (smaller ones keep
        the solves of earlier versions, to the bit) under a load on one mass, never
        singular: no undamped and no rigid-body mode among the modes given, or, without
        them (not computed for this), a damper in every element and a wall."""
        if self._by_fractions is None:
            self._by_fractions = False
            if self.elements is not None and self.n > LARGE_CHAIN_DOF:
                if np.count_nonzero(self.force) == 1:
                    if self._modes is not None:
                        modes = self._modes
                        self._by_fractions = not (modes.rigid or bool(modes.undamped.any()))
                    else:  # C positive definite: every mode is damped, A(omega) regular
                        held = not chain_floats(self.elements)
                        self._by_fractions = held and bool(np.all(self.elements.dampers > 0))
        return self._by_fractions

    def _columns_by_fractions(
        self, omega: np.ndarray, columns: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`solve_columns` of the columns asked for by :meth:`entries`; the largest
        amplitude is then over those columns only (no other DOF is computed)."""
        k, width = omega.size, columns.size
        values = self.entries(np.repeat(omega, width), np.tile(columns, k)).reshape(k, width)
        biggest = row_max_abs(values) if width else np.zeros(k)
        return values, biggest

    def entries(self, omega: np.ndarray, dofs: np.ndarray) -> np.ndarray:
        """``X[dofs[p]]`` at ``omega[p]`` for each ``p``, shape (P,), complex: the entries
        of :meth:`solve` (``inf`` at a singular frequency), without its ``(P, n)`` copy."""
        omega = np.asarray(omega, dtype=float).ravel()
        dofs = np.asarray(dofs, dtype=int).ravel()
        # few frequencies: the fractions' Python loop over the masses costs more than LAPACK,
        # unless the solves would be refined (several solves and residuals each)
        few = omega.size < FRACTIONS_MIN_BATCH and not self.refines
        if omega.size and not few and self.force_norm != 0.0 and self.by_fractions:
            load = int(np.flatnonzero(self.force)[0])
            out, ok = chain_entries(self.elements, load, self.force[load], omega, dofs)
            if self.force_power:
                gain = omega**self.force_power
                out.real, out.imag = out.real * gain, out.imag * gain
            if not ok.all():  # an exact zero pivot: the solve with row exchanges
                out[~ok] = self._solved_entries(omega[~ok], dofs[~ok])
            return out
        return self._solved_entries(omega, dofs)

    def _solved_entries(self, omega: np.ndarray, dofs: np.ndarray) -> np.ndarray:
        """:meth:`entries` from solves of the whole response."""
        out = np.zeros(omega.size, dtype=complex)
        if omega.size == 0 or self.force_norm == 0.0:
            return out
        singular = np.zeros(omega.size, dtype=bool)
        chunk = max(1, _CHUNK_ENTRIES // (self.n * self.n if self.kind == "dense" else self.n))
        with np.errstate(all="ignore"):
            for start in range(0, omega.size, chunk):
                sl = slice(start, start + chunk)
                w = omega[sl]
                x = self._solve(w)
                if self.refines:
                    x = self._refined(w, x)
                out[sl] = x[np.arange(w.size), dofs[sl]]
                # max_j |x_j| <= 2 max(|Re x_j|, |Im x_j|): the exact largest amplitude only
                # where that bound is suspect (|x_j| over (k, n) costs more than the solve)
                bound = row_bound(x)
                if self.force_power:
                    gain = w**self.force_power
                    bound *= gain * (1.0 + 8 * _EPS)
                    out.real[sl] *= gain  # part by part: inf + 0j stays inf + 0j
                    out.imag[sl] *= gain
                bad = ~np.isfinite(bound)
                check = np.flatnonzero(~bad & self.suspect(w, bound))
                if check.size:
                    y = x[check]
                    if self.force_power:
                        g = gain[check, None]
                        y.real, y.imag = y.real * g, y.imag * g
                    biggest = row_max_abs(y)
                    bad[check] = ~np.isfinite(biggest) | (
                        self.suspect(w[check], biggest) & self._at_pole(w[check])
                    )
                singular[sl] = bad
        out[singular] = complex(np.inf, 0.0)
        return out

    def _solve(self, omega: np.ndarray, rhs: np.ndarray | None = None) -> np.ndarray:
        """``A(omega[i])^-1 rhs[i]``, shape (k, n); ``rhs`` (k, n) defaults to the force."""
        rhs = np.broadcast_to(self.force, (omega.size, self.n)) if rhs is None else rhs
        if self.elements is not None and self.refines:
            out, exchange = solve_chain(self.elements, omega, rhs)
            if exchange.any():  # a pivot cancelled: row exchanges needed
                out[exchange] = self._solve_assembled(omega[exchange], rhs[exchange])
            return out
        return self._solve_assembled(omega, rhs)

    def _solve_assembled(self, omega: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """:meth:`_solve` with the matrices ``M``, ``C``, ``K``."""
        w2 = omega * omega
        if self.kind == "scalar":
            M, C, K = self.M, self.C, self.K
            a = complex_array(K[0, 0] - w2 * M[0, 0], omega * C[0, 0])
            return rhs / a[:, None]
        if self.kind == "diagonal":
            kd, md, cd = self.diagonals[1]
            return rhs / complex_array(kd - w2[:, None] * md, omega[:, None] * cd)
        if self.kind == "tridiagonal":
            return solve_tridiagonal(self.diagonals, omega, w2, rhs)
        if self.kind == "banded":
            return solve_banded(self.bands, self.p, omega, w2, rhs)
        M, C, K = self.M, self.C, self.K
        A = K - w2[:, None, None] * M + (1j * omega)[:, None, None] * C
        try:
            return np.linalg.solve(A, rhs[..., None])[..., 0]
        except np.linalg.LinAlgError:  # an exactly singular matrix in the batch
            out = np.empty((omega.size, self.n), dtype=complex)
            for i in range(omega.size):
                try:
                    out[i] = np.linalg.solve(A[i], rhs[i])
                except np.linalg.LinAlgError:
                    out[i] = np.inf
            return out

    # -- iterative refinement (springmass.frequency.refinement) ----------------------------
    @property
    def refines(self) -> bool:
        """Whether :meth:`solve` refines (:func:`~springmass.frequency.refinement.refines`)."""
        if self._refines is None:
            self._refines = refinement.refines(self)
        return self._refines

    def residual(self, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
        """``F - A(omega) x`` as if in twice the working precision
        (:func:`~springmass.frequency.refinement.residual`)."""
        return refinement.residual(self, omega, x)

    def _refined(self, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
        return refinement.refined(self, omega, x)


def frequency_response(
    system: LinearSystem, force: ArrayLike | HarmonicForce, omega: ArrayLike
) -> np.ndarray:
    """Steady-state complex amplitude ``X(omega) = (K - omega^2 M + i omega C)^-1 F``.

    Parameters
    ----------
    system : LinearSystem
        ``M`` [kg], ``C`` [N s/m], ``K`` [N/m], shape (n, n); ``C = 0`` is allowed.
    force : array_like, shape (n,), real or complex, or HarmonicForce
        Force phasor ``F`` [N]: the load is ``Re(F exp(i omega t))``.
    omega : array_like, shape (k,)
        Angular frequencies [rad/s], finite and >= 0, in any order (a scalar is shape (1,)).

    Returns
    -------
    ndarray, shape (k, n), complex
        ``X`` [m], axis order ``[frequency, dof]``: ``x(t) = Re(X exp(i omega t))``. At a
        frequency where the dynamic stiffness is singular to working precision (see
        :data:`SINGULAR_RTOL` and :data:`POLE_RTOL`) every entry is ``inf + 0j``.

    Notes
    -----
    No modal superposition is used (it loses small entries to cancellation): every frequency
    is a direct solve. 1-DOF systems use a closed form vectorised over frequency;
    tridiagonal systems (chains, every 2-DOF system) tridiagonal elimination with partial
    pivoting (never Cramer's rule, whose determinant cancels), refined iteratively when the
    natural frequencies span more than
    :data:`~springmass.frequency.refinement.REFINE_SPREAD` (or, for a chain, two springs
    meeting at a mass do: a chain is then solved from its own springs, not from ``K``); see
    :class:`DynamicStiffness` for the full dispatch.
    """
    system = check_system(system)
    F = as_force(force, system.n_dof)
    w = as_omega(omega, increasing=False)
    return DynamicStiffness(system, F).solve(w)
