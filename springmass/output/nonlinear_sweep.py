"""The files of a nonlinear sweep (:class:`~springmass.results.nonlinear_sweep.
NonlinearFrequencySweep`): ``sweep.csv``, ``sweep_amplitude.png`` and the
``nonlinear_sweep`` key of ``summary.json``.

``sweep.csv`` of ``method: harmonic-balance``: ``omega,ratio,amplitude_1..n,peak_1..n,
stable,harmonic_<k>_<j>`` (``k = 0..H``, ``j = 1..n``), one row per continuation point in
the order along the curve (through a turning point ``omega`` runs back: the rows are not
sorted); ``omega`` [rad/s], ``ratio`` = omega / reference [-], ``amplitude_j`` the
fundamental's amplitude ``sqrt(a_1^2 + b_1^2)`` [m], ``peak_j`` ``max_t |x_j(t)|`` over the
period [m], ``stable`` 1 or 0 (Hill's method), ``harmonic_<k>_<j>`` the amplitude of
harmonic ``k`` (``k = 0``: ``|mean|``) [m].

Of ``method: stepped-sine``: ``direction,omega,ratio,amplitude_1..n,peak_1..n,converged,
periods``, the pass up (``direction`` 1) then the pass down (-1), in the order run;
``converged`` 1 when the step reached its steady state within the period budget,
``periods`` the forcing periods integrated.

With ``sweep.stepped_sine`` beside harmonic balance, ``stepped_sine.csv`` holds the
experiment's rows in the stepped-sine layout, and ``summary.json``'s ``stepped_sine`` its
passes and ``stepped_sine_check`` the agreement: per direction the experiment's and the
turning points' jump frequencies [rad/s] and their relative errors, the largest relative
amplitude error away from the jumps, the steps compared / near a jump / unsolved, the
bounds, ``agrees`` and the problems (also warnings of the run).

``summary.json``'s ``jump_up`` / ``jump_down``: where a sweep up / down *in frequency*
jumps (from the turning points, or the experiment's bracketed jumps), ``omega`` [rad/s]
and ``ratio``.
"""

from __future__ import annotations

import numpy as np

from ..scenario import Scenario
from .render import Deferred, png
from .tables import csv_bytes


def _columns(omega, reference, amplitude, peak) -> tuple[list[str], list]:
    n = peak.shape[1]
    header = ["omega", "ratio", *(f"amplitude_{j}" for j in range(1, n + 1))]
    header += [f"peak_{j}" for j in range(1, n + 1)]
    columns = [omega, omega / reference, *amplitude[:, 1].T, *peak.T]
    return header, columns


def sweep_csv(nsw) -> bytes:
    """``sweep.csv`` of a nonlinear sweep (see the module docstring)."""
    if nsw.curve is not None:
        return _curve_csv(nsw)
    return stepped_csv(nsw)


def _curve_csv(nsw) -> bytes:
    c = nsw.curve
    header, columns = _columns(c.omega, nsw.reference, c.amplitude, c.peak)
    header.append("stable")
    columns.append(c.stable.astype(int))
    _, H1, n = c.amplitude.shape
    for k in range(H1):
        header += [f"harmonic_{k}_{j}" for j in range(1, n + 1)]
        columns += list(c.amplitude[:, k].T)
    return csv_bytes(header, columns)


def stepped_csv(nsw) -> bytes:
    """The experiment's rows, up then down (see the module docstring)."""
    passes = (nsw.up, nsw.down)
    omega = np.concatenate([p.omega for p in passes])
    amplitude = np.concatenate([p.amplitude for p in passes])
    peak = np.concatenate([p.peak for p in passes])
    header, columns = _columns(omega, nsw.reference, amplitude, peak)
    direction = np.concatenate([np.full(p.omega.size, d) for p, d in zip(passes, (1, -1))])
    header = ["direction", *header, "converged", "periods"]
    columns = [direction, *columns]
    columns.append(np.concatenate([p.converged.astype(int) for p in passes]))
    columns.append(np.concatenate([p.periods for p in passes]))
    return csv_bytes(header, columns)


def nonlinear_sweep_files(scenario: Scenario, nsw) -> dict[str, bytes | Deferred]:
    """``sweep.csv`` and ``sweep_amplitude.png`` of a nonlinear sweep."""
    from .figures.nonlinear_sweep import nonlinear_sweep_figure

    title = scenario.title or scenario.name
    files = {
        "sweep.csv": sweep_csv(nsw),
        "sweep_amplitude.png": png(nonlinear_sweep_figure, nsw, title),
    }
    if nsw.curve is not None and nsw.up is not None:
        files["stepped_sine.csv"] = stepped_csv(nsw)
    return files


def _at(omega: float, reference: float) -> dict:
    return {"omega": float(omega), "ratio": float(omega) / reference}


def nonlinear_sweep_summary(nsw) -> dict:
    """The ``nonlinear_sweep`` key of ``summary.json`` (see the module docstring)."""
    ref = nsw.reference
    out = {"method": nsw.method, "harmonics": nsw.harmonics, "reference": ref}
    if nsw.curve is not None:
        c = nsw.curve
        turning = [
            {
                **_at(p.omega, ref),
                "amplitude": [float(a) for a in p.amplitude[1]],
                "peak": [float(a) for a in p.peak],
                "sweep_direction": {1: "up", -1: "down", 0: "none"}[p.sweep],
            }
            for p in c.turning_points
        ]
        out.update(
            samples=c.samples,
            points=int(c.omega.size),
            complete=bool(c.complete),
            reason=c.reason,
            stable_points=int(np.count_nonzero(c.stable)),
            turning_points=turning,
            jump_up=[_at(p.omega, ref) for p in c.turning_points if p.sweep == 1],
            jump_down=[_at(p.omega, ref) for p in c.turning_points if p.sweep == -1],
            max_peak=[float(a) for a in c.peak.max(axis=0)],
        )
    if nsw.up is not None:
        experiment = _passes(nsw, ref)
        if nsw.curve is None:
            out.update(experiment)
        else:
            out["stepped_sine"] = experiment
            out["stepped_sine_check"] = _check(nsw.check)
    if nsw.warnings:
        out["warnings"] = list(nsw.warnings)
    b = nsw.backbone
    out["backbone"] = (
        None
        if b is None
        else {
            "dof": b.dof + 1,
            "amplitude_max": float(b.amplitude[-1]),
            "omega_at_amplitude_max": float(b.omega[-1]),
        }
    )
    return {"nonlinear_sweep": out}


def _passes(nsw, ref: float) -> dict:
    out = {}
    for key, p in (("up", nsw.up), ("down", nsw.down)):
        out[key] = {
            "points": int(p.omega.size),
            "unconverged": int(np.count_nonzero(~p.converged)),
            "periods": int(p.periods.sum()),
            "max_peak": [float(a) for a in p.peak.max(axis=0)],
        }
    out["jump_up"] = [_jump(j, ref) for j in nsw.up.jumps]
    out["jump_down"] = [_jump(j, ref) for j in nsw.down.jumps]
    return out


def _check(c) -> dict:
    return {
        "agrees": c.agrees,
        "jumps": {
            {1: "up", -1: "down"}[j.direction]: {
                "experiment": [float(w) for w in j.experiment],
                "harmonic_balance": [float(w) for w in j.harmonic_balance],
                "relative_error": [float(e) for e in j.relative_error],
            }
            for j in c.jumps
        },
        "amplitude_error": None if np.isnan(c.amplitude_error) else float(c.amplitude_error),
        "steps_compared": c.compared,
        "steps_near_jumps": c.near_jumps,
        "steps_unsolved": c.unsolved,
        "jump_tolerance": c.jump_tolerance,
        "amplitude_tolerance": c.amplitude_tolerance,
        "margin": c.margin,
        "problems": list(c.problems),
    }


def _jump(j, reference: float) -> dict:
    return {
        **_at(j.omega, reference),
        **{
            key: float(getattr(j, key))
            for key in ("omega_before", "omega_after", "amplitude_before", "amplitude_after")
        },
    }
