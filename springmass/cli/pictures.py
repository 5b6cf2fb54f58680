"""``springmass animate`` and ``springmass report``: thin commands over
:mod:`springmass.app.animate` and :mod:`springmass.app.report` (registered in ``cli``)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .boundary import EXIT_BAD_INPUT, echo, fail, guarded
from .options import command
from .scenarios import load_all


def warn(scenario_name: str, warnings) -> None:
    for warning in warnings:
        echo(f"warning: {scenario_name}: {warning}", err=True)


def report_written(paths) -> None:
    for path in paths:
        echo(f"wrote {path}")


@command()
@guarded
def animate(
    config: Annotated[Path, typer.Argument(help="One scenario file.", show_default=False)],
    out: Annotated[
        Path, typer.Option("--out", "-o", help="Output folder; results go to OUT/<name>/.")
    ] = Path("outputs"),
    fps: Annotated[int, typer.Option(help="Frames per second of the animation, 1 to 50.")] = 30,
    speed: Annotated[
        float, typer.Option(help="Simulated seconds per second of the animation.")
    ] = 1.0,
) -> None:
    """Draw a time simulation moving: OUT/<name>/animation.gif (and .mp4 with ffmpeg).

    The masses as blocks on a line, springs, dashpots, walls and a moving ground, over the
    displacement trace. At most 900 frames (duration / speed x fps): raise --speed or
    lower --fps for a long run.
    """
    from ..app import animate as animate_app

    for option, check in (
        ("--fps", lambda: animate_app.check_options(fps, 1.0)),
        ("--speed", lambda: animate_app.check_options(1, speed)),
    ):
        try:
            check()
        except ValueError as exc:
            fail(EXIT_BAD_INPUT, [f"{option}: {exc}"])
    (scenario,) = load_all([config])
    if scenario.simulation is None:
        fail(EXIT_BAD_INPUT, [f"{scenario.source}: animate needs a `simulation:` section"])
    from ..app.simulate import modal_only

    if modal_only(scenario):
        fail(
            EXIT_BAD_INPUT, [f"{scenario.source}: animate draws every mass; {modal_only(scenario)}"]
        )
    try:
        animate_app.frame_count(scenario.simulation.duration, fps, speed)
    except ValueError as exc:
        fail(EXIT_BAD_INPUT, [f"{scenario.source}: {exc}"])
    if scenario.study is not None:
        echo(
            f"note: {scenario.name}: its `study:` is not animated; this draws the base scenario",
            err=True,
        )
    paths, warnings, notes = animate_app.animate(scenario, out, fps, speed)
    warn(scenario.name, warnings)
    for note in notes:
        echo(f"note: {scenario.name}: {note}", err=True)
    report_written(paths)


@command()
@guarded
def report(
    out: Annotated[
        Path, typer.Argument(help="A batch's output folder (with index.json).", show_default=False)
    ],
) -> None:
    """Write OUT/report.html: one offline page of a whole batch output folder.

    An index of the scenarios, then each one's title, system, modes, resonances,
    warnings, figures and tables, from OUT/index.json and OUT/<name>/summary.json.
    """
    from ..app.report import write_report

    try:
        path = write_report(out)
    except ValueError as exc:  # not a batch folder, an unreadable index
        fail(EXIT_BAD_INPUT, [str(exc)])
    report_written([path])
