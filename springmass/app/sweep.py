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
