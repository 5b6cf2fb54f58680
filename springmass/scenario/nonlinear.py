"""The ``nonlinear:`` section (issue 14): force elements added to the linear system.

A list of mappings, each with a ``type`` and a place: ``dof: i`` (to the ground at DOF
``i``, 1-based) or ``between: [i, j]`` (a link, acting on ``x_i - x_j``). Units are SI:

==================  =================================  ==========================
type                parameters                         force [N]
==================  =================================  ==========================
cubic_spring        coefficient k3 [N/m^3] (< 0 soft)  ``k3 d^3``
quadratic_damping   coefficient c2 [N s^2/m^2] >= 0    ``c2 s |s|``
coulomb_friction    force F [N] > 0                    ``F sign(s)`` while sliding
stop                gap [m] >= 0, stiffness [N/m] > 0,  ``k (d -+ gap)`` beyond it
                    side both | positive | negative
==================  =================================  ==========================
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from ..errors import ConfigError, Problem
from ..system import HarmonicForce, LinearSystem
from .values import Model, NonNegative, Number, Positive, field_error

#: The parameters each type takes (besides ``type``, ``dof`` and ``between``), the
#: required ones first.
ELEMENT_KEYS = {
    "cubic_spring": (("coefficient",), ()),
    "quadratic_damping": (("coefficient",), ()),
    "coulomb_friction": (("force",), ()),
    "stop": (("gap", "stiffness"), ("side",)),
}
_UNITS = {
    ("cubic_spring", "coefficient"): "N/m^3",
    ("quadratic_damping", "coefficient"): "N s^2/m^2",
    ("coulomb_friction", "force"): "N",
    ("stop", "gap"): "m",
    ("stop", "stiffness"): "N/m",
}


class NonlinearElement(Model):
    """One element of ``nonlinear:``; which keys it takes depends on its ``type``."""

    type: Literal["cubic_spring", "quadratic_damping", "coulomb_friction", "stop"]
    dof: int | None = Field(default=None, ge=1)
    between: list[int] | None = None
    coefficient: Number | None = None
    force: Positive | None = None
    gap: NonNegative | None = None
    stiffness: Positive | None = None
    side: Literal["both", "positive", "negative"] | None = None

    @model_validator(mode="after")
    def _keys(self):
        if (self.dof is None) == (self.between is None):
            raise PydanticCustomError(
                "place",
                "give exactly one of dof: i (to the ground) or between: [i, j] (a link "
                "between two DOFs); {found}",
                {"found": "both given" if self.dof is not None else "neither given"},
            )
        if self.between is not None and (
            len(self.between) != 2 or self.between[0] == self.between[1] or min(self.between) < 1
        ):
            raise field_error(
                "between", f"must be two different DOFs (1-based), e.g. [1, 2]; got {self.between}"
            )
        required, optional = ELEMENT_KEYS[self.type]
        for key in required:
            if getattr(self, key) is None:
                unit = _UNITS[(self.type, key)]
                raise field_error(key, f"is required by a {self.type} (in {unit})")
        for key in ("coefficient", "force", "gap", "stiffness", "side"):
            if key not in required + optional and getattr(self, key) is not None:
                takes = ", ".join(required + optional)
                raise field_error(key, f"is not a parameter of a {self.type}; it takes {takes}")
        if self.type == "quadratic_damping" and self.coefficient < 0:
            raise field_error("coefficient", f"must be >= 0 (N s^2/m^2); got {self.coefficient:g}")
        return self

    @property
    def dofs(self) -> tuple[int, ...]:
        """The DOFs it acts on, 0-based."""
        return (self.dof - 1,) if self.dof is not None else tuple(i - 1 for i in self.between)

    def build(self, n_dof: int):
        """The :mod:`springmass.nonlinear.forces` element on ``n_dof`` DOFs."""
        from ..nonlinear import forces

        dofs = self.dofs
        if self.type == "cubic_spring":
            return forces.CubicSpring(n_dof, dofs, self.coefficient)
        if self.type == "quadratic_damping":
            return forces.QuadraticDamping(n_dof, dofs, self.coefficient)
        if self.type == "coulomb_friction":
            return forces.CoulombFriction(n_dof, dofs, self.force)
        return forces.Stop(n_dof, dofs, self.gap, self.stiffness, self.side or "both")


class Poincare(Model):
    """``simulation.poincare``: the state once per forcing period after a transient."""

    transient_periods: int = Field(default=0, ge=0)


def nonlinear_model(scenario, system: LinearSystem):
    """``(NonlinearForces, warnings)`` of ``scenario.nonlinear``: each element on the
    system's DOFs; a softening spring's warning gives the edge of its well. A ``sweep:``
    beside it is checked by :func:`.nonlinear_sweep.sweep_problems`."""
    from ..nonlinear import NonlinearForces
    from ..nonlinear.events import well_edge

    n, problems, elements, warnings = system.n_dof, [], [], []
    for i, spec in enumerate(scenario.nonlinear):
        place = "dof" if spec.dof is not None else "between"
        if max(spec.dofs) >= n:
            problems.append(
                Problem(
                    ("nonlinear", i, place),
                    f"names DOF {max(spec.dofs) + 1}, but the system has {n} DOF",
                )
            )
            continue
        if spec.type == "coulomb_friction" and scenario.base is not None:
            problems.append(
                Problem(
                    ("nonlinear", i, "type"),
                    "coulomb_friction under `base:` is not supported: while it sticks its "
                    "force is not a function of the state, so the absolute acceleration "
                    "written beside the relative motion would be wrong",
                )
            )
            continue
        element = spec.build(n)
        elements.append(element)
        if spec.type == "cubic_spring" and spec.coefficient < 0:
            edge = well_edge(system, element)
            warnings.append(
                f"nonlinear[{i}] is a softening spring (coefficient {spec.coefficient:g} "
                f"N/m^3): motion beyond sqrt(k/|k3|) = {edge:.4g} m escapes its well"
            )
    if scenario.sweep is not None:
        from .nonlinear_sweep import sweep_problems

        problems += sweep_problems(scenario, system)
    if problems:
        raise ConfigError(scenario.source, problems)
    return NonlinearForces(n, tuple(elements)), tuple(warnings)


def poincare_period(scenario, force) -> float:
    """The forcing period [s] that ``simulation.poincare`` samples once per period;
    a problem when the forcing is not periodic, the step does not divide the period
    or the run ends before the transient does."""
    from ..loads import Unbalance

    sim, path = scenario.simulation, ("simulation", "poincare")
    omega = force.omega if isinstance(force, (HarmonicForce, Unbalance)) else None
    if not omega:
        raise ConfigError(
            scenario.source,
            [Problem(path, "needs a periodic forcing: a harmonic forcing: (with a frequency)")],
        )
    period = 2 * math.pi / omega
    steps = period / sim.step
    if abs(steps - round(steps)) > 1e-6 * steps or round(steps) < 1:
        whole = max(round(steps), 1)
        raise ConfigError(
            scenario.source,
            [
                Problem(
                    ("simulation", "step"),
                    f"must divide the forcing period {period!r} s for a Poincare section "
                    f"(one state per period); use step: {period / whole!r} ({whole} steps "
                    "per period)",
                )
            ],
        )
    periods = math.floor(scenario._run_end() / period + 1e-9)
    if periods <= sim.poincare.transient_periods:
        raise ConfigError(
            scenario.source,
            [
                Problem(
                    path + ("transient_periods",),
                    f"({sim.poincare.transient_periods}) leaves no period of the run "
                    f"({periods} forcing periods of {period:.6g} s) for the section; "
                    "lengthen simulation.duration",
                )
            ],
        )
    return period
