"""The modes of a linear system: frequencies, shapes, damping ratios, eigenvalues."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class ModalResult:
    """Modes of a :class:`~springmass.system.LinearSystem`.

    Attributes
    ----------
    natural_frequencies : ndarray, shape (n,)
        Undamped natural frequencies ``omega_n`` [rad/s], ascending (0 for a rigid-body mode).
    mode_shapes : ndarray, shape (n, n)
        Mass-normalised undamped mode shapes as columns (``Phi.T @ M @ Phi = I``), each
        signed so that its largest-magnitude entry is positive.
    damping_ratios : ndarray, shape (n,)
        Damping ratio ``zeta`` of each mode; ``nan`` for a rigid-body mode.
    eigenvalues : ndarray, shape (n, 2), complex
        The two state-space eigenvalues ``s`` [1/s] of each mode (``s = -zeta omega_n +/-
        omega_n sqrt(zeta^2 - 1)``); for non-proportional damping these come from the
        eigenvalues of the ``2n x 2n`` state matrix.
    damped_frequencies : ndarray, shape (n,)
        ``omega_d = |Im s|`` [rad/s]; 0 for modes at or beyond critical damping.
    proportional : bool
        Whether the undamped modes diagonalise ``C`` (classical, proportional damping).
    regimes : tuple of str
        Per mode, one of :data:`springmass.modal.REGIMES`.
    """

    natural_frequencies: np.ndarray
    mode_shapes: np.ndarray
    damping_ratios: np.ndarray
    eigenvalues: np.ndarray
    damped_frequencies: np.ndarray
    proportional: bool
    regimes: tuple[str, ...]

    @property
    def regime(self) -> str:
        """The common regime of all modes, or ``"mixed"`` when they differ."""
        return self.regimes[0] if len(set(self.regimes)) == 1 else "mixed"

    @property
    def lowest_frequency(self) -> float:
        """The lowest non-zero natural frequency [rad/s], or 0 when every mode is rigid."""
        positive = self.natural_frequencies[self.natural_frequencies > 0]
        return float(positive[0]) if positive.size else 0.0
