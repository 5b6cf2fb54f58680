"""The ``springmass`` command line: thin commands over :mod:`springmass.app`, and the one
error boundary.

Exit codes: 0 success; 1 a numerical failure (a diverging method, a failing solver) or an
output that cannot be written; 2 bad input (a scenario file, an option), with one line per
problem and no traceback; 130 interrupted (Ctrl-C); 143 terminated (SIGTERM). Heavy
modules are imported inside the commands so that ``springmass --help`` stays fast.
"""

from __future__ import annotations

import functools
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Annotated

import typer

app = typer.Typer(
    name="springmass",
    help="Simulate spring-mass-damper oscillators from YAML scenario files.",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)

EXIT_NUMERICAL = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_TERMINATED = 143  # 128 + SIGTERM


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the process is so that it unwinds as from a Ctrl-C: partial
    temporaries removed, pool workers stopped, a one-line message (``kill``, ``docker stop``
    and supervisors send it to the main process only)."""


def _stop_requested(signum, frame):
    """SIGINT and SIGTERM in ``main``: the first one stops the command (a second one, while
    it stops, would interrupt the stopping itself, so it is ignored)."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    raise Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()


Configs = Annotated[list[Path], typer.Argument(help="Scenario files (.yaml).", show_default=False)]
Out = Annotated[Path, typer.Option("--out", "-o", help="Output folder; results go to OUT/<name>/.")]
Jobs = Annotated[
    int | None,
    typer.Option("--jobs", "-j", min=1, help="Parallel processes [default: one per core]."),
]


def _jobs(jobs: int | None) -> int:
    from .output.render import available_cpus

    return jobs or available_cpus()


def _echo(text: str = "", err: bool = False, nl: bool = True) -> None:
    """``typer.echo``, except that a closed pipe (``springmass batch | head -1``) ends the
    output only, never the work: the stream is sent to the null device from then on (as the
    Python documentation of SIGPIPE recommends) and the command goes on."""
    try:
        typer.echo(text, err=err, nl=nl)
    except BrokenPipeError:
        import os

        stream = sys.stderr if err else sys.stdout
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, stream.fileno())
        finally:
            os.close(devnull)


def _fail(code: int, lines: list[str]) -> None:
    for line in lines:
        _echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A library's warning as one ``warning:`` line, without its source line."""
    from .errors import printable

    text = str(message).strip().splitlines()[0] if str(message).strip() else category.__name__
    _echo(f"warning: {printable(text)}", err=True)


def guarded(command: Callable[..., None]) -> Callable[..., None]:
    """The error boundary: ``command``, with every expected failure turned into a message
    and an exit code (typer reads the signature through ``functools.wraps``)."""

    @functools.wraps(command)
    def bounded(*args, **kwargs) -> None:
        _run_guarded(lambda: command(*args, **kwargs))

    return bounded


def _run_guarded(action: Callable[[], None]) -> None:
    import warnings

    from .errors import ConfigError, OutputError
    from .simulation import SimulationDiverged

    # numpy's overflow/invalid RuntimeWarnings are not for users: every non-finite result is
    # detected and reported in words (a divergence, an adaptive failure, an overflow)
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    warnings.showwarning = _show_warning  # any other (matplotlib's): one `warning:` line
    try:
        action()
    except ConfigError as exc:
        _fail(EXIT_BAD_INPUT, [p.format(exc.source) for p in exc.problems])
    except SimulationDiverged as exc:
        _fail(EXIT_NUMERICAL, [str(exc)])
    except OutputError as exc:
        _fail(EXIT_NUMERICAL, [str(exc)])
    except KeyboardInterrupt as exc:
        what = "terminated" if isinstance(exc, Terminated) else "interrupted"
        _fail(
            EXIT_TERMINATED if isinstance(exc, Terminated) else EXIT_INTERRUPTED,
            [f"{what}; files already written are complete, none is partial"],
        )
    except typer.Exit:
        raise
    except Exception as exc:  # a bug in springmass: one line, unless asked for the traceback
        import os

        if os.environ.get("SPRINGMASS_TRACEBACK"):
            raise
        _fail(
            EXIT_NUMERICAL,
            [
                f"internal error ({type(exc).__name__}: {exc}); this is a bug, "
                "please report it with the scenario file (set "
                "SPRINGMASS_TRACEBACK=1 for the traceback)"
            ],
        )


def _load_with(configs: list[Path], section: str, instead: str) -> list:
    """Every scenario, each of which must have ``section`` (else bad input that points to
    the command ``instead``); a note for those that declare a study."""
    scenarios = load_all(configs)
    missing = [
        f"{s.source}: has no `{section}:` section; add one, or use `springmass {instead}`"
        for s in scenarios
        if getattr(s, section) is None
    ]
    if missing:
        _fail(EXIT_BAD_INPUT, missing)
    _note_studies(scenarios)
    return scenarios


def load_all(paths: list[Path]):
    """Load every scenario, collecting all problems of all files before failing.

    A file given twice is loaded once; two files of one ``name`` (one output folder) are
    bad input, as in ``batch``. A folder is bad input that points to ``batch``, which takes
    folders.
    """
    import shlex

    from .app.inputs import Refusal, load_each, unique_files

    def folder(path: Path) -> str:
        return (
            f"{path}: is a folder; give its scenario files ({path / '*.yaml'}), "
            f"or run them all with `springmass batch {shlex.quote(str(path))}`"
        )

    scenarios, problems = [], []
    for _, loaded in load_each(unique_files(paths), folder):
        if isinstance(loaded, Refusal):
            problems.extend(loaded.lines)
        else:
            scenarios.append(loaded)
    if problems:
        _fail(EXIT_BAD_INPUT, problems)
    return scenarios


def _report(paths) -> None:
    for path in paths:
        _echo(f"wrote {path}")


def _note_studies(scenarios) -> None:
    for scenario in scenarios:
        if scenario.study is not None:
            _echo(
                f"note: {scenario.name}: its `study:` runs under `springmass batch`; "
                "this command writes the base scenario only",
                err=True,
            )


def _warn(scenario_name: str, warnings) -> None:
    for warning in warnings:
        _echo(f"warning: {scenario_name}: {warning}", err=True)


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

    from .app import run as run_app
    from .integrators import INTEGRATORS
    from .output.writing import write_results

    if integrator is not None and integrator not in INTEGRATORS:
        _fail(
            EXIT_BAD_INPUT,
            [
                f"--integrator: unknown integrator {integrator!r}; choose "
                f"one of: {', '.join(INTEGRATORS)}"
            ],
        )
    scenarios = _load_with(configs, "simulation", instead="sweep")
    for scenario in scenarios:
        ts = run_app.simulate(scenario, integrator)
        _warn(scenario.name, ts.warnings)
        _report(write_results(out, scenario, ts=ts, jobs=_jobs(jobs)))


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

    from .app import sweep as sweep_app
    from .output.writing import write_results
    from .scenario import MAX_SWEEP_POINTS

    if points is not None and points > MAX_SWEEP_POINTS:
        _fail(
            EXIT_BAD_INPUT,
            [f"--points: {points:,} is over the limit of {MAX_SWEEP_POINTS:,} frequencies"],
        )
    scenarios = _load_with(configs, "sweep", instead="run")
    for scenario in scenarios:
        sw = sweep_app.sweep(scenario, points)
        _report(write_results(out, scenario, sw=sw, jobs=_jobs(jobs)))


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
) -> None:
    """Run every analysis of every scenario, in parallel; write OUT/index.json.

    One failing scenario does not stop the others: they finish, the failures are listed
    and the exit code is 1. With --check, exit 0 when every regenerated file matches OUT
    (numbers within a relative 1e-9), else 1 with the files that differ.
    """

    from .app import batch as batch_module
    from .app.check import check as check_all

    targets = paths or [Path("configs")]
    started = time.monotonic()
    with _progress() as progress:
        if check:
            report, differences = check_all(targets, out, _jobs(jobs), progress)
        else:
            report, differences = batch_module.run(targets, out, _jobs(jobs), progress), []
    _batch_summary(report)
    count = sum(len(o.files) for o in report.outcomes)
    if check:
        for line in differences:
            _echo(f"differs: {line}")
        if not differences and not report.failures:
            _echo(f"check: all {count} files match {out}")
    else:
        _echo(
            f"batch: {_count(len(report.outcomes), 'scenario')}, {_count(count, 'file')}, "
            f"{len(report.failures)} failed; results in {out} "
            f"({time.monotonic() - started:.1f} s)"
        )
    if report.failures or differences:
        raise typer.Exit(EXIT_NUMERICAL)


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _batch_summary(report) -> None:
    for outcome in report.outcomes:
        for warning in outcome.warnings:
            _echo(f"warning: {outcome.name}: {warning}", err=True)
    if report.failures:
        width = max(len("scenario"), *(len(o.name) for o in report.failures))
        _echo(f"\n{len(report.failures)} of {len(report.outcomes)} scenarios failed:", err=True)
        _echo(f"  {'scenario'.ljust(width)}  message", err=True)
        for outcome in report.failures:
            _echo(f"  {outcome.name.ljust(width)}  {outcome.error}", err=True)


class _progress:
    """A rich progress bar on a terminal; one plain line per scenario otherwise."""

    def __enter__(self):
        from .app.batch import is_terminal

        self.bar = None
        if is_terminal():
            from rich.progress import Progress

            self.bar = Progress(transient=True)
            self.bar.start()
            self.task = self.bar.add_task("scenarios", total=None)
        return self

    def __call__(self, outcome, done: int, total: int) -> None:
        status = "FAILED" if outcome.error else f"{len(outcome.files)} files"
        if self.bar is not None:
            self.bar.update(
                self.task, completed=done, total=total, description=f"{outcome.name}: {status}"
            )
        else:
            _echo(f"[{done}/{total}] {outcome.name}: {status}")

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()
        return False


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

    from .app.compare import run_compare
    from .comparison import check_integrators, check_steps

    names = [n.strip() for n in integrators.split(",") if n.strip()] if integrators else None
    try:
        values = [float(v) for v in steps.split(",")] if steps else None
    except ValueError:
        _fail(EXIT_BAD_INPUT, [f"--steps: {steps!r} must be comma-separated numbers in s"])
    (scenario,) = load_all([config])
    if scenario.simulation is None:
        _fail(EXIT_BAD_INPUT, [f"{scenario.source}: compare needs a `simulation:` section"])
    duration = scenario.simulation.duration
    for option, check in (  # each option on its own, so that an error names its option
        ("--integrators", lambda: names is None or check_integrators(names)),
        ("--steps", lambda: values is None or check_steps(values, duration)),
    ):
        try:
            check()
        except ValueError as exc:
            _fail(EXIT_BAD_INPUT, [f"{option}: {exc}"])
    try:
        paths, table = run_compare(scenario, out, names, values, jobs=_jobs(jobs))
    except ValueError as exc:  # the options passed: what is left is the scenario's
        _fail(EXIT_BAD_INPUT, [f"{scenario.source}: {exc}"])
    _echo(table, nl=False)
    _report(paths)


@app.command()
@guarded
def validate(configs: Configs) -> None:
    """Check scenario files without running them."""

    for scenario in load_all(configs):
        _warn(scenario.name, scenario.run_warnings())  # as `run` warns
        _echo(f"ok {scenario.source} ({scenario.name})")


@app.command()
def integrators() -> None:
    """List the integrators and their properties."""
    from .integrators import INTEGRATORS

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
        _echo("  ".join(c.ljust(w) for c, w in zip(row, widths)) + "  " + row[-1])


def main() -> None:
    """Entry point of the ``springmass`` console script.

    The problems springmass solves are small matrices: one BLAS thread is fastest, and
    numpy's and scipy's separate OpenBLAS pools otherwise contend for the cores (measured:
    a 4x4 expm taking 8 ms instead of 10 us). A user's own setting wins.
    """
    import os
    import signal

    from .output.environment import prepare_matplotlib

    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(variable, "1")
    prepare_matplotlib()  # before matplotlib is imported: Agg, a cache folder, its log
    signal.signal(signal.SIGINT, _stop_requested)
    signal.signal(signal.SIGTERM, _stop_requested)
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
