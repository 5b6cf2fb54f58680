"""``springmass spectrum``: the response spectrum of a scenario's ground record to files."""

from __future__ import annotations

from ..results import ResponseSpectrum
from ..scenario import Scenario
from ..spectrum import response_spectrum
from .arguments import require_scenario


def spectrum(scenario: Scenario) -> ResponseSpectrum:
    """The ``spectrum:`` of the scenario's ``base:`` acceleration record.

    Raises
    ------
    ValueError
        When the scenario has no ``spectrum:`` section.
    """
    require_scenario(scenario)
    spec = scenario.spectrum
    if spec is None:
        raise ValueError(f"{scenario.source}: has no `spectrum:` section")
    record = scenario.case.base.ground_acceleration  # a Table: the Scenario's rule
    return response_spectrum(
        record.time, record.values[:, 0], spec.periods.grid(), spec.damping_ratios
    )
