"""``springmass compare``: scenario -> :func:`springmass.comparison.compare` -> files and a table.

Files go to ``OUT/<name>/compare/`` (:data:`COMPARE_FOLDER`), so that they never replace
the ``summary.json`` of ``springmass run``:

``compare.csv`` (tidy: one row per method and step or tolerance)
    ``method,step,rtol,max_error,wall_time_s,evaluations``: step [s] (``nan`` for an
    adaptive method), rtol [-] (``nan`` for a fixed-step one), max error
    ``max |x - x_exact|`` [m] over every time, DOF and initial state, best wall time [s] of
    the method alone, right-hand-side evaluations (all initial states). A diverged run has
    ``inf`` error and ``nan`` time and evaluations.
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

import textwrap
from pathlib import Path

import numpy as np

from .comparison import (
    DEFAULT_INTEGRATORS,
    ROUNDING_FLOOR,
    TIMING_BUDGET,
    compare,
    relative_energy_error,
)
from .output.files import write_files
from .output.paths import result_folder
from .output.render import png, render_files
from .output.tables import csv_bytes, json_bytes
from .results import Comparison
from .runner import DEFAULT_OUT, scenario_header, simulation_inputs
from .scenario import Scenario

__all__ = [
    "COMPARE_FOLDER",
    "TIMING",
    "compare_files",
    "compare_scenario",
    "comparison_csv",
    "comparison_summary",
    "comparison_table",
    "run_compare",
]

#: Sub-folder of ``OUT/<name>/`` that ``compare`` writes into.
COMPARE_FOLDER = "compare"
#: How wall times are measured, as ``summary.json`` and the table say it.
TIMING = (
    "best of {repeats} runs (fewer once they took {budget:g} s) of the method alone "
    "(fixed step: one-step map and propagation; adaptive: solve_ivp); the exact "
    "reference is not timed"
)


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
    )


def _rows(c: Comparison):
    for m in c.methods:
        fixed = m.stepping == "fixed"
        for i, value in enumerate(m.settings):
            evaluations = int(m.evaluations[i])
            yield (
                m.name,
                float(value) if fixed else np.nan,
                np.nan if fixed else float(value),
                float(m.errors[i]),
                float(m.times[i]),
                evaluations if evaluations >= 0 else np.nan,
            )


def comparison_csv(c: Comparison) -> bytes:
    """``compare.csv`` (see the module docstring)."""
    header = ["method", "step", "rtol", "max_error", "wall_time_s", "evaluations"]
    rows = list(_rows(c))
    columns = [np.array([row[j] for row in rows], dtype=object) for j in range(len(header))]
    # csv_bytes writes repr(): drop the quotes of the method names (registry names hold none)
    return csv_bytes(header, columns).replace(b"'", b"")


def _max_energy_error(m) -> float:
    return float(np.max(np.abs(relative_energy_error(m.run))))


def comparison_summary(scenario: Scenario, c: Comparison) -> dict:
    """``summary.json`` of a comparison."""
    methods = {}
    for m in c.methods:
        fixed = m.stepping == "fixed"
        methods[m.name] = {
            "stepping": m.stepping,
            "expected_order": m.expected_order,
            "order_label": m.order_label,
            "fitted_order": m.fitted_order,
            "fit_points": list(m.fit.used) if fixed else None,
            "steps" if fixed else "rtols": m.settings,
            "max_errors": m.errors,
            "wall_times_s": [None if not np.isfinite(t) else float(t) for t in m.times],
            "evaluations": [None if e < 0 else int(e) for e in m.evaluations],
            "at_scenario_step": {
                "step": c.step,
                "rtol": None if fixed else c.rtol,
                "max_error": m.run.max_error,
                "wall_time_s": m.run_time,
                "evaluations": m.run.evaluations,
                "max_relative_energy_error": _max_energy_error(m),
            },
        }
    return {
        **scenario_header(scenario),
        "duration": c.duration,
        "step": c.step,
        "rtol": c.rtol,
        "atol": c.atol,
        "initial_states": c.methods[0].run.n_initial,
        "steps": c.steps,
        "rtols": c.rtols,
        "timing": TIMING.format(repeats=c.repeats, budget=TIMING_BUDGET),
        "rounding_floor": ROUNDING_FLOOR * c.scale,
        "energy_error": "(E - E0) / E0" if c.undamped_free else "(E - E_exact) / max E_exact",
        "methods": methods,
        "warnings": list(c.warnings),
    }


def comparison_table(c: Comparison, name: str = "") -> str:
    """The terminal table: one line per method, at the scenario's step (or ``rtol``)."""
    header = (
        "method",
        "stepping",
        "order",
        "fitted",
        "max error [m]",
        "energy err",
        "time [ms]",
        "evaluations",
    )
    rows = []
    for m in c.methods:
        fitted = "--" if m.fitted_order is None else f"{m.fitted_order:.2f}"
        rows.append(
            (
                m.name,
                m.stepping,
                m.order_label,
                fitted,
                f"{m.run.max_error:.3e}",
                f"{_max_energy_error(m):.2e}",
                f"{1e3 * m.run_time:.3f}",
                str(m.run.evaluations),
            )
        )
    widths = [max(len(r[j]) for r in (header, *rows)) for j in range(len(header))]

    def line(cells):
        return "  ".join(
            c.ljust(w) if j < 2 else c.rjust(w) for j, (c, w) in enumerate(zip(cells, widths))
        ).rstrip()

    states = c.methods[0].run.n_initial
    energy = "(E - E0)/E0" if c.undamped_free else "(E - E_exact)/max E_exact"
    lines = [
        f"compare{' ' + name if name else ''}: duration {c.duration:g} s, {states} initial "
        f"state{'s' if states > 1 else ''}, scenario step {c.step:g} s "
        f"(adaptive: rtol {c.rtol:g}, atol {c.atol:g})",
        f"convergence steps {c.steps[0]:g} ... {c.steps[-1]:g} s; adaptive tolerance sweep "
        f"rtol {c.rtols[0]:g} ... {c.rtols[-1]:g}",
        "",
        line(header),
        line(["-" * w for w in widths]),
        *(line(r) for r in rows),
        "",
        f"max error: max |x - x_exact| at the scenario's step; energy err: max |{energy}|",
        "fitted: log-log slope of max error against step over the convergence steps",
        *textwrap.wrap(
            f"time: {TIMING.format(repeats=c.repeats, budget=TIMING_BUDGET)}",
            width=100,
            subsequent_indent="      ",
        ),
        *(f"warning: {w}" for w in c.warnings),
    ]
    return "\n".join(lines) + "\n"


def compare_files(
    scenario: Scenario, integrators=None, steps=None, repeats: int = 3, jobs: int = 1
) -> tuple[dict[str, bytes], str]:
    """Compare, and render every file in memory: ``({name: bytes}, table)``.

    Names are relative to ``OUT/<name>/compare/`` (:data:`COMPARE_FOLDER`); the figures are
    drawn by ``jobs`` processes (:func:`springmass.output.render.render_files`).
    """
    from .output import figures as plots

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
    return render_files(files, jobs), comparison_table(c, scenario.name)


def run_compare(
    scenario: Scenario,
    out: Path = DEFAULT_OUT,
    integrators=None,
    steps=None,
    repeats: int = 3,
    jobs: int = 1,
) -> tuple[list[Path], str]:
    """Compare and write the files into ``out / name / compare``: ``(paths, table)``.

    Everything is rendered before the first file is written; each file atomically.
    """
    result_folder(Path(out), scenario.name, COMPARE_FOLDER, create=False)  # before computing
    files, table = compare_files(scenario, integrators, steps, repeats, jobs)
    return write_files(result_folder(Path(out), scenario.name, COMPARE_FOLDER), files), table
