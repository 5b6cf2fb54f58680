"""A scenario's time simulation by mode superposition (``simulation.modes: K``).

The lowest ``K`` modes (:func:`springmass.modal_basis.modal_basis`) are each solved exactly
(:func:`springmass.modal_simulation.modal_simulation`); the run's reference is the full
system's exact solution as for every run, so ``max_error`` in ``summary.json`` is the
truncation error of the ``K`` modes (rounding only with every mode kept).
"""

from __future__ import annotations

import dataclasses

from ..modal_basis import modal_basis
from ..modal_simulation import modal_simulation
from ..results import TimeSeries
from ..scenario import Scenario
from ..simulation import integrate


def modal_label(k: int, n: int) -> str:
    """The run's ``integrator`` entry: what produced its states."""
    return f"modal superposition of {k} of {n} modes (exact per mode)"


def modal_run(scenario: Scenario) -> TimeSeries:
    """The scenario's run with ``x``, ``v`` from its lowest ``simulation.modes`` modes."""
    case, sim = scenario.case, scenario.simulation
    reference = integrate(
        case.system,
        case.force,
        case.x0,
        case.v0,
        sim.duration,
        sim.step,
        "exact",
        modes=case.modes,
    )
    basis = modal_basis(case.system, sim.modes)
    x, v = modal_simulation(basis, case.force, case.x0, case.v0, reference.t)
    notes = (*case.load_warnings, *reference.warnings)
    return dataclasses.replace(
        reference,
        x=x,
        v=v,
        integrator=modal_label(sim.modes, case.system.n_dof),
        evaluations=0,
        warnings=notes,
    )
