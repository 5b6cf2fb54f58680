"""The ``springmass`` command line: thin commands over :mod:`springmass.app`, and the one
error boundary.

Exit codes: 0 success; 1 a numerical failure (a diverging method, a failing solver) or an
output that cannot be written; 2 bad input (a scenario file, an option), with one line per
problem and no traceback; 130 interrupted (Ctrl-C); 143 terminated (SIGTERM). Heavy
modules are imported inside the commands so that ``springmass --help`` stays fast.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Annotated

import typer

from .boundary import (
    EXIT_BAD_INPUT,
    EXIT_INTERRUPTED,
    EXIT_NUMERICAL,
    EXIT_TERMINATED,
    Terminated,
    echo,
    fail,
    guarded,
    stop_requested,
)
from .progress import batch_summary, count_of, progress_bar
from .scenarios import load_all, load_with, report_written, warn

app = typer.Typer(
    name="springmass",
    help="Simulate spring-mass-damper oscillators from YAML scenario files.",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)


Configs = Annotated[list[Path], typer.Argument(help="Scenario files (.yaml).", show_default=False)]
Out = Annotated[Path, typer.Option("--out", "-o", help="Output folder; results go to OUT/<name>/.")]
Jobs = Annotated[
    int | None,
    typer.Option("--jobs", "-j", min=1, help="Parallel processes [default: one per core]."),
]


def _jobs(jobs: int | None) -> int:
    from ..output.render import available_cpus

    return jobs or available_cpus()


@app.command()
@guarded
def run(
    configs: Configs,
    out: Out = Path("outputs"),
    integrator: Annotated[
        str | None, typer.Option(help="Override the scenario's integrator.")
    ] = None,
    jobs: Jobs = None,
) -> None:
    """Simulate scenarios in time (CSV, JSON, PNG).

    Writes OUT/<name>/timeseries.csv, summary.json, displacement.png, phase_portrait.png,
    energy.png, modes.csv and mode_shapes.png for each scenario; all scenarios are
    validated before anything is run.
    """

    from ..app import run as run_app
    from ..integrators import INTEGRATORS
    from ..output.writing import write_results

    if integrator is not None and integrator not in INTEGRATORS:
        fail(
            EXIT_BAD_INPUT,
            [
                f"--integrator: unknown integrator {integrator!r}; choose "
                f"one of: {', '.join(INTEGRATORS)}"
            ],
        )
    scenarios = load_with(configs, "simulation", instead="sweep")
    for scenario in scenarios:
        ts = run_app.simulate(scenario, integrator)
        warn(scenario.name, ts.warnings)
        report_written(write_results(out, scenario, ts=ts, jobs=_jobs(jobs)))


@app.command()
@guarded
def sweep(
    configs: Configs,
    out: Out = Path("outputs"),
    points: Annotated[
        int | None,
        typer.Option(min=3, help="Override the number of frequencies of each sweep."),
    ] = None,
    jobs: Jobs = None,
) -> None:
    """Frequency sweep: steady-state amplitude and phase, resonances, anti-resonances.

    Writes OUT/<name>/sweep.csv, summary.json, sweep_amplitude.png, sweep_phase.png,
    modes.csv and mode_shapes.png for each scenario.
    """

    from ..app import sweep as sweep_app
    from ..output.writing import write_results
    from ..scenario import MAX_SWEEP_POINTS

    if points is not None and points > MAX_SWEEP_POINTS:
        fail(
            EXIT_BAD_INPUT,
            [f"--points: {points:,} is over the limit of {MAX_SWEEP_POINTS:,} frequencies"],
        )
    scenarios = load_with(configs, "sweep", instead="run")
    for scenario in scenarios:
        sw = sweep_app.sweep(scenario, points)
        report_written(write_results(out, scenario, sw=sw, jobs=_jobs(jobs)))


@app.command()
@guarded
def spectrum(configs: Configs, out: Out = Path("outputs"), jobs: Jobs = None) -> None:
    """Response spectrum of each scenario's ground-acceleration record (base: + spectrum:).

    Writes OUT/<name>/spectrum.csv, spectrum.png, summary.json, modes.csv and
    mode_shapes.png for each scenario.
    """

    from ..app.spectrum import run_spectrum

    for scenario in load_with(configs, "spectrum", instead="run"):
        report_written(run_spectrum(scenario, out, jobs=_jobs(jobs)))


@app.command()
@guarded
def batch(
    paths: Annotated[
        list[Path] | None,
        typer.Argument(help="Scenario files or folders [default: configs].", show_default=False),
    ] = None,
    out: Out = Path("outputs"),
    jobs: Jobs = None,
    check: Annotated[
        bool,
        typer.Option(
            "--check",
            help="Regenerate into a temporary folder and compare with OUT; change nothing.",
        ),
    ] = False,
    scheduler: Annotated[
        str | None,
        typer.Option(
            "--scheduler",
            envvar="SPRINGMASS_SCHEDULER",
            help="A Dask scheduler (tcp://HOST:8786) for the member batches of sampled "
            "studies [default: this machine's processes].",
            show_default=False,
        ),
    ] = None,
    report_page: Annotated[
        bool, typer.Option("--report", help="Then write OUT/report.html (see `report`).")
    ] = False,
) -> None:
    """Run every analysis of every scenario, in parallel; write OUT/index.json.

    One failing scenario does not stop the others: they finish, the failures are listed
    and the exit code is 1; --report then writes OUT/report.html. With --check, exit 0
    when every regenerated file matches OUT (numbers within a relative 1e-9), else 1 with
    the files that differ.
    """

    from ..app import batch as batch_module
    from ..app.check import check as check_all

    if check and report_page:
        fail(
            EXIT_BAD_INPUT,
            [
                "--report: --check changes nothing in OUT; run `springmass "
                "report OUT` once the check passes"
            ],
        )
    targets = paths or [Path("configs")]
    started = time.monotonic()
    with progress_bar() as progress:
        if check:
            report, differences = check_all(targets, out, _jobs(jobs), progress, scheduler)
        else:
            report = batch_module.run(targets, out, _jobs(jobs), progress, scheduler)
            differences = []
    batch_summary(report)
    count = sum(len(o.files) for o in report.outcomes)
    if check:
        for line in differences:
            echo(f"differs: {line}")
        if not differences and not report.failures:
            echo(f"check: all {count} files match {out}")
    else:
        echo(
            f"batch: {count_of(len(report.outcomes), 'scenario')}, {count_of(count, 'file')}, "
            f"{len(report.failures)} failed; results in {out} "
            f"({time.monotonic() - started:.1f} s)"
        )
    if report_page and not check:  # of what is in OUT now, failures included
        from ..app.report import write_report

        report_written([write_report(out)])
    if report.failures or differences:
        raise typer.Exit(EXIT_NUMERICAL)


@app.command()
@guarded
def compare(
    config: Annotated[Path, typer.Argument(help="One scenario file.", show_default=False)],
    integrators: Annotated[
        str | None,
        typer.Option(
            help="Comma-separated integrators [default: euler, euler-cromer, rk4, "
            "verlet, newmark, rk45, dop853]."
        ),
    ] = None,
    steps: Annotated[
        str | None,
        typer.Option(
            help="Comma-separated fixed steps in s [default: the scenario's step "
            "x 8, 4, 2, 1, 1/2, 1/4]."
        ),
    ] = None,
    out: Out = Path("outputs"),
    jobs: Jobs = None,
) -> None:
    """Integrators against the exact solution: error, order, energy, work-precision.

    Writes OUT/<name>/compare/: compare.csv, summary.json and five PNGs, and prints a
    table. Wall times vary from run to run, so compare is not part of batch.
    """

    from ..app.compare import run_compare
    from ..comparison import check_integrators, check_steps

    names = [n.strip() for n in integrators.split(",") if n.strip()] if integrators else None
    try:
        values = [float(v) for v in steps.split(",")] if steps else None
    except ValueError:
        fail(EXIT_BAD_INPUT, [f"--steps: {steps!r} must be comma-separated numbers in s"])
    (scenario,) = load_all([config])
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
    try:
        paths, table = run_compare(scenario, out, names, values, jobs=_jobs(jobs))
    except ValueError as exc:  # the options passed: what is left is the scenario's
        fail(EXIT_BAD_INPUT, [f"{scenario.source}: {exc}"])
    echo(table, nl=False)
    report_written(paths)


@app.command()
@guarded
def validate(configs: Configs) -> None:
    """Check scenario files without running them."""

    for scenario in load_all(configs):
        warn(scenario.name, scenario.run_warnings())  # as `run` warns
        echo(f"ok {scenario.source} ({scenario.name})")


@app.command()
def integrators() -> None:
    """List the integrators and their properties."""
    from ..integrators import INTEGRATORS

    rows = [("name", "order", "kind", "symplectic", "stepping", "description")]
    rows += [
        (
            m.name,
            m.order_label,
            m.kind,
            "--" if m.stepping == "exact" else ("yes" if m.symplectic else "no"),
            m.stepping,
            m.description,
        )
        for m in INTEGRATORS.values()
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)]
    for row in rows:
        echo("  ".join(c.ljust(w) for c, w in zip(row, widths)) + "  " + row[-1])


# the two picture commands live in their own module; registered here, in the help's order
from .pictures import animate as _animate  # noqa: E402
from .pictures import report as _report  # noqa: E402

app.command(name="animate")(_animate)
app.command(name="report")(_report)


def main() -> None:
    """Entry point of the ``springmass`` console script.

    The problems springmass solves are small matrices: one BLAS thread is fastest, and
    numpy's and scipy's separate OpenBLAS pools otherwise contend for the cores (measured:
    a 4x4 expm taking 8 ms instead of 10 us). A user's own setting wins.
    """
    import os
    import signal

    from ..output.environment import prepare_matplotlib

    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(variable, "1")
    prepare_matplotlib()  # before matplotlib is imported: Agg, a cache folder, its log
    signal.signal(signal.SIGINT, stop_requested)
    signal.signal(signal.SIGTERM, stop_requested)
    code = 0
    try:
        app()
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BrokenPipeError:  # `springmass integrators | head`
        code = 0
    except KeyboardInterrupt as exc:  # one arriving outside a command's own boundary
        code = EXIT_TERMINATED if isinstance(exc, Terminated) else EXIT_INTERRUPTED
    # Every file is written, flushed and renamed by now: skip the interpreter's teardown of
    # numpy, scipy and matplotlib (~0.1-0.2 s), which has nothing left to save.
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (BrokenPipeError, ValueError):
        pass
    os._exit(code)
