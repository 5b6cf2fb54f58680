"""Linear mechanical systems ``M x'' + C x' + K x = f(t)`` and their harmonic forcing.

Conventions used throughout the numerical core
----------------------------------------------
* ``n`` is the number of degrees of freedom (DOF).
* Matrices ``M`` [kg], ``C`` [N s/m] and ``K`` [N/m] have shape ``(n, n)``.
* The first-order state is ``y = [x, v]`` with shape ``(2n,)``; displacements ``x`` [m]
  first, velocities ``v`` [m/s] second.
* A harmonic force is ``f(t) = F cos(omega t + phase)`` with ``F`` [N] of shape ``(n,)``,
  ``omega`` [rad/s] and ``phase`` [rad].  Equivalently ``f(t) = Fc cos(omega t) +
  Fs sin(omega t)`` with ``Fc = F cos(phase)`` and ``Fs = -F sin(phase)``.

This module is part of the pure core: numpy/scipy only, no I/O.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

#: Relative tolerance used to accept a matrix as symmetric and as (semi-)definite.
SYMMETRY_RTOL = 1e-9


def real_array(name: str, value: ArrayLike) -> np.ndarray:
    """``value`` as a float array; ``ValueError`` naming ``name`` when it holds anything but
    real numbers (text, complex numbers, ragged lists, ``None``)."""
    if value is None or isinstance(value, (str, bytes)):
        raise ValueError(f"`{name}` must hold real numbers; got {value!r:.40}")
    try:
        return np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(
            f"`{name}` must hold real numbers in a rectangular array; got {value!r:.60}"
        ) from None


def real_number(name: str, value: ArrayLike) -> float:
    """``value`` as one finite float; ``ValueError`` naming ``name`` otherwise."""
    a = real_array(name, value)
    if a.ndim != 0:
        raise ValueError(f"`{name}` must be one number; got shape {a.shape}")
    if not np.isfinite(a):
        raise ValueError(f"`{name}` must be a finite number; got {float(a)}")
    return float(a)


def as_matrix(name: str, value: ArrayLike) -> np.ndarray:
    """``value`` as a finite square float matrix; a scalar is a 1 x 1 matrix (one DOF)."""
    a = real_array(name, value)
    if a.ndim == 0:
        a = a.reshape(1, 1)
    if a.ndim != 2 or a.shape[0] != a.shape[1]:
        raise ValueError(f"`{name}` must be a square matrix; got shape {a.shape}")
    if a.shape[0] == 0:
        raise ValueError(f"`{name}` must have at least one row")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"`{name}` must contain only finite numbers")
    return a


def check_definite(name: str, a: np.ndarray, positive: bool) -> None:
    scale = max(float(np.max(np.abs(a))), np.finfo(float).tiny)
    asym = float(np.max(np.abs(a - a.T)))
    if asym > SYMMETRY_RTOL * scale:
        raise ValueError(
            f"`{name}` must be symmetric; largest |a_ij - a_ji| is {asym:.3g} "
            f"(relative {asym / scale:.3g})"
        )
    sym = 0.5 * (a + a.T)
    eigenvalues = np.linalg.eigvalsh(sym)
    lowest = float(eigenvalues[0])
    if positive:
        try:  # Cholesky decides definiteness without a tolerance relative to the largest
            np.linalg.cholesky(sym)  # entry, so diag(1, 1e99) is accepted
        except np.linalg.LinAlgError:
            lowest = min(lowest, 0.0)
        if lowest <= 0:
            raise ValueError(
                f"`{name}` must be positive definite; its smallest eigenvalue is {lowest:.6g}"
            )
    if not positive and lowest < -SYMMETRY_RTOL * scale * a.shape[0]:
        raise ValueError(
            f"`{name}` must be positive semi-definite; its smallest eigenvalue is {lowest:.6g}"
        )


def matrix_problems(M: ArrayLike, C: ArrayLike, K: ArrayLike) -> list[str]:
    """Every rule that ``M``, ``C`` and ``K`` break, one message each, each beginning with
    the matrix's name (``"`K` must be symmetric; ..."``); empty when they make a system.

    ``M`` must be symmetric positive definite, ``C`` and ``K`` symmetric positive
    semi-definite, all square, finite and of one size.
    """
    return collect_problems(M, C, K, as_matrix, check_definite)


def collect_problems(M, C, K, convert, definite) -> list[str]:
    """The problems of ``M``, ``C``, ``K``: each converted by ``convert(name, a)`` (which
    raises ``ValueError`` for a bad matrix), then, when they are of one size, checked by
    ``definite(name, a, positive=...)`` (``M`` positive definite, ``C`` and ``K`` semi-)."""
    problems, matrices = [], {}
    for name, a in (("M", M), ("C", C), ("K", K)):
        try:
            matrices[name] = convert(name, a)
        except ValueError as exc:
            problems.append(str(exc))
    shapes = {a.shape for a in matrices.values()}
    if len(shapes) > 1:
        got = ", ".join(f"{matrices[k].shape}" for k in matrices)
        return [*problems, f"`M`, `C` and `K` must have the same size; got {got}"]
    for name, positive in (("M", True), ("C", False), ("K", False)):
        if name in matrices:
            try:
                definite(name, matrices[name], positive=positive)
            except ValueError as exc:
                problems.append(str(exc))
    return problems


@dataclass(frozen=True, eq=False)
class Tridiagonal:
    """A symmetric tridiagonal matrix by its diagonals: ``main`` ``A[i, i]``, shape (n,),
    and ``off`` ``A[i, i + 1] = A[i + 1, i]``, shape (n - 1,); same units as the matrix."""

    main: np.ndarray
    off: np.ndarray

    def dense(self) -> np.ndarray:
        """The ``n x n`` matrix."""
        n = self.main.size
        out = np.zeros((n, n))
        idx = np.arange(n)
        out[idx, idx] = self.main
        out[idx[:-1], idx[1:]] = self.off
        out[idx[1:], idx[:-1]] = self.off
        return out


@dataclass(frozen=True, eq=False)
class ChainElements:
    """The elements of a chain (:meth:`LinearSystem.chain`) as given: ``masses`` [kg], shape
    (n,); ``springs`` [N/m] and ``dampers`` [N s/m], shape (n,) or (n + 1,).

    ``K`` and ``C`` hold ``k_i + k_{i+1}`` rounded (a 0.1 N/m spring beside a 1e12 N/m one
    keeps 3 of its digits); a solver that wants the chain's own digits uses these.
    """

    masses: np.ndarray
    springs: np.ndarray
    dampers: np.ndarray

    def bands(self) -> tuple[Tridiagonal, Tridiagonal, Tridiagonal]:
        """``M``, ``C``, ``K`` as :class:`Tridiagonal` (the entries :func:`chain_matrix`
        assembles, to the bit), ``O(n)`` memory."""
        n = self.masses.size
        out = [Tridiagonal(self.masses, np.zeros(n - 1))]
        for values in (self.dampers, self.springs):
            right = np.zeros(n)
            right[: n - 1] = values[1:n]
            if values.size == n + 1:
                right[n - 1] = values[n]
            out.append(Tridiagonal(values[:n] + right, -values[1:n]))
        for band in out:
            band.main.setflags(write=False)
            band.off.setflags(write=False)
        return tuple(out)


@dataclass(frozen=True, eq=False)
class LinearSystem:
    """A linear, time-invariant mechanical system ``M x'' + C x' + K x = f(t)``.

    Parameters
    ----------
    M : array_like, shape (n, n)
        Mass matrix [kg]; symmetric positive definite. A scalar is a 1 x 1 matrix (one DOF),
        for ``M``, ``C`` and ``K`` alike.
    C : array_like, shape (n, n)
        Viscous damping matrix [N s/m]; symmetric positive semi-definite.
    K : array_like, shape (n, n)
        Stiffness matrix [N/m]; symmetric positive semi-definite.

    Raises
    ------
    ValueError
        Naming the offending matrix (``M``, ``C`` or ``K``) and the rule it breaks.
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray

    def __post_init__(self):
        problems = matrix_problems(self.M, self.C, self.K)
        if problems:
            raise ValueError("; ".join(problems))
        for name in ("M", "C", "K"):
            a = as_matrix(name, getattr(self, name))
            a = 0.5 * (a + a.T)
            a.setflags(write=False)
            object.__setattr__(self, name, a)

    @classmethod
    def single(cls, mass: float, damping: float, stiffness: float) -> LinearSystem:
        """One degree of freedom: ``m x'' + c x' + k x = f``. Units kg, N s/m, N/m."""
        return cls([[mass]], [[damping]], [[stiffness]])

    @classmethod
    def chain(
        cls, masses: ArrayLike, springs: ArrayLike, dampers: ArrayLike | None = None
    ) -> LinearSystem:
        """A chain ``wall - k1/c1 - m1 - k2/c2 - m2 - ... [- k_{n+1}/c_{n+1} - wall]``.

        Parameters
        ----------
        masses : array_like, shape (n,)
            Masses [kg], left to right.
        springs : array_like, shape (n,) or (n + 1,)
            Spring stiffnesses [N/m]. ``n`` springs: the chain hangs from the left wall and
            its right end is free; ``n + 1``: walls at both ends.
        dampers : array_like, same shape as ``springs``, optional
            Dashpot coefficients [N s/m] in parallel with the springs; default zero.
        """
        m, k = _as_vector("masses", masses), _as_vector("springs", springs)
        c = np.zeros_like(k) if dampers is None else _as_vector("dampers", dampers)
        n = m.size
        if k.size not in (n, n + 1):
            raise ValueError(
                f"`springs` must have {n} (left wall only) or {n + 1} (walls at both ends) "
                f"entries for {n} masses; got {k.size}"
            )
        if c.size != k.size:
            raise ValueError(
                f"`dampers` must have as many entries as `springs` ({k.size}); got {c.size}"
            )
        for name, a in (("masses", m), ("springs", k), ("dampers", c)):
            if np.any(a < 0) or not np.all(np.isfinite(a)):
                raise ValueError(f"`{name}` must be finite and >= 0")
            a.setflags(write=False)
        if np.any(m == 0):  # K and C of elements >= 0 are positive semi-definite
            raise ValueError(
                f"`M` must be positive definite; its smallest eigenvalue is {float(m.min()):.6g}"
            )
        # No n x n matrices: M, C, K are assembled on first access (a dense engine's), the
        # frequency analyses work on the bands.
        system = object.__new__(cls)
        object.__setattr__(system, "_elements", ChainElements(m, k, c))
        object.__setattr__(system, "_bands", system.elements.bands())
        return system

    def __getattr__(self, name: str):
        # Only called for attributes not yet set: a chain's M, C, K, built from its bands.
        bands = self.__dict__.get("_bands")
        if bands is None or name not in ("M", "C", "K"):
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        for key, band in zip("MCK", bands):
            a = band.dense()
            a.setflags(write=False)
            object.__setattr__(self, key, a)
        return self.__dict__[name]

    @property
    def elements(self) -> ChainElements | None:
        """The masses, springs and dampers of a system built by :meth:`chain`, else ``None``
        (a copy made with ``dataclasses.replace`` has none: its matrices are the system)."""
        return self.__dict__.get("_elements")

    @property
    def bands(self) -> tuple[Tridiagonal, Tridiagonal, Tridiagonal] | None:
        """``M``, ``C``, ``K`` of a chain as :class:`Tridiagonal` (no ``n x n`` array), else
        ``None``."""
        return self.__dict__.get("_bands")

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom ``n``."""
        bands = self.bands
        return self.M.shape[0] if bands is None else bands[0].main.size

    def state_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """First-order form ``y' = A y + B f(t)`` with ``y = [x, v]``.

        Returns
        -------
        A : ndarray, shape (2n, 2n)
            ``[[0, I], [-M^-1 K, -M^-1 C]]`` [1/s].
        B : ndarray, shape (2n, n)
            ``[[0], [M^-1]]`` [1/kg].
        """
        n = self.n_dof
        Minv = np.linalg.inv(self.M)
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -Minv @ self.K
        A[n:, n:] = -Minv @ self.C
        B = np.zeros((2 * n, n))
        B[n:, :] = Minv
        return A, B

    def energy(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Mechanical energy ``(v^T M v + x^T K x) / 2`` [J].

        ``x`` and ``v`` have shape ``(..., n)``; the result has shape ``(...)``.
        """
        x, v = np.asarray(x, dtype=float), np.asarray(v, dtype=float)  # no copy: runs are big
        for name, a in (("x", x), ("v", v)):
            if a.ndim == 0 or a.shape[-1] != self.n_dof:
                raise ValueError(f"`{name}` must have shape (..., {self.n_dof}); got {a.shape}")
        kinetic = 0.5 * np.einsum("...i,ij,...j->...", v, self.M, v)
        potential = 0.5 * np.einsum("...i,ij,...j->...", x, self.K, x)
        return kinetic + potential


def _as_vector(name: str, value) -> np.ndarray:
    """``value`` as a non-empty float vector (a scalar is one entry)."""
    a = np.atleast_1d(real_array(name, value))
    if a.ndim != 1 or a.size == 0:
        raise ValueError(f"`{name}` must be a non-empty vector of shape (n,); got shape {a.shape}")
    return a


def chain_matrix(values: np.ndarray, n: int) -> np.ndarray:
    """Assemble the tridiagonal matrix of springs (or dampers) of a chain of ``n`` masses.

    ``values[..., i]`` connects mass ``i - 1`` (the left wall for ``i = 0``) to mass ``i``;
    an ``(n + 1)``-th value connects the last mass to the right wall. Leading axes are a
    stack of chains: ``values`` of shape (B, n) give matrices of shape (B, n, n).
    """
    values = np.asarray(values, dtype=float)
    lead = values.shape[:-1]
    out = np.zeros((*lead, n, n))
    idx = np.arange(n)
    right = np.zeros((*lead, n))
    right[..., : n - 1] = values[..., 1:n]
    if values.shape[-1] == n + 1:
        right[..., n - 1] = values[..., n]
    out[..., idx, idx] = values[..., :n] + right
    out[..., idx[:-1], idx[1:]] = -values[..., 1:n]
    out[..., idx[1:], idx[:-1]] = -values[..., 1:n]
    return out


def require_system(system: object, name: str = "system") -> None:
    """``ValueError`` naming ``name`` unless ``system`` is a :class:`LinearSystem`."""
    if not isinstance(system, LinearSystem):
        raise ValueError(
            f"`{name}` must be a LinearSystem (LinearSystem(M, C, K)); got {type(system).__name__}"
        )


@dataclass(frozen=True, eq=False)
class HarmonicForce:
    """``f(t) = amplitude * cos(omega t + phase)``.

    Parameters
    ----------
    amplitude : array_like, shape (n,)
        Force amplitude per DOF [N].
    omega : float
        Angular frequency [rad/s], >= 0 (0 is a constant load).
    phase : float
        Phase [rad].
    """

    amplitude: np.ndarray
    omega: float
    phase: float = 0.0

    def __post_init__(self):
        amplitude = np.atleast_1d(real_array("amplitude", self.amplitude))
        if amplitude.ndim != 1 or not np.all(np.isfinite(amplitude)):
            raise ValueError("`amplitude` must be a finite vector of shape (n,)")
        omega = real_number("omega", self.omega)
        if omega < 0:
            raise ValueError(f"`omega` must be finite and >= 0; got {omega}")
        phase = real_number("phase", self.phase)
        amplitude.setflags(write=False)
        object.__setattr__(self, "amplitude", amplitude)
        object.__setattr__(self, "omega", omega)
        object.__setattr__(self, "phase", phase)

    @property
    def quadrature(self) -> np.ndarray:
        """``[Fc, Fs]`` stacked as columns, shape (n, 2): ``f(t) = [Fc, Fs] @ [cos wt, sin wt]``."""
        return np.column_stack(
            (self.amplitude * np.cos(self.phase), -self.amplitude * np.sin(self.phase))
        )

    def __call__(self, t) -> np.ndarray:
        """Force at times ``t`` (scalar or shape (k,)): shape (n,) or (k, n) [N]."""
        t = np.asarray(t, dtype=float)
        return np.multiply.outer(np.cos(self.omega * t + self.phase), self.amplitude)
