"""Damping matrices built from the mass and stiffness: Rayleigh and modal damping.

A module of its own above :mod:`springmass.system` and :mod:`springmass.modal`: modal
damping needs the undamped modes, and the system needs no damping builder, so neither of
those two imports the other's way back. Part of the pure core: numpy only, no I/O.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .modal import undamped_modes
from .system import as_matrix, check_definite, real_array, real_number

__all__ = ["modal_damping", "rayleigh_damping"]


def _mass_and_stiffness(M, K) -> tuple[np.ndarray, np.ndarray]:
    M, K = as_matrix("M", M), as_matrix("K", K)
    if M.shape != K.shape:
        raise ValueError(f"`M` and `K` must have the same size; got {M.shape} and {K.shape}")
    return M, K


def rayleigh_damping(M: ArrayLike, K: ArrayLike, alpha: float, beta: float) -> np.ndarray:
    """Rayleigh (proportional) damping ``C = alpha M + beta K``; alpha [1/s], beta [s].

    ``alpha`` and ``beta`` must be finite and >= 0 (a negative one feeds energy in).
    """
    for name, value in (("alpha", alpha), ("beta", beta)):
        if real_number(name, value) < 0:
            raise ValueError(f"`{name}` must be >= 0; got {value}")
    M, K = _mass_and_stiffness(M, K)
    return float(alpha) * M + float(beta) * K


def modal_damping(M: ArrayLike, K: ArrayLike, ratios: ArrayLike) -> np.ndarray:
    """The damping matrix that gives mode ``i`` the damping ratio ``ratios[i]``.

    ``C = M Phi diag(2 zeta_i omega_i) Phi^T M`` with mass-normalised undamped modes
    ``Phi`` (lowest frequency first). ``ratios`` is one value for every mode or one per mode.
    """
    M, K = _mass_and_stiffness(M, K)
    check_definite("M", M, positive=True)
    check_definite("K", K, positive=False)
    zeta = np.atleast_1d(real_array("ratios", ratios))
    if zeta.ndim != 1 or zeta.size not in (1, M.shape[0]):
        raise ValueError(
            f"`ratios` must be one value or one per mode ({M.shape[0]}); got shape {zeta.shape}"
        )
    if not np.all(np.isfinite(zeta) & (zeta >= 0)):
        raise ValueError(f"`ratios` must be finite and >= 0; got {zeta.tolist()}")
    lam, phi = undamped_modes(K, M)
    omega = np.sqrt(np.clip(lam, 0.0, None))
    zeta = np.broadcast_to(zeta, omega.shape)
    MPhi = M @ phi
    return MPhi @ np.diag(2.0 * zeta * omega) @ MPhi.T
