"""The FFT files of a run (``fft.csv``, ``fft.png``, ``frf_estimate.csv``) against exact values."""

from __future__ import annotations

import dataclasses
import io

import numpy as np
import pytest
from cli_runner import invoke
from numpy.testing import assert_allclose

from springmass.loads import Impulse, LoadSum, Pulse, Step
from springmass.output.manifest import simulation_files
from springmass.output.render import render_files
from springmass.run_fft import load_samples, run_spectra
from springmass.scenario import load_scenario
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

# A pure cosine on bin K of N samples: an undamped 1-DOF, omega_n = 2 pi K / (N dt).
N, DT, K = 1000, 0.01, 37
OMEGA_K = 2 * np.pi * K / (N * DT)


def read_csv(data: bytes) -> tuple[list[str], np.ndarray]:
    header = data.split(b"\n", 1)[0].decode().split(",")
    return header, np.loadtxt(io.BytesIO(data), delimiter=",", skiprows=1, ndmin=2)


def cosine_config(tmp_path, forcing: str = "") -> str:
    path = tmp_path / "tone.yaml"
    path.write_text(
        "name: tone\n"
        f"system: {{mass: 1.0, stiffness: {OMEGA_K**2!r}}}\n"
        f"{forcing}"
        "initial: {displacement: 0.25, velocity: 0.0}\n"
        f"simulation: {{duration: {(N - 1) * DT!r}, step: {DT}, integrator: exact}}\n"
    )
    return path


def test_fft_csv_of_a_pure_cosine_reads_its_amplitude_at_its_bin(tmp_path):
    """Free and undamped, x = 0.25 cos(omega_K t) exactly: 0.25 m at bin K, 0 elsewhere."""
    result = invoke("run", cosine_config(tmp_path), "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    header, table = read_csv((tmp_path / "out" / "tone" / "fft.csv").read_bytes())
    assert header == ["omega", "frequency_hz", "x1_amplitude"]  # free: no load column
    assert table.shape == (N // 2 + 1, 3)
    assert_allclose(table[:, 0], 2 * np.pi * np.arange(N // 2 + 1) / (N * DT), rtol=1e-12)
    assert_allclose(table[:, 1], table[:, 0] / (2 * np.pi), rtol=1e-15)
    assert_allclose(table[K, 2], 0.25, rtol=1e-10)
    assert_allclose(np.delete(table[:, 2], K), 0.0, atol=1e-10 * 0.25)


def test_fft_csv_reads_the_harmonic_load_on_its_bin(tmp_path):
    """A force 2 cos(omega_20 t) [N] sampled on the grid reads 2 N at bin 20 of
    ``f1_amplitude`` and 0 elsewhere."""
    omega_20 = 2 * np.pi * 20 / (N * DT)
    config = cosine_config(tmp_path, f"forcing: {{amplitude: 2.0, frequency: {omega_20!r}}}\n")
    result = invoke("run", config, "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    header, table = read_csv((tmp_path / "out" / "tone" / "fft.csv").read_bytes())
    assert header == ["omega", "frequency_hz", "x1_amplitude", "f1_amplitude"]
    assert_allclose(table[20, 3], 2.0, rtol=1e-12)
    assert_allclose(np.delete(table[:, 3], 20), 0.0, atol=1e-12 * 2.0)


def test_the_files_of_a_run(tmp_path):
    result = invoke("run", cosine_config(tmp_path), "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    folder = tmp_path / "out" / "tone"
    names = {p.name for p in folder.iterdir()}
    assert names == {
        "timeseries.csv",
        "summary.json",
        "displacement.png",
        "phase_portrait.png",
        "energy.png",
        "fft.csv",
        "fft.png",
        "modes.csv",
    }  # a free run is no impact test: no frf_estimate.csv
    assert (folder / "fft.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# A 1-DOF struck by a short half-sine pulse, from rest: omega_n = 20 rad/s, zeta = 0.1.
MASS, STIFFNESS, ZETA = 2.0, 800.0, 0.1
OMEGA_N = np.sqrt(STIFFNESS / MASS)
DAMPING = float(2 * ZETA * OMEGA_N * MASS)
SYSTEM = LinearSystem(np.array([[MASS]]), np.array([[DAMPING]]), np.array([[STIFFNESS]]))
# Decayed to exp(-zeta omega_n L) < 1e-15 of its size by the end of the record.
LENGTH = 36.0 / (ZETA * OMEGA_N)


def receptance(omega):
    return 1.0 / (STIFFNESS - MASS * omega**2 + 1j * DAMPING * omega)


def pulse_run(tau=0.01, dt=None, start=0.0, x0=0.0):
    dt = tau / 40 if dt is None else dt
    pulse = Pulse([50.0], tau, start=start, shape="half-sine")
    return integrate(SYSTEM, pulse, [x0], [0.0], LENGTH, dt, "exact")


def test_frf_estimate_of_a_half_sine_pulse_matches_the_receptance():
    """The load's samples ``A sin(pi t / tau)`` on [0, tau] (tau a whole number of steps)
    have the trapezoidal (Euler-Maclaurin) error ``-(dt^2 / 12)(A pi / tau)(1 + e^(-i omega
    tau))``, which is ``(dt^2 / 12)((pi / tau)^2 - omega^2)`` of F itself; the response's
    sum is ``O(dt^4)`` (``x``, ``x'``, ``x''`` vanish at 0 and are continuous at tau). So
    ``H_est / H - 1 = (dt^2 / 12)((pi / tau)^2 - omega^2)`` (5e-4 here), stated within 10 %
    of itself up to omega = 10 omega_n (below F's first zero, 3 pi / tau); the response is
    the exact integrator's, whose error (1e-10 of the motion) is far below that 10 %."""
    tau = 0.01
    ts = pulse_run(tau)
    dt = ts.step
    spectra = run_spectra(ts)
    frf = spectra.frf
    assert frf is not None and frf.dof == 0
    omega = spectra.omega[frf.keep]
    assert_allclose(frf.H_exact[:, 0], receptance(spectra.omega), rtol=1e-12)
    band = omega <= 10 * OMEGA_N
    H = frf.H[band, 0]
    predicted = (dt**2 / 12) * ((np.pi / tau) ** 2 - omega[band] ** 2)
    assert_allclose(H / receptance(omega[band]) - 1, predicted, rtol=0.1, atol=1e-9)


def test_frf_estimate_of_an_ideal_impulse_matches_the_receptance():
    """An Impulse I at t = 0 is sampled as I / dt (F_k = I / dt): the Euler-Maclaurin error
    of the response's sum, as in tests/test_fft.py, is ``H_est - H = -dt^2 / (12 m)``
    within the next term ``dt^2 |g'''(0)| / 60`` of it (1.1 times its bound)."""
    impulse, dt = 3.0, 2 * np.pi / OMEGA_N / 100
    ts = integrate(SYSTEM, Impulse([impulse]), [0.0], [0.0], LENGTH, dt, "exact")
    assert_allclose(load_samples(ts.force, ts.t, 1)[:2, 0], [impulse / dt, 0.0], rtol=1e-15)
    frf = run_spectra(ts).frf
    omega = run_spectra(ts).omega[frf.keep]
    band = omega <= 10 * OMEGA_N
    omega, H = omega[band], frf.H[band, 0]
    leading = dt**2 / (12 * MASS)
    third = OMEGA_N**2 * (1 + 4 * ZETA**2) + 6 * ZETA * OMEGA_N * omega + 3 * omega**2
    assert np.all(np.abs(H - receptance(omega) + leading) <= 1.1 * leading * dt**2 * third / 60)


def test_an_impulse_between_samples_is_split_between_them():
    t = np.arange(5) * 0.1
    samples = load_samples(Impulse([2.0, -1.0], at=0.125), t, 2)
    assert_allclose(samples[1], 0.75 * np.array([2.0, -1.0]) / 0.1, rtol=1e-12)
    assert_allclose(samples[2], 0.25 * np.array([2.0, -1.0]) / 0.1, rtol=1e-12)
    assert_allclose(samples.sum(axis=0) * 0.1, [2.0, -1.0], rtol=1e-12)  # the impulse kept
    assert_allclose(load_samples(Impulse([1.0], at=5.0), t, 1), 0.0)  # after the run: none


@pytest.mark.parametrize(
    "case",
    ["not at rest", "harmonic", "step", "two loaded DOFs", "a sum of two"],
)
def test_no_frf_without_one_broadband_load_on_one_dof_from_rest(case):
    two = LinearSystem(np.eye(2), 0.1 * np.eye(2), np.array([[2.0, -1.0], [-1.0, 2.0]]))
    pulse = Pulse([1.0], 0.05, shape="half-sine")
    runs = {
        "not at rest": lambda: (pulse_run(x0=0.01), False),
        "harmonic": lambda: (
            integrate(SYSTEM, HarmonicForce([1.0], 20.0), [0], [0], 5, 0.01),
            True,
        ),
        "step": lambda: (integrate(SYSTEM, Step([1.0]), [0], [0], 5, 0.01), True),
        "two loaded DOFs": lambda: (
            integrate(two, Pulse([1.0, 1.0], 0.05, shape="half-sine"), [0, 0], [0, 0], 5, 0.01),
            True,
        ),
        "a sum of two": lambda: (
            integrate(
                SYSTEM,
                LoadSum([pulse, Pulse([1.0], 0.05, 1.0, shape="half-sine")]),
                [0],
                [0],
                5,
                0.01,
            ),
            True,
        ),
    }
    ts, at_rest = runs[case]()
    spectra = run_spectra(ts, at_rest=at_rest)
    assert spectra is not None and spectra.frf is None
    # a sum of ONE broadband load is that load: an impact test
    single = integrate(SYSTEM, LoadSum([pulse]), [0], [0], 5, 0.01)
    assert run_spectra(single).frf is not None


def impact_scenario(tmp_path):
    path = tmp_path / "hammer.yaml"
    path.write_text(
        "name: hammer\n"
        f"system: {{mass: {MASS}, damping: {DAMPING!r}, stiffness: {STIFFNESS}}}\n"
        "initial: {displacement: 0.0, velocity: 0.0}\n"
        "simulation: {duration: 1.0, step: 0.01}\n"
    )
    return load_scenario(path)


def test_an_impact_test_writes_its_frf_estimate(tmp_path):
    """The scenario gives the title and the initial state (at rest); the run is the pulse's."""
    ts = pulse_run(tau=0.01, dt=0.001)
    files = simulation_files(impact_scenario(tmp_path), ts)
    assert {"fft.csv", "fft.png", "frf_estimate.csv"} <= set(files)
    # (the time figures of a pulse are the forcing helper's: render the spectra's files only)
    files = render_files({name: files[name] for name in ("fft.csv", "fft.png", "frf_estimate.csv")})
    header, table = read_csv(files["fft.csv"])
    assert header == ["omega", "frequency_hz", "x1_amplitude", "f1_amplitude"]
    header, table = read_csv(files["frf_estimate.csv"])
    assert header == [
        "omega",
        "frequency_hz",
        "h1_1_real",
        "h1_1_imag",
        "h1_1_exact_real",
        "h1_1_exact_imag",
    ]
    assert_allclose(table[:, 4] + 1j * table[:, 5], receptance(table[:, 0]), rtol=1e-12)
    low = table[:, 0] <= 10 * OMEGA_N
    estimate = table[low, 2] + 1j * table[low, 3]
    assert_allclose(estimate, receptance(table[low, 0]), rtol=0.02)  # (dt^2/12)(pi/tau)^2
    assert files["fft.png"][:8] == b"\x89PNG\r\n\x1a\n"


def test_an_unsolved_run_writes_no_spectrum(tmp_path):
    ts = pulse_run(tau=0.01, dt=0.001)
    x = ts.x.copy()
    x[0, -5:] = np.nan  # an adaptive solver that gave up near the end
    broken = dataclasses.replace(ts, x=x)
    assert run_spectra(broken) is None
    assert not {"fft.csv", "fft.png"} & set(simulation_files(impact_scenario(tmp_path), broken))
