"""The real functions of the response whose roots and minima locate peaks and notches."""

from __future__ import annotations

import numpy as np

_PEAK, _NOTCH, _LEVEL, _ZERO = range(4)


class _Objective:
    """Batched real functions of ``X_j(omega)``, one per task, by task code.

    ``_PEAK``: ``1 / |X_j|^2`` (minimised at a peak; exactly quadratic in ``omega^2`` for one
    DOF, so parabolic steps converge at once); ``_NOTCH``: ``|X_j|^2``;
    ``_LEVEL``: ``|X_j|^2 - level^2``; ``_ZERO``: ``Re(X_j rot)``, where
    ``rot`` turns the load's phase to 0 (the response is then real for ``C = 0``).
    """

    def __init__(self, engine, rot, dofs, codes, scale):
        self.engine, self.rot = engine, rot
        self.dofs = np.asarray(dofs, dtype=int)
        self.codes = np.asarray(codes, dtype=int)
        self.scale = np.asarray(scale, dtype=float)

    def __call__(self, omega: np.ndarray, tasks: np.ndarray | None = None) -> np.ndarray:
        """Values at ``omega[i]`` for task ``tasks[i]`` (all tasks when ``tasks`` is None)."""
        if tasks is None:
            tasks = np.arange(self.dofs.size)
        x = self.engine.entries(omega, self.dofs[tasks])
        codes, scale = self.codes[tasks], self.scale[tasks]
        with np.errstate(all="ignore"):
            a2 = x.real**2 + x.imag**2
            re = (x * self.rot).real
            value = np.select(
                [codes == _PEAK, codes == _NOTCH, codes == _LEVEL],
                [1.0 / a2, a2, a2 - scale**2],
                default=re,
            )
        return np.where(np.isfinite(x), value, np.inf)  # a singular point is never a best
