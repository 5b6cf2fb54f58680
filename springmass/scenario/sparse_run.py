"""The time simulation of a model above the dense limit: mode superposition only.

A file model of more than :data:`~.values.MAX_DOF` DOF runs ``simulation:`` over its
lowest ``simulation.modes`` modes, each a 1-DOF oscillator solved exactly
(:func:`springmass.modal_simulation.modal_simulation`), from rest under the harmonic force
of ``forcing: {amplitude: .., frequency: ..}`` (the vector may be a file), and writes the
states of ``simulation.dofs`` only (default: the loaded DOFs). Refused before any work, each
in one line: no ``modes`` (no engine integrates the whole model), an ``integrator:`` (the
modes are solved exactly, not stepped), ``poincare:``, a non-zero ``initial:`` (a state of
10^5 entries has no place in a YAML file), no ``forcing:`` (at rest it stays at rest), and
output DOFs x output times over :data:`~.values.MAX_VALUES`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError, Problem
from ..simulation import MAX_SIMULATION_DOF, output_count
from ..system import HarmonicForce
from .analyses import Forcing
from .values import MAX_VALUES


@dataclass(frozen=True, eq=False)
class ModalRunInputs:
    """What a large model's modal time run needs, built by the load-time check.

    Attributes
    ----------
    basis : ModalBasis
        The lowest ``simulation.modes`` modes.
    force : HarmonicForce
        ``forcing:`` on every DOF [N].
    dofs : ndarray of int, shape (d,)
        The DOFs (from 0, ascending) whose states are written.
    """

    basis: object
    force: HarmonicForce
    dofs: np.ndarray


def run_refusals(scenario, limit: str) -> list[Problem]:
    """What the ``simulation:`` of a model above the dense limit (``limit`` says which)
    cannot do, known before any file but the headers is read."""
    sim = scenario.simulation
    if sim is None:
        return []
    problems = []
    if sim.modes is None:
        problems.append(
            Problem(
                ("simulation", "modes"),
                f"is required for {limit}: the run superposes the lowest K modes, each solved "
                f"exactly (modes: K, at most {MAX_SIMULATION_DOF})",
            )
        )
    if "integrator" in sim.model_fields_set:
        problems.append(
            Problem(
                ("simulation", "integrator"),
                f"of {limit}: the run is modal, each mode solved exactly; leave integrator out",
            )
        )
    if sim.poincare is not None:
        problems.append(
            Problem(("simulation", "poincare"), f"of {limit} is not available (dense runs only)")
        )
    states = scenario.initial_states
    moving = any(v != 0 for s in states for v in (*s.displacement, *s.velocity))
    if len(states) > 1 or moving:
        problems.append(
            Problem(
                ("initial",),
                f"of {limit}: its time run starts at rest (one zero state); leave initial out",
            )
        )
    if scenario.forcing is None:
        problems.append(
            Problem(
                ("forcing",),
                f"is required by the time run of {limit}: from rest without a load it stays "
                "at rest",
            )
        )
    return problems


def _output_problems(scenario, d: int) -> list[Problem]:
    """Output DOFs x output times against :data:`MAX_VALUES`, before any work."""
    sim = scenario.simulation
    points = output_count(sim.duration, sim.step)
    values = d * points
    if values <= MAX_VALUES:
        return []
    return [
        Problem(
            ("simulation", "dofs"),
            f"gives {d:,} output DOFs x {points:,} output times = {values:,} values to write, "
            f"over the limit of {MAX_VALUES:,}; name fewer DOFs in simulation.dofs (by default "
            "the loaded DOFs), or use a larger step or a shorter duration",
        )
    ]


def run_dofs(scenario, n: int, F: np.ndarray) -> np.ndarray | None:
    """The output DOFs (from 0) of ``simulation:`` (``None`` without it) on a model of
    ``n`` DOF under the force vector ``F`` (n,) [N], its limits checked before any work;
    one ConfigError for its problems."""
    sim = scenario.simulation
    if sim is None:
        return None
    from ..frequency.checks import as_dofs

    problems = []
    if isinstance(sim.dofs, list) and max(sim.dofs) > n:
        message = f"names DOF {max(sim.dofs)}, but the system has {n} DOF (numbered 1 to {n})"
        problems.append(Problem(("simulation", "dofs"), message))
    if sim.modes > n:
        message = f"({sim.modes}) must be at most the model's {n} modes"
        problems.append(Problem(("simulation", "modes"), message))
    if problems:
        raise ConfigError(scenario.source, problems)
    dofs = as_dofs(sim.dofs, F)
    problems = _output_problems(scenario, dofs.size)
    if problems:
        raise ConfigError(scenario.source, problems)
    return dofs


def run_inputs(scenario, system, F: np.ndarray, dofs, basis=None) -> ModalRunInputs:
    """The :class:`ModalRunInputs` of ``simulation:`` on the sparse ``system`` under ``F``
    (n,) [N] at the output ``dofs`` of :func:`run_dofs`; ``basis`` is the sweep's, used when
    it holds ``simulation.modes`` modes (one eigensolve for both)."""
    from ..modal_basis import modal_basis

    sim, source = scenario.simulation, scenario.source
    if basis is None or basis.k != sim.modes:
        try:
            basis = modal_basis(system, sim.modes)
        except ValueError as exc:
            raise ConfigError(source, [Problem(("simulation", "modes"), str(exc))]) from None
    f: Forcing = scenario.forcing
    omega = f.omega
    if omega is None:
        omega_n = basis.modes.lowest_frequency
        if omega_n <= 0:
            raise ConfigError(
                source,
                [
                    Problem(
                        ("forcing", "frequency_ratio"),
                        "needs a natural frequency, but the lowest mode has none; give "
                        "frequency in rad/s instead",
                    )
                ],
            )
        omega = f.frequency_ratio * omega_n
    return ModalRunInputs(basis, HarmonicForce(F, omega, math.radians(f.phase)), dofs)
