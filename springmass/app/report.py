"""``springmass report OUT``: ``OUT/report.html``, one page of a whole batch output folder.

Read from the files ``batch`` wrote and from nothing else: ``OUT/index.json`` (the
scenarios, their files and failures) and each ``OUT/<name>/summary.json`` (title, system,
modes, resonances, warnings), plus ``animation.gif`` / ``.mp4`` where ``animate`` wrote
them. A file the index lists is linked only when it is a regular file inside
``OUT/<name>/`` (never through a symbolic link or ``..``), so that a hand-edited index
cannot point the page elsewhere. See :mod:`springmass.output.report_html` for the page.
"""

from __future__ import annotations

import json
from pathlib import Path

from ..output.files import atomic_write
from ..output.paths import is_safe_name
from ..output.report_html import Entry, report_html
from .batch import INDEX

REPORT = "report.html"
#: Largest ``index.json`` or ``summary.json`` read [bytes].
MAX_JSON_BYTES = 64 * 2**20
FIGURES = (".png", ".gif", ".svg")
TABLES = (".csv", ".json", ".mp4", ".pdf")
#: Files of ``animate`` (not listed in the index: batch does not write them).
ANIMATION_FILES = ("animation.gif", "animation.mp4")


def _json(path: Path):
    """The JSON document at ``path``; ``ValueError`` saying why it cannot be read."""
    try:
        if path.is_symlink() or not path.is_file():
            raise ValueError(f"{path}: not found")
        if path.stat().st_size > MAX_JSON_BYTES:
            raise ValueError(f"{path}: larger than {MAX_JSON_BYTES >> 20} MB")
        return json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ValueError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
        raise ValueError(f"{path}: is not a JSON document") from None


def _listed(out: Path, name: str, files) -> list[str]:
    """The index's files of scenario ``name`` that are regular files in ``OUT/<name>/``."""
    kept = []
    for item in files if isinstance(files, list) else []:
        path = item.get("path") if isinstance(item, dict) else None
        if not isinstance(path, str):
            continue
        parts = path.split("/")
        if len(parts) < 2 or parts[0] != name or not all(is_safe_name(p) for p in parts[1:]):
            continue
        if _regular(out, parts):
            kept.append(path)
    return kept


def _regular(out: Path, parts: list[str]) -> bool:
    here = out
    for part in parts:
        here = here / part
        if here.is_symlink():
            return False
    return here.is_file()


def entries(out: Path) -> tuple[list[Entry], str]:
    """Every scenario of the folder ``out`` (index order) and the index's springmass
    version; ``ValueError`` when ``out`` holds no readable ``index.json``."""
    index_path = out / INDEX
    if not (out / INDEX).exists():
        raise ValueError(
            f"{index_path}: not found; a report is of a batch output folder: run "
            f"`springmass batch CONFIGS --out {out}` first"
        )
    index = _json(index_path)
    scenarios = index.get("scenarios") if isinstance(index, dict) else None
    if not isinstance(scenarios, list):
        raise ValueError(f"{index_path}: has no `scenarios` list; is it springmass's index?")
    found = []
    for item in scenarios:
        name = item.get("name") if isinstance(item, dict) else None
        if not is_safe_name(name):
            continue
        entry = Entry(name, str(item.get("source", "")), None, error=item.get("error"))
        listed = _listed(out, name, item.get("files"))
        listed += [
            f"{name}/{f}"
            for f in ANIMATION_FILES
            if f"{name}/{f}" not in listed and _regular(out, [name, f])
        ]
        entry.figures = shown_figures(listed)
        entry.tables = [p for p in listed if p.endswith(TABLES)]
        if entry.error is not None and not isinstance(entry.error, str):
            entry.error = str(entry.error)
        summary_path = out / name / "summary.json"
        if entry.error is None or summary_path.exists():
            try:
                document = _json(summary_path)
                if not isinstance(document, dict):
                    raise ValueError(f"{summary_path}: is not a summary (a JSON object)")
                entry.summary = document
            except ValueError as exc:
                entry.problems.append(str(exc))
        found.append(entry)
    return found, str(index.get("springmass_version", "?"))


def shown_figures(listed: list[str]) -> list[str]:
    """The figures of ``listed`` the page shows: each once, its PNG (or GIF), else its SVG
    (``plots.format: svg``); a PDF is not drawn by a browser's ``<img>``."""
    raster = {p.rsplit(".", 1)[0] for p in listed if p.endswith((".png", ".gif"))}
    return [
        p
        for p in listed
        if p.endswith(FIGURES) and not (p.endswith(".svg") and p[: -len(".svg")] in raster)
    ]


def write_report(out: Path) -> Path:
    """Write ``out/report.html`` (atomically) and return its path."""
    out = Path(out)
    found, version = entries(out)
    return atomic_write(out / REPORT, report_html(found, version))
