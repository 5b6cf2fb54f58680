"""``batch``'s progress bar (when stderr is a terminal) and its closing table."""

from __future__ import annotations

from .boundary import echo


def count_of(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def batch_summary(report) -> None:
    for outcome in report.outcomes:
        for warning in outcome.warnings:
            echo(f"warning: {outcome.name}: {warning}", err=True)
    if report.failures:
        width = max(len("scenario"), *(len(o.name) for o in report.failures))
        echo(f"\n{len(report.failures)} of {len(report.outcomes)} scenarios failed:", err=True)
        echo(f"  {'scenario'.ljust(width)}  message", err=True)
        for outcome in report.failures:
            echo(f"  {outcome.name.ljust(width)}  {outcome.error}", err=True)


class progress_bar:
    """A rich progress bar on a terminal; one plain line per scenario otherwise."""

    def __enter__(self):
        from ..app.batch import is_terminal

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
            echo(f"[{done}/{total}] {outcome.name}: {status}")

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()
        return False
