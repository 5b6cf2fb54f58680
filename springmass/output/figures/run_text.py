"""The words of a run's figures: its method and step, its error, its load and regime, and
what its dashed reference curve is."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ... import loads
from ...system import HarmonicForce
from .style import fmt_number, fmt_vector

if TYPE_CHECKING:
    from ...results import TimeSeries

__all__ = ["error_text", "forcing_and_regime", "load_label", "method_text", "reference_label"]


def reference_label(ts: TimeSeries) -> str:
    """What the dashed curve is: the exact solution, or (a chirp, a nonlinear system without a
    closed form) the tight adaptive solve the errors are measured against."""
    if ts.reference_kind == "exact":
        return "exact"
    return "reference (DOP853, rtol 1e-12)"


def method_text(ts: TimeSeries) -> str:
    """``rk4, step 0.05 s``: the method and the step of a run."""
    name = ts.integrator
    if ts.integrator == "exact":
        how = "matrix exponential" if ts.nonlinear is None else "closed form"
        name = f"exact solution ({how})" if ts.reference_kind == "exact" else reference_label(ts)
    return f"{name}, step {fmt_number(ts.step)} s"


def error_text(error: float) -> str:
    """The largest displacement error [m] against the exact solution."""
    return f"max |x − x_exact| = {error:.2e} m"


def forcing_and_regime(ts: TimeSeries) -> list[str]:
    """``["forced: F = .. at ω = ..", "underdamped (ωₙ = .., ζ = ..)"]`` of a run."""
    if ts.force is None:
        forcing = "free vibration"
    elif isinstance(ts.force, HarmonicForce):
        forcing = (
            f"forced: F = {fmt_vector(ts.force.amplitude, 'N')} "
            f"at ω = {fmt_number(ts.force.omega)} rad/s"
        )
    else:
        forcing = f"forced: {load_label(ts.force)}"
    regime = ts.modes.regime
    if ts.n_dof == 1 and ts.modes.natural_frequencies[0] > 0:
        regime += (
            f" (ωₙ = {fmt_number(ts.modes.natural_frequencies[0])} rad/s, "
            f"ζ = {fmt_number(ts.modes.damping_ratios[0], 3)})"
        )
    return [forcing, regime]


def load_label(load) -> str:
    """A short description of a load of :mod:`springmass.loads` (a sum: its terms)."""
    if isinstance(load, HarmonicForce):
        return f"F = {fmt_vector(load.amplitude, 'N')} at ω = {fmt_number(load.omega)} rad/s"
    if isinstance(load, loads.LoadSum):
        return " + ".join(load_label(term) for term in load.loads)
    if isinstance(load, loads.Step):
        return f"step F = {fmt_vector(load.amplitude, 'N')} at t = {fmt_number(load.start)} s"
    if isinstance(load, loads.Ramp):
        return (
            f"ramp to F = {fmt_vector(load.amplitude, 'N')} over "
            f"{fmt_number(load.rise_time)} s from t = {fmt_number(load.start)} s"
        )
    if isinstance(load, loads.Pulse):
        return (
            f"{load.shape} pulse F = {fmt_vector(load.amplitude, 'N')} for "
            f"{fmt_number(load.duration)} s at t = {fmt_number(load.start)} s"
        )
    if isinstance(load, loads.Impulse):
        return f"impulse {fmt_vector(load.magnitude, 'N s')} at t = {fmt_number(load.at)} s"
    if isinstance(load, loads.Chirp):
        return (
            f"chirp F = {fmt_vector(load.amplitude, 'N')}, ω {fmt_number(load.start_frequency)}"
            f" → {fmt_number(load.stop_frequency)} rad/s over {fmt_number(load.sweep_duration)} s"
        )
    if isinstance(load, loads.Table):
        return (
            f"recorded load ({load.time.size:,} samples, t = {fmt_number(load.time[0])} to "
            f"{fmt_number(load.time[-1])} s)"
        )
    if isinstance(load, loads.Unbalance):
        return f"unbalance mₑω² {load_label(load.as_harmonic())}"
    return type(load).__name__
