"""The undamped modes as the frequency analysis needs them: poles, participation, damping."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..modal import DAMPING_FREE_RTOL, RIGID_RTOL, SOFT_RTOL, modes_without_damping
from ..results import ModalResult
from ..system import LinearSystem
from .chain_modes import (
    BLOCKED_SHAPES_DOF,
    chain_eigenpairs,
    chain_eigenvalues,
    chain_mode_shapes,
    soft_eigenvalues,
    tridiagonal_bands,
)

#: Relative size below which a modal residue ``phi_j (phi^T F)`` counts as zero (the DOF does
#: not take part in the mode); whether ``C phi`` is zero is :func:`springmass.modal.damping_free`.
PARTICIPATION_RTOL = 1e-10
#: A mode damped less than this is reported as a pole (``inf``): its peak ``~1/(2 zeta)`` and
#: half-power width ``~zeta omega`` are beyond what double precision resolves near
#: ``omega_n`` (the response is then capped by rounding, not by damping).
UNRESOLVED_ZETA = 1e-11
#: Natural frequencies closer than this (relative) are one repeated frequency.
CLUSTER_RTOL = 1e-9
#: Entries of the ``(n, modes)`` blocks of mode shapes worked on at once.
_BLOCK_ENTRIES = 1 << 20


def chain_floats(chain) -> bool:
    """Whether some stretch of the chain is held by no wall (a rigid-body mode), decided on
    the springs themselves: from ``K``, an eigenvalue below ``16 eps`` of the largest is
    taken for zero (a 1e-3 N/m mount under 1e12 N/m links)."""
    k, n = chain.springs, chain.masses.size
    left, right = k[0] > 0, k.size > n and k[n] > 0
    gaps = int(np.count_nonzero(k[1:n] == 0))  # the chain falls into gaps + 1 stretches
    return not (left or right) if gaps == 0 else gaps > 1 or not (left and right)


def _chain_frequencies(lam: np.ndarray) -> np.ndarray | None:
    """``omega_n`` [rad/s] of a chain's eigenvalues ``lam`` (ascending), or None when a soft
    mode under stiff links needs the inverse problem of
    :func:`~springmass.modal.undamped_modes` for its digits."""
    rigid = np.abs(lam) <= RIGID_RTOL * float(np.max(np.abs(lam)))
    if lam[-1] <= 0 or np.any(~rigid & (lam < SOFT_RTOL * lam[-1])):
        return None
    return np.sqrt(np.where(rigid, 0.0, lam))


def _chain_modes(bands, elements):
    """``(omega_n, modes_of)`` of a chain-like system (its ``M, C, K`` bands, and its
    elements or None), ``modes_of`` as :func:`_grouped` takes it: all at once by
    :func:`chain_eigenpairs`, or above
    :data:`~springmass.frequency.chain_modes.BLOCKED_SHAPES_DOF` a block at a time by
    :func:`chain_mode_shapes`; None as :func:`_chain_frequencies`. A held chain's soft
    modes get their digits from its elements (:func:`soft_eigenvalues`), not from the
    dense inverse problem (``O(n^3)``, and less accurate)."""
    M, C, K = bands
    whole = M.main.size <= BLOCKED_SHAPES_DOF
    lam, phi = chain_eigenpairs(M, K) if whole else (chain_eigenvalues(M, K), None)
    w = _chain_frequencies(lam)
    if w is None and elements is not None and not chain_floats(elements):
        # a held chain's soft modes from its elements: exact to rounding, where the dense
        # inverse problem of a 1 N/m mount under 1e10 N/m links was 1e-6 off
        soft = int(np.count_nonzero(lam < SOFT_RTOL * lam[-1]))
        lam = np.r_[soft_eigenvalues(elements, lam, soft), lam[soft:]]
        w = np.sqrt(lam)
    if w is None:
        return None
    if whole:
        return w, _columns_of(phi, _tridiagonal_product(C, phi))

    def shapes(cols):
        phi = chain_mode_shapes(M, K, lam[cols])
        c_phi = _tridiagonal_product(C, phi)
        return phi, c_phi, np.einsum("ij,ij->j", phi, c_phi)

    return w, shapes


def _columns_of(phi: np.ndarray, c_phi: np.ndarray):
    """``modes_of`` for :func:`_grouped` of the mode shapes ``phi`` and ``C phi`` (n, m)."""
    modal_c = np.einsum("ij,ij->j", phi, c_phi)  # phi_i^T C phi_i = 2 zeta_i omega_i

    def shapes(cols):
        return phi[:, cols], c_phi[:, cols], modal_c[cols]

    return shapes


def _tridiagonal_product(C, phi: np.ndarray) -> np.ndarray:
    """``C @ phi`` for a symmetric tridiagonal ``C`` (its bands), in ``O(n)`` per column."""
    out = C.main[:, None] * phi
    out[:-1] += C.off[:, None] * phi[1:]
    out[1:] += C.off[:, None] * phi[:-1]
    return out


def _damping_free(c_max: float, shapes: np.ndarray, c_shapes: np.ndarray) -> bool:
    """:func:`~springmass.modal.damping_free` with ``max|C|`` and ``C @ shapes`` known."""
    scale = c_max * float(np.max(np.abs(shapes), initial=0.0))
    return bool(np.max(np.abs(c_shapes), initial=0.0) <= DAMPING_FREE_RTOL * scale)


@dataclass(frozen=True, eq=False)
class SweepModes:
    """Undamped natural frequencies grouped by multiplicity, with per-DOF participation."""

    omega: np.ndarray  # (g,) [rad/s], > 0, ascending
    undamped: np.ndarray  # (g,) bool: C phi = 0 (singular there) or zeta < UNRESOLVED_ZETA
    zeta: np.ndarray  # (g,) modal damping ratio estimate phi^T C phi / (2 omega)
    participates: np.ndarray  # (g, n) bool: residue phi_j (phi^T F) non-zero
    multiplicity: np.ndarray  # (g,) int: number of modes in the group
    first: np.ndarray  # (g,) int: index of the group's first mode in the modal analysis
    peak_dof: np.ndarray  # (g,) int: column where the mode's term phi_j (phi^T F) is largest
    lowest: float  # lowest non-zero natural frequency [rad/s]
    highest: float  # highest natural frequency [rad/s]
    rigid: bool  # a rigid-body mode (omega_n = 0): A(0) = K is singular


def sweep_modes(
    system: LinearSystem, force: np.ndarray, modes: ModalResult | None = None
) -> SweepModes:
    """The modes of ``system`` under ``force`` (n,) as the sweep needs them; ``modes``, the
    system's modal analysis when the caller has it, gives the undamped frequencies and
    shapes (which do not depend on ``C``)."""
    # Without them, the undamped copy keeps to the symmetric eigenproblem (no 2n x 2n
    # state-space eigenvalues for non-proportional C).
    bands = tridiagonal_bands(system)
    pairs = _chain_modes(bands, system.elements) if modes is None and bands is not None else None
    if pairs is not None:
        w, shapes = pairs
        lowest = float(w[w > 0][0]) if np.any(w > 0) else 0.0
    else:
        modal = modes_without_damping(system) if modes is None else modes
        w, phi, lowest = modal.natural_frequencies, modal.mode_shapes, modal.lowest_frequency
        c_phi = system.C @ phi if bands is None else _tridiagonal_product(bands[1], phi)
        shapes = _columns_of(phi, c_phi)
    if bands is None:
        c_max = float(np.max(np.abs(system.C)))
    else:
        c_max = float(max(np.max(np.abs(bands[1].main)), np.max(np.abs(bands[1].off))))
    # a chain's own springs say whether a stretch floats: K's rounding can hide a soft
    # mount under stiff links (w[0] == 0) or make one up
    rigid = bool(w[0] == 0.0) if system.elements is None else chain_floats(system.elements)
    return _grouped(w, shapes, system.n_dof, c_max, force, lowest, rigid)


def mode_groups(
    w: np.ndarray,
    phi: np.ndarray,
    c_phi: np.ndarray,
    c_max: float,
    force: np.ndarray,
    lowest: float,
    rigid: bool,
) -> SweepModes:
    """The :class:`SweepModes` of undamped modes ``w`` (m,) [rad/s] ascending with shapes
    ``phi`` (n, m), ``C phi`` (n, m) and ``max|C|`` known (of a dense or a sparse ``C``),
    under ``force`` (n,); ``m`` may be fewer than ``n`` (the lowest modes of a large model)."""
    return _grouped(w, _columns_of(phi, c_phi), phi.shape[0], c_max, force, lowest, rigid)


def _grouped(w, modes_of, n, c_max, force, lowest, rigid) -> SweepModes:
    """:func:`mode_groups` with the shapes of modes ``cols`` (indices into ``w``) given by
    ``modes_of(cols) -> (phi, C phi, phi^T C phi)``, shapes (n, c), (n, c), (c,), asked for
    a block at a time."""
    # groups: runs of frequencies each within CLUSTER_RTOL of the run's first
    starts, start = [0], 0
    for i in range(1, w.size):
        if w[i] - w[start] > CLUSTER_RTOL * w[i]:
            starts.append(i)
            start = i
    starts = np.array(starts)
    sizes = np.diff(np.append(starts, w.size))
    omega = np.add.reduceat(w, starts) / sizes if w.size else np.zeros(0)
    keep = omega > 0  # rigid-body modes: singular only at omega = 0, never inside a sweep
    starts, sizes, omega = starts[keep], sizes[keep], omega[keep]
    g = starts.size
    zeta = np.zeros(g)
    undamped = np.zeros(g, dtype=bool)
    participates = np.zeros((g, n), dtype=bool)
    peak_dof = np.zeros(g, dtype=int)
    force_sum = float(np.sum(np.abs(force)))
    single = np.flatnonzero(sizes == 1)
    for block in np.array_split(single, max(1, single.size * n // _BLOCK_ENTRIES)):
        cols = starts[block]  # one mode each: its residue phi_j (phi^T F), column by column
        shapes, c_shapes, modal_c = modes_of(cols)
        zeta[block] = modal_c / (2.0 * omega[block])
        shape_max = np.max(np.abs(shapes), axis=0)
        residue = np.abs(shapes) * np.abs(shapes.T @ force)[None, :]  # |phi_j (phi^T F)|
        part = residue > PARTICIPATION_RTOL * (shape_max**2 * force_sum)[None, :]
        participates[block] = part.T
        weight = np.where(part.any(axis=0)[None, :], residue, np.abs(shapes))
        peak_dof[block] = np.argmax(weight, axis=0)
        c_max_shapes = np.max(np.abs(c_shapes), axis=0)
        undamped[block] = c_max_shapes <= DAMPING_FREE_RTOL * (c_max * shape_max)
    for p in np.flatnonzero(sizes > 1):  # repeated frequencies: the group's own space
        idx = np.arange(starts[p], starts[p] + sizes[p])
        shapes, c_shapes, modal_c = modes_of(idx)
        zeta[p] = float(np.max(modal_c)) / (2.0 * omega[p])
        residue = np.abs(shapes @ (shapes.T @ force))
        scale = float(np.max(np.abs(shapes))) ** 2 * force_sum
        participates[p] = residue > PARTICIPATION_RTOL * scale
        weight = residue if participates[p].any() else np.max(np.abs(shapes), axis=1)
        peak_dof[p] = int(np.argmax(weight))  # a mode the load misses: where it is largest
        undamped[p] = _damping_free(c_max, shapes, c_shapes)
    undamped |= zeta < UNRESOLVED_ZETA  # a peak no double resolves is a pole too
    multiplicity, first = sizes, starts
    return SweepModes(
        omega=np.array(omega, dtype=float),
        undamped=np.array(undamped, dtype=bool),
        zeta=np.array(zeta, dtype=float),
        participates=np.array(participates, dtype=bool).reshape(len(omega), n),
        multiplicity=np.array(multiplicity, dtype=int),
        first=np.array(first, dtype=int),
        peak_dof=np.array(peak_dof, dtype=int),
        lowest=lowest,
        highest=float(w[-1]),
        rigid=rigid,
    )
