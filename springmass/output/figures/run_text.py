"""The words of a run's figures: its method and step, its error, its load and regime, and
what its dashed reference curve is."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ... import loads
from ...system import HarmonicForce
from .style import SEPARATOR, fmt_number, fmt_vector

if TYPE_CHECKING:
    from ...results import TimeSeries

__all__ = [
    "error_text",
    "forcing_and_regime",
    "ground_label",
    "load_label",
    "method_text",
    "reference_label",
]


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


def forcing_and_regime(ts: TimeSeries, ground=None, applied=None) -> list[str]:
    """``["forced: F = .. at ω = ..", "underdamped (ωₙ = .., ζ = ..)"]`` of a run.

    With a moving ground (``ground``, a :class:`~springmass.base_excitation.BaseExcitation`)
    the run's load is the ground's equivalent ``-M r a_g`` plus ``applied`` (``forcing:``'s
    own load, or ``None``): the words name the ground's acceleration, not that load.
    """
    if ground is not None:
        words = [f"base: {ground_label(ground.ground_acceleration)}"]
        if applied is not None:
            words.append(f"forced: {load_label(applied)}")
        forcing = SEPARATOR.join(words)
    elif ts.force is None:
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


def ground_label(acceleration) -> str:
    """A ground acceleration ``a_g`` (a one-DOF load in m/s^2) in words: a recorded one by its
    samples, a harmonic by its amplitude and frequency, a shape as :func:`load_label` says it
    with the ground's quantity and units."""
    if isinstance(acceleration, loads.Table):
        return (
            f"recorded ground acceleration ({acceleration.time.size:,} samples, "
            f"t = {fmt_number(acceleration.time[0])} to {fmt_number(acceleration.time[-1])} s)"
        )
    if isinstance(acceleration, loads.TableRate):
        return "ground motion from a recorded displacement or velocity"
    return "ground " + load_label(acceleration, "a_g", "m/s²", "m/s")


def load_label(load, quantity: str = "F", unit: str = "N", impulse_unit: str = "N s") -> str:
    """A short description of a load of :mod:`springmass.loads` (a sum: its terms), its
    values named ``quantity`` in ``unit`` and its impulses in ``impulse_unit`` (a force [N]
    by default)."""
    q = quantity
    if isinstance(load, HarmonicForce):
        return f"{q} = {fmt_vector(load.amplitude, unit)} at ω = {fmt_number(load.omega)} rad/s"
    if isinstance(load, loads.LoadSum):
        return " + ".join(load_label(term, quantity, unit, impulse_unit) for term in load.loads)
    if isinstance(load, loads.Step):
        return f"step {q} = {fmt_vector(load.amplitude, unit)} at t = {fmt_number(load.start)} s"
    if isinstance(load, loads.Ramp):
        return (
            f"ramp to {q} = {fmt_vector(load.amplitude, unit)} over "
            f"{fmt_number(load.rise_time)} s from t = {fmt_number(load.start)} s"
        )
    if isinstance(load, loads.Pulse):
        return (
            f"{load.shape} pulse {q} = {fmt_vector(load.amplitude, unit)} for "
            f"{fmt_number(load.duration)} s at t = {fmt_number(load.start)} s"
        )
    if isinstance(load, loads.Impulse):
        return f"impulse {fmt_vector(load.magnitude, impulse_unit)} at t = {fmt_number(load.at)} s"
    if isinstance(load, loads.Chirp):
        return (
            f"chirp {q} = {fmt_vector(load.amplitude, unit)}, ω {fmt_number(load.start_frequency)}"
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
