"""A scenario's core objects, built once when it is loaded and handed to every engine."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..base_excitation import BaseExcitation
from ..loads import Load
from ..nonlinear import NonlinearForces
from ..output.plot_options import DEFAULT_PLOTS, PlotOptions
from ..results import ModalResult
from ..system import HarmonicForce, LinearSystem


@dataclass(frozen=True, eq=False)
class Case:
    """What the numerical core needs of one scenario, built by its load-time check.

    Attributes
    ----------
    system : LinearSystem
        ``system:``, ``n`` DOF.
    modes : ModalResult
        The system's :func:`~springmass.modal.modal_analysis`.
    force : HarmonicForce, Load or None
        The time simulation's load (a :mod:`springmass.loads` object for a typed
        ``forcing:``, a LoadSum for a list; with ``base:`` the equivalent load
        ``-M r a_g(t)``, summed with ``forcing:``'s); ``None`` without ``forcing:`` (or
        ``base:``) or ``simulation:``.
    force_amplitude : ndarray, shape (n,), or None
        The sweep's force vector [N] (of an unbalance: ``m_e`` [kg m] on its DOF);
        ``None`` without ``sweep:``.
    x0, v0 : ndarray, shape (m, n)
        The ``m`` initial displacements [m] and velocities [m/s].
    omega : ndarray, shape (k,), or None
        The sweep's angular frequencies [rad/s]; ``None`` without ``sweep:``.
    reference : float or None
        The sweep's reference frequency [rad/s] (of its ratios).
    load_warnings : tuple of str
        What a run should say of its loads (a ramp or chirp the run ends before).
    base : BaseExcitation or None
        ``base:``: the influence vector ``r`` and the ground acceleration ``a_g(t)``; the
        run's states are then relative to the ground.
    force_power : int
        ``p`` of the sweep's force ``force_amplitude omega^p``: 2 for a rotating unbalance.
    applied : HarmonicForce, Load or None
        ``forcing:``'s load alone: ``force`` without the ground's equivalent load.
    nonlinear : NonlinearForces or None
        ``nonlinear:``, the forces added to the left side; ``None`` without it.
    nonlinear_warnings : tuple of str
        What a run should say of them (a softening spring's well).
    poincare_period : float or None
        The forcing period [s] of ``simulation.poincare`` (one section point per period).
    plots : PlotOptions
        ``plots:`` (and the command line's ``--format``, ``--dpi``): the figures drawn, how.
    basis : ModalBasis or None
        The lowest ``sweep.modes`` modes of ``sweep.method: modal``; ``None`` otherwise.
    output_dofs : ndarray of int, shape (d,), or None
        The output DOFs (from 0) of a model above the dense limit (see
        :mod:`.sparse_case`), whose ``system`` is then a
        :class:`~springmass.sparse_system.SparseSystem` and ``modes`` its lowest modes;
        ``None`` for a dense model.
    modal_run : ModalRunInputs or None
        A large model's ``simulation:`` (its modes, force and written DOFs, see
        :mod:`.sparse_run`); ``None`` otherwise.
    """

    system: LinearSystem
    modes: ModalResult
    force: HarmonicForce | Load | None
    force_amplitude: np.ndarray | None
    x0: np.ndarray
    v0: np.ndarray
    omega: np.ndarray | None = None
    reference: float | None = None
    load_warnings: tuple[str, ...] = ()
    base: BaseExcitation | None = None
    force_power: int = 0
    applied: HarmonicForce | Load | None = None
    nonlinear: NonlinearForces | None = None
    nonlinear_warnings: tuple[str, ...] = ()
    poincare_period: float | None = None
    plots: PlotOptions = DEFAULT_PLOTS
    basis: object = None
    output_dofs: np.ndarray | None = None
    modal_run: object = None

    @property
    def sparse(self) -> bool:
        """Whether the model is above the dense limit (swept by the sparse paths only)."""
        return self.output_dofs is not None
