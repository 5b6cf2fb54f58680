"""``summary.json``: the documents each analysis writes, as JSON-ready dicts."""

from __future__ import annotations

import numpy as np

from .. import __version__
from ..comparison import ROUNDING_FLOOR
from ..results import Comparison, ModalRun, TimeSeries
from ..scenario import Scenario
from .base_summary import base_summary
from .load_entry import load_entry
from .nonlinear import nonlinear_summary
from .tables import max_energy_error, timing_text


def fingerprint(scenario: Scenario) -> str:
    """sha256 of the validated scenario's content (not of its file path or formatting)."""
    import hashlib
    import json

    text = json.dumps([scenario.name, scenario.document], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def scenario_header(scenario: Scenario) -> dict:
    """The fields every summary starts with; ``overrides`` (the ``--set KEY=VALUE`` the
    scenario was run with) only when there are some."""
    header = {
        "name": scenario.name,
        "title": scenario.title or scenario.name,
        "source": scenario.source,
        "scenario_sha256": fingerprint(scenario),
        "springmass_version": __version__,
    }
    if scenario.overrides:
        header["overrides"] = [o.text for o in scenario.overrides]
    return header


def modal_summary(modes, dofs=None) -> dict:
    """Modal results as JSON-ready lists, ordered by mode from the lowest frequency up
    (``dofs``, numbers from 1: a large model's lowest modes, their shapes at those DOFs)."""
    if dofs is not None:
        rows = np.asarray(dofs, dtype=int) - 1
        return {
            **modal_summary(modes),
            "modes_computed": int(modes.natural_frequencies.size),
            "mode_shape_dofs": [int(d) for d in dofs],
            "mode_shapes": modes.mode_shapes[rows].T,
        }
    return {
        "natural_frequencies": modes.natural_frequencies,
        "damping_ratios": modes.damping_ratios,
        "damped_frequencies": modes.damped_frequencies,
        "regime": modes.regime,
        "regimes": list(modes.regimes),
        "proportional_damping": modes.proportional,
        "mode_shapes": modes.mode_shapes.T,  # one row per mode, mass-normalised
    }


#: The FRF estimate of an impact test is summed up up to this multiple of the highest
#: natural frequency: beyond it the hammer's spectrum has little left to divide by.
FRF_BAND = 3.0


def frf_summary(spectra, natural_frequencies) -> dict:
    """The ``frf_estimate`` key: the loaded DOF, the bins, and the median and largest
    relative deviation of the estimate from the analytic receptance, per responding DOF,
    over the bins up to :data:`FRF_BAND` times the highest natural frequency."""
    frf = spectra.frf
    omega = spectra.omega[frf.keep]
    top = FRF_BAND * float(np.max(natural_frequencies))
    deviation = frf.relative_deviation()[omega <= top]

    def per_dof(reduce):
        return [
            float(reduce(d[np.isfinite(d)])) if np.isfinite(d).any() else None for d in deviation.T
        ]

    return {
        "loaded_dof": frf.dof + 1,
        "bins": int(omega.size),
        "omega_min": float(omega[0]) if omega.size else None,
        "omega_max": float(omega[-1]) if omega.size else None,
        "band_omega_max": top,
        "median_relative_deviation": per_dof(np.median),
        "max_relative_deviation": per_dof(np.max),
    }


def simulation_summary(scenario: Scenario, ts: TimeSeries, spectra=None) -> dict:
    """The keys of ``summary.json`` that a time simulation owns (``spectra``: its
    :class:`~springmass.run_fft.RunSpectra`, whose FRF estimate is summed up)."""
    if isinstance(ts, ModalRun):
        from .modal_run import modal_run_summary

        return modal_run_summary(scenario, ts)
    sim = scenario.simulation
    base = scenario.case.base
    # a base-excited run's load is under "base"; "forcing" is what is applied beside it
    force = ts.force if base is None else scenario.case.applied
    return {
        "forcing": load_entry(force),
        **({} if base is None else {"base": base_summary(scenario)}),
        "integrator": ts.integrator,
        "step": ts.step,
        "steps": ts.steps,
        "duration": sim.duration,
        "end_time": float(ts.t[-1]),
        "initial_states": ts.n_initial,
        "reference": ts.reference_kind,
        "max_error": ts.max_error,
        "max_error_per_initial_state": [0.0] * ts.n_initial
        if ts.integrator == "exact"
        else [
            float(np.nanmax(e)) if np.any(np.isfinite(e)) else float("nan")
            for e in np.abs(ts.error)
        ],
        "evaluations": ts.evaluations,
        **nonlinear_summary(scenario, ts),
        "warnings": list(ts.warnings),
        **(
            {"frf_estimate": frf_summary(spectra, ts.modes.natural_frequencies)}
            if spectra is not None and spectra.frf is not None
            else {}
        ),
    }


def sweep_summary(sw) -> dict:
    """The keys of ``summary.json`` that a frequency sweep owns."""
    if hasattr(sw, "backbone"):  # of nonlinear forces
        from .nonlinear_sweep import nonlinear_sweep_summary

        return nonlinear_sweep_summary(sw)
    return {
        "sweep": {
            "points": int(sw.omega.size),
            "omega_start": float(sw.omega[0]),
            "omega_stop": float(sw.omega[-1]),
            "reference": sw.reference,
            "dofs": list(sw.dofs),
            **({} if sw.truncation is None else {"truncation": sw.truncation}),
        },
        "resonances": [
            {
                "dof": r.dof,
                "omega": r.omega,
                "ratio": r.ratio,
                "amplitude": r.amplitude,
                "bandwidth": r.bandwidth,
                "q": r.q,
            }
            for r in sw.resonances
        ],
        "antiresonances": [
            {"dof": a.dof, "omega": a.omega, "ratio": a.ratio, "amplitude": a.amplitude}
            for a in sw.antiresonances
        ],
        "mode_resonances": [
            {
                "mode": r.mode,
                "dof": r.dof,
                "omega_n": r.omega_n,
                "zeta": r.zeta,
                "omega": r.omega,
                "ratio": r.ratio,
                "q": r.q,
                "multiplicity": r.multiplicity,
                "excited": r.excited,
            }
            for r in sw.mode_resonances
        ],
        **({} if sw.supports is None else {"supports": supports_summary(sw)}),
    }


def supports_summary(sw) -> dict:
    """The ``supports`` key: the largest force the walls carry [N] on the sweep's grid and
    where [rad/s] (``inf`` at an undamped natural frequency), the frequencies where the force
    transmissibility crosses 1, and where isolation begins."""
    s = sw.supports
    i = int(np.argmax(s.force))
    isolation = s.isolation_from
    return {
        "force_grows_as_omega_power": sw.force_power,
        "peak_transmitted_force_on_grid": float(s.force[i]),
        "peak_omega": float(sw.omega[i]),
        "transmissibility_crossings": [float(w) for w in s.crossings],
        "isolation_from_omega": isolation,
        "isolation_from_ratio": None if isolation is None else isolation / sw.reference,
    }


#: The ``summary.json`` keys each analysis owns; the rest (header, modes) are shared.
OWNED_KEYS = {
    "simulation": (
        "forcing",
        "base",
        "integrator",
        "step",
        "steps",
        "duration",
        "end_time",
        "initial_states",
        "reference",
        "max_error",
        "max_error_per_initial_state",
        "output_dofs",
        "truncation",
        "evaluations",
        "nonlinear",
        "free_periods",
        "poincare",
        "warnings",
        "frf_estimate",
    ),
    "sweep": (
        "sweep",
        "resonances",
        "antiresonances",
        "mode_resonances",
        "supports",
        "nonlinear_sweep",
    ),
    "spectrum": ("spectrum",),
    "study": ("study",),
}


def spectrum_summary(scenario: Scenario, rs) -> dict:
    """The ``spectrum`` key: the grid, and the peak PSA [m/s^2] and its period [s] per
    damping ratio."""
    periods = scenario.spectrum.periods
    return {
        "spectrum": {
            "record": scenario.base.acceleration.file,
            "periods": {
                "start": periods.start,
                "stop": periods.stop,
                "points": periods.points,
                "spacing": periods.spacing,
            },
            "damping_ratios": rs.damping_ratios,
            "peak_psa": rs.peak_psa,
            "peak_psa_period": rs.peak_psa_period,
        }
    }


def summary(
    scenario: Scenario,
    modes,
    ts: TimeSeries | None = None,
    sw=None,
    study=None,
    spectrum=None,
    spectra=None,
) -> dict:
    """``summary.json``: header, modal results, then what each analysis given produced
    (``spectra``: the run's FFT, see :func:`simulation_summary`)."""
    document = {
        **scenario_header(scenario),
        "n_dof": int(modes.mode_shapes.shape[0]),
        "system": scenario.document.get("system"),  # as written: what the report shows
        **modal_summary(
            modes,
            [int(d) + 1 for d in scenario.case.output_dofs] if scenario.case.sparse else None,
        ),
    }
    if ts is not None:
        document.update(simulation_summary(scenario, ts, spectra))
    if sw is not None:
        document.update(sweep_summary(sw))
    if study is not None:
        document.update(study_summary(scenario, study))
    if spectrum is not None:
        document.update(spectrum_summary(scenario, spectrum))
    return document


def study_summary(scenario: Scenario, members) -> dict:
    """The ``study`` key of ``summary.json``: each member's values and headline results
    (of a sampled study, what was drawn: its statistics are in ``study_summary.json``)."""
    if scenario.study.sample is not None:
        sample = scenario.study.sample
        return {
            "study": {
                "sample": {"count": sample.count, "seed": sample.seed, "vary": list(sample.vary)},
                "metrics": list(scenario.study.metrics),
                "statistics": "study_summary.json",
            }
        }
    rows = []
    for values, ts, sw in members:
        row: dict = {"values": values}
        if ts is not None:
            row["max_error"] = ts.max_error
            row["warnings"] = list(ts.warnings)
        if sw is not None:
            row["resonances"] = sweep_summary(sw)["resonances"]
        rows.append(row)
    return {"study": {"vary": list(scenario.study.vary), "members": rows}}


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
            "loop_wall_times_s": [None if not np.isfinite(t) else float(t) for t in m.loop_times],
            "at_scenario_step": {
                "step": c.step,
                "rtol": None if fixed else c.rtol,
                "max_error": m.run.max_error,
                "wall_time_s": m.run_time,
                "loop_wall_time_s": m.run_loop_time,
                "evaluations": m.run.evaluations,
                "max_relative_energy_error": max_energy_error(m),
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
        "timing": timing_text(c.repeats),
        "rounding_floor": ROUNDING_FLOOR * c.scale,
        "energy_error": "(E - E0) / E0" if c.undamped_free else "(E - E_exact) / max E_exact",
        "methods": methods,
        "warnings": list(c.warnings),
    }
