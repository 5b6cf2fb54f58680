"""Response spectra against closed forms and a tight adaptive solve."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from scipy.integrate import solve_ivp

from springmass.spectrum import oscillator_response, response_spectrum

# A piecewise-linear record is integrated exactly, so against closed forms of the same
# record the only error is rounding: a few hundred ulps after thousands of steps.
EXACT_RTOL = 1e-12


def step_response(t, a0, omega, zeta):
    """``z, z'`` of ``z'' + 2 zeta omega z' + omega^2 z = -a0`` from rest at t = 0."""
    omega_d = omega * np.sqrt(1 - zeta**2)
    decay = np.exp(-zeta * omega * t)
    z = (
        -a0
        / omega**2
        * (1 - decay * (np.cos(omega_d * t) + zeta * omega / omega_d * np.sin(omega_d * t)))
    )
    v = -a0 / omega_d * decay * np.sin(omega_d * t)
    return z, v


@pytest.mark.parametrize("zeta", [0.0, 0.02, 0.05, 0.3, 0.9])
@pytest.mark.parametrize("periods_long", [0.5, 3.0])
def test_step_peak_matches_closed_form(zeta, periods_long):
    """A constant a0 from t = 0: the first peak, at t = pi / omega_d, is the largest, of
    ``(a0 / omega^2) (1 + exp(-zeta pi / sqrt(1 - zeta^2)))`` (2 a0 / omega^2 undamped);
    the record reaches it exactly at a sample (its last one, or the middle one)."""
    a0, T = 1.7, 0.8
    omega = 2 * np.pi / T
    omega_d = omega * np.sqrt(1 - zeta**2)
    t = np.linspace(0.0, periods_long * 2 * np.pi / omega_d, 1201)
    spectrum = response_spectrum(t, np.full(t.size, a0), [T], [zeta])
    expected = a0 / omega**2 * (1 + np.exp(-zeta * np.pi / np.sqrt(1 - zeta**2)))
    assert_allclose(spectrum.sd[0, 0], expected, rtol=EXACT_RTOL)
    assert_allclose(spectrum.psa[0, 0], omega**2 * expected, rtol=EXACT_RTOL)
    if zeta == 0.0:
        assert_allclose(spectrum.sd[0, 0], 2 * a0 / omega**2, rtol=EXACT_RTOL)
        assert_allclose(spectrum.sv[0, 0], a0 / omega, rtol=EXACT_RTOL)  # at t = T / 4


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.7])
def test_step_history_matches_closed_form(zeta):
    a0, T = -0.6, 1.3
    omega = 2 * np.pi / T
    t = np.linspace(0.0, 10.0, 1001)
    response = oscillator_response(t, np.full(t.size, a0), [T], [zeta])
    z, v = step_response(t, a0, omega, zeta)
    scale_z, scale_v = a0 / omega**2, a0 / omega
    assert_allclose(response.z[:, 0, 0], z, rtol=0, atol=EXACT_RTOL * abs(scale_z))
    assert_allclose(response.v[:, 0, 0], v, rtol=0, atol=EXACT_RTOL * abs(scale_v))
    absolute = -2 * zeta * omega * v - omega**2 * z
    assert_allclose(
        response.absolute_acceleration[:, 0, 0], absolute, rtol=0, atol=EXACT_RTOL * abs(a0)
    )


def resonance_response(t, A, omega, zeta):
    """``z`` of ``z'' + 2 zeta omega z' + omega^2 z = -A sin(omega t)`` from rest."""
    if zeta == 0:
        return -A / (2 * omega**2) * (np.sin(omega * t) - omega * t * np.cos(omega * t))
    C = A / (2 * zeta * omega**2)  # steady state C cos(omega t), plus the transient
    omega_d = omega * np.sqrt(1 - zeta**2)
    transient = (
        -C
        * np.exp(-zeta * omega * t)
        * (np.cos(omega_d * t) + zeta * omega / omega_d * np.sin(omega_d * t))
    )
    return C * np.cos(omega * t) + transient


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_harmonic_record_at_resonance(zeta):
    """A sampled sine is not a piecewise-linear one: the difference ``e`` of the record
    from ``A sin(omega t)`` is at most ``A (omega h)^2 / 8``, and the response to it at most
    ``max|e| int |g|`` with the impulse response ``|g| <= exp(-zeta omega t) / omega_d``:
    ``A (omega h)^2 t / (8 omega_d)`` undamped, ``A (omega h)^2 / (8 zeta omega omega_d)``
    damped, both ``(omega h)^2 omega / (4 omega_d)`` of the peak ``A t / (2 omega)`` resp.
    ``A / (2 zeta omega^2)``. The error is in fact the leading term of the record's own
    error, its fundamental ``A sinc^2(omega h / 2) ~ A (1 - (omega h)^2 / 12)``: a third of
    the bound, and falling as h^2 (the recurrence adds nothing measurable)."""
    A, T, cycles = 2.0, 0.5, 20
    omega = 2 * np.pi / T
    omega_d = omega * np.sqrt(1 - zeta**2)
    errors = []
    for per_cycle in (50, 100, 200):
        h = T / per_cycle
        t = np.arange(cycles * per_cycle + 1) * h
        response = oscillator_response(t, A * np.sin(omega * t), [T], [zeta])
        exact = resonance_response(t, A, omega, zeta)
        peak = np.abs(exact).max()
        bound = (omega * h) ** 2 * omega / (4 * omega_d) * peak
        error = np.abs(response.z[:, 0, 0] - exact).max()
        assert error <= bound
        assert_allclose(error, (omega * h) ** 2 / 12 * peak, rtol=0.01)
        spectrum = response_spectrum(t, A * np.sin(omega * t), [T], [zeta])
        assert_allclose(spectrum.sd[0, 0], peak, rtol=0, atol=bound)
        errors.append(error)
    slopes = np.log2(np.array(errors[:-1]) / errors[1:])
    assert_allclose(slopes, 2.0, atol=0.05)


def adaptive_reference(t, a, omega, zeta):
    """``z, z'`` from DOP853 at rtol 1e-12, segment by segment of the linear record."""
    y = np.zeros(2)
    out = np.zeros((t.size, 2))
    scale = np.abs(a).max() * np.array([1 / omega**2, 1 / omega])
    for i in range(t.size - 1):
        slope = (a[i + 1] - a[i]) / (t[i + 1] - t[i])

        def rhs(s, y, i=i, slope=slope):
            ground = a[i] + slope * (s - t[i])
            return [y[1], -2 * zeta * omega * y[1] - omega**2 * y[0] - ground]

        sol = solve_ivp(rhs, (t[i], t[i + 1]), y, method="DOP853", rtol=1e-12, atol=1e-15 * scale)
        y = sol.y[:, -1]
        out[i + 1] = y
    return out[:, 0], out[:, 1]


def test_irregular_record_against_adaptive_solve():
    """Irregular steps (every step length its own coefficients) over periods shorter and
    longer than the steps: the recurrence is the exact solution, DOP853 at rtol 1e-12 its
    approximation; they agree to 1e-9 of each history's peak."""
    rng = np.random.default_rng(11)
    h = rng.uniform(0.005, 0.04, size=150)
    t = np.concatenate([[0.3], 0.3 + np.cumsum(h)])
    a = rng.normal(0.0, 3.0, size=t.size)
    periods, zetas = np.array([0.02, 0.25, 1.0, 4.0]), np.array([0.0, 0.05, 0.7])
    response = oscillator_response(t, a, periods, zetas)
    spectrum = response_spectrum(t, a, periods, zetas)
    for i, zeta in enumerate(zetas):
        for j, T in enumerate(periods):
            omega = 2 * np.pi / T
            z, v = adaptive_reference(t, a, omega, zeta)
            absolute = -2 * zeta * omega * v - omega**2 * z
            for got, ref in (
                (response.z[:, i, j], z),
                (response.v[:, i, j], v),
                (response.absolute_acceleration[:, i, j], absolute),
            ):
                assert_allclose(got, ref, rtol=0, atol=1e-9 * np.abs(ref).max())
            assert_allclose(spectrum.sd[i, j], np.abs(z).max(), rtol=1e-9)
            assert_allclose(spectrum.sv[i, j], np.abs(v).max(), rtol=1e-9)
            assert_allclose(spectrum.sa[i, j], np.abs(absolute).max(), rtol=1e-9)


def test_undamped_absolute_acceleration_is_psa():
    """For zeta = 0 the absolute acceleration is ``-omega^2 z`` at every instant, so its
    peak is ``omega^2 sd`` exactly (not so with damping: ``2 zeta omega z'`` adds in)."""
    rng = np.random.default_rng(3)
    t = np.arange(500) * 0.01
    spectrum = response_spectrum(t, rng.normal(size=t.size), np.geomspace(0.05, 5, 30), [0.0])
    assert_array_equal(spectrum.sa, spectrum.psa)
    assert_allclose(spectrum.psv, spectrum.omega * spectrum.sd, rtol=1e-15)


def test_vectorised_equals_one_oscillator_at_a_time():
    rng = np.random.default_rng(5)
    t = np.arange(700) * 0.02  # several chunks of samples
    a = rng.normal(size=t.size)
    periods, zetas = np.geomspace(0.05, 8, 17), np.array([0.0, 0.05, 0.2])
    spectrum = response_spectrum(t, a, periods, zetas)
    for i, zeta in enumerate(zetas):
        for j, T in enumerate(periods):
            one = response_spectrum(t, a, [T], [zeta])
            assert_allclose(spectrum.sd[i, j], one.sd[0, 0], rtol=1e-14)
            assert_allclose(spectrum.sa[i, j], one.sa[0, 0], rtol=1e-14)


def test_peak_psa_and_its_period():
    rng = np.random.default_rng(8)
    t = np.arange(1000) * 0.01
    periods = np.geomspace(0.05, 4, 60)
    spectrum = response_spectrum(t, rng.normal(size=t.size), periods, [0.02, 0.05])
    assert spectrum.sd.shape == spectrum.sa.shape == (2, 60)
    for i in range(2):
        j = np.argmax(spectrum.psa[i])
        assert spectrum.peak_psa[i] == spectrum.psa[i, j]
        assert spectrum.peak_psa_period[i] == periods[j]
    assert np.all(spectrum.peak_psa[1] <= spectrum.peak_psa[0])  # more damping, less peak


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"time": [0.0, 0.2, 0.1]}, r"`time` must be strictly increasing; sample 2"),
        ({"time": [0.0, 0.0, 0.1]}, r"`time` must be strictly increasing"),
        ({"time": [0.0, np.nan, 0.1]}, r"`time` must be finite; sample 1"),
        ({"acceleration": [0.0, np.nan, 1.0]}, r"`acceleration` must be finite; sample 1"),
        ({"acceleration": [0.0, 1.0]}, r"`acceleration` must have one value per time"),
        ({"periods": [1.0, 0.0]}, r"`periods` must be finite and > 0"),
        ({"periods": [np.inf]}, r"`periods` must be finite and > 0"),
        ({"periods": []}, r"`periods` must be a non-empty 1-D array"),
        ({"damping_ratios": [1.0]}, r"`damping_ratios` must be in \[0, 1\)"),
        ({"damping_ratios": [-0.01]}, r"`damping_ratios` must be in \[0, 1\)"),
        ({"time": [0.0], "acceleration": [1.0]}, r"`time` must have at least 2 samples"),
        ({"periods": np.ones(10_001)}, r"`periods` must have at most 10,000 values"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, match):
    args = {"time": [0.0, 0.1, 0.2], "acceleration": [0.0, 1.0, 0.0]}
    args |= {"periods": [0.5], "damping_ratios": [0.05]}
    args |= kwargs
    with pytest.raises(ValueError, match=match):
        response_spectrum(**args)


def test_histories_have_a_size_limit():
    t = np.arange(200_001) * 0.01
    with pytest.raises(ValueError, match=r"at most 20,000,000 for histories"):
        oscillator_response(t, np.zeros(t.size), np.ones(101), [0.05])
