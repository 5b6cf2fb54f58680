"""Frames to ``animation.gif`` (Pillow) and ``animation.mp4`` (ffmpeg, where it is on PATH).

``matplotlib.animation.PillowWriter`` is not used as is, for three reasons measured on it:
its ``grab_frame`` redraws the whole figure for every frame (``savefig``), where
:class:`~springmass.output.figures.animation.AnimationFigure` redraws only what moves; it
keeps every frame as RGB, 3 bytes a pixel, where a frame quantised to one palette keeps 1;
and it gives every frame ``int(1000 / fps)`` ms, which GIF stores in whole centiseconds, so
that 30 fps plays at 33.3 fps (3 cs a frame). Here frame ``i`` ends at
``round(100 (i + 1) / fps)`` cs, so that the whole animation lasts exactly ``count / fps``
seconds (30 fps: 3, 3, 4, 3, 3, 4, ... cs). Every frame is quantised to one palette
(made from the last frame, which shows every colour), so that a pixel that does not change
keeps its index and Pillow writes it transparent over the previous frame (measured: 6 kB
a frame instead of 22). Pillow writes no metadata into a GIF (no date, no software), so the
bytes depend only on the frames.

The mp4 is H.264 from ffmpeg with its encoder tags and metadata off (``bitexact``) and one
thread, so that it too is the same on every run with the same ffmpeg. Its frames go to
ffmpeg from a thread of their own through a short queue (:data:`FEED_DEPTH` frames): a
frame (1.4 MB) is 22 pipe buffers, and written from the drawing thread every write
waited for ffmpeg, so that drawing, the GIF and ffmpeg took turns; now they overlap (the
write releases the GIL), and the bytes are the same.
"""

from __future__ import annotations

import io
import os
import queue
import shutil
import subprocess
import tempfile
import threading
from collections.abc import Callable, Iterator

import numpy as np
from PIL import Image

#: Most frames per second: browsers play a GIF frame shorter than 2 cs as 10 cs.
MAX_FPS = 50
#: Seconds ffmpeg may take to finish once it has every frame.
FFMPEG_TIMEOUT = 120
#: Frames waiting for ffmpeg at most (1.4 MB each at 800 x 450).
FEED_DEPTH = 16


class _Feeder:
    """Writes frames to ``process``'s stdin from a thread of its own, in order."""

    def __init__(self, process):
        self.process = process
        self.queue: queue.Queue = queue.Queue(maxsize=FEED_DEPTH)
        self.thread = threading.Thread(target=self._run, name="ffmpeg-feeder", daemon=True)
        self.thread.start()

    def _run(self) -> None:
        broken = False
        while (frame := self.queue.get()) is not None:
            if broken:
                continue  # keep taking frames so that put() never blocks for good
            try:
                self.process.stdin.write(frame)
            except (BrokenPipeError, OSError, ValueError):
                broken = True  # ffmpeg stopped: its log says why, _finish reports it

    def put(self, rgba: np.ndarray) -> None:
        """Queue a copy of ``rgba`` (the caller's buffer is redrawn next frame)."""
        if self.process.poll() is None:
            self.queue.put(np.ascontiguousarray(rgba).tobytes())

    def close(self) -> None:
        """Wait until every queued frame is written."""
        self.queue.put(None)
        self.thread.join()


def frame_durations(count: int, fps: int) -> list[int]:
    """Display time of each of ``count`` frames [ms], whole centiseconds adding up to
    exactly ``count / fps`` s (rounded to the centisecond)."""
    ends = np.round(100.0 * np.arange(1, count + 1) / fps).astype(int)
    return [int(d) * 10 for d in np.diff(ends, prepend=0)]


def _rgb(rgba: np.ndarray) -> Image.Image:
    height, width = rgba.shape[:2]
    return Image.frombuffer("RGBA", (width, height), rgba, "raw", "RGBA", 0, 1).convert("RGB")


def palette_of(rgba: np.ndarray) -> Image.Image:
    """A 255-colour palette image made from one RGBA frame (the one that shows the most);
    the 256th index is left to Pillow for the pixels a frame leaves unchanged."""
    return _rgb(rgba).quantize(255, method=Image.Quantize.MEDIANCUT)


def encode(
    frame: Callable[[int], np.ndarray],
    count: int,
    fps: int,
    palette: Image.Image,
    ffmpeg: str | None = None,
) -> tuple[dict[str, bytes], list[str]]:
    """Render frames ``frame(0) .. frame(count - 1)`` (RGBA arrays of one shape, each
    read before the next is asked for) once each,
    into ``{"animation.gif": ..., "animation.mp4": ...}`` and notes.

    The mp4 is made only with ``ffmpeg`` (its path); a failure of ffmpeg is a note, not
    an error: the GIF is the animation, the mp4 a convenience.
    """
    notes: list[str] = []
    first = frame(0)
    height, width = first.shape[:2]
    with tempfile.TemporaryDirectory(prefix="springmass-movie-") as folder:
        process = feeder = None
        if ffmpeg is not None:
            target = os.path.join(folder, "animation.mp4")
            log = open(os.path.join(folder, "ffmpeg.log"), "wb")
            process = subprocess.Popen(
                _ffmpeg_command(ffmpeg, width, height, fps, target),
                stdin=subprocess.PIPE,
                stdout=subprocess.DEVNULL,
                stderr=log,
            )
            feeder = _Feeder(process)

        def frames() -> Iterator[Image.Image]:
            for i in range(1, count):
                yield _paletted(frame(i), palette, feeder)

        try:
            gif = io.BytesIO()
            head = _paletted(first, palette, feeder)
            # Pillow reads the other frames one at a time from the generator, so each is
            # rendered (and sent to ffmpeg) once and only its 1-byte-a-pixel copy is kept
            head.save(
                gif,
                format="GIF",
                save_all=True,
                append_images=frames(),
                duration=frame_durations(count, fps),
                loop=0,
                optimize=True,  # unchanged pixels transparent: ~3x smaller, no slower
            )
            files = {"animation.gif": gif.getvalue()}
            if process is not None:
                feeder.close()
                feeder = None
                mp4 = _finish(process, target, log)
                if isinstance(mp4, bytes):
                    files["animation.mp4"] = mp4
                else:
                    notes.append(f"ffmpeg failed ({mp4}); animation.mp4 not written")
        finally:
            if feeder is not None:  # an error on the way: let the thread end
                process.kill()
                feeder.close()
            if process is not None and process.poll() is None:
                process.kill()
                process.wait()
            if ffmpeg is not None:
                log.close()
    return files, notes


def _paletted(rgba: np.ndarray, palette: Image.Image, feeder: _Feeder | None) -> Image.Image:
    if feeder is not None:
        feeder.put(rgba)
    return _rgb(rgba).quantize(palette=palette, dither=Image.Dither.NONE)


def _ffmpeg_command(ffmpeg: str, width: int, height: int, fps: int, target: str) -> list[str]:
    return [
        ffmpeg,
        "-nostdin",
        "-hide_banner",
        "-loglevel",
        "error",
        "-f",
        "rawvideo",
        "-pix_fmt",
        "rgba",
        "-s",
        f"{width}x{height}",
        "-framerate",
        str(fps),
        "-i",
        "pipe:0",
        "-an",
        "-c:v",
        "libx264",
        "-preset",
        "veryfast",
        "-pix_fmt",
        "yuv420p",
        "-threads",
        "1",
        "-map_metadata",
        "-1",
        "-fflags",
        "+bitexact",
        "-flags:v",
        "+bitexact",
        "-movflags",
        "+faststart",
        "-y",
        target,
    ]


def _finish(process, target: str, log) -> bytes | str:
    """The mp4's bytes, or what went wrong (ffmpeg's last line)."""
    try:
        process.stdin.close()
    except OSError:
        pass
    try:
        code = process.wait(timeout=FFMPEG_TIMEOUT)
    except subprocess.TimeoutExpired:
        return f"no result after {FFMPEG_TIMEOUT} s"
    if code == 0 and os.path.exists(target):
        with open(target, "rb") as handle:
            return handle.read()
    log.flush()
    with open(log.name, "rb") as handle:
        lines = handle.read().decode(errors="replace").strip().splitlines()
    return lines[-1] if lines else f"exit code {code}"


def find_ffmpeg() -> str | None:
    """The ``ffmpeg`` on PATH, or ``None``."""
    return shutil.which("ffmpeg")
