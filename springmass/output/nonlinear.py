"""What a run with ``nonlinear:`` forces adds to its files: its elements and free periods
in ``summary.json``, and the Poincaré section (``poincare.csv``, ``poincare.png``) of
``simulation.poincare``."""

from __future__ import annotations

import numpy as np

from ..results import TimeSeries
from ..scenario import Scenario
from .render import Deferred, png


def section(scenario: Scenario, ts: TimeSeries):
    """The run's :class:`~springmass.nonlinear.poincare.PoincareSection`, or ``None``."""
    sim, period = scenario.simulation, scenario.case.poincare_period
    if sim is None or sim.poincare is None or period is None:
        return None
    from ..nonlinear.poincare import poincare_section

    return poincare_section(ts, period, sim.poincare.transient_periods)


def distinct(sec, exact: bool = False) -> list[int]:
    """Distinct points of the section per initial state (the method's, or the reference's)."""
    from ..nonlinear.poincare import distinct_points

    x, v = (sec.x_exact, sec.v_exact) if exact else (sec.x, sec.v)
    return [distinct_points(x[i], v[i]) for i in range(x.shape[0])]


def poincare_csv(sec) -> bytes:
    """``poincare.csv``: ``period,t,x1..xn,v1..vn,x1_exact..,v1_exact..,initial``, one row
    per initial state and period ``j`` (``t = j T`` [s]; m, m/s; ``_exact``: the reference)."""
    from .tables import csv_bytes  # tables imports the summaries, which import this

    m, p, n = sec.x.shape
    dofs = range(1, n + 1)
    header = ["period", "t"]
    header += [f"x{j}" for j in dofs] + [f"v{j}" for j in dofs]
    header += [f"x{j}_exact" for j in dofs] + [f"v{j}_exact" for j in dofs] + ["initial"]
    columns = [np.tile(sec.index, m), np.tile(sec.t, m)]
    for array in (sec.x, sec.v, sec.x_exact, sec.v_exact):
        columns += [array[:, :, j].ravel() for j in range(n)]
    columns.append(np.repeat(np.arange(1, m + 1), p))
    return csv_bytes(header, columns)


def poincare_files(scenario: Scenario, ts: TimeSeries) -> dict[str, bytes | Deferred]:
    """``poincare.csv`` and ``poincare.png`` of ``simulation.poincare`` (none without it)."""
    from . import figures as plots

    sec = section(scenario, ts)
    if sec is None:
        return {}
    title = scenario.title or scenario.name
    which = distinct(sec, exact=ts.integrator == "exact")
    return {
        "poincare.csv": Deferred(poincare_csv, (sec,)),
        "poincare.png": png(plots.poincare_figure, sec, ts.integrator, which, title),
    }


def nonlinear_summary(scenario: Scenario, ts: TimeSeries) -> dict:
    """The ``nonlinear`` key (its elements, DOFs 1-based, SI), the ``free_periods`` [s] of
    an exact Duffing reference (``4 K(p) / omega`` per initial state) and the ``poincare``
    key; empty for a linear run without a section."""
    out = {}
    if scenario.nonlinear is not None:
        out["nonlinear"] = [
            {
                "type": spec.type,
                "dofs": [i + 1 for i in spec.dofs],
                **{
                    key: getattr(spec, key)
                    for key in ("coefficient", "force", "gap", "stiffness")
                    if getattr(spec, key) is not None
                },
                **({"side": spec.side or "both"} if spec.type == "stop" else {}),
            }
            for spec in scenario.nonlinear
        ]
        periods = free_periods(ts)
        if periods is not None:
            out["free_periods"] = periods
    sec = section(scenario, ts)
    if sec is not None:
        out["poincare"] = {
            "period": sec.period,
            "transient_periods": sec.transient_periods,
            "points": int(sec.t.size),
            "distinct_points": distinct(sec),
            "distinct_points_reference": distinct(sec, exact=True),
        }
    return out


def free_periods(ts: TimeSeries) -> list[float] | None:
    """``4 K(p) / omega`` [s] per initial state of a free undamped 1-DOF Duffing run (the
    exact reference's case), else ``None``."""
    from ..nonlinear.exact import duffing_amplitude, duffing_period
    from ..nonlinear.forces import CubicSpring

    nl, system = ts.nonlinear, ts.system
    if nl is None or ts.reference_kind != "exact" or system.n_dof != 1:
        return None
    if not nl.elements or not all(isinstance(e, CubicSpring) for e in nl.elements):
        return None
    m, k = float(system.M[0, 0]), float(system.K[0, 0])
    k3 = sum(e.coefficient for e in nl.elements)
    return [
        duffing_period(m, k, k3, duffing_amplitude(m, k, k3, x0, v0))
        for x0, v0 in zip(ts.x_exact[:, 0, 0], ts.v_exact[:, 0, 0])
    ]
