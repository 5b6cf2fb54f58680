"""Frequency response by mode superposition over the lowest ``k`` modes.

``X(omega) = Phi_d (Lambda - omega^2 I + i omega C_r)^-1 Phi^T F`` at the output DOFs ``d``,
with ``C_r = Phi^T C Phi``: a ``k x k`` solve per frequency (elementwise for proportional
damping), so a 100,000-DOF model costs what its ``k`` modes cost. With every mode kept it is
the direct solve, rearranged; with fewer, the truncation error is stated by
:meth:`~springmass.modal_basis.ModalBasis.static_capture` (the fraction of the load's static
compliance the modes carry, and the static error at the output DOFs) and by whether the sweep
reaches above the highest mode kept.

Pure core: numpy only.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..modal_basis import ModalBasis
from ..results.modal_sweep import ModalSweep
from .sparse_direct import output_dofs, sweep_inputs

#: Most complex values a modal sweep holds at once: frequencies x output DOFs, and
#: frequencies x modes x modes for non-proportional damping.
MAX_MODAL_VALUES = 50_000_000


def modal_sweep(
    basis: ModalBasis, force: ArrayLike, omega: ArrayLike, dofs: ArrayLike | None = None
) -> ModalSweep:
    """The response to the force phasor ``force`` (n,) [N] over ``omega`` (p,) [rad/s] at
    ``dofs`` (default every DOF) by superposition of ``basis``'s modes.

    ``ValueError`` naming the parameter for a force of the wrong shape, frequencies that are
    not finite and >= 0, DOFs out of range, or more than :data:`MAX_MODAL_VALUES` values.
    """
    n = basis.system.n_dof
    F, w = sweep_inputs(force, omega, n)
    d = output_dofs(dofs, n)
    k = basis.k
    c_r = basis.reduced_damping()
    proportional = basis.modes.proportional or not basis.system.damped
    size = w.size * max(d.size, 1 if proportional else k * k)
    if size > MAX_MODAL_VALUES:
        raise ValueError(
            f"a modal sweep of {w.size:,} frequencies x {d.size:,} DOF ({k} modes) holds "
            f"{size:,} values, more than the limit of {MAX_MODAL_VALUES:,}"
        )
    g = basis.shapes.T @ F  # modal forces (k,)
    lam = basis.lam
    if proportional:
        denominator = lam[None, :] - w[:, None] ** 2 + 1j * w[:, None] * np.diag(c_r)[None, :]
        q = g[None, :] / denominator  # (p, k)
    else:
        Z = (np.diag(lam)[None] - (w**2)[:, None, None] * np.eye(k)[None]).astype(complex)
        Z = Z + 1j * w[:, None, None] * c_r[None]
        q = np.linalg.solve(Z, np.broadcast_to(g.astype(complex), (w.size, k))[..., None])[..., 0]
    response = q @ basis.shapes[d].T
    captured, residual = basis.static_capture(F, d)
    return ModalSweep(
        omega=w,
        dofs=d,
        response=response,
        method="modal",
        modes=k,
        static_captured=captured,
        static_residual=residual,
        highest_mode=float(basis.modes.natural_frequencies[-1]),
    )
