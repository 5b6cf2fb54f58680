"""A truncated modal basis of a large model: the lowest ``k`` modes and the shifted factor.

Mode superposition (:mod:`springmass.frequency.modal_superposition`,
:mod:`springmass.modal_simulation`) works in the coordinates ``x = Phi q`` of the lowest
``k`` mass-normalised modes, where the model is the ``k``-DOF system ``q'' + C_r q' +
Lambda q = Phi^T f`` with ``C_r = Phi^T C Phi`` (diagonal for proportional damping: ``k``
independent 1-DOF oscillators). The shifted factor of ``K - sigma M`` that found the modes
also gives the static response, against which the truncation is measured.

Pure core: numpy/scipy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .results.modes import ModalResult
from .sparse_modal import as_sparse_system, modal_result, undamped_lowest
from .sparse_system import SparseSystem
from .system import LinearSystem


@dataclass(frozen=True, eq=False)
class ModalBasis:
    """The lowest ``k`` modes of an ``n``-DOF system, ready for superposition.

    Attributes
    ----------
    system : SparseSystem
    modes : ModalResult
        ``k`` modes; ``mode_shapes`` has shape (n, k) [kg^-1/2].
    lam : ndarray, shape (k,)
        ``omega_n^2`` [rad^2/s^2] as the eigensolver gave them (not clipped at 0).
    sigma : float
        The eigensolver's shift [rad^2/s^2], slightly below 0.
    factor : SuperLU or None
        ``K - sigma M`` factored: the static response ``(K - sigma M)^-1 F``. A pickled
        basis (sent to a worker process) leaves it behind; it is factored again when
        needed (:func:`~springmass.sparse_modal.shifted_factor` gives the same shift).
    """

    system: SparseSystem
    modes: ModalResult
    lam: np.ndarray
    sigma: float
    factor: object

    def __getstate__(self) -> dict:
        return {**self.__dict__, "factor": None}  # SuperLU does not pickle

    @property
    def k(self) -> int:
        """Number of modes kept."""
        return self.lam.size

    @property
    def shapes(self) -> np.ndarray:
        """``Phi``, shape (n, k) [kg^-1/2]."""
        return self.modes.mode_shapes

    def reduced_damping(self) -> np.ndarray:
        """``C_r = Phi^T C Phi``, shape (k, k) [1/s], symmetrised."""
        phi = self.shapes
        c = phi.T @ (self.system.C @ phi)
        return 0.5 * (c + c.T)

    def static_capture(self, F: np.ndarray, dofs: np.ndarray) -> tuple[float, float]:
        """How much of the static response to ``F`` (n,) [N] the ``k`` modes hold, at
        ``omega^2 = sigma`` (0 to within the shift, defined with rigid-body modes too).

        Returns
        -------
        captured : float
            ``sum_i (phi_i^T F)^2 / (lambda_i - sigma)`` over ``F^T (K - sigma M)^-1 F``: the
            fraction of the load's static compliance (work) the modes carry, in [0, 1].
        residual : float
            ``max|x_s - x_k|`` over ``max|x_s|`` at the output ``dofs``: the relative static
            error of the truncated superposition (``x_s`` full, ``x_k`` from the modes).
        """
        F = np.asarray(F, dtype=float)
        factor = self.factor
        if factor is None:
            from .sparse_modal import shifted_factor

            factor = shifted_factor(self.system)[1]
        full = factor.solve(F)
        g = self.shapes.T @ F
        modal_weights = g / (self.lam - self.sigma)
        work = float(F @ full)
        captured = float(g @ modal_weights) / work if work > 0 else 1.0
        x_k = self.shapes[dofs] @ modal_weights
        top = float(np.max(np.abs(full[dofs]), initial=0.0))
        residual = float(np.max(np.abs(full[dofs] - x_k), initial=0.0)) / top if top > 0 else 0.0
        return captured, residual


def modal_basis(system: SparseSystem | LinearSystem, k: int) -> ModalBasis:
    """The lowest ``k`` modes of ``system`` (see :func:`springmass.sparse_modal.lowest_modes`)
    with what superposition needs; ``ValueError`` as that function raises."""
    system = as_sparse_system(system)
    lam, phi, sigma, factor = undamped_lowest(system, k)
    return ModalBasis(system, modal_result(system, lam, phi, sigma), lam, sigma, factor)
