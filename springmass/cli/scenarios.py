"""The scenarios a command runs: every file loaded (with the ``--set`` overrides) and
checked before anything runs."""

from __future__ import annotations

from pathlib import Path

from .boundary import EXIT_BAD_INPUT, fail


def load_with(configs: list[Path], section: str, instead: str, overrides=()) -> list:
    """Every scenario, each of which must have ``section`` (else bad input that points to
    the command ``instead``)."""
    scenarios = load_all(configs, overrides)
    missing = [
        f"{s.source}: has no `{section}:` section; add one, or use `springmass {instead}`"
        for s in scenarios
        if getattr(s, section) is None
    ]
    if missing:
        fail(EXIT_BAD_INPUT, missing)
    return scenarios


def load_all(paths: list[Path], overrides=()):
    """Load every scenario (each with ``overrides``), collecting all problems of all files
    before failing.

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
    for _, loaded in load_each(unique_files(paths), folder, overrides):
        if isinstance(loaded, Refusal):
            problems.extend(loaded.lines)
        else:
            scenarios.append(loaded)
    if problems:
        fail(EXIT_BAD_INPUT, problems)
    return scenarios
