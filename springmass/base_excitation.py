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

from .loads import Load, Table, TableRate
from .system import HarmonicForce, LinearSystem, real_array


@dataclass(frozen=True, eq=False)
class BaseExcitation:
    """A ground acceleration applied through an influence vector.

    Parameters
    ----------
    influence : array_like, shape (n,)
        ``r``: the displacement of each DOF when the ground moves rigidly by 1 m [-].
    ground_acceleration : HarmonicForce or Load
        ``a_g(t)`` [m/s^2] as a load of one DOF: a harmonic, a recorded table, the exact
        derivative of a recorded velocity (or second derivative of a displacement), or any
        load shape of :mod:`springmass.loads` (a step, ramp, pulse, impulse, chirp).
    """

    influence: np.ndarray
    ground_acceleration: HarmonicForce | Load

    def __post_init__(self):
        r = np.atleast_1d(real_array("influence", self.influence))
        if r.ndim != 1 or not np.all(np.isfinite(r)):
            raise ValueError("`influence` must be a finite vector of shape (n,)")
        ground = self.ground_acceleration
        if not isinstance(ground, (HarmonicForce, Load)):
            raise ValueError(
                "`ground_acceleration` must be a HarmonicForce or a Load; "
                f"got {type(ground).__name__}"
            )
        size = ground.amplitude.size if isinstance(ground, HarmonicForce) else ground.n_dof
        if size != 1:
            raise ValueError(f"`ground_acceleration` must have one component; got {size}")
        r.setflags(write=False)
        object.__setattr__(self, "influence", r)

    def load(self, system: LinearSystem) -> HarmonicForce | Load:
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
        return ground.along(mass)

    def acceleration(self, t: np.ndarray) -> np.ndarray:
        """``a_g`` [m/s^2] at times ``t`` of shape (k,): shape (k,)."""
        return self.ground_acceleration(np.asarray(t, dtype=float))[:, 0]

    def displacement(self, t: np.ndarray) -> np.ndarray:
        """The ground's displacement ``y`` [m] at times ``t`` >= 0 of shape (k,): shape (k,).

        A harmonic ``a_g = A cos(omega t + phase)`` moves the ground by ``-a_g / omega^2``
        (about its mean; ``A t^2 cos(phase) / 2`` from rest when ``omega = 0``). A
        displacement record is ``y`` itself; a velocity record is integrated once and an
        acceleration table twice, exactly (a record is piecewise linear, zero outside its
        samples unless held), from ``y = 0`` at ``t = 0``: a record that ends with a
        velocity drifts on.
        """
        t = np.asarray(t, dtype=float)
        ground = self.ground_acceleration
        if isinstance(ground, HarmonicForce):
            if ground.omega > 0:
                return -self.acceleration(t) / ground.omega**2
            return 0.5 * ground.amplitude[0] * np.cos(ground.phase) * t**2
        if isinstance(ground, TableRate):
            time, g, held = ground.table.time, ground.table.values[:, 0], ground.held
            if ground.order == 2:  # a displacement record: the ground's own motion
                return np.interp(t, time, g, left=0.0, right=g[-1] if held else 0.0)
            return _integral(time, g, t, held) - _integral(time, g, np.zeros(1), held)
        if not isinstance(ground, Table):  # a load shape: integrated on samples, to draw
            return _sampled_displacement(ground, t)
        time, a = ground.time, ground.values[:, 0]
        y = _integral(time, a, t, twice=True)
        return y - _integral(time, a, np.zeros(1), twice=True) - _integral(time, a, 0.0) * t


def _integral(time: np.ndarray, g: np.ndarray, t, held: bool = False, twice: bool = False):
    """The exact integral (``twice``: double integral) from before ``time[0]`` to ``t`` of
    the piecewise-linear ``g``: zero before ``time[0]``, after ``time[-1]`` zero, or
    ``g[-1]`` when ``held`` (not with ``twice``)."""
    t = np.asarray(t, dtype=float)
    h = np.diff(time)
    v = np.concatenate([[0.0], np.cumsum(h * (g[:-1] + g[1:]) / 2)])
    i = np.clip(np.searchsorted(time, t, side="right") - 1, 0, time.size - 2)
    tau = t - time[i]
    slope = (g[i + 1] - g[i]) / h[i]
    if twice:
        y = np.concatenate([[0.0], np.cumsum(h * v[:-1] + h**2 * (2 * g[:-1] + g[1:]) / 6)])
        inside = y[i] + v[i] * tau + g[i] * tau**2 / 2 + slope * tau**3 / 6
        after = y[-1] + v[-1] * (t - time[-1])
    else:
        inside = v[i] + g[i] * tau + slope * tau**2 / 2
        after = v[-1] + (g[-1] * (t - time[-1]) if held else 0.0)
    return np.where(t >= time[-1], after, np.where(t < time[0], 0.0, inside))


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


#: Samples of a shaped ground acceleration integrated for its displacement (a drawing's).
DISPLACEMENT_SAMPLES = 20_001


def _sampled_displacement(ground: Load, t: np.ndarray) -> np.ndarray:
    """``y`` [m] at ``t`` of a ground acceleration load with no closed integral here (a step,
    ramp, pulse, impulse, chirp): its samples and breakpoints integrated twice by the
    trapezoid rule from rest at ``t = 0``, impulses as velocity jumps. Accurate to the
    drawing (``animate``), not a result: the run itself solves the load exactly."""
    from scipy.integrate import cumulative_trapezoid

    end = float(np.max(t)) if np.size(t) else 0.0
    if end <= 0.0:
        return np.zeros(np.shape(t))
    points = ground.breakpoints()
    grid = np.unique(
        np.concatenate(
            [np.linspace(0.0, end, DISPLACEMENT_SAMPLES), points[(points > 0) & (points < end)]]
        )
    )
    v = cumulative_trapezoid(ground(grid)[:, 0], grid, initial=0.0)
    for at, magnitude in ground.impulses():
        if 0.0 <= at <= end:
            v = v + float(magnitude[0]) * (grid >= at)
    y = cumulative_trapezoid(v, grid, initial=0.0)
    return np.interp(t, grid, y)
