"""Base excitation: the support of a system moves with a ground acceleration ``a_g(t)``.

With the DOFs moved rigidly by the ground through the influence vector ``r`` (all ones
for a chain, whose ground is every wall), the response is written relative to the
ground, ``z = x - r y``, for which (``K r`` and ``C r`` being the forces of a rigid
motion with the ground, they cancel the support's)

    M z'' + C z' + K z = -M r a_g(t),

an ordinary load: every integrator and the exact reference carry over unchanged. The
absolute acceleration follows without differentiating anything,

    a_abs = z'' + r a_g = -M^-1 (C z' + K z)     (+ M^-1 f with a load f applied too).

Pure core: numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .loads import Table, TableRate
from .system import HarmonicForce, LinearSystem, real_array


@dataclass(frozen=True, eq=False)
class BaseExcitation:
    """A ground acceleration applied through an influence vector.

    Parameters
    ----------
    influence : array_like, shape (n,)
        ``r``: the displacement of each DOF when the ground moves rigidly by 1 m [-].
    ground_acceleration : HarmonicForce, Table or TableRate
        ``a_g(t)`` [m/s^2] as a load of one DOF: a harmonic, a recorded table, or the
        exact derivative of a recorded velocity (or second derivative of a displacement).
    """

    influence: np.ndarray
    ground_acceleration: HarmonicForce | Table | TableRate

    def __post_init__(self):
        r = np.atleast_1d(real_array("influence", self.influence))
        if r.ndim != 1 or not np.all(np.isfinite(r)):
            raise ValueError("`influence` must be a finite vector of shape (n,)")
        ground = self.ground_acceleration
        if not isinstance(ground, (HarmonicForce, Table, TableRate)):
            raise ValueError(
                "`ground_acceleration` must be a HarmonicForce, a Table or a TableRate; "
                f"got {type(ground).__name__}"
            )
        size = ground.amplitude.size if isinstance(ground, HarmonicForce) else ground.n_dof
        if size != 1:
            raise ValueError(f"`ground_acceleration` must have one component; got {size}")
        r.setflags(write=False)
        object.__setattr__(self, "influence", r)

    def load(self, system: LinearSystem) -> HarmonicForce | Table | TableRate:
        """The equivalent load ``-M r a_g(t)`` [N] on ``system``, of the ground's kind."""
        if system.n_dof != self.influence.size:
            raise ValueError(
                f"`influence` must have {system.n_dof} entries, one per DOF; "
                f"got {self.influence.size}"
            )
        mass = -(system.M @ self.influence)
        ground = self.ground_acceleration
        if isinstance(ground, HarmonicForce):
            return HarmonicForce(mass * ground.amplitude[0], ground.omega, ground.phase)
        if isinstance(ground, TableRate):
            record = ground.table
            scaled = Table(record.time, np.outer(record.values[:, 0], mass))
            return TableRate(scaled, ground.order, ground.held)
        return Table(ground.time, np.outer(ground.values[:, 0], mass))

    def acceleration(self, t: np.ndarray) -> np.ndarray:
        """``a_g`` [m/s^2] at times ``t`` of shape (k,): shape (k,)."""
        return self.ground_acceleration(np.asarray(t, dtype=float))[:, 0]


def transmissibility(
    influence: np.ndarray, omega: np.ndarray, response: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``(|x_abs / y|, |z / y|)`` of a harmonic ground displacement ``y``, per DOF.

    Parameters
    ----------
    influence : ndarray, shape (n,)
        ``r`` [-].
    omega : ndarray, shape (k,)
        Angular frequencies [rad/s].
    response : ndarray, shape (k, n), complex
        ``Z / a_g``: the steady response [m] to the load ``-M r`` (a unit ground
        acceleration [m/s^2]), as a sweep computes it.

    Returns
    -------
    transmissibility, relative : ndarray, shape (k, n)
        With ``a_g = -omega^2 y``: ``z / y = -omega^2 Z / a_g`` and ``x_abs / y = r + z / y``.
    """
    z_over_y = -(np.asarray(omega, dtype=float)[:, None] ** 2) * response
    return np.abs(np.asarray(influence)[None, :] + z_over_y), np.abs(z_over_y)


def absolute_acceleration(
    system: LinearSystem, z: np.ndarray, v: np.ndarray, applied: np.ndarray | None = None
) -> np.ndarray:
    """``a_abs = M^-1 (f - C v - K z)`` [m/s^2] of relative states of a base-excited run.

    Parameters
    ----------
    system : LinearSystem
    z, v : ndarray, shape (..., n)
        Displacement [m] and velocity [m/s] relative to the ground.
    applied : ndarray, shape (..., n), optional
        The forces ``f`` [N] applied beside the ground's motion (``forcing:``), at the same
        times; default none.

    Returns
    -------
    ndarray, shape (..., n)
    """
    z, v = np.asarray(z, dtype=float), np.asarray(v, dtype=float)
    n = system.n_dof
    rhs = z @ system.K.T + v @ system.C.T
    if applied is not None:
        rhs = rhs - np.broadcast_to(applied, rhs.shape)
    return -np.linalg.solve(system.M, rhs.reshape(-1, n).T).T.reshape(z.shape)
