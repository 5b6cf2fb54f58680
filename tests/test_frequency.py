"""Tests of springmass.frequency: steady-state response, resonances and anti-resonances."""

from __future__ import annotations

import ast
import dataclasses
import math
import re
import warnings
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import springmass.frequency as frequency
from springmass.frequency import (
    FrequencySweep,
    Resonance,
    find_resonances,
    frequency_response,
    ratio_grid,
    stiffness,
    sweep,
    tridiagonal,
)
from springmass.modal import modal_analysis
from springmass.results import sweep as results
from springmass.system import HarmonicForce, LinearSystem, chain_matrix

# The 2-DOF system of the paper.
M2 = np.diag([2.0, 3.0])
K2 = np.array([[2.0, -1.0], [-1.0, 1.0]])
C2 = np.array([[0.003, -0.001], [-0.001, 0.001]])
F2 = np.array([2.0, 1.0])


def dense_response(system: LinearSystem, force, omega) -> np.ndarray:
    """Reference: one dense ``np.linalg.solve`` per frequency, shape (k, n)."""
    return np.array(
        [np.linalg.solve(system.K - w * w * system.M + 1j * w * system.C, force) for w in omega]
    )


def assert_entries_close(x, reference, rtol, floor=1e-8):
    """Relative agreement per entry, for entries above ``floor`` times the row's largest."""
    big = np.abs(reference) > floor * np.max(np.abs(reference), axis=1, keepdims=True)
    np.testing.assert_allclose(x[big], reference[big], rtol=rtol, atol=0)


def single(zeta: float, m: float = 2.0, k: float = 50.0) -> LinearSystem:
    return LinearSystem.single(m, 2.0 * zeta * math.sqrt(k * m), k)


def wrap_degrees(deg):
    deg = np.asarray(deg, dtype=float)
    return np.where(deg >= 180.0, deg - 360.0, deg)  # [-180, 180): -180 is damping -> 0+


# --------------------------------------------------------------------------------------------
# single DOF: exact magnification factor and phase


@pytest.mark.parametrize("zeta", [0.0, 1e-3, 0.01, 0.1, 0.5, 1.0, 2.0])
def test_single_dof_magnification_and_phase(zeta):
    m, k, f = 2.0, 50.0, 3.0
    r = np.array([0.01, 0.1, 0.5, 0.9, 0.99, 1.0, 1.01, 1.5, 3.0, 10.0])
    if zeta == 0.0:
        r = r[r != 1.0]  # singular there; tested separately
    omega = r * math.sqrt(k / m)
    sw = sweep(single(zeta, m, k), [f], omega)
    expected_amp = 1.0 / np.sqrt((1.0 - r**2) ** 2 + (2.0 * zeta * r) ** 2)
    expected_phase = wrap_degrees(-np.degrees(np.arctan2(2.0 * zeta * r, 1.0 - r**2)))
    np.testing.assert_allclose(sw.amplitude[:, 0] * k / f, expected_amp, rtol=1e-12, atol=0)
    np.testing.assert_allclose(sw.phase[:, 0], expected_phase, rtol=1e-12, atol=1e-12)


def test_phase_range_and_quadrants():
    m, k = 1.0, 4.0
    omega = np.array([0.5, 2.0, 5.0])
    damped = sweep(single(0.05, m, k), [1.0], omega)
    np.testing.assert_allclose(damped.phase[1, 0], -90.0, rtol=1e-12)  # at omega_n
    assert -180.0 < damped.phase[2, 0] < -90.0 < damped.phase[0, 0] < 0.0
    undamped = sweep(single(0.0, m, k), [1.0], omega)  # exactly out of phase above omega_n
    np.testing.assert_array_equal(undamped.phase[[0, 2], 0], [0.0, -180.0])  # zeta -> 0+
    x = np.array([[-1.0 - 0.0j, -1.0 + 0.0j, 1j, -1j]])
    np.testing.assert_array_equal(results._phase_degrees(x), [[-180.0, -180.0, 90.0, -90.0]])


def test_complex_phasor_and_harmonic_force_convention():
    """``x(t) = Re(X exp(i omega t))`` solves ``M x'' + C x' + K x = a cos(omega t + phase)``."""
    system = LinearSystem(M2, C2, K2)
    load = HarmonicForce([1.5, -0.5], omega=0.8, phase=0.6)
    X = frequency_response(system, load, [load.omega])[0]
    np.testing.assert_allclose(
        X, frequency_response(system, load.amplitude * np.exp(0.6j), [0.8])[0], rtol=1e-15
    )
    t = np.linspace(0.0, 10.0, 7)
    e = np.exp(1j * load.omega * t)[:, None]
    x, v, a = (X * e).real, (1j * load.omega * X * e).real, (-(load.omega**2) * X * e).real
    residual = a @ system.M + v @ system.C + x @ system.K - load(t)
    np.testing.assert_allclose(residual, 0.0, atol=1e-12)


# --------------------------------------------------------------------------------------------
# the paper's 2-DOF system


def test_two_dof_response_equals_dense_solve():
    system = LinearSystem(M2, C2, K2)
    wn = modal_analysis(system).natural_frequencies
    omega = np.concatenate(
        [np.linspace(0.0, 2.0, 801), wn, wn * (1 + 1e-4), wn * (1 - 1e-4), [2**-0.5, 2**0.5]]
    )
    X = frequency_response(system, F2, omega)
    assert X.shape == (omega.size, 2) and X.dtype == complex
    np.testing.assert_allclose(X, dense_response(system, F2, omega), rtol=1e-12, atol=0)


def test_two_dof_resonances_near_natural_frequencies_and_exact():
    system = LinearSystem(M2, C2, K2)
    wn = modal_analysis(system).natural_frequencies
    sw = sweep(system, F2, np.linspace(0.05, 2.0, 200))
    for dof in (1, 2):
        peaks = [r for r in sw.resonances if r.dof == dof]
        for w in wn:  # one peak per mode and DOF, next to the undamped natural frequency
            (peak,) = [r for r in peaks if abs(r.omega - w) < 1e-3 * w]
            np.testing.assert_allclose(peak.omega, w, rtol=1e-4)
            np.testing.assert_allclose(peak.ratio, peak.omega / wn[0], rtol=1e-15)
            # brute force: the maximum over a very fine grid around the peak
            fine = np.linspace(peak.omega * (1 - 5e-3), peak.omega * (1 + 5e-3), 200_001)
            brute = np.max(np.abs(frequency_response(system, F2, fine)[:, dof - 1]))
            np.testing.assert_allclose(peak.amplitude, brute, rtol=1e-6)
            assert peak.amplitude >= brute * (1 - 1e-14)
            assert peak.bandwidth is not None and peak.q == peak.omega / peak.bandwidth
    # DOF 2 also has a broad maximum above its anti-resonance sqrt(2) (see the undamped test).
    extra = [r for r in sw.resonances if r.dof == 2 and r.omega > 1.5]
    assert len(extra) == 1 and extra[0].bandwidth is None  # |X| never halves before omega=2
    assert len(sw.resonances) == 5


def test_two_dof_undamped_inf_at_natural_frequencies_and_exact_antiresonances():
    system = LinearSystem(M2, np.zeros((2, 2)), K2)
    wn = modal_analysis(system).natural_frequencies
    omega = np.sort(np.concatenate([np.linspace(0.05, 2.0, 60), wn]))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        X = frequency_response(system, F2, wn)
        sw = sweep(system, F2, omega)
    assert np.all(np.isinf(X.real)) and np.all(X.imag == 0)
    assert np.all(np.isinf(sw.amplitude[np.isin(omega, wn)]))
    for dof in (1, 2):
        poles = [r for r in sw.resonances if r.dof == dof and math.isinf(r.amplitude)]
        np.testing.assert_array_equal([r.omega for r in poles], wn)
        assert all(r.bandwidth is None and r.q is None for r in poles)
    # X = adj(A) F / det(A) with A = K - w^2 M = [[2 - 2w^2, -1], [-1, 1 - 3w^2]]:
    #   adj(A) = [[1 - 3w^2, 1], [1, 2 - 2w^2]], F = [2, 1]
    #   X_1 ~ 2 (1 - 3w^2) + 1 = 3 - 6w^2          -> zero at w^2 = 1/2
    #   X_2 ~ 2 + (2 - 2w^2) = 4 - 2w^2            -> zero at w^2 = 2
    #   det = 6w^4 - 8w^2 + 1, so |X_2| = (2u - 4) / (6u^2 - 8u + 1) for u = w^2 > 2, whose
    #   maximum (d/du = 0: u^2 - 4u + 5/2 = 0) is at u = 2 + sqrt(3/2).
    notches = {r.dof: r for r in sw.antiresonances if r.amplitude < 1e-12}
    np.testing.assert_allclose(notches[1].omega, math.sqrt(0.5), rtol=1e-14)
    np.testing.assert_allclose(notches[2].omega, math.sqrt(2.0), rtol=1e-14)
    (broad,) = [r for r in sw.resonances if r.dof == 2 and math.isfinite(r.amplitude)]
    np.testing.assert_allclose(broad.omega, math.sqrt(2 + math.sqrt(1.5)), rtol=1e-7)
    u = broad.omega**2
    np.testing.assert_allclose(broad.amplitude, (2 * u - 4) / (6 * u * u - 8 * u + 1), rtol=1e-13)


def test_two_dof_damped_notch_refined_near_undamped_antiresonance():
    system = LinearSystem(M2, C2, K2)
    omega = np.linspace(0.05, 2.0, 50)
    sw = sweep(system, F2, omega)
    (notch,) = [a for a in sw.antiresonances if a.dof == 1]
    np.testing.assert_allclose(notch.omega, math.sqrt(0.5), rtol=1e-3)
    fine = np.linspace(notch.omega * 0.999, notch.omega * 1.001, 20_001)
    brute = np.min(np.abs(frequency_response(system, F2, fine)[:, 0]))
    np.testing.assert_allclose(notch.amplitude, brute, rtol=1e-6)
    assert notch.amplitude < 0.05 * np.min(sw.amplitude[:, 0])


def test_non_participating_dof_has_no_pole():
    """3 equal masses between walls, load on mass 1: mode 2 = [1, 0, -1] misses mass 2."""
    system = LinearSystem.chain([1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0])
    wn = modal_analysis(system).natural_frequencies
    omega = np.sort(np.concatenate([np.linspace(0.1, 2.5, 50), wn]))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sw = sweep(system, [1.0, 0.0, 0.0], omega)
    poles = {d: [r.omega for r in sw.resonances if r.dof == d] for d in (1, 2, 3)}
    np.testing.assert_array_equal(poles[1], wn)
    np.testing.assert_array_equal(poles[2], wn[[0, 2]])
    np.testing.assert_array_equal(poles[3], wn)
    zeros = [a.omega for a in sw.antiresonances if a.dof == 1]  # mass 2 clamped: 1 and sqrt(3)
    np.testing.assert_allclose(zeros, [1.0, math.sqrt(3.0)], rtol=1e-14)


# --------------------------------------------------------------------------------------------
# chains: the tridiagonal and banded solvers against dense LU


def damped_chain(n: int, rng=None) -> LinearSystem:
    """Chain between two walls, dashpots in the springs and to the ground.

    The ground dashpots keep the low modes damped: with springs-only dashpots (proportional
    damping) the low modes of a long chain have zeta ~ 1e-5 and any double-precision solve,
    dense or banded, is ill-conditioned to ~1e-7 there.
    """
    if rng is None:
        masses, springs = np.ones(n), np.full(n + 1, 1e4)
    else:
        masses, springs = rng.uniform(0.5, 2.0, n), rng.uniform(0.5e4, 2e4, n + 1)
    C = chain_matrix(np.full(n + 1, 0.1), n) + 0.1 * np.eye(n)
    return LinearSystem(np.diag(masses), C, chain_matrix(springs, n))


@pytest.mark.parametrize("batched", [True, False])
def test_ten_mass_chain_equals_dense(batched, monkeypatch):
    monkeypatch.setattr(tridiagonal, "_batched_thomas_is_cheaper", lambda n, k: batched)
    rng = np.random.default_rng(42)
    system = damped_chain(10, rng)
    force = rng.normal(size=10) + 1j * rng.normal(size=10)
    wn = modal_analysis(system).natural_frequencies
    omega = np.concatenate([np.linspace(0.0, 300.0, 301), wn, wn * (1 + 1e-3)])
    assert stiffness.DynamicStiffness(system, force).kind == "tridiagonal"
    X = frequency_response(system, force, omega)
    assert_entries_close(X, dense_response(system, force, omega), rtol=1e-9)


def test_thousand_mass_chain_equals_dense_including_resonances():
    n = 1000
    system = damped_chain(n)
    force = np.zeros(n)
    force[0] = 1.0
    # exact natural frequencies of the uniform fixed-fixed chain (m = 1, k = 1e4)
    wn = 200.0 * np.sin(np.array([1, 2, 3, 500, 1000]) * np.pi / (2 * (n + 1)))
    omega = np.concatenate([[0.0, 150.0, 250.0], wn[[0, 1, 3, 4]]])
    X = frequency_response(system, force, omega)
    assert_entries_close(X, dense_response(system, force, omega), rtol=1e-9)


@pytest.mark.parametrize("batched", [True, False])
def test_tridiagonal_zero_leading_pivot_needs_pivoting(batched, monkeypatch):
    """At omega = 2 the first pivot 2 - 4 * 0.5 is exactly 0 (the matrix is regular): plain
    Thomas elimination would divide by zero."""
    monkeypatch.setattr(tridiagonal, "_batched_thomas_is_cheaper", lambda n, k: batched)
    system = LinearSystem(
        np.diag([0.5, 1.0, 1.0]), np.zeros((3, 3)), [[2, -1, 0], [-1, 3, -1], [0, -1, 1]]
    )
    force = np.array([1.0, 2.0, -1.0])
    X = frequency_response(system, force, [2.0, 2.0])
    np.testing.assert_allclose(X, dense_response(system, force, [2.0, 2.0]), rtol=1e-14)


@pytest.mark.parametrize(("n", "kind"), [(5, "dense"), (80, "banded"), (12, "diagonal")])
def test_other_structures_equal_dense(n, kind):
    rng = np.random.default_rng(n)
    if kind == "diagonal":
        M, C, K = (np.diag(rng.uniform(1, 2, n)) for _ in range(3))
    else:
        p = n if kind == "dense" else 2  # pentadiagonal
        band = np.abs(np.subtract.outer(np.arange(n), np.arange(n))) <= p
        A = rng.normal(size=(n, n)) * band
        K = A @ A.T * band + n * np.eye(n)  # symmetric, diagonally dominant, banded
        M = np.eye(n) + 0.1 * np.diag(rng.uniform(size=n))
        C = 0.01 * K
    system = LinearSystem(M, C, K)
    assert stiffness.DynamicStiffness(system, np.ones(n)).kind == kind
    omega = np.linspace(0.0, 3.0 * math.sqrt(np.max(np.diag(K))), 97)
    X = frequency_response(system, np.ones(n), omega)
    assert_entries_close(X, dense_response(system, np.ones(n), omega), rtol=1e-9)


def test_singular_frequencies_are_inf_without_warnings():
    free = LinearSystem(np.eye(2), np.zeros((2, 2)), [[1.0, -1.0], [-1.0, 1.0]])  # rigid mode
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        X = frequency_response(free, [1.0, 0.0], [0.0, math.sqrt(2.0), 0.5])
        X1 = frequency_response(single(0.0), [1.0], [5.0])  # omega_n = sqrt(50 / 2)
    assert np.all(np.isinf(X[:2])) and np.all(np.isfinite(X[2]))
    assert np.isinf(X1[0, 0]) and X1[0, 0].imag == 0
    assert np.all(frequency_response(free, [0.0, 0.0], [0.0, 1.0]) == 0)


# --------------------------------------------------------------------------------------------
# peaks: half-power bandwidth, coarse grids, tuned mass damper


@pytest.mark.parametrize("zeta", [1e-3, 1e-2, 0.05])
def test_single_dof_half_power_bandwidth_and_q(zeta):
    m, k = 2.0, 50.0
    wn = math.sqrt(k / m)
    sw = sweep(single(zeta, m, k), [1.0], wn * np.linspace(0.5, 1.5, 101))
    (peak,) = sw.resonances
    # |H|^2 = 1 / ((1 - u)^2 + 4 zeta^2 u), u = r^2, peaks at u = 1 - 2 zeta^2 with
    # |H|^2 = 1 / (4 zeta^2 (1 - zeta^2)); half power: (1 - u)^2 + 4 zeta^2 u
    # = 8 zeta^2 (1 - zeta^2)  =>  u = 1 - 2 zeta^2 +/- 2 zeta sqrt(1 - zeta^2).
    s = 2 * zeta * math.sqrt(1 - zeta**2)
    bandwidth = wn * (math.sqrt(1 - 2 * zeta**2 + s) - math.sqrt(1 - 2 * zeta**2 - s))
    omega_peak = wn * math.sqrt(1 - 2 * zeta**2)
    # |X| is flat at the peak: its frequency is only defined to ~sqrt(eps) * bandwidth
    np.testing.assert_allclose(peak.omega, omega_peak, rtol=1e-8)
    np.testing.assert_allclose(peak.bandwidth, bandwidth, rtol=1e-9)
    np.testing.assert_allclose(peak.q, omega_peak / bandwidth, rtol=1e-8)
    np.testing.assert_allclose(peak.q, 1 / (2 * zeta), rtol=3 * zeta**2)  # Q = 1/(2 zeta) + O(zeta)
    np.testing.assert_allclose(peak.amplitude * k, 1 / s, rtol=1e-12)


def test_coarse_grid_resolves_light_damping():
    zeta, m, k, f = 1e-3, 2.0, 50.0, 3.0
    wn = math.sqrt(k / m)
    omega = wn * ratio_grid(0.5, 1.5, 40)
    sw = sweep(single(zeta, m, k), [f], omega)
    (peak,) = sw.resonances
    exact = f / k / (2 * zeta * math.sqrt(1 - zeta**2))
    assert np.max(sw.amplitude) < 0.1 * exact  # the grid itself misses the peak
    np.testing.assert_allclose(peak.amplitude, exact, rtol=1e-9)  # asked: 1e-3
    assert sw.antiresonances == ()


def test_tuned_mass_damper_equal_peaks():
    """Den Hartog: mu = 0.05, f = 1/(1 + mu), zeta = sqrt(3 mu / (8 (1 + mu)^3))."""
    mu, m1, k1 = 0.05, 1.0, 1.0
    tuning, zeta = 1 / (1 + mu), math.sqrt(3 * mu / (8 * (1 + mu) ** 3))
    m2 = mu * m1
    omega_a = tuning * math.sqrt(k1 / m1)
    system = LinearSystem.chain([m1, m2], [k1, m2 * omega_a**2], [0.0, 2 * zeta * m2 * omega_a])
    sw = sweep(system, [1.0, 0.0], np.linspace(0.5, 1.5, 60), reference=math.sqrt(k1 / m1))
    low, high = (r for r in sw.resonances if r.dof == 1)
    assert low.omega < 1.0 < high.omega
    np.testing.assert_allclose(low.amplitude, high.amplitude, rtol=0.01)  # equal within 1 %
    fixed_point_height = math.sqrt(1 + 2 / mu)  # |X1| k1 / F at Den Hartog's fixed points
    np.testing.assert_allclose([low.amplitude, high.amplitude], fixed_point_height, rtol=0.02)
    (notch,) = [a for a in sw.antiresonances if a.dof == 1]
    assert low.omega < notch.omega < high.omega and notch.amplitude < low.amplitude


def test_find_resonances_matches_sweep_and_reuses_response():
    system = LinearSystem(M2, C2, K2)
    omega = np.linspace(0.05, 2.0, 150)
    sw = sweep(system, F2, omega)
    res, anti = find_resonances(system, F2, omega, response=sw.response)
    assert res == sw.resonances and anti == sw.antiresonances
    assert all(isinstance(r, Resonance) for r in res)
    assert all(omega[0] < r.omega < omega[-1] for r in res + anti)  # never the end points


# --------------------------------------------------------------------------------------------
# result objects, grids and validation


def test_frequency_sweep_is_frozen_and_documented_shapes():
    omega = np.linspace(0.1, 2.0, 30)
    sw = sweep(LinearSystem(M2, C2, K2), F2, omega, reference=0.5)
    assert isinstance(sw, FrequencySweep) and sw.reference == 0.5 and sw.n_dof == 2
    np.testing.assert_allclose(sw.ratio, omega / 0.5, rtol=1e-15)
    assert sw.amplitude.shape == sw.phase.shape == sw.response.shape == (30, 2)
    with pytest.raises(dataclasses.FrozenInstanceError):
        sw.reference = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        sw.resonances[0].omega = 1.0
    with pytest.raises(ValueError, match="read-only"):
        sw.response[0, 0] = 0.0


def test_ratio_grid():
    np.testing.assert_allclose(ratio_grid(0.0, 2.0, 5), [0, 0.5, 1, 1.5, 2], rtol=0, atol=1e-15)
    np.testing.assert_allclose(ratio_grid(0.1, 10.0, 3, "log"), [0.1, 1, 10], rtol=1e-14)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"start": 0.0, "stop": 1.0, "points": 10, "spacing": "log"}, "`start` must be > 0"),
        ({"start": -1.0, "stop": 1.0, "points": 10}, "`start` must be finite and >= 0"),
        ({"start": 1.0, "stop": 1.0, "points": 10}, "`stop` must be finite and greater"),
        ({"start": 0.0, "stop": 1.0, "points": 1}, "`points` must be an integer >= 2"),
        ({"start": 0.0, "stop": 1.0, "points": 2.5}, "`points` must be an integer"),
        ({"start": 0.0, "stop": 1.0, "points": 9, "spacing": "geom"}, "`spacing` must be"),
    ],
)
def test_ratio_grid_rejects(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ratio_grid(**kwargs)


@pytest.mark.parametrize(
    ("force", "omega", "match"),
    [
        ([1.0, 2.0, 3.0], [1.0], r"`force` must have shape \(2,\)"),
        ([1.0, np.nan], [1.0], "`force` must contain only finite"),
        (["a", "b"], [1.0], "`force` must be an array of numbers"),
        ([1.0, 0.0], [1.0, -1.0], "`omega` must contain only finite values >= 0"),
        ([1.0, 0.0], [1.0, np.inf], "`omega` must contain only finite values >= 0"),
        ([1.0, 0.0], [[1.0, 2.0]], "`omega` must be a non-empty vector"),
        ([1.0, 0.0], [], "`omega` must be a non-empty vector"),
    ],
)
def test_frequency_response_rejects(force, omega, match):
    with pytest.raises(ValueError, match=match):
        frequency_response(LinearSystem(M2, C2, K2), force, omega)


def test_sweep_and_find_resonances_reject():
    system = LinearSystem(M2, C2, K2)
    with pytest.raises(TypeError, match="`system` must be a LinearSystem"):
        frequency_response((M2, C2, K2), F2, [1.0])
    with pytest.raises(ValueError, match="`omega` must be strictly increasing"):
        sweep(system, F2, [1.0, 0.5, 2.0])
    with pytest.raises(ValueError, match="`omega` must have at least 3 points"):
        sweep(system, F2, [1.0, 2.0])
    with pytest.raises(ValueError, match="`reference` must be finite and > 0"):
        sweep(system, F2, [0.5, 1.0, 2.0], reference=0.0)
    with pytest.raises(ValueError, match=r"`response` must have shape \(3, 2\)"):
        find_resonances(system, F2, [0.5, 1.0, 2.0], response=np.zeros((3, 3)))
    rigid = LinearSystem(np.eye(1), np.eye(1), np.zeros((1, 1)))
    with pytest.raises(ValueError, match="`reference` must be given"):
        sweep(rigid, [1.0], [0.5, 1.0, 2.0])


def test_core_imports_only_numpy_and_scipy():
    modules = set()
    for path in Path(frequency.__file__).parent.glob("*.py"):  # every module of the package
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                modules.update(alias.name.split(".")[0] for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                modules.add(node.module.split(".")[0])
    allowed = {"__future__", "dataclasses", "enum", "math", "operator", "numpy", "scipy"}
    assert modules <= allowed


def _soft_mount_response(w, k1, c1, k2, m1=1.0, m2=1.0):
    """X2 of wall - k1, c1 - m1 - k2 - m2 under F2 = 1, by hand without cancellation:
    X2 = (k1 + k2 - w^2 m1 + i w c1) / (k2 [(k1 - w^2 m1 + i w c1)(1 - w^2 m2 / k2) - w^2 m2])."""
    a = k1 - w**2 * m1 + 1j * w * c1
    return (a + k2) / (k2 * (a * (1.0 - w**2 * m2 / k2) - w**2 * m2))


@pytest.mark.parametrize("n", [2, 3, 10])
def test_soft_mount_under_stiff_links_is_finite_and_right(n):
    """Regression: n 1 kg masses on a 1 N/m, 0.05 N s/m mount, joined by 1e12 N/m links:
    the normwise singularity test (|X| ||A|| > |F| / (1e3 eps)) replaced every response
    above ~1 m by inf, and the sweep reported a resonance at 0.849 rad/s instead of the
    28 m peak at 0.707. The matrices carry the mount only to eps * 1e12 = 2e-4 (it is the
    last digits of K[0, 0] = 1e12 + 1), and each link's elimination rounds at that level
    again, hence a tolerance of n * 2e-3."""
    system = LinearSystem.chain(
        np.ones(n), np.r_[1.0, np.full(n - 1, 1e12)], np.r_[0.05, np.zeros(n - 1)]
    )
    force = np.zeros(n)
    force[-1] = 1.0
    w = np.array([0.3, 0.5, 0.6, 0.7, 0.7071])
    X = frequency_response(system, force, w)[:, -1]
    rigid = 1.0 / (1.0 - n * w**2 + 0.05j * w)  # the links as rigid: one n kg body
    if n == 2:
        np.testing.assert_allclose(X, _soft_mount_response(w, 1.0, 0.05, 1e12), rtol=2e-3)
    np.testing.assert_allclose(X, rigid, rtol=n * 2e-3)
    peak_w = math.sqrt(1.0 / n - 0.05**2 / (2 * n**2))  # of |1 / (1 - n w^2 + 0.05 i w)|
    sw = sweep(system, force, np.linspace(0.05, 1.5, 300) / math.sqrt(n / 2))
    peaks = [r for r in sw.resonances if r.dof == n]
    assert len(peaks) == 1
    np.testing.assert_allclose(peaks[0].omega, peak_w, rtol=n * 2e-3)
    np.testing.assert_allclose(
        peaks[0].amplitude, abs(1.0 / (1.0 - n * peak_w**2 + 0.05j * peak_w)), rtol=n * 2e-3
    )


def test_undamped_poles_stay_inf_with_stiff_links():
    """The pole-confirmed test still makes an undamped natural frequency inf."""
    system = LinearSystem.chain(np.ones(3), [1.0, 1e12, 1e12])
    wn = modal_analysis(system).natural_frequencies
    X = frequency_response(system, [0.0, 0.0, 1.0], wn)
    assert np.all(np.isinf(X.real))


def test_no_finite_peak_is_reported_in_the_rounding_beside_a_pole():
    """Regression: undamped, with a 1 N/m mount under 1e12 N/m links, responses within
    ~1e-4 of the soft pole are rounding; the sweep reported a finite 'resonance' (1287 m)
    3e-5 rad/s below the pole, where the driving-point response only rises to it."""
    n = 10
    system = LinearSystem.chain(np.ones(n), np.r_[1.0, np.full(n - 1, 1e12)])
    force = np.zeros(n)
    force[-1] = 1.0
    sw = sweep(system, force, np.linspace(0.05, 1.0, 200))
    peaks = [r for r in sw.resonances if r.dof == n]
    assert len(peaks) == 1 and math.isinf(peaks[0].amplitude)
    np.testing.assert_allclose(peaks[0].omega, math.sqrt(1.0 / n), rtol=1e-10)


# --------------------------------------------------------------------------------------------
# digits: an exact rational solve as the reference (Issue 9, item 10)


def exact_response(system: LinearSystem, force, omega: float) -> np.ndarray:
    """``(K - omega^2 M + i omega C)^-1 F`` in exact rational arithmetic on the system's own
    floats (Gaussian elimination over Q(i) with ``fractions.Fraction``), rounded at the end."""
    w = Fraction(omega)

    def entry(i, j):
        return (
            Fraction(system.K[i, j]) - w * w * Fraction(system.M[i, j]),
            w * Fraction(system.C[i, j]),
        )

    return _exact_solve(system.n_dof, entry, force)


def exact_chain_response(masses, springs, dampers, force, omega: float) -> np.ndarray:
    """As :func:`exact_response` for the chain of these (float) elements, assembled exactly:
    ``A[i, i] = s_i + s_{i+1} - omega^2 m_i`` with ``s_e = k_e + i omega c_e`` in Q(i), not
    the rounded ``K[i, i]`` of the float matrix."""
    n, w = len(masses), Fraction(omega)
    s = [(Fraction(k), w * Fraction(c)) for k, c in zip(springs, dampers)] + [(0, 0)]

    def entry(i, j):
        if i == j:
            a, b = s[i], s[i + 1]
            return a[0] + b[0] - w * w * Fraction(masses[i]), a[1] + b[1]
        if abs(i - j) == 1:
            a = s[max(i, j)]
            return -a[0], -a[1]
        return Fraction(0), Fraction(0)

    return _exact_solve(n, entry, force)


def _exact_solve(n: int, entry, force) -> np.ndarray:
    def mul(x, y):
        return x[0] * y[0] - x[1] * y[1], x[0] * y[1] + x[1] * y[0]

    def div(x, y):
        norm = y[0] * y[0] + y[1] * y[1]
        return (x[0] * y[0] + x[1] * y[1]) / norm, (x[1] * y[0] - x[0] * y[1]) / norm

    f = np.asarray(force, dtype=complex)
    rows = [
        [entry(i, j) for j in range(n)] + [(Fraction(f[i].real), Fraction(f[i].imag))]
        for i in range(n)
    ]
    for c in range(n):
        p = next(r for r in range(c, n) if rows[r][c] != (0, 0))
        rows[c], rows[p] = rows[p], rows[c]
        for r in range(c + 1, n):
            factor = div(rows[r][c], rows[c][c])
            rows[r] = [
                (a[0] - b[0], a[1] - b[1])
                for a, b in zip(rows[r], (mul(factor, x) for x in rows[c]))
            ]
    x = [None] * n
    for i in range(n - 1, -1, -1):
        s = rows[i][n]
        for j in range(i + 1, n):
            t = mul(rows[i][j], x[j])
            s = (s[0] - t[0], s[1] - t[1])
        x[i] = div(s, rows[i][i])
    return np.array([complex(float(re), float(im)) for re, im in x])


@pytest.mark.parametrize("n", [2, 3, 4])
@pytest.mark.parametrize(("mount", "link"), [(1.0, 1e12), (1e12, 1.0), (0.7, 3.3e11)])
@pytest.mark.parametrize("loaded", [0, -1])
@pytest.mark.parametrize("damper", [0.0, 0.05])
def test_stiff_soft_chains_match_an_exact_rational_solve(n, mount, link, loaded, damper):
    """Regression: 1 kg masses on a 1 N/m mount with 1e12 N/m links under 1 N deflect
    exactly 1 m at omega = 0; the sweep gave 1.0000221 (2 masses) and 0.9999111 (3), and
    ~1e-4 wrong at half the first natural frequency (4/3 for the rigid chain): it divided
    the system by max|K| = 1e12 + 1, not a power of two, solved 2 DOF by Cramer's rule
    (a d - b^2 cancels terms of 1e24), and formed K - omega^2 M in floating point, which
    rounds the mount's digits out of 1e12 + 1 - omega^2. At omega = 0 and at half the
    first natural frequency both the sweep and ``frequency_response`` agree with the exact
    solve of the chain's own springs (0.7 + 3.3e11 is not a double) to 1e-9."""
    springs, dampers = np.r_[mount, np.full(n - 1, link)], np.r_[damper, np.zeros(n - 1)]
    system = LinearSystem.chain(np.ones(n), springs, dampers)
    force = np.zeros(n)
    force[loaded] = 1.0
    half = 0.5 * modal_analysis(system).natural_frequencies[0]
    for omega, grid in ((0.0, [0.0, 1.0, 2.0]), (half, [0.0, half, 2.0 * half])):
        expected = exact_chain_response(np.ones(n), springs, dampers, force, omega)
        i = grid.index(omega)
        np.testing.assert_allclose(sweep(system, force, grid).response[i], expected, rtol=1e-9)
        np.testing.assert_allclose(frequency_response(system, force, omega)[0], expected, rtol=1e-9)
    if (mount, link, loaded, damper) == (1.0, 1e12, 0, 0.0):
        np.testing.assert_allclose(
            sweep(system, force, [0.0, 1.0, 2.0]).response[0], 1.0, rtol=1e-9
        )
        rigid = 1.0 / (1.0 - n * half**2)  # the links as rigid: 4/3, to ~1e-12
        np.testing.assert_allclose(frequency_response(system, force, half)[0], rigid, rtol=1e-9)


@pytest.mark.parametrize("n", [2, 3, 5, 8])
def test_random_well_conditioned_systems_match_an_exact_rational_solve(n):
    """Damped, dense, complex load, arbitrary frequencies: within 1e-9 of the exact solve."""
    rng = np.random.default_rng(n)
    a, b, c = (rng.normal(size=(n, n)) for _ in range(3))
    system = LinearSystem(b @ b.T / n + np.eye(n), 0.1 * c @ c.T, a @ a.T + n * np.eye(n))
    force = rng.normal(size=n) + 1j * rng.normal(size=n)
    omega = np.sort(rng.uniform(0.1, 3.0, size=6))
    response = sweep(system, force, omega).response
    for w, x in zip(omega, response):
        np.testing.assert_allclose(x, exact_response(system, force, w), rtol=1e-9)


def _assert_chain_matches_exact(masses, springs, dampers, force, omega):
    """The sweep (on the power-of-two scaled chain) and ``frequency_response`` against the
    exact solve of the chain's own elements, at each ``omega`` (increasing, >= 3)."""
    system = LinearSystem.chain(masses, springs, dampers)
    dampers = np.zeros(len(springs)) if dampers is None else dampers
    swept = sweep(system, force, omega).response
    direct = frequency_response(system, force, omega)
    for w, x, y in zip(omega, swept, direct):
        expected = exact_chain_response(masses, springs, dampers, force, w)
        np.testing.assert_allclose(x, expected, rtol=1e-9, err_msg=f"sweep, omega = {w}")
        np.testing.assert_allclose(y, expected, rtol=1e-9, err_msg=f"response, omega = {w}")


@pytest.mark.parametrize(
    ("springs", "force", "omega"),
    [
        ([0.1, 1e12], [0.0, 1.0], [0.0, 0.025, 0.05, 0.075, 0.1]),
        ([0.1, 1e12, 1e12], [0.0, 0.0, 1.0], [0.0, 0.025, 0.05, 0.075, 0.1]),
        ([1e-6, 1e6], [1.0, 0.0], [0.0, 7e-4, 1e-3]),
        ([1e-6, 1e12], [0.0, 1.0], [0.0, 1e-4, 6e-4]),  # K[0, 0] = 1e12: K is singular
        ([1.0, 3.0, 1e6], [1.0, 0.0], [1.0, 2.0, 3.0]),  # pivot 1 + 3 - 2^2 = 0 at 2
        ([1.0, 3.0, 1e6], [1.0, 0.0, 0.0], [1.0, 2.0, 3.0]),
    ],
)
def test_chain_springs_that_do_not_add_exactly_match_an_exact_solve(springs, force, omega):
    """Regression: with springs [0.1, 1e12] the sweep gave X = 10.0024 at omega = 0 (exact
    10): K[0, 0] = 0.1 + 1e12 is rounded to the ulp of 1e12 (1.2e-4) when the matrix is
    assembled, and refinement computed its residual from that K. With 1e-6 beside 1e12,
    K[0, 0] = 1e12 exactly: K is singular, its modes have a rigid-body mode and omega = 0
    was a pole (inf). A chain is well conditioned in its springs: it is now solved, and its
    residual computed, from its elements."""
    _assert_chain_matches_exact(np.ones(len(force)), springs, None, force, omega)


def exact_chain_frequencies(masses, springs) -> np.ndarray:
    """Undamped natural frequencies [rad/s] of the chain of these float elements, to ~1e-15:
    bisection on Sylvester's inertia of the exact ``K - lambda M`` (its negative pivots,
    in rational arithmetic, count the eigenvalues below ``lambda``)."""
    n = len(masses)
    k = [Fraction(v) for v in springs] + [Fraction(0)]

    def below(lam: float) -> int:
        lam, count, pivot = Fraction(lam), 0, None
        for i in range(n):
            a = k[i] + k[i + 1] - lam * Fraction(masses[i])
            pivot = a if pivot is None else a - k[i] ** 2 / pivot
            if pivot == 0:  # a zero pivot: lambda is an eigenvalue of the leading block
                pivot = Fraction(1, 10**400)
            count += pivot < 0
        return count

    bound = 4.0 * max(springs) / min(masses) * 2  # Gershgorin
    out = []
    for j in range(n):
        lo, hi = 0.0, bound
        while hi - lo > 1e-15 * hi:
            mid = math.sqrt(lo * hi) if lo > 0 and hi / lo > 4 else 0.5 * (lo + hi)
            lo, hi = (lo, mid) if below(mid) > j else (mid, hi)
        out.append(math.sqrt(hi))
    return np.array(out)


@pytest.mark.parametrize("seed", range(16))
def test_random_stiff_soft_chains_match_an_exact_solve_of_their_springs(seed):
    """Springs log-uniform over 1e-6..1e12, masses over 0.1..10 kg, with or without dashpots
    and a right wall, at omega = 0, between the modes and 1e-3 beside each (exact) natural
    frequency (seeds 5 and 13 have neighbours 1e17 and 1e16 apart)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 6))
    masses = 10.0 ** rng.uniform(-1, 1, n)
    springs = 10.0 ** rng.uniform(-6, 12, n + int(rng.integers(0, 2)))
    dampers = None
    if seed % 2:  # zeta ~ 1e-3..1e-1 of each spring with a unit mass
        dampers = 2.0 * np.sqrt(springs) * 10.0 ** rng.uniform(-3, -1, springs.size)
    force = rng.normal(size=n) + 1j * rng.normal(size=n) * (seed % 3 == 0)
    wn = exact_chain_frequencies(masses, springs)
    omega = np.unique(np.r_[0.0, wn * (1.0 - 1e-3), wn * (1.0 + 1e-3), np.sqrt(wn[:-1] * wn[1:])])
    _assert_chain_matches_exact(masses, springs, dampers, force, omega)


# --------------------------------------------------------------------------------------------
# antiresonances are the zeros of the undamped response (Issue 9, item 12)


@pytest.mark.parametrize("damped", [True, False])
def test_two_dof_antiresonances_are_the_two_zeros_and_nothing_else(damped):
    """Regression: every local minimum was an antiresonance; the paper's damped system had a
    third one, DOF 2 at ratio 2.36 (1.53 m), a valley with no zero, and its undamped twin a
    dip that does not cross zero. By hand (see the undamped test above) X_1 ~ 3 - 6 w^2 and
    X_2 ~ 4 - 2 w^2: exactly two zeros, w = sqrt(1/2) (DOF 1) and sqrt(2) (DOF 2)."""
    system = LinearSystem(M2, C2 if damped else np.zeros((2, 2)), K2)
    reference = modal_analysis(system).natural_frequencies[0]
    sw = sweep(system, F2, reference * np.linspace(0.05, 4.0, 2000))
    assert [a.dof for a in sw.antiresonances] == [1, 2]
    zeros = np.array([math.sqrt(0.5), math.sqrt(2.0)])
    found = np.array([a.omega for a in sw.antiresonances])
    np.testing.assert_allclose(found, zeros, rtol=2e-3 if damped else 1e-14)
    for a in sw.antiresonances:
        if not damped:
            assert a.amplitude == 0.0  # a true zero
            continue
        fine = np.linspace(a.omega * (1 - 1e-3), a.omega * (1 + 1e-3), 20_001)
        brute = np.min(np.abs(frequency_response(system, F2, fine)[:, a.dof - 1]))
        np.testing.assert_allclose(a.amplitude, brute, rtol=1e-6)


def test_absorber_has_one_antiresonance_at_its_tuning():
    """The undamped absorber (0.1 kg on 0.1 N/m) under the main mass (1 kg on 1 N/m): X_1 ~
    0.1 - 0.1 w^2, one zero at w = 1; X_2 ~ 0.1, none."""
    system = LinearSystem.chain([1.0, 0.1], [1.0, 0.1])
    sw = sweep(system, [1.0, 0.0], np.linspace(0.5, 1.5, 1000), reference=1.0)
    assert [(a.dof, a.amplitude) for a in sw.antiresonances] == [(1, 0.0)]
    np.testing.assert_allclose(sw.antiresonances[0].omega, 1.0, rtol=1e-14)


def test_a_sweep_ending_on_a_natural_frequency_keeps_its_zero_and_its_pole():
    """Regression: K = [[2, -1], [-1, 2]], M = I, 3 points ending on omega_2 = sqrt(3): the
    antiresonance at sqrt(2) (X_1 ~ 2 - w^2, F = e_1) was lost, and the infinite end point
    was no resonance. Poles at 1 and sqrt(3) for both DOFs; X_2 ~ 1 has no zero."""
    system = LinearSystem(np.eye(2), np.zeros((2, 2)), np.array([[2.0, -1.0], [-1.0, 2.0]]))
    sw = sweep(system, [1.0, 0.0], np.linspace(0.0, 1.7320508075688772, 3))
    assert [(a.dof, a.amplitude) for a in sw.antiresonances] == [(1, 0.0)]
    np.testing.assert_allclose(sw.antiresonances[0].omega, math.sqrt(2.0), rtol=1e-14)
    poles = [(r.dof, r.omega) for r in sw.resonances if math.isinf(r.amplitude)]
    assert [d for d, _ in poles] == [1, 1, 2, 2]
    np.testing.assert_allclose([w for _, w in poles], [1.0, math.sqrt(3.0)] * 2, rtol=1e-14)


def test_a_zero_on_a_pole_cancels():
    """3 equal masses between walls, F = e_1: X_2 ~ (2 - w^2) vanishes at omega_2 = sqrt(2),
    where mode 2 = [1, 0, -1] misses mass 2: the zero cancels the pole, neither is reported;
    X_3 ~ 1 has no zero; X_1 has the zeros 1 and sqrt(3) of the clamped sub-chain."""
    system = LinearSystem.chain([1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0])
    for C in (np.zeros((3, 3)), 1e-3 * system.K):
        sw = sweep(LinearSystem(system.M, C, system.K), [1.0, 0.0, 0.0], np.linspace(0.1, 2.5, 300))
        assert [a.dof for a in sw.antiresonances] == [1, 1]
        np.testing.assert_allclose(
            [a.omega for a in sw.antiresonances], [1.0, math.sqrt(3.0)], rtol=1e-3
        )


@pytest.mark.parametrize("damper", [0.0, 1e-3])
def test_a_double_zero_on_a_simple_pole_leaves_a_zero(damper):
    """Regression (multiplicities): 3 equal masses between walls, F = e_2: X_2 = cof_22 / det
    = (2 - w^2)^2 / ((2 - w^2)((2 - w^2)^2 - 2)) = (2 - w^2) / ((2 - w^2)^2 - 2). A double
    zero meets the simple pole w^2 = 2: a simple zero is left at sqrt(2) (no pole of DOF 2
    there), and it was missed, with or without dampers beside the springs."""
    chain = LinearSystem.chain([1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0])
    system = LinearSystem(chain.M, damper * chain.K, chain.K)
    sw = sweep(system, [0.0, 1.0, 0.0], np.linspace(0.1, 2.5, 97))
    assert [a.dof for a in sw.antiresonances] == [2]
    (a,) = sw.antiresonances
    assert not [r for r in sw.resonances if r.dof == 2 and abs(r.omega - math.sqrt(2)) < 0.1]
    if damper == 0.0:
        assert a.omega == pytest.approx(math.sqrt(2.0), rel=1e-14)
        assert a.amplitude == 0.0
        return
    fine = np.linspace(math.sqrt(2.0) * (1 - 1e-3), math.sqrt(2.0) * (1 + 1e-3), 20_001)
    x2 = np.abs(frequency_response(system, [0.0, 1.0, 0.0], fine)[:, 1])
    assert a.omega == pytest.approx(fine[np.argmin(x2)], rel=1e-6)
    np.testing.assert_allclose(a.amplitude, x2.min(), rtol=1e-6)


def test_a_simple_zero_on_a_double_pole_is_a_pole():
    """Regression (multiplicities): M = K = I, F = e_1: X_1 = (1 - w^2) / (1 - w^2)^2 =
    1 / (1 - w^2). The simple zero of the numerator meets the double pole at 1: what is left
    is a simple pole (a resonance, inf), and no antiresonance (one of amplitude 0 was
    reported at 1)."""
    system = LinearSystem(np.eye(2), np.zeros((2, 2)), np.eye(2))
    sw = sweep(system, [1.0, 0.0], np.linspace(0.1, 2.0, 20))
    assert sw.antiresonances == ()
    assert [(r.dof, r.omega, r.amplitude) for r in sw.resonances] == [(1, 1.0, math.inf)]


def test_undamped_phase_crosses_a_pole_downwards():
    """Regression (Issue 9, item 13): 1 DOF, m = k = 1, F = -1, ratios 0 .. 3 (7 points):
    X = -1 / (1 - w^2) is -1 below the pole and positive above it. The undamped unwrapped
    phase was -180, nan, 0 (flipped back up); light damping gives -180, -270, -359.8, and
    its limit zeta -> 0+ is -180 below and -360 above (nan at the pole: no phase there)."""
    system = LinearSystem(np.eye(1), np.zeros((1, 1)), np.eye(1))
    sw = sweep(system, [-1.0], np.linspace(0.0, 3.0, 7))
    expected = [-180.0, -180.0, np.nan, -360.0, -360.0, -360.0, -360.0]
    np.testing.assert_array_equal(sw.phase_unwrapped[:, 0], expected)
    damped = sweep(LinearSystem(np.eye(1), 1e-9 * np.eye(1), np.eye(1)), [-1.0], sw.omega)
    away = np.abs(sw.omega - 1.0) > 0.1
    np.testing.assert_allclose(
        damped.phase_unwrapped[away, 0], sw.phase_unwrapped[away, 0], rtol=0, atol=1e-6
    )


def test_undamped_phase_rises_across_a_zero_left_on_a_pole():
    """3 equal masses, F = e_2 (the double zero on a simple pole above): X_2 = (2 - w^2) /
    ((2 - w^2)^2 - 2) has poles at 2 -/+ sqrt(2) and a zero at 2 (in w^2). The limit phase:
    0, -180 after the first pole, -180 + 180 = 0 after the zero, -180 after the last pole."""
    chain = LinearSystem.chain([1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0])
    w = np.linspace(0.1, 2.5, 97)
    sw = sweep(chain, [0.0, 1.0, 0.0], w)
    w2 = w**2
    expected = np.select(
        [w2 < 2 - math.sqrt(2), w2 < 2, w2 < 2 + math.sqrt(2)], [0.0, -180.0, 0.0], -180.0
    )
    np.testing.assert_array_equal(sw.phase_unwrapped[:, 1], expected)


# -- sweep.dofs: the DOFs searched ----------------------------------------------------------


def _long_chain(n=25):
    return LinearSystem.chain(np.ones(n), np.full(n + 1, 100.0), np.full(n + 1, 0.05))


def test_default_dofs_are_every_dof_up_to_20_then_the_loaded_ones():
    omega = np.linspace(0.5, 21.0, 300)
    small = sweep(_long_chain(20), np.r_[1.0, np.zeros(19)], omega)
    assert small.dofs == tuple(range(1, 21))
    force = np.zeros(25)
    force[[4, 9]] = 1.0
    big = sweep(_long_chain(), force, omega)
    assert big.dofs == (5, 10)
    assert {r.dof for r in big.resonances} == {5, 10}
    assert {a.dof for a in big.antiresonances} <= {5, 10}
    assert big.response.shape == (300, 25)  # the response itself is whole


def test_searched_dofs_get_the_peaks_of_a_search_of_every_dof():
    system, force = _long_chain(), np.r_[1.0, np.zeros(24)]
    omega = np.linspace(0.5, 21.0, 300)
    every = sweep(system, force, omega, dofs="all")
    some = sweep(system, force, omega, dofs=[7, 1])
    assert every.dofs == tuple(range(1, 26)) and some.dofs == (1, 7)
    for dof in (1, 7):
        mine = [r for r in some.resonances if r.dof == dof]
        theirs = [r for r in every.resonances if r.dof == dof]
        assert len(mine) == len(theirs) > 0
        for a, b in zip(mine, theirs):
            assert a.omega == pytest.approx(b.omega, rel=1e-9)
            assert a.amplitude == pytest.approx(b.amplitude, rel=1e-9)
        notches = [a.omega for a in some.antiresonances if a.dof == dof]
        expected = [a.omega for a in every.antiresonances if a.dof == dof]
        np.testing.assert_allclose(notches, expected, rtol=1e-9)
    assert len(some.mode_resonances) == len(every.mode_resonances) == 25


@pytest.mark.parametrize(
    ("dofs", "message"),
    [
        ([0], "`dofs` must be DOF numbers from 1 to 3; got 0"),
        ([4], "`dofs` must be DOF numbers from 1 to 3; got 4"),
        ([], "`dofs` must name at least one DOF"),
        ("some", "`dofs` must be 'all' or a list of DOF numbers"),
        ([1.5], "`dofs` must be a list of whole DOF numbers from 1"),
    ],
)
def test_bad_dofs_are_refused(dofs, message):
    system = _long_chain(3)
    with pytest.raises(ValueError, match=re.escape(message)):
        sweep(system, [1.0, 0.0, 0.0], np.linspace(0.5, 20.0, 10), dofs=dofs)
