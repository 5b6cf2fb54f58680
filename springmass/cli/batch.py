"""``batch``: every analysis of every scenario of a project, in parallel (and ``--check``)."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer

from .boundary import EXIT_BAD_INPUT, EXIT_NUMERICAL, echo, fail, guarded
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
from .progress import batch_summary, count_of, progress_bar
from .voice import print_json, scenario_entry


@command()
@guarded
def batch(
    paths: Annotated[
        list[Path] | None,
        typer.Argument(
            help="Scenario files or folders [default: configs].",
            show_default=False,
            metavar="[PATH]...",
        ),
    ] = None,
    out: Out = Path("outputs"),
    jobs: Jobs = None,
    check: Annotated[
        bool,
        typer.Option(
            "--check",
            help="Regenerate into a temporary folder and compare with DIR; change nothing.",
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
            metavar="ADDRESS",
        ),
    ] = None,
    report_page: Annotated[
        bool, typer.Option("--report", help="Then write DIR/report.html (see `report`).")
    ] = False,
    sets: Sets = None,
    formats: Formats = None,
    dpi: Dpi = None,
    as_json: Json = False,
    quiet: Quiet = False,
    verbose: Verbose = False,
) -> None:
    """Run every analysis of every scenario, in parallel; write DIR/index.json.

    One failing scenario does not stop the others: they finish, the failures are listed
    and the exit code is 1 (a file that a --set does not fit is such a failure). With
    --check, exit 0 when every regenerated file matches DIR (numbers within a relative
    1e-9), else 1 with the files that differ.
    """
    from ..app import batch as batch_module
    from ..app.check import check as check_all

    say = voice(quiet, verbose, as_json)
    if check and report_page:
        fail(
            EXIT_BAD_INPUT,
            [
                "--report: --check changes nothing in DIR; run `springmass "
                "report DIR` once the check passes"
            ],
        )
    targets = paths or [Path("configs")]
    changes = overrides(sets, formats, dpi)
    started = time.monotonic()
    with progress_bar(say) as progress:
        if check:
            report, differences = check_all(
                targets, out, jobs_or_cores(jobs), progress, changes, scheduler
            )
        else:
            report = batch_module.run(
                targets, out, jobs_or_cores(jobs), progress, changes, scheduler
            )
            differences = []
    batch_summary(report, say)
    count = sum(len(o.files) for o in report.outcomes)
    if check:
        for line in differences:  # the check's findings: said even under --quiet
            echo(f"differs: {line}", err=say.json)
        if not differences and not report.failures:
            say.say(f"check: all {count} files match {out}")
    else:
        say.say(
            f"batch: {count_of(len(report.outcomes), 'scenario')}, {count_of(count, 'file')}, "
            f"{len(report.failures)} failed; results in {out} "
            f"({time.monotonic() - started:.1f} s)"
        )
    if as_json:  # --check: the files as they are in DIR, which the check compared
        entries = [
            scenario_entry(
                o.name,
                o.source,
                [out / p.relative_to(report.out) for p in o.files] if check else o.files,
                o.warnings,
                o.error,
            )
            for o in report.outcomes
        ]
        extra = {"differences": differences} if check else {}
        print_json("batch", entries, out=str(out), failed=len(report.failures), **extra)
    if report_page and not check:  # of what is in DIR now, failures included
        from ..app.report import write_report

        path = write_report(out)
        say.say(f"wrote {path}")
    if report.failures or differences:
        raise typer.Exit(EXIT_NUMERICAL)
