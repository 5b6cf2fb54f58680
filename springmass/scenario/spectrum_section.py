"""The ``spectrum:`` section: the response spectrum of the ``base:`` acceleration record.

``periods: {start, stop, points, spacing}`` [s] and ``damping_ratios: [0.05]``; the record
is ``base.acceleration`` given as a table (a cross-section rule of the Scenario).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..frequency.grid import spaced_grid
from ..spectrum import MAX_DAMPING_RATIOS, MAX_PERIODS
from .values import Model, Positive, Vector, describe, field_error


class PeriodRange(Model):
    """Oscillator periods from ``start`` to ``stop`` [s] (both included, both > 0)."""

    start: Positive
    stop: Positive
    points: int = Field(default=200, json_schema_extra={"minimum": 2, "maximum": MAX_PERIODS})
    spacing: Literal["linear", "log"] = "log"

    @field_validator("points", mode="before")
    @classmethod
    def _points(cls, value):
        if isinstance(value, bool) or not isinstance(value, int):
            raise PydanticCustomError(
                "points", "must be a whole number, not {got}", {"got": describe(value)}
            )
        if not 2 <= value <= MAX_PERIODS:
            raise PydanticCustomError(
                "points",
                "must be from 2 to {limit} (got {got})",
                {"limit": f"{MAX_PERIODS:,}", "got": value},
            )
        return value

    @model_validator(mode="after")
    def _ordered(self):
        if self.start >= self.stop:
            raise field_error(
                "stop", f"({self.stop:g} s) must be greater than start ({self.start:g} s)"
            )
        return self

    def grid(self) -> np.ndarray:
        """The periods [s], shape (points,)."""
        return spaced_grid(self.start, self.stop, self.points, self.spacing)


class Spectrum(Model):
    """Peak responses of 1-DOF oscillators of ``periods`` and ``damping_ratios`` to the
    ground acceleration record of ``base:``."""

    periods: PeriodRange
    damping_ratios: Vector = Field(default_factory=lambda: [0.05])

    @field_validator("damping_ratios")
    @classmethod
    def _ratios(cls, value):
        if not all(0 <= z < 1 for z in value):
            raise PydanticCustomError(
                "damping_ratios", "must all be >= 0 and < 1 (an oscillator that vibrates)"
            )
        if len(value) > MAX_DAMPING_RATIOS:
            raise PydanticCustomError(
                "damping_ratios",
                "must be at most {limit} ratios; got {got}",
                {"limit": MAX_DAMPING_RATIOS, "got": len(value)},
            )
        if len(set(value)) != len(value):
            raise PydanticCustomError("damping_ratios", "must not repeat a ratio")
        return value
