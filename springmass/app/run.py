"""``springmass run``, ``sweep`` and ``spectrum``: the analyses a scenario declares (and its
study's family) to files."""

from __future__ import annotations

from pathlib import Path

from ..output.writing import write_results
from ..results import TimeSeries
from ..scenario import Scenario, member_label
from .arguments import DEFAULT_OUT
from .simulate import simulate
from .sweep import sweep


def study_member(member: Scenario, integrator: str | None = None, points: int | None = None):
    """``(TimeSeries or None, FrequencySweep or None)`` of one study member (``integrator``
    and ``points`` override every member's, as they do the scenario's)."""
    ts = simulate(member, integrator) if member.simulation is not None else None
    sw = sweep(member, points) if member.sweep is not None else None
    return ts, sw


def run_study_members(
    scenario: Scenario, integrator: str | None = None, points: int | None = None
) -> list[tuple[dict, TimeSeries | None, object]]:
    """Every member's ``(values, ts, sw)``, computed here in turn (batch uses its pool)."""
    return [
        (values, *study_member(member, integrator, points))
        for values, member in scenario.study_members()
    ]


#: The analyses a scenario may declare, by section.
ANALYSES = ("simulation", "sweep", "spectrum")


def run(scenario: Scenario, out: Path = DEFAULT_OUT, integrator: str | None = None, jobs: int = 1):
    """Simulate ``scenario`` (and its study's members) and write its files into
    ``out / name``; return the paths."""
    return run_analyses(scenario, out, ("simulation",), integrator=integrator, jobs=jobs)[0]


def run_all(scenario: Scenario, out: Path = DEFAULT_OUT, study=None) -> tuple[list[Path], list]:
    """Every analysis the scenario declares, in one go; ``(paths, warnings)``.

    ``study`` may carry member results computed elsewhere (batch's process pool); by default
    a declared study is computed here.
    """
    declared = tuple(a for a in ANALYSES if getattr(scenario, a) is not None)
    return run_analyses(scenario, out, declared, study=study)


def run_analyses(
    scenario: Scenario,
    out: Path,
    analyses: tuple[str, ...],
    integrator: str | None = None,
    points: int | None = None,
    study=None,
    jobs: int = 1,
) -> tuple[list[Path], list[str]]:
    """The ``analyses`` named (of :data:`ANALYSES`) into ``out / name``: ``(paths, warnings)``.

    A scenario with a ``study:`` writes its family too, whichever analyses are asked for:
    each member runs every analysis it declares (``integrator`` and ``points`` overriding
    its own), so that the study's files are the same whatever command wrote them.
    ``study`` may carry the members' results computed elsewhere (batch's process pool).
    """
    ts = simulate(scenario, integrator) if "simulation" in analyses else None
    sw = sweep(scenario, points) if "sweep" in analyses else None
    rs = None
    if "spectrum" in analyses:
        from .spectrum import spectrum  # scipy's: a plain run does not import it

        rs = spectrum(scenario)
    if scenario.study is not None and study is None:
        if scenario.study.sample is not None:
            from .sample import run_sample

            study = run_sample(scenario)
        else:
            study = run_study_members(scenario, integrator, points)
    warnings = list(ts.warnings) if ts is not None else []
    warnings += list(getattr(sw, "warnings", ()))  # a nonlinear sweep's (stepped sine)
    for values, member_ts, _ in study if isinstance(study, list) else []:
        if member_ts is not None:
            warnings += [f"study member {member_label(values)}: {w}" for w in member_ts.warnings]
    paths = write_results(out, scenario, ts=ts, sw=sw, study=study, spectrum=rs, jobs=jobs)
    return paths, warnings


def run_sweep(
    scenario: Scenario, out: Path = DEFAULT_OUT, points: int | None = None, jobs: int = 1
):
    """Sweep ``scenario`` (and its study's members) and write its files into
    ``out / name``; return the paths."""
    return run_analyses(scenario, out, ("sweep",), points=points, jobs=jobs)[0]


def run_spectrum(scenario: Scenario, out: Path = DEFAULT_OUT, jobs: int = 1) -> list[Path]:
    """Compute the scenario's response spectrum (and its study's members) and write its
    files into ``out / name``."""
    return run_analyses(scenario, out, ("spectrum",), jobs=jobs)[0]
