"""A scenario's time simulation: its inputs for the core, its run, its modes."""

from __future__ import annotations

import dataclasses

from ..results import TimeSeries
from ..scenario import Scenario
from ..simulation import integrate
from .arguments import require_scenario


def simulate(scenario: Scenario, integrator: str | None = None) -> TimeSeries:
    """Run the scenario's ``simulation:`` section (optionally with another integrator).

    Raises
    ------
    ValueError
        When the scenario has no ``simulation:`` section.
    springmass.simulation.SimulationDiverged
        When a fixed-step method overflows (an adaptive one that gives up is a warning).
    """
    require_scenario(scenario)
    if scenario.simulation is not None and scenario.case.sparse:
        if integrator is not None:
            raise ValueError(f"{integrator}: {modal_only(scenario)}")
        from .sparse_run import sparse_run

        return sparse_run(scenario)
    system, force, x0, v0 = simulation_inputs(scenario)
    sim = scenario.simulation
    if sim.modes is not None and integrator is None:
        from .modal_run import modal_run

        return modal_run(scenario)
    ts = integrate(
        system,
        force,
        x0,
        v0,
        sim.duration,
        sim.step,
        integrator or sim.integrator,
        rtol=sim.rtol,
        atol=sim.atol,
        max_evaluations=sim.max_evaluations,
        modes=scenario.case.modes,
        nonlinear=scenario.case.nonlinear,
    )
    # of the loads against the run (a ramp cut short), of a softening spring's well
    notes = (*scenario.case.load_warnings, *scenario.case.nonlinear_warnings)
    return dataclasses.replace(ts, warnings=(*notes, *ts.warnings)) if notes else ts


def modal_only(scenario: Scenario) -> str:
    """Why the scenario's run cannot be integrated whole (``""`` when it can): a model
    above the dense limit runs by mode superposition at its output DOFs only."""
    case = scenario.case
    if not case.sparse:
        return ""
    return (
        f"a model of {case.system.n_dof:,} DOF (above the dense limit) runs by mode "
        "superposition at its output DOFs only (simulation.modes), not integrated whole"
    )


def simulation_inputs(scenario: Scenario):
    """``(system, force, x0, v0)`` of the scenario's ``simulation:`` for the core.

    Raises ``ValueError`` when there is no ``simulation:`` section.
    """
    if scenario.simulation is None:
        raise ValueError(f"{scenario.source}: has no `simulation:` section to run")
    case = scenario.case
    if case.sparse:  # compare, animate: of the whole model's states
        raise ValueError(modal_only(scenario))
    return case.system, case.force, case.x0, case.v0


def modal_analysis(scenario: Scenario):
    """Modes of the scenario's system (or of a :class:`springmass.system.LinearSystem`):
    a :class:`springmass.modal.ModalResult`."""
    from ..modal import modal_analysis as modes_of
    from ..system import LinearSystem

    if isinstance(scenario, LinearSystem):
        return modes_of(scenario)
    require_scenario(scenario, " or a LinearSystem")
    return scenario.case.modes
