"""The :class:`Scenario` model: a whole file's sections, its name and title, and what
needs more than one section (something to do, a frequency for the forcing)."""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, PrivateAttr, WithJsonSchema, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..errors import shown
from ..output.paths import MAX_NAME_LENGTH, NAME_PATTERN, RESERVED_NAMES
from .analyses import Forcing, InitialSpec, InitialState, Simulation, Sweep
from .base import Base, GroundTable
from .build import CoreObjects
from .loads import ForcingSpec
from .nonlinear import NonlinearElement
from .plots import Plots
from .spectrum_section import Spectrum
from .study import Study
from .system import SystemSpec
from .values import MAX_TITLE_LENGTH, Model, field_error


class Scenario(Model, CoreObjects):
    """A whole scenario file. See the README for every key and its unit."""

    name: Annotated[
        str | None,
        WithJsonSchema({"type": "string", "pattern": NAME_PATTERN, "maxLength": MAX_NAME_LENGTH}),
    ] = None
    title: Annotated[
        str | None,
        WithJsonSchema({"type": ["string", "null"], "maxLength": MAX_TITLE_LENGTH}),
    ] = None
    system: SystemSpec
    forcing: ForcingSpec | None = None
    base: Base | None = None
    initial: InitialSpec = Field(default_factory=InitialState)
    simulation: Simulation | None = None
    sweep: Sweep | None = None
    study: Study | None = None
    spectrum: Spectrum | None = None
    nonlinear: list[NonlinearElement] | None = Field(default=None, min_length=1)
    plots: Plots | None = None
    _source: str = PrivateAttr(default="<memory>")
    _document: dict = PrivateAttr(default_factory=dict)
    _members: list | None = PrivateAttr(default=None)
    _sample: object = PrivateAttr(default=None)  # a sampled study's SampledMembers
    _case: object = PrivateAttr(default=None)  # the Case its check built
    _overrides: tuple = PrivateAttr(default=())

    @property
    def overrides(self) -> tuple:
        """The ``--set KEY=VALUE`` (:class:`~.overrides.Override`) set in its document."""
        return self._overrides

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
        if self.simulation is None and self.sweep is None and self.spectrum is None:
            raise PydanticCustomError(
                "analysis",
                "needs a `simulation:` section, a `sweep:` section, or both (or a `spectrum:` "
                "of a `base:` record)",
            )
        if self.spectrum is not None and not (
            self.base is not None and isinstance(self.base.acceleration, GroundTable)
        ):
            raise field_error(
                "spectrum",
                "needs a ground acceleration record: give base.acceleration as a table "
                "({type: table, file: ..})",
            )
        if self.simulation is not None and isinstance(self.forcing, Forcing):
            try:
                self.forcing.check_frequency()
            except PydanticCustomError as exc:
                raise field_error("forcing", exc.message()) from None
        if self.base is not None and self.forcing is not None and self.sweep is not None:
            raise field_error(
                "base",
                "and `forcing:` together are for a time simulation: a sweep answers one "
                "input at every frequency; sweep them in two scenarios",
            )
        if self.sweep is not None and self.base is not None and not self.base.harmonic:
            raise field_error(
                "base",
                "with `sweep:` must be a harmonic (type: harmonic): a sweep's response is "
                "to a harmonic ground motion at every frequency",
            )
        if self.sweep is not None and self.forcing is None and self.base is None:
            raise field_error(
                "forcing", "is required by `sweep:`: give forcing.amplitude, the force vector [N]"
            )
        if self.sweep is not None:
            self._sweep_method()
        return self

    def _sweep_method(self) -> None:
        """``harmonics`` and the nonlinear methods are of a sweep with ``nonlinear:`` forces;
        ``direct``, ``modal`` and ``modes`` of a linear one."""
        sweep, linear = self.sweep, self.nonlinear is None
        for key in ("harmonics", "stepped_sine"):
            if linear and getattr(sweep, key) is not None:
                raise field_error(
                    "sweep", f"{key} is of a sweep with `nonlinear:` forces; remove it"
                )
        if linear and sweep.method in ("harmonic-balance", "stepped-sine"):
            raise field_error(
                "sweep",
                f"method: {sweep.method} is of a sweep with `nonlinear:` forces; a linear "
                "sweep's method is direct or modal, or left out (the dense engine)",
            )
        if not linear and (sweep.method in ("direct", "modal") or sweep.modes is not None):
            key = "method" if sweep.method in ("direct", "modal") else "modes"
            raise field_error(
                "sweep",
                f"{key}: direct and modal sweeps are of a linear model; with `nonlinear:` "
                "forces use method: harmonic-balance or stepped-sine",
            )
        if sweep.method == "modal" and sweep.modes is None:
            raise field_error(
                "sweep",
                "method: modal needs modes: K, the number of lowest modes superposed",
            )
        if sweep.modes is not None and sweep.method != "modal":
            raise field_error(
                "sweep", "modes is the number of modes of method: modal; add method: modal"
            )

    @property
    def initial_states(self) -> list[InitialState]:
        return self.initial if isinstance(self.initial, list) else [self.initial]

    @property
    def sampled_members(self):
        """A ``sample:`` study's :class:`~.sample_build.SampledMembers`, as the loader drew
        and checked them (None without one)."""
        if self.study is None or self.study.sample is None:
            return None
        if self._sample is None:
            raise RuntimeError(
                "a study's members are built when the scenario is loaded; "
                "use load_scenario or scenario_from_data"
            )
        return self._sample

    def study_members(self) -> list[tuple[dict[str, float], Scenario]]:
        """``(values, scenario)`` for every member of ``study:`` (``[]`` without one), as
        the loader built them (:func:`~springmass.scenario.loading.expand_study`)."""
        if self.study is None or self.study.sample is not None:
            return []
        if self._members is None:
            raise RuntimeError(
                "a study's members are built when the scenario is loaded; "
                "use load_scenario or scenario_from_data"
            )
        return list(self._members)
