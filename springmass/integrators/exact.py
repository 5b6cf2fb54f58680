"""The exact solution of a linear system under harmonic forcing, by the matrix exponential.

The augmented state ``Y = [x, v, cos wt, sin wt]`` obeys the autonomous linear equation
``Y' = G Y`` with

    G = [[A, B [Fc, Fs]],
         [0, [[0, -w], [w, 0]]]],

so ``Y(t) = expm(t G) Y(0)`` exactly, for every damping (a repeated root at critical
damping is a Jordan block, which ``expm`` handles) and at resonance (the ``t sin t`` growth
is the Jordan block formed by ``A`` and the forcing block sharing the eigenvalues ``+/- iw``).
"""

from __future__ import annotations

import numpy as np

from ..system import HarmonicForce, LinearSystem
from .expm import expm
from .fixed_step import doubling_rounds, propagate


def generator(system: LinearSystem, force: HarmonicForce | None) -> np.ndarray:
    """The matrix ``G`` with ``Y' = G Y`` [1/s]: ``A`` (2n, 2n) when free, else augmented."""
    n2 = 2 * system.n_dof
    A, B = system.state_matrices()
    if force is None:
        return A
    G = np.zeros((n2 + 2, n2 + 2))
    G[:n2, :n2] = A
    G[:n2, n2:] = B @ force.quadrature
    G[n2, n2 + 1] = -force.omega
    G[n2 + 1, n2] = force.omega
    return G


def exact_trajectory(
    system: LinearSystem, force: HarmonicForce | None, Y0: np.ndarray, h: float, n_steps: int
) -> np.ndarray:
    """``Y(t_k)`` at ``t_k = k h``, shape (d, n_steps + 1, m), for ``Y0`` of shape (d, m).

    ``Y`` is as in :func:`generator` (``d = 2n`` free, ``2n + 2`` forced). Each doubling block
    uses ``expm(2^j h G)`` computed directly (one batched call), so no power of the one-step
    map is formed by repeated squaring and the error stays at rounding level.
    """
    G = generator(system, force)
    scales = h * 2.0 ** np.arange(doubling_rounds(n_steps))
    powers = expm(scales[:, None, None] * G)
    return propagate(powers[0], Y0, n_steps, powers=powers)
