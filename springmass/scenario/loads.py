"""The typed loads of ``forcing:`` (issue 11): one mapping with a ``type``, or a list of
them (summed). A mapping without ``type`` stays today's harmonic :class:`~.analyses.Forcing`.

Amplitudes are N (a vector of one entry per DOF, as ``forcing.amplitude``), times s,
frequencies rad/s (or Hz with a ``_hz`` key), phases degrees. :mod:`.load_build` turns the
models into :mod:`springmass.loads` objects, checked against the system and the run.
"""

from __future__ import annotations

import difflib
from typing import Annotated, Any, Literal

from pydantic import Field, PlainValidator, WithJsonSchema, model_validator
from pydantic_core import PydanticCustomError

from ..errors import shown
from .analyses import Forcing, HarmonicFields
from .values import (
    Model,
    NonNegative,
    Number,
    Positive,
    Vector,
    describe,
    field_error,
    hertz,
    tagged,
)


def _one_of(model: Model, keys: tuple[str, ...], required: bool, what: str) -> None:
    """At most one (exactly one when ``required``) of ``keys`` is given."""
    given = [k for k in keys if getattr(model, k) is not None]
    if len(given) > 1 or (required and not given):
        forms = " or ".join(keys)
        found = f"{' and '.join(given)} given" if given else "neither given"
        raise PydanticCustomError(
            "frequency_form", f"give exactly one of {forms} ({what}); {found}"
        )


class HarmonicLoad(HarmonicFields):
    """``amplitude cos(omega t + phase)``; ``omega`` in rad/s, Hz, or as a ratio to omega_n."""

    type: Literal["harmonic"]


class StepLoad(Model):
    type: Literal["step"]
    amplitude: Vector
    start: NonNegative = 0.0


class RampLoad(Model):
    type: Literal["ramp"]
    amplitude: Vector
    start: NonNegative = 0.0
    rise_time: Positive


class PulseLoad(Model):
    type: Literal["pulse"]
    shape: Literal["rectangular", "half-sine", "triangular"]
    amplitude: Vector
    duration: Positive
    start: NonNegative = 0.0


class ImpulseLoad(Model):
    type: Literal["impulse"]
    magnitude: Vector
    at: NonNegative = 0.0


class ChirpLoad(Model):
    type: Literal["chirp"]
    amplitude: Vector
    start_frequency: Positive | None = None
    start_frequency_hz: Positive | None = None
    stop_frequency: Positive | None = None
    stop_frequency_hz: Positive | None = None
    sweep_duration: Positive
    spacing: Literal["linear", "log"] = "linear"

    @model_validator(mode="after")
    def _frequencies(self):
        _one_of(self, ("start_frequency", "start_frequency_hz"), True, "rad/s or Hz")
        _one_of(self, ("stop_frequency", "stop_frequency_hz"), True, "rad/s or Hz")
        return self

    @property
    def omegas(self) -> tuple[float, float]:
        """Start and stop angular frequencies [rad/s]."""
        return (
            hertz(self.start_frequency, self.start_frequency_hz),
            hertz(self.stop_frequency, self.stop_frequency_hz),
        )


def _values_kind(value: Any) -> str | None:
    if isinstance(value, list) and value and all(isinstance(v, list) for v in value):
        return "values-per-dof"
    return "values-one-dof"


TableValues = tagged(
    _values_kind,
    "values_form",
    "must be a list of numbers (one DOF) or a list of such lists (one per DOF)",
    values_one_dof=Vector,
    values_per_dof=list[Vector],
)


class TableLoad(Model):
    """A recorded load: ``file`` (CSV ``t,f1..fn`` beside the scenario) or inline
    ``time`` [s] and ``values`` [N] (one list, or one list per DOF)."""

    type: Literal["table"]
    file: str | None = None
    time: Vector | None = None
    values: TableValues | None = None

    @model_validator(mode="after")
    def _one_source(self):
        inline = self.time is not None or self.values is not None
        if (self.file is not None) == inline:
            raise PydanticCustomError(
                "table_form",
                "give either file (a CSV of t,f1..fn) or inline time: [...] and values: [...]",
            )
        if inline:
            if self.time is None or self.values is None:
                missing = "time" if self.time is None else "values"
                raise field_error(missing, "is required beside the other of time and values")
            rows = self.columns
            for j, column in enumerate(rows):
                if len(column) != len(self.time):
                    at = f" (DOF {j + 1})" if len(rows) > 1 else ""
                    raise field_error(
                        "values",
                        f"has {len(column)} values{at} for {len(self.time)} times; "
                        "give one value per time",
                    )
            if len(self.time) < 2:
                raise field_error("time", "needs at least 2 samples")
            for i in range(1, len(self.time)):
                if self.time[i] <= self.time[i - 1]:
                    raise field_error(
                        "time",
                        f"must increase: time[{i}] = {self.time[i]:g} s is not after "
                        f"time[{i - 1}] = {self.time[i - 1]:g} s",
                    )
        return self

    @property
    def columns(self) -> list[list[float]]:
        """The inline values, one list per DOF."""
        v = self.values
        return v if v and isinstance(v[0], list) else [v]


class UnbalanceLoad(Model):
    """A rotating unbalance: ``m_e omega^2 cos(omega t + phase)`` on DOF ``dof`` (1-based)."""

    type: Literal["unbalance"]
    mass_eccentricity: NonNegative
    frequency: NonNegative | None = None
    frequency_hz: NonNegative | None = None
    phase: Number = 0.0
    dof: int = Field(default=1, ge=1)

    @model_validator(mode="after")
    def _one_frequency(self):
        _one_of(self, ("frequency", "frequency_hz"), True, "rotation speed in rad/s or Hz")
        return self


#: Each load ``type`` and its model.
LOAD_TYPES = {
    "harmonic": HarmonicLoad,
    "step": StepLoad,
    "ramp": RampLoad,
    "pulse": PulseLoad,
    "impulse": ImpulseLoad,
    "chirp": ChirpLoad,
    "table": TableLoad,
    "unbalance": UnbalanceLoad,
}


def _bad_type(value: Any) -> None:
    """The error of a load mapping whose ``type`` is missing or unknown (a did-you-mean)."""
    known = ", ".join(LOAD_TYPES)
    kind = value.get("type") if isinstance(value, dict) else None
    if kind is None:
        raise field_error("type", f"is required in a list of loads: one of {known}")
    if not isinstance(kind, str):
        raise field_error("type", f"must be a load type ({known}), not {describe(kind)}")
    close = difflib.get_close_matches(kind.lower(), LOAD_TYPES, n=1)
    hint = f"did you mean {close[0]!r}? " if close else ""
    raise field_error("type", f"unknown load type {shown(kind)}; {hint}choose one of: {known}")


#: Always an error (a mapping of no known load type): none in the JSON Schema.
BadLoad = Annotated[Any, PlainValidator(_bad_type), WithJsonSchema(None)]


def _load_kind(value: Any) -> str | None:
    if not isinstance(value, dict):
        return None
    kind = value.get("type")
    return f"load-{kind}" if isinstance(kind, str) and kind in LOAD_TYPES else "load-bad"


_MEMBERS = {f"load_{name}": model for name, model in LOAD_TYPES.items()}

LoadSpec = tagged(
    _load_kind,
    "load_form",
    f"must be a load: a mapping with a type ({', '.join(LOAD_TYPES)})",
    **_MEMBERS,
    load_bad=BadLoad,
)


def _forcing_kind(value: Any) -> str | None:
    if isinstance(value, list):
        return "load-list"
    if isinstance(value, dict) and "type" not in value:
        return "forcing-cosine"
    return _load_kind(value)


#: The type of ``forcing:``: today's mapping without ``type`` (:class:`~.analyses.Forcing`),
#: one typed load, or a non-empty list of typed loads (summed).
ForcingSpec = tagged(
    _forcing_kind,
    "forcing_form",
    "must be a load (a mapping) or a list of loads",
    forcing_cosine=Forcing,
    **_MEMBERS,
    load_bad=BadLoad,
    load_list=Annotated[list[LoadSpec], Field(min_length=1)],
)


#: The union tags of a load in an error's location, and the model each stands for (read by
#: :mod:`.pydantic_errors`); ``load-list`` is a list, passed through.
LOAD_TAGS = {
    "forcing-cosine": "Forcing",
    **{f"load-{name}": model.__name__ for name, model in LOAD_TYPES.items()},
    "load-bad": None,
    "values-one-dof": None,
    "values-per-dof": None,
}
LIST_TAGS = ("load-list",)
