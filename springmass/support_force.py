"""The force a system's supports carry: what a machine on isolators puts into the floor.

The supports of one DOF or of a chain are its walls, joined to the masses by springs
``k_g`` and dashpots ``c_g`` (the first element, and the last of a chain with two walls).
In the steady state of a harmonic load the force they carry is

    F_T(omega) = sum_j (k_gj + i omega c_gj) X_j(omega),

and the force transmissibility is ``|F_T| / |sum_j F_j|``: 1 for a static load, below 1
only where the mounts isolate (above ``sqrt(2) omega_n`` for one DOF, whatever its damping:
``T = sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2)``, the ground motion's
transmissibility too). A matrix system says nothing of where its supports are, so it has
none here.

Pure core: numpy and scipy.
"""

from __future__ import annotations

import numpy as np
import scipy.optimize

from .frequency import frequency_response
from .results.sweep import SupportForce
from .system import LinearSystem


def support_elements(system: LinearSystem) -> tuple[np.ndarray, np.ndarray] | None:
    """``(k_g, c_g)``, each shape (n,) [N/m, N s/m]: the spring and dashpot joining each
    DOF to a wall; ``None`` for a matrix system (not one DOF, not a chain)."""
    n = system.n_dof
    chain = system.elements
    k_g, c_g = np.zeros(n), np.zeros(n)
    if chain is not None:
        k_g[0], c_g[0] = chain.springs[0], chain.dampers[0]
        if chain.springs.size == n + 1:
            k_g[-1] += chain.springs[-1]
            c_g[-1] += chain.dampers[-1]
        return k_g, c_g
    if n == 1:
        return system.K[0], system.C[0]
    return None


def transmitted_force(system: LinearSystem, omega: np.ndarray, response: np.ndarray) -> np.ndarray:
    """``F_T``, shape (k,), complex [N]: the force the supports carry in the steady state.

    Parameters
    ----------
    system : LinearSystem
        One DOF or a chain (see :func:`support_elements`).
    omega : ndarray, shape (k,)
        Angular frequencies [rad/s].
    response : ndarray, shape (k, n), complex
        Steady complex amplitudes ``X`` [m] at ``omega``.
    """
    elements = support_elements(system)
    if elements is None:
        raise ValueError("`system` must be one DOF or a chain: a matrix system has no walls")
    k_g, c_g = elements
    omega = np.asarray(omega, dtype=float)
    return response @ k_g + 1j * omega * (response @ c_g)


def support_force(
    system: LinearSystem, force: np.ndarray, omega: np.ndarray, force_power: int = 0
) -> SupportForce:
    """The :class:`SupportForce` of a sweep of ``force omega^p`` over ``omega`` (k,).

    Parameters
    ----------
    system : LinearSystem
        One DOF or a chain.
    force : ndarray, shape (n,)
        Force phasor ``F`` [N s^p], its components along the line of the springs; its sum
        must not be zero.
    omega : ndarray, shape (k,)
        Increasing angular frequencies [rad/s].
    force_power : int
        ``p``: 2 for a rotating unbalance (``F = m_e`` [kg m]), else 0.
    """
    F = np.asarray(force, dtype=complex)
    net = abs(complex(np.sum(F)))
    if net == 0.0:
        raise ValueError("`force` must have a non-zero sum: the transmissibility divides by it")
    omega = np.asarray(omega, dtype=float)

    def ratio(w: np.ndarray) -> np.ndarray:
        # of the unit load: |F_T| / |sum F| does not depend on the force's growth omega^p
        x = frequency_response(system, F, w)
        pole = ~np.all(np.isfinite(x), axis=1)  # an undamped natural frequency: inf
        with np.errstate(invalid="ignore"):
            t = np.abs(transmitted_force(system, w, np.where(pole[:, None], 0.0, x))) / net
        return np.where(pole, np.inf, t)

    transmissibility = ratio(omega)
    magnitude = transmissibility * net * omega**force_power
    above = transmissibility >= 1.0
    change = np.flatnonzero(above[1:] != above[:-1])
    crossings = np.array(
        [
            scipy.optimize.brentq(
                lambda w: ratio(np.array([w]))[0] - 1.0,
                omega[i],
                omega[i + 1],
                xtol=1e-300,
                rtol=4 * np.finfo(float).eps,
            )
            for i in change
        ]
    )
    isolation = None
    if omega.size and not above[-1]:
        isolation = float(crossings[-1]) if crossings.size else float(omega[0])
    return SupportForce(magnitude, transmissibility, crossings, isolation)
