"""The scenarios a command runs: every file loaded and checked before anything runs, and
what the command tells about them (notes, warnings, files written).
"""

from __future__ import annotations

from pathlib import Path

from .boundary import EXIT_BAD_INPUT, echo, fail


def load_with(configs: list[Path], section: str, instead: str) -> list:
    """Every scenario, each of which must have ``section`` (else bad input that points to
    the command ``instead``); a note for those that declare a study."""
    scenarios = load_all(configs)
    missing = [
        f"{s.source}: has no `{section}:` section; add one, or use `springmass {instead}`"
        for s in scenarios
        if getattr(s, section) is None
    ]
    if missing:
        fail(EXIT_BAD_INPUT, missing)
    _note_studies(scenarios)
    return scenarios


def load_all(paths: list[Path]):
    """Load every scenario, collecting all problems of all files before failing.

    A file given twice is loaded once; two files of one ``name`` (one output folder) are
    bad input, as in ``batch``. A folder is bad input that points to ``batch``, which takes
    folders.
    """
    import shlex

    from ..app.inputs import Refusal, load_each, unique_files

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
        fail(EXIT_BAD_INPUT, problems)
    return scenarios


def report_written(paths) -> None:
    for path in paths:
        echo(f"wrote {path}")


def _note_studies(scenarios) -> None:
    for scenario in scenarios:
        if scenario.study is not None:
            echo(
                f"note: {scenario.name}: its `study:` runs under `springmass batch`; "
                "this command writes the base scenario only",
                err=True,
            )


def warn(scenario_name: str, warnings) -> None:
    for warning in warnings:
        echo(f"warning: {scenario_name}: {warning}", err=True)
