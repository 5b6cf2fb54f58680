"""The frequency sweep of a sparse model at its output DOFs, with its resonances.

The response comes from one sparse LU per frequency (:func:`.sparse_direct.direct_sweep`,
exact) or from mode superposition over the lowest ``k`` modes
(:func:`.modal_superposition.modal_sweep`, its truncation error stated), and is kept at the
output DOFs only: memory is ``frequencies x outputs``, never ``n x frequencies``.

Resonances are the local maxima of ``|X_j|`` on the grid, refined on the method's own
response (:func:`.finders.brent_minimum`, one evaluation of ``X_j`` at a frequency each:
``k`` modes for ``modal``, one sparse LU for ``direct``), with the half-power bandwidth
from the roots of ``|X_j| - peak / sqrt(2)`` (:func:`.finders.illinois_root`) as in the dense
engine: the highest :data:`MAX_REFINED_PEAKS` (``direct``: at most ``points / 25``, so that
the refinement's LUs stay within twice the sweep's), the others at their grid values, the
counts in ``truncation``. One resonance per mode (damped peak frequency, Q, the DOF where
it is largest) comes from the modal terms of the modes known
(:func:`.mode_peaks.mode_resonances`).
Antiresonances are the dense engine's only.

Pure core: numpy/scipy only.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from ..modal_basis import ModalBasis
from ..results import ModalResult
from ..results.sweep import FrequencySweep, Resonance
from ..sparse_system import SparseSystem
from .finders import brent_minimum, illinois_root
from .modal_superposition import modal_sweep
from .mode_peaks import mode_resonances
from .modes import mode_groups
from .sparse_direct import direct_sweep

#: Most grid peaks refined per sweep, the highest first (each costs ~50 evaluations of the
#: response); the others are reported at their grid values, without Q.
MAX_REFINED_PEAKS = 200


def _modal_point(basis: ModalBasis, F: np.ndarray):
    """``X_{dof_i}(w_i)`` of the superposed modes, for tasks ``(w (t,), dof (t,))``."""
    g = basis.shapes.T @ F
    c_r = basis.reduced_damping()
    proportional = basis.modes.proportional or not basis.system.damped

    def point(w: np.ndarray, dofs: np.ndarray) -> np.ndarray:
        if proportional:
            q = g / (basis.lam[None, :] - w[:, None] ** 2 + 1j * w[:, None] * np.diag(c_r))
        else:
            k = basis.k
            Z = np.diag(basis.lam)[None] - (w**2)[:, None, None] * np.eye(k)[None]
            Z = Z + 1j * w[:, None, None] * c_r[None]
            rhs = np.broadcast_to(g.astype(complex), (w.size, k))[..., None]
            q = np.linalg.solve(Z, rhs)[..., 0]
        return np.einsum("tk,tk->t", q, basis.shapes[dofs])

    return point


def _direct_point(system: SparseSystem, F: np.ndarray):
    """``X_{dof_i}(w_i)`` by one sparse LU per distinct frequency."""
    rhs = F.astype(complex)

    def point(w: np.ndarray, dofs: np.ndarray) -> np.ndarray:
        out = np.empty(w.size, dtype=complex)
        for value in np.unique(w):
            at = np.flatnonzero(w == value)
            Z = sp.csc_matrix(system.K - value * value * system.M + 1j * value * system.C)
            try:
                x = splu(Z, permc_spec="MMD_AT_PLUS_A").solve(rhs)
            except RuntimeError:  # exactly singular: a pole
                x = np.full(F.size, np.inf + 0j)
            out[at] = x[dofs[at]]
        return out

    return point


def _peaks(w, amplitude, columns, point, ref: float, most: int):
    """``(resonances, refined)``: every interior grid maximum of the response's ``columns``
    (model DOFs from 0), the ``most`` highest refined on ``point`` (with Q), the rest at
    their grid values (no Q); ``refined`` is how many were."""
    tasks = []  # (column, grid index) of each interior local maximum
    for c in range(amplitude.shape[1]):
        a = amplitude[:, c]
        top = np.flatnonzero((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:])) + 1
        tasks += [(c, int(i)) for i in top]
    if not tasks:
        return (), 0
    by_height = sorted(range(len(tasks)), key=lambda t: -amplitude[tasks[t][1], tasks[t][0]])
    refine = np.zeros(len(tasks), dtype=bool)
    refine[by_height[:most]] = True
    col = np.array([c for c, _ in tasks])
    at = np.array([i for _, i in tasks])
    dofs = columns[col]
    omega, peak = w[at].astype(float), amplitude[at, col].astype(float)
    refine &= np.isfinite(peak)
    i = np.flatnonzero(refine)
    if i.size:

        def minus(u, idx=None):
            idx = i if idx is None else i[idx]
            return -np.abs(point(u, dofs[idx]))

        best, value = brent_minimum(minus, w[at[i] - 1], w[at[i] + 1], w[at[i]])
        omega[i], peak[i] = best, -value
    out = []
    for t, (c, g) in enumerate(tasks):
        bandwidth = None
        if refine[t]:
            bandwidth = _bandwidth(w, amplitude[:, c], g, omega[t], peak[t], dofs[t], point)
        out.append(
            Resonance(
                dof=int(dofs[t]) + 1,
                omega=float(omega[t]),
                ratio=float(omega[t]) / ref,
                amplitude=float(peak[t]),
                bandwidth=bandwidth,
                q=None if bandwidth is None else float(omega[t]) / bandwidth,
            )
        )
    return tuple(sorted(out, key=lambda r: (r.dof, r.omega))), int(i.size)


def _bandwidth(w, a, g: int, w_peak: float, peak: float, dof: int, point) -> float | None:
    """The half-power bandwidth [rad/s] of the peak at grid index ``g``; ``None`` when the
    curve does not fall to ``peak / sqrt(2)`` on both sides before rising again."""
    if not math.isfinite(peak) or peak <= 0:
        return None
    level = peak / math.sqrt(2.0)
    sides = []
    for step in (-1, 1):
        j = g
        while 0 <= j + step < a.size and a[j + step] <= a[j] and a[j + step] >= level:
            j += step
        k = j + step
        if not (0 <= k < a.size) or a[k] >= level:
            return None
        inner = w_peak if j == g else w[j]
        lo, hi = (w[k], inner) if step < 0 else (inner, w[k])
        root = illinois_root(
            lambda u, idx=None: np.abs(point(np.atleast_1d(u), np.array([dof]))) - level,
            [lo],
            [hi],
        )
        sides.append(float(root[0]))
    return sides[1] - sides[0]


def sparse_mode_resonances(
    system: SparseSystem, modes: ModalResult, F: np.ndarray, ref: float, force_power: int = 0
):
    """One :class:`~springmass.results.ModeResonance` per known mode (of ``modes``, the
    lowest ``k``) under ``F`` (n,)."""
    w, phi = modes.natural_frequencies, modes.mode_shapes
    c_max = float(np.max(np.abs(system.C.data), initial=0.0))
    lowest = float(w[w > 0][0]) if np.any(w > 0) else 0.0
    groups = mode_groups(w, phi, system.C @ phi, c_max, F, lowest, bool(w[0] == 0.0))
    return mode_resonances(groups, ref, force_power)


def sparse_sweep(
    system: SparseSystem,
    force: np.ndarray,
    omega: np.ndarray,
    reference: float,
    modes: ModalResult,
    dofs: np.ndarray,
    basis: ModalBasis | None = None,
) -> FrequencySweep:
    """The response to ``force`` (n,) [N] over ``omega`` (p,) [rad/s] at ``dofs`` (from 0,
    ascending) by mode superposition of ``basis`` (``method: modal``) or, without one, by
    one sparse LU per frequency (``method: direct``), with its resonances.

    Parameters
    ----------
    modes : ModalResult
        The lowest modes known (``basis.modes`` for ``modal``): the sweep's
        ``mode_resonances``.

    Returns
    -------
    FrequencySweep
        ``response`` of shape (p, d) with ``columns`` and ``dofs`` the output DOFs (from 1)
        and ``truncation`` the method's statement (:meth:`ModalSweep.truncation`).

    Raises
    ------
    ValueError
        As :func:`.sparse_direct.direct_sweep` and :func:`.modal_superposition.modal_sweep`.
    """
    F = np.asarray(force, dtype=float)
    w = np.asarray(omega, dtype=float)
    d = np.asarray(dofs, dtype=int)
    if basis is None:
        result, point = direct_sweep(system, F, w, d), _direct_point(system, F)
    else:
        result, point = modal_sweep(basis, F, w, d), _modal_point(basis, F)
    response = result.response
    # the refinement's cost is bounded by the sweep's own: ~50 evaluations a peak, each one
    # sparse LU for direct (at most points / 25 peaks), one k-mode sum for modal
    most = MAX_REFINED_PEAKS if basis is not None else min(MAX_REFINED_PEAKS, w.size // 25)
    resonances, refined = _peaks(w, np.abs(response), d, point, reference, most)
    numbers = tuple(int(j) + 1 for j in d)
    return FrequencySweep(
        omega=w,
        ratio=w / reference,
        reference=reference,
        response=response,
        resonances=resonances,
        force=F,
        dofs=numbers,
        mode_resonances=sparse_mode_resonances(system, modes, F, reference),
        columns=numbers,
        truncation={
            **result.truncation(),
            "peaks_on_grid": len(resonances),
            "peaks_refined": refined,
        },
    )
