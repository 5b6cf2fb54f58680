"""``springmass sweep``: a scenario's frequency sweep to files."""

from __future__ import annotations

from ..scenario import Scenario
from .arguments import require_scenario


def sweep(scenario: Scenario, points: int | None = None):
    """Run the scenario's ``sweep:`` section; a :class:`springmass.frequency.FrequencySweep`
    (with ``nonlinear:`` forces a :class:`~springmass.results.nonlinear_sweep.
    NonlinearFrequencySweep`, see :mod:`.nonlinear_sweep`).

    The force vector is ``forcing.amplitude`` with its phase left out, so that every phase
    is that of the response relative to the force's own cosine (an unbalance's ``m_e``
    grows as ``omega^2``). One DOF or a chain also gets the force its walls carry.
    """
    from ..frequency import sweep as frequency_sweep

    require_scenario(scenario)
    case = scenario.case
    if case.nonlinear is not None:  # harmonic balance or stepped sine
        from .nonlinear_sweep import nonlinear_sweep

        return nonlinear_sweep(scenario, points)
    if points is None and case.omega is not None:
        omega, reference = case.omega, case.reference
    else:  # another grid (or no sweep: the error of one)
        omega, reference = scenario.sweep_grid(case.system, points, modes=case.modes)
    dofs = None if scenario.sweep is None else scenario.sweep.dofs
    if case.sparse or scenario.sweep.method in ("direct", "modal"):
        return _sparse(scenario, omega, reference, points)
    sw = frequency_sweep(
        case.system,
        case.force_amplitude,
        omega,
        reference,
        modes=case.modes,
        force_power=case.force_power,
        dofs=dofs,
    )
    return _with_supports(case, sw)


def _with_supports(case, sw):
    """``sw`` with the force its walls carry: one DOF or a chain under a load whose
    components do not cancel (a base-excited sweep has its transmissibility instead)."""
    import dataclasses

    from ..support_force import support_elements, support_force

    F = case.force_amplitude
    if case.base is not None or support_elements(case.system) is None or F.sum() == 0:
        return sw
    supports = support_force(case.system, F, sw.omega, case.force_power)
    return dataclasses.replace(sw, supports=supports)


def _sparse(scenario: Scenario, omega, reference, points: int | None):
    """``sweep.method: direct | modal`` (and every sweep of a model above the dense limit):
    the response at the output DOFs only (:mod:`springmass.frequency.sparse_sweep`);
    ``points`` overridden is checked against the method's limits before any work."""
    from ..errors import ConfigError
    from ..frequency.sparse_sweep import sparse_sweep
    from ..scenario.sparse_case import method_refusals, output_dofs, output_problems
    from ..sparse_modal import as_sparse_system

    case = scenario.case
    system = as_sparse_system(case.system)
    F = case.force_amplitude
    dofs = case.output_dofs if case.sparse else output_dofs(scenario, F)
    if points is not None:
        problems = method_refusals(scenario, system.n_dof, points)
        problems += output_problems(scenario, dofs, points)
        if problems:
            raise ConfigError(scenario.source, problems)
    modes = case.basis.modes if case.basis is not None else case.modes
    return sparse_sweep(system, F, omega, reference, modes, dofs, case.basis)
