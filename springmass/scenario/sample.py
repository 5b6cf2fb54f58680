"""``study: sample:``: a Monte Carlo study, its distributions, and the rules its draws obey.

Every value is drawn up front from ``numpy.random.default_rng(seed)``, one field after the
other in the order of ``vary:`` (``count`` values each), so that a seed gives the same
members whatever computes them. A drawn value must obey the rule of the field it replaces
(a stiffness >= 0, a mass > 0): a sample that breaks it is refused when the file is
loaded, with the number of bad draws, the first one and what to do, never truncated or
redrawn in silence (that would change the distribution the file states).
"""

from __future__ import annotations

import re
import typing
from typing import Any, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..errors import shown
from .values import MAX_MAGNITUDE, Model, Number, Positive, field_error, tagged, unit_name

#: Most members of a sampled study (its CSV holds one row per member).
MAX_SAMPLE_COUNT = 1_000_000
#: Most fields a sample may vary.
MAX_SAMPLE_FIELDS = 8
#: Most members x DOF^2 of a sampled study: the stacked matrices of every member are
#: built at load time (3 x 8 bytes each, 240 MB at the limit).
MAX_SAMPLE_ENTRIES = 10_000_000
#: Most members of a sampled study with time metrics: each member is a time simulation
#: of its own (about 5 ms for a 1-DOF scenario of 2,000 steps on the 2-core machine).
MAX_SIMULATED_SAMPLES = 5_000


#: What a sampled study records of each member, per DOF: the largest |X_j| of the sweep
#: [m] and the frequency where it is reached [rad/s]; the largest |x_j(t)| of the
#: simulation [m] and the root mean square of x_j(t) [m].
Metric = Literal["peak_amplitude", "resonance_frequency", "max_displacement", "rms_displacement"]
METRICS: tuple[str, ...] = typing.get_args(Metric)
SWEEP_METRICS = ("peak_amplitude", "resonance_frequency")
#: The unit of each metric, for the CSV's documentation and the figures' axes.
METRIC_UNITS = {
    "peak_amplitude": "m",
    "resonance_frequency": "rad/s",
    "max_displacement": "m",
    "rms_displacement": "m",
}


def metric_analysis(metric: str) -> str:
    """The section a metric is measured on: ``"sweep"`` or ``"simulation"``."""
    return "sweep" if metric in SWEEP_METRICS else "simulation"


class Normal(Model):
    mean: Number
    std: Positive


class Uniform(Model):
    low: Number
    high: Number

    @model_validator(mode="after")
    def _ordered(self):
        if not self.low < self.high:
            raise field_error("high", f"({self.high:g}) must be greater than low ({self.low:g})")
        return self


class LogNormal(Model):
    """``median * exp(sigma * z)`` with ``z`` standard normal: always > 0."""

    median: Positive
    sigma: Positive


class NormalDraw(Model):
    normal: Normal


class UniformDraw(Model):
    uniform: Uniform


class LogNormalDraw(Model):
    lognormal: LogNormal


def _draw_kind(value: Any) -> str | None:
    if isinstance(value, (NormalDraw, UniformDraw, LogNormalDraw)):
        return {NormalDraw: "normal", UniformDraw: "uniform", LogNormalDraw: "lognormal"}[
            type(value)
        ]
    if isinstance(value, dict) and len(value) == 1:
        key = next(iter(value))
        return key if key in ("normal", "uniform", "lognormal") else None
    return None


Distribution = tagged(
    _draw_kind,
    "distribution",
    "must be one distribution: {normal: {mean: .., std: ..}}, {uniform: {low: .., high: ..}} "
    "or {lognormal: {median: .., sigma: ..}}",
    normal=NormalDraw,
    uniform=UniformDraw,
    lognormal=LogNormalDraw,
)

#: The fields a sample may vary, each with the rule its values obey (that of the field in
#: ``system:``): a one-DOF system's numbers and a chain's entries. Matrices are left out:
#: one entry of a symmetric matrix cannot be drawn alone.
_SAMPLED = {
    r"system\.(mass|natural_frequency)": "positive",
    r"system\.(damping|stiffness|damping_ratio)": "non_negative",
    r"system\.chain\.masses\.[0-9]+": "positive",
    r"system\.chain\.(springs|dampers)\.[0-9]+": "non_negative",
}
_RULES = {"positive": "must be > 0", "non_negative": "must be >= 0"}


def field_unit(path: str) -> str:
    """The unit of a field a sample may vary (``"N/m"`` for ``system.chain.springs.0``)."""
    parts = [p for p in path.split(".") if not p.isdigit()]
    return unit_name(parts[-1]) or "-"


def field_rule(path: str) -> str | None:
    """``"positive"`` or ``"non_negative"``: the rule of a field a sample may vary, else None."""
    return next((rule for pattern, rule in _SAMPLED.items() if re.fullmatch(pattern, path)), None)


class Sample(Model):
    """``count`` members, each field of ``vary`` drawn from its distribution."""

    count: int = Field(strict=True)
    seed: int = Field(strict=True)
    vary: dict[str, Distribution]

    @field_validator("count")
    @classmethod
    def _count(cls, value):
        if not 2 <= value <= MAX_SAMPLE_COUNT:
            raise PydanticCustomError(
                "count",
                "must be from 2 to {limit} members (got {got})",
                {"limit": f"{MAX_SAMPLE_COUNT:,}", "got": f"{value:,}"},
            )
        return value

    @field_validator("seed")
    @classmethod
    def _seed(cls, value):
        if not 0 <= value < 2**63:
            raise PydanticCustomError(
                "seed", "must be a whole number from 0 to 2^63 - 1 (got {got})", {"got": value}
            )
        return value

    @field_validator("vary")
    @classmethod
    def _fields(cls, value):
        if not 1 <= len(value) <= MAX_SAMPLE_FIELDS:
            raise PydanticCustomError(
                "sample_fields",
                "must name from 1 to {limit} fields to draw; got {count}",
                {"limit": MAX_SAMPLE_FIELDS, "count": len(value)},
            )
        for path in value:
            if field_rule(path) is None:
                raise PydanticCustomError(
                    "sample_fields",
                    "{path} cannot be sampled: a sample draws a one-DOF system's mass, "
                    "stiffness, damping, natural_frequency or damping_ratio, or a chain's "
                    "entries (system.chain.springs.0); write a matrix system as a chain",
                    {"path": shown(path)},
                )
        return value

    def draw(self) -> np.ndarray:
        """Every member's values, shape (count, fields), columns in the order of ``vary``."""
        rng = np.random.default_rng(self.seed)
        columns = []
        for spec in self.vary.values():
            if isinstance(spec, NormalDraw):
                columns.append(rng.normal(spec.normal.mean, spec.normal.std, self.count))
            elif isinstance(spec, UniformDraw):
                columns.append(rng.uniform(spec.uniform.low, spec.uniform.high, self.count))
            else:
                z = rng.standard_normal(self.count)
                columns.append(spec.lognormal.median * np.exp(spec.lognormal.sigma * z))
        return np.column_stack(columns)


def broken_draws(path: str, values: np.ndarray) -> str | None:
    """Why the draws ``values`` of ``path`` cannot all be members, or None.

    The field's own rules: finite, 0 or of magnitude 1e-100 to 1e100, and its sign rule.
    """
    rule = field_rule(path)
    magnitude = np.abs(values)
    bad = ~np.isfinite(values) | ((values != 0) & (magnitude > MAX_MAGNITUDE))
    bad |= (values != 0) & (magnitude < 1 / MAX_MAGNITUDE)
    bad |= values <= 0 if rule == "positive" else values < 0
    count = int(np.count_nonzero(bad))
    if not count:
        return None
    first = int(np.argmax(bad))
    hint = (
        "narrow the distribution, or draw a quantity that must stay positive from a lognormal"
        if np.isfinite(values[first])
        else "use a smaller sigma"
    )
    return (
        f"{count:,} of {values.size:,} draws break the field's rule ({_RULES[rule]}, finite, of "
        f"magnitude 1e-100 to 1e100), the first member {first + 1:,} with {values[first]:.6g}; "
        f"the study is refused rather than truncated: {hint}"
    )


def sample_size_problem(count: int, n_dof: int, simulated: bool) -> str | None:
    """Why ``count`` members of ``n_dof`` DOF are too many, or None (see the limits)."""
    if count * n_dof**2 > MAX_SAMPLE_ENTRIES:
        return (
            f"{count:,} members x {n_dof} DOF^2 = {count * n_dof**2:,} matrix entries, more "
            f"than the limit of {MAX_SAMPLE_ENTRIES:,}; draw at most "
            f"{MAX_SAMPLE_ENTRIES // n_dof**2:,} members"
        )
    if simulated and count > MAX_SIMULATED_SAMPLES:
        return (
            f"{count:,} members with time metrics (max_displacement, rms_displacement), more "
            f"than the limit of {MAX_SIMULATED_SAMPLES:,} (each member is a time simulation); "
            "draw fewer, or keep the sweep metrics only"
        )
    return None
