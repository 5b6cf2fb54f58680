"""``springmass animate``: a scenario's time simulation drawn moving, as a GIF (and mp4).

Frame ``i`` (of ``round(duration * fps / speed)``) shows the simulated time
``t_i = i * speed / fps``: ``speed`` simulated seconds pass per second of the animation.
The run is the scenario's own (its integrator and step); its first initial state is
drawn, linearly interpolated to the frame times. Under ``base:`` the run's states are
relative to the ground (``z = x - r y``, as in ``timeseries.csv``); the drawing shows the
absolute motion ``z + r y`` of the blocks over the ground's ``y(t)``
(:meth:`springmass.base_excitation.BaseExcitation.displacement`), the trace ``z``.

The frames of one animation are held in memory until the GIF is written (1 byte a pixel,
360 kB a frame), so an animation has at most :data:`MAX_FRAMES` frames, refused before
anything is computed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..output.movie import MAX_FPS
from ..scenario import Scenario
from .arguments import DEFAULT_OUT, require_scenario

#: Most frames of one animation: 30 s at 30 fps (~330 MB of frames at the most).
MAX_FRAMES = 900
#: The files ``animate`` writes into ``OUT/<name>/``.
FILES = ("animation.gif", "animation.mp4")


@dataclass(frozen=True)
class Motion:
    """What an animation shows, frame by frame.

    Attributes
    ----------
    t : ndarray, shape (f,)
        Frame times [s].
    x : ndarray, shape (f, n)
        The run's displacements at the frame times [m] (relative to the ground under
        base excitation).
    absolute : ndarray, shape (f, n)
        Displacements drawn: ``x + r y`` [m].
    ground : ndarray, shape (f,)
        The ground's displacement ``y`` [m] (zeros without ``base:``).
    influence : ndarray, shape (n,)
        ``r``: how the ground moves each DOF [-] (ones without ``base:``).
    run_t : ndarray, shape (k,)
        The run's output times [s]; ``run_x`` its displacements, shape (k, n) [m].
    interval : float
        Simulated time between frames [s].
    base : bool
        Whether the scenario is base-excited.
    """

    t: np.ndarray
    x: np.ndarray
    absolute: np.ndarray
    ground: np.ndarray
    influence: np.ndarray
    run_t: np.ndarray
    run_x: np.ndarray
    interval: float
    base: bool


def check_options(fps: int, speed: float) -> None:
    """``ValueError`` naming ``fps`` or ``speed`` when out of range."""
    if not (isinstance(fps, int) and 1 <= fps <= MAX_FPS):
        raise ValueError(f"`fps` must be a whole number from 1 to {MAX_FPS}; got {fps!r}")
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"`speed` must be a finite number > 0; got {speed!r}")


def frame_count(duration: float, fps: int, speed: float) -> int:
    """Frames of an animation of ``duration`` simulated seconds: ``duration / speed * fps``
    rounded; ``ValueError`` (saying what to change) when over :data:`MAX_FRAMES` or < 2."""
    check_options(fps, speed)
    count = round(duration * fps / speed)
    if count > MAX_FRAMES:
        raise ValueError(
            f"{duration:g} s at --speed {speed:g} and --fps {fps} is {count:,} frames, over "
            f"the limit of {MAX_FRAMES:,}; use --speed {duration * fps / MAX_FRAMES:.3g} "
            f"or more, or --fps {math.floor(MAX_FRAMES * speed / duration)} or less"
        )
    if count < 2:
        raise ValueError(
            f"{duration:g} s at --speed {speed:g} and --fps {fps} is {count} frame; "
            f"use --speed {duration * fps / 2:.3g} or less"
        )
    return count


def motion(scenario: Scenario, ts, fps: int, speed: float) -> Motion:
    """The :class:`Motion` of ``ts`` (a run of ``scenario``) at ``fps`` and ``speed``."""
    count = frame_count(scenario.simulation.duration, fps, speed)
    interval = speed / fps
    t = np.arange(count) * interval
    run_x = ts.x[0]
    x = np.column_stack([np.interp(t, ts.t, run_x[:, j]) for j in range(ts.n_dof)])
    base = scenario.case.base
    r = np.ones(ts.n_dof) if base is None else base.influence
    ground = np.zeros(count) if base is None else base.displacement(t)
    absolute = x + np.outer(ground, r)
    return Motion(t, x, absolute, ground, r, ts.t, run_x, interval, base is not None)


def animation_figure(scenario: Scenario, ts, fps: int, speed: float):
    """The :class:`~springmass.output.figures.animation.AnimationFigure` of ``ts`` (a run
    of ``scenario``) at ``fps`` and ``speed``."""
    from ..output import scene
    from ..output.figures.animation import AnimationFigure

    move = motion(scenario, ts, fps, speed)
    system = ts.system
    lay = scene.layout(system.M, system.C, system.K)
    title = scenario.title or scenario.name
    subtitle = (
        f"{speed:g} s of simulation per second{'' if speed == 1 else ' of animation'}"
        f"   |   {fps} fps   |   {ts.integrator}, step {ts.step:g} s"
    )
    return AnimationFigure(lay, move, title, subtitle)


def animate(
    scenario: Scenario, out: Path = DEFAULT_OUT, fps: int = 30, speed: float = 1.0
) -> tuple[list[Path], list[str], list[str]]:
    """Simulate ``scenario`` and write ``OUT/<name>/animation.gif`` (and ``animation.mp4``
    when ffmpeg is on PATH); ``(paths, warnings, notes)``: the run's warnings, and what
    the user should know of the animation.

    Raises
    ------
    ValueError
        No ``simulation:`` section, options out of range, too many frames: before any work.
    """
    from ..output.files import write_files
    from ..output.movie import encode, find_ffmpeg, palette_of
    from ..output.paths import result_folder
    from .run import simulate
    from .simulate import simulation_inputs

    require_scenario(scenario)
    if scenario.simulation is None:
        raise ValueError(
            f"{scenario.source}: has no `simulation:` section; animate draws a time simulation"
        )
    simulation_inputs(scenario)  # a large model's run has no whole state to draw
    count = frame_count(scenario.simulation.duration, fps, speed)
    result_folder(Path(out), scenario.name, create=False)  # refuse a bad --out now
    ts = simulate(scenario)
    notes = []
    if ts.n_initial > 1:
        notes.append(f"{ts.n_initial} initial states: the first one is animated")
    figure = animation_figure(scenario, ts, fps, speed)
    palette = palette_of(figure.frame(count - 1))  # the last frame shows every colour
    ffmpeg = find_ffmpeg()
    files, encode_notes = encode(figure.frame, count, fps, palette, ffmpeg)
    notes += encode_notes
    if ffmpeg is None:
        notes.append("no ffmpeg on PATH: animation.mp4 not written")
    folder = result_folder(Path(out), scenario.name)
    written = write_files(folder, files)
    stale = folder / "animation.mp4"
    if "animation.mp4" not in files and stale.is_file() and not stale.is_symlink():
        stale.unlink()  # an earlier run's, which this GIF no longer matches
        notes.append(f"removed {stale}: it showed an earlier run")
    return written, list(ts.warnings), notes
