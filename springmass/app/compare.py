"""``springmass compare``: scenario -> :func:`springmass.comparison.compare` -> files and a table.

Files go to ``OUT/<name>/compare/`` (:data:`COMPARE_FOLDER`), so that they never replace
the ``summary.json`` of ``springmass run``:

``compare.csv`` (tidy: one row per method and step or tolerance)
    ``method,step,rtol,max_error,wall_time_s,evaluations,loop_wall_time_s``: step [s]
    (``nan`` for an adaptive method), rtol [-] (``nan`` for a fixed-step one), max error
    ``max |x - x_exact|`` [m] over every time, DOF and initial state, best wall time [s] of
    the method alone (a fixed-step method's fast path), right-hand-side evaluations (all
    initial states), and the wall time [s] of stepping one step at a time (see
    :class:`~springmass.results.MethodResult`'s ``loop_times``). A diverged run has ``inf``
    error and ``nan`` times and evaluations.
``summary.json``
    The scenario header, the settings, and per method its expected and fitted order
    (``null`` for adaptive methods), errors, times and evaluations of the sweep and of the
    run at the scenario's step.
``compare_trajectories.png``, ``compare_error.png``, ``compare_convergence.png``,
``compare_energy.png``, ``compare_work_precision.png``
    See :mod:`springmass.output.figures.compare` and :mod:`~springmass.output.figures.convergence`.

Wall times make these files differ from run to run; they are not part of ``batch``.
"""

from __future__ import annotations

from pathlib import Path

from ..comparison import DEFAULT_INTEGRATORS, compare
from ..output.files import write_files
from ..output.manifest import COMPARE_FOLDER
from ..output.paths import result_folder
from ..output.render import png, render_files
from ..output.summaries import comparison_summary
from ..output.tables import comparison_csv, comparison_table, json_bytes
from ..results import Comparison
from ..scenario import Scenario
from .arguments import DEFAULT_OUT
from .simulate import simulation_inputs


def compare_scenario(
    scenario: Scenario, integrators=None, steps=None, repeats: int = 3
) -> Comparison:
    """:func:`~springmass.comparison.compare` on the scenario's system, states and settings.

    Raises
    ------
    ValueError
        No ``simulation:`` section, an unknown integrator (named, with the known ones) or
        unusable steps (naming ``--steps``).
    """
    system, force, x0, v0 = simulation_inputs(scenario)
    sim = scenario.simulation
    return compare(
        system,
        force,
        x0,
        v0,
        sim.duration,
        sim.step,
        DEFAULT_INTEGRATORS if integrators is None else integrators,
        steps,
        repeats,
        rtol=sim.rtol,
        atol=sim.atol,
        modes=scenario.case.modes,
        nonlinear=scenario.case.nonlinear,
    )


def compare_files(
    scenario: Scenario, integrators=None, steps=None, repeats: int = 3, jobs: int = 1
) -> tuple[dict[str, bytes], str, tuple[str, ...]]:
    """Compare, and render every file in memory: ``({name: bytes}, table, warnings)``.

    Names are relative to ``OUT/<name>/compare/`` (:data:`COMPARE_FOLDER`); the figures are
    drawn by ``jobs`` processes (:func:`springmass.output.render.render_files`).
    """
    from ..output import figures as plots
    from ..output.figure_files import figure_files

    c = compare_scenario(scenario, integrators, steps, repeats)
    title = scenario.title or scenario.name
    files = {
        "compare.csv": comparison_csv(c),
        "compare_trajectories.png": png(plots.trajectories_figure, c, title),
        "compare_error.png": png(plots.error_figure, c, title),
        "compare_convergence.png": png(plots.convergence_figure, c, title),
        "compare_energy.png": png(plots.energy_drift_figure, c, title),
        "compare_work_precision.png": png(plots.work_precision_figure, c, title),
        "summary.json": json_bytes(comparison_summary(scenario, c)),
    }
    files = figure_files(files, scenario.case.plots)
    return render_files(files, jobs), comparison_table(c, scenario.name), c.warnings


def run_compare(
    scenario: Scenario,
    out: Path = DEFAULT_OUT,
    integrators=None,
    steps=None,
    repeats: int = 3,
    jobs: int = 1,
) -> tuple[list[Path], str, tuple[str, ...]]:
    """Compare and write the files into ``out / name / compare``: ``(paths, table,
    warnings)``.

    Everything is rendered before the first file is written; each file atomically.
    """
    result_folder(Path(out), scenario.name, COMPARE_FOLDER, create=False)  # before computing
    files, table, warnings = compare_files(scenario, integrators, steps, repeats, jobs)
    paths = write_files(result_folder(Path(out), scenario.name, COMPARE_FOLDER), files)
    return paths, table, warnings
