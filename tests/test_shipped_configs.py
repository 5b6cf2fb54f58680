"""Every shipped scenario loads, runs every analysis it declares, and writes its files."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

import springmass
from springmass.app import batch
from springmass.scenario import load_scenario

CONFIGS = Path(__file__).parent.parent / "configs"


@pytest.mark.parametrize("path", sorted(CONFIGS.glob("*.yaml")), ids=lambda p: p.stem)
def test_shipped_configs_load(path):
    scenario = load_scenario(path)
    assert scenario.name == path.stem
    assert scenario.title


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    return batch.run([CONFIGS], tmp_path_factory.mktemp("configs"), jobs=2)


@pytest.mark.parametrize("path", sorted(CONFIGS.glob("*.yaml")), ids=lambda p: p.stem)
def test_shipped_scenario_writes_its_files(report, path):
    scenario = load_scenario(path)
    (outcome,) = [o for o in report.outcomes if o.name == scenario.name]
    assert outcome.error is None, outcome.error
    names = {p.name for p in outcome.files}
    assert {"summary.json", "modes.csv"} <= names
    if scenario.simulation is not None:  # a large model's modal run: its output DOFs only
        whole = set() if scenario.case.sparse else {"phase_portrait.png", "energy.png"}
        assert {"timeseries.csv", "displacement.png", *whole} <= names
    if scenario.sweep is not None:  # a nonlinear sweep has no phase figure
        phase = set() if scenario.nonlinear is not None else {"sweep_phase.png"}
        assert {"sweep.csv", "sweep_amplitude.png", *phase} <= names
    if scenario.study is not None:
        assert any(n.startswith("study_") and n.endswith(".png") for n in names)
    for file in outcome.files:
        data = file.read_bytes()
        assert data, file
        if file.suffix == ".png":
            assert data[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((report.out / scenario.name / "summary.json").read_text())
    assert summary["name"] == scenario.name and summary["title"] == scenario.title
    assert summary["natural_frequencies"] == sorted(summary["natural_frequencies"])


def test_shipped_runs_carry_no_warnings(report):
    # the shipped scenarios are examples to copy: none should need a warning
    assert {o.name: o.warnings for o in report.outcomes if o.warnings} == {}


def test_ueda_chaos_section_is_a_cloud(report):
    # Ueda's x'' + 0.05 x' + x^3 = 7.5 cos t: no two of its 150 section points alike
    summary = json.loads((report.out / "ueda-chaos" / "summary.json").read_text())
    section = summary["poincare"]
    assert section["points"] == 150 and section["distinct_points_reference"] == [150]
    rows = (report.out / "ueda-chaos" / "poincare.csv").read_text().splitlines()
    assert len(rows) == 151 and rows[1].startswith("51,")


def test_every_file_written_is_one_stale_removal_knows(report):
    """manifest.ANALYSIS_FILES lists what may be removed as stale: every file an analysis
    writes must be in it, or an edited scenario would leave that file behind."""
    from springmass.output.manifest import ANALYSIS_FILES

    known = {name for names in ANALYSIS_FILES.values() for name in names} | {"summary.json"}
    written = {p.name for o in report.outcomes for p in o.files}
    assert written <= known, written - known


# ---------------------------------------------------------------- each demo shows its title
# (Issue 9, item 15.) Each shipped demo's claim is checked through the library: the shipped
# file is loaded and its own analysis run; the references are derived by hand in the tests.


def _shipped(name: str):
    return load_scenario(CONFIGS / f"{name}.yaml")


def test_absorber_holds_the_main_mass_still():
    """Started in the undamped absorber's steady state, x_1 = 0 and x_2 = -(F / k_a) cos(w t)
    solve the equations exactly: the main mass never moves (it swung at +-3 m when started
    from rest, the free vibration at 0.854 and 1.171 rad/s never dying out)."""

    scenario = _shipped("absorber")
    system = scenario.system_model()
    force = scenario.force_model(system)
    k_a = -system.K[0, 1]
    m_a = system.M[1, 1]
    F = force.amplitude[0]
    np.testing.assert_allclose(k_a / m_a, force.omega**2, rtol=1e-15)  # tuned to the forcing
    ts = springmass.simulate(scenario)
    X2 = F / k_a  # 10 m
    # x_1 is 0 exactly; the bound allows rounding, 1e-11 of the absorber's amplitude
    assert np.max(np.abs(ts.x[0, :, 0])) < 1e-11 * X2
    np.testing.assert_allclose(ts.x[0, :, 1], -X2 * np.cos(force.omega * ts.t), atol=1e-11 * X2)
    # the sweep's notch of the main mass is at the tuning frequency
    sweep = springmass.sweep(scenario)
    notches = [a.omega for a in sweep.antiresonances if a.dof == 1]
    assert np.min(np.abs(np.array(notches) - force.omega)) < 1e-6 * force.omega, notches


def return_time(t: np.ndarray, x: np.ndarray, fraction: float = 0.01) -> float:
    """First output time after which ``|x|`` stays below ``fraction`` of ``|x[0]|`` [s]."""
    above = np.flatnonzero(np.abs(x) >= fraction * abs(x[0]))
    assert above[-1] + 1 < t.size, "the run ends before x returns to rest"
    return float(t[above[-1] + 1])


FREE_DECAYS = ("critically-damped", "overdamped", "underdamped")


@pytest.fixture(scope="module")
def free_decays():
    """The shipped free-decay demos, simulated: ``{name: (scenario, time series)}``."""
    return {name: (s, springmass.simulate(s)) for name in FREE_DECAYS for s in [_shipped(name)]}


def test_critical_damping_returns_to_rest_fastest(free_decays):
    """Critical damping (zeta = 1) returns before the overdamped zeta = 1.25 and the
    underdamped zeta = 0.0995 (it came after the overdamped demo when that one had
    omega_n = sqrt(2), inverting the lesson)."""
    times = {name: return_time(ts.t, ts.x[0, :, 0]) for name, (_, ts) in free_decays.items()}
    assert times["critically-damped"] < times["overdamped"] < times["underdamped"], times
    # underdamped: e^(-0.1 t) (cos t + 0.1 sin t) overshoots, and its envelope
    # sqrt(1.01) e^(-0.1 t) falls below 1% at ln(100 sqrt(1.01)) / 0.1 = 46.1 s
    assert times["underdamped"] <= np.log(100 * np.sqrt(1.01)) / 0.1
    assert np.min(free_decays["underdamped"][1].x[0, :, 0]) < -0.5


def test_free_decays_share_mass_stiffness_and_start(free_decays):
    """The comparison is fair: one mass, one stiffness (omega_n = 1 rad/s; the underdamped
    demo's sqrt(1.01) is within 0.5%) and one start, x = 1 m at rest."""
    systems = {name: s.system_model() for name, (s, _) in free_decays.items()}
    for name in ("overdamped", "underdamped"):
        np.testing.assert_array_equal(systems[name].M, systems["critically-damped"].M)
    np.testing.assert_array_equal(systems["overdamped"].K, systems["critically-damped"].K)
    omega_n = {name: ts.modes.natural_frequencies[0] for name, (_, ts) in free_decays.items()}
    np.testing.assert_allclose(omega_n["critically-damped"], 1.0, rtol=1e-15)
    np.testing.assert_allclose(omega_n["underdamped"], 1.0, rtol=5e-3)
    for name, (scenario, _) in free_decays.items():
        x0, v0 = scenario.initial_arrays(systems[name])
        np.testing.assert_array_equal(x0, [[1.0]])
        np.testing.assert_array_equal(v0, [[0.0]])


@pytest.mark.parametrize(
    ("name", "closed"),
    [
        ("critically-damped", lambda t: (1 + t) * np.exp(-t)),
        ("overdamped", lambda t: (4 * np.exp(-t / 2) - np.exp(-2 * t)) / 3),
    ],
)
def test_non_oscillating_decays_follow_their_titles(free_decays, name, closed):
    """x follows the closed form of the title (1e-8 m: rk4 at 0.01 s), never overshoots,
    and, falling monotonically, returns at the root of x(t) = 0.01 m within one step."""
    _, ts = free_decays[name]
    x = ts.x[0, :, 0]
    np.testing.assert_allclose(x, closed(ts.t), rtol=0, atol=1e-8)
    assert np.min(x) > 0
    root = brentq(lambda t: closed(t) - 0.01, 0.0, 50.0, xtol=1e-12)
    assert root <= return_time(ts.t, x) <= root + ts.step * (1 + 1e-9), root


def test_tuned_mass_damper_has_two_equal_peaks():
    """Den Hartog's optimum gives the main mass two equal peaks (they were 0.6% apart with
    the damping ratio taken relative to the absorber's own frequency), both near the fixed
    points' height sqrt(1 + 2 / mu) F / k."""
    scenario = _shipped("tuned-mass-damper")
    system = scenario.system_model()
    m, m_a = system.M[0, 0], system.M[1, 1]
    k_a = -system.K[0, 1]
    k = system.K[0, 0] - k_a
    mu = m_a / m
    sweep = springmass.sweep(scenario)
    F = scenario.force_amplitude(system)[0]
    peaks = [r.amplitude * k / F for r in sweep.resonances if r.dof == 1]
    assert len(peaks) == 2, sweep.resonances
    assert abs(peaks[0] - peaks[1]) < 5e-3 * max(peaks), peaks
    np.testing.assert_allclose(peaks, np.sqrt(1 + 2 / mu), rtol=5e-3)


def test_tuned_mass_damper_is_den_hartogs_optimum():
    """k_a = m_a (Omega_n / (1 + mu))^2 and c_a = 2 m_a Omega_n zeta with
    zeta = sqrt(3 mu / (8 (1 + mu)^3)), Omega_n = sqrt(k / m) the MAIN system's frequency."""
    system = _shipped("tuned-mass-damper").system_model()
    m, m_a = system.M[0, 0], system.M[1, 1]
    k_a, c_a = -system.K[0, 1], -system.C[0, 1]
    k = system.K[0, 0] - k_a
    assert system.C[0, 0] - c_a == 0.0  # the main mass has no damper of its own
    mu = m_a / m
    omega_n = np.sqrt(k / m)
    zeta = np.sqrt(3 * mu / (8 * (1 + mu) ** 3))
    np.testing.assert_allclose(k_a, m_a * (omega_n / (1 + mu)) ** 2, rtol=1e-12)
    np.testing.assert_allclose(c_a, 2 * m_a * omega_n * zeta, rtol=1e-12)


def test_footbridge_tmd_cuts_the_walking_resonance_about_tenfold():
    """A 2 Hz footbridge mode (zeta 0.5%) with a Den Hartog damper of 2% mass: both peaks
    of the bridge sit at or a little below the fixed points' height sqrt(1 + 2/mu) F/k
    (the bridge's own damping only lowers them), against F / (2 zeta k) for the bare
    bridge; at the walker's 2 Hz the steady motion falls from F / (c omega_n) likewise."""
    scenario = _shipped("footbridge-tmd")
    system = scenario.system_model()
    m, m_a = system.M[0, 0], system.M[1, 1]
    k_a, c_a = -system.K[0, 1], -system.C[0, 1]
    k, c = system.K[0, 0] - k_a, system.C[0, 0] - c_a
    mu, omega_n = m_a / m, np.sqrt(k / m)
    zeta = c / (2 * m * omega_n)
    F = scenario.force_amplitude(system)[0]
    peaks = [r.amplitude for r in springmass.sweep(scenario).resonances if r.dof == 1]
    assert len(peaks) == 2
    fixed_points = np.sqrt(1 + 2 / mu) * F / k
    assert all(0.9 * fixed_points < p <= fixed_points for p in peaks), (peaks, fixed_points)
    assert abs(peaks[0] - peaks[1]) < 0.03 * max(peaks)
    bare_peak = F / (2 * zeta * k * np.sqrt(1 - zeta**2))  # 1-DOF resonant peak
    assert 0.08 < max(peaks) / bare_peak < 2 * zeta * np.sqrt(1 + 2 / mu)
    ts = springmass.simulate(scenario)
    steady = np.abs(ts.x_exact[0, -2000:, 0]).max()  # the last 10 s of 60
    assert steady < 0.1 * F / (c * omega_n)  # the bare bridge's amplitude at resonance
    assert ts.max_error < 1e-3 * steady  # rk4 at 96 steps per period: 6e-9 m


def _quarter_car(name: str):
    system = _shipped(name).system_model()
    m_u, m_s = system.M[0, 0], system.M[1, 1]
    k_s = -system.K[0, 1]
    return system, m_u, m_s, k_s, system.K[0, 0] - k_s  # ..., k_t


def test_quarter_car_ride_peaks_at_body_bounce_and_wheel_hop():
    """Body bounce and wheel hop at the undamped frequencies of the 2-DOF quarter car,
    sqrt of the eigenvalues of M^-1 K (1.23 and 11.26 Hz, Gillespie's ranges 1-1.5 and
    10-12 Hz); the body's transmissibility |X_s / Y| peaks near the first (damping moves
    it by a few %) and the wheel's response near both."""
    system, *_ = _quarter_car("quarter-car-ride")
    f_n = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(system.M, system.K)).real)) / (
        2 * np.pi
    )
    assert 1.0 < f_n[0] < 1.5 and 10.0 < f_n[1] < 12.0
    sweep = springmass.sweep(_shipped("quarter-car-ride"))
    body = [r.omega / (2 * np.pi) for r in sweep.resonances if r.dof == 2]
    wheel = sorted(r.omega / (2 * np.pi) for r in sweep.resonances if r.dof == 1)
    np.testing.assert_allclose(body, [f_n[0]], rtol=0.05)
    np.testing.assert_allclose(wheel, f_n, rtol=0.1)
    peak = max(r.amplitude for r in sweep.resonances if r.dof == 2)
    assert 1.5 < peak < 4  # the body moves 2.3 times the road at its bounce


def test_quarter_car_bump_lifts_the_wheel_off_the_road():
    """Over a 50 mm bump at 30 km/h the linear tyre's extension (x1 - y) exceeds its static
    compression (m_u + m_s) g / k_t = 18.5 mm: the linear model would pull the wheel down
    onto the road; a real tyre leaves it (a limit of a linear model, stated here). The body's
    bounce then dies out (below 1% of its peak after 2.5 s); the exact reference holds."""
    scenario = _shipped("quarter-car-bump")
    _, m_u, m_s, _, k_t = _quarter_car("quarter-car-bump")
    ts = springmass.simulate(scenario)
    t, x = ts.t, ts.x_exact[0]
    bump = (t >= 0.02) & (t <= 0.08)
    y = np.where(bump, 0.05 * np.sin(np.pi * (t - 0.02) / 0.06), 0.0)  # road height [m]
    static = (m_u + m_s) * 9.81 / k_t
    assert (x[:, 0] - y).max() > static
    assert np.abs(x[t > 2.5, 1]).max() < 0.01 * np.abs(x[:, 1]).max()
    assert ts.reference_kind == "exact" and ts.max_error < 1e-6 * np.abs(x).max()


def test_impact_hammer_frf_estimate_lies_on_the_analytic_receptance():
    """The impact test's lesson: X(omega) / F(omega) of one run from rest, struck by a 1 ms
    half-sine, is the receptance column H_j2: median deviation 0.8% up to 3 omega_2 (23%
    when the run stopped at 2 s, before the lower mode had decayed, and the cut-off
    response leaked into every bin)."""
    from springmass.run_fft import run_spectra

    ts = springmass.simulate(_shipped("impact-hammer"))
    spectra = run_spectra(ts)
    frf = spectra.frf
    assert frf is not None and frf.dof == 1  # the top floor, 0-based
    # the band of the figure: up to 3 times the highest natural frequency (485 rad/s)
    band = spectra.omega[frf.keep] <= 3 * ts.modes.natural_frequencies[-1]
    deviation = np.abs(frf.H[band] / frf.H_exact[frf.keep][band] - 1)
    assert np.median(deviation) < 0.02
    # summary.json says the same, per responding DOF (the deviation of |H - H_exact|)
    from springmass.output.summaries import frf_summary

    entry = frf_summary(spectra, ts.modes.natural_frequencies)
    assert (
        entry["loaded_dof"] == 2 and entry["band_omega_max"] == 3 * ts.modes.natural_frequencies[-1]
    )
    own = np.abs(frf.H[band] - frf.H_exact[frf.keep][band]) / np.abs(frf.H_exact[frf.keep][band])
    np.testing.assert_allclose(
        entry["median_relative_deviation"], np.median(own, axis=0), rtol=1e-12
    )
    assert max(entry["max_relative_deviation"]) < 0.02


def test_machine_isolation_isolates_only_above_sqrt2_and_damping_hurts_there():
    """The force the floor carries is m_e omega^2 T(r, zeta) with the textbook T; T crosses 1
    at r = sqrt(2) for every damping ratio; above it more damping transmits more, below it
    less; at the pump's 1,480 rpm the lightest damping isolates about 95%."""
    scenario = _shipped("machine-isolation")
    members = scenario.study_members()
    assert [values["system.damping_ratio"] for values, _ in members] == [0.05, 0.1, 0.2, 0.5]
    m_e = scenario.forcing.mass_eccentricity
    curves = []
    for values, member in members:
        zeta = values["system.damping_ratio"]
        sw = springmass.sweep(member)
        s = sw.supports
        r = sw.ratio
        T = np.sqrt(1 + (2 * zeta * r) ** 2) / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)
        np.testing.assert_allclose(s.transmissibility, T, rtol=1e-12, atol=0)
        np.testing.assert_allclose(s.force, m_e * sw.omega**2 * T, rtol=1e-12, atol=0)
        np.testing.assert_allclose(s.crossings, [np.sqrt(2) * sw.reference], rtol=1e-12)
        assert s.isolation_from == s.crossings[-1]
        curves.append(s.transmissibility)
    curves = np.array(curves)  # (member, frequency), damping increasing
    above, below = r > np.sqrt(2) + 1e-9, (r > 0) & (r < np.sqrt(2) - 1e-9)
    assert np.all(np.diff(curves[:, above], axis=0) > 0)  # more damping, more force
    assert np.all(np.diff(curves[:, below], axis=0) < 0)  # more damping, less force
    speed = (
        scenario.forcing.frequency_hz * 2 * np.pi / members[0][1].case.modes.natural_frequencies[0]
    )
    zeta = 0.05
    at_speed = np.sqrt(1 + (2 * zeta * speed) ** 2) / abs(1 - speed**2 + 2j * zeta * speed)
    assert 0.04 < at_speed < 0.05  # 95% isolation at 1,480 rpm


def _duffing_fold(m, k, c, k3, F, omega, amplitude):
    """The one-harmonic fold near ``(omega, amplitude)``, in closed form: with ``P = A^2``,
    ``u = omega^2``, ``b = k - m u``, ``kappa = 3/4 k3``, the curve is
    ``R = (b + kappa P)^2 P + c^2 u P - F^2 = 0`` and ``omega`` turns where also
    ``dR/dP = 3 kappa^2 P^2 + 4 kappa b P + b^2 + c^2 u = 0`` (a quadratic in ``P``):
    ``R(P(u), u) = 0`` is solved for ``u``."""
    kappa = 0.75 * k3

    def residual(u):
        b = k - m * u
        roots = np.roots([3 * kappa**2, 4 * kappa * b, b**2 + c**2 * u])
        P = roots[np.argmin(abs(roots - amplitude**2))].real
        return (b + kappa * P) ** 2 * P + c**2 * u * P - F**2

    u = brentq(residual, (omega * 0.99) ** 2, (omega * 1.01) ** 2, xtol=1e-15, rtol=1e-15)
    return np.sqrt(u)


def test_duffing_hardening_one_harmonic_curve_and_folds_are_the_closed_form():
    """At H = 1 every point of the S-curve solves ((k - m w^2) A + 3/4 k3 A^3)^2 +
    (c w A)^2 = F^2, and its two turning points (the jumps of a sweep up and of a sweep
    down) are the closed-form folds; at the shipped H = 7 they move by under 1%."""

    from springmass.scenario import scenario_from_data

    scenario = _shipped("duffing-hardening")
    doc = scenario.document
    one = scenario_from_data({**doc, "sweep": {**doc["sweep"], "harmonics": 1}}, "h1.yaml")
    m, c, k = 1.0, 0.05, 1.0
    k3, F = scenario.nonlinear[0].coefficient, scenario.forcing.amplitude[0]
    assert (m, k, c) == (scenario.system.mass, scenario.system.stiffness, scenario.system.damping)
    curve = springmass.sweep(one).curve
    w, A = curve.omega, curve.amplitude[:, 1, 0]
    lhs = ((k - m * w**2) * A + 0.75 * k3 * A**3) ** 2 + (c * w * A) ** 2
    np.testing.assert_allclose(lhs, F**2, rtol=1e-9, atol=0)
    folds = curve.turning_points
    assert [p.sweep for p in folds] == [1, -1]  # up: falls at the top; down: leaps up
    for p in folds:
        exact = _duffing_fold(m, k, c, k3, F, p.omega, p.amplitude[1, 0])
        assert p.omega == pytest.approx(exact, rel=1e-8)
    seven = springmass.sweep(scenario).curve.turning_points
    for p, q in zip(folds, seven):
        assert q.omega == pytest.approx(p.omega, rel=1e-2)
