"""Exact envelopes of springmass.output.figures.envelopes: free decay, beats and resonance
bound the exact 1-DOF response, touch it, and are drawn only where they are exact."""

from __future__ import annotations

import math

import numpy as np
import pytest

from springmass.output import figures as plots
from springmass.output.figures.envelopes import envelope
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

F, M, K = 1.5, 2.0, 8.0  # omega_n = 2 rad/s


def _run(ratio: float, *, damping=0.0, phase=0.0, x0=0.0, v0=0.0, duration=40.0):
    system = LinearSystem.single(M, damping, K)
    force = HarmonicForce([F], ratio * math.sqrt(K / M), phase)
    return integrate(system, force, [[x0]], [[v0]], duration, 0.005, "exact")


def _dotted(fig) -> list:
    return [line for ax in fig.axes for line in ax.get_lines() if line.get_linestyle() == ":"]


@pytest.mark.parametrize("ratio", [0.7, 0.9, 1.25, 3.0])
def test_beats_envelope_is_the_closed_form_bounds_and_touches(ratio):
    ts = _run(ratio)
    values, label = envelope(ts, 0)
    omega_n, omega = math.sqrt(K / M), ratio * math.sqrt(K / M)
    closed = 2 * F / (K * abs(1 - ratio**2)) * np.abs(np.sin((omega_n - omega) * ts.t / 2))
    np.testing.assert_allclose(values, closed, rtol=1e-12, atol=0)
    x = np.abs(ts.x_exact[0, :, 0])
    peak = 2 * F / (K * abs(1 - ratio**2))
    assert np.all(x <= values + 1e-9 * peak)  # bounds the exact solution
    # and touches it: where the fast factor sin((omega_n + omega) t / 2) is +/- 1
    touch = np.pi * (2 * np.arange(1, 8) + 1) / (omega_n + omega)
    exact = F / (K * (1 - ratio**2)) * (np.cos(omega * touch) - np.cos(omega_n * touch))
    bound = peak * np.abs(np.sin((omega_n - omega) * touch / 2))
    np.testing.assert_allclose(np.abs(exact), bound, rtol=1e-10)
    assert np.min(values - x) <= 1e-3 * peak  # on the sampled grid it comes within 0.1 %
    assert "beats" in label


def test_resonance_envelope_is_f_t_over_2_m_omega_n():
    ts = _run(1.0)
    values, label = envelope(ts, 0)
    omega_n = math.sqrt(K / M)
    np.testing.assert_allclose(values, F * ts.t / (2 * M * omega_n), rtol=1e-12)
    x = np.abs(ts.x_exact[0, :, 0])
    assert np.all(x <= values * (1 + 1e-9) + 1e-12)
    # x = F t sin(omega_n t) / (2 m omega_n) touches it where sin = +/- 1
    touching = np.abs(np.abs(np.sin(omega_n * ts.t)) - 1) < 1e-6
    np.testing.assert_allclose(x[touching], values[touching], rtol=1e-6)
    assert "resonance" in label


@pytest.mark.parametrize(
    "why",
    [
        dict(damping=0.1),  # damped: a transient decays, not a beat
        dict(phase=math.pi / 2),  # a sine from rest adds a free term
        dict(x0=0.1),  # not from rest
        dict(v0=0.1),
    ],
)
def test_no_envelope_where_it_would_not_be_exact(why):
    ratio = 0.9
    ts = _run(ratio, **why)
    assert envelope(ts, 0) is None
    assert not _dotted(plots.displacement_figure(ts, "t"))


def test_a_static_load_and_a_cosine_of_phase_pi():
    system = LinearSystem.single(M, 0.0, K)
    static = integrate(system, HarmonicForce([F], 0.0), [[0.0]], [[0.0]], 10.0, 0.01, "exact")
    assert envelope(static, 0) is None
    flipped = _run(0.8, phase=math.pi)  # -F cos(omega t): the same envelope
    np.testing.assert_allclose(envelope(flipped, 0)[0], envelope(_run(0.8), 0)[0], rtol=1e-12)


def test_beats_figure_draws_plus_and_minus_envelope_with_its_legend_entry():
    ts = _run(0.9)
    fig = plots.displacement_figure(ts, "t")
    upper, lower = _dotted(fig)
    np.testing.assert_allclose(upper.get_ydata(), envelope(ts, 0)[0], rtol=1e-12)
    np.testing.assert_allclose(lower.get_ydata(), -envelope(ts, 0)[0], rtol=1e-12)
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "envelope ±2F/(k|1−r²|)·|sin((ωₙ−ω)t/2)| (beats)" in legend
