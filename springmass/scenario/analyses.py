"""The ``forcing:``, ``initial:``, ``simulation:`` and ``sweep:`` sections (and ``Range``)."""

from __future__ import annotations

import difflib
import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, PlainValidator, WithJsonSchema, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..errors import shown
from ..frequency.grid import spaced_grid
from ..integrators import INTEGRATORS
from ..simulation import DEFAULT_MAX_EVALUATIONS, MAX_POINTS, MAX_SIMULATION_DOF, output_count
from .nonlinear import Poincare
from .values import (
    MAX_SWEEP_HARMONICS,
    MAX_SWEEP_MODES,
    MAX_SWEEP_POINTS,
    Model,
    NonNegative,
    Number,
    Positive,
    Vector,
    describe,
    field_error,
    hertz,
    number_hint,
    tagged,
)
from .vector_files import VectorFile


class HarmonicFields(Model):
    """``F(t) = amplitude * cos(omega t + phase)``; ``omega`` given directly (rad/s or Hz)
    or as a ratio: the fields of today's ``forcing:`` mapping (:class:`Forcing`) and of the
    typed ``{type: harmonic}`` load (:class:`~.loads.HarmonicLoad`), checked alike."""

    amplitude: Vector
    frequency: NonNegative | None = None
    frequency_ratio: Positive | None = None
    frequency_hz: NonNegative | None = None
    phase: Number = 0.0

    @model_validator(mode="after")
    def _one_frequency(self):
        if self.frequency is not None and self.frequency_ratio is not None:
            raise PydanticCustomError(
                "frequency_form",
                "give exactly one of frequency (rad/s) or frequency_ratio (omega / omega_n); "
                "both given",
            )
        if self.frequency_hz is not None and (
            self.frequency is not None or self.frequency_ratio is not None
        ):
            other = "frequency" if self.frequency is not None else "frequency_ratio"
            raise PydanticCustomError(
                "frequency_form",
                f"give exactly one of frequency (rad/s), frequency_ratio (omega / omega_n) or "
                f"frequency_hz (Hz); frequency_hz and {other} given",
            )
        return self

    @property
    def omega(self) -> float | None:
        """The angular frequency [rad/s] given as ``frequency`` or ``frequency_hz``."""
        return hertz(self.frequency, self.frequency_hz)


def _amplitude_kind(value: Any) -> str:
    return "amplitude-file" if isinstance(value, (dict, VectorFile)) else "amplitude-list"


#: A force vector [N]: a list (one entry per DOF, or ``[0]``) or ``{file: f.npz}``.
AmplitudeSpec = tagged(
    _amplitude_kind,
    "amplitude_form",
    "must be a list of forces [N] or {file: ..}",
    amplitude_list=Vector,
    amplitude_file=VectorFile,
)


class Forcing(HarmonicFields):
    """A ``forcing:`` mapping without ``type``: one harmonic force (the typed loads are in
    :mod:`.loads`). A scenario with only a ``sweep:`` may leave the frequency out: the sweep
    supplies it. ``amplitude`` may be read from a file (:mod:`.vector_files`): a large
    model's force vector."""

    amplitude: AmplitudeSpec

    def check_frequency(self):
        """The time simulation needs a frequency; a sweep alone does not."""
        if self.omega is None and self.frequency_ratio is None:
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


InitialSpec = tagged(
    _initial_kind,
    "initial_form",
    "must be one state {displacement: .., velocity: ..} or a list of such states",
    initial_one=InitialState,
    initial_list=list[InitialState],
)


def _integrator(value: Any) -> str:
    if not isinstance(value, str):
        raise PydanticCustomError(
            "integrator", "must be an integrator name, not {got}", {"got": describe(value)}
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


IntegratorName = Annotated[
    str, PlainValidator(_integrator), WithJsonSchema({"enum": list(INTEGRATORS)})
]


def _sweep_dofs(value: Any) -> str | list[int]:
    """``sweep.dofs``: ``all`` or a non-empty list of distinct DOF numbers from 1."""
    if value == "all":
        return value
    if not isinstance(value, list) or not value:
        raise PydanticCustomError(
            "dofs",
            "must be 'all' or a list of DOF numbers from 1, not {got}",
            {"got": describe(value)},
        )
    for d in value:
        if isinstance(d, bool) or not isinstance(d, int) or d < 1:
            raise PydanticCustomError(
                "dofs",
                "must list DOF numbers (whole numbers from 1), not {got}",
                {"got": describe(d) if not isinstance(d, int) or isinstance(d, bool) else d},
            )
    twice = sorted({d for d in value if value.count(d) > 1})
    if twice:
        raise PydanticCustomError("dofs", "lists DOF {dof} twice", {"dof": twice[0]})
    return value


#: ``all``, or DOF numbers from 1 (distinct: the loader says so; a schema cannot).
_DOFS_SCHEMA = {
    "anyOf": [
        {"const": "all"},
        {"type": "array", "items": {"type": "integer", "minimum": 1}, "minItems": 1},
    ]
}
SweepDofs = Annotated[Any, PlainValidator(_sweep_dofs), WithJsonSchema(_DOFS_SCHEMA)]


class Simulation(Model):
    duration: Positive
    step: Positive
    integrator: IntegratorName = "rk4"
    rtol: Positive = 1e-9
    atol: Positive = 1e-12
    max_evaluations: int = Field(default=DEFAULT_MAX_EVALUATIONS, gt=0)
    poincare: Poincare | None = None
    #: Mode superposition over the lowest ``modes`` modes, each solved exactly
    #: (:mod:`springmass.modal_simulation`), instead of ``integrator`` (an integrator asked
    #: for by name, as ``run --integrator`` and ``compare`` do, overrides it).
    modes: int | None = Field(default=None, ge=1, le=MAX_SIMULATION_DOF)
    #: The DOFs (numbers from 1, or ``all``) whose states ``timeseries.csv`` holds, of a
    #: file model above the dense limit (default: the loaded DOFs, see :mod:`.sparse_run`);
    #: a dense run writes every DOF.
    dofs: SweepDofs | None = None

    @model_validator(mode="after")
    def _grid(self):
        if self.step > self.duration * (1 + 1e-9):
            raise field_error(
                "step", f"({self.step:g} s) must not exceed duration ({self.duration:g} s)"
            )
        points = output_count(self.duration, self.step)
        if points > MAX_POINTS:
            raise field_error(
                "step",
                f"gives {points:,} output times, over the limit of {MAX_POINTS:,}; use a step "
                f"larger than {self.duration / MAX_POINTS:.4g} s or a shorter duration",
            )
        return self


class Range(Model):
    """A grid from ``start`` to ``stop`` (both included) of ``points`` values."""

    start: NonNegative
    stop: Positive
    points: int = Field(default=1000, json_schema_extra={"minimum": 3, "maximum": MAX_SWEEP_POINTS})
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
                    "got": describe(value),
                    "hint": f" (write {int(value)})" if whole else number_hint(value),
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
            raise field_error(
                "stop", f"({self.stop:g}) must be greater than start ({self.start:g})"
            )
        if self.spacing == "log" and self.start <= 0:
            raise field_error("start", "must be > 0 for log spacing")
        message = self.crowded()
        if message:
            raise field_error("points", message)
        return self

    def grid(self, points: int | None = None, scale: float = 1.0) -> np.ndarray:
        """The values, shape (points,), times ``scale``; ``points`` overrides the range's."""
        values = spaced_grid(
            self.start, self.stop, self.points if points is None else points, self.spacing
        )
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


class SteppedSineBeside(Model):
    """``sweep.stepped_sine``: the time-domain stepped-sine experiment run beside a
    harmonic-balance sweep, up then down ``points`` frequencies spread over the sweep's
    range, drawn on its figure and checked against its curve (see :mod:`.nonlinear_sweep`)."""

    points: int = Field(ge=3, le=MAX_SWEEP_POINTS)


class Sweep(Model):
    """One range of ratios ``omega / reference``, of ``frequency`` [rad/s] or of
    ``frequency_hz`` [Hz]; the reference in rad/s or Hz (default: the lowest mode).

    ``dofs``: the DOFs whose resonances and antiresonances are searched and which
    ``sweep.csv`` holds: a list of DOF numbers from 1, or ``all``; default every DOF up to
    20 DOF, above that the DOFs where the load acts.

    ``harmonics``, ``method`` and ``stepped_sine`` are of a sweep with ``nonlinear:`` forces
    (see :mod:`.nonlinear_sweep`): harmonics kept (default 7), harmonic-balance continuation
    or the time-domain stepped-sine experiment (default harmonic-balance), and the
    experiment run beside the continuation as its check.

    A linear sweep's ``method`` is the dense engine when left out (models up to
    :data:`~.values.MAX_DOF` DOF), ``direct`` (one sparse LU per frequency, exact) or
    ``modal`` (superposition of the lowest ``modes`` modes, the truncation error stated);
    a model of more DOF must name one (see :mod:`.sparse_case`)."""

    ratio: Range | None = None
    frequency: Range | None = None
    frequency_hz: Range | None = None
    reference: Positive | None = None
    reference_hz: Positive | None = None
    dofs: SweepDofs | None = None
    harmonics: int | None = Field(default=None, ge=1, le=MAX_SWEEP_HARMONICS)
    method: Literal["harmonic-balance", "stepped-sine", "direct", "modal"] | None = None
    modes: int | None = Field(default=None, ge=1, le=MAX_SWEEP_MODES)
    stepped_sine: SteppedSineBeside | None = None

    def dof_problem(self, n: int) -> str:
        """Why ``dofs`` does not fit a system of ``n`` DOF; ``""`` when it does."""
        if isinstance(self.dofs, list):
            missing = [d for d in self.dofs if d > n]
            if missing:
                return (
                    f"names DOF {missing[0]}, but the system has {n} DOF "
                    f"(DOFs are numbered 1 to {n})"
                )
        return ""

    @model_validator(mode="after")
    def _one_range(self):
        given = [r for r in (self.ratio, self.frequency, self.frequency_hz) if r is not None]
        if len(given) != 1:
            raise PydanticCustomError(
                "sweep_form",
                "give exactly one of ratio (omega / reference), frequency (rad/s) or "
                "frequency_hz (Hz) ranges",
            )
        if self.reference is not None and self.reference_hz is not None:
            raise field_error(
                "reference_hz", "give reference (rad/s) or reference_hz (Hz), not both"
            )
        return self

    @property
    def grid_range(self) -> tuple[str, Range, float]:
        """``(key, range, scale)`` of the one range given: ``omega = scale x value`` for
        ``frequency`` (1) and ``frequency_hz`` (2 pi); a ratio's scale is its reference."""
        if self.ratio is not None:
            return "ratio", self.ratio, math.nan
        if self.frequency is not None:
            return "frequency", self.frequency, 1.0
        return "frequency_hz", self.frequency_hz, 2 * math.pi

    @property
    def reference_rad(self) -> float | None:
        """The reference [rad/s], from ``reference`` or ``reference_hz``; None if neither."""
        return hertz(self.reference, self.reference_hz)
