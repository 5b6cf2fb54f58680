"""The stepped-sine experiment against the harmonic-balance curve (issue 14's check (2)).

Two agreements are asked for:

- jumps: the sweep up in frequency jumps where a turning point with ``sweep == +1`` lies,
  the sweep down where one with ``sweep == -1`` lies; each bracketed jump frequency within
  ``jump_tolerance`` (relative) of its turning point, as many jumps as turning points;
- amplitudes: at every converged step farther than ``margin`` (relative) from each turning
  point, harmonic balance is solved at the step's frequency starting from the step's own
  Fourier coefficients (so on the branch the experiment is on), and the fundamental
  amplitudes agree within ``amplitude_tolerance``, relative to the largest DOF's.

The error of the experiment itself (its integrator and its steady-state tolerance) and of
the truncation at ``H`` harmonics both enter; the bounds are the issue's: 1 % and 1e-3.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..results.nonlinear_sweep import JumpAgreement, NonlinearSweep, SteppedSine, SteppedSineCheck
from ..system import LinearSystem
from .harmonic_balance import HarmonicBalance, NotConverged

#: The issue's bounds: jump frequencies (relative), amplitudes away from jumps (relative).
JUMP_TOLERANCE = 0.01
AMPLITUDE_TOLERANCE = 1e-3
#: Steps within this relative distance of a turning point are not compared in amplitude:
#: there the transient's decay per period tends to 1 and the steady state is ill-posed.
MARGIN = 0.02


def check_stepped_sine(
    curve: NonlinearSweep,
    up: SteppedSine,
    down: SteppedSine,
    system: LinearSystem,
    force: Any,
    amplitude: ArrayLike,
    *,
    jump_tolerance: float = JUMP_TOLERANCE,
    amplitude_tolerance: float = AMPLITUDE_TOLERANCE,
    margin: float = MARGIN,
) -> SteppedSineCheck:
    """Check the passes ``up`` and ``down`` of the experiment against ``curve`` (both of the
    same ``system``, ``force`` and load ``amplitude`` [N], at ``curve.harmonics``); see the
    module docstring."""
    hb = HarmonicBalance(system, force, amplitude, curve.harmonics, curve.samples)
    problems, jumps = [], []
    for direction, run, word in ((1, up, "up"), (-1, down, "down")):
        folds = tuple(sorted(p.omega for p in curve.turning_points if p.sweep == direction))
        seen = tuple(sorted(j.omega for j in run.jumps))
        errors = ()
        if len(folds) != len(seen):
            problems.append(
                f"the sweep {word} jumped {len(seen)} times, harmonic balance has "
                f"{len(folds)} turning points where a sweep {word} jumps"
            )
        else:
            errors = tuple(abs(a - b) / b for a, b in zip(seen, folds))
            for a, b, e in zip(seen, folds, errors):
                if e > jump_tolerance:
                    problems.append(
                        f"the sweep {word} jumps at {a:.6g} rad/s, harmonic balance at "
                        f"{b:.6g} rad/s ({e:.2%} apart, over {jump_tolerance:.0%})"
                    )
        jumps.append(JumpAgreement(direction, seen, folds, errors))
    folds = np.array([p.omega for p in curve.turning_points])
    worst, compared, near, unsolved = np.nan, 0, 0, 0
    for run in (up, down):
        for omega, Z, converged in zip(run.omega, run.coefficients, run.converged):
            if folds.size and np.min(np.abs(folds - omega)) < margin * omega:
                near += 1
                continue
            if not converged:
                unsolved += 1
                continue
            try:
                z, _ = hb.solve(float(omega), Z.ravel())
            except NotConverged:
                unsolved += 1
                continue
            a = np.hypot(Z[1], Z[2])
            shape = hb.shape(z)
            a_hb = np.hypot(shape[1], shape[2])
            error = float(np.max(np.abs(a - a_hb)) / (np.max(a_hb) or 1.0))
            worst = error if np.isnan(worst) else max(worst, error)
            compared += 1
    if unsolved:
        problems.append(
            f"{unsolved} steps away from the jumps have no steady state or no harmonic "
            "balance solution beside them"
        )
    if compared and worst > amplitude_tolerance:
        problems.append(
            f"the steady amplitudes differ from harmonic balance by up to {worst:.3g} "
            f"(relative), over {amplitude_tolerance:g}"
        )
    return SteppedSineCheck(
        jumps=tuple(jumps),
        amplitude_error=worst,
        compared=compared,
        near_jumps=near,
        unsolved=unsolved,
        jump_tolerance=jump_tolerance,
        amplitude_tolerance=amplitude_tolerance,
        margin=margin,
        problems=tuple(problems),
    )
