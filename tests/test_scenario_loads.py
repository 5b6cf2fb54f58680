"""``forcing:`` with typed loads (issue 11): the YAML contract, the core objects it builds,
the house's refusals and warnings, the summary, and the two shipped configs."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from springmass import loads
from springmass.app.run import run, simulate
from springmass.app.sweep import sweep
from springmass.errors import ConfigError
from springmass.output.summaries import load_entry
from springmass.scenario import load_scenario, scenario_from_data
from springmass.system import HarmonicForce

CONFIGS = Path(__file__).parent.parent / "configs"
SIM = {"duration": 10.0, "step": 0.01}
SYSTEM = {"mass": 1.0, "stiffness": 4.0, "damping": 0.4}


def build(forcing, simulation=SIM, system=SYSTEM, source="test.yaml", **sections):
    data = {"system": system, "forcing": forcing, **sections}
    if simulation is not None:
        data["simulation"] = dict(simulation)
    return scenario_from_data(data, source)


def problems(forcing, **kwargs) -> str:
    with pytest.raises(ConfigError) as info:
        build(forcing, **kwargs)
    return str(info.value)


# ------------------------------------------------------------------ what each type builds


def test_a_mapping_without_type_is_todays_harmonic_force():
    force = build({"amplitude": 2.0, "frequency": 3.0, "phase": 90}).case.force
    assert type(force) is HarmonicForce
    assert (force.amplitude.tolist(), force.omega, force.phase) == ([2.0], 3.0, math.pi / 2)


@pytest.mark.parametrize(
    "forcing, omega",
    [
        ({"amplitude": 1.0, "frequency_hz": 0.5}, math.pi),
        ({"type": "harmonic", "amplitude": 1.0, "frequency_hz": 0.5}, math.pi),
        ({"type": "harmonic", "amplitude": 1.0, "frequency": 3.0}, 3.0),
        ({"type": "harmonic", "amplitude": 1.0, "frequency_ratio": 1.5}, 3.0),  # omega_n = 2
    ],
)
def test_harmonic_frequency_in_rad_s_hz_or_ratio(forcing, omega):
    force = build(forcing).case.force
    assert isinstance(force, HarmonicForce)
    assert force.omega == pytest.approx(omega, rel=1e-15)


@pytest.mark.parametrize(
    "forcing, kind, fields",
    [
        ({"type": "step", "amplitude": 2, "start": 1}, loads.Step, {"start": 1.0}),
        ({"type": "ramp", "amplitude": 2, "rise_time": 3}, loads.Ramp, {"rise_time": 3.0}),
        (
            {"type": "pulse", "shape": "triangular", "amplitude": 5, "duration": 0.2},
            loads.Pulse,
            {"shape": "triangular", "duration": 0.2, "start": 0.0},
        ),
        ({"type": "impulse", "magnitude": 0.5, "at": 2}, loads.Impulse, {"at": 2.0}),
        (
            {
                "type": "chirp",
                "amplitude": 1,
                "start_frequency_hz": 0.5,
                "stop_frequency": 6,
                "sweep_duration": 8,
                "spacing": "log",
            },
            loads.Chirp,
            {"start_frequency": math.pi, "stop_frequency": 6.0, "spacing": "log"},
        ),
        (
            {"type": "unbalance", "mass_eccentricity": 0.01, "frequency_hz": 1, "phase": 180},
            loads.Unbalance,
            {"omega": 2 * math.pi, "phase": math.pi},
        ),
    ],
)
def test_each_type_builds_its_core_load(forcing, kind, fields):
    force = build(forcing).case.force
    assert type(force) is kind
    for name, value in fields.items():
        assert (
            getattr(force, name) == pytest.approx(value, rel=1e-15)
            if isinstance(value, float)
            else getattr(force, name) == value
        )


def test_an_unbalance_acts_on_its_dof_with_m_e_omega_squared():
    two = {"mass": [[1, 0], [0, 1]], "stiffness": [[2, -1], [-1, 1]]}
    forcing = {"type": "unbalance", "mass_eccentricity": 0.02, "frequency": 5.0, "dof": 2}
    force = build(forcing, system=two).case.force
    np.testing.assert_allclose(force.as_harmonic().amplitude, [0.0, 0.02 * 25], rtol=1e-15)


def test_a_list_is_the_sum_of_its_loads():
    forcing = [
        {"type": "harmonic", "amplitude": 1.0, "frequency": 2.0},
        {"type": "step", "amplitude": 3.0, "start": 0.5},
    ]
    force = build(forcing).case.force
    assert isinstance(force, loads.LoadSum) and len(force.loads) == 2
    t = np.array([0.25, 1.0])
    np.testing.assert_allclose(force(t)[:, 0], np.cos(2 * t) + [0.0, 3.0], rtol=1e-15)


def test_inline_table_one_list_per_dof():
    two = {"mass": [[1, 0], [0, 1]], "stiffness": [[2, -1], [-1, 1]]}
    forcing = {"type": "table", "time": [0, 1, 2], "values": [[0, 2, 0], [1, 1, 1]]}
    force = build(forcing, system=two).case.force
    assert isinstance(force, loads.Table)
    np.testing.assert_allclose(force(0.5), [1.0, 1.0], rtol=1e-15)


def test_table_file_beside_the_scenario(tmp_path):
    (tmp_path / "loads").mkdir()
    (tmp_path / "loads" / "hammer.csv").write_text("t,f1\n0,0\n0.5,4\n1,0\n")
    path = tmp_path / "tap.yaml"
    path.write_text(
        "system: {mass: 1, stiffness: 4}\nforcing: {type: table, file: loads/hammer.csv}\n"
        "simulation: {duration: 2, step: 0.01}\n"
    )
    force = load_scenario(path).case.force
    np.testing.assert_allclose(force(np.array([0.25, 1.5]))[:, 0], [2.0, 0.0], rtol=1e-15)


# ------------------------------------------------------------------ refused, one line each


@pytest.mark.parametrize(
    "forcing, message",
    [
        (
            {"type": "stpe", "amplitude": 1},
            r"\[forcing -> type\] unknown load type 'stpe'; did you mean 'step'\?",
        ),
        ([{"amplitude": 1, "frequency": 1}], r"\[forcing -> 0 -> type\] is required"),
        ({"type": "step", "amplitude": 1, "star": 1}, r"unknown key 'star'; did you mean 'start'"),
        ({"type": "step", "amplitude": 1, "start": -1}, r"\[forcing -> start\] must be >= 0"),
        (
            {"type": "pulse", "shape": "half-sine", "amplitude": 1, "duration": 20},
            r"\[forcing -> duration\] \(20 s\) is longer than the run",
        ),
        (
            {"type": "pulse", "shape": "rectangular", "amplitude": 1, "duration": 2, "start": 9},
            r"\[forcing -> start\] \(9 s\): the pulse ends at 11 s, after the end of the run",
        ),
        ({"type": "pulse", "shape": "square", "amplitude": 1, "duration": 1}, "shape"),
        (
            [
                {"type": "step", "amplitude": 1},
                {"type": "ramp", "amplitude": 1, "rise_time": 1, "start": 12},
            ],
            r"\[forcing -> 1 -> start\] \(12 s\) is at or after the end of the run",
        ),
        ({"type": "impulse", "magnitude": 1, "at": 11}, r"\[forcing -> at\] \(11 s\) is after"),
        (
            {
                "type": "chirp",
                "amplitude": 1,
                "start_frequency": 0,
                "stop_frequency": 2,
                "sweep_duration": 5,
            },
            r"\[forcing -> start_frequency\] must be > 0",
        ),
        (
            {"type": "chirp", "amplitude": 1, "stop_frequency": 2, "sweep_duration": 5},
            r"give exactly one of start_frequency or start_frequency_hz",
        ),
        ({"type": "table", "file": "nope.csv"}, r"\[forcing -> file\] nope.csv: cannot be read"),
        (
            {"type": "table", "time": [0, 2, 1], "values": [0, 1, 0]},
            r"\[forcing -> time\] must increase: time\[2\] = 1 s is not after",
        ),
        (
            {"type": "table", "time": [0, 1, 2], "values": [0, 1]},
            r"\[forcing -> values\] has 2 values for 3 times",
        ),
        (
            {"type": "table", "time": [-1, 1], "values": [0, 1]},
            r"\[forcing -> time\] starts at t = -1 s, before the run",
        ),
        (
            {"type": "unbalance", "mass_eccentricity": 1, "frequency": 1, "dof": 2},
            r"\[forcing -> dof\] \(2\) must be a DOF of the system, 1 to 1",
        ),
        ({"type": "step", "amplitude": [1, 2]}, r"\[forcing -> amplitude\] must have 1 entries"),
        (
            {"type": "harmonic", "amplitude": 1},
            r"\[forcing\] needs frequency \(rad/s\), frequency_hz or frequency_ratio",
        ),
        (
            {"amplitude": 1, "frequency": 1, "frequency_hz": 1},
            r"frequency_hz and frequency given",
        ),
        ([], r"\[forcing\]"),
        (3, r"\[forcing\] must be a load \(a mapping\) or a list of loads"),
    ],
)
def test_bad_loads_get_one_line_with_file_and_field(forcing, message):
    text = problems(forcing)
    assert text.startswith("test.yaml")
    assert len(text.splitlines()) == 1, text
    assert __import__("re").search(message, text), text


@pytest.mark.parametrize(
    "row, message",
    [("1,nan", r"row 2, column 2: nan is not a finite number"), ("0,1", r"row 2: time 0 s")],
)
def test_bad_table_files_are_refused_by_the_reader(tmp_path, row, message):
    (tmp_path / "r.csv").write_text(f"t,f\n0,1\n{row}\n")
    path = tmp_path / "s.yaml"
    path.write_text(
        "system: {mass: 1, stiffness: 4}\nforcing: {type: table, file: r.csv}\n"
        "simulation: {duration: 2, step: 0.01}\n"
    )
    with pytest.raises(ConfigError, match=rf"\[forcing -> file\] r.csv: {message}"):
        load_scenario(path)


def test_a_wrong_system_still_checks_the_load_vectors():
    bad = {"mass": [[1, 0], [0, -1]], "stiffness": [[2, -1], [-1, 1]]}
    text = problems([{"type": "step", "amplitude": [1, 2, 3]}], system=bad)
    assert "[forcing -> 0 -> amplitude] must have 2 entries" in text


# ------------------------------------------------------------------ sweeps


def test_a_sweep_takes_the_amplitude_of_the_one_harmonic_load():
    grid = {"ratio": {"start": 0.1, "stop": 3.0, "points": 50}}
    typed = build({"type": "harmonic", "amplitude": 2.0}, simulation=None, sweep=grid)
    plain = build({"amplitude": 2.0}, simulation=None, sweep=grid)
    np.testing.assert_array_equal(sweep(typed).amplitude, sweep(plain).amplitude)


def test_an_unbalance_sweep_grows_its_force_as_omega_squared():
    # X = m_e omega^2 / (k - m omega^2 + i c omega): 1 kg, 1 N/m here (build's system)
    grid = {"ratio": {"start": 0.0, "stop": 3.0, "points": 61}}
    forcing = {"type": "unbalance", "mass_eccentricity": 0.01, "frequency": 1}
    scenario = build(forcing, simulation=None, sweep=grid)
    sw = sweep(scenario)
    system = scenario.case.system
    m, c, k = (float(a[0, 0]) for a in (system.M, system.C, system.K))
    w = sw.omega
    exact = 0.01 * w**2 / np.abs(k - m * w**2 + 1j * c * w)
    np.testing.assert_allclose(sw.amplitude[:, 0], exact, rtol=1e-13, atol=0)
    assert sw.force_power == 2
    (peak,) = sw.resonances  # the unbalance's peak: above omega_n, at omega_n / sqrt(1 - 2 zeta^2)
    zeta = c / (2 * np.sqrt(k * m))
    np.testing.assert_allclose(peak.omega, np.sqrt(k / m) / np.sqrt(1 - 2 * zeta**2), rtol=1e-7)
    np.testing.assert_allclose(
        peak.amplitude, 0.01 / m / (2 * zeta * np.sqrt(1 - zeta**2)), rtol=1e-12
    )


@pytest.mark.parametrize(
    "forcing, message",
    [
        (
            {"type": "step", "amplitude": 1},
            r"\[forcing -> type\] step: `sweep:` needs one harmonic \(or unbalance\) load; "
            "it has no single",
        ),
        (
            [{"type": "harmonic", "amplitude": 1}, {"type": "harmonic", "amplitude": 2}],
            r"\[forcing\] holds 2 loads: `sweep:` needs one harmonic \(or unbalance\)",
        ),
        (
            [
                {"type": "harmonic", "amplitude": 1},
                {"type": "unbalance", "mass_eccentricity": 0.1, "frequency": 1},
            ],
            r"\[forcing\] holds 2 loads: `sweep:` needs one",
        ),
        (
            {"type": "unbalance", "mass_eccentricity": 0.1, "frequency": 1, "dof": 2},
            r"\[forcing -> dof\] \(2\) must be a DOF of the system, 1 to 1",
        ),
    ],
)
def test_a_sweep_refuses_other_loads(forcing, message):
    grid = {"ratio": {"start": 0.1, "stop": 3.0, "points": 50}}
    with pytest.raises(ConfigError, match=message):
        build(forcing, simulation=None, sweep=grid)


# ------------------------------------------------------------------ warnings


def test_a_ramp_or_chirp_the_run_ends_before_is_warned_in_validate_and_run():
    forcing = [
        {"type": "ramp", "amplitude": 1, "rise_time": 20},
        {
            "type": "chirp",
            "amplitude": 1,
            "start_frequency": 1,
            "stop_frequency": 3,
            "sweep_duration": 20,
        },
    ]
    scenario = build(forcing)
    expected = [
        "forcing[0] (ramp): the run ends (t = 10 s) before the ramp reaches its amplitude "
        "(at t = 20 s)",
        "forcing[1] (chirp): the run ends (t = 10 s) before the sweep does (at 20 s): it "
        "reaches 2 rad/s of 3",
    ]
    assert scenario.run_warnings() == expected
    assert list(simulate(scenario, "rk4").warnings) == expected


def test_the_coarse_step_warning_sees_a_pulse_and_a_chirp():
    pulse = {"type": "pulse", "shape": "half-sine", "amplitude": 1, "duration": 0.05}
    (warning,) = build(pulse).run_warnings()  # pi / 0.05 s = 62.8 rad/s: 10 steps per period
    assert "steps per period of the forcing frequency (62.83 rad/s)" in warning
    chirp = {
        "type": "chirp",
        "amplitude": 1,
        "start_frequency": 100,
        "stop_frequency": 1,
        "sweep_duration": 5,
    }
    (warning,) = build(chirp).run_warnings()
    assert "forcing frequency (100 rad/s)" in warning
    assert any("forcing frequency (100 rad/s)" in w for w in simulate(build(chirp)).warnings)


# ------------------------------------------------------------------ summary.json


def test_summary_names_the_reference_and_the_loads(tmp_path):
    forcing = [
        {"type": "harmonic", "amplitude": 1.0, "frequency": 2.0},
        {"type": "pulse", "shape": "half-sine", "amplitude": 4.0, "duration": 0.5, "start": 1},
        {"type": "table", "time": [0, 1, 2], "values": [0, -3, 1]},
    ]
    run(build(forcing, name="sum"), tmp_path)
    summary = json.loads((tmp_path / "sum" / "summary.json").read_text())
    assert summary["reference"] == "exact"
    assert summary["forcing"] == [
        {"type": "harmonic", "amplitude": [1.0], "omega": 2.0, "phase_rad": 0.0},
        {"type": "pulse", "shape": "half-sine", "amplitude": [4.0], "duration": 0.5, "start": 1.0},
        {"type": "table", "samples": 3, "start": 0.0, "stop": 2.0, "peak": [3.0]},
    ]
    chirp = {
        "type": "chirp",
        "amplitude": 1,
        "start_frequency": 1,
        "stop_frequency": 3,
        "sweep_duration": 5,
    }
    run(build(chirp, name="chirp"), tmp_path)
    summary = json.loads((tmp_path / "chirp" / "summary.json").read_text())
    assert summary["reference"] == "adaptive"
    assert summary["forcing"]["type"] == "chirp"


def test_todays_forcing_entry_is_unchanged():
    force = HarmonicForce([1.0], 2.0, 0.5)
    assert list(load_entry(force)) == ["amplitude", "omega", "phase_rad"]
    assert load_entry(None) is None


# ------------------------------------------------------------------ the shipped configs


def test_step_response_exact_reference_is_the_closed_form():
    """x = F0/k [1 - e^(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t)]."""
    scenario = load_scenario(CONFIGS / "step-response.yaml")
    ts = simulate(scenario, "rk4")
    m, c, k, f0 = 1.0, 2.0, 100.0, 10.0
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta**2)
    t = ts.t
    closed = (f0 / k) * (
        1
        - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t))
    )
    assert ts.reference_kind == "exact"
    np.testing.assert_allclose(ts.x_exact[0, :, 0], closed, rtol=0, atol=1e-10)
    # the overshoot of the title, peak at t = pi / wd = 0.3157 s, between two output times
    overshoot = math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))
    assert np.max(ts.x_exact[0, :, 0]) == pytest.approx(0.1 * (1 + overshoot), rel=1e-3)
    # rk4 at 63 steps per period: 3.1e-7 m against a 0.17 m peak
    assert ts.max_error < 1e-6
    assert ts.warnings == ()


def test_step_response_every_method_beside_the_exact_reference():
    from springmass.comparison import DEFAULT_INTEGRATORS, compare

    scenario = load_scenario(CONFIGS / "step-response.yaml")
    case, sim = scenario.case, scenario.simulation
    result = compare(case.system, case.force, case.x0, case.v0, sim.duration, sim.step, repeats=1)
    assert [m.name for m in result.methods] == list(DEFAULT_INTEGRATORS)
    errors = {m.name: m.run.max_error for m in result.methods}
    assert errors["rk4"] < 1e-6 and errors["rk45"] < 1e-8
    assert all(np.isfinite(e) for e in errors.values()), errors


def test_impact_hammer_rings_both_modes_against_an_exact_reference():
    scenario = load_scenario(CONFIGS / "impact-hammer.yaml")
    modes = scenario.case.modes
    np.testing.assert_allclose(
        modes.natural_frequencies, 100 * np.sqrt([(3 - 5**0.5) / 2, (3 + 5**0.5) / 2]), rtol=1e-12
    )
    ts = simulate(scenario)
    assert ts.reference_kind == "exact" and ts.warnings == ()
    peak = np.max(np.abs(ts.x_exact))
    assert ts.max_error < 1e-4 * peak
    impulse = 2 / math.pi * 200 * 1e-3  # N s of a half-sine of 200 N over 1 ms
    after = np.searchsorted(ts.t, 0.001 - 1e-12)  # t = 1 ms, the end of the tap
    # at the end of the tap the springs have barely acted: momentum ~ impulse (within 1 %)
    momentum = 2.0 * ts.v_exact[0, after].sum()
    assert momentum == pytest.approx(impulse, rel=1e-2)
