"""``springmass sweep`` of a scenario with ``nonlinear:`` forces: the harmonic-balance
frequency response (or the stepped-sine experiment up and down, or both, the experiment
checked against the curve) and its backbone."""

from __future__ import annotations

import numpy as np

from ..errors import ConfigError
from ..results.nonlinear_sweep import NonlinearFrequencySweep
from ..scenario import Scenario

#: Amplitudes the backbone is followed at, up to the response's largest peak.
BACKBONE_POINTS = 60
#: Largest continuation step (scaled arclength, the range's width 1): at least ~50 points
#: per unit of curve, so that the drawn S-curve is smooth, not a polygon.
DRAWN_STEP = 0.02


def nonlinear_sweep(scenario: Scenario, points: int | None = None) -> NonlinearFrequencySweep:
    """The ``sweep:`` of ``scenario`` (which has ``nonlinear:`` forces) by its ``method``.

    ``points`` overrides the sweep's points (the continuation's bound, or the stepped-sine
    frequencies); the work bound of :mod:`springmass.scenario.nonlinear_sweep` is checked
    again for it before any work.
    """
    from ..nonlinear.continuation import Settings
    from ..nonlinear.frequency_response import frequency_response
    from ..nonlinear.stepped_sine import hysteresis
    from ..nonlinear.sweep_check import check_stepped_sine
    from ..scenario import nonlinear_sweep as limits

    case, sweep = scenario.case, scenario.sweep
    omega, reference = case.omega, case.reference
    count = sweep.grid_range[1].points
    if points is not None:
        omega, reference = scenario.sweep_grid(case.system, points, modes=case.modes)
        count = points
        problem = limits.budget_problem(
            scenario, case.system, points, float(omega[0]), f"overridden to {points:,} points, "
        )
        if problem is not None:
            raise ConfigError(scenario.source, [problem])
    H = sweep.harmonics or limits.DEFAULT_HARMONICS
    F = case.force_amplitude
    curve = up = down = check = None
    if sweep.method != "stepped-sine":
        # a step of at most 1/50 of the scaled range, so that the curve is drawn smooth
        settings = Settings(max_points=max(count, 2), step_max=DRAWN_STEP)
        curve = frequency_response(
            case.system,
            case.nonlinear,
            F,
            float(omega[0]),
            float(omega[-1]),
            harmonics=H,
            settings=settings,
        )
        top = float(curve.peak.max())
    if sweep.method == "stepped-sine" or sweep.stepped_sine is not None:
        if curve is not None:  # the experiment beside the curve, on its own grid
            omega, _ = scenario.sweep_grid(case.system, sweep.stepped_sine.points, case.modes)
        up, down = hysteresis(
            case.system,
            case.nonlinear,
            F,
            omega,
            dof=int(np.argmax(np.abs(F))),
            harmonics=H,
            tolerance=limits.STEPPED_TOLERANCE,
            max_periods=limits.STEPPED_MAX_PERIODS,
            refine=limits.STEPPED_REFINE,
            steps_per_period=limits.float_steps(
                case.system, case.nonlinear, F, float(omega[0]), curve
            ),
        )
        if curve is None:
            top = max(float(up.peak.max()), float(down.peak.max()))
        else:
            check = check_stepped_sine(curve, up, down, case.system, case.nonlinear, F)
    return NonlinearFrequencySweep(
        method=sweep.method or "harmonic-balance",
        reference=float(reference),
        curve=curve,
        up=up,
        down=down,
        backbone=_backbone(case, H, top),
        harmonics=H,
        check=check,
    )


def _backbone(case, harmonics: int, top: float):
    """The lowest mode's backbone of the undamped system with the conservative elements
    only (cubic springs and stops), up to amplitude ``top`` [m]; ``None`` without such
    elements or when the continuation fails (a softening spring's escape)."""
    from ..nonlinear import CubicSpring, NonlinearForces, Stop
    from ..nonlinear.backbone import backbone
    from ..nonlinear.harmonic_balance import NotConverged

    kept = tuple(e for e in case.nonlinear.elements if isinstance(e, (CubicSpring, Stop)))
    if not kept or not np.isfinite(top) or top <= 0:
        return None
    conservative = NonlinearForces(case.system.n_dof, kept)
    amplitudes = np.linspace(top / BACKBONE_POINTS, top, BACKBONE_POINTS)
    try:
        return backbone(case.system, conservative, amplitudes, harmonics=harmonics)
    except (NotConverged, ValueError, np.linalg.LinAlgError):
        return None
