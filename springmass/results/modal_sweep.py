"""The result of a sweep of a large model at chosen DOFs (sparse direct or modal)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class ModalSweep:
    """A frequency response at chosen DOFs, with what its method leaves out.

    Attributes
    ----------
    omega : ndarray, shape (p,)
        Angular frequencies [rad/s].
    dofs : ndarray of int, shape (d,)
        Output DOFs, from 0.
    response : ndarray, shape (p, d), complex
        Complex amplitudes ``X`` [m], axis order ``[frequency, dof]``.
    method : str
        ``"modal"`` (superposition of ``modes`` modes) or ``"direct"`` (sparse LU).
    modes : int
        Modes superposed (0 for ``"direct"``).
    static_captured : float
        Fraction of the load's static compliance the modes carry (1 for ``"direct"``).
    static_residual : float
        Relative static error at the output DOFs (0 for ``"direct"``).
    highest_mode : float
        Natural frequency of the highest mode kept [rad/s] (``inf`` for ``"direct"``).
    """

    omega: np.ndarray
    dofs: np.ndarray
    response: np.ndarray
    method: str
    modes: int = 0
    static_captured: float = 1.0
    static_residual: float = 0.0
    highest_mode: float = float("inf")

    def truncation(self) -> dict:
        """The truncation error as ``summary.json`` states it (plain floats and ints)."""
        return {
            "method": self.method,
            "modes": self.modes,
            "static_compliance_captured": self.static_captured,
            "static_residual": self.static_residual,
            "highest_mode_frequency": self.highest_mode,
            "sweep_above_highest_mode": bool(self.omega[-1] > self.highest_mode),
        }
