"""The time simulation of a model above the dense limit: states at its output DOFs only."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..system import HarmonicForce
from .modes import ModalResult


@dataclass(frozen=True, eq=False)
class ModalRun:
    """A run by superposition of the lowest ``k`` modes of an ``n``-DOF model, each mode
    solved exactly, from rest; there is no full-model reference, so the error stated is the
    truncation's (:attr:`truncation`).

    Attributes
    ----------
    force : HarmonicForce
    modes : ModalResult
        The model's reported modes (``modes.csv``).
    integrator : str
        What produced the states (``modal superposition of k of n modes (exact per mode)``).
    step : float
        Output step [s].
    t : ndarray, shape (p,)
        Output times ``t_j = j * step`` [s].
    x, v : ndarray, shape (p, d)
        Displacement [m] and velocity [m/s] at the ``d`` output :attr:`dofs`.
    dofs : ndarray of int, shape (d,)
        The output DOFs, from 0, ascending.
    n_dof : int
        ``n``, the model's DOF.
    truncation : dict
        ``modes``, ``static_compliance_captured``, ``static_residual`` (at the output DOFs)
        and ``highest_mode_frequency`` [rad/s]
        (:meth:`~springmass.modal_basis.ModalBasis.static_capture`).
    warnings : tuple of str
    """

    force: HarmonicForce
    modes: ModalResult
    integrator: str
    step: float
    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    dofs: np.ndarray
    n_dof: int
    truncation: dict
    warnings: tuple[str, ...] = field(default=())

    @property
    def steps(self) -> int:
        """Number of steps from the first output time to the last."""
        return self.t.size - 1
