"""Amplitude spectra and frequency-response estimates against exact values."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from springmass.fft import amplitude_spectrum, frequency_response_estimate


@pytest.mark.parametrize("n", [1000, 1001])
@pytest.mark.parametrize("window", ["none", "hann"])
def test_cosine_on_a_bin_reads_its_amplitude(n, window):
    dt, k, A = 0.01, 37, 2.5
    t = 3.0 + np.arange(n) * dt  # any start: the amplitude ignores the phase
    omega_k = 2 * np.pi * k / (n * dt)
    x = np.column_stack([A * np.cos(omega_k * t + 0.4), np.full(n, -0.75)])
    spectrum = amplitude_spectrum(t, x, window=window)
    assert spectrum.omega.shape == (n // 2 + 1,)
    assert spectrum.amplitude.shape == (n // 2 + 1, 2)
    assert_allclose(spectrum.omega[k], omega_k, rtol=1e-12)
    assert_allclose(spectrum.frequency[k], k / (n * dt), rtol=1e-12)
    assert_allclose(spectrum.amplitude[k, 0], A, rtol=1e-12)
    assert_allclose(spectrum.amplitude[0, 1], 0.75, rtol=1e-12)
    if window == "none":
        others = np.delete(spectrum.amplitude[:, 0], k)
        assert_allclose(others, 0.0, atol=1e-12 * A)
    else:  # Hann: half the amplitude in each neighbour, nothing beyond
        assert_allclose(spectrum.amplitude[[k - 1, k + 1], 0], A / 2, rtol=1e-12)
        others = np.delete(spectrum.amplitude[:, 0], [k - 1, k, k + 1])
        assert_allclose(others, 0.0, atol=1e-12 * A)


def test_nyquist_bin_is_not_doubled():
    n, dt = 64, 0.1
    t = np.arange(n) * dt
    x = 1.5 * np.cos(np.pi * t / dt)  # (-1)^j: the Nyquist bin
    assert_allclose(amplitude_spectrum(t, x).amplitude[-1], 1.5, rtol=1e-12)


@pytest.mark.parametrize("n", [512, 513])
def test_parseval(n):
    """``mean(x^2) = amp_0^2 + sum amp_k^2 / 2 (+ amp_(n/2)^2)`` without a window."""
    rng = np.random.default_rng(2)
    t = np.arange(n) * 0.02
    x = rng.normal(0.3, 1.0, size=n)
    amp = amplitude_spectrum(t, x).amplitude
    power = amp**2 / 2
    power[0] = amp[0] ** 2
    if n % 2 == 0:
        power[-1] = amp[-1] ** 2
    assert_allclose(power.sum(), np.mean(x**2), rtol=1e-12)


# A 1-DOF: m x'' + c x' + k x = f(t), from rest; omega_n = 20 rad/s, zeta = 0.05.
MASS, STIFFNESS, ZETA = 2.0, 800.0, 0.05
OMEGA_N = np.sqrt(STIFFNESS / MASS)
DAMPING = 2 * ZETA * OMEGA_N * MASS
# Decayed to exp(-zeta omega_n L) < 1e-15 of its start by the end of the record.
LENGTH = 36.0 / (ZETA * OMEGA_N)


def receptance(omega):
    return 1.0 / (STIFFNESS - MASS * omega**2 + 1j * DAMPING * omega)


def test_impulse_frf_matches_receptance():
    """An ideal impulse I at t = 0, sampled as I / dt in the first bin (so F_k = I / dt),
    and the closed-form response x = I exp(-zeta omega_n t) sin(omega_d t) / (m omega_d).
    ``dt X_k`` is the trapezoidal sum of ``g = x e^(-i omega t)`` (``x(0) = 0``), whose
    Euler-Maclaurin error is ``-(dt^2 / 12) g'(0) + (dt^4 / 720) g'''(0)``, ``g'(0) = I / m``:
    so ``H_est - H = -dt^2 / (12 m)`` within ``dt^2 |g'''(0)| / 60`` of itself (the next
    term; 1.1 times its bound is the stated tolerance), up to omega = 10 omega_n."""
    impulse, dt = 3.0, 2 * np.pi / OMEGA_N / 100
    t = np.arange(int(LENGTH / dt) + 1) * dt
    omega_d = OMEGA_N * np.sqrt(1 - ZETA**2)
    x = impulse * np.exp(-ZETA * OMEGA_N * t) * np.sin(omega_d * t) / (MASS * omega_d)
    load = np.zeros(t.size)
    load[0] = impulse / dt
    estimate = frequency_response_estimate(t, x, load)
    assert estimate.omega.size == t.size // 2 + 1  # a flat F: every bin is kept
    band = estimate.omega <= 10 * OMEGA_N
    omega, H = estimate.omega[band], estimate.H[band]
    leading = dt**2 / (12 * MASS)
    deviation = np.abs(H - receptance(omega) + leading)
    # |g'''(0)| <= (omega_n^2 (1 + 4 zeta^2) + 6 zeta omega_n omega + 3 omega^2) I / m
    third = OMEGA_N**2 * (1 + 4 * ZETA**2) + 6 * ZETA * OMEGA_N * omega + 3 * omega**2
    next_term = 1.1 * leading * dt**2 * third / 60
    assert np.all(deviation <= next_term)
    # relatively: (dt^2 / 12) |omega_n^2 - omega^2 + 2 i zeta omega_n omega|, 3 % at 10 omega_n
    relative = np.abs(H / receptance(omega) - 1)
    assert np.all(relative <= (leading + next_term) / np.abs(receptance(omega)))


def test_half_sine_pulse_frf_matches_receptance():
    """A half-sine pulse ``A sin(pi t / tau)`` on [0, tau], the response from DOP853 at
    rtol 1e-12. The load's trapezoidal sum has the Euler-Maclaurin error
    ``-(dt^2 / 12) (A pi / tau) (1 + e^(-i omega tau))`` and its transform is
    ``A (pi / tau) (1 + e^(-i omega tau)) / ((pi / tau)^2 - omega^2)``, so F reads
    ``(dt^2 / 12) ((pi / tau)^2 - omega^2)`` low, relatively, at every frequency; the
    response's sum is ``O(dt^4)`` (``x``, ``x'``, ``x''`` vanish at 0, tau is a sample).
    Hence ``H_est / H - 1 = (dt^2 / 12) ((pi / tau)^2 - omega^2)``, stated within 10 % of
    itself up to omega = 10 omega_n (below the first zero of F at 3 pi / tau)."""
    A, tau = 50.0, 0.01
    dt = tau / 40
    t = np.arange(int(LENGTH / dt) + 1) * dt
    load = np.where(t <= tau, A * np.sin(np.pi * np.minimum(t, tau) / tau), 0.0)

    def rhs(s, y, pulse):
        f = A * np.sin(np.pi * s / tau) if pulse else 0.0
        return [y[1], (f - DAMPING * y[1] - STIFFNESS * y[0]) / MASS]

    scale = A * tau / (MASS * OMEGA_N)  # the size of x after the pulse
    opts = {"method": "DOP853", "rtol": 1e-12, "atol": 1e-16 * scale * np.array([1, OMEGA_N])}
    n_pulse = 41  # samples 0..40 lie on [0, tau]
    during = solve_ivp(rhs, (0, tau), [0, 0], t_eval=t[:n_pulse], args=(True,), **opts)
    after = solve_ivp(
        rhs, (tau, t[-1]), during.y[:, -1], t_eval=t[n_pulse - 1 :], args=(False,), **opts
    )
    x = np.concatenate([during.y[0], after.y[0, 1:]])

    estimate = frequency_response_estimate(t, x, load)
    band = estimate.omega <= 10 * OMEGA_N
    omega, H = estimate.omega[band], estimate.H[band]
    predicted = (dt**2 / 12) * ((np.pi / tau) ** 2 - omega**2)
    assert_allclose(H / receptance(omega) - 1, predicted, rtol=0.1, atol=1e-9)


def test_threshold_drops_the_bins_where_the_load_vanishes():
    n, dt = 200, 0.05
    t = np.arange(n) * dt
    omega_k = 2 * np.pi * 10 / (n * dt)
    load = np.cos(omega_k * t)  # one bin only
    estimate = frequency_response_estimate(t, 3.0 * load, load)
    assert_allclose(estimate.omega, [omega_k], rtol=1e-12)
    assert_allclose(estimate.H, [3.0], rtol=1e-12)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: amplitude_spectrum([0, 0.1, 0.3], [1, 2, 3]), r"`t` must be uniform"),
        (lambda: amplitude_spectrum([0, 0.1, 0.2], [1, 2]), r"`x` must have 3 samples"),
        (lambda: amplitude_spectrum([0, 0.1, 0.2], [1, np.nan, 3]), r"`x` must be finite"),
        (lambda: amplitude_spectrum([0.0], [1.0]), r"`t` must be a 1-D array of at least 2"),
        (lambda: amplitude_spectrum([0, 1, 2], [1, 2, 3], window="flat"), r"`window` must"),
        (
            lambda: frequency_response_estimate([0, 1, 2], [1, 2, 3], [0, 0, 0]),
            r"`load` must not be zero",
        ),
        (
            lambda: frequency_response_estimate([0, 1, 2], [1, 2, 3], [1, 0, 0], threshold=1),
            r"`threshold` must be in \(0, 1\)",
        ),
    ],
)
def test_bad_input_names_the_parameter(call, match):
    with pytest.raises(ValueError, match=match):
        call()
