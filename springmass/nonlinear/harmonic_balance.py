"""Harmonic balance of ``M x'' + C x' + K x + f_nl(x, x') = F cos(omega t)``.

The periodic steady state is sought as ``x(t) = Z[0] + sum_k Z[2k-1] cos(k omega t) +
Z[2k] sin(k omega t)`` (``Z`` of shape ``(2H + 1, n)`` [m], flattened to ``z``; layout of
:mod:`springmass.nonlinear.aft`). Galerkin projection on the same harmonics gives the
algebraic system

    R(z, omega) = Lambda(omega) z + f_hat(z, omega) - F_hat = 0,
    Lambda(omega) = I (x) K + omega D (x) C + omega^2 D^2 (x) M,

with ``D`` the derivative on the harmonics, ``(x)`` the Kronecker product, and ``f_hat`` the
Fourier coefficients of ``f_nl`` evaluated on time samples of one period (alternating
frequency-time, AFT). Its Jacobian is exact: the element Jacobians ``dF/dx``, ``dF/dv`` are
sampled on the same period and projected (:meth:`FourierBasis.galerkin`), so Newton's
method converges quadratically wherever the forces are smooth. Stops and Coulomb friction
(elements of a :class:`NonlinearForces`) are projected exactly from their switching phases
instead (:mod:`springmass.nonlinear.piecewise`); friction is followed only while it slides
throughout the period (:meth:`HarmonicBalance.invalid` says where it would stick).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..system import LinearSystem, real_array, require_system
from .aft import FourierBasis
from .forces import CoulombFriction, NonlinearForces, Stop
from .piecewise import piecewise_terms, sticking

#: Largest harmonic-balance system accepted: ``n (2H + 1)`` unknowns (a dense Jacobian).
MAX_UNKNOWNS = 3000


class NotConverged(ArithmeticError):
    """Newton's method did not reach the tolerance (message says where and how far)."""


@dataclass(frozen=True)
class Linearization:
    """The harmonic-balance system and its derivatives at one point ``(z, omega)``.

    Attributes
    ----------
    residual : ndarray, shape (m n,)
        ``R`` [N].
    jacobian : ndarray, shape (m n, m n)
        ``dR/dz`` [N/m].
    omega_derivative : ndarray, shape (m n,)
        ``dR/domega`` [N s/rad].
    velocity_operator : ndarray, shape (m n, m n), or None
        Galerkin matrix of ``dF/dv(t)`` [N s/m] (Hill's method needs it; ``None`` unless
        asked for).
    """

    residual: np.ndarray
    jacobian: np.ndarray
    omega_derivative: np.ndarray
    velocity_operator: np.ndarray | None


@dataclass(frozen=True, eq=False)
class HarmonicBalance:
    """The harmonic-balance problem of one forced nonlinear system.

    Parameters
    ----------
    system : LinearSystem
        ``M, C, K``, shape (n, n) each [kg, N s/m, N/m].
    force : object
        The nonlinear force: ``force(x, v)`` of shape ``(..., n)`` [N] and
        ``jacobian(x, v) -> (dF/dx, dF/dv)`` of shape ``(..., n, n)``, for ``x`` [m] and
        ``v`` [m/s] of shape ``(..., n)`` (the ``NonlinearForce`` protocol).
    amplitude : array_like, shape (n,)
        ``F`` [N] of the load ``F cos(omega t)``.
    harmonics : int
        ``H``, default 7.
    samples : int, optional
        AFT time samples per period (default and rules: :class:`FourierBasis`).
    """

    system: LinearSystem
    force: Any
    amplitude: np.ndarray
    harmonics: int = 7
    samples: int | None = None

    def __post_init__(self):
        require_system(self.system)
        n = self.system.n_dof
        F = np.atleast_1d(real_array("amplitude", self.amplitude))
        if F.shape != (n,) or not np.all(np.isfinite(F)):
            raise ValueError(f"`amplitude` must be a finite vector of shape ({n},); got {F.shape}")
        for name in ("force", "jacobian"):
            if not callable(getattr(self.force, name, None)):
                raise ValueError(f"`force` must have a `{name}(x, v)` method")
        basis = FourierBasis(self.harmonics, self.samples)
        if basis.size * n > MAX_UNKNOWNS:
            raise ValueError(
                f"`harmonics` = {basis.harmonics} on {n} DOFs gives {basis.size * n} unknowns; "
                f"at most {MAX_UNKNOWNS}"
            )
        F.setflags(write=False)
        elements = getattr(self.force, "elements", ())
        pieces = tuple(e for e in elements if isinstance(e, (CoulombFriction, Stop)))
        smooth = self.force
        if pieces:
            smooth = NonlinearForces(n, tuple(e for e in elements if e not in pieces))
        object.__setattr__(self, "_smooth", smooth)
        object.__setattr__(self, "_pieces", pieces)
        object.__setattr__(self, "amplitude", F)
        object.__setattr__(self, "harmonics", basis.harmonics)
        object.__setattr__(self, "samples", basis.samples)
        object.__setattr__(self, "basis", basis)
        D, eye = basis.derivative, np.eye(basis.size)
        S = self.system
        # the parts of Lambda(omega) = K_ + omega C_ + omega^2 M_ (built once)
        object.__setattr__(self, "_K", np.kron(eye, S.K))
        object.__setattr__(self, "_C", np.kron(D, S.C))
        object.__setattr__(self, "_M", np.kron(D @ D, S.M))
        object.__setattr__(self, "_Dn", np.kron(D, np.eye(n)))
        # Hill's method: I (x) M^-1, and Delta1 = omega * _DM2 + _Cb + P_v
        object.__setattr__(self, "_Minv", np.kron(eye, np.linalg.inv(S.M)))
        object.__setattr__(self, "unit_mass", bool(np.array_equal(S.M, np.eye(n))))
        object.__setattr__(self, "_DM2", 2 * np.kron(D, S.M))
        object.__setattr__(self, "_Cb", np.kron(eye, S.C))
        load = np.zeros((basis.size, n))
        load[1] = F
        object.__setattr__(self, "load", load.ravel())

    @property
    def has_friction(self) -> bool:
        """Whether a Coulomb friction element is among the forces."""
        return any(isinstance(e, CoulombFriction) for e in self._pieces)

    @property
    def n_dof(self) -> int:
        """``n``, the number of DOFs."""
        return self.system.n_dof

    @property
    def size(self) -> int:
        """``(2H + 1) n``, the number of unknowns."""
        return self.basis.size * self.n_dof

    def shape(self, z: np.ndarray) -> np.ndarray:
        """``z`` of shape ``(m n,)`` as coefficients ``Z`` of shape ``(2H + 1, n)`` [m]."""
        return np.reshape(z, (self.basis.size, self.n_dof))

    def linear_part(self, omega: float) -> np.ndarray:
        """``Lambda(omega)``, shape ``(m n, m n)`` [N/m]."""
        return self._K + omega * self._C + omega**2 * self._M

    def samples_of(self, z: np.ndarray, omega: float) -> tuple[np.ndarray, np.ndarray]:
        """Displacement [m] and velocity [m/s] on the AFT samples, each shape ``(N, n)``."""
        Z = self.shape(z)
        return self.basis.synthesis @ Z, omega * (self.basis.rate @ Z)

    def _forces(self, x, v):
        f = np.asarray(self._smooth.force(x, v), dtype=float)
        jx, jv = (np.asarray(j, dtype=float) for j in self._smooth.jacobian(x, v))
        n = self.n_dof
        if f.shape != x.shape or jx.shape != (*x.shape, n) or jv.shape != (*x.shape, n):
            raise ValueError(
                f"`force` returned shapes {f.shape}, {jx.shape}, {jv.shape} for x of shape "
                f"{x.shape}; expected {x.shape} and {(*x.shape, n)} twice"
            )
        return f, jx, jv

    def residual(self, z: np.ndarray, omega: float) -> np.ndarray:
        """``R(z, omega)``, shape ``(m n,)`` [N]."""
        x, v = self.samples_of(z, omega)
        f = np.asarray(self._smooth.force(x, v), dtype=float)
        r = self.linear_part(omega) @ z + self.basis.project(f).ravel() - self.load
        if self._pieces:
            r = r + self._piecewise(z, omega, False)[0]
        return r

    def linearize(self, z: np.ndarray, omega: float, *, hill: bool = False) -> Linearization:
        """``R`` and its exact derivatives at ``(z, omega)`` (one force evaluation, one FFT).

        ``hill`` also gives the velocity operator (else ``None``): only Hill's method needs it.
        """
        basis = self.basis
        m, n = basis.size, self.n_dof
        Z = self.shape(z)
        x = basis.synthesis @ Z
        dv = basis.rate @ Z  # dv/domega, as v = omega * dv
        f, jx, jv = self._forces(x, omega * dv)
        # the DOF pairs where a Jacobian is not identically zero (an element couples few)
        ix, jx_ = np.nonzero(jx.any(axis=0))
        iv, jv_ = np.nonzero(jv.any(axis=0))
        columns = [f, jx[:, ix, jx_], jv[:, iv, jv_]]
        if len(iv):
            columns.append(np.einsum("tij,tj->ti", jv, dv))
        c = basis.spectrum(np.concatenate(columns, axis=1))
        px, pv = n + len(ix), n + len(ix) + len(iv)
        lam = self.linear_part(omega)
        residual = lam @ z + basis.coefficients(c[:, :n]).ravel() - self.load
        d_omega = (self._C + 2 * omega * self._M) @ z
        jacobian = lam + self._assemble(basis.galerkin_of(c[:, n:px]), ix, jx_)
        velocity = np.zeros((m * n, m * n)) if hill else None
        if len(iv):
            d_omega = d_omega + basis.coefficients(c[:, pv:]).ravel()
            blocks = basis.galerkin_of(c[:, px:pv])
            jacobian = jacobian + self._assemble(blocks, iv, jv_, omega * basis.derivative)
            if hill:
                velocity = self._assemble(blocks, iv, jv_)
        if self._pieces:
            f_hat, dz, dv_op = self._piecewise(z, omega, True)
            residual, jacobian = residual + f_hat, jacobian + dz
            if hill:
                velocity = velocity + dv_op
        return Linearization(residual, jacobian, d_omega, velocity)

    def _piecewise(self, z, omega, derivatives: bool):
        return piecewise_terms(self, z, omega, derivatives)

    def invalid(self, z: np.ndarray, omega: float) -> str | None:
        """Why the solution ``z`` at ``omega`` [rad/s] is not a motion of the system (friction
        that would stick: :func:`~.piecewise.sticking`), or ``None``."""
        return sticking(self, z, omega)

    def _assemble(self, blocks, rows, cols, right=None) -> np.ndarray:
        """The ``(m n, m n)`` matrix whose ``(rows[p], cols[p])`` DOF block is
        ``blocks[:, :, p]`` (shape ``(m, m, pairs)``), each times ``right`` (shape ``(m, m)``)
        when given."""
        m, n = self.basis.size, self.n_dof
        out = np.zeros((m, n, m, n))
        if len(rows):
            blocks = blocks.transpose(2, 0, 1)
            out[:, rows, :, cols] = blocks if right is None else blocks @ right
        return out.reshape(m * n, m * n)

    def solve(
        self,
        omega: float,
        z0: ArrayLike | None = None,
        *,
        tol: float = 1e-11,
        max_iter: int = 40,
        load_factor: float = 1.0,
    ) -> tuple[np.ndarray, int]:
        """Periodic steady state at ``omega`` [rad/s] by Newton's method.

        Parameters
        ----------
        omega : float
            Forcing frequency [rad/s], > 0.
        z0 : array_like, shape (m n,), optional
            Initial guess; default the linear response (nonlinear forces linearised at 0).
        tol : float
            Converged when ``|R| <= tol * |F|`` (Euclidean norms).
        max_iter : int
            Newton iterations at most.
        load_factor : float
            Solve for the load ``load_factor * F`` instead (a homotopy's intermediate steps).

        Returns
        -------
        z : ndarray, shape (m n,)
            The coefficients [m].
        iterations : int

        Raises
        ------
        NotConverged
            When ``max_iter`` iterations do not reach ``tol`` (or the iterates blow up).
        """
        if not np.isfinite(omega) or omega <= 0:
            raise ValueError(f"`omega` must be a finite number > 0; got {omega}")
        z = self.linear_guess(omega) if z0 is None else np.array(z0, dtype=float)
        scale = self.residual_scale
        shift = (1.0 - load_factor) * self.load
        for it in range(max_iter + 1):
            lin = self.linearize(z, omega)
            residual = lin.residual + shift
            error = np.linalg.norm(residual)
            if not np.isfinite(error):
                break
            if error <= tol * scale:
                return z, it
            if it < max_iter:
                z = z - np.linalg.solve(lin.jacobian, residual)
        raise NotConverged(
            f"harmonic balance at omega = {omega:.6g} rad/s: |R| = {error:.3g} N after "
            f"{max_iter} Newton iterations (tolerance {tol * scale:.3g} N)"
        )

    def solve_ramped(self, omega: float, *, tol: float = 1e-11, max_steps: int = 64) -> np.ndarray:
        """:meth:`solve` from the linear guess, else by raising the load from 0 to ``F``.

        The load factor grows by steps that double after a success and halve after a failure
        (at most ``max_steps`` solves), each starting from the last solution.
        """
        try:
            return self.solve(omega, tol=tol)[0]
        except NotConverged:
            pass
        z, done, step = np.zeros(self.size), 0.0, 0.125
        for _ in range(max_steps):
            target = min(1.0, done + step)
            try:
                z = self.solve(omega, z, tol=tol, max_iter=12, load_factor=target)[0]
                done, step = target, 2 * step
                if done == 1.0:
                    return z
            except NotConverged:
                step /= 2
        raise NotConverged(
            f"harmonic balance at omega = {omega:.6g} rad/s: the load ramp stalled at "
            f"{done:.3g} F after {max_steps} solves"
        )

    @property
    def residual_scale(self) -> float:
        """``|F|`` [N], the scale of residual tolerances (1 N for a free system)."""
        return float(np.linalg.norm(self.amplitude)) or 1.0

    def linear_guess(self, omega: float) -> np.ndarray:
        """The response of the linear system (nonlinear forces linearised at rest), as ``z``."""
        n = self.n_dof
        zero = np.zeros(n)
        jx, jv = (np.asarray(j, dtype=float) for j in self.force.jacobian(zero, zero))
        S = self.system
        A = S.K + jx - omega**2 * S.M + 1j * omega * (S.C + jv)
        Z = np.zeros((self.basis.size, n))
        try:
            X = np.linalg.solve(A, self.amplitude.astype(complex))
        except np.linalg.LinAlgError:
            return Z.ravel()
        if np.all(np.isfinite(X)):
            # x = Re(X exp(i omega t)) = Re X cos - Im X sin
            Z[1], Z[2] = X.real, -X.imag
        return Z.ravel()


def time_response(coefficients: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """``x`` at phases ``theta = omega t`` [rad] from coefficients.

    Parameters
    ----------
    coefficients : ndarray, shape (..., 2H + 1, n)
        [m], layout of :mod:`springmass.nonlinear.aft`.
    theta : ndarray, shape (N,)

    Returns
    -------
    ndarray, shape (..., N, n) [m]
    """
    coefficients = np.asarray(coefficients, dtype=float)
    H = (coefficients.shape[-2] - 1) // 2
    k = np.arange(1, H + 1)
    gamma = np.empty((len(theta), 2 * H + 1))
    gamma[:, 0] = 1.0
    gamma[:, 1::2] = np.cos(np.outer(theta, k))
    gamma[:, 2::2] = np.sin(np.outer(theta, k))
    return gamma @ coefficients


def harmonic_amplitudes(coefficients: np.ndarray) -> np.ndarray:
    """Amplitude of each harmonic: ``|Z[0]|`` and ``sqrt(a_k^2 + b_k^2)``.

    ``coefficients`` of shape ``(..., 2H + 1, n)`` [m] give shape ``(..., H + 1, n)`` [m].
    """
    c = np.asarray(coefficients, dtype=float)
    return np.concatenate((np.abs(c[..., :1, :]), np.hypot(c[..., 1::2, :], c[..., 2::2, :])), -2)


def peak_amplitudes(coefficients: np.ndarray, samples: int = 512) -> np.ndarray:
    """``max_t |x_j(t)|`` per DOF [m], on ``samples`` phases of the period.

    ``coefficients`` of shape ``(..., 2H + 1, n)`` give shape ``(..., n)``; sampling errs
    low by at most a relative ``(pi / samples)^2 / 2`` of a smooth peak (2e-5 at 512).
    """
    theta = 2 * np.pi * np.arange(samples) / samples
    return np.abs(time_response(coefficients, theta)).max(axis=-2)
