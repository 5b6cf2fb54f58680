"""The time run of a model above the dense limit (:mod:`springmass.scenario.sparse_run`).

The lowest ``simulation.modes`` modes are each solved exactly
(:func:`springmass.modal_simulation.modal_simulation`) and superposed at the output DOFs
only. No full-model solution exists to measure the error against (the dense engines stop at
100 DOF), so the run states its truncation as the sweep does: the fraction of the force's
static compliance the modes carry and the relative static residual at the output DOFs,
``max|x_s - x_K| / max|x_s|`` (exact in the quasi-static limit, where the response is the
static one).
"""

from __future__ import annotations

from ..modal_simulation import modal_simulation
from ..results import ModalRun
from ..scenario import Scenario
from ..simulation import output_grid
from .modal_run import modal_label


def sparse_run(scenario: Scenario) -> ModalRun:
    """The scenario's ``simulation:`` on its large model, by mode superposition."""
    case, sim = scenario.case, scenario.simulation
    inputs = case.modal_run
    basis, force, dofs = inputs.basis, inputs.force, inputs.dofs
    n = case.system.n_dof
    t, grid = output_grid(sim.duration, sim.step)
    x0 = v0 = case.x0  # at rest, (1, n)
    x, v = modal_simulation(basis, force, x0, v0, t, dofs)
    captured, residual = basis.static_capture(force.amplitude, dofs)
    truncation = {
        "modes": basis.k,
        "of": n,
        "static_compliance_captured": captured,
        "static_residual": residual,
        "highest_mode_frequency": float(basis.modes.natural_frequencies[-1]),
        "forcing_above_highest_mode": bool(force.omega > basis.modes.natural_frequencies[-1]),
    }
    return ModalRun(
        force=force,
        modes=case.modes,
        integrator=modal_label(basis.k, n),
        step=sim.step,
        t=t,
        x=x[0],
        v=v[0],
        dofs=dofs,
        n_dof=n,
        truncation=truncation,
        warnings=tuple(w for w in (grid,) if w),
    )
