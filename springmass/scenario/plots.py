"""The ``plots:`` section: what a reader adjusts before a figure goes on a slide or into a
paper (formats, dpi, which figures and DOFs, x range, axis scales, phase, size).

Each key checks itself here; what needs the system (DOF numbers, the figures a scenario
draws, the ranges it computes) is checked by :func:`plot_problems` when the scenario's
case is built, and the result is one plain :class:`~springmass.output.plot_options.PlotOptions`.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import Field, PlainValidator, WithJsonSchema, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..errors import Problem
from ..output.plot_options import (
    COMPARE_FIGURES,
    FIGURE_NAMES,
    FORMATS,
    PlotOptions,
)
from .values import Model, describe, field_error

__all__ = ["MAX_PIXELS", "Plots", "plot_options", "plot_problems"]

#: Resolution of PNGs [dots per inch].
MIN_DPI, MAX_DPI = 30, 1200
#: Figure width and height [in]: the fonts keep their size in points, so a smaller figure
#: leaves the panels too little room.
MIN_SIZE, MAX_SIZE = (6.0, 4.0), (60.0, 40.0)
#: Most pixels of one PNG (width x height x dpi^2): ~4 bytes each while it is drawn.
MAX_PIXELS = 40_000_000


def _formats(value: Any) -> list[str]:
    """``format``: one of :data:`FORMATS` or a list of distinct ones."""
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not items:
        raise PydanticCustomError(
            "format",
            "must be one of {valid} or a list of them, not {got}",
            {"valid": ", ".join(FORMATS), "got": describe(value)},
        )
    for item in items:
        if item not in FORMATS:
            raise PydanticCustomError(
                "format",
                "{got} is no figure format; choose from {valid}",
                {
                    "got": repr(item) if isinstance(item, str) else describe(item),
                    "valid": ", ".join(FORMATS),
                },
            )
    if len(set(items)) < len(items):
        raise PydanticCustomError("format", "lists a format twice")
    return list(items)


def _names(value: Any) -> list[str]:
    if value == []:
        raise PydanticCustomError(
            "figures", "names no figure; leave `figures` out to draw all of them"
        )
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise PydanticCustomError(
            "figures",
            "must be a list of figure names (the file names without .png, e.g. [displacement, "
            "sweep_amplitude]), not {got}",
            {"got": describe(value)},
        )
    if len(set(value)) < len(value):
        raise PydanticCustomError("figures", "names a figure twice")
    return value


def _two_numbers(value: Any) -> bool:
    """Whether ``value`` is a list of two finite numbers (booleans are not numbers here)."""
    ok = isinstance(value, list) and len(value) == 2
    ok = ok and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
    return ok and all(math.isfinite(v) for v in value)


def _interval(value: Any) -> list[float]:
    if not _two_numbers(value):
        raise PydanticCustomError(
            "range",
            "must be two finite numbers [low, high], not {got}",
            {"got": str(value) if isinstance(value, list) else describe(value)},
        )
    if not value[0] < value[1]:
        raise PydanticCustomError(
            "range", "must rise: [low, high] with low < high; got {got}", {"got": str(value)}
        )
    return [float(v) for v in value]


_ALL_FIGURES = sorted({n for names in FIGURE_NAMES.values() for n in names} | set(COMPARE_FIGURES))
Formats = Annotated[
    Any,
    PlainValidator(_formats),
    WithJsonSchema(
        {
            "anyOf": [
                {"enum": list(FORMATS)},
                {"type": "array", "items": {"enum": list(FORMATS)}, "minItems": 1},
            ]
        }
    ),
]
Names = Annotated[
    Any,
    PlainValidator(_names),
    WithJsonSchema({"type": "array", "items": {"enum": _ALL_FIGURES}, "minItems": 1}),
]
Interval = Annotated[
    Any,
    PlainValidator(_interval),
    WithJsonSchema({"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}),
]


def _size(value: Any) -> list[float]:
    if not _two_numbers(value) or min(value) <= 0:
        (w0, h0), (w1, h1) = MIN_SIZE, MAX_SIZE
        raise PydanticCustomError(
            "size",
            f"must be [width, height] in inches, two numbers from [{w0:g}, {h0:g}] to "
            f"[{w1:g}, {h1:g}]; got {{got}}",
            {"got": str(value) if isinstance(value, list) else describe(value)},
        )
    return [float(v) for v in value]


Size = Annotated[
    Any,
    PlainValidator(_size),
    WithJsonSchema(
        {
            "type": "array",
            "items": {"type": "number", "exclusiveMinimum": 0},
            "minItems": 2,
            "maxItems": 2,
        }
    ),
]
Scale = Literal["linear", "log"]


class Plots(Model):
    """``plots:``: every key optional; without one a figure is drawn as without ``plots:``."""

    format: Formats | None = None
    dpi: int | None = Field(default=None, ge=MIN_DPI, le=MAX_DPI)
    figures: Names | None = None
    dofs: list[Annotated[int, Field(ge=1)]] | None = Field(default=None, min_length=1)
    time_range: Interval | None = None
    frequency_range: Interval | None = None
    x_scale: Scale | None = None
    y_scale: Scale | None = None
    phase: Literal["wrapped", "continuous"] | None = None
    size: Size | None = None

    @field_validator("dofs")
    @classmethod
    def _distinct(cls, value):
        if value is not None and len(set(value)) < len(value):
            raise PydanticCustomError("dofs", "lists a DOF twice")
        return value

    @model_validator(mode="after")
    def _bounds(self):
        if self.size is not None:
            (w, h), (w0, h0), (w1, h1) = self.size, MIN_SIZE, MAX_SIZE
            if not (w0 <= w <= w1 and h0 <= h <= h1):
                raise field_error(
                    "size",
                    f"must be [width, height] in inches from [{w0:g}, {h0:g}] to "
                    f"[{w1:g}, {h1:g}] (fonts keep their size in points); got [{w:g}, {h:g}]",
                )
        w, h = self.size or (16.0, 10.0)
        dpi = self.dpi or 100
        pixels = w * h * dpi * dpi
        if pixels > MAX_PIXELS:
            raise field_error(
                "dpi" if self.dpi is not None else "size",
                f"gives PNGs of {w * dpi:,.0f} x {h * dpi:,.0f} = {pixels:,.0f} pixels, more "
                f"than the limit of {MAX_PIXELS:,}; lower dpi or size",
            )
        if self.time_range is not None and self.time_range[0] < 0:
            raise field_error("time_range", "must start at t >= 0 s (a run starts at t = 0)")
        if self.frequency_range is not None and self.frequency_range[0] < 0:
            raise field_error("frequency_range", "must be of frequencies >= 0 rad/s")
        return self


def valid_figures(scenario) -> list[str]:
    """The figure names ``plots.figures`` may list for ``scenario`` (its sections')."""
    analyses = ["modes"] + [
        a for a in ("simulation", "sweep", "spectrum", "study") if getattr(scenario, a) is not None
    ]
    names = [n for a in analyses for n in FIGURE_NAMES[a]]
    if scenario.simulation is not None:
        names += COMPARE_FIGURES
    return names


def plot_problems(scenario, n_dof: int, run_end: float | None, omega) -> list[Problem]:
    """What of ``scenario.plots`` does not fit the scenario: unknown figures, DOFs beyond
    ``n_dof``, a time range past the run's end ``run_end`` [s] or a frequency range outside
    the sweep's ``omega`` [rad/s] (and the run's FFT band, which reaches to the Nyquist
    frequency)."""
    plots = scenario.plots
    if plots is None:
        return []
    problems = []
    if plots.figures is not None:
        valid = valid_figures(scenario)
        unknown = [f for f in plots.figures if f not in valid]
        if unknown:
            problems.append(
                Problem(
                    ("plots", "figures"),
                    f"{unknown[0]!r} is no figure of this scenario; choose from {', '.join(valid)}",
                )
            )
    if plots.dofs is not None:
        beyond = [d for d in plots.dofs if d > n_dof]
        if beyond:
            problems.append(
                Problem(
                    ("plots", "dofs"),
                    f"names DOF {beyond[0]}, but the system has {n_dof} DOF "
                    f"(DOFs are numbered 1 to {n_dof})",
                )
            )
        elif scenario.sweep is not None and isinstance(scenario.sweep.dofs, list):
            missing = [d for d in plots.dofs if d not in scenario.sweep.dofs]
            if missing:
                problems.append(
                    Problem(
                        ("plots", "dofs"),
                        f"names DOF {missing[0]}, which the sweep does not compute "
                        f"(sweep.dofs: {scenario.sweep.dofs}); add it there",
                    )
                )
    if plots.time_range is not None:
        if run_end is None:
            problems.append(Problem(("plots", "time_range"), "needs a `simulation:` section"))
        elif plots.time_range[0] >= run_end:
            problems.append(
                Problem(
                    ("plots", "time_range"),
                    f"starts at {plots.time_range[0]:g} s, at or after the run's end at "
                    f"{run_end:g} s",
                )
            )
    if plots.frequency_range is not None:
        if omega is None and run_end is None:
            problems.append(
                Problem(
                    ("plots", "frequency_range"),
                    "needs a `sweep:` or a `simulation:` (its FFT) to draw",
                )
            )
        elif omega is not None and run_end is None:
            lo, hi = float(omega[0]), float(omega[-1])
            w0, w1 = plots.frequency_range
            if w1 <= lo or w0 >= hi:
                problems.append(
                    Problem(
                        ("plots", "frequency_range"),
                        f"[{w0:g}, {w1:g}] rad/s misses the sweep's {lo:.4g} to {hi:.4g} rad/s",
                    )
                )
    return problems


def plot_options(
    plots: Plots | None, reference: float | None, run_end: float | None
) -> PlotOptions:
    """The :class:`PlotOptions` of ``plots:`` (the default without one); ``reference`` [rad/s]
    is the sweep's, ``run_end`` [s] the run's last time (a time range beyond it is cut)."""
    if plots is None:
        return PlotOptions()
    time_range = plots.time_range
    if time_range is not None and run_end is not None:
        time_range = [time_range[0], min(time_range[1], run_end)]

    def pair(value):
        return None if value is None else (float(value[0]), float(value[1]))

    return PlotOptions(
        formats=tuple(plots.format) if plots.format is not None else ("png",),
        dpi=plots.dpi,
        figures=None if plots.figures is None else tuple(plots.figures),
        dofs=None if plots.dofs is None else tuple(sorted(plots.dofs)),
        time_range=pair(time_range),
        frequency_range=pair(plots.frequency_range),
        x_scale=plots.x_scale,
        y_scale=plots.y_scale,
        phase=plots.phase,
        size=pair(plots.size),
        reference=reference,
    )
