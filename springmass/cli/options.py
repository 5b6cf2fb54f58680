"""The typer application and what its commands share: the scenario arguments, ``--out``,
``--jobs``, ``--set``, and how much they say (``--json``, ``--quiet``, ``--verbose``)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from typer.core import TyperArgument, TyperCommand

from .boundary import EXIT_BAD_INPUT, fail
from .voice import Voice

__all__ = [
    "Configs",
    "Dpi",
    "Formats",
    "Jobs",
    "Json",
    "Out",
    "Quiet",
    "Sets",
    "Verbose",
    "app",
    "command",
]


def _version(value: bool) -> None:
    if value:
        from .. import __version__

        typer.echo(f"springmass {__version__}")
        raise typer.Exit()


app = typer.Typer(
    name="springmass",
    help="Simulate spring-mass-damper oscillators from YAML scenario files.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)


class _Argument(TyperArgument):
    """An argument shown by its metavar alone (``CONFIG...``), as click shows one; typer
    writes ``{CONFIG...}...`` in the usage line and adds ``<list[Path]>`` to the help."""

    def _usage_display_name(self) -> str:
        return self.metavar or self.name.upper()

    def display_type(self, ctx) -> str:
        return ""


class _Command(TyperCommand):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        for param in self.params:
            if type(param) is TyperArgument:
                param.__class__ = _Argument


def command():
    """``@command()``: ``app.command()`` with arguments that read well in the help."""
    return app.command(cls=_Command)


@app.callback()
def _main(
    version: Annotated[
        bool,
        typer.Option(
            "--version", is_eager=True, callback=_version, help="Show the version and exit."
        ),
    ] = False,
) -> None:
    """Simulate spring-mass-damper oscillators from YAML scenario files."""


Configs = Annotated[
    list[Path],
    typer.Argument(help="Scenario files (.yaml).", show_default=False, metavar="CONFIG..."),
]
Out = Annotated[
    Path,
    typer.Option("--out", "-o", metavar="DIR", help="Output folder; results go to DIR/<name>/."),
]
Jobs = Annotated[
    int | None,
    typer.Option(
        "--jobs", "-j", min=1, metavar="N", help="Parallel processes [default: one per core]."
    ),
]
Sets = Annotated[
    list[str] | None,
    typer.Option(
        "--set",
        metavar="KEY=VALUE",
        show_default=False,
        help="Override a scenario field by its dotted path, the value read as YAML "
        "(--set system.damping_ratio=0.1, --set forcing.0.amplitude=2, "
        "--set 'forcing=[{type: step, amplitude: 1}]'); repeatable, applied in order "
        "to every scenario before it is validated.",
    ),
]
Formats = Annotated[
    list[str] | None,
    typer.Option(
        "--format",
        metavar="FORMAT",
        show_default=False,
        help="Figure formats: png, svg, pdf; repeatable or a comma list (--format png,svg); "
        "replaces plots.format [default: png].",
    ),
]
Dpi = Annotated[
    int | None,
    typer.Option(
        "--dpi",
        metavar="N",
        show_default=False,
        help="Resolution of the PNG figures [dots per inch]; replaces plots.dpi [default: 100].",
    ),
]
Json = Annotated[
    bool,
    typer.Option(
        "--json",
        help="Print the summary of every scenario and the files written as one JSON "
        "document on stdout (messages go to stderr).",
    ),
]
Quiet = Annotated[bool, typer.Option("--quiet", "-q", help="Print only warnings and errors.")]
Verbose = Annotated[
    bool, typer.Option("--verbose", "-v", help="Also print what each scenario took.")
]


def jobs_or_cores(jobs: int | None) -> int:
    from ..output.render import available_cpus

    return jobs or available_cpus()


def overrides(
    sets: list[str] | None, formats: list[str] | None = None, dpi: int | None = None
) -> tuple:
    """The ``--set`` options as :class:`~springmass.scenario.overrides.Override`; bad input
    naming the option for one that is no ``KEY=VALUE`` of a readable value. ``--format``
    and ``--dpi`` follow as ``plots.format`` and ``plots.dpi``, so that they win over the
    file and ``--set`` and are checked by the same rules, the error naming the option."""
    from ..scenario.overrides import Override, parse_override

    parsed, problems = [], []
    for text in sets or ():
        try:
            parsed.append(parse_override(text))
        except ValueError as exc:
            problems.append(f"--set {text}: {exc}")
    if problems:
        fail(EXIT_BAD_INPUT, problems)
    if formats:
        chosen = [f.strip() for text in formats for f in text.split(",")]
        flag = "--format " + ",".join(chosen)
        text = f"plots.format=[{', '.join(chosen)}]"
        parsed.append(Override("plots.format", chosen, text, flag=flag))
    if dpi is not None:
        parsed.append(Override("plots.dpi", dpi, f"plots.dpi={dpi}", flag=f"--dpi {dpi}"))
    return tuple(parsed)


def voice(quiet: bool, verbose: bool, json: bool = False) -> Voice:
    if quiet and verbose:
        fail(EXIT_BAD_INPUT, ["--quiet and --verbose exclude each other; give one"])
    return Voice(level=0 if quiet else (2 if verbose else 1), json=json)
