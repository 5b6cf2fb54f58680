"""CSV and JSON renderings of results, as bytes (writing them is :mod:`.files`' job).

``timeseries.csv`` (tidy: one row per initial state and time)
    ``t,x1..xn,v1..vn,x1_exact..xn_exact,v1_exact..vn_exact,energy,energy_exact,initial``
    with ``t`` [s], ``x`` [m], ``v`` [m/s], energies [J] and ``initial`` the 1-based index
    of the initial state (the order of the scenario's ``initial:`` list). Numbers are
    written as shortest round-trip decimals, so they read back bit for bit.
"""

from __future__ import annotations

import json
import math

import numpy as np

from ..results import TimeSeries


def csv_bytes(header: list[str], columns: list[np.ndarray]) -> bytes:
    """A CSV file from equal-length 1-D columns, header first, ``\\n`` line ends.

    Floats are written as Python's shortest round-trip repr (``0.1``, not ``0.1000...``),
    integer columns as integers, non-finite values as ``nan``/``inf``.
    """
    lists = [np.asarray(c).tolist() for c in columns]
    lines = [",".join(header)]
    lines += [",".join(map(repr, row)) for row in zip(*lists)]
    return ("\n".join(lines) + "\n").encode("ascii")


def timeseries_header(n: int) -> list[str]:
    """Column names of ``timeseries.csv`` for ``n`` degrees of freedom."""
    names = [f"x{j}" for j in range(1, n + 1)] + [f"v{j}" for j in range(1, n + 1)]
    return ["t", *names, *(f"{c}_exact" for c in names), "energy", "energy_exact", "initial"]


def timeseries_csv(ts: TimeSeries) -> bytes:
    """``timeseries.csv`` for ``ts`` (see the module docstring for the layout)."""
    m, k, n = ts.x.shape
    columns = [np.tile(ts.t, m)]
    for array in (ts.x, ts.v, ts.x_exact, ts.v_exact):
        columns += [array[:, :, j].ravel() for j in range(n)]
    columns += [ts.energy.ravel(), ts.energy_exact.ravel(), np.repeat(np.arange(1, m + 1), k)]
    return csv_bytes(timeseries_header(n), columns)


def clean(value):
    """Make ``value`` JSON-safe: numpy to Python, non-finite floats to the strings ``"inf"``,
    ``"-inf"`` and ``"nan"`` (strict JSON has no such numbers; ``null`` would hide them)."""
    if isinstance(value, dict):
        return {str(k): clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    if isinstance(value, np.ndarray):
        return clean(value.tolist())
    if isinstance(value, (np.floating, float)):
        value = float(value)
        return value if math.isfinite(value) else repr(value)  # "inf", "-inf", "nan"
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def json_bytes(document: dict) -> bytes:
    """Deterministic, readable JSON: 2-space indent, lists of numbers on one line."""
    return (_dumps(clean(document), "") + "\n").encode("utf-8")


def _dumps(value, indent: str) -> str:
    inner = indent + "  "
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [f"{inner}{json.dumps(k)}: {_dumps(v, inner)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (dict, list)) for v in value):
            return json.dumps(value, allow_nan=False)
        items = [inner + _dumps(v, inner) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + indent + "]"
    return json.dumps(value, allow_nan=False)
