"""``batch --check``: regenerate into a temporary folder and compare with what is on disk,
numbers within a stated tolerance (:data:`RTOL`, :data:`ATOL`), PNGs pixel by pixel.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

from ..errors import cut
from ..scenario.tables import is_number
from .batch import INDEX, Report, run
from .inputs import file_identity, scenario_paths

#: Two numbers match when ``|a - b| <= RTOL * max(|a|, |b|) + ATOL * S`` where ``S`` is the
#: largest magnitude in that CSV column (1 for JSON values): a platform's last-bit
#: differences pass, a changed result does not.
RTOL = 1e-9


ATOL = 1e-12


#: PNGs match when their bytes do, or when no decoded channel value differs by more than
#: :data:`PNG_TOLERANCE` (of 1) in more than :data:`PNG_PIXEL_SHARE` of the pixels.
PNG_TOLERANCE = 2 / 255


PNG_PIXEL_SHARE = 1e-3


def check(
    paths: list[Path],
    out: Path,
    jobs: int | None = None,
    progress=None,
    overrides=(),
    scheduler=None,
) -> tuple[Report, list[str]]:
    """Regenerate into a temporary folder and compare with ``out``; ``out`` is not touched.

    Returns the regeneration's report and one line per difference: a file that differs
    (saying what differs first), one missing from ``out`` or unreadable there, and every
    way ``out``'s ``index.json`` fails to describe the files (see :func:`_check_index`).
    """
    with tempfile.TemporaryDirectory(prefix="springmass-check-") as tmp:
        fresh = Path(tmp)
        report = run(paths, fresh, jobs, progress, overrides, scheduler)
        differences = []
        produced = set()
        for outcome in report.outcomes:
            for new in outcome.files:
                relative = new.relative_to(fresh)
                produced.add(relative.as_posix())
                old = out / relative
                if not old.exists() and not old.is_symlink():
                    differences.append(f"{old}: missing (not generated yet?)")
                    continue
                why = file_difference(old, new)
                if why:
                    differences.append(f"{old}: {why}")
        differences += _check_index(out, paths, produced)
    return report, differences


def _check_index(out: Path, paths: list[Path], produced: set[str]) -> list[str]:
    """How ``out``'s ``index.json`` fails to describe the files: unreadable or missing; a
    file produced but not listed, or listed but no longer produced; a listed sha256 that is
    not the file's. Only the scenarios that ``paths`` cover are looked at (see
    :func:`_covers`): checking one scenario of a project says nothing of the others."""
    where = out / INDEX
    try:
        listed = _indexed_files(where, _covers(paths))
    except _Unreadable as exc:
        return [f"{where}: {exc}"]
    differences = [f"{out / p}: not listed in {INDEX}" for p in sorted(produced - listed.keys())]
    differences += [
        f"{out / p}: listed in {INDEX} but no longer produced"
        for p in sorted(listed.keys() - produced)
    ]
    for path in sorted(produced & listed.keys()):
        try:
            digest = hashlib.sha256(_read_file(out / path)).hexdigest()
        except _Unreadable:
            continue  # reported with the file's comparison
        if digest != listed[path]:
            differences.append(
                f"{where}: lists sha256 {_short(listed[path], 19)} for {path}, "
                f"the file's is {digest[:16]}..."
            )
    return differences


def _covers(paths: list[Path]) -> Callable[[str], bool]:
    """Whether ``paths`` cover a scenario source listed in an index: one of the files
    checked, a file in a folder checked, or a file that no longer exists."""
    files = {file_identity(p) for p in scenario_paths(paths)}
    folders = {file_identity(p) for p in paths if p.is_dir()}

    def covered(source: str) -> bool:
        path = Path(source)
        if not path.exists():
            return True
        found = file_identity(path)
        return found in files or found.parent in folders

    return covered


def _indexed_files(index: Path, covered: Callable[[str], bool]) -> dict[str, str]:
    """``{path: sha256}`` of the files ``index`` lists for the scenarios ``covered``;
    :class:`_Unreadable` saying why when it cannot be read or is not laid out as written."""
    if not index.exists() and not index.is_symlink():
        raise _Unreadable("missing; `springmass batch` writes it with the files")
    try:
        data = json.loads(_read_file(index))
    except (ValueError, RecursionError) as exc:
        raise _Unreadable(f"is not valid JSON ({_short(exc)})") from None
    listed = {}
    try:
        for scenario in data["scenarios"]:
            if covered(scenario["source"]):
                for entry in scenario["files"]:
                    listed[str(entry["path"])] = str(entry["sha256"])
    except (KeyError, TypeError, AttributeError) as exc:
        raise _Unreadable(
            f"is not laid out as springmass writes it ({type(exc).__name__}: {_short(exc)})"
        ) from None
    return listed


class _Unreadable(Exception):
    """A file on disk that cannot be compared; the message says why."""


def _short(exc: BaseException, chars: int = 120) -> str:
    return cut(str(exc) or type(exc).__name__, chars)


def _read_file(path: Path) -> bytes:
    """``path``'s bytes; :class:`_Unreadable` saying why when it is no regular file (a
    folder, a pipe that would never end, a link leading nowhere) or cannot be read."""
    import stat

    try:
        mode = os.stat(path).st_mode
        if stat.S_ISDIR(mode):
            raise _Unreadable("is a folder, not a file")
        if not stat.S_ISREG(mode):
            raise _Unreadable("is not a regular file (a pipe, socket or device)")
        return path.read_bytes()
    except OSError as exc:
        raise _Unreadable(f"cannot be read ({exc.strerror or exc})") from None


def file_difference(old: Path, new: Path) -> str | None:
    """Why ``old`` and ``new`` differ beyond tolerance, or ``None`` when they match; a file
    that cannot be read, or is not of the type its name says, is a difference saying so."""
    try:
        a = _read_file(old)
    except _Unreadable as exc:
        return str(exc)
    b = new.read_bytes()
    if a == b:
        return None
    suffix = new.suffix
    try:
        if suffix == ".csv":
            return _compare_csv(_text(a), b.decode())
        if suffix == ".json":
            return _compare_json(_json(a), json.loads(b), "")
        if suffix == ".png":
            return _compare_png(a, b)
        if suffix in (".svg", ".pdf"):
            return _vector_difference(a, suffix)
    except _Unreadable as exc:
        return str(exc)
    return "bytes differ"


def _text(data: bytes) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        byte = f"0x{data[exc.start]:02x} at offset {exc.start}"
        raise _Unreadable(f"is not UTF-8 text ({byte})") from None


def _json(data: bytes):
    try:
        return json.loads(_text(data))
    except (ValueError, RecursionError) as exc:
        raise _Unreadable(f"is not valid JSON ({_short(exc)})") from None


def _close(a: float, b: float, scale: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= RTOL * max(abs(a), abs(b)) + ATOL * scale


def _compare_csv(a: str, b: str) -> str | None:
    rows_a = [line.split(",") for line in a.splitlines()]
    rows_b = [line.split(",") for line in b.splitlines()]
    if rows_a[:1] != rows_b[:1]:
        return f"header differs: {rows_a[0] if rows_a else []} vs {rows_b[0] if rows_b else []}"
    if len(rows_a) != len(rows_b):
        return f"{len(rows_a) - 1} rows vs {len(rows_b) - 1} regenerated"
    header = rows_a[0]
    for row, fields in enumerate(rows_a[1:], start=2):
        if len(fields) != len(header):
            return f"line {row} has {len(fields)} fields, the header {len(header)}"
    values_a = _numbers(rows_a, header)
    values_b = _numbers(rows_b, header)
    for column, name in enumerate(header):
        scale = max((abs(r[column]) for r in values_a if math.isfinite(r[column])), default=1.0)
        for row, (ra, rb) in enumerate(zip(values_a, values_b), start=2):
            if not _close(ra[column], rb[column], scale):
                return f"line {row}, column {name}: {ra[column]!r} vs {rb[column]!r} regenerated"
    return None


def _numbers(rows: list[list[str]], header: list[str]) -> list[list[float]]:
    """The values of a CSV's rows below its header; :class:`_Unreadable` naming the first
    cell that is not a number."""
    values = []
    for row, fields in enumerate(rows[1:], start=2):
        try:
            values.append([float(v) for v in fields])
        except ValueError:
            column, cell = next((i, v) for i, v in enumerate(fields) if not is_number(v))
            raise _Unreadable(
                f"line {row}, column {header[column]}: {_short(repr(cell), 40)} is not a number"
            ) from None
    return values


def _json_type(value) -> str:
    """The JSON type of a decoded value (``true`` is a boolean, not the number 1)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, (int, float)):
        return "number"
    if isinstance(value, str):
        return "string"
    return "array" if isinstance(value, list) else "object"


def _show(value) -> str:
    """A JSON value as written, cut short."""
    return _short(json.dumps(value), 60)


def _compare_json(a, b, where: str) -> str | None:
    kind_a, kind_b = _json_type(a), _json_type(b)
    if kind_a != kind_b:
        return f"{where or 'top level'}: {_show(a)} ({kind_a}) vs {_show(b)} ({kind_b}) regenerated"
    if kind_a == "object":
        if a.keys() != b.keys():
            return f"{where or 'top level'}: keys differ ({sorted(a.keys() ^ b.keys())})"
        for key in a:
            why = _compare_json(a[key], b[key], f"{where}.{key}" if where else key)
            if why:
                return why
        return None
    if kind_a == "array":
        if len(a) != len(b):
            return f"{where or 'top level'}: {len(a)} entries vs {len(b)} regenerated"
        for i, (x, y) in enumerate(zip(a, b)):
            why = _compare_json(x, y, f"{where}[{i}]")
            if why:
                return why
        return None
    if kind_a == "number":
        same = _close(float(a), float(b), 1.0)
    else:
        same = a == b
    return None if same else f"{where or 'top level'}: {_show(a)} vs {_show(b)} regenerated"


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _image(data: bytes):
    """``(mode, channels, (width, height), pixels)`` of a PNG's bytes, pixels as RGBA in
    [0, 1]; :class:`_Unreadable` when they are not a whole PNG."""
    import io

    import numpy as np
    from PIL import Image

    if not data.startswith(PNG_SIGNATURE):
        raise _Unreadable(f"is not a PNG (it starts with {data[:8]!r})")
    try:
        with Image.open(io.BytesIO(data)) as image:
            image.load()
            rgba = np.asarray(image.convert("RGBA"), dtype=float) / 255.0
            return image.mode, len(image.getbands()), image.size, rgba
    except Exception as exc:  # Pillow raises OSError, SyntaxError, ValueError, zlib.error...
        raise _Unreadable(f"is not a whole PNG ({_short(exc)})") from None


def _compare_png(a: bytes, b: bytes) -> str | None:
    import numpy as np

    mode_a, channels_a, size_a, pixels_a = _image(a)
    mode_b, channels_b, size_b, pixels_b = _image(b)
    if mode_a != mode_b:
        return (
            f"image mode {mode_a} ({channels_a} channels) vs {mode_b} ({channels_b} channels) "
            "regenerated"
        )
    if size_a != size_b:
        return f"image size {size_a[0]}x{size_a[1]} vs {size_b[0]}x{size_b[1]} regenerated"
    off = np.any(np.abs(pixels_a - pixels_b) > PNG_TOLERANCE, axis=-1)
    share = float(np.mean(off))
    if share > PNG_PIXEL_SHARE:
        return f"{share:.2%} of the pixels differ"
    return None


def _vector_difference(data: bytes, suffix: str) -> str:
    """Why an SVG or PDF figure differs: its bytes (both are written deterministically, so
    the same figure gives the same bytes), or that the old file is not of its type."""
    if suffix == ".pdf" and not data.startswith(b"%PDF-"):
        raise _Unreadable(f"is not a PDF (it starts with {data[:8]!r})")
    if suffix == ".svg":
        import xml.etree.ElementTree as ElementTree

        try:
            root = ElementTree.fromstring(data)
        except ElementTree.ParseError as exc:
            raise _Unreadable(f"is not an SVG ({_short(exc)})") from None
        if not root.tag.endswith("svg"):
            raise _Unreadable(f"is not an SVG (its root is {root.tag!r})")
    return "bytes differ (a vector figure is compared to the byte)"
