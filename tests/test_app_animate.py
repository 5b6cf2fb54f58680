"""``springmass animate``: frames, block positions, ground motion, bytes and refusals."""

from __future__ import annotations

import hashlib
import shutil

import numpy as np
import pytest
from cli_runner import invoke
from PIL import Image

from springmass import load_scenario
from springmass.app import animate as anim
from springmass.app.run import simulate
from springmass.output import movie
from springmass.output.figures.style import dof_color

CHAIN = """\
name: chain
title: "Three masses between two walls"
system:
  chain: {masses: [1.0, 1.0, 1.0], springs: [40, 40, 40, 40], dampers: [0.2, 0.2, 0.2, 0.2]}
initial: {displacement: [0.02, 0.0, -0.01], velocity: [0, 0, 0]}
simulation: {duration: 2.0, step: 0.01, integrator: rk4}
"""

BASE = """\
name: shaken
system: {mass: 1.0, stiffness: 100.0, damping: 1.0}
base:
  displacement: {type: harmonic, amplitude: 0.01, frequency: 3.0}
simulation: {duration: 2.0, step: 0.01, integrator: exact}
"""


@pytest.fixture
def chain(tmp_path):
    path = tmp_path / "chain.yaml"
    path.write_text(CHAIN)
    return load_scenario(path)


def test_frame_count_is_duration_over_speed_times_fps():
    assert anim.frame_count(10.0, 30, 1.0) == 300
    assert anim.frame_count(10.0, 30, 2.0) == 150
    assert anim.frame_count(40.0, 10, 0.5) == 800
    motion_t = np.arange(anim.frame_count(10.0, 30, 2.0)) * (2.0 / 30)
    assert motion_t[-1] < 10.0


@pytest.mark.parametrize(
    "duration, fps, speed, message",
    [
        (
            40.0,
            30,
            1.0,
            r"1,200 frames, over the limit of 900; use --speed 1.33 or more, or "
            r"--fps 22 or less",
        ),
        (0.01, 30, 1.0, r"is 0 frame; use --speed 0.15 or less"),
    ],
)
def test_too_many_or_too_few_frames_are_refused(duration, fps, speed, message):
    with pytest.raises(ValueError, match=message):
        anim.frame_count(duration, fps, speed)


@pytest.mark.parametrize(
    "fps, speed, message",
    [
        (0, 1.0, r"`fps` must be a whole number from 1 to 50; got 0"),
        (51, 1.0, r"`fps` must be a whole number from 1 to 50; got 51"),
        (30, 0.0, r"`speed` must be a finite number > 0; got 0.0"),
        (30, float("inf"), r"`speed` must be a finite number > 0; got inf"),
    ],
)
def test_options_out_of_range_name_themselves(fps, speed, message):
    with pytest.raises(ValueError, match=message):
        anim.check_options(fps, speed)


def test_gif_frame_times_add_up_to_the_animation_length():
    for count, fps in ((300, 30), (7, 3), (100, 50)):
        durations = movie.frame_durations(count, fps)
        assert len(durations) == count and all(d % 10 == 0 and d >= 20 for d in durations)
        assert sum(durations) == round(100 * count / fps) * 10
    assert movie.frame_durations(6, 30) == [30, 40, 30, 30, 40, 30]


def test_the_gif_has_every_frame_for_as_long_as_the_run_lasts(chain, tmp_path):
    paths, warnings, _ = anim.animate(chain, tmp_path, fps=10, speed=0.5)
    gif = tmp_path / "chain" / "animation.gif"
    assert gif in paths and warnings == []
    with Image.open(gif) as im:
        assert im.n_frames == 40 and im.size == (800, 450)  # 2 s / 0.5 x 10 fps
        total = 0
        for k in range(im.n_frames):
            im.seek(k)
            total += im.info["duration"]
    assert total == 4000  # ms: 2 s of simulation at half speed
    assert im.info.get("loop") == 0


def test_the_same_run_gives_the_same_bytes(chain, tmp_path):
    digests = set()
    for k in range(2):
        anim.animate(chain, tmp_path / str(k), fps=10, speed=1.0)
        folder = tmp_path / str(k) / "chain"
        digests.add(
            tuple(hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir()))
        )
    assert len(digests) == 1


def _figure(scenario, fps=10, speed=1.0):
    ts = simulate(scenario)
    figure = anim.animation_figure(scenario, ts, fps, speed)
    return figure, figure.motion, ts


def test_blocks_are_drawn_where_the_simulated_displacement_puts_them(chain):
    figure, move, ts = _figure(chain)
    assert move.t.size == 20
    for i in (0, 7, 19):
        # the geometry: rest position plus the drawing scale times x(t_i)
        centres, ground = figure.geometry(i)
        x_i = np.array([np.interp(move.t[i], ts.t, ts.x[0, :, j]) for j in range(3)])
        np.testing.assert_allclose(centres[:, 0], [1, 2, 3] + figure.scale * x_i, rtol=1e-12)
        assert ground == 0.0
        # the pixels: each block's face colour, found in the scene, centred where it belongs
        pixels = figure.frame(i)[:, :, :3].copy()
        top = int(figure.fig.bbox.height - figure.ax.bbox.y1)
        bottom = int(figure.fig.bbox.height - figure.ax.bbox.y0)
        for j in range(3):
            colour = np.array([int(dof_color(j)[k : k + 2], 16) for k in (1, 3, 5)])
            rows, cols = np.nonzero(np.all(pixels[top:bottom] == colour, axis=2))
            assert cols.size > 500
            expected = figure.pixel_of(centres[j])
            assert abs(cols.mean() - expected[0]) < 1.0
            assert abs(rows.mean() + top - expected[1]) < 1.0


def test_under_base_excitation_the_ground_and_the_blocks_move_with_it(tmp_path):
    path = tmp_path / "shaken.yaml"
    path.write_text(BASE)
    figure, move, ts = _figure(load_scenario(path))
    np.testing.assert_allclose(move.ground, 0.01 * np.cos(3.0 * move.t), rtol=1e-12)
    z = np.interp(move.t, ts.t, ts.x[0, :, 0])
    np.testing.assert_allclose(move.x[:, 0], z, rtol=1e-12)
    np.testing.assert_allclose(move.absolute[:, 0], z + move.ground, rtol=1e-12)
    assert figure.scale == figure.ground_scale  # comparable motions: the true picture
    for i in (0, 5):
        centres, ground = figure.geometry(i)
        assert ground == pytest.approx(figure.scale * move.ground[i], rel=1e-12)
        np.testing.assert_allclose(centres[0, 0], 1 + figure.scale * move.absolute[i, 0])
    first = figure.frame(0)[:, :, :3].copy()  # a frame is a view of the canvas
    assert not np.array_equal(first, figure.frame(10)[:, :, :3])


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="no ffmpeg on PATH")
def test_an_mp4_comes_with_ffmpeg_and_is_deterministic(chain, tmp_path):
    first = anim.animate(chain, tmp_path / "a", fps=10)[0]
    again = anim.animate(chain, tmp_path / "b", fps=10)[0]
    mp4 = [p for p in first if p.name == "animation.mp4"]
    assert mp4 and mp4[0].read_bytes()[4:8] == b"ftyp"
    assert [p.read_bytes() for p in first] == [p.read_bytes() for p in again]


def test_without_ffmpeg_the_gif_alone_is_written_and_said_so(chain, tmp_path, monkeypatch):
    monkeypatch.setattr(movie, "find_ffmpeg", lambda: None)
    (tmp_path / "chain").mkdir()
    (tmp_path / "chain" / "animation.mp4").write_bytes(b"old")
    paths, _, notes = anim.animate(chain, tmp_path, fps=10)
    assert [p.name for p in paths] == ["animation.gif"]
    assert "no ffmpeg on PATH: animation.mp4 not written" in notes
    assert not (tmp_path / "chain" / "animation.mp4").exists()


def test_the_palette_frame_keeps_every_block_colour(chain):
    figure, move, _ = _figure(chain)
    palette = movie.palette_of(figure.frame(move.t.size - 1))
    rgb = Image.frombuffer("RGBA", (800, 450), figure.frame(3), "raw", "RGBA", 0, 1)
    quantised = np.array(rgb.convert("RGB").quantize(palette=palette).convert("RGB"))
    for j in range(3):
        colour = np.array([int(dof_color(j)[k : k + 2], 16) for k in (1, 3, 5)])
        assert np.any(np.all(quantised == colour, axis=2))


def test_cli_refuses_in_one_line(tmp_path):
    path = tmp_path / "long.yaml"
    path.write_text(CHAIN.replace("duration: 2.0", "duration: 60.0"))
    result = invoke("animate", path, "--out", tmp_path)
    assert result.exit_code == 2
    assert result.output.strip().splitlines() == [
        f"error: {path}: 60 s at --speed 1 and --fps 30 is 1,800 frames, over the limit of "
        "900; use --speed 2 or more, or --fps 15 or less"
    ]
    result = invoke("animate", path, "--fps", "60")
    assert result.exit_code == 2
    assert "error: --fps: `fps` must be a whole number from 1 to 50; got 60" in result.output
    sweep_only = tmp_path / "sweep.yaml"
    sweep_only.write_text(
        "system: {mass: 1, stiffness: 1}\nforcing: {amplitude: 1}\n"
        "sweep: {ratio: {start: 0.5, stop: 2, points: 10}}\n"
    )
    result = invoke("animate", sweep_only)
    assert result.exit_code == 2
    assert f"error: {sweep_only}: animate needs a `simulation:` section" in result.output
    assert not (tmp_path / "long").exists()


def test_cli_writes_the_gif(tmp_path):
    path = tmp_path / "chain.yaml"
    path.write_text(CHAIN)
    result = invoke("animate", path, "--out", tmp_path, "--fps", "5")
    assert result.exit_code == 0, result.output
    assert f"wrote {tmp_path / 'chain' / 'animation.gif'}" in result.output


def test_each_gif_frame_is_the_drawn_frame_in_the_gif_palette(chain, tmp_path):
    anim.animate(chain, tmp_path, fps=10, speed=1.0)
    figure, move, _ = _figure(chain, fps=10, speed=1.0)
    palette = movie.palette_of(figure.frame(move.t.size - 1))
    with Image.open(tmp_path / "chain" / "animation.gif") as gif:
        for k in (0, 9, 19):  # later frames are deltas over earlier ones: all must add up
            gif.seek(k)
            shown = np.array(gif.convert("RGB"))
            rgba = figure.frame(k)
            rgb = Image.frombuffer("RGBA", (800, 450), rgba, "raw", "RGBA", 0, 1).convert("RGB")
            drawn = np.array(rgb.quantize(palette=palette, dither=Image.Dither.NONE).convert("RGB"))
            np.testing.assert_array_equal(shown, drawn)
