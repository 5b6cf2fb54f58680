"""Time simulation by mode superposition, with the exact solution in modal coordinates.

In the coordinates of the lowest ``k`` modes, ``x = Phi q``, the model is the ``k``-DOF
system ``q'' + C_r q' + Lambda q = Phi^T f(t)`` (:mod:`springmass.modal_basis`); with
proportional damping ``C_r`` is diagonal and these are ``k`` independent 1-DOF oscillators.
That small system is solved exactly by the matrix exponential
(:func:`~springmass.integrators.exact_loads.exact_load_trajectory`, the reference of every
run), for every load that machinery solves exactly: the only error is the truncation to
``k`` modes, none with every mode kept. Initial states are projected with ``Phi^T M``.

Pure core: numpy/scipy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .frequency.sparse_direct import output_dofs
from .integrators.exact_loads import exact_load_trajectory, reference_kind
from .loads import Load, Pieces
from .loads.base import HarmonicTerm, evaluate, harmonic_pieces
from .modal_basis import ModalBasis
from .simulation import MAX_SIMULATION_DOF
from .system import HarmonicForce, LinearSystem

#: Most values (output times x output DOFs x initial states) one modal run returns.
MAX_MODAL_RUN_VALUES = 50_000_000
#: Most full-size (n-DOF) load values formed at once when projecting a load on the modes.
PIECE_VALUES = 4_000_000


@dataclass(frozen=True, eq=False)
class ModalLoad(Load):
    """The modal forces ``Phi^T f(t)`` of a load ``f`` (n DOF) on ``k`` modes."""

    load: Load | HarmonicForce
    shapes: np.ndarray  # (n, k)

    @property
    def n_dof(self) -> int:
        return self.shapes.shape[1]

    def _evaluate(self, t: np.ndarray, right: bool) -> np.ndarray:
        return evaluate(self.load, t, right) @ self.shapes

    def breakpoints(self) -> np.ndarray:
        return np.empty(0) if isinstance(self.load, HarmonicForce) else self.load.breakpoints()

    def impulses(self):
        if isinstance(self.load, HarmonicForce):
            return ()
        return tuple((at, self.shapes.T @ j) for at, j in self.load.impulses())

    def pieces(self, t0: ArrayLike, t1: ArrayLike) -> Pieces:
        """The load's pieces projected on the modes, :data:`PIECE_VALUES` full-size values
        at a time (a 100,000-DOF load over 1,000 steps would be 800 MB at once)."""
        t0, t1 = np.atleast_1d(np.asarray(t0, float)), np.atleast_1d(np.asarray(t1, float))
        chunk = max(1, PIECE_VALUES // self.shapes.shape[0])
        parts = [
            self._pieces(t0[i : i + chunk], t1[i : i + chunk]) for i in range(0, t0.size, chunk)
        ]
        if len(parts) <= 1:
            return parts[0] if parts else self._pieces(t0, t1)
        terms = tuple(
            HarmonicTerm(
                h.omega,
                h.quadrature,
                h.origin,
                np.concatenate([p.harmonics[j].active for p in parts]),
            )
            for j, h in enumerate(parts[0].harmonics)
        )
        return Pieces(
            np.concatenate([p.start for p in parts]), np.concatenate([p.end for p in parts]), terms
        )

    def _pieces(self, t0: np.ndarray, t1: np.ndarray) -> Pieces:
        if isinstance(self.load, HarmonicForce):
            p = harmonic_pieces(self.load, t0)
        else:
            p = self.load.pieces(t0, t1)
        terms = tuple(
            HarmonicTerm(h.omega, self.shapes.T @ h.quadrature, h.origin, h.active)
            for h in p.harmonics
        )
        return Pieces(p.start @ self.shapes, p.end @ self.shapes, terms)


def reduced_system(basis: ModalBasis) -> LinearSystem:
    """``LinearSystem(I, C_r, Lambda)`` of the modal coordinates (``k`` DOF)."""
    k = basis.k
    return LinearSystem(np.eye(k), basis.reduced_damping(), np.diag(np.clip(basis.lam, 0, None)))


def modal_simulation(
    basis: ModalBasis,
    load: Load | HarmonicForce | None,
    x0: ArrayLike,
    v0: ArrayLike,
    t: ArrayLike,
    dofs: ArrayLike | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``(x, v)`` [m, m/s], each of shape (m, p, d): ``m`` initial states, ``p`` output times
    ``t`` (uniform from 0) [s], ``d`` output ``dofs`` (default every DOF), by superposition
    of ``basis``'s modes each solved exactly.

    Parameters
    ----------
    basis : ModalBasis
        ``k`` modes of an ``n``-DOF system, ``k`` at most
        :data:`~springmass.simulation.MAX_SIMULATION_DOF`.
    load : Load, HarmonicForce or None
        ``n`` DOF; every load but a chirp (whose reference is not exact).
    x0, v0 : array_like, shape (m, n)
        Initial displacements [m] and velocities [m/s].

    Raises
    ------
    ValueError
        Naming the parameter: shapes, a chirp, too many modes or values.
    """
    n, k = basis.system.n_dof, basis.k
    if k > MAX_SIMULATION_DOF:
        raise ValueError(
            f"`basis` has {k} modes; a modal time simulation handles at most "
            f"{MAX_SIMULATION_DOF} (the exact solution forms functions of a 2k x 2k matrix)"
        )
    x0, v0 = (np.atleast_2d(np.asarray(a, dtype=float)) for a in (x0, v0))
    for name, a in (("x0", x0), ("v0", v0)):
        if a.ndim != 2 or a.shape[1] != n or not np.all(np.isfinite(a)):
            raise ValueError(f"`{name}` must be a finite array of shape (m, {n}); got {a.shape}")
    if x0.shape != v0.shape:
        raise ValueError(f"`x0` and `v0` must have one shape; got {x0.shape}, {v0.shape}")
    d = output_dofs(dofs, n)
    t = np.asarray(t, dtype=float)
    values = x0.shape[0] * t.size * d.size
    if values > MAX_MODAL_RUN_VALUES:
        raise ValueError(
            f"a modal run of {x0.shape[0]} states x {t.size:,} times x {d.size:,} DOF is "
            f"{values:,} values, more than the limit of {MAX_MODAL_RUN_VALUES:,}"
        )
    if load is not None:
        if getattr(load, "n_dof", None) != n and not (
            isinstance(load, HarmonicForce) and load.amplitude.size == n
        ):
            raise ValueError(f"`load` must act on the system's {n} DOF")
        if reference_kind(load) != "exact":
            raise ValueError("`load` holds a chirp, which has no exact modal solution here")
        load = ModalLoad(load, basis.shapes)
    phi, M = basis.shapes, basis.system.M
    q0 = (M @ x0.T).T @ phi  # Phi^T M x0, shape (m, k)
    dq0 = (M @ v0.T).T @ phi
    y = exact_load_trajectory(reduced_system(basis), load, np.vstack((q0.T, dq0.T)), t)
    q, dq = y[:k], y[k:]  # (k, p, m)
    x = np.einsum("kpm,dk->mpd", q, phi[d])
    v = np.einsum("kpm,dk->mpd", dq, phi[d])
    return x, v
