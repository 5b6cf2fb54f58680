"""From a :class:`~springmass.scenario.model.Scenario` to the numerical core's objects.

:class:`CoreObjects` holds the methods of ``Scenario`` that build the system, force, initial
states and sweep grid, and :meth:`~CoreObjects.check`, which builds them all to check the
sections together; it is a mixin so that ``model.py`` holds the contract's fields.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from ..errors import ConfigError, Problem
from ..loads import Load, LoadSum
from ..results import ModalResult
from ..simulation import output_count
from ..system import HarmonicForce, LinearSystem
from .analyses import Forcing
from .base import base_excitation
from .case import Case
from .nonlinear import nonlinear_model, poincare_period
from .plots import plot_options, plot_problems
from .refusals import Refusals
from .study import member_label
from .system import FieldError, FileSystem, MatrixSystem
from .values import MAX_SWEEP_POINTS
from .vector_files import VectorFile


class CoreObjects(Refusals):
    """The core's objects of a scenario (a mixin of :class:`Scenario`)."""

    # -- to the numerical core ------------------------------------------------------

    def system_model(self) -> LinearSystem:
        """The :class:`LinearSystem` described by ``system:``."""
        try:
            if isinstance(self.system, FileSystem):
                return self.system.build(self.source)
            return self.system.build()
        except FieldError as exc:
            raise ConfigError(
                self.source, [Problem(("system",) + path, message) for path, message in exc.items]
            ) from None

    def force_model(
        self, system: LinearSystem, modes: ModalResult | None = None
    ) -> HarmonicForce | Load | None:
        """The load of ``forcing:``: a :class:`HarmonicForce` for today's mapping without
        ``type``, a :mod:`springmass.loads` object for a typed one (a LoadSum for a list), or
        ``None`` for free vibration (``modes``: the system's, when the caller has them)."""
        return self._force_and_warnings(system, modes)[0]

    def _force_and_warnings(
        self, system: LinearSystem, modes: ModalResult | None
    ) -> tuple[HarmonicForce | Load | None, tuple[str, ...]]:
        f = self.forcing
        if f is None:
            return None, ()
        ratio_message = (
            "needs a natural frequency, but this system has none (zero stiffness: a free "
            "mass); give frequency in rad/s instead"
        )
        if not isinstance(f, Forcing):
            from .load_build import build_loads

            n = system.n_dof
            return build_loads(
                f,
                n,
                self.source,
                vector=lambda values, path: _broadcast(values, n, path, self.source),
                omega_n=lambda path: self._lowest_frequency(system, path, ratio_message, modes),
                run_end=self._run_end(),
            )
        omega = f.omega
        if omega is None:
            omega = f.frequency_ratio * self._lowest_frequency(
                system, ("forcing", "frequency_ratio"), ratio_message, modes
            )
        return HarmonicForce(self.force_amplitude(system), omega, math.radians(f.phase)), ()

    def _run_end(self) -> float:
        """The last output time [s] of ``simulation:`` (its grid's ``t[-1]``)."""
        sim = self.simulation
        return (output_count(sim.duration, sim.step) - 1) * sim.step

    def base_model(self, system: LinearSystem, modes: ModalResult):
        """The :class:`~springmass.base_excitation.BaseExcitation` of ``base:``."""
        chain = not isinstance(self.system, (MatrixSystem, FileSystem))
        # a sweep alone supplies the frequency: 0 stands in for a harmonic that has none
        omega = None if self.simulation is not None else 0.0
        end = self._run_end() if self.simulation is not None else math.inf
        return base_excitation(self.base, system, modes, chain, self.source, omega, end)

    def _lowest_frequency(
        self, system: LinearSystem, path: tuple, message: str, modes: ModalResult | None
    ) -> float:
        """The lowest non-zero natural frequency [rad/s]; a problem at ``path`` if none."""
        from ..modal import modal_analysis

        omega_n = (modal_analysis(system) if modes is None else modes).lowest_frequency
        if omega_n <= 0:
            raise ConfigError(self.source, [Problem(path, message)])
        return omega_n

    def force_amplitude(self, system: LinearSystem) -> np.ndarray:
        """The force vector [N], shape (n,), that a sweep applies at every frequency."""
        if self.forcing is None:
            raise ConfigError(self.source, [Problem(("forcing",), "is required by `sweep:`")])
        n = system.n_dof
        if not isinstance(self.forcing, Forcing):
            from .load_build import sweep_amplitude

            return sweep_amplitude(
                self.forcing,
                lambda values, path: _broadcast(values, n, path, self.source),
                self.source,
                n,
            )
        return self._forcing_vector(n)

    def _forcing_vector(self, n: int) -> np.ndarray:
        """``forcing.amplitude`` [N], shape (n,): a list, or the vector in its file."""
        a = self.forcing.amplitude
        if isinstance(a, VectorFile):
            from .vector_files import read_vector

            return read_vector(a.file, self.source, ("forcing", "amplitude"), n)
        return _broadcast(a, n, ("forcing", "amplitude"), self.source)

    @property
    def force_power(self) -> int:
        """``p`` of the sweep's force ``F omega^p``: 2 for a rotating unbalance, else 0."""
        from .load_build import sweep_force_power

        return sweep_force_power(self.forcing)

    def sweep_grid(
        self, system: LinearSystem, points: int | None = None, modes: ModalResult | None = None
    ) -> tuple[np.ndarray, float]:
        """``(omega, reference)``: the sweep's angular frequencies [rad/s] and reference.

        ``points`` overrides the scenario's number of points; ``modes`` are the system's,
        when the caller has them.
        """
        sweep = self.sweep
        if sweep is None:
            raise ConfigError(self.source, [Problem((), "has no `sweep:` section")])
        reference = sweep.reference_rad
        if reference is None:
            reference = self._lowest_frequency(
                system,
                ("sweep", "reference"),
                "is required: the system has no natural frequency (a free mass) to take "
                "frequency ratios against; give reference in rad/s",
                modes,
            )
        kind, grid, scale = sweep.grid_range
        where = ""
        if points is not None:  # an override, from the API or --points: the file's rule
            whole = isinstance(points, (int, np.integer)) and not isinstance(points, bool)
            if not (whole and 3 <= points <= MAX_SWEEP_POINTS):
                raise ValueError(
                    f"`points` must be a whole number from 3 to {MAX_SWEEP_POINTS:,}; "
                    f"got {points!r}"
                )
            where = f"overridden to {points:,} points, "
            problems = []  # a sparse method's limits are its own (app.sweep checks them)
            if sweep.method not in ("direct", "modal"):
                problems = self._sweep_values(system.n_dof, points, where)
            if problems:
                raise ConfigError(self.source, problems)
        if kind == "ratio":
            scale = reference
            where += f"with reference {reference!r} rad/s (omega = ratio x reference), "
        message = grid.crowded(points, scale, where)
        if message:
            raise ConfigError(self.source, [Problem(("sweep", kind, "points"), message)])
        return grid.grid(points, scale), reference

    def initial_arrays(self, system: LinearSystem) -> tuple[np.ndarray, np.ndarray]:
        """Initial displacements and velocities, each of shape (m, n)."""
        return self._initial_arrays(system.n_dof)

    def _initial_arrays(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        x0, v0, problems = [], [], []
        for i, s in enumerate(self.initial_states):
            base = ("initial", i) if isinstance(self.initial, list) else ("initial",)
            for values, key, into in (
                (s.displacement, "displacement", x0),
                (s.velocity, "velocity", v0),
            ):
                try:
                    into.append(_broadcast(values, n, base + (key,), self.source))
                except ConfigError as exc:
                    problems.extend(exc.problems)
        if problems:
            raise ConfigError(self.source, problems)
        return np.array(x0), np.array(v0)

    def run_warnings(self) -> list[str]:
        """The warnings ``run`` gives before simulating (``validate`` prints them too): a
        duration that is not a whole number of steps, a step too coarse for the system or the
        forcing; and each study member's, as ``batch`` gives them."""
        from ..integrators import get_method
        from ..integrators.step_advice import STIFFENED, coarse_step_warning, stiffened
        from ..loads import load_frequency
        from ..modal import modal_analysis
        from ..simulation import output_grid

        members = [
            f"study member {member_label(values)}: {w}"
            for values, member in self.study_members()
            for w in member.run_warnings()
        ]
        sim = self.simulation
        if sim is None:
            return members
        _, grid = output_grid(sim.duration, sim.step)
        case = self.case
        omega_max = float(case.modes.natural_frequencies[-1])
        natural = "highest natural frequency"
        fixed = get_method(sim.integrator).stepping == "fixed"
        if case.nonlinear is not None and fixed:  # stiffened at the initial states
            tangent = stiffened(case.system, case.nonlinear, *self.initial_arrays(case.system))
            if tangent is not case.system:
                omega_max = float(modal_analysis(tangent).natural_frequencies[-1])
                natural = STIFFENED.replace("amplitudes reached", "initial states")
        omega_force = load_frequency(case.force)
        coarse = None  # mode superposition solves each mode exactly: no step is coarse
        if sim.modes is None:
            coarse = coarse_step_warning(
                omega_max,
                sim.step,
                sim.integrator,
                omega_force,
                natural,
            )
        return [
            w for w in (grid, *case.load_warnings, *case.nonlinear_warnings, coarse) if w
        ] + members

    def check(self, expand_study: Callable[[Any], object] | None = None) -> None:
        """Run every cross-field check (sizes, physics) now; raise one ConfigError for all.

        When the system itself is wrong, the initial states and the force are still checked
        against the number of DOF its spec gives, so that one round reports everything.
        ``expand_study`` (the loader's :func:`~springmass.scenario.loading.expand_study`)
        builds a study's members, each a scenario checked like a file of its own.
        """
        from .sparse_case import is_large, large_case, sweep_basis

        problems = self._limits()
        if problems:
            raise ConfigError(self.source, problems)
        if is_large(self, self._dof_count()):  # sparse paths only: nothing dense is built
            self._case = large_case(self)
            return
        try:
            system = self.system_model()
        except ConfigError as exc:
            problems, n = list(exc.problems), self._dof_count()
            checks = [lambda: self._initial_arrays(n)]
            if isinstance(self.forcing, Forcing):
                checks.append(lambda: self._forcing_vector(n))
            elif self.forcing is not None:
                from .load_build import load_vectors

                checks += [
                    lambda v=values, p=path: _broadcast(v, n, p, self.source)
                    for values, path in load_vectors(self.forcing)
                ]
        else:
            from ..modal import modal_analysis

            modes = modal_analysis(system)  # once: the checks, the warnings and every run
            built = {}  # what the checks build, kept for the case

            def keep(key: str, build: Callable[[], object]) -> Callable[[], None]:
                return lambda: built.__setitem__(key, build())

            checks = [keep("initial", lambda: self.initial_arrays(system))]
            if self.base is not None:
                checks.append(keep("base", lambda: self.base_model(system, modes)))
            if self.simulation is not None:
                checks += [
                    keep("force", lambda: self._force_and_warnings(system, modes)),
                    lambda: self._time_scales(system),
                ]
                if self.simulation.modes is not None:
                    checks.append(lambda: self._modal_run(system, built))
            if self.sweep is not None:
                if self.forcing is not None:  # with base: instead, -M r (see below)
                    checks.append(keep("amplitude", lambda: self.force_amplitude(system)))
                checks += [
                    keep("grid", lambda: self.sweep_grid(system, modes=modes)),
                    lambda: self._check_dofs(system.n_dof),
                    keep("basis", lambda: sweep_basis(self, system)),
                ]
            if self.nonlinear is not None:
                checks.append(keep("nonlinear", lambda: nonlinear_model(self, system)))
            checks.append(lambda: self._check_plots(system.n_dof, built))
            if self.study is not None and expand_study is not None:
                checks.append(lambda: expand_study(self))
        for build in checks:
            try:
                build()
            except ConfigError as exc:
                problems.extend(exc.problems)
        if problems:
            raise ConfigError(self.source, problems)
        omega, reference = built.get("grid", (None, None))
        force, load_warnings = built.get("force", (None, ()))
        nonlinear, nonlinear_warnings = built.get("nonlinear", (None, ()))
        period = None
        if self.simulation is not None and self.simulation.poincare is not None:
            period = poincare_period(self, force)
        base = built.get("base")
        applied = force  # forcing: alone, without the ground's equivalent load
        if base is not None and self.simulation is not None:
            ground = base.load(system)  # the ground's equivalent load -M r a_g
            force = ground if force is None else LoadSum((force, ground))
        if base is not None and self.sweep is not None:
            built["amplitude"] = -(system.M @ base.influence)  # per unit ground acceleration
        self._case = Case(
            system=system,
            modes=modes,
            force=force,
            force_amplitude=built.get("amplitude"),
            force_power=self.force_power if base is None else 0,
            x0=built["initial"][0],
            v0=built["initial"][1],
            omega=omega,
            reference=reference,
            load_warnings=load_warnings,
            base=base,
            applied=applied,
            nonlinear=nonlinear,
            nonlinear_warnings=nonlinear_warnings,
            poincare_period=period,
            plots=plot_options(self.plots, reference, self._end_or_none()),
            basis=built.get("basis"),
        )

    def _end_or_none(self) -> float | None:
        return self._run_end() if self.simulation is not None else None

    def _check_plots(self, n: int, built: dict) -> None:
        """``plots:`` against the system and the ranges computed (after the sweep grid)."""
        omega = built.get("grid", (None, None))[0]
        problems = plot_problems(self, n, self._end_or_none(), omega)
        if problems:
            raise ConfigError(self.source, problems)

    @property
    def case(self) -> Case:
        """The scenario's core objects, as its load-time :meth:`check` built them (built
        now, by that check, for a scenario that did not come through the loader)."""
        if self._case is None:
            self.check()
        return self._case


def _broadcast(values: list[float], n: int, path: tuple, source: str) -> np.ndarray:
    if len(values) == n:
        return np.array(values)
    if len(values) == 1 and n > 1 and values[0] == 0:
        return np.zeros(n)
    raise ConfigError(
        source,
        [Problem(path, f"must have {n} entries, one per degree of freedom; got {len(values)}")],
    )
