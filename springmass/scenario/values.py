"""The number rules of a scenario file and its limits.

A number field takes a finite number of moderate magnitude (bools and text refused, with a
hint of what to write instead); vectors and matrices are lists of them. The limits keep the
work of a file proportional to its size. ``Model`` and ``tagged`` are the base of every
section's model.
"""

from __future__ import annotations

import math
import typing
from typing import Annotated, Any

from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Discriminator,
    PlainValidator,
    Tag,
    WithJsonSchema,
)
from pydantic_core import PydanticCustomError

from ..errors import shown
from .yaml_schema import DECIMAL, DECIMAL_NUMBER, reads_as_number


def describe(value: Any) -> str:
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, str):
        return f"the string {shown(value)}"
    if value is None:
        return "nothing (null)"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return shown(value)


#: Numbers are refused beyond this magnitude (and, but for 0, below its inverse): products
#: such as k/m, m w^2 or k x^2 of two or three in-range numbers must stay finite in double
#: precision. Rescale units (mm, g, ms) for values outside.
MAX_MAGNITUDE = 1e100


#: Messages for a value that is not a number, by error type; ``problem_from_error``
#: refines ``{hint}`` with the unit of the field.
NOT_NUMBER = {
    "number": "must be a number, not {got}{hint}",
    "vector": "must be a number or {what}; found {got} in it{hint}",
}


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PydanticCustomError(
            "number",
            NOT_NUMBER["number"],
            {"got": describe(value), "hint": number_hint(value), "text": value},
        )
    if isinstance(value, float) and not math.isfinite(value):
        raise PydanticCustomError(
            "finite", "must be a finite number, not {got}", {"got": repr(value)}
        )
    if value != 0 and not 1 / MAX_MAGNITUDE <= abs(value) <= MAX_MAGNITUDE:
        shown = f"{float(value):.3g}" if abs(value) < 1e308 else "a number beyond 1e308"
        raise PydanticCustomError(
            "magnitude",
            "must be 0 or of magnitude between 1e-100 and 1e100 (got {got}); rescale the units",
            {"got": shown},
        )
    return float(value)


def _positive(value: float) -> float:
    if value <= 0:
        raise PydanticCustomError("positive", "must be > 0 (got {got})", {"got": value})
    return value


def _non_negative(value: float) -> float:
    if value < 0:
        raise PydanticCustomError("non_negative", "must be >= 0 (got {got})", {"got": value})
    return value


def _vector(value: Any) -> list[float]:
    if isinstance(value, list):
        if not value:
            raise PydanticCustomError("vector", "must not be an empty list")
        return [_element(v, "a list of numbers", (i,)) for i, v in enumerate(value)]
    return [_number(value)]


def _element(value: Any, what: str, at: tuple) -> float:
    """``value`` as an entry of a list (``at`` its index path in the list, for the line)."""
    try:
        return _number(value)
    except PydanticCustomError:
        raise PydanticCustomError(
            "vector",
            NOT_NUMBER["vector"],
            {
                "what": what,
                "got": describe(value),
                "hint": number_hint(value),
                "text": value,
                "at": at,
            },
        ) from None


#: The unit of a number field, by its key: (symbols a user may write for it, its name).
_UNITS = {
    **dict.fromkeys(("duration", "step"), (("s", "sec", "secs", "second", "seconds"), "seconds")),
    **dict.fromkeys(("mass", "masses"), (("kg",), "kg")),
    **dict.fromkeys(("stiffness", "springs"), (("n/m",), "N/m")),
    **dict.fromkeys(("damping", "dampers"), (("ns/m", "n*s/m", "n.s/m", "kg/s"), "N s/m")),
    **dict.fromkeys(("natural_frequency", "frequency", "reference"), (("rad/s",), "rad/s")),
    "amplitude": (("n",), "N"),
    "phase": (("deg", "degree", "degrees", "\u00b0"), "degrees"),
    "displacement": (("m",), "m"),
    "velocity": (("m/s",), "m/s"),
    "gap": (("m",), "m"),
    "force": (("n",), "N"),
}


def unit_name(key: str) -> str | None:
    """The unit of a number field by its key, from the table that :func:`unit_of` hints
    with (``"N s/m"`` for ``damping`` or ``dampers``, ``"-"`` for a ratio); ``None`` for a
    key of no known unit."""
    if key.endswith("_ratio"):
        return "-"
    entry = _UNITS.get(key)
    return None if entry is None else entry[1]


_NUMBER_WORDS = dict(
    zip(
        "zero one two three four five six seven eight nine ten eleven twelve".split(),
        map(str, range(13)),
    ),
    half="0.5",
)


def unit_of(path: tuple) -> tuple[tuple[str, ...], str] | None:
    keys = [p for p in path if isinstance(p, str)]
    if not keys:
        return None
    if keys[-1] in ("start", "stop"):  # of a sweep's frequency range, else a ratio
        return _UNITS["frequency"] if "frequency" in keys else None
    return _UNITS.get(keys[-1])


def number_hint(value: Any, unit: tuple[tuple[str, ...], str] | None = None) -> str:
    """What to write instead of the text ``value`` in a number field (``unit`` that of the
    field, where known), as `` (...)``; ``""`` when nothing fits."""
    import re
    from decimal import Decimal

    if not isinstance(value, str) or len(value) > 40:  # no number is that long
        return ""
    text = value.strip()

    def match(pattern):
        return re.fullmatch(pattern, text)

    if reads_as_number(text):
        return " (write numbers without quotes)"
    if found := match(rf"({DECIMAL})\s*%"):
        return f" (write {format((Decimal(found[1]) / 100).normalize(), 'f')})"
    if found := match(r"([-+]?[0-9]+),([0-9]+)"):
        if len(found[2]) == 3:
            return (
                f" (no separators in numbers: write {found[1]}{found[2]}, or {found[1]}.{found[2]})"
            )
        return f" (decimal point, not comma: {found[1]}.{found[2]})"
    if match(r"[-+]?[0-9]+([_ '][0-9]{3})+(\.[0-9]*)?"):
        digits = re.sub("[_ ']", "", text)
        return f" (no separators in numbers: write {digits})"
    if match(r"[-+]?[0-9]+(:[0-5]?[0-9])+(\.[0-9]*)?"):
        sign, parts = (-1 if text[0] == "-" else 1), text.lstrip("+-").split(":")
        total = 0.0
        for part in parts:
            total = total * 60 + float(part)
        return f" (write one number: {sign * total:g} for {text} as minutes:seconds)"
    if found := match(r"([-+]?)0([xXoObB])([0-9a-fA-F]+)"):
        base = {"x": 16, "o": 8, "b": 2}[found[2].lower()]
        try:
            decimal = int(found[1] + found[3], base)
        except ValueError:
            return ""
        return f" (write numbers in decimal: {decimal})"
    if found := match(rf"({DECIMAL_NUMBER})\s*([^\W\d_].*|\u00b0|\u00b5.*)"):
        number, written = found[1], found[2].replace(" ", "").lower()
        if unit is None:
            return f" (units are not written: write {number})"
        symbols, name = unit
        if written in symbols:
            return f" (units are not written: write {number}, in {name})"
        return f" (units are not written: write the number alone, in {name})"
    if text.lower() in _NUMBER_WORDS:
        return f" (write it in digits: {_NUMBER_WORDS[text.lower()]})"
    if re.search(r"[0-9.)]\s*[-+*/^]\s*[0-9.(]|\b(pi|sqrt|exp|sin|cos|log)\b", text):
        return " (expressions are not evaluated: write the value)"
    return ""


def _matrix(value: Any) -> list[list[float]]:
    if not isinstance(value, list):
        return [[_number(value)]]
    if not value or not all(isinstance(row, list) for row in value):
        raise PydanticCustomError(
            "matrix", "must be a square matrix written as a list of rows, e.g. [[2, 0], [0, 3]]"
        )
    rows = [
        [_element(v, "a matrix of numbers", (i, j)) for j, v in enumerate(row)]
        for i, row in enumerate(value)
    ]
    n = len(rows)
    if any(len(row) != n for row in rows):
        shape = "x".join(str(len(r)) for r in rows)
        raise PydanticCustomError(
            "matrix", "must be square: {n} rows but row lengths {shape}", {"n": n, "shape": shape}
        )
    return rows


# The JSON Schema of each (for editors, see :mod:`.json_schema`): a validator of its own has
# none that pydantic could derive. It holds what a schema can say (a number, its bounds,
# lists of numbers); the rest (a square matrix, magnitudes below 1e-100) is the loader's.
_NUMBER_SCHEMA = {"type": "number", "minimum": -MAX_MAGNITUDE, "maximum": MAX_MAGNITUDE}
_POSITIVE_SCHEMA = {"type": "number", "exclusiveMinimum": 0, "maximum": MAX_MAGNITUDE}
_NON_NEGATIVE_SCHEMA = {"type": "number", "minimum": 0, "maximum": MAX_MAGNITUDE}
_VECTOR_SCHEMA = {
    "anyOf": [_NUMBER_SCHEMA, {"type": "array", "items": _NUMBER_SCHEMA, "minItems": 1}]
}
_MATRIX_SCHEMA = {
    "anyOf": [
        _NUMBER_SCHEMA,
        {
            "type": "array",
            "items": {"type": "array", "items": _NUMBER_SCHEMA, "minItems": 1},
            "minItems": 1,
        },
    ]
}

Number = Annotated[float, PlainValidator(_number), WithJsonSchema(_NUMBER_SCHEMA)]
Positive = Annotated[
    float, PlainValidator(_number), AfterValidator(_positive), WithJsonSchema(_POSITIVE_SCHEMA)
]
NonNegative = Annotated[
    float,
    PlainValidator(_number),
    AfterValidator(_non_negative),
    WithJsonSchema(_NON_NEGATIVE_SCHEMA),
]
Vector = Annotated[list[float], PlainValidator(_vector), WithJsonSchema(_VECTOR_SCHEMA)]
Matrix = Annotated[list[list[float]], PlainValidator(_matrix), WithJsonSchema(_MATRIX_SCHEMA)]


def field_error(field: str, message: str) -> PydanticCustomError:
    """An error reported at ``<model path> -> field`` from inside a model validator."""
    return PydanticCustomError("field", "{message}", {"message": message, "field": field})


def tagged(kind, error: str, message: str, **members):
    """A union whose member is chosen by ``kind(value) -> tag`` (pydantic's callable
    discriminator), so that errors come from the one member meant, not from all of them.
    ``members`` maps tags (with ``_`` for ``-``) to types; ``message`` is the error when
    ``kind`` returns ``None``."""
    union = typing.Union[  # noqa: UP007 - built from a runtime list of members
        tuple(Annotated[t, Tag(tag.replace("_", "-"))] for tag, t in members.items())
    ]
    return Annotated[
        union, Discriminator(kind, custom_error_type=error, custom_error_message=message)
    ]


class Model(BaseModel):
    """Base of every scenario model: unknown keys are errors, models are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


#: Most frequencies (or study values) of one range.
MAX_SWEEP_POINTS = 100_000
#: Most harmonics ``sweep.harmonics`` keeps in a nonlinear sweep.
MAX_SWEEP_HARMONICS = 25
#: Most members a study may have (the product of the lengths of its value lists).
MAX_STUDY_MEMBERS = 200

#: Limits that keep the work of a file proportional to its size (the README's table).
#: Most values one analysis writes: DOF x output times x initial states x study members for
#: a simulation, DOF x frequencies x members for a sweep (``timeseries.csv`` holds about
#: four numbers per value: a 1-DOF run of 10^6 points writes 143 MB and peaks at 0.9 GB).
MAX_VALUES = 1_000_000
#: Most degrees of freedom of any system. A time simulation forms dense functions of the
#: 2n x 2n state matrix, and every scenario's check builds dense n x n matrices and their
#: modal analysis (``O(n^3)``; non-proportional damping: 2n x 2n eigenvalues). A sweep now
#: refines the peaks of its ``sweep.dofs`` only (above 20 DOF, the loaded ones), so the
#: frequency core takes a 1,000-mass chain (``bench/bench_large_sweep.py``), but these
#: dense steps keep the scenario limit where it was.
MAX_DOF = 100
#: Most modes ``sweep.modes`` superposes (the core's
#: :data:`~springmass.sparse_modal.MAX_SPARSE_MODES`: ARPACK keeps ~2K vectors of n).
MAX_SWEEP_MODES = 500
#: Most DOF of a model from files above :data:`MAX_DOF`, swept by ``method: direct`` or
#: ``modal`` (a 3-D lattice of 10^5 DOF takes ~20 s and 0.4 GB for 20 modes; see
#: ``bench/bench_fe_model.py``); the file readers allow the core's 10^6.
MAX_SPARSE_SCENARIO_DOF = 200_000
#: Longest title, in characters: it is drawn above every figure.
MAX_TITLE_LENGTH = 200


def hertz(rad: float | None, hz: float | None) -> float | None:
    """An angular frequency [rad/s] given directly or in Hz (``None`` when neither)."""
    return rad if rad is not None else (None if hz is None else 2 * math.pi * hz)
