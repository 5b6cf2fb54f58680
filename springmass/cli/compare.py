"""``compare``: the integrators against the exact solution on one scenario."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer

from .boundary import EXIT_BAD_INPUT, fail, guarded
from .options import (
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
from .scenarios import load_all
from .voice import print_json, scenario_entry


@command()
@guarded
def compare(
    config: Annotated[
        Path, typer.Argument(help="One scenario file.", show_default=False, metavar="CONFIG")
    ],
    integrators: Annotated[
        str | None,
        typer.Option(
            metavar="NAME,...",
            help="Comma-separated integrators [default: euler, euler-cromer, rk4, "
            "verlet, newmark, rk45, dop853].",
        ),
    ] = None,
    steps: Annotated[
        str | None,
        typer.Option(
            metavar="DT,...",
            help="Comma-separated fixed steps in s [default: the scenario's step "
            "x 8, 4, 2, 1, 1/2, 1/4].",
        ),
    ] = None,
    out: Out = Path("outputs"),
    jobs: Jobs = None,
    sets: Sets = None,
    formats: Formats = None,
    dpi: Dpi = None,
    as_json: Json = False,
    quiet: Quiet = False,
    verbose: Verbose = False,
) -> None:
    """Integrators against the exact solution: error, order, energy, work-precision.

    Writes DIR/<name>/compare/: compare.csv, summary.json and five PNGs, and prints a
    table. Wall times vary from run to run, so compare is not part of batch.
    """
    from ..app.compare import run_compare
    from ..comparison import check_integrators, check_steps

    say = voice(quiet, verbose, as_json)
    names = [n.strip() for n in integrators.split(",") if n.strip()] if integrators else None
    try:
        values = [float(v) for v in steps.split(",")] if steps else None
    except ValueError:
        fail(EXIT_BAD_INPUT, [f"--steps: {steps!r} must be comma-separated numbers in s"])
    (scenario,) = load_all([config], overrides(sets, formats, dpi))
    if scenario.simulation is None:
        fail(EXIT_BAD_INPUT, [f"{scenario.source}: compare needs a `simulation:` section"])
    duration = scenario.simulation.duration
    for option, check in (  # each option on its own, so that an error names its option
        ("--integrators", lambda: names is None or check_integrators(names)),
        ("--steps", lambda: values is None or check_steps(values, duration)),
    ):
        try:
            check()
        except ValueError as exc:
            fail(EXIT_BAD_INPUT, [f"{option}: {exc}"])
    started = time.monotonic()
    try:
        paths, table, warnings = run_compare(scenario, out, names, values, jobs=jobs_or_cores(jobs))
    except ValueError as exc:  # the options passed: what is left is the scenario's
        fail(EXIT_BAD_INPUT, [f"{scenario.source}: {exc}"])
    say.say(table, nl=False)
    say.warn(scenario.name, warnings)
    say.written(paths)
    say.detail(f"{scenario.name}: {len(paths)} files in {time.monotonic() - started:.2f} s")
    if as_json:
        entry = scenario_entry(scenario.name, scenario.source, paths, warnings)
        print_json("compare", [entry], out=str(out))
