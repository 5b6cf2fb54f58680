"""The refusals a scenario's sections meet together, before any work starts: the written-
values and DOF limits, the time scales no double resolves, ``sweep.dofs`` against the
system, and ``simulation.modes`` (a mixin of :class:`~springmass.scenario.model.Scenario`,
through :class:`~springmass.scenario.build.CoreObjects`).
"""

from __future__ import annotations

import math

from ..errors import ConfigError, Problem
from ..simulation import MAX_PHASE, output_count
from ..system import LinearSystem
from .system import ChainSystem, FileSystem
from .values import MAX_DOF, MAX_VALUES


class Refusals:
    """Checks of work out of proportion to the file, and of sections that do not fit."""

    def _time_scales(self, system: LinearSystem) -> None:
        """Refuse runs whose fastest rate times the duration no double can resolve."""
        from ..integrators.step_advice import fastest_rate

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

    def _dof_count(self) -> int:
        """The DOF ``system:`` gives (of a file model, from its file's header)."""
        if isinstance(self.system, FileSystem):
            return self.system.dof_count(self.source)
        return self.system.dof_count()

    def _modal_run(self, system: LinearSystem, built: dict) -> None:
        """``simulation.modes`` must be a count of the system's modes, and the load one
        with an exact modal solution (not a chirp)."""
        from ..integrators.exact_loads import reference_kind

        k, n = self.simulation.modes, system.n_dof
        problems = []
        if k > n:
            problems.append(f"({k}) must be at most the system's {n} modes")
        force = built.get("force", (None,))[0]
        if self.nonlinear is not None:
            problems.append(
                "superposes the modes of a linear system; with `nonlinear:` forces the modes "
                "do not separate (leave `modes` out to integrate the whole system)"
            )
        if force is not None and reference_kind(force) != "exact":
            problems.append(
                "needs a load with an exact solution per mode; a chirp has none (leave "
                "`modes` out to integrate it)"
            )
        if problems:
            raise ConfigError(self.source, [Problem(("simulation", "modes"), p) for p in problems])

    def _limits(self) -> list[Problem]:
        """Refusals of work out of proportion to the file (see :data:`MAX_VALUES`)."""
        from .sparse_case import is_large, large_refusals, method_refusals

        n, states = self._dof_count(), len(self.initial_states)
        members = self.study.written_members() if self.study is not None else 1
        if is_large(self, n):  # sparse paths only (see .sparse_case)
            return large_refusals(self, n)
        if n > MAX_DOF:  # the matrices are not built: 20,000 masses are 3 GB of them
            chain = isinstance(self.system, ChainSystem)
            return [
                Problem(
                    ("system", "chain", "masses") if chain else ("system", "mass"),
                    (f"has {n:,} masses" if chain else f"is {n:,}x{n:,}")
                    + f", more than the limit of {MAX_DOF} DOF (the work grows as n^3); "
                    + (
                        "model fewer, heavier masses"
                        if chain
                        else "model fewer DOF, or give the matrices in files ({file: ..}) "
                        "and sweep them by sweep.method: direct or modal"
                    ),
                )
            ]
        problems = method_refusals(self, n)
        many = f" x {members} study members" if members > 1 else ""
        sim = self.simulation
        if sim is not None and sim.dofs is not None:
            problems.append(
                Problem(
                    ("simulation", "dofs"),
                    f"selects the written DOFs of a file model above the dense limit of "
                    f"{MAX_DOF} DOF; a dense run writes every DOF: leave it out",
                )
            )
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
            problems += self._sweep_values(n, self.sweep.grid_range[1].points)
        return problems

    def _check_dofs(self, n: int) -> None:
        """``sweep.dofs`` against the system's ``n`` DOF."""
        message = self.sweep.dof_problem(n)
        if message:
            raise ConfigError(self.source, [Problem(("sweep", "dofs"), message)])

    def _sweep_values(self, n: int, points: int, option: str = "") -> list[Problem]:
        """The values limit of a sweep of ``points`` frequencies (``option``: where the
        number came from, when not from the file)."""
        members = self.study.written_members() if self.study is not None else 1
        values = n * points * members
        if values <= MAX_VALUES:
            return []
        many = f" x {members} study members" if members > 1 else ""
        return [
            Problem(
                ("sweep", self.sweep.grid_range[0], "points"),
                f"{option}gives {n} DOF x {points:,} frequencies{many} = {values:,} values to "
                f"write, over the limit of {MAX_VALUES:,}; use at most "
                f"{MAX_VALUES // (n * members):,} points (peaks are refined on the exact "
                "response, so a coarse grid loses none)",
            )
        ]


def _round_up(x: float) -> str:
    """``x`` rounded up to 4 significant digits: a bound that still holds as printed."""
    unit = 10.0 ** (math.floor(math.log10(x)) - 3)
    return f"{math.ceil(x / unit - 1e-9) * unit:.4g}"
