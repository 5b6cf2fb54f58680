"""Steady-state frequency response, resonances and anti-resonances of a linear system.

Conventions used in this module
-------------------------------
* ``n`` is the number of degrees of freedom (DOF); ``k`` the number of frequencies.
* ``omega`` [rad/s] has shape ``(k,)``; ``ratio = omega / reference`` [-] with a reference
  angular frequency ``reference`` [rad/s] (by default the lowest non-zero undamped natural
  frequency).
* ``force`` is the complex amplitude (phasor) ``F`` [N] of shape ``(n,)`` of the load
  ``f(t) = Re(F exp(i omega t))``; a real ``F`` is ``F cos(omega t)`` and
  ``F = amplitude * exp(1j * phase)`` is :class:`~springmass.system.HarmonicForce`
  ``amplitude * cos(omega t + phase)`` (a ``HarmonicForce`` is accepted wherever a force is;
  its own ``omega`` is ignored).
* ``response`` is the complex amplitude ``X`` [m] of the steady state
  ``x(t) = Re(X exp(i omega t))``, solution of ``(K - omega^2 M + i omega C) X = F``; arrays of
  responses have shape ``(k, n)``, axis order ``[frequency, dof]``.
* Amplitude ``|X|`` is in metres (not dB); phase ``angle(X)`` is in degrees in ``[-180, 180)``,
  measured against ``cos(omega t)`` (so against the force itself when ``F`` is real and
  positive): ``0`` below a resonance, ``-90`` at it, towards ``-180`` above it. A real
  negative response (undamped above a resonance) is ``-180``, the limit of damping
  ``C -> 0+``, never ``+180``; ``phase_unwrapped`` is the same phase made continuous over
  frequency, the limit ``C -> 0+`` too (-180 across each pole, +180 across each zero of
  an undamped response; see :attr:`FrequencySweep.phase_unwrapped`).
* DOFs in :class:`Resonance` / :class:`Antiresonance` are numbered from 1; array columns from 0.
* Where the dynamic stiffness ``K - omega^2 M + i omega C`` is singular to working precision
  (an undamped system exactly at a natural frequency, or ``omega = 0`` with a rigid-body mode)
  every entry of the response at that frequency is ``inf + 0j``; no error is raised and no
  numpy warning is emitted.

Pure core: numpy/scipy only, no I/O.
"""

from __future__ import annotations

import dataclasses
import math
import operator
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from scipy.linalg import lapack

from .modal import damping_free, modes_without_damping
from .system import HarmonicForce, LinearSystem

__all__ = [
    "Antiresonance",
    "FrequencySweep",
    "Resonance",
    "find_resonances",
    "frequency_response",
    "ratio_grid",
    "sweep",
]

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
#: A suspect finite peak within this relative distance of an undamped pole is rounding
#: noise beside the pole, not a resonance (see :func:`_find_extrema`).
ROUNDING_ZONE = 1e-2
#: Relative size below which a modal residue ``phi_j (phi^T F)`` counts as zero (the DOF does
#: not take part in the mode); whether ``C phi`` is zero is :func:`springmass.modal.damping_free`.
PARTICIPATION_RTOL = 1e-10
#: A mode damped less than this is reported as a pole (``inf``): its peak ``~1/(2 zeta)`` and
#: half-power width ``~zeta omega`` are beyond what double precision resolves near
#: ``omega_n`` (the response is then capped by rounding, not by damping).
UNRESOLVED_ZETA = 1e-11
#: Iterative refinement (with residuals in twice the precision) is used when the highest
#: natural frequency exceeds this many times the lowest: ``K - omega^2 M`` is then formed
#: with an error up to ``eps (omega_max / omega_min)^2`` relative to the solution (a 1 N/m
#: mount under 1e12 N/m links loses 1e-4), and each step gains that factor.
REFINE_SPREAD = 1e3
#: Most refinement steps per frequency.
REFINE_STEPS = 4
#: A chain that refines is solved from its elements (:meth:`_DynamicStiffness._solve_chain`)
#: by elimination without row exchanges; a frequency at which a pivot cancels below this
#: fraction of its two terms (a leading sub-chain near its natural frequency) is solved by
#: the pivoted elimination of the assembled matrix instead.
CHAIN_PIVOT_RTOL = 2.0**-26
#: Natural frequencies closer than this (relative) are one repeated frequency.
CLUSTER_RTOL = 1e-9
#: Relative tolerance on the frequency at which the refinement of a peak or a notch stops;
#: the amplitude is then exact to rounding (its error is quadratic in the frequency error).
REFINE_RTOL = 1e-10
#: DOFs whose largest finite amplitude is below this fraction of the largest amplitude of all
#: DOFs are rounding noise (e.g. a DOF decoupled from the load) and get no peaks or notches.
NOISE_RTOL = 1e-12

_EPS = np.finfo(float).eps
#: Memory budget (number of complex entries) of one batch of frequencies.
_CHUNK_ENTRIES = 1 << 20


# --------------------------------------------------------------------------------------------
# results


@dataclass(frozen=True)
class Resonance:
    """A local maximum of the amplitude ``|X_j(omega)|`` of one DOF.

    Attributes
    ----------
    dof : int
        DOF number, from 1.
    omega : float
        Frequency of the maximum [rad/s].
    ratio : float
        ``omega / reference`` [-].
    amplitude : float
        Peak amplitude ``|X_j|`` [m]; ``inf`` at an undamped natural frequency.
    bandwidth : float or None
        Half-power (-3 dB) bandwidth [rad/s]: distance between the frequencies on either side
        of the peak where ``|X_j| = amplitude / sqrt(2)``; ``None`` when the peak is undamped
        or when the curve does not fall to that level on one side (within the sweep, and
        before rising again).
    q : float or None
        Quality factor ``omega / bandwidth`` [-]; ``None`` when ``bandwidth`` is.
    """

    dof: int
    omega: float
    ratio: float
    amplitude: float
    bandwidth: float | None = None
    q: float | None = None


@dataclass(frozen=True)
class Antiresonance:
    """A notch of ``|X_j(omega)|``: a zero of the undamped response, on the damped curve.

    Attributes
    ----------
    dof : int
        DOF number, from 1.
    omega : float
        Frequency [rad/s]: the zero itself for an undamped system with a load of uniform
        phase, else the local minimum of the damped ``|X_j|`` beside that zero.
    ratio : float
        ``omega / reference`` [-].
    amplitude : float
        ``|X_j|`` there [m]; exactly 0 for a zero of an undamped response.
    """

    dof: int
    omega: float
    ratio: float
    amplitude: float


@dataclass(frozen=True, eq=False)
class FrequencySweep:
    """Steady-state response over a grid of frequencies, with its peaks and notches.

    Attributes
    ----------
    omega : ndarray, shape (k,)
        Angular frequencies [rad/s], strictly increasing.
    ratio : ndarray, shape (k,)
        ``omega / reference`` [-].
    reference : float
        Reference angular frequency [rad/s].
    response : ndarray, shape (k, n), complex
        Complex amplitudes ``X`` [m], axis order ``[frequency, dof]``.
    resonances : tuple of Resonance
        Every local maximum of every DOF, sorted by DOF then frequency.
    antiresonances : tuple of Antiresonance
        Every notch (zero of the undamped response) of every DOF, sorted by DOF then
        frequency.
    """

    omega: np.ndarray
    ratio: np.ndarray
    reference: float
    response: np.ndarray
    resonances: tuple[Resonance, ...] = ()
    antiresonances: tuple[Antiresonance, ...] = ()

    def __post_init__(self):
        omega = np.array(self.omega, dtype=float)
        ratio = np.array(self.ratio, dtype=float)
        response = np.array(self.response, dtype=complex)
        if omega.ndim != 1 or ratio.shape != omega.shape:
            raise ValueError(
                f"`omega` and `ratio` must have the same shape (k,); got {omega.shape}, "
                f"{ratio.shape}"
            )
        if response.ndim != 2 or response.shape[0] != omega.size:
            raise ValueError(
                f"`response` must have shape (k, n) = ({omega.size}, n); got {response.shape}"
            )
        for name, a in (("omega", omega), ("ratio", ratio), ("response", response)):
            a.setflags(write=False)
            object.__setattr__(self, name, a)
        object.__setattr__(self, "reference", float(self.reference))
        object.__setattr__(self, "resonances", tuple(self.resonances))
        object.__setattr__(self, "antiresonances", tuple(self.antiresonances))

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom ``n``."""
        return self.response.shape[1]

    @property
    def amplitude(self) -> np.ndarray:
        """``|X|``, shape (k, n) [m]."""
        return np.abs(self.response)

    @property
    def phase(self) -> np.ndarray:
        """Phase of ``X`` against ``cos(omega t)``, shape (k, n) [deg], in ``[-180, 180)``."""
        return _phase_degrees(self.response)

    @property
    def phase_unwrapped(self) -> np.ndarray:
        """:attr:`phase` made continuous over frequency, shape (k, n) [deg].

        The limit of damping ``C -> 0+``: from the first frequency where ``X_j`` is finite
        and non-zero (its :attr:`phase`), each next such frequency takes the value of its
        :attr:`phase` plus a multiple of 360 nearest to the previous value
        ``+ 180 * (zeros - poles)``, the exact zeros (antiresonances of amplitude 0) and
        poles (resonances of amplitude ``inf``) of that DOF passed since (a lightly damped
        phase falls by 180 across a resonance and rises by 180 across a notch); a tie goes
        the way of that sum (a double zero, reported once, is a rise of 360). Without exact
        poles and zeros this is ``np.unwrap`` (period 360). ``nan`` where ``X_j`` is infinite
        (a pole) or exactly 0 (a zero of an undamped response): no phase there.
        """
        phase = self.phase
        out = np.full(phase.shape, np.nan)
        poles = [[] for _ in range(self.n_dof)]
        zeros = [[] for _ in range(self.n_dof)]
        for r in self.resonances:
            if math.isinf(r.amplitude):
                poles[r.dof - 1].append(r.omega)
        for a in self.antiresonances:
            if a.amplitude == 0.0:
                zeros[a.dof - 1].append(a.omega)
        x = self.response
        for j in range(phase.shape[1]):
            keep = np.flatnonzero(np.isfinite(x[:, j]) & (x[:, j] != 0))
            if keep.size == 0:
                continue
            w = self.omega[keep]
            # exact poles and zeros in (w[i - 1], w[i]]: the turn expected between samples
            passed = np.zeros(w.size)
            for events, turn in ((zeros[j], 180.0), (poles[j], -180.0)):
                if events:
                    at = np.searchsorted(w, np.asarray(events), side="left")
                    np.add.at(passed, at[(at > 0) & (at < w.size)], turn)
            p = phase[keep, j]
            if not passed.any():
                out[keep, j] = np.unwrap(p, period=360.0) + 0.0
                continue
            u = np.empty(w.size)
            u[0] = p[0]
            for i in range(1, w.size):
                target = u[i - 1] + passed[i]
                turns = (target - p[i]) / 360.0
                k = math.floor(turns + 0.5)
                if turns + 0.5 == k and passed[i] < 0:  # a tie, while the phase falls
                    k -= 1
                u[i] = p[i] + 360.0 * k
            out[keep, j] = u + 0.0  # never -0.0
        return out


def _phase_degrees(x: np.ndarray) -> np.ndarray:
    """``angle(x)`` [deg] in ``[-180, 180)``: a negative real ``x`` is -180 (damping -> 0+)."""
    deg = np.degrees(np.angle(x))
    return np.where(deg >= 180.0, deg - 360.0, deg) + 0.0  # + 0.0: never -0.0


# --------------------------------------------------------------------------------------------
# input validation


def _check_system(system) -> LinearSystem:
    if not isinstance(system, LinearSystem):
        raise TypeError(f"`system` must be a LinearSystem; got {type(system).__name__}")
    return system


def _as_force(force, n: int) -> np.ndarray:
    if isinstance(force, HarmonicForce):
        force = force.amplitude * np.exp(1j * force.phase)
    try:
        f = np.atleast_1d(np.asarray(force, dtype=complex))
    except (TypeError, ValueError):
        raise ValueError("`force` must be an array of numbers of shape (n,)") from None
    if f.shape != (n,):
        raise ValueError(f"`force` must have shape ({n},) for {n} DOF; got {f.shape}")
    if not np.all(np.isfinite(f)):
        raise ValueError("`force` must contain only finite numbers")
    return f


def _as_omega(omega, increasing: bool) -> np.ndarray:
    try:
        w = np.asarray(omega, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("`omega` must be an array of numbers of shape (k,)") from None
    if w.ndim == 0:
        w = w.reshape(1)
    if w.ndim != 1 or w.size == 0:
        raise ValueError(f"`omega` must be a non-empty vector of shape (k,); got shape {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError("`omega` must contain only finite values >= 0")
    if increasing:
        if w.size < 3:
            raise ValueError(f"`omega` must have at least 3 points to find peaks; got {w.size}")
        if np.any(np.diff(w) <= 0):
            raise ValueError("`omega` must be strictly increasing")
    return w


def _as_reference(reference, modes: _Modes | None) -> float:
    if reference is None:
        if modes is None or modes.lowest == 0.0:
            raise ValueError(
                "`reference` must be given: the system has no non-zero natural frequency"
            )
        return modes.lowest
    try:
        ref = float(reference)
    except (TypeError, ValueError):
        raise ValueError(f"`reference` must be a number [rad/s]; got {reference!r}") from None
    if not (np.isfinite(ref) and ref > 0):
        raise ValueError(f"`reference` must be finite and > 0 [rad/s]; got {reference}")
    return ref


def ratio_grid(start: float, stop: float, points: int, spacing: str = "linear") -> np.ndarray:
    """Grid of frequency ratios ``omega / reference``.

    Parameters
    ----------
    start, stop : float
        First and last ratio [-]; ``0 <= start < stop`` (``start > 0`` for log spacing).
    points : int
        Number of points, >= 2.
    spacing : {"linear", "log"}
        Equal steps, or equal steps of ``log(ratio)``.

    Returns
    -------
    ndarray, shape (points,)
        Strictly increasing ratios, ``start`` and ``stop`` included.
    """
    if spacing not in ("linear", "log"):
        raise ValueError(f"`spacing` must be 'linear' or 'log'; got {spacing!r}")
    try:
        points = operator.index(points)
    except TypeError:
        raise ValueError(f"`points` must be an integer >= 2; got {points!r}") from None
    if points < 2:
        raise ValueError(f"`points` must be an integer >= 2; got {points}")
    start, stop = float(start), float(stop)
    if not np.isfinite(start) or start < 0:
        raise ValueError(f"`start` must be finite and >= 0; got {start}")
    if spacing == "log" and start <= 0:
        raise ValueError(f"`start` must be > 0 for log spacing; got {start}")
    if not np.isfinite(stop) or stop <= start:
        raise ValueError(f"`stop` must be finite and greater than `start` ({start}); got {stop}")
    if spacing == "log":
        return np.geomspace(start, stop, points)
    return np.linspace(start, stop, points)


# --------------------------------------------------------------------------------------------
# the solver


def _complex(real: np.ndarray, imag: np.ndarray) -> np.ndarray:
    out = np.empty(np.broadcast_shapes(np.shape(real), np.shape(imag)), dtype=complex)
    out.real = real
    out.imag = imag
    return out


def _row_max_abs(x: np.ndarray) -> np.ndarray:
    """``max_j |x[:, j]|`` (nan-propagating); a column loop is much faster for few columns."""
    if x.shape[1] > 8:
        return np.max(np.abs(x), axis=1)
    biggest = np.abs(x[:, 0])
    for j in range(1, x.shape[1]):
        np.maximum(biggest, np.abs(x[:, j]), out=biggest)
    return biggest


def _bandwidth(*matrices: np.ndarray) -> int:
    rows, cols = np.nonzero(np.logical_or.reduce([a != 0 for a in matrices]))
    return int(np.max(np.abs(rows - cols))) if rows.size else 0


def _gtsv_batched(dl: np.ndarray, d: np.ndarray, du: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Tridiagonal solve with partial pivoting, vectorised over the last axis.

    The algorithm of LAPACK ``?gtsv`` (elimination with row interchanges, one fill-in
    super-super-diagonal; rows are exchanged where ``|dl| > |d|``), looping over the ``n``
    rows and vectorised over ``k`` systems. Without the interchanges (plain Thomas) a zero or
    tiny leading pivot, which ``K - omega^2 M`` has at the natural frequencies of its leading
    sub-chains, would ruin the solution.

    Parameters
    ----------
    dl, du : ndarray, shape (n - 1, k), complex
        Sub- and super-diagonals (``A[i + 1, i]``, ``A[i, i + 1]``); overwritten.
    d : ndarray, shape (n, k), complex
        Diagonal; overwritten.
    b : ndarray, shape (n, k), complex
        Right-hand sides; overwritten by the solutions, which are returned.
    """
    n, k = d.shape
    du = np.concatenate([du, np.zeros((1, k), dtype=complex)])
    du2 = np.zeros((n, k), dtype=complex)
    for i in range(n - 1):
        swap = np.abs(dl[i]) > np.abs(d[i])
        if swap.any():  # rows i, i + 1 exchanged where the sub-diagonal is larger
            piv, oth = np.where(swap, dl[i], d[i]), np.where(swap, d[i], dl[i])
            p1, o1 = np.where(swap, d[i + 1], du[i]), np.where(swap, du[i], d[i + 1])
            p2, o2 = np.where(swap, du[i + 1], 0.0), np.where(swap, 0.0, du[i + 1])
            pb, ob = np.where(swap, b[i + 1], b[i]), np.where(swap, b[i], b[i + 1])
            mult = oth / piv
            d[i], du[i], du2[i], b[i] = piv, p1, p2, pb
            d[i + 1] = o1 - mult * p1
            du[i + 1] = o2 - mult * p2
            b[i + 1] = ob - mult * pb
        else:
            mult = dl[i] / d[i]
            d[i + 1] -= mult * du[i]
            b[i + 1] -= mult * b[i]
    b[n - 1] /= d[n - 1]
    b[n - 2] = (b[n - 2] - du[n - 2] * b[n - 1]) / d[n - 2]
    for i in range(n - 3, -1, -1):
        b[i] = (b[i] - du[i] * b[i + 1] - du2[i] * b[i + 2]) / d[i]
    return b


def _two_sum(a, b):
    """``(s, e)`` with ``s = fl(a + b)`` and ``a + b = s + e`` exactly (Knuth)."""
    s = a + b
    t = s - a
    return s, (a - (s - t)) + (b - t)


def _split(a):
    """Dekker's split of ``a`` into two halves of 26 bits: ``a = hi + lo``."""
    c = 134217729.0 * a  # 2^27 + 1
    hi = c - (c - a)
    return hi, a - hi


def _two_product(a, b):
    """``(p, e)`` with ``p = fl(a b)`` and ``a b = p + e`` exactly (Dekker, no FMA)."""
    p = a * b
    a_hi, a_lo = _split(a)
    b_hi, b_lo = _split(b)
    return p, ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo


def _dd_product(a, a_lo, b, b_lo):
    """``(a + a_lo)(b + b_lo)`` as ``(hi, lo)``, to about ``eps^2`` relative."""
    p, e = _two_product(a, b)
    return p, e + a * b_lo + a_lo * b


def _dd_sum(x, y):
    """``x + y`` for pairs ``(hi, lo)``, as ``(hi, lo)``."""
    s, e = _two_sum(x[0], y[0])
    return s, e + x[1] + y[1]


def _batched_thomas_is_cheaper(n: int, k: int) -> bool:
    """Cost model [us] measured on numpy 2 / LAPACK: vectorised loop over the DOFs versus one
    LAPACK ``zgtsv`` call per frequency."""
    return n * (20.0 + 0.085 * k) < k * (3.0 + 0.03 * n)


class _DynamicStiffness:
    """``A(omega) = K - omega^2 M + i omega C`` of one system, and ``A(omega)^-1 F``.

    The structure is detected once: 1 DOF is solved in closed form (vectorised over
    frequency); diagonal and tridiagonal systems (2 DOF among them) by division and by
    tridiagonal elimination with partial pivoting (vectorised over frequency, or one LAPACK
    ``zgtsv`` per frequency, whichever the cost model favours); other banded systems with
    ``n >= 64`` by ``scipy.linalg.solve_banded`` per frequency; everything else by batched
    dense LU (``np.linalg.solve``). Systems whose natural frequencies span more than
    :data:`REFINE_SPREAD` (stiff links on a soft mount) are then refined with residuals
    computed in twice the working precision (:meth:`residual`), to the digits of the exact
    solution of the system's own numbers. For a chain (``system.elements``) those numbers
    are its masses, springs and dampers, not ``K[i, i] = k_i + k_{i+1}`` rounded: it is
    solved (:meth:`_solve_chain`) and its residual computed (:meth:`_chain_residual`) from
    them.
    """

    def __init__(self, system: LinearSystem, force: np.ndarray, modes: _Modes | None = None):
        self.system = system
        self._modes = modes  # computed when first needed, when not given
        self._refines = None  # see refines
        self._diagonal_list = None  # see _offsets
        self.M, self.C, self.K = system.M, system.C, system.K
        self.elements = system.elements  # a chain's masses, springs, dampers, or None
        self.n = n = system.n_dof
        self.force = force = np.asarray(force, dtype=complex)
        self.force_norm = float(np.max(np.abs(force)))
        self.damped = bool(np.any(self.C != 0))
        self.norms = tuple(  # infinity norms of K, M, C
            float(np.max(np.sum(np.abs(a), axis=1))) for a in (self.K, self.M, self.C)
        )
        p = _bandwidth(self.M, self.C, self.K)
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
            # (sub, main, super) x (K, M, C)
            self.diagonals = tuple(
                tuple(np.diagonal(a, o).copy() for a in (self.K, self.M, self.C))
                for o in (-1, 0, 1)
            )
        if self.kind == "banded":
            self.p = p
            self.bands = tuple(_band_storage(a, p) for a in (self.K, self.M, self.C))

    # -- batches ---------------------------------------------------------------------------
    def solve(self, omega: np.ndarray) -> np.ndarray:
        """Response ``X``, shape (k, n) [m], at ``omega`` of shape (k,) [rad/s]."""
        omega = np.asarray(omega, dtype=float).ravel()
        k, n = omega.size, self.n
        out = np.zeros((k, n), dtype=complex)
        if k == 0 or self.force_norm == 0.0:
            return out
        chunk = max(1, _CHUNK_ENTRIES // (n * n if self.kind == "dense" else n))
        with np.errstate(all="ignore"):
            for start in range(0, k, chunk):
                sl = slice(start, start + chunk)
                out[sl] = self._solve(omega[sl])
                if self.refines:
                    out[sl] = self._refined(omega[sl], out[sl])
            biggest = _row_max_abs(out)
            singular = ~np.isfinite(biggest)
            suspect = ~singular & self.suspect(omega, biggest)
        if suspect.any():
            singular |= suspect & self._at_pole(omega)
        out[singular] = complex(np.inf, 0.0)
        return out

    def suspect(self, omega: np.ndarray, amplitude: np.ndarray) -> np.ndarray:
        """Whether a response of size ``amplitude`` [m] at ``omega`` passes the normwise
        bound of :data:`SINGULAR_RTOL` (it may then carry no significant digit)."""
        norm_k, norm_m, norm_c = self.norms
        terms = norm_k + omega * omega * norm_m + omega * norm_c
        with np.errstate(all="ignore"):
            return amplitude * terms * SINGULAR_RTOL > self.force_norm

    def _at_pole(self, omega: np.ndarray, rtol: float = POLE_RTOL) -> np.ndarray:
        """Whether each ``omega`` is within :data:`POLE_RTOL` of a pole of ``A(omega)^-1``."""
        if self._modes is None:
            self._modes = _modes(self.system, self.force)
        modes = self._modes
        poles = modes.omega[modes.undamped]
        near = np.zeros(omega.shape, dtype=bool)
        if modes.rigid:
            near |= omega <= rtol * modes.highest
        for pole in poles:
            near |= np.abs(omega - pole) <= rtol * pole
        return near

    def entries(self, omega: np.ndarray, dofs: np.ndarray) -> np.ndarray:
        """``X[dofs[p]]`` at ``omega[p]`` for each ``p``, shape (P,), complex."""
        out = np.empty(omega.size, dtype=complex)
        chunk = max(1, _CHUNK_ENTRIES // self.n)
        for start in range(0, omega.size, chunk):
            sl = slice(start, start + chunk)
            x = self.solve(omega[sl])
            out[sl] = x[np.arange(x.shape[0]), dofs[sl]]
        return out

    def _solve(self, omega: np.ndarray, rhs: np.ndarray | None = None) -> np.ndarray:
        """``A(omega[i])^-1 rhs[i]``, shape (k, n); ``rhs`` (k, n) defaults to the force."""
        rhs = np.broadcast_to(self.force, (omega.size, self.n)) if rhs is None else rhs
        if self.elements is not None and self.refines:
            return self._solve_chain(omega, rhs)
        return self._solve_assembled(omega, rhs)

    def _solve_assembled(self, omega: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """:meth:`_solve` with the matrices ``M``, ``C``, ``K``."""
        w2 = omega * omega
        M, C, K = self.M, self.C, self.K
        if self.kind == "scalar":
            a = _complex(K[0, 0] - w2 * M[0, 0], omega * C[0, 0])
            return rhs / a[:, None]
        if self.kind == "diagonal":
            kd, md, cd = self.diagonals[1]
            return rhs / _complex(kd - w2[:, None] * md, omega[:, None] * cd)
        if self.kind == "tridiagonal":
            return self._solve_tridiagonal(omega, w2, rhs)
        if self.kind == "banded":
            return self._solve_banded(omega, w2, rhs)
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

    # -- iterative refinement --------------------------------------------------------------
    @property
    def refines(self) -> bool:
        """Whether :meth:`solve` refines: the natural frequencies span more than
        :data:`REFINE_SPREAD` (a soft mount under stiff links), so that forming
        ``K - omega^2 M`` in floating point rounds away digits the solution depends on; or,
        for a chain, two springs (or dampers) meeting at a mass differ by more than that
        factor, so that their sum in ``K`` (``C``) rounds the smaller one."""
        if self._refines is None and self.elements is not None:
            for values in (self.elements.springs, self.elements.dampers):
                pairs = np.stack([values[:-1], values[1:]])
                small, big = np.min(pairs, axis=0), np.max(pairs, axis=0)
                if np.any((small > 0) & (big > REFINE_SPREAD * small)):
                    self._refines = True
        if self._refines is None:
            if self._modes is not None:
                lowest, highest = self._modes.lowest**2, self._modes.highest**2
            else:  # the eigenvalues omega^2 alone: no modes wanted here
                lam = scipy.linalg.eigh(self.K, self.M, eigvals_only=True)
                positive = lam[lam > _EPS * max(float(lam[-1]), 0.0) * self.n]
                lowest = float(positive[0]) if positive.size else 0.0
                highest = float(lam[-1])
            self._refines = bool(lowest > 0 and highest > REFINE_SPREAD**2 * lowest)
        return self._refines

    def residual(self, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
        """``F - A(omega) x`` for ``x`` of shape (k, n), as if in twice the working precision.

        ``A = K - omega^2 M + i omega C`` is never rounded: its entries and every product
        with ``x`` are kept as unevaluated sums ``hi + lo`` (error-free transformations:
        Dekker's product, Knuth's sum), so the residual is exact to about ``eps |r| +
        eps^2 |A| |x|``, what iterative refinement needs to give ``x`` the digits of the
        exact solution wherever the problem is well conditioned. A chain's residual is that
        of its elements (:meth:`_chain_residual`).
        """
        if self.elements is not None:
            return self._chain_residual(omega, x)
        w = omega[:, None]
        w2, w2_lo = _two_product(w, w)
        acc = [
            np.repeat(part[None, :], omega.size, axis=0)
            for part in (self.force.real, self.force.imag)
        ]
        low = [np.zeros_like(acc[0]), np.zeros_like(acc[0])]
        xr, xi = x.real, x.imag
        for offset, k_o, m_o, c_o in self._offsets():
            rows = slice(max(0, -offset), self.n - max(0, offset))
            cols = slice(max(0, offset), self.n - max(0, -offset))
            product, product_lo = _two_product(w2, m_o)
            real, real_lo = _two_sum(k_o, -product)
            real_lo = real_lo - product_lo - w2_lo * m_o  # A_r = real + real_lo
            imag, imag_lo = _two_product(w, c_o)  # A_i = imag + imag_lo
            for part, terms in (
                (0, ((real, real_lo, xr[:, cols], 1.0), (imag, imag_lo, xi[:, cols], -1.0))),
                (1, ((real, real_lo, xi[:, cols], 1.0), (imag, imag_lo, xr[:, cols], 1.0))),
            ):
                for hi, lo, xs, sign in terms:
                    q, q_lo = _two_product(hi, xs)
                    total, err = _two_sum(acc[part][:, rows], -sign * q)
                    acc[part][:, rows] = total
                    low[part][:, rows] += err - sign * (q_lo + lo * xs)
        return _complex(acc[0] + low[0], acc[1] + low[1])

    def _chain_residual(self, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
        """:meth:`residual` of a chain from its element forces, as if in twice the precision:
        ``r_i = F_i - T_i + T_{i+1} + omega^2 m_i x_i``, the tension of element ``e`` being
        ``T_e = (k_e + i omega c_e) (x_e - x_{e-1})`` (``x_{-1} = x_n = 0``, the walls).
        The deformations ``x_e - x_{e-1}`` are exact (Knuth's sum), so a 0.1 N/m spring
        beside a 1e12 N/m one keeps all its digits."""
        chain, n, k = self.elements, self.n, omega.size
        n_el = chain.springs.size
        w = omega[:, None]
        w2, w2_lo = _two_product(w, w)
        wc, wc_lo = _two_product(w, chain.dampers[None, :])  # omega c_e = wc + wc_lo
        springs, wall = chain.springs[None, :], np.zeros((k, 1))
        deformation = []  # (hi, lo) of the real and imaginary parts, shape (k, n_el)
        for xp in (x.real, x.imag):
            right = np.concatenate([xp, wall], axis=1)[:, :n_el]
            left = np.concatenate([wall, xp], axis=1)[:, :n_el]
            deformation.append(_two_sum(right, -left))
        (dr, dr_lo), (di, di_lo) = deformation
        tension = (  # real and imaginary parts of s_e (dr + i di), s_e = k_e + i omega c_e
            _dd_sum(_dd_product(springs, 0.0, dr, dr_lo), _dd_product(-wc, -wc_lo, di, di_lo)),
            _dd_sum(_dd_product(springs, 0.0, di, di_lo), _dd_product(wc, wc_lo, dr, dr_lo)),
        )
        inertia = _dd_product(w2, w2_lo, chain.masses[None, :], 0.0)
        pad = ((0, 0), (0, n + 1 - n_el))  # T_n = 0 without a right wall
        out = []
        for part, t, xp in zip((self.force.real, self.force.imag), tension, (x.real, x.imag)):
            t_hi, t_lo = (np.pad(a, pad) for a in t)
            acc = (np.repeat(part[None, :], k, axis=0), np.zeros((k, n)))
            acc = _dd_sum(acc, (-t_hi[:, :n], -t_lo[:, :n]))
            acc = _dd_sum(acc, (t_hi[:, 1:], t_lo[:, 1:]))
            acc = _dd_sum(acc, _dd_product(*inertia, xp, 0.0))
            out.append(acc[0] + acc[1])
        return _complex(*out)

    def _solve_chain(self, omega: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """:meth:`_solve` of a chain from its elements, vectorised over frequency.

        Eliminating from the left wall, node ``i`` sees to its left the ground stiffness
        ``g_i`` (``g_0 = s_0 - omega^2 m_0``, ``g_{i+1} = s_{i+1} g_i / (g_i + s_{i+1}) -
        omega^2 m_{i+1}``, ``s_e = k_e + i omega c_e``: the series combination). The pivots
        ``g_i + s_{i+1}`` are those of Gaussian elimination on ``A``, but the elimination
        on ``K`` forms ``s - s^2 / (s + g)``, which cancels the digits of a soft ``g``
        beside a stiff ``s``; ``s g / (g + s)`` keeps them. Frequencies with a pivot below
        :data:`CHAIN_PIVOT_RTOL` of its terms go to :meth:`_solve_assembled` (row
        exchanges).
        """
        chain, n = self.elements, self.n
        s = _complex(
            np.repeat(chain.springs[:, None], omega.size, axis=1), chain.dampers[:, None] * omega
        )
        inertia = -(omega * omega) * chain.masses[:, None]  # shape (n, k)
        b = np.array(rhs.T, dtype=complex)
        d = np.empty_like(b)
        g = s[0] + inertia[0]
        exchange = np.zeros(omega.size, dtype=bool)
        for i in range(n - 1):
            d[i] = g + s[i + 1]
            exchange |= ~(np.abs(d[i]) > CHAIN_PIVOT_RTOL * (np.abs(g) + np.abs(s[i + 1])))
            q = s[i + 1] / d[i]
            g = q * g + inertia[i + 1]
            b[i + 1] += q * b[i]
        d[n - 1] = g + s[n] if s.shape[0] > n else g
        b[n - 1] /= d[n - 1]
        for i in range(n - 2, -1, -1):
            b[i] = (b[i] + s[i + 1] * b[i + 1]) / d[i]
        out = b.T
        exchange |= ~np.all(np.isfinite(out), axis=1)  # a zero last pivot, or its nan
        if exchange.any():
            out[exchange] = self._solve_assembled(omega[exchange], rhs[exchange])
        return out

    def _offsets(self) -> list[tuple]:
        """``(offset, K, M, C diagonals)`` of every non-zero diagonal of ``A``."""
        if self._diagonal_list is None:
            p = _bandwidth(self.M, self.C, self.K)
            self._diagonal_list = [
                (o, *(np.diagonal(a, o).copy() for a in (self.K, self.M, self.C)))
                for o in range(-p, p + 1)
            ]
        return self._diagonal_list

    def _refined(self, omega: np.ndarray, x: np.ndarray) -> np.ndarray:
        """``x`` after up to :data:`REFINE_STEPS` steps of iterative refinement (finite rows)."""
        ok = np.all(np.isfinite(x), axis=1)
        if not ok.any():
            return x
        w, y = omega[ok], x[ok]
        for _ in range(REFINE_STEPS):
            step = self._solve(w, self.residual(w, y))
            if not np.all(np.isfinite(step)):
                break
            y = y + step
            if np.max(np.abs(step)) <= 4.0 * _EPS * np.max(np.abs(y)):
                break
        x = x.copy()
        x[ok] = y
        return x

    def _solve_tridiagonal(self, omega: np.ndarray, w2: np.ndarray, rhs) -> np.ndarray:
        (kl, ml, cl), (kd, md, cd), (ku, mu, cu) = self.diagonals
        n, k = self.n, omega.size
        if _batched_thomas_is_cheaper(n, k):
            col_w, col_w2 = omega[None, :], w2[None, :]
            dl = _complex(kl[:, None] - col_w2 * ml[:, None], col_w * cl[:, None])
            d = _complex(kd[:, None] - col_w2 * md[:, None], col_w * cd[:, None])
            du = _complex(ku[:, None] - col_w2 * mu[:, None], col_w * cu[:, None])
            return _gtsv_batched(dl, d, du, np.array(rhs.T, dtype=complex)).T
        row_w, row_w2 = omega[:, None], w2[:, None]
        dl = _complex(kl - row_w2 * ml, row_w * cl)
        d = _complex(kd - row_w2 * md, row_w * cd)
        du = _complex(ku - row_w2 * mu, row_w * cu)
        out = np.empty((k, n), dtype=complex)
        gtsv = lapack.zgtsv
        for i in range(k):
            *_, x, info = gtsv(dl[i], d[i], du[i], rhs[i], 1, 1, 1, 0)
            out[i] = x if info == 0 else np.inf
        return out

    def _solve_banded(self, omega: np.ndarray, w2: np.ndarray, rhs) -> np.ndarray:
        band_k, band_m, band_c = self.bands
        out = np.empty((omega.size, self.n), dtype=complex)
        for i, (w, ww) in enumerate(zip(omega, w2)):
            ab = _complex(band_k - ww * band_m, w * band_c)
            try:
                out[i] = scipy.linalg.solve_banded(
                    (self.p, self.p), ab, rhs[i], overwrite_ab=True, check_finite=False
                )
            except np.linalg.LinAlgError:
                out[i] = np.inf
        return out


def _chain_floats(chain) -> bool:
    """Whether some stretch of the chain is held by no wall (a rigid-body mode), decided on
    the springs themselves: from ``K``, an eigenvalue below ``16 eps`` of the largest is
    taken for zero (a 1e-3 N/m mount under 1e12 N/m links)."""
    k, n = chain.springs, chain.masses.size
    left, right = k[0] > 0, k.size > n and k[n] > 0
    gaps = int(np.count_nonzero(k[1:n] == 0))  # the chain falls into gaps + 1 stretches
    return not (left or right) if gaps == 0 else gaps > 1 or not (left and right)


def _band_storage(a: np.ndarray, p: int) -> np.ndarray:
    """LAPACK band storage ``ab[p + i - j, j] = a[i, j]``, shape (2p + 1, n)."""
    n = a.shape[0]
    ab = np.zeros((2 * p + 1, n))
    for offset in range(-p, p + 1):  # diagonal a[i, i + offset]
        diag = np.diagonal(a, offset)
        if offset >= 0:
            ab[p - offset, offset:] = diag
        else:
            ab[p - offset, : n + offset] = diag
    return ab


def frequency_response(system: LinearSystem, force, omega) -> np.ndarray:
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
    natural frequencies span more than :data:`REFINE_SPREAD` (or, for a chain, two springs
    meeting at a mass do: a chain is then solved from its own springs, not from ``K``); see
    :class:`_DynamicStiffness` for the full dispatch.
    """
    system = _check_system(system)
    F = _as_force(force, system.n_dof)
    w = _as_omega(omega, increasing=False)
    return _DynamicStiffness(system, F).solve(w)


# --------------------------------------------------------------------------------------------
# peaks and notches


@dataclass(frozen=True, eq=False)
class _Modes:
    """Undamped natural frequencies grouped by multiplicity, with per-DOF participation."""

    omega: np.ndarray  # (g,) [rad/s], > 0, ascending
    undamped: np.ndarray  # (g,) bool: C phi = 0 (singular there) or zeta < UNRESOLVED_ZETA
    zeta: np.ndarray  # (g,) modal damping ratio estimate phi^T C phi / (2 omega)
    participates: np.ndarray  # (g, n) bool: residue phi_j (phi^T F) non-zero
    multiplicity: np.ndarray  # (g,) int: number of modes in the group
    lowest: float  # lowest non-zero natural frequency [rad/s]
    highest: float  # highest natural frequency [rad/s]
    rigid: bool  # a rigid-body mode (omega_n = 0): A(0) = K is singular


def _modes(system: LinearSystem, force: np.ndarray) -> _Modes:
    # The undamped modes do not depend on C; analysing the undamped copy keeps to the
    # symmetric eigenproblem (no 2n x 2n state-space eigenvalues for non-proportional C).
    modal = modes_without_damping(system)
    w, phi = modal.natural_frequencies, modal.mode_shapes
    c_phi = system.C @ phi
    modal_c = np.einsum("ij,ij->j", phi, c_phi)  # phi_i^T C phi_i = 2 zeta_i omega_i
    groups, start = [], 0
    for i in range(1, w.size + 1):
        if i == w.size or w[i] - w[start] > CLUSTER_RTOL * w[i]:
            groups.append(np.arange(start, i))
            start = i
    omega, undamped, zeta, participates, multiplicity = [], [], [], [], []
    for idx in groups:
        w_g = float(np.mean(w[idx]))
        if w_g <= 0:
            continue  # rigid-body modes: singular only at omega = 0, never inside a sweep
        shapes = phi[:, idx]
        shape_max = float(np.max(np.abs(shapes)))
        residue = shapes @ (shapes.T @ force)
        scale = shape_max**2 * float(np.sum(np.abs(force)))
        zeta_g = float(np.max(modal_c[idx])) / (2.0 * w_g)
        omega.append(w_g)
        undamped.append(  # a peak no double resolves is a pole too
            damping_free(system.C, shapes) or zeta_g < UNRESOLVED_ZETA
        )
        zeta.append(zeta_g)
        participates.append(np.abs(residue) > PARTICIPATION_RTOL * scale)
        multiplicity.append(idx.size)
    return _Modes(
        omega=np.array(omega, dtype=float),
        undamped=np.array(undamped, dtype=bool),
        zeta=np.array(zeta, dtype=float),
        participates=np.array(participates, dtype=bool).reshape(len(omega), system.n_dof),
        multiplicity=np.array(multiplicity, dtype=int),
        lowest=modal.lowest_frequency,
        highest=float(w[-1]),
        # a chain's own springs say whether a stretch floats: K's rounding can hide a soft
        # mount under stiff links (w[0] == 0) or make one up
        rigid=bool(w[0] == 0.0) if system.elements is None else _chain_floats(system.elements),
    )


def _seed_frequencies(omega: np.ndarray, modes: _Modes) -> np.ndarray:
    """Extra frequencies around each natural frequency inside the sweep.

    A coarse grid can step over a lightly damped peak, or hold a peak and a notch between two
    samples. Damped modes get ``omega_i`` and ``omega_i (1 +/- 4^m zeta_i)``; undamped modes
    (poles) get ``omega_i (1 +/- 10^-e)``, e = 2, 4, ..., 12, so that zeros near a pole are
    bracketed (a zero closer than 1e-12 to a pole is indistinguishable from it). Only
    offsets smaller than the local grid spacing are added.
    """
    lo, hi = omega[0], omega[-1]
    seeds = []
    for w_i, undamped, zeta in zip(modes.omega, modes.undamped, modes.zeta):
        if not lo < w_i < hi:
            continue
        j = int(np.searchsorted(omega, w_i))
        spacing = (omega[j] - omega[j - 1]) / w_i
        if undamped:
            offsets = 10.0 ** -np.arange(12.0, 0.0, -2.0)
        else:
            seeds.append(w_i)
            offsets = max(zeta, 1e-12) * 4.0 ** np.arange(0.0, 30.0)
        offsets = offsets[offsets < spacing]
        seeds.extend(w_i * (1.0 - offsets))
        seeds.extend(w_i * (1.0 + offsets))
    seeds = np.unique(np.asarray(seeds, dtype=float))
    return seeds[(seeds > lo) & (seeds < hi) & ~np.isin(seeds, omega)]


_PEAK, _NOTCH, _LEVEL, _ZERO = range(4)


class _Objective:
    """Batched real functions of ``X_j(omega)``, one per task, by task code.

    ``_PEAK``: ``1 / |X_j|^2`` (minimised at a peak; exactly quadratic in ``omega^2`` for one
    DOF, so parabolic steps converge at once); ``_NOTCH``: ``|X_j|^2``;
    ``_LEVEL``: ``|X_j|^2 - level^2``; ``_ZERO``: ``Re(X_j rot)``, where
    ``rot`` turns the load's phase to 0 (the response is then real for ``C = 0``).
    """

    def __init__(self, engine, rot, dofs, codes, scale):
        self.engine, self.rot = engine, rot
        self.dofs = np.asarray(dofs, dtype=int)
        self.codes = np.asarray(codes, dtype=int)
        self.scale = np.asarray(scale, dtype=float)

    def __call__(self, omega: np.ndarray, tasks: np.ndarray | None = None) -> np.ndarray:
        """Values at ``omega[i]`` for task ``tasks[i]`` (all tasks when ``tasks`` is None)."""
        if tasks is None:
            tasks = np.arange(self.dofs.size)
        x = self.engine.entries(omega, self.dofs[tasks])
        codes, scale = self.codes[tasks], self.scale[tasks]
        with np.errstate(all="ignore"):
            a2 = x.real**2 + x.imag**2
            re = (x * self.rot).real
            value = np.select(
                [codes == _PEAK, codes == _NOTCH, codes == _LEVEL],
                [1.0 / a2, a2, a2 - scale**2],
                default=re,
            )
        return np.where(np.isfinite(x), value, np.inf)  # a singular point is never a best


_CGOLD = 0.5 * (3.0 - math.sqrt(5.0))


def _brent_min(fun, a, b, x):
    """Batched Brent minimisation (parabolic steps, golden-section fallback).

    Each task ``p`` is minimised on ``[a[p], b[p]]`` from the interior point ``x[p]``, whose
    value must not exceed those at the ends; the result is never worse than ``x[p]``.
    Converged tasks stop being evaluated. Returns the minimisers and minima.
    """
    a, b, x = (np.array(t, dtype=float) for t in (a, b, x))
    fx = fun(x)
    v, w, fv, fw = x.copy(), x.copy(), fx.copy(), fx.copy()
    d, e = np.zeros_like(x), np.zeros_like(x)
    active = np.ones(x.size, dtype=bool)
    for _ in range(200):
        xm = 0.5 * (a + b)
        tol1 = REFINE_RTOL * np.abs(x) + 1e-300
        tol2 = 2.0 * tol1
        active &= np.abs(x - xm) > tol2 - 0.5 * (b - a)
        i = np.flatnonzero(active)
        if i.size == 0:
            break
        ai, bi, xi, wi, vi, xmi, t1, t2 = a[i], b[i], x[i], w[i], v[i], xm[i], tol1[i], tol2[i]
        fxi, fwi, fvi, di, ei = fx[i], fw[i], fv[i], d[i], e[i]
        with np.errstate(all="ignore"):
            r = (xi - wi) * (fxi - fvi)
            q = (xi - vi) * (fxi - fwi)
            p = (xi - vi) * q - (xi - wi) * r
            q = 2.0 * (q - r)
            p = np.where(q > 0, -p, p)
            q = np.abs(q)
            parabolic = (
                (np.abs(ei) > t1)
                & (np.abs(p) < np.abs(0.5 * q * ei))
                & (p > q * (ai - xi))
                & (p < q * (bi - xi))
            )
            step = p / q
        u = xi + step
        step = np.where((u - ai < t2) | (bi - u < t2), np.copysign(t1, xmi - xi), step)
        e_gold = np.where(xi >= xmi, ai - xi, bi - xi)
        d_new = np.where(parabolic, step, _CGOLD * e_gold)
        e[i] = np.where(parabolic, di, e_gold)
        d[i] = d_new
        u = np.where(np.abs(d_new) >= t1, xi + d_new, xi + np.copysign(t1, d_new))
        fu = fun(u, i)
        better = fu <= fxi
        a[i] = np.where(better, np.where(u >= xi, xi, ai), np.where(u < xi, u, ai))
        b[i] = np.where(better, np.where(u >= xi, bi, xi), np.where(u < xi, bi, u))
        to_w = ~better & ((fu <= fwi) | (wi == xi))
        to_v = ~better & ~to_w & ((fu <= fvi) | (vi == xi) | (vi == wi))
        v[i] = np.where(better | to_w, wi, np.where(to_v, u, vi))
        fv[i] = np.where(better | to_w, fwi, np.where(to_v, fu, fvi))
        w[i] = np.where(better, xi, np.where(to_w, u, wi))
        fw[i] = np.where(better, fxi, np.where(to_w, fu, fwi))
        x[i] = np.where(better, u, xi)
        fx[i] = np.where(better, fu, fxi)
    return x, fx


def _illinois(fun, lo, hi):
    """Batched Illinois (modified regula falsi) root finding in brackets ``[lo, hi]``.

    ``fun`` changes sign in each bracket; the brackets shrink to rounding (superlinearly).
    """
    a, b = np.array(lo, dtype=float), np.array(hi, dtype=float)
    fa, fb = fun(a), fun(b)
    done = (fa == 0) | (fb == 0)
    for _ in range(200):
        active = ~done & (np.abs(b - a) > 4.0 * _EPS * np.maximum(np.abs(a), np.abs(b)))
        i = np.flatnonzero(active)
        if i.size == 0:
            break
        ai, bi, fai, fbi = a[i], b[i], fa[i], fb[i]
        with np.errstate(all="ignore"):
            c = bi - fbi * (bi - ai) / (fbi - fai)
        inside = (c > np.minimum(ai, bi)) & (c < np.maximum(ai, bi))
        c = np.where(inside, c, 0.5 * (ai + bi))  # rounding: fall back to bisection
        fc = fun(c, i)
        flip = np.sign(fc) != np.sign(fbi)  # the root lies between b and c
        a[i] = np.where(flip, bi, ai)
        fa[i] = np.where(flip, fbi, 0.5 * fai)  # Illinois: halve the end kept twice
        b[i], fb[i] = c, fc
        done[i] |= fc == 0
    return np.where(np.abs(fb) <= np.abs(fa), b, a)


def _half_power_bracket(g, a, seg, omega_p, amp_p, side):
    """Bracket of the first crossing of ``amp_p / sqrt(2)`` on one side of a peak, or None."""
    target = amp_p / math.sqrt(2.0)
    segment = seg[min(int(np.searchsorted(g, omega_p)), g.size - 1)]
    if side < 0:
        s = int(np.searchsorted(g, omega_p, side="left")) - 1
    else:
        s = int(np.searchsorted(g, omega_p, side="right"))
    prev_w, prev_a = omega_p, amp_p
    while 0 <= s < g.size and seg[s] == segment:
        if a[s] <= target:
            return (g[s], prev_w) if side < 0 else (prev_w, g[s])
        if a[s] > prev_a:
            return None  # rises again into another peak before reaching half power
        prev_w, prev_a = g[s], a[s]
        s += side
    return None


def find_resonances(
    system: LinearSystem, force, omega, response=None, reference: float | None = None
) -> tuple[tuple[Resonance, ...], tuple[Antiresonance, ...]]:
    """Every resonance (local maximum) and anti-resonance (notch at a zero) of every DOF.

    Parameters
    ----------
    system : LinearSystem
        The system, ``n`` DOF.
    force : array_like, shape (n,), real or complex, or HarmonicForce
        Force phasor ``F`` [N].
    omega : array_like, shape (k,)
        Strictly increasing sweep frequencies [rad/s], at least 3; peaks and notches are
        searched strictly inside ``(omega[0], omega[-1])``.
    response : array_like, shape (k, n), complex, optional
        ``frequency_response(system, force, omega)`` if already computed.
    reference : float, optional
        Reference frequency [rad/s] for the ratios; default the lowest non-zero natural
        frequency.

    Returns
    -------
    resonances : tuple of Resonance
    antiresonances : tuple of Antiresonance
        Sorted by DOF, then frequency.

    Notes
    -----
    The grid is augmented with points around every natural frequency (see
    :func:`_seed_frequencies`); every local extremum of ``|X_j|`` on it is refined by Brent's
    method (batched over all extrema) on the exact response, not an interpolant, so peak
    amplitudes are exact to rounding even on a coarse grid; a peak's frequency is located to
    about ``sqrt(eps)`` times its bandwidth, where ``|X_j|`` is flat. Half-power points are
    roots of ``|X_j|^2 - peak^2 / 2`` (Illinois method). Natural frequencies of undamped modes
    are poles: they are reported with ``amplitude = inf`` for each DOF whose residue
    ``phi_j (phi^T F)`` is non-zero, and they split the curve into segments searched
    separately; a pole at an end of the sweep counts. Every local maximum is a resonance,
    including broad ones not tied to a mode (e.g. between an anti-resonance and the end of
    the sweep). Anti-resonances are not valleys but zeros: the real roots of the numerator
    ``e_j^T adj(K - omega^2 M) F`` of the undamped ``X_j`` (:func:`_numerator_zeros`) in
    ``[omega[0], omega[-1]]``, each refined on the real response between sign changes
    (``C = 0``, load of uniform phase: amplitude exactly 0) or to the damped notch beside it
    (none when damping has filled it); a zero on a pole the DOF misses cancels. Peaks
    narrower than the augmented grid spacing that leave no trace on its samples can be
    missed. The cost grows as ``n^4 + n * n_extrema``: fine for tens of DOF, slow for
    hundreds.
    """
    system = _check_system(system)
    F = _as_force(force, system.n_dof)
    w = _as_omega(omega, increasing=True)
    modes = _modes(system, F)
    ref = _as_reference(reference, modes)
    if response is not None:
        response = np.asarray(response, dtype=complex)
        if response.shape != (w.size, system.n_dof):
            raise ValueError(
                f"`response` must have shape ({w.size}, {system.n_dof}); got {response.shape}"
            )
    _, resonances, antiresonances = _dimensionless_sweep(system, F, w, ref, modes, response)
    return resonances, antiresonances


def _exponent(a: np.ndarray) -> int:
    """``e`` with ``2^(e - 1) <= max|a| < 2^e`` (0 for an all-zero ``a``)."""
    return math.frexp(float(np.max(np.abs(a))))[1]


def _scaled(response: np.ndarray, gain: float) -> np.ndarray:
    """``response * gain`` part by part, so that ``inf + 0j`` stays ``inf + 0j``."""
    out = np.empty_like(response)
    out.real, out.imag = response.real * gain, response.imag * gain
    return out


def _dimensionless_sweep(
    system: LinearSystem,
    F: np.ndarray,
    w: np.ndarray,
    ref: float,
    modes: _Modes,
    response: np.ndarray | None = None,
):
    """``(response, resonances, antiresonances)``, computed on the dimensionless system.

    ``K/k0``, ``M/m0`` and ``C/sqrt(k0 m0)`` at ``omega/omega0`` under ``F/f0`` (``k0``,
    ``m0``, ``f0`` powers of two near the largest entries, so that scaling is exact,
    ``omega0 = sqrt(k0/m0)`` also one) has the response
    ``X k0 / f0`` exactly; the peak search then never squares a number near the ends of the
    double range (a heavy, soft, lightly damped system under a large load has
    ``|X| ~ 1e200``, whose ``1/|X|^2`` underflows). ``modes`` are the system's own
    (:func:`_modes`); scaling changes only their frequencies. Results come back in SI units,
    poles at the system's own natural frequencies.
    """
    # Powers of two only: the scaled numbers are the system's own digits (dividing by
    # max|K| = 1e12 + 1 rounds a 1 N/m mount under 1e12 N/m links to ~1e-4).
    e_k = _exponent(system.K)
    e_m = _exponent(system.M)
    e_k += (e_k - e_m) % 2  # even e_k - e_m (and e_k + e_m): omega0 and sqrt(k0 m0) exact
    e_f = _exponent(F)
    f0 = math.ldexp(1.0, e_f)
    w0, gain = math.ldexp(1.0, (e_k - e_m) // 2), math.ldexp(1.0, e_f - e_k)
    e_c = (e_k + e_m) // 2
    chain = system.elements
    if chain is None:
        unit = LinearSystem(
            np.ldexp(system.M, -e_m), np.ldexp(system.C, -e_c), np.ldexp(system.K, -e_k)
        )
    else:  # the chain of the scaled elements: the scaled matrices, and the elements kept
        unit = LinearSystem.chain(
            np.ldexp(chain.masses, -e_m),
            np.ldexp(chain.springs, -e_k),
            np.ldexp(chain.dampers, -e_c),
        )
    Fu = F / f0
    unit_modes = dataclasses.replace(
        modes, omega=modes.omega / w0, lowest=modes.lowest / w0, highest=modes.highest / w0
    )
    engine = _DynamicStiffness(unit, Fu, unit_modes)
    unit_response = engine.solve(w / w0) if response is None else _scaled(response, 1 / gain)
    resonances, antiresonances = _find_extrema(engine, w / w0, unit_response, unit_modes, ref / w0)

    def in_si(r: Resonance) -> Resonance:
        omega = r.omega * w0
        if math.isinf(r.amplitude):  # a pole: exactly the system's natural frequency
            omega = float(modes.omega[np.argmin(np.abs(modes.omega - omega))])
        bandwidth = None if r.bandwidth is None else r.bandwidth * w0
        return dataclasses.replace(
            r,
            omega=omega,
            amplitude=r.amplitude * gain,
            bandwidth=bandwidth,
            q=None if bandwidth is None else omega / bandwidth,
        )

    resonances = tuple(in_si(r) for r in resonances)
    antiresonances = tuple(
        dataclasses.replace(a, omega=a.omega * w0, amplitude=a.amplitude * gain)
        for a in antiresonances
    )
    if response is None:
        response = _scaled(unit_response, gain)
    return response, resonances, antiresonances


def _find_extrema(engine, omega, response, modes, ref):
    n, F = engine.n, engine.force
    resonances, antiresonances = [], []
    if engine.force_norm == 0.0:
        return (), ()
    seeds = _seed_frequencies(omega, modes)
    grid = np.concatenate([omega, seeds])
    values = np.concatenate([response, engine.solve(seeds)])
    order = np.argsort(grid, kind="stable")
    grid, values = grid[order], values[order]

    iref = int(np.argmax(np.abs(F)))
    rot = np.conj(F[iref]) / abs(F[iref])
    real = not engine.damped and bool(np.all(np.abs((F * rot).imag) <= 16 * _EPS * abs(F[iref])))
    lo, hi = omega[0], omega[-1]
    # closed: a sweep that ends on an undamped natural frequency ends on its pole (inf)
    inside = (
        (modes.omega >= lo * (1.0 - POLE_RTOL))
        & (modes.omega <= hi * (1.0 + POLE_RTOL))
        & modes.undamped
    )
    with np.errstate(invalid="ignore"):
        amplitude = np.abs(values)
    finite_max = float(np.max(amplitude, where=np.isfinite(amplitude), initial=0.0))

    samples = {}
    minimise = []  # (dof, lo, hi, x0, code, scale)
    zeros = []  # (dof, lo, hi)
    candidates = []  # (dof, omega): the real zeros of the undamped response, off the poles
    at_poles = []  # (dof, omega): zeros that outnumber the poles they meet (exact omega_p)
    barriers = {}  # dof: the natural frequencies a notch search may not cross
    for j in range(n):
        poles = modes.omega[inside & modes.participates[:, j]]
        resonances.extend(Resonance(j + 1, float(p), float(p / ref), math.inf) for p in poles)
        ok = np.isfinite(values[:, j])
        g, a = grid[ok], amplitude[ok, j]
        if a.size == 0 or a.max() <= NOISE_RTOL * finite_max:
            continue
        samples[j] = (g, a, np.searchsorted(poles, g))
        free, cancelled = _cancel(_numerator_zeros(engine, j, rot, lo, hi), modes, j)
        candidates.extend((j, w_z) for w_z in free)
        at_poles.extend((j, float(modes.omega[g_p])) for g_p in cancelled)
        barriers[j] = np.delete(modes.omega, cancelled)
        if g.size < 3:
            continue
        seg = samples[j][2]
        inner = (seg[1:-1] == seg[:-2]) & (seg[1:-1] == seg[2:])
        left, mid, right = a[:-2], a[1:-1], a[2:]
        for i in np.flatnonzero(inner & (mid > left) & (mid >= right)) + 1:
            minimise.append((j, g[i - 1], g[i + 1], g[i], _PEAK, 0.0))
    if real:
        zeros = _zero_brackets(engine, rot, candidates, modes.omega)
    else:
        minimise += _notch_brackets(engine, candidates + at_poles, samples, barriers)
    peaks, half_power = [], []
    notches = at_poles if real else []
    exact = set(at_poles) if real else set()  # the zeros of an undamped response: |X_j| = 0
    if minimise:
        dof, m_lo, m_hi, x0, code, scale = (np.array(c) for c in zip(*minimise))
        best_x, best_f = _brent_min(_Objective(engine, rot, dof, code, scale), m_lo, m_hi, x0)
        for p in range(dof.size):
            j, w_p, f_p = int(dof[p]), float(best_x[p]), float(best_f[p])
            if code[p] == _PEAK:
                peaks.append((j, w_p, f_p**-0.5))
            else:
                notches.append((j, w_p))
    # A finite maximum beside an undamped pole, where the response is rounding (suspect)
    # rather than the pole's 1 / (omega_p^2 - omega^2) rising to it, is noise: the stiff
    # links of a soft mount put such noise 1e-4 from the pole.
    if peaks and modes.undamped.any():
        where = np.array([w_p for _, w_p, _ in peaks])
        size = np.array([f_p for _, _, f_p in peaks])
        noise = engine.suspect(where, size) & engine._at_pole(where, ROUNDING_ZONE)
        peaks = [peak for peak, drop in zip(peaks, noise) if not drop]
    for p, (j, w_p, f_p) in enumerate(peaks):
        g, a, seg = samples[j]
        for side in (-1, 1):
            bracket = _half_power_bracket(g, a, seg, w_p, f_p, side)
            if bracket is not None:
                half_power.append((p, side, j, bracket[0], bracket[1], f_p / math.sqrt(2.0)))

    roots = [(j, z_lo, z_hi, _ZERO, 0.0) for j, z_lo, z_hi in zeros]
    roots += [(j, h_lo, h_hi, _LEVEL, level) for _, _, j, h_lo, h_hi, level in half_power]
    edges = {}
    if roots:
        dof, r_lo, r_hi, code, scale = (np.array(c) for c in zip(*roots))
        found = _illinois(_Objective(engine, rot, dof, code, scale), r_lo, r_hi)
        for (j, _, _), w_z in zip(zeros, found[: len(zeros)]):
            notches.append((j, float(w_z)))
            exact.add((j, float(w_z)))
        for (p, side, *_), w_h in zip(half_power, found[len(zeros) :]):
            edges[p, side] = float(w_h)

    for p, (j, w_p, f_p) in enumerate(peaks):
        bandwidth = q = None
        if (p, -1) in edges and (p, 1) in edges:
            bandwidth = edges[p, 1] - edges[p, -1]
            q = w_p / bandwidth if bandwidth > 0 else None
        resonances.append(Resonance(j + 1, w_p, w_p / ref, f_p, bandwidth, q))
    notches = sorted(set(notches))  # two zeros that damping merges into one notch: one
    if notches:
        dof = np.array([j for j, _ in notches])
        where = np.array([w_n for _, w_n in notches])
        depth = np.abs(engine.entries(where, dof))
        for j, w_n, amp in zip(dof, where, depth):
            amp = 0.0 if (int(j), float(w_n)) in exact else float(amp)
            antiresonances.append(Antiresonance(int(j) + 1, float(w_n), float(w_n / ref), amp))
    resonances.sort(key=lambda r: (r.dof, r.omega))
    antiresonances.sort(key=lambda r: (r.dof, r.omega))
    return tuple(resonances), tuple(antiresonances)


def _numerator_zeros(engine, j: int, rot: complex, lo: float, hi: float) -> list[float]:
    """Frequencies in ``[lo, hi]`` where the undamped response ``X_j`` has a zero.

    ``X_j = e_j^T adj(K - lam M) F / det(K - lam M)``, and by the Schur complement
    ``det [[K - lam M, F], [e_j^T, 0]] = -e_j^T adj(K - lam M) F``: the zeros are the finite
    real ``lam = omega^2 >= 0`` of the bordered pencil ``([[K, F], [e_j^T, 0]],
    [[M, 0], [0, 0]])`` (QZ). Roots that are natural frequencies (a mode the DOF or the load
    misses: the pole cancels) are left to the callers, which check every root on the curve.
    """
    n = engine.n
    f = engine.force * rot
    a = np.zeros((n + 1, n + 1), dtype=float if np.all(f.imag == 0) else complex)
    b = np.zeros((n + 1, n + 1))
    a[:n, :n], a[:n, n], a[n, j] = engine.K, f if a.dtype == complex else f.real, 1.0
    b[:n, :n] = engine.M
    alpha, beta = scipy.linalg.eig(a, b, right=False, homogeneous_eigvals=True)
    scale = max(float(np.max(np.abs(a))), float(np.max(np.abs(b))))
    finite = np.abs(beta) > 1e3 * _EPS * scale  # the singular B gives two infinite ones
    lam = alpha[finite] / beta[finite]
    real = np.abs(lam.imag) <= 1e-6 * np.abs(lam) + 1e3 * _EPS * scale
    lam = lam.real[real & (lam.real >= -1e3 * _EPS * scale)]
    omega = np.sqrt(np.maximum(lam, 0.0))
    keep = (omega >= lo * (1.0 - 1e-9)) & (omega <= hi * (1.0 + 1e-9))
    return sorted(float(w) for w in omega[keep])


#: Zeros of ``X_j`` and poles (natural frequencies) closer than this many units in the last
#: place of the largest eigenvalue ``lam_max = omega_max^2`` are at one ``omega^2``. Both
#: come from backward-stable eigensolvers (``eigh`` of ``(K, M)``, QZ of the bordered
#: pencil of :func:`_numerator_zeros`), which find each semisimple eigenvalue within a
#: small multiple of ``eps * lam_max`` (Weyl's bound on the pencil scaled to entries ~ 1);
#: a zero on a pole is such a semisimple eigenvalue (its eigenvectors are ``(phi, 0)`` for
#: the mode shapes ``phi`` with ``phi_j = 0``). 512 ulps leaves room for the dimension
#: and the scaling of ``M`` while staying far below the 1e-12 (relative, in omega) at which
#: :func:`_zero_brackets` already calls a zero and a pole indistinguishable. A defective
#: zero (split by ``sqrt(eps)``) is not merged: its pole then looks uncancelled and the
#: zeros beside it are dropped as indistinguishable from it (missed, never false).
ZERO_POLE_ULPS = 512


def _cancel(zeros: list[float], modes: _Modes, j: int) -> tuple[list[float], list[int]]:
    """Pole-zero cancellation of ``X_j = N_j / det``, multiplicities counted.

    ``zeros`` are the real roots ``omega`` of the numerator ``N_j`` (with repetitions) and
    ``modes.omega`` the roots of ``det(K - omega^2 M)``, of multiplicity
    ``modes.multiplicity``. At each natural frequency the zeros at the same ``omega^2``
    (within :data:`ZERO_POLE_ULPS`) are counted against the poles: more zeros than poles
    leave a zero of ``X_j`` there (an antiresonance exactly at ``omega_p``; ``X_j``'s modal
    expansion has at most a simple pole, so it needs the mode not to take part,
    ``participates`` false); as many or fewer leave no zero (finite, or the pole whose
    residue is non-zero: a resonance). Returns the zeros met by no pole and the indices of
    the natural frequencies that are zeros of ``X_j``.
    """
    lam = np.asarray(zeros, dtype=float) ** 2
    lam_p = modes.omega**2
    biggest = max(modes.highest**2, float(lam.max(initial=0.0)))
    near = np.abs(lam[:, None] - lam_p[None, :]) <= ZERO_POLE_ULPS * _EPS * biggest
    met = near.any(axis=1)
    excess = near.sum(axis=0) - modes.multiplicity
    cancelled = np.flatnonzero((excess > 0) & ~modes.participates[:, j])
    return [z for z, m in zip(zeros, met) if not m], [int(g) for g in cancelled]


def _room(omega: float, others: np.ndarray) -> float:
    """Half the relative distance from ``omega`` to the nearest of ``others``, at most 1e-3."""
    others = others[others != omega]
    if others.size == 0 or omega == 0.0:
        return 1e-3
    return min(1e-3, 0.5 * float(np.min(np.abs(others - omega))) / omega)


def _zero_brackets(engine, rot, candidates, natural) -> list[tuple]:
    """``(dof, lo, hi)`` brackets of a sign change of the real undamped ``X_j`` around each
    candidate zero, no wider than half the way to a natural frequency or another zero; a
    candidate without a sign change (a cancelled pole, rounding) is dropped."""
    brackets = []
    for j, w_z in candidates:
        others = np.array([w for d, w in candidates if d == j] + list(natural))
        delta = _room(w_z, others)
        if delta < 1e-12:
            continue  # a zero on a pole: the pole cancels, the DOF misses that mode
        brackets.append((j, w_z * (1.0 - delta), w_z * (1.0 + delta)))
    if not brackets:
        return []
    dof = np.array([j for j, _, _ in brackets])
    ends = np.array([[b_lo, b_hi] for _, b_lo, b_hi in brackets])
    with np.errstate(all="ignore"):
        x_lo = (engine.entries(ends[:, 0], dof) * rot).real
        x_hi = (engine.entries(ends[:, 1], dof) * rot).real
    change = np.isfinite(x_lo) & np.isfinite(x_hi) & (np.sign(x_lo) * np.sign(x_hi) < 0)
    return [b for b, c in zip(brackets, change) if c]


def _notch_brackets(engine, candidates, samples, barriers) -> list[tuple]:
    """Brent tasks ``(dof, lo, hi, x0, _NOTCH, 0)`` of the damped notch beside each zero of
    the undamped response: downhill from the zero on the samples of ``|X_j|`` (the zero
    itself among them), without passing a natural frequency of ``barriers[j]`` (those whose
    pole the zeros of ``X_j`` do not cancel), to a local minimum. A zero
    whose notch damping has filled (the walk reaches a natural frequency or the end of the
    sweep) gives none: no valley without a zero, no zero without a valley."""
    if not candidates:
        return []
    dof = np.array([j for j, _ in candidates])
    where = np.array([w for _, w in candidates])
    with np.errstate(all="ignore"):
        at_zero = np.abs(engine.entries(where, dof))
    tasks = []
    for j, w_z, a_z in zip(dof, where, at_zero):
        if int(j) not in samples or not np.isfinite(a_z):
            continue
        g, a, _ = samples[int(j)]
        natural = barriers[int(j)]
        i = int(np.searchsorted(g, w_z))
        g, a = np.insert(g, i, w_z), np.insert(a, i, a_z)
        below, above = natural[natural < w_z], natural[natural > w_z]
        lo = below[-1] if below.size else -np.inf
        hi = above[0] if above.size else np.inf
        while True:
            if i > 0 and a[i - 1] < a[i]:
                i -= 1
            elif i + 1 < g.size and a[i + 1] < a[i]:
                i += 1
            else:
                break
        if 0 < i < g.size - 1 and lo < g[i - 1] and g[i + 1] < hi:
            tasks.append((int(j), g[i - 1], g[i + 1], g[i], _NOTCH, 0.0))
    return tasks


def sweep(system: LinearSystem, force, omega, reference: float | None = None) -> FrequencySweep:
    """Frequency response over ``omega`` with every resonance and anti-resonance.

    Parameters
    ----------
    system : LinearSystem
        The system, ``n`` DOF.
    force : array_like, shape (n,), real or complex, or HarmonicForce
        Force phasor ``F`` [N].
    omega : array_like, shape (k,)
        Strictly increasing angular frequencies [rad/s], at least 3, all >= 0 (build them as
        ``reference * ratio_grid(...)``).
    reference : float, optional
        Reference angular frequency [rad/s] of ``ratio``; default the lowest non-zero
        undamped natural frequency.

    Returns
    -------
    FrequencySweep
        ``response`` of shape (k, n) [m], peaks and notches from :func:`find_resonances`.
    """
    system = _check_system(system)
    F = _as_force(force, system.n_dof)
    w = _as_omega(omega, increasing=True)
    modes = _modes(system, F)
    ref = _as_reference(reference, modes)
    response, resonances, antiresonances = _dimensionless_sweep(system, F, w, ref, modes)
    return FrequencySweep(
        omega=w,
        ratio=w / ref,
        reference=ref,
        response=response,
        resonances=resonances,
        antiresonances=antiresonances,
    )
