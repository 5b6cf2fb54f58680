"""The ``study:`` section: one or two scalar fields varied over lists or ranges (``vary:``),
or a Monte Carlo sample of many members (``sample:``, see :mod:`.sample`)."""

from __future__ import annotations

import math
from typing import Any

from pydantic import Field, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..errors import shown
from .analyses import Range
from .overrides import FIELD_PATH
from .sample import METRICS, Metric, Sample
from .values import MAX_STUDY_MEMBERS, Model, Number, field_error, tagged


def _values_kind(value: Any) -> str | None:
    if isinstance(value, list):
        return "values-list"
    if isinstance(value, (dict, Range)):
        return "values-range"
    return None


StudyValues = tagged(
    _values_kind,
    "study_values",
    "must be a list of numbers or a range {start: .., stop: .., points: .., spacing: linear|log}",
    values_list=list[Number],
    values_range=Range,
)


def _member_count(vary: dict) -> int:
    return math.prod(len(v) if isinstance(v, list) else v.points for v in vary.values())


class Study(Model):
    """Vary one or two scalar fields of the scenario (two fields vary over their grid), or
    draw a ``sample:`` and record its ``metrics:``."""

    vary: dict[str, StudyValues] | None = Field(
        default=None,
        json_schema_extra={
            "minProperties": 1,
            "maxProperties": 2,
            "propertyNames": {"pattern": FIELD_PATH, "not": {"pattern": r"^(study|name)(\.|$)"}},
        },
    )
    sample: Sample | None = None
    metrics: list[Metric] | None = None

    @model_validator(mode="after")
    def _one_kind(self):
        if (self.vary is None) == (self.sample is None):
            raise PydanticCustomError(
                "study_kind",
                "give either vary: (a grid of members) or sample: (a Monte Carlo study), "
                "exactly one",
            )
        if self.sample is not None and not self.metrics:
            raise field_error(
                "metrics",
                "is required by sample: name what to record of each member, from "
                + ", ".join(METRICS),
            )
        if self.sample is None and self.metrics is not None:
            raise field_error("metrics", "belongs to a sample: study (vary: writes every curve)")
        if self.metrics is not None and len(set(self.metrics)) != len(self.metrics):
            raise field_error("metrics", "names a metric twice")
        return self

    @field_validator("vary")
    @classmethod
    def _fields(cls, value):
        import re

        if value is None:
            return value
        if not 1 <= len(value) <= 2:
            raise PydanticCustomError(
                "study_fields",
                "must name one or two fields to vary; got {count}",
                {"count": len(value)},
            )
        for path, values in value.items():
            if not re.fullmatch(FIELD_PATH, path) or path.split(".")[0] in ("study", "name"):
                raise PydanticCustomError(
                    "study_fields",
                    "{path} is not a field path like system.damping_ratio or forcing.amplitude.0",
                    {"path": shown(path)},
                )
            if isinstance(values, list) and not values:
                raise field_error(path, "must hold at least one value")
        count = _member_count(value)
        if count > MAX_STUDY_MEMBERS:
            raise PydanticCustomError(
                "study_fields",
                "would have {count} members, more than {limit}; vary fewer values",
                {"count": count, "limit": MAX_STUDY_MEMBERS},
            )
        return value

    def member_count(self) -> int:
        """How many members the study has (drawn or on the grid)."""
        return self.sample.count if self.sample is not None else _member_count(self.vary)

    def written_members(self) -> int:
        """How many members write their curves (a sample writes metrics only)."""
        return 1 if self.sample is not None else _member_count(self.vary)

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


def member_label(values: dict) -> str:
    """A study member in words: ``zeta = 0.1, ratio = 2``."""
    return ", ".join(f"{path.split('.')[-1]} = {value:g}" for path, value in values.items())
