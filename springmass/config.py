"""Scenario files: pydantic models of the YAML contract and :func:`load_scenario`.

This is the only module that knows about YAML and pydantic. A :class:`Scenario` is plain
validated data; :meth:`Scenario.system_model` and friends turn it into the numerical core's
objects, re-raising the core's ``ValueError`` as a :class:`~springmass.errors.ConfigError`
that names the field.
"""

from __future__ import annotations

import difflib
import math
import typing
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    PlainValidator,
    PrivateAttr,
    Tag,
    ValidationError,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from .damping import modal_damping, rayleigh_damping
from .errors import ConfigError, Problem, shown
from .integrators import INTEGRATORS
from .output.paths import MAX_NAME_LENGTH, NAME_PATTERN, RESERVED_NAMES, is_safe_name
from .simulation import DEFAULT_MAX_EVALUATIONS, MAX_PHASE, MAX_POINTS, output_count
from .system import HarmonicForce, LinearSystem, matrix_problems
from .yaml_source import parse, read_text

# --------------------------------------------------------------------------- value types


def _describe(value: Any) -> str:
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


#: Messages for a value that is not a number, by error type; ``_problem`` refines ``{hint}``
#: with the unit of the field.
_NOT_NUMBER = {
    "number": "must be a number, not {got}{hint}",
    "vector": "must be a number or {what}; found {got} in it{hint}",
}


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PydanticCustomError(
            "number",
            _NOT_NUMBER["number"],
            {"got": _describe(value), "hint": _number_hint(value), "text": value},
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
            _NOT_NUMBER["vector"],
            {
                "what": what,
                "got": _describe(value),
                "hint": _number_hint(value),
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
}
_NUMBER_WORDS = dict(
    zip(
        "zero one two three four five six seven eight nine ten eleven twelve".split(),
        map(str, range(13)),
    ),
    half="0.5",
)
_PLAIN = r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)"


def _unit_of(path: tuple) -> tuple[tuple[str, ...], str] | None:
    keys = [p for p in path if isinstance(p, str)]
    if not keys:
        return None
    if keys[-1] in ("start", "stop"):  # of a sweep's frequency range, else a ratio
        return _UNITS["frequency"] if "frequency" in keys else None
    return _UNITS.get(keys[-1])


def _number_hint(value: Any, unit: tuple[tuple[str, ...], str] | None = None) -> str:
    """What to write instead of the text ``value`` in a number field (``unit`` that of the
    field, where known), as `` (...)``; ``""`` when nothing fits."""
    import re
    from decimal import Decimal

    from .yaml_source import reads_as_number

    if not isinstance(value, str) or len(value) > 40:  # no number is that long
        return ""
    text = value.strip()

    def match(pattern):
        return re.fullmatch(pattern, text)

    if reads_as_number(text):
        return " (write numbers without quotes)"
    if found := match(rf"({_PLAIN})\s*%"):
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
    if found := match(rf"({_PLAIN}(?:[eE][-+]?[0-9]+)?)\s*([^\W\d_].*|\u00b0|\u00b5.*)"):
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


Number = Annotated[float, PlainValidator(_number)]
Positive = Annotated[float, PlainValidator(_number), AfterValidator(_positive)]
NonNegative = Annotated[float, PlainValidator(_number), AfterValidator(_non_negative)]
Vector = Annotated[list[float], PlainValidator(_vector)]
Matrix = Annotated[list[list[float]], PlainValidator(_matrix)]


def _field_error(field: str, message: str) -> PydanticCustomError:
    """An error reported at ``<model path> -> field`` from inside a model validator."""
    return PydanticCustomError("field", "{message}", {"message": message, "field": field})


def _tagged(kind, error: str, message: str, **members):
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


# --------------------------------------------------------------------------- system


class OneDofSystem(Model):
    """One degree of freedom, by ``mass``/``damping``/``stiffness`` or by
    ``natural_frequency``/``damping_ratio`` (and ``mass``, default 1 kg)."""

    mass: Positive | None = None
    damping: NonNegative | None = None
    stiffness: NonNegative | None = None
    natural_frequency: Positive | None = None
    damping_ratio: NonNegative | None = None

    @model_validator(mode="after")
    def _one_form(self):
        modal = self.natural_frequency is not None or self.damping_ratio is not None
        physical = self.stiffness is not None or self.damping is not None
        if modal and physical:
            raise PydanticCustomError(
                "system_form",
                "give either stiffness/damping or natural_frequency/damping_ratio, not both",
            )
        if modal and self.natural_frequency is None:
            raise PydanticCustomError(
                "system_form", "damping_ratio needs natural_frequency (rad/s) beside it"
            )
        if not modal:
            if self.stiffness is None:
                raise PydanticCustomError(
                    "system_form",
                    "needs stiffness (N/m) with mass (kg), or natural_frequency (rad/s)",
                )
            if self.mass is None:
                raise PydanticCustomError("system_form", "needs mass (kg) beside stiffness")
        return self

    def dof_count(self) -> int:
        return 1

    def build(self) -> LinearSystem:
        m = 1.0 if self.mass is None else self.mass
        if self.natural_frequency is not None:
            k = m * self.natural_frequency**2
            c = 2.0 * (self.damping_ratio or 0.0) * math.sqrt(k * m)
            return LinearSystem.single(m, c, k)
        return LinearSystem.single(m, self.damping or 0.0, self.stiffness)


class RayleighCoefficients(Model):
    alpha: NonNegative = 0.0
    beta: NonNegative = 0.0


class RayleighDamping(Model):
    """``C = alpha M + beta K``."""

    rayleigh: RayleighCoefficients


class ModalDamping(Model):
    """The same damping ratio for every mode, or one per mode (lowest first)."""

    modal: Vector

    @field_validator("modal")
    @classmethod
    def _ratios(cls, value):
        if any(z < 0 for z in value):
            raise PydanticCustomError("non_negative", "damping ratios must be >= 0")
        return value


def _damping_kind(value: Any) -> str | None:
    if isinstance(value, RayleighDamping):
        return "damping-rayleigh"
    if isinstance(value, ModalDamping):
        return "damping-modal"
    if isinstance(value, dict):
        if "rayleigh" in value:
            return "damping-rayleigh"
        if "modal" in value:
            return "damping-modal"
        return None
    return "damping-matrix"


DampingSpec = _tagged(
    _damping_kind,
    "damping_form",
    "must be a matrix, {rayleigh: {alpha: .., beta: ..}} or {modal: ratio or [ratios]}",
    damping_matrix=Matrix,
    damping_rayleigh=RayleighDamping,
    damping_modal=ModalDamping,
)


class MatrixSystem(Model):
    """N degrees of freedom by matrices (lists of rows, SI units)."""

    mass: Matrix
    stiffness: Matrix
    damping: DampingSpec | None = None

    def dof_count(self) -> int:
        return len(self.mass)

    def build(self) -> LinearSystem:
        """The system; a :class:`_FieldError` with every problem of the matrices at once."""
        n = len(self.mass)
        errors = []
        for name, a in (("stiffness", self.stiffness), ("damping", self.damping)):
            if isinstance(a, list) and len(a) != n:
                errors.append(((name,), f"must be {n}x{n} like mass; got {len(a)}x{len(a)}"))
        if errors:  # the matrices cannot even be compared
            raise _FieldError(items=errors)
        damping = self.damping
        M, K = np.array(self.mass), np.array(self.stiffness)
        given = np.array(damping) if isinstance(damping, list) else np.zeros_like(M)
        errors = _matrix_errors(M, given, K, _MATRIX_FIELDS)
        if isinstance(damping, ModalDamping) and len(damping.modal) not in (1, n):
            errors.append(
                (
                    ("damping", "modal"),
                    f"must be one ratio or {n} (one per mode); got {len(damping.modal)}",
                )
            )
        if errors:
            raise _FieldError(items=errors)
        if isinstance(damping, RayleighDamping):
            C = rayleigh_damping(M, K, damping.rayleigh.alpha, damping.rayleigh.beta)
        elif isinstance(damping, ModalDamping):
            C = _core(("damping", "modal"), lambda: modal_damping(M, K, damping.modal))
        else:
            C = given
        return _core((), lambda: LinearSystem(M, C, K), names=_MATRIX_FIELDS)


_MATRIX_FIELDS = {"`M`": "mass", "`C`": "damping", "`K`": "stiffness"}
_CHAIN_FIELDS = {
    "`M`": ("chain", "masses"),
    "`C`": ("chain", "dampers"),
    "`K`": ("chain", "springs"),
}


class ChainSpec(Model):
    masses: Vector
    springs: Vector
    dampers: Vector | None = None


class ChainSystem(Model):
    """``wall - k1/c1 - m1 - k2/c2 - m2 ... [- k_{n+1}/c_{n+1} - wall]``."""

    chain: ChainSpec

    def dof_count(self) -> int:
        return len(self.chain.masses)

    def build(self) -> LinearSystem:
        """The system; a :class:`_FieldError` with every problem of the chain at once."""
        c = self.chain
        errors = []
        for name, values in (
            ("masses", c.masses),
            ("springs", c.springs),
            ("dampers", c.dampers or []),
        ):
            if any(v < 0 for v in values):
                errors.append((("chain", name), "must all be >= 0"))
        if any(v == 0 for v in c.masses):
            errors.append((("chain", "masses"), "must all be > 0"))
        n = len(c.masses)
        if len(c.springs) not in (n, n + 1):
            errors.append(
                (
                    ("chain", "springs"),
                    f"needs {n} entries (left wall only) or {n + 1} (walls at both "
                    f"ends) for {n} masses; got {len(c.springs)}",
                )
            )
        if c.dampers is not None and len(c.dampers) != len(c.springs):
            errors.append(
                (
                    ("chain", "dampers"),
                    f"needs as many entries as springs ({len(c.springs)}); got {len(c.dampers)}",
                )
            )
        if errors:
            raise _FieldError(items=errors)
        return _core(
            (), lambda: LinearSystem.chain(c.masses, c.springs, c.dampers), names=_CHAIN_FIELDS
        )


def _system_kind(value: Any) -> str | None:
    if isinstance(value, BaseModel):
        return {
            OneDofSystem: "system-one-dof",
            MatrixSystem: "system-matrices",
            ChainSystem: "system-chain",
        }.get(type(value))
    if not isinstance(value, dict):
        return None
    if "chain" in value:
        return "system-chain"
    if isinstance(value.get("mass"), list) or isinstance(value.get("stiffness"), list):
        return "system-matrices"
    return "system-one-dof"


SystemSpec = _tagged(
    _system_kind,
    "system_form",
    "must be a mapping: mass/damping/stiffness, natural_frequency/damping_ratio, matrices, "
    "or chain",
    system_one_dof=OneDofSystem,
    system_matrices=MatrixSystem,
    system_chain=ChainSystem,
)
#: Union members by the tag pydantic puts in an error's location.
_TAGGED = {
    "system-one-dof": "OneDofSystem",
    "system-matrices": "MatrixSystem",
    "system-chain": "ChainSystem",
    "damping-matrix": None,
    "damping-rayleigh": "RayleighDamping",
    "damping-modal": "ModalDamping",
    "initial-one": "InitialState",
    "initial-list": "InitialState",
    "values-list": None,
    "values-range": "Range",
}


# --------------------------------------------------------------------------- the rest


class Forcing(Model):
    """``F(t) = amplitude * cos(omega t + phase)``; ``omega`` given directly or as a ratio.

    A scenario with only a ``sweep:`` may leave the frequency out: the sweep supplies it.
    """

    amplitude: Vector
    frequency: NonNegative | None = None
    frequency_ratio: Positive | None = None
    phase: Number = 0.0

    @model_validator(mode="after")
    def _one_frequency(self):
        if self.frequency is not None and self.frequency_ratio is not None:
            raise PydanticCustomError(
                "frequency_form",
                "give exactly one of frequency (rad/s) or frequency_ratio (omega / omega_n); "
                "both given",
            )
        return self

    def check_frequency(self):
        """The time simulation needs a frequency; a sweep alone does not."""
        if self.frequency is None and self.frequency_ratio is None:
            raise PydanticCustomError(
                "frequency_form",
                "needs frequency (rad/s) or frequency_ratio (omega / omega_n) for the time "
                "simulation; neither given",
            )


class InitialState(Model):
    displacement: Vector = Field(default_factory=lambda: [0.0])
    velocity: Vector = Field(default_factory=lambda: [0.0])


def _initial_kind(value: Any) -> str | None:
    if isinstance(value, (dict, InitialState)):
        return "initial-one"
    if isinstance(value, list):
        return "initial-list"
    return None


InitialSpec = _tagged(
    _initial_kind,
    "initial_form",
    "must be one state {displacement: .., velocity: ..} or a list of such states",
    initial_one=InitialState,
    initial_list=list[InitialState],
)


def _integrator(value: Any) -> str:
    if not isinstance(value, str):
        raise PydanticCustomError(
            "integrator", "must be an integrator name, not {got}", {"got": _describe(value)}
        )
    if value not in INTEGRATORS:
        close = difflib.get_close_matches(value, INTEGRATORS, n=1)
        hint = f"did you mean {close[0]!r}? " if close else ""
        raise PydanticCustomError(
            "integrator",
            "unknown integrator {got}; {hint}choose one of: {known}",
            {"got": shown(value), "hint": hint, "known": ", ".join(INTEGRATORS)},
        )
    return value


IntegratorName = Annotated[str, PlainValidator(_integrator)]


class Simulation(Model):
    duration: Positive
    step: Positive
    integrator: IntegratorName = "rk4"
    rtol: Positive = 1e-9
    atol: Positive = 1e-12
    max_evaluations: int = Field(default=DEFAULT_MAX_EVALUATIONS, gt=0)

    @model_validator(mode="after")
    def _grid(self):
        if self.step > self.duration * (1 + 1e-9):
            raise _field_error(
                "step", f"({self.step:g} s) must not exceed duration ({self.duration:g} s)"
            )
        points = output_count(self.duration, self.step)
        if points > MAX_POINTS:
            raise _field_error(
                "step",
                f"gives {points:,} output times, over the limit of {MAX_POINTS:,}; use a step "
                f"larger than {self.duration / MAX_POINTS:.4g} s or a shorter duration",
            )
        return self


#: Most frequencies (or study values) of one range.
MAX_SWEEP_POINTS = 100_000


class Range(Model):
    """A grid from ``start`` to ``stop`` (both included) of ``points`` values."""

    start: NonNegative
    stop: Positive
    points: int = Field(default=1000)
    spacing: Literal["linear", "log"] = "linear"

    @field_validator("points", mode="before")
    @classmethod
    def _points(cls, value):
        if isinstance(value, bool) or not isinstance(value, int):
            whole = isinstance(value, float) and value.is_integer() and abs(value) < 1e15
            raise PydanticCustomError(
                "points",
                "must be a whole number, not {got}{hint}",
                {
                    "got": _describe(value),
                    "hint": f" (write {int(value)})" if whole else _number_hint(value),
                },
            )
        if value < 3:
            raise PydanticCustomError(
                "points", "must be >= 3 so that peaks can be found (got {got})", {"got": value}
            )
        if value > MAX_SWEEP_POINTS:
            raise PydanticCustomError(
                "points",
                "must be at most {limit} (got {got}); peaks are refined on the exact "
                "response, so a coarse grid loses none",
                {"limit": f"{MAX_SWEEP_POINTS:,}", "got": f"{value:.3g}"},
            )
        return value

    @model_validator(mode="after")
    def _ordered(self):
        if self.start >= self.stop:
            raise _field_error(
                "stop", f"({self.stop:g}) must be greater than start ({self.start:g})"
            )
        if self.spacing == "log" and self.start <= 0:
            raise _field_error("start", "must be > 0 for log spacing")
        message = self.crowded()
        if message:
            raise _field_error("points", message)
        return self

    def grid(self, points: int | None = None, scale: float = 1.0) -> np.ndarray:
        """The values, shape (points,), times ``scale``; ``points`` overrides the range's."""
        points = self.points if points is None else points
        if self.spacing == "log":
            values = np.geomspace(self.start, self.stop, points)
        else:
            values = np.linspace(self.start, self.stop, points)
        return values * scale if scale != 1.0 else values

    def _fits(self, points: int, scale: float) -> bool:
        return bool(np.all(np.diff(self.grid(points, scale)) > 0))

    def crowded(self, points: int | None = None, scale: float = 1.0, what: str = "") -> str:
        """Why the grid of ``points`` values (times ``scale``, described by ``what``) is not
        strictly increasing in double precision, with the most points that fit; ``""`` when
        it is."""
        points = self.points if points is None else points
        if self._fits(points, scale):
            return ""
        close = f"start ({self.start!r}) and stop ({self.stop!r}) are too close"
        lo, hi = 2, points  # the most points that fit, by bisection: lo fits, hi does not
        if not self._fits(lo, scale):
            return f"{what}{close}: no two values of their grid are distinct; widen the range"
        while hi - lo > 1:
            mid = (lo + hi) // 2
            lo, hi = (mid, hi) if self._fits(mid, scale) else (lo, mid)
        if lo < 3:
            return f"{what}{close} for any grid of 3 or more distinct values; widen the range"
        return (
            f"{what}{close} for {points:,} distinct values in double precision; use at most "
            f"{lo:,} points, or widen the range"
        )


class Sweep(Model):
    ratio: Range | None = None
    frequency: Range | None = None
    reference: Positive | None = None

    @model_validator(mode="after")
    def _one_range(self):
        if (self.ratio is None) == (self.frequency is None):
            raise PydanticCustomError(
                "sweep_form",
                "give exactly one of ratio (omega / reference) or frequency (rad/s) ranges",
            )
        return self


def _values_kind(value: Any) -> str | None:
    if isinstance(value, list):
        return "values-list"
    if isinstance(value, (dict, Range)):
        return "values-range"
    return None


StudyValues = _tagged(
    _values_kind,
    "study_values",
    "must be a list of numbers or a range {start: .., stop: .., points: .., spacing: linear|log}",
    values_list=list[Number],
    values_range=Range,
)

#: Most members a study may have (the product of the lengths of its value lists).
MAX_STUDY_MEMBERS = 200
_FIELD_PATH = r"^[A-Za-z_][A-Za-z0-9_]*(\.([A-Za-z_][A-Za-z0-9_]*|[0-9]+))*$"


def _member_count(vary: dict) -> int:
    return math.prod(len(v) if isinstance(v, list) else v.points for v in vary.values())


class Study(Model):
    """Vary one or two scalar fields of the scenario; two fields vary over their grid."""

    vary: dict[str, StudyValues]

    @field_validator("vary")
    @classmethod
    def _fields(cls, value):
        import re

        if not 1 <= len(value) <= 2:
            raise PydanticCustomError(
                "study_fields",
                "must name one or two fields to vary; got {count}",
                {"count": len(value)},
            )
        for path, values in value.items():
            if not re.fullmatch(_FIELD_PATH, path) or path.split(".")[0] in ("study", "name"):
                raise PydanticCustomError(
                    "study_fields",
                    "{path} is not a field path like system.damping_ratio or forcing.amplitude.0",
                    {"path": shown(path)},
                )
            if isinstance(values, list) and not values:
                raise _field_error(path, "must hold at least one value")
        count = _member_count(value)
        if count > MAX_STUDY_MEMBERS:
            raise PydanticCustomError(
                "study_fields",
                "would have {count} members, more than {limit}; vary fewer values",
                {"count": count, "limit": MAX_STUDY_MEMBERS},
            )
        return value

    def member_count(self) -> int:
        return _member_count(self.vary)

    def grid(self) -> list[dict[str, float]]:
        """Every member's values, the last field varying fastest."""
        import itertools

        axes = [
            (path, list(v) if isinstance(v, list) else v.grid().tolist())
            for path, v in self.vary.items()
        ]
        return [
            dict(zip([p for p, _ in axes], combo))
            for combo in itertools.product(*(values for _, values in axes))
        ]


#: Limits that keep the work of a file proportional to its size (the README's table).
#: Most values one analysis writes: DOF x output times x initial states x study members for
#: a simulation, DOF x frequencies x members for a sweep (``timeseries.csv`` holds about
#: four numbers per value: a 1-DOF run of 10^6 points writes 143 MB and peaks at 0.9 GB).
MAX_VALUES = 1_000_000
#: Most degrees of freedom of any system. A time simulation forms dense functions of the
#: 2n x 2n state matrix, and a sweep refines every mode's peak in every DOF (n^2
#: refinements of O(n) each, and as many marks in its figures): on the 2-core machine,
#: busy, a 100-mass chain's sweep of 10,000 points takes 23 s, a 200-mass one of 400
#: points 55 s, and a 2,000-mass one would take hours.
MAX_DOF = 100
#: Longest title, in characters: it is drawn above every figure.
MAX_TITLE_LENGTH = 200


def member_label(values: dict) -> str:
    """A study member in words: ``zeta = 0.1, ratio = 2``."""
    return ", ".join(f"{path.split('.')[-1]} = {value:g}" for path, value in values.items())


class Scenario(Model):
    """A whole scenario file. See the README for every key and its unit."""

    name: str | None = None
    title: str | None = None
    system: SystemSpec
    forcing: Forcing | None = None
    initial: InitialSpec = Field(default_factory=InitialState)
    simulation: Simulation | None = None
    sweep: Sweep | None = None
    study: Study | None = None
    _source: str = PrivateAttr(default="<memory>")
    _document: dict = PrivateAttr(default_factory=dict)
    _members: list | None = PrivateAttr(default=None)

    @property
    def source(self) -> str:
        """The file the scenario came from (``"<memory>"`` when built from data)."""
        return self._source

    @property
    def document(self) -> dict:
        """The parsed YAML document the scenario was validated from (a deep copy)."""
        import copy

        return copy.deepcopy(self._document)

    @field_validator("name")
    @classmethod
    def _name(cls, value):
        import re

        if value in RESERVED_NAMES:
            raise PydanticCustomError(
                "name",
                "{got} is a file springmass writes at the top of the output folder; "
                "choose another name",
                {"got": shown(value)},
            )
        if value is None:
            raise PydanticCustomError(
                "name",
                "is empty (null); write a name, or remove the line to use the file's name",
            )
        if not re.fullmatch(NAME_PATTERN, value):
            raise PydanticCustomError(
                "name",
                "must be letters, digits, '-', '_' and single inner dots only (it names the "
                "output folder); got {got}",
                {"got": shown(value)},
            )
        if len(value) > MAX_NAME_LENGTH:
            raise PydanticCustomError(
                "name",
                "must be at most {limit} characters (it names the output folder); got {count}",
                {"limit": MAX_NAME_LENGTH, "count": len(value)},
            )
        return value

    @field_validator("title")
    @classmethod
    def _title(cls, value):
        if value is not None and len(value) > MAX_TITLE_LENGTH:
            raise PydanticCustomError(
                "title",
                "has {count} characters, more than the limit of {limit} (it heads every "
                "figure); shorten it and keep the detail in a comment",
                {"count": f"{len(value):,}", "limit": MAX_TITLE_LENGTH},
            )
        return value

    @field_validator("initial")
    @classmethod
    def _states(cls, value):
        if isinstance(value, list) and not value:
            raise PydanticCustomError("initial", "must hold at least one state")
        return value

    @model_validator(mode="after")
    def _something_to_do(self):
        if self.simulation is None and self.sweep is None:
            raise PydanticCustomError(
                "analysis", "needs a `simulation:` section, a `sweep:` section, or both"
            )
        if self.simulation is not None and self.forcing is not None:
            try:
                self.forcing.check_frequency()
            except PydanticCustomError as exc:
                raise _field_error("forcing", exc.message()) from None
        if self.sweep is not None and self.forcing is None:
            raise _field_error(
                "forcing", "is required by `sweep:`: give forcing.amplitude, the force vector [N]"
            )
        return self

    @property
    def initial_states(self) -> list[InitialState]:
        return self.initial if isinstance(self.initial, list) else [self.initial]

    # -- to the numerical core ------------------------------------------------------

    def system_model(self) -> LinearSystem:
        """The :class:`LinearSystem` described by ``system:``."""
        try:
            return self.system.build()
        except _FieldError as exc:
            raise ConfigError(
                self.source, [Problem(("system",) + path, message) for path, message in exc.items]
            ) from None

    def force_model(self, system: LinearSystem) -> HarmonicForce | None:
        """The :class:`HarmonicForce` of ``forcing:``, or ``None`` for free vibration."""
        f = self.forcing
        if f is None:
            return None
        omega = f.frequency
        if omega is None:
            omega = f.frequency_ratio * self._lowest_frequency(
                system,
                ("forcing", "frequency_ratio"),
                "needs a natural frequency, but this system has none (zero stiffness: a free "
                "mass); give frequency in rad/s instead",
            )
        return HarmonicForce(self.force_amplitude(system), omega, math.radians(f.phase))

    def _lowest_frequency(self, system: LinearSystem, path: tuple, message: str) -> float:
        """The lowest non-zero natural frequency [rad/s]; a problem at ``path`` if none."""
        from .modal import modal_analysis

        omega_n = modal_analysis(system).lowest_frequency
        if omega_n <= 0:
            raise ConfigError(self.source, [Problem(path, message)])
        return omega_n

    def force_amplitude(self, system: LinearSystem) -> np.ndarray:
        """The force vector [N], shape (n,), that a sweep applies at every frequency."""
        if self.forcing is None:
            raise ConfigError(self.source, [Problem(("forcing",), "is required by `sweep:`")])
        return _broadcast(
            self.forcing.amplitude, system.n_dof, ("forcing", "amplitude"), self.source
        )

    def sweep_grid(self, system: LinearSystem, points: int | None = None):
        """``(omega, reference)``: the sweep's angular frequencies [rad/s] and reference.

        ``points`` overrides the scenario's number of points.
        """
        sweep = self.sweep
        if sweep is None:
            raise ConfigError(self.source, [Problem((), "has no `sweep:` section")])
        reference = sweep.reference
        if reference is None:
            reference = self._lowest_frequency(
                system,
                ("sweep", "reference"),
                "is required: the system has no natural frequency (a free mass) to take "
                "frequency ratios against; give reference in rad/s",
            )
        grid, kind = (
            (sweep.ratio, "ratio") if sweep.ratio is not None else (sweep.frequency, "frequency")
        )
        where = ""
        if points is not None:  # an override, from the API or --points: the file's rule
            whole = isinstance(points, (int, np.integer)) and not isinstance(points, bool)
            if not (whole and 3 <= points <= MAX_SWEEP_POINTS):
                raise ValueError(
                    f"`points` must be a whole number from 3 to {MAX_SWEEP_POINTS:,}; "
                    f"got {points!r}"
                )
            where = f"overridden to {points:,} points, "
            problems = self._sweep_values(system.n_dof, points, where)
            if problems:
                raise ConfigError(self.source, problems)
        scale = reference if sweep.ratio is not None else 1.0
        if sweep.ratio is not None:
            where += f"with reference {reference!r} rad/s (omega = ratio x reference), "
        message = grid.crowded(points, scale, where)
        if message:
            raise ConfigError(self.source, [Problem(("sweep", kind, "points"), message)])
        return grid.grid(points, scale), reference

    def initial_arrays(self, system: LinearSystem) -> tuple[np.ndarray, np.ndarray]:
        """Initial displacements and velocities, each of shape (m, n)."""
        return self._initial_arrays(system.n_dof)

    def _initial_arrays(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        x0, v0, problems = [], [], []
        for i, s in enumerate(self.initial_states):
            base = ("initial", i) if isinstance(self.initial, list) else ("initial",)
            for values, key, into in (
                (s.displacement, "displacement", x0),
                (s.velocity, "velocity", v0),
            ):
                try:
                    into.append(_broadcast(values, n, base + (key,), self.source))
                except ConfigError as exc:
                    problems.extend(exc.problems)
        if problems:
            raise ConfigError(self.source, problems)
        return np.array(x0), np.array(v0)

    def study_members(self) -> list[tuple[dict[str, float], Scenario]]:
        """``(values, scenario)`` for every member of ``study:`` (``[]`` without one).

        Each member is this scenario's document without ``study:`` and with the varied
        fields set, validated like a file of its own; a member that is not a valid scenario
        is a :class:`ConfigError` at ``study -> vary -> <field>``. They are built once (by the
        load-time check) and kept.
        """
        if self.study is None:
            return []
        if self._members is not None:
            return list(self._members)
        base = self.document
        base.pop("study", None)
        members, problems = [], []
        for values in self.study.grid():
            import copy

            data = copy.deepcopy(base)
            for path, value in values.items():
                message = _set_path(data, path, value)
                if message:
                    problems.append(Problem(("study", "vary", path), message))
            if problems:
                break
            try:
                member = scenario_from_data(data, self.source, default_name=self.name)
            except ConfigError as exc:
                setting = ", ".join(f"{p} = {v:g}" for p, v in values.items())
                for p in exc.problems:
                    field = " -> ".join(str(x) for x in p.path)
                    problems.append(
                        Problem(
                            ("study", "vary", _varied_field(values, p.path)),
                            f"with {setting}: [{field}] {p.message}"
                            if field
                            else f"with {setting}: {p.message}",
                        )
                    )
                break
            members.append((values, member))
        if problems:
            raise ConfigError(self.source, problems)
        self._members = members
        return list(members)

    def run_warnings(self) -> list[str]:
        """The warnings ``run`` gives before simulating (``validate`` prints them too): a
        duration that is not a whole number of steps, a step too coarse for the system or the
        forcing; and each study member's, as ``batch`` gives them."""
        from .modal import modal_analysis
        from .simulation import coarse_step_warning, output_grid

        members = [
            f"study member {member_label(values)}: {w}"
            for values, member in self.study_members()
            for w in member.run_warnings()
        ]
        sim = self.simulation
        if sim is None:
            return members
        _, grid = output_grid(sim.duration, sim.step)
        system = self.system_model()
        omega_max = float(modal_analysis(system).natural_frequencies[-1])
        force = self.force_model(system)
        omega_force = force.omega if force is not None else 0.0
        coarse = coarse_step_warning(omega_max, sim.step, sim.integrator, omega_force)
        return [w for w in (grid, coarse) if w] + members

    def _time_scales(self, system: LinearSystem) -> None:
        """Refuse runs whose fastest rate times the duration no double can resolve."""
        from .simulation import fastest_rate

        rate = fastest_rate(system)
        phase = rate * self.simulation.duration
        if phase > MAX_PHASE:
            raise ConfigError(
                self.source,
                [
                    Problem(
                        ("simulation", "duration"),
                        f"covers {phase:.3g} rad of the system's fastest motion "
                        f"({rate:.3g} rad/s), more than {MAX_PHASE:.0e}: no solution, exact or "
                        "not, keeps any digit over that; shorten the duration or check the units",
                    )
                ],
            )

    def _limits(self) -> list[Problem]:
        """Refusals of work out of proportion to the file (see :data:`MAX_VALUES`)."""
        n, states = self.system.dof_count(), len(self.initial_states)
        members = self.study.member_count() if self.study is not None else 1
        if n > MAX_DOF:  # the matrices are not built: 20,000 masses are 3 GB of them
            chain = isinstance(self.system, ChainSystem)
            return [
                Problem(
                    ("system", "chain", "masses") if chain else ("system", "mass"),
                    (f"has {n:,} masses" if chain else f"is {n:,}x{n:,}")
                    + f", more than the limit of {MAX_DOF} DOF (the work grows as n^3); "
                    + ("model fewer, heavier masses" if chain else "model fewer DOF"),
                )
            ]
        problems = []
        many = f" x {members} study members" if members > 1 else ""
        sim = self.simulation
        if sim is not None:
            points = output_count(sim.duration, sim.step)
            values = n * points * states * members
            if values > MAX_VALUES:
                per_state = f" x {states} initial states" if states > 1 else ""
                most = MAX_VALUES // (n * states * members)
                fix = "use fewer initial states or study members"
                if most >= 2:
                    fix = (
                        f"use a step of at least {_round_up(sim.duration / (most - 1))} s (at "
                        f"most {most:,} output times), a shorter duration, or fewer initial "
                        "states or study members"
                    )
                problems.append(
                    Problem(
                        ("simulation", "step"),
                        f"gives {n} DOF x {points:,} output times{per_state}{many} = "
                        f"{values:,} values to write, over the limit of {MAX_VALUES:,}; {fix}",
                    )
                )
        if self.sweep is not None:
            problems += self._sweep_values(n, (self.sweep.ratio or self.sweep.frequency).points)
        return problems

    def _sweep_values(self, n: int, points: int, option: str = "") -> list[Problem]:
        """The values limit of a sweep of ``points`` frequencies (``option``: where the
        number came from, when not from the file)."""
        members = self.study.member_count() if self.study is not None else 1
        values = n * points * members
        if values <= MAX_VALUES:
            return []
        many = f" x {members} study members" if members > 1 else ""
        return [
            Problem(
                ("sweep", "ratio" if self.sweep.ratio is not None else "frequency", "points"),
                f"{option}gives {n} DOF x {points:,} frequencies{many} = {values:,} values to "
                f"write, over the limit of {MAX_VALUES:,}; use at most "
                f"{MAX_VALUES // (n * members):,} points (peaks are refined on the exact "
                "response, so a coarse grid loses none)",
            )
        ]

    def check(self) -> None:
        """Run every cross-field check (sizes, physics) now; raise one ConfigError for all.

        When the system itself is wrong, the initial states and the force are still checked
        against the number of DOF its spec gives, so that one round reports everything.
        """
        problems = self._limits()
        if problems:
            raise ConfigError(self.source, problems)
        try:
            system = self.system_model()
        except ConfigError as exc:
            problems, n = list(exc.problems), self.system.dof_count()
            checks = [lambda: self._initial_arrays(n)]
            if self.forcing is not None:
                checks.append(
                    lambda: _broadcast(
                        self.forcing.amplitude, n, ("forcing", "amplitude"), self.source
                    )
                )
        else:
            checks = [lambda: self.initial_arrays(system)]
            if self.simulation is not None:
                checks += [lambda: self.force_model(system), lambda: self._time_scales(system)]
            if self.sweep is not None:
                checks += [lambda: self.force_amplitude(system), lambda: self.sweep_grid(system)]
            if self.study is not None:
                checks.append(self.study_members)
        for build in checks:
            try:
                build()
            except ConfigError as exc:
                problems.extend(exc.problems)
        if problems:
            raise ConfigError(self.source, problems)


def _round_up(x: float) -> str:
    """``x`` rounded up to 4 significant digits: a bound that still holds as printed."""
    unit = 10.0 ** (math.floor(math.log10(x)) - 3)
    return f"{math.ceil(x / unit - 1e-9) * unit:.4g}"


class _FieldError(ValueError):
    """Problems of a ``system:`` spec: ``items`` is a list of ``(path, message)``."""

    def __init__(self, path: tuple = (), message: str = "", items=None):
        self.items = list(items) if items is not None else [(path, message)]
        super().__init__("; ".join(m for _, m in self.items))


def _located(path: tuple, message: str, names: dict | None) -> tuple[tuple, str]:
    """``(path, message)`` of a core message: ``names`` maps the core's parameter names
    (the message's first word, e.g. ``"`M`"``) to scenario keys, so that
    ``"`K` must be symmetric"`` lands on ``stiffness``."""
    for core_name, field in (names or {}).items():
        if message.startswith(core_name):
            field = field if isinstance(field, tuple) else (field,)
            return path + field, message[len(core_name) :].strip()
    return path, message


def _core(path: tuple, build, names: dict[str, str] | None = None):
    """Call into the core; turn its ``ValueError`` into a field error at ``path``."""
    try:
        return build()
    except ValueError as exc:
        raise _FieldError(*_located(path, str(exc), names)) from None


def _matrix_errors(M, C, K, names: dict) -> list[tuple[tuple, str]]:
    """Every rule the matrices break (:func:`springmass.system.matrix_problems`), located."""
    return [_located((), message, names) for message in matrix_problems(M, C, K)]


def _varied_field(values: dict, path: tuple) -> str:
    """The varied field (``"system.mass"``) that a member's problem at ``path`` lies under,
    else the first one."""
    at = [str(x) for x in path]
    for field in values:
        parts = field.split(".")
        if at[: len(parts)] == parts:
            return field
    return next(iter(values))


def _set_path(data: dict, path: str, value: float) -> str | None:
    """Set ``data[a][b]... = value`` for ``path = "a.b..."``; a message when it cannot be."""
    parts = [int(p) if p.isdigit() else p for p in path.split(".")]
    node = data
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        where = shown(".".join(str(p) for p in parts[: depth + 1]), quote=False)
        if isinstance(part, int):
            if not isinstance(node, list) or not 0 <= part < len(node):
                return f"{where}: there is no list entry {part} to vary"
            if last:
                node[part] = value
            else:
                node = node[part]
        else:
            if not isinstance(node, dict):
                return f"{where}: the scenario has no mapping here to vary a key in"
            if last:
                node[part] = value
            else:
                node = node.setdefault(part, {})
    return None


def _broadcast(values: list[float], n: int, path: tuple, source: str) -> np.ndarray:
    if len(values) == n:
        return np.array(values)
    if len(values) == 1 and n > 1 and values[0] == 0:
        return np.zeros(n)
    raise ConfigError(
        source,
        [Problem(path, f"must have {n} entries, one per degree of freedom; got {len(values)}")],
    )


# --------------------------------------------------------------------------- loading


def _models_in(annotation) -> list[type[BaseModel]]:
    """Every model class an annotation can hold (through Optional, unions, lists)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for arg in typing.get_args(annotation) for m in _models_in(arg)]


def _keys_at(loc: tuple) -> list[str]:
    """The keys allowed in the mapping at ``loc`` (an error location, tags included)."""
    models: list[type[BaseModel]] = [Scenario]
    for part in loc:
        if isinstance(part, int):
            continue
        if part in _TAGGED:
            models = [m for m in models if m.__name__ == _TAGGED[part]]
            continue
        models = [
            m
            for model in models
            if part in model.model_fields
            for m in _models_in(model.model_fields[part].annotation)
        ]
    return sorted({name for model in models for name in model.model_fields})


#: pydantic's bound errors: the comparison they failed and the ``ctx`` key of the bound.
_BOUNDS = {
    "greater_than": (">", "gt"),
    "greater_than_equal": (">=", "ge"),
    "less_than": ("<", "lt"),
    "less_than_equal": ("<=", "le"),
}


#: Keys written under other names: the textbook's symbols and other programs' names.
_SYNONYMS = {
    "zeta": ("damping_ratio",),
    "xi": ("damping_ratio",),
    "k": ("stiffness", "springs"),
    "m": ("mass", "masses"),
    "c": ("damping", "dampers"),
    "wn": ("natural_frequency",),
    "omega_n": ("natural_frequency",),
    "omegan": ("natural_frequency",),
    "omega": ("frequency", "natural_frequency"),
    "w": ("frequency",),
    "dt": ("step",),
    "h": ("step",),
    "t_end": ("duration",),
    "tend": ("duration",),
    "x0": ("displacement",),
    "v0": ("velocity",),
    "f0": ("amplitude",),
    "force": ("amplitude", "forcing"),
    "method": ("integrator",),
    "solver": ("integrator",),
}


def _problem(error: dict, lines: dict[tuple, int]) -> Problem:
    path = tuple(p for p in error["loc"] if p not in _TAGGED)
    kind = error["type"]
    field = (error.get("ctx") or {}).get("field")
    if field:
        path += (field,)
    ctx = error.get("ctx") or {}
    if kind in ("number", "vector") and isinstance(ctx.get("text"), str):
        hint = _number_hint(ctx["text"], _unit_of(path))
        message = _NOT_NUMBER[kind].format(**{**ctx, "hint": hint})
    elif kind == "extra_forbidden":
        key = str(path[-1]) if path else ""
        allowed = _keys_at(tuple(error["loc"][:-1]))
        synonyms = [k for k in _SYNONYMS.get(key.lower(), ()) if k in allowed]
        # close: a typo (stifness, stpo), not another word of a shared suffix (mass_ratio)
        close = synonyms[:1] or difflib.get_close_matches(key, allowed, n=1, cutoff=0.7)
        hint = (
            f"; did you mean {close[0]!r}?"
            if close
            else f"; remove it (allowed here: {', '.join(allowed)})"
        )
        message = f"unknown key {shown(key)}{hint}"
    elif kind == "missing":
        message = "is required"
    elif kind in ("model_type", "model_attributes_type", "dict_type"):
        message = f"must be a mapping of keys to values, not {_describe(error.get('input'))}"
    elif kind == "list_type":
        message = f"must be a list, not {_describe(error.get('input'))}"
    elif kind == "string_type":
        plain = getattr(lines, "plain", {}).get(path)
        key = path[-1] if path and isinstance(path[-1], str) else None
        hint = (
            f' (write {key}: "{shown(plain, quote=False)}" to keep it as text)'
            if plain and key
            else ""
        )
        message = f"must be text, not {_describe(error.get('input'))}{hint}"
    elif kind in ("int_type", "int_from_float", "int_parsing"):
        value = error.get("input")
        hint = (
            f" (write {int(value)})"
            if isinstance(value, float) and value.is_integer()
            else _number_hint(value)
        )
        message = f"must be a whole number, not {_describe(value)}{hint}"
    elif kind in _BOUNDS:
        symbol, key = _BOUNDS[kind]
        bound = (error.get("ctx") or {}).get(key)
        message = f"must be {symbol} {bound}, not {_describe(error.get('input'))}"
    elif kind == "literal_error":
        expected = error.get("ctx", {}).get("expected", "")
        message = f"must be one of {expected}, not {_describe(error.get('input'))}"
    else:
        message = error["msg"]
        if message.startswith("Value error, "):
            message = message[len("Value error, ") :]
    return Problem(path, message, _line_of(path + tuple(ctx.get("at", ())), lines))


def scenario_from_data(
    data: Any, source: str = "<memory>", lines=None, default_name: str = "scenario"
) -> Scenario:
    """Validate already-parsed data (a dict) into a checked :class:`Scenario`."""
    lines = lines or {}
    if not isinstance(data, dict):
        raise ConfigError(
            source,
            [
                Problem(
                    (),
                    f"must be a mapping of sections (system:, simulation:, ...), not "
                    f"{_describe(data)}",
                    1,
                )
            ],
        )
    try:
        scenario = Scenario.model_validate({"name": default_name, **data})
    except ValidationError as exc:
        problems = [_problem(e, lines) for e in exc.errors(include_url=False)]
        raise ConfigError(source, problems) from None
    scenario._source = source
    scenario._document = data
    try:
        scenario.check()
    except ConfigError as exc:
        problems = [
            Problem(p.path, p.message, p.line or _line_of(p.path, lines)) for p in exc.problems
        ]
        raise ConfigError(source, problems) from None
    return scenario


def _line_of(path: tuple, lines: dict) -> int | None:
    for cut in range(len(path), -1, -1):
        if path[:cut] in lines:
            return lines[path[:cut]]
    return None


def load_scenario(path: str | Path) -> Scenario:
    """Read, parse and validate one scenario file.

    Raises
    ------
    ConfigError
        With one :class:`~springmass.errors.Problem` per thing wrong, each naming the file,
        the line where known, the field path and the fix.
    """

    path = Path(path)
    source = str(path)
    data, lines = parse(read_text(path), source)
    stem = _stem_name(path)
    if isinstance(data, dict) and "name" not in data and not is_safe_name(stem):
        raise ConfigError(
            source,
            [
                Problem(
                    (),
                    (
                        f"the file name {shown(stem)} cannot be the scenario's name, which names "
                        f"its output folder (at most {MAX_NAME_LENGTH} letters, digits, '-', '_' "
                        "and single inner dots); add a `name:` or rename the file"
                    ),
                )
            ],
        )
    return scenario_from_data(data, source, lines, default_name=stem)


def _stem_name(path: Path) -> str:
    return path.stem


def name_clash(scenario: Scenario, earlier) -> str | None:
    """Why ``scenario`` cannot run beside ``earlier`` ones, or None: two scenarios of one
    ``name`` would write into one output folder, the second silently replacing the first."""
    clash = next((s for s in earlier if s.name == scenario.name), None)
    if clash is None:
        return None
    return (
        f"{scenario.source}: [name] {shown(scenario.name)} is already the name of "
        f"{clash.source}; give one of them another `name:`"
    )
