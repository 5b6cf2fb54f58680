"""``batch``'s progress bar (when stderr is a terminal) and its closing table."""

from __future__ import annotations

from .boundary import echo
from .voice import Voice


def count_of(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def batch_summary(report, say: Voice) -> None:
    """Every warning, and the table of the scenarios that failed (stderr, always)."""
    for outcome in report.outcomes:
        say.warn(outcome.name, outcome.warnings)
    if report.failures:
        width = max(len("scenario"), *(len(o.name) for o in report.failures))
        echo(f"\n{len(report.failures)} of {len(report.outcomes)} scenarios failed:", err=True)
        echo(f"  {'scenario'.ljust(width)}  message", err=True)
        for outcome in report.failures:
            echo(f"  {outcome.name.ljust(width)}  {outcome.error}", err=True)


class progress_bar:
    """A rich progress bar on a terminal; one plain line per scenario otherwise (none
    under ``--quiet``; each file written too under ``--verbose``)."""

    def __init__(self, say: Voice):
        self.say = say

    def __enter__(self):
        from ..app.batch import is_terminal

        self.bar = None
        if is_terminal() and self.say.level >= 1:
            from rich.console import Console
            from rich.progress import Progress

            # on stderr, beside the other messages: stdout may be --json's alone
            self.bar = Progress(transient=True, console=Console(stderr=True))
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
            self.say.say(f"[{done}/{total}] {outcome.name}: {status}")
        for path in sorted(outcome.files):
            self.say.detail(f"wrote {path}")

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()
        return False
