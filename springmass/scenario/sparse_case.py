"""Sparse sweeps of a scenario: ``sweep.method: direct | modal`` and models above the dense
limit.

A model from matrix files (``system: {mass: {file: ..}, ..}``) of more than
:data:`~.values.MAX_DOF` DOF is never made dense: it is a
:class:`~springmass.sparse_system.SparseSystem`, its lowest modes come from the sparse
shift-invert eigensolver, and it is swept by ``direct`` (one sparse LU per frequency) or
``modal`` (superposition of the lowest ``sweep.modes`` modes). It must name its method: the
dense engine's exact resonance search is ``O(n^3)``, and a silent truncation to some number
of modes is no answer to trust. Its time simulation is by mode superposition only
(:mod:`.sparse_run`). What needs the dense engines (``base:``, ``nonlinear:``, a study, a
spectrum, typed loads, modal damping) is refused before any work with one line saying what
to use instead. A model within the dense limit may name a method
too: the same sparse paths on its matrices (the lesson of ``configs/fe-lattice.yaml``).

Limits, each enforced before any work starts (after the files' headers are read):
:data:`~.values.MAX_SPARSE_SCENARIO_DOF` DOF; ``direct``: DOF x frequencies at most
:data:`~springmass.frequency.sparse_direct.MAX_DIRECT_WORK`; ``modal``: ``sweep.modes`` at
most :data:`~.values.MAX_SWEEP_MODES` and the model's DOF, frequencies x max(output DOFs,
modes^2 for non-proportional damping) at most
:data:`~springmass.frequency.modal_superposition.MAX_MODAL_VALUES`; and the values written,
output DOFs x frequencies, at most :data:`~.values.MAX_VALUES`.
"""

from __future__ import annotations

import numpy as np

from ..errors import ConfigError, Problem
from .analyses import Forcing
from .case import Case
from .system import FieldError, FileSystem
from .values import MAX_DOF, MAX_SPARSE_SCENARIO_DOF, MAX_VALUES

#: Modes a ``direct`` sweep of a model above the dense limit computes and reports
#: (``modes.csv``, ``mode_resonances``, the default reference frequency).
DIRECT_REPORTED_MODES = 10


def is_large(scenario, n: int) -> bool:
    """Whether the scenario's model of ``n`` DOF takes the sparse paths only."""
    return isinstance(scenario.system, FileSystem) and n > MAX_DOF


def large_refusals(scenario, n: int) -> list[Problem]:
    """What a model of ``n`` DOF above the dense limit cannot do, known from the header."""
    limit = f"a model of {n:,} DOF (above the dense limit of {MAX_DOF})"
    if n > MAX_SPARSE_SCENARIO_DOF:
        return [
            Problem(
                ("system", "mass"),
                f"is {n:,}x{n:,}, more than the limit of {MAX_SPARSE_SCENARIO_DOF:,} DOF of a "
                "scenario's sparse sweep; model fewer DOF",
            )
        ]
    problems = []
    refused = {
        "base": "base excitation of " + limit + " is not available; apply forcing: instead",
        "nonlinear": "nonlinear forces on " + limit + " are not available (dense engines only)",
        "study": "a study of " + limit + " is not available; write one scenario per member",
        "spectrum": "a response spectrum of " + limit + " is not available",
    }
    for key, message in refused.items():
        if getattr(scenario, key) is not None:
            problems.append(Problem((key,), message))
    if scenario.forcing is not None and not isinstance(scenario.forcing, Forcing):
        problems.append(
            Problem(
                ("forcing",),
                f"of {limit} must be the harmonic mapping {{amplitude: .., ..}} (typed loads "
                "are for time runs); a long force vector goes in amplitude: {file: f.npz}",
            )
        )
    from .sparse_run import run_refusals

    problems += run_refusals(scenario, limit)
    sweep = scenario.sweep
    if sweep is not None and sweep.method is None:
        problems.append(
            Problem(
                ("sweep", "method"),
                f"is required for {limit}: direct (one sparse LU per frequency, exact) or "
                "modal with modes: K (superposition of the lowest K modes, truncation error "
                "stated)",
            )
        )
    if problems:
        return problems
    return method_refusals(scenario, n)


def method_refusals(scenario, n: int, points: int | None = None) -> list[Problem]:
    """The work limits of ``sweep.method`` on a model of ``n`` DOF at ``points``
    frequencies (default the file's), before any work."""
    sweep = scenario.sweep
    if sweep is None or sweep.method not in ("direct", "modal"):
        return []
    # here: a plain run must not import scipy
    from ..frequency.modal_superposition import MAX_MODAL_VALUES
    from ..frequency.sparse_direct import MAX_DIRECT_WORK

    points = sweep.grid_range[1].points if points is None else points
    if scenario.base is not None or scenario.force_power != 0:
        return [
            Problem(
                ("sweep", "method"),
                f"{sweep.method} sweeps a fixed force vector (forcing: {{amplitude: ..}}); "
                + (
                    "base excitation"
                    if scenario.base is not None
                    else "a rotating unbalance's force F omega^2"
                )
                + " is the dense engine's: leave method out",
            )
        ]
    if sweep.method == "direct" and n * points > MAX_DIRECT_WORK:
        return [
            Problem(
                ("sweep", "method"),
                f"direct: {n:,} DOF x {points:,} frequencies = {n * points:,} DOF-frequencies "
                f"(one sparse LU per frequency), over the limit of {MAX_DIRECT_WORK:,}; use "
                f"at most {MAX_DIRECT_WORK // n:,} points, or method: modal",
            )
        ]
    if sweep.method == "modal":
        k = sweep.modes
        if k > n:
            return [Problem(("sweep", "modes"), f"({k}) must be at most the model's {n} modes")]
        if points * k * k > MAX_MODAL_VALUES:
            return [
                Problem(
                    ("sweep", "modes"),
                    f"{points:,} frequencies x {k}^2 modes (non-proportional damping solves a "
                    f"{k} x {k} system per frequency) is over the limit of "
                    f"{MAX_MODAL_VALUES:,}; use fewer modes or points",
                )
            ]
    return []


def output_problems(scenario, dofs: np.ndarray, points: int | None = None) -> list[Problem]:
    """The values-written limit of a sparse sweep: output DOFs x frequencies (``points``,
    default the file's)."""
    points = scenario.sweep.grid_range[1].points if points is None else points
    values = dofs.size * points
    if values <= MAX_VALUES:
        return []
    return [
        Problem(
            ("sweep", "dofs"),
            f"gives {dofs.size:,} output DOFs x {points:,} frequencies = {values:,} values "
            f"to write, over the limit of {MAX_VALUES:,}; name fewer DOFs in sweep.dofs (by "
            "default the loaded DOFs) or use fewer points",
        )
    ]


def output_dofs(scenario, force: np.ndarray) -> np.ndarray:
    """The sweep's output DOFs (from 0, ascending): ``sweep.dofs``, by default every DOF up
    to 20 DOF, above that the loaded ones (:func:`~springmass.frequency.checks.as_dofs`)."""
    from ..frequency.checks import as_dofs

    return as_dofs(scenario.sweep.dofs, force)


def sweep_basis(scenario, system):
    """The :class:`~springmass.modal_basis.ModalBasis` of ``method: modal`` (``None`` for
    another method); a problem at ``sweep.modes`` if the eigensolver fails."""
    if scenario.sweep is None or scenario.sweep.method != "modal":
        return None
    from ..modal_basis import modal_basis

    try:
        return modal_basis(system, scenario.sweep.modes)
    except ValueError as exc:
        raise ConfigError(scenario.source, [Problem(("sweep", "modes"), str(exc))]) from None


def large_case(scenario) -> Case:
    """The :class:`Case` of a model above the dense limit: the sparse system, its lowest
    modes, the force vector, the grid and the output DOFs; one ConfigError for all
    problems (:func:`large_refusals` came first)."""
    from ..sparse_modal import lowest_modes
    from .plots import plot_options, plot_problems

    source = scenario.source
    try:
        system = scenario.system.build_sparse(source)
    except FieldError as exc:
        raise ConfigError(
            source, [Problem(("system",) + path, message) for path, message in exc.items]
        ) from None
    n = system.n_dof
    F = scenario.force_amplitude(system)
    sweep, dofs = scenario.sweep, None
    if sweep is not None:
        message = sweep.dof_problem(n)
        if message:
            raise ConfigError(source, [Problem(("sweep", "dofs"), message)])
        dofs = output_dofs(scenario, F)
        problems = output_problems(scenario, dofs)
        if problems:
            raise ConfigError(source, problems)
    from .sparse_run import run_dofs, run_inputs

    time_dofs = run_dofs(scenario, n, F)  # of simulation: its limits before any eigensolve
    basis = sweep_basis(scenario, system)
    run = None if time_dofs is None else run_inputs(scenario, system, F, time_dofs, basis)
    try:
        if basis is not None:
            modes = basis.modes
        elif run is not None:  # a direct sweep reports the run's modes: no second eigensolve
            modes = run.basis.modes
        else:
            modes = lowest_modes(system, DIRECT_REPORTED_MODES)
    except ValueError as exc:  # the eigensolver's own refusal, at the system
        raise ConfigError(source, [Problem(("system",), str(exc))]) from None
    omega, reference = scenario.sweep_grid(system, modes=modes) if sweep else (None, None)
    problems = plot_problems(scenario, n, scenario._end_or_none(), omega)
    if problems:
        raise ConfigError(source, problems)
    return Case(
        system=system,
        modes=modes,
        force=None if run is None else run.force,
        force_amplitude=F,
        x0=np.zeros((1, n)),
        v0=np.zeros((1, n)),
        omega=omega,
        reference=reference,
        basis=basis,
        output_dofs=dofs if run is None or sweep is not None else run.dofs,
        modal_run=run,
        plots=plot_options(scenario.plots, reference, scenario._end_or_none()),
    )
