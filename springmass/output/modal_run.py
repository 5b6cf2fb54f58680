"""The files of a large model's modal time run (:class:`~springmass.results.ModalRun`).

``timeseries.csv`` (one row per output time)
    ``t,x<j>..,v<j>..`` with ``t`` [s], then the displacement [m] and velocity [m/s] of each
    output DOF ``j`` (numbered from 1, as in the model: ``simulation.dofs``, by default the
    loaded DOFs). No ``_exact`` or energy columns: there is no full-model solution, and the
    energy needs every DOF; ``summary.json``'s ``truncation`` states the error.
"""

from __future__ import annotations

import numpy as np

from ..results import ModalRun
from .tables import csv_bytes


def modal_run_csv(run: ModalRun) -> bytes:
    """``timeseries.csv`` of ``run`` (see the module docstring)."""
    numbers = [int(j) + 1 for j in run.dofs]
    header = ["t", *(f"x{j}" for j in numbers), *(f"v{j}" for j in numbers)]
    columns = [run.t, *run.x.T, *run.v.T]
    return csv_bytes(header, columns)


def modal_run_summary(scenario, run: ModalRun) -> dict:
    """The ``simulation`` keys of ``summary.json`` for ``run``: ``reference`` is ``none``
    and ``max_error`` null (no full-model solution exists), ``truncation`` the error;
    ``forcing.amplitude`` as the scenario wrote it."""
    sim, f = scenario.simulation, run.force
    written = (scenario.document.get("forcing") or {}).get("amplitude")
    return {
        "forcing": {  # the vector as written (a file: not 10^5 numbers here)
            "amplitude": written,
            "loaded_dofs": int(np.count_nonzero(f.amplitude)),
            "omega": f.omega,
            "phase_rad": f.phase,
        },
        "integrator": run.integrator,
        "step": run.step,
        "steps": run.steps,
        "duration": sim.duration,
        "end_time": float(run.t[-1]),
        "initial_states": 1,
        "reference": "none",
        "max_error": None,
        "output_dofs": [int(j) + 1 for j in run.dofs],
        "truncation": run.truncation,
        "evaluations": 0,
        "warnings": list(run.warnings),
    }
