"""Recorded loads and ground motions read from CSV files beside the scenario.

A table file holds a column of times [s] and one column per DOF (``t,f1..fn``), an
optional header row first. It is read with the same care as the scenario itself: a regular
file of bounded size, strictly increasing finite times, finite values, one problem naming
the file and its row.
"""

from __future__ import annotations

import csv
import math
import os
from pathlib import Path

import numpy as np

from ..errors import ConfigError, Problem

#: Largest table file read [bytes] (a 1,000,000-row record of one DOF is ~25 MB).
MAX_TABLE_BYTES = 100_000_000
#: Most rows (samples) of a table.
MAX_TABLE_ROWS = 1_000_000


def table_path(file: str, source: str) -> Path:
    """``file`` as written in the scenario, relative to the folder of ``source`` (the
    scenario file; the working folder for a scenario built from data)."""
    path = Path(file)
    if path.is_absolute() or source.startswith("<"):
        return path
    return Path(source).parent / path


def read_table(file: str, source: str, where: tuple) -> tuple[np.ndarray, np.ndarray]:
    """``(time (k,), values (k, c))`` of the table ``file`` of the scenario ``source``.

    Raises
    ------
    ConfigError
        One problem at the YAML path ``where`` naming the file (and row) when the file
        cannot be read, is no regular file, is too large, or holds anything but numbers in
        rows of equal length with strictly increasing finite times and finite values.
    """
    path = table_path(file, source)

    def refuse(message: str):
        return ConfigError(source, [Problem(where, f"{file}: {message}")])

    try:
        info = os.stat(path)
    except OSError as exc:
        raise refuse(
            f"cannot be read ({exc.strerror or exc}); the path is relative to the "
            "scenario file's folder"
        ) from None
    import stat

    if not stat.S_ISREG(info.st_mode):
        raise refuse("is not a regular file")
    if info.st_size > MAX_TABLE_BYTES:
        raise refuse(f"is {info.st_size:,} bytes, more than the limit of {MAX_TABLE_BYTES:,}")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise refuse(f"cannot be read as UTF-8 text ({exc})") from None
    rows = [r for r in csv.reader(text.splitlines()) if r and any(c.strip() for c in r)]
    if rows and not is_number(rows[0][0]):
        rows = rows[1:]  # a header row
    if len(rows) < 2:
        raise refuse("needs at least 2 rows of numbers (t, f1..fn)")
    if len(rows) > MAX_TABLE_ROWS:
        raise refuse(f"has {len(rows):,} rows, more than the limit of {MAX_TABLE_ROWS:,}")
    width = len(rows[0])
    if width < 2:
        raise refuse("needs a time column and at least one value column")
    data = np.empty((len(rows), width))
    for i, row in enumerate(rows):
        if len(row) != width:
            raise refuse(f"row {i + 1} has {len(row)} columns, the first has {width}")
        for j, cell in enumerate(row):
            try:
                value = float(cell)
            except ValueError:
                raise refuse(
                    f"row {i + 1}, column {j + 1}: {cell.strip()!r:.40} is not a number"
                ) from None
            if not math.isfinite(value):
                raise refuse(f"row {i + 1}, column {j + 1}: {cell.strip()} is not a finite number")
            data[i, j] = value
    time = data[:, 0]
    step = np.diff(time)
    if np.any(step <= 0):
        i = int(np.argmax(step <= 0)) + 1
        raise refuse(
            f"row {i + 1}: time {time[i]:g} s is not after the previous {time[i - 1]:g} s "
            "(times must increase)"
        )
    return time, data[:, 1:]


def is_number(cell: str) -> bool:
    """Whether ``cell`` reads as a float (``nan`` and ``inf`` included)."""
    try:
        float(cell)
    except ValueError:
        return False
    return True
