"""The command line's one error boundary: exit codes, the one-line messages of every
problem, signals and warnings; the library raises, only this exits.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable

import typer

EXIT_NUMERICAL = 1


EXIT_BAD_INPUT = 2


EXIT_INTERRUPTED = 130  # 128 + SIGINT


EXIT_TERMINATED = 143  # 128 + SIGTERM


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the process is so that it unwinds as from a Ctrl-C: partial
    temporaries removed, pool workers stopped, a one-line message (``kill``, ``docker stop``
    and supervisors send it to the main process only)."""


def stop_requested(signum, frame):
    """SIGINT and SIGTERM in ``main``: the first one stops the command (a second one, while
    it stops, would interrupt the stopping itself, so it is ignored)."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    raise Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()


def echo(text: str = "", err: bool = False, nl: bool = True) -> None:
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


def fail(code: int, lines: list[str]) -> None:
    for line in lines:
        echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A library's warning as one ``warning:`` line, without its source line."""
    from ..errors import printable

    text = str(message).strip().splitlines()[0] if str(message).strip() else category.__name__
    echo(f"warning: {printable(text)}", err=True)


def guarded(command: Callable[..., None]) -> Callable[..., None]:
    """The error boundary: ``command``, with every expected failure turned into a message
    and an exit code (typer reads the signature through ``functools.wraps``)."""

    @functools.wraps(command)
    def bounded(*args, **kwargs) -> None:
        _run_guarded(lambda: command(*args, **kwargs))

    return bounded


def _run_guarded(action: Callable[[], None]) -> None:
    import warnings

    from ..errors import ConfigError, OutputError, SchedulerError
    from ..nonlinear.harmonic_balance import NotConverged
    from ..simulation import SimulationDiverged

    # numpy's overflow/invalid RuntimeWarnings are not for users: every non-finite result is
    # detected and reported in words (a divergence, an adaptive failure, an overflow)
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    warnings.showwarning = _show_warning  # any other (matplotlib's): one `warning:` line
    try:
        action()
    except ConfigError as exc:
        fail(EXIT_BAD_INPUT, [p.format(exc.source) for p in exc.problems])
    except SimulationDiverged as exc:
        fail(EXIT_NUMERICAL, [str(exc)])
    except NotConverged as exc:  # a harmonic-balance sweep with no solution to follow
        fail(EXIT_NUMERICAL, [str(exc)])
    except OutputError as exc:
        fail(EXIT_NUMERICAL, [str(exc)])
    except SchedulerError as exc:
        fail(EXIT_BAD_INPUT, [str(exc)])
    except KeyboardInterrupt as exc:
        what = "terminated" if isinstance(exc, Terminated) else "interrupted"
        fail(
            EXIT_TERMINATED if isinstance(exc, Terminated) else EXIT_INTERRUPTED,
            [f"{what}; files already written are complete, none is partial"],
        )
    except typer.Exit:
        raise
    except Exception as exc:  # a bug in springmass: one line, unless asked for the traceback
        import os

        if os.environ.get("SPRINGMASS_TRACEBACK"):
            raise
        fail(
            EXIT_NUMERICAL,
            [
                f"internal error ({type(exc).__name__}: {exc}); this is a bug, "
                "please report it with the scenario file (set "
                "SPRINGMASS_TRACEBACK=1 for the traceback)"
            ],
        )
