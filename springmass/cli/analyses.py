"""``run``, ``sweep`` and ``spectrum``: one analysis of each scenario (and of its study's
family) into its folder."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer

from .boundary import EXIT_BAD_INPUT, fail, guarded
from .options import (
    Configs,
    Dpi,
    Formats,
    Jobs,
    Json,
    Out,
    Quiet,
    Sets,
    Verbose,
    command,
    jobs_or_cores,
    overrides,
    voice,
)
from .scenarios import load_with
from .voice import Voice, print_json, scenario_entry


def _write_each(command: str, scenarios, out: Path, say: Voice, **settings) -> None:
    """Every scenario's analysis (``settings`` for :func:`~springmass.app.run.run_analyses`)
    written, warned about and told, in turn; the ``--json`` document at the end."""
    from ..app.run import run_analyses

    entries = []
    for scenario in scenarios:
        started = time.monotonic()
        paths, warnings = run_analyses(scenario, out, **settings)
        say.warn(scenario.name, warnings)
        say.written(paths)
        family = f", {len(scenario.study_members())} study members" if scenario.study else ""
        say.detail(
            f"{scenario.name}: {len(paths)} files{family} in {time.monotonic() - started:.2f} s"
        )
        entries.append(scenario_entry(scenario.name, scenario.source, paths, warnings))
    if say.json:
        print_json(command, entries, out=str(out))


@command()
@guarded
def run(
    configs: Configs,
    out: Out = Path("outputs"),
    integrator: Annotated[
        str | None, typer.Option(metavar="NAME", help="Override the scenario's integrator.")
    ] = None,
    jobs: Jobs = None,
    sets: Sets = None,
    formats: Formats = None,
    dpi: Dpi = None,
    as_json: Json = False,
    quiet: Quiet = False,
    verbose: Verbose = False,
) -> None:
    """Simulate scenarios in time (CSV, JSON, PNG).

    Writes DIR/<name>/timeseries.csv, summary.json, displacement.png, phase_portrait.png,
    energy.png, modes.csv and mode_shapes.png for each scenario, and the family's files of
    a scenario with a study:; all scenarios are validated before anything is run.
    """
    from ..integrators import INTEGRATORS

    say = voice(quiet, verbose, as_json)
    if integrator is not None and integrator not in INTEGRATORS:
        fail(
            EXIT_BAD_INPUT,
            [
                f"--integrator: unknown integrator {integrator!r}; choose "
                f"one of: {', '.join(INTEGRATORS)}"
            ],
        )
    scenarios = load_with(configs, "simulation", "sweep", overrides(sets, formats, dpi))
    if integrator is not None:
        from ..app.simulate import modal_only

        modal = [f"{s.source}: --integrator: {modal_only(s)}" for s in scenarios if modal_only(s)]
        if modal:
            fail(EXIT_BAD_INPUT, modal)
    _write_each(
        "run",
        scenarios,
        out,
        say,
        analyses=("simulation",),
        integrator=integrator,
        jobs=jobs_or_cores(jobs),
    )


@command()
@guarded
def sweep(
    configs: Configs,
    out: Out = Path("outputs"),
    points: Annotated[
        int | None,
        typer.Option(min=3, metavar="N", help="Override the number of frequencies of each sweep."),
    ] = None,
    jobs: Jobs = None,
    sets: Sets = None,
    formats: Formats = None,
    dpi: Dpi = None,
    as_json: Json = False,
    quiet: Quiet = False,
    verbose: Verbose = False,
) -> None:
    """Frequency sweep: steady-state amplitude and phase, resonances, anti-resonances.

    Writes DIR/<name>/sweep.csv, summary.json, sweep_amplitude.png, sweep_phase.png,
    modes.csv and mode_shapes.png for each scenario, and the family's files of a scenario
    with a study:.
    """
    from ..scenario import MAX_SWEEP_POINTS

    say = voice(quiet, verbose, as_json)
    if points is not None and points > MAX_SWEEP_POINTS:
        fail(
            EXIT_BAD_INPUT,
            [f"--points: {points:,} is over the limit of {MAX_SWEEP_POINTS:,} frequencies"],
        )
    scenarios = load_with(configs, "sweep", "run", overrides(sets, formats, dpi))
    _write_each(
        "sweep", scenarios, out, say, analyses=("sweep",), points=points, jobs=jobs_or_cores(jobs)
    )


@command()
@guarded
def spectrum(
    configs: Configs,
    out: Out = Path("outputs"),
    jobs: Jobs = None,
    sets: Sets = None,
    formats: Formats = None,
    dpi: Dpi = None,
    as_json: Json = False,
    quiet: Quiet = False,
    verbose: Verbose = False,
) -> None:
    """Response spectrum of each scenario's ground-acceleration record (base: + spectrum:).

    Writes DIR/<name>/spectrum.csv, spectrum.png, summary.json, modes.csv and
    mode_shapes.png for each scenario, and the family's files of a scenario with a study:.
    """
    say = voice(quiet, verbose, as_json)
    scenarios = load_with(configs, "spectrum", "run", overrides(sets, formats, dpi))
    _write_each("spectrum", scenarios, out, say, analyses=("spectrum",), jobs=jobs_or_cores(jobs))
