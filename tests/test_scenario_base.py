"""The ``base:`` section (springmass.scenario.base): ground motion as an equivalent load."""

from __future__ import annotations

import math

import numpy as np
import pytest

from springmass.errors import ConfigError
from springmass.loads import Table
from springmass.scenario import load_scenario, scenario_from_data
from springmass.system import HarmonicForce

SIM = {"duration": 2.0, "step": 0.01, "integrator": "exact"}
ONE_DOF = {"mass": 2.0, "natural_frequency": 3.0, "damping_ratio": 0.1}
SHEAR = {  # a 2-storey shear building as matrices
    "mass": [[2.0, 0.0], [0.0, 1.0]],
    "stiffness": [[300.0, -100.0], [-100.0, 100.0]],
    "damping": {"modal": 0.05},
}


def scenario(base, system=ONE_DOF, **sections):
    return scenario_from_data({"system": system, "base": base, "simulation": SIM, **sections})


def test_a_harmonic_ground_acceleration_is_the_load_minus_m_r_a():
    case = scenario({"acceleration": {"type": "harmonic", "amplitude": 1.5, "frequency": 2.0}}).case
    assert isinstance(case.force, HarmonicForce)
    assert case.force.amplitude.tolist() == [-3.0]  # -m r A, m = 2 kg
    assert case.force.omega == 2.0
    assert case.base.influence.tolist() == [1.0]


def test_frequency_hz_and_a_phase_in_degrees():
    base = {"type": "harmonic", "amplitude": 1.0, "frequency_hz": 0.5, "phase": 90}
    force = scenario({"acceleration": base}).case.force
    assert force.omega == pytest.approx(math.pi, rel=1e-15)
    assert force.phase == pytest.approx(math.pi / 2, rel=1e-15)


def test_a_ground_displacement_and_velocity_give_their_acceleration_exactly():
    t = np.linspace(0.0, 3.0, 31)
    for kind, y in (("displacement", np.cos), ("velocity", np.sin)):
        base = {kind: {"type": "harmonic", "amplitude": 0.2, "frequency": 2.0, "phase": 0}}
        a_g = scenario(base).case.base.acceleration(t)
        # y = 0.2 cos 2t: a = -0.8 cos 2t; y' = 0.2 cos 2t: y = 0.1 sin 2t, a = -0.4 sin 2t
        expected = -0.8 * np.cos(2 * t) if kind == "displacement" else -0.4 * y(2 * t)
        np.testing.assert_allclose(a_g, expected, rtol=0, atol=1e-15)


def test_a_matrix_system_takes_its_influence_vector():
    base = {"acceleration": {"type": "harmonic", "amplitude": 1.0, "frequency": 1.0}}
    case = scenario({**base, "influence": [1.0, 0.5]}, SHEAR).case
    assert case.force.amplitude.tolist() == [-2.0, -0.5]  # -M r
    assert scenario(base, SHEAR).case.base.influence.tolist() == [1.0, 1.0]


def test_a_table_record_beside_the_scenario(tmp_path):
    (tmp_path / "records").mkdir()
    (tmp_path / "records" / "g.csv").write_text("t,a_g\n0,0\n0.5,1\n1,-2\n")
    (tmp_path / "s.yaml").write_text(
        "system: {chain: {masses: [1, 3], springs: [10, 10]}}\n"
        "base: {acceleration: {type: table, file: records/g.csv}}\n"
        "simulation: {duration: 2, step: 0.01}\n"
    )
    case = load_scenario(tmp_path / "s.yaml").case
    assert isinstance(case.force, Table)
    assert case.force.time.tolist() == [0.0, 0.5, 1.0]
    np.testing.assert_array_equal(case.force.values, [[0, 0], [-1, -3], [2, 6]])
    assert case.base.influence.tolist() == [1.0, 1.0]  # a chain's ground: every wall


def test_an_inline_table():
    base = {"acceleration": {"type": "table", "time": [0, 1, 2], "values": [0, 2, 0]}}
    force = scenario(base).case.force
    np.testing.assert_array_equal(force(np.array([0.5, 1.5, 3.0])), [[-2.0], [-2.0], [0.0]])


FREE = {"mass": [[1.0, 0.0], [0.0, 1.0]], "stiffness": [[10.0, -10.0], [-10.0, 10.0]]}
HARMONIC = {"type": "harmonic", "amplitude": 1.0, "frequency": 1.0}


@pytest.mark.parametrize(
    ("base", "system", "extra", "message"),
    [
        ({"acceleration": HARMONIC}, FREE, {}, r"\[base\] needs every mass held .* free mass"),
        (
            {"acceleration": HARMONIC},
            ONE_DOF,
            {
                "forcing": {"amplitude": 1.0, "frequency": 1.0},
                "sweep": {"ratio": {"start": 0.1, "stop": 2.0, "points": 20}},
            },
            r"\[base\] and `forcing:` together are for a time simulation: a sweep answers one",
        ),
        (
            {"acceleration": HARMONIC, "influence": [1, 1]},
            {"chain": {"masses": [1, 1], "springs": [1, 1]}},
            {},
            r"\[base -> influence\] is for matrix systems",
        ),
        (
            {"acceleration": HARMONIC, "influence": [1, 1, 1]},
            SHEAR,
            {},
            r"\[base -> influence\] must have 2 entries",
        ),
        ({}, ONE_DOF, {}, r"give exactly one of acceleration .*; none given"),
        (
            {"acceleration": HARMONIC, "velocity": HARMONIC},
            ONE_DOF,
            {},
            r"acceleration and velocity given",
        ),
        (
            {"displacement": {"type": "table", "time": [0, 1], "values": [0.01, 0.0]}},
            ONE_DOF,
            {},
            r"\[base -> displacement\] `table` must be 0 at its first sample to be "
            r"differentiated twice \(a jump there has no acceleration\); got \[0.01\]",
        ),
        (
            {"acceleration": {"type": "table", "time": [0, 1, 1], "values": [0, 1, 2]}},
            ONE_DOF,
            {},
            r"\[base -> acceleration\] `time` must be strictly increasing",
        ),
        (
            {"acceleration": {"type": "table", "time": [0, 1], "values": [0, 1, 2]}},
            ONE_DOF,
            {},
            r"\[base -> acceleration -> values\] must have one value per time \(2\); got 3",
        ),
        (
            {"acceleration": {"type": "table", "file": "nowhere.csv"}},
            ONE_DOF,
            {},
            r"\[base -> acceleration -> file\] nowhere.csv: cannot be read",
        ),
        (
            {"acceleration": {"type": "harmonic", "amplitude": 1.0}},
            ONE_DOF,
            {},
            r"needs frequency \(rad/s\) or frequency_hz",
        ),
        (
            {
                "acceleration": {
                    "type": "harmonic",
                    "amplitude": 1,
                    "frequency": 1,
                    "frequency_hz": 1,
                }
            },
            ONE_DOF,
            {},
            r"give exactly one of frequency \(rad/s\) or frequency_hz",
        ),
        (
            {"acceleration": {"type": "step"}},
            ONE_DOF,
            {},
            r"\[base -> acceleration -> amplitude\] is required",
        ),
        ({"acceleration": {"type": "unbalance"}}, ONE_DOF, {}, r"must be \{type: table"),
    ],
)
def test_bad_base_sections_are_refused_in_one_line(base, system, extra, message):
    with pytest.raises(ConfigError, match=message):
        scenario(base, system, **extra)


def test_a_record_with_two_value_columns_is_refused(tmp_path):
    (tmp_path / "g.csv").write_text("0,0,1\n1,1,2\n")
    (tmp_path / "s.yaml").write_text(
        "system: {mass: 1, stiffness: 1}\n"
        "base: {acceleration: {type: table, file: g.csv}}\n"
        "simulation: {duration: 1, step: 0.1}\n"
    )
    with pytest.raises(ConfigError, match=r"g.csv: needs 2 columns \(t, a_g\); got 3"):
        load_scenario(tmp_path / "s.yaml")


# -- outputs of a base-excited run -------------------------------------------------------


def read_csv(path) -> dict[str, np.ndarray]:
    header = path.read_text().splitlines()[0].split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(header, data.T))


def test_a_1dof_under_a_harmonic_ground_acceleration_at_steady_state(tmp_path):
    """z'' + 2 zeta wn z' + wn^2 z = -A cos(w t): z = -A |H| cos(w t - theta) once the
    transient (e^(-zeta wn t) = e^(-32) at t = 80 s) is gone; a_abs = -w^2 z + A cos(w t),
    of amplitude A T(r) with T the transmissibility."""
    from springmass.app.run import run

    wn, zeta, w, A = 2.0, 0.2, 3.0, 1.5
    data = {
        "name": "ground",
        "system": {"mass": 1.0, "natural_frequency": wn, "damping_ratio": zeta},
        "base": {"acceleration": {"type": "harmonic", "amplitude": A, "frequency": w}},
        "simulation": {"duration": 100.0, "step": 0.01, "integrator": "exact"},
    }
    run(scenario_from_data(data), tmp_path)
    columns = read_csv(tmp_path / "ground" / "timeseries.csv")
    assert list(columns)[-2:] == ["initial", "a1_abs"]  # every other column where it was
    t = columns["t"]
    late = t >= 80.0
    gain = 1.0 / math.hypot(wn**2 - w**2, 2 * zeta * wn * w)
    theta = math.atan2(2 * zeta * wn * w, wn**2 - w**2)
    z = -A * gain * np.cos(w * t - theta)
    np.testing.assert_allclose(columns["x1"][late], z[late], rtol=0, atol=1e-12)
    a_abs = -(w**2) * z + A * np.cos(w * t)
    np.testing.assert_allclose(columns["a1_abs"][late], a_abs[late], rtol=0, atol=1e-11)
    r = w / wn
    T = math.sqrt(1 + (2 * zeta * r) ** 2) / math.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)
    assert np.max(np.abs(a_abs[late])) == pytest.approx(A * T, rel=1e-6)  # sampled peak


def test_a_load_applied_beside_the_ground_adds_to_its_response(tmp_path):
    """Linearity: with forcing f(t) and ground acceleration a_g(t) together the relative
    response is the sum of the two alone, and a_abs = (f - c z' - k z) / m (the applied
    load pushes the mass too); summary.json lists the forcing beside the base."""
    from springmass.app.run import run

    ground = {"acceleration": {"type": "harmonic", "amplitude": 1.5, "frequency": 2.0}}
    forcing = {"type": "pulse", "shape": "half-sine", "amplitude": 4.0, "duration": 0.3}
    both = scenario(ground, name="both", forcing=forcing)
    run(both, tmp_path)
    run(scenario(ground, name="ground"), tmp_path)
    run(
        scenario_from_data(
            {"name": "load", "system": ONE_DOF, "forcing": forcing, "simulation": SIM}
        ),
        tmp_path,
    )
    c = {name: read_csv(tmp_path / name / "timeseries.csv") for name in ("both", "ground", "load")}
    np.testing.assert_allclose(
        c["both"]["x1"], c["ground"]["x1"] + c["load"]["x1"], rtol=0, atol=1e-14
    )
    system = both.case.system
    m, cc, k = (float(a[0, 0]) for a in (system.M, system.C, system.K))
    f = both.case.applied(c["both"]["t"])[:, 0]
    a_abs = (f - cc * c["both"]["v1"] - k * c["both"]["x1"]) / m
    np.testing.assert_allclose(c["both"]["a1_abs"], a_abs, rtol=1e-13, atol=1e-13)
    assert not np.allclose(c["both"]["a1_abs"], c["ground"]["a1_abs"] + 0.0)
    import json

    summary = json.loads((tmp_path / "both" / "summary.json").read_text())
    assert summary["forcing"]["type"] == "pulse" and "base" in summary


def test_a_ground_displacement_record_moves_the_ground_and_holds_it():
    """y = V t on [0, T], then held at V T: for an undamped 1-DOF, z'' + w^2 z = -y'' =
    -V delta(t) + V delta(t - T), so z = -(V/w) sin(w t), and from T on
    z = (V/w) (sin(w (t - T)) - sin(w t)): exact to 1e-12."""
    w, V, T = 3.0, 0.2, 0.5
    ground = {"displacement": {"type": "table", "time": [0.0, T], "values": [0.0, V * T]}}
    system = {"mass": 2.0, "natural_frequency": w}
    sim = {"duration": 4.0, "step": 0.01, "integrator": "exact"}
    s = scenario_from_data({"system": system, "base": ground, "simulation": sim})
    from springmass.app.run import simulate

    ts = simulate(s)
    t = ts.t
    z = -(V / w) * np.sin(w * t) + np.where(t >= T, (V / w) * np.sin(w * (t - T)), 0.0)
    np.testing.assert_allclose(ts.x_exact[0, :, 0], z, rtol=0, atol=1e-12)
    for method in ("newmark", "rk4"):  # the record's samples on the grid: jumps on time
        sim_m = {**sim, "integrator": method, "step": 0.001}
        m = simulate(scenario_from_data({"system": system, "base": ground, "simulation": sim_m}))
        assert m.max_error < 1e-4 * V / w, (method, m.max_error)


def test_a_ground_velocity_record_gives_its_slopes_and_its_jumps():
    """v_g = A t on [0, T], then 0 (the record ends): a_g = A on (0, T) and an impulse
    -A T at T. Undamped: z = -(A/w^2)(1 - cos w t) until T, then free from z(T) with
    z'(T+) = z'(T-) + A T."""
    w, A, T = 2.0, 0.3, 1.0
    ground = {"velocity": {"type": "table", "time": [0.0, T], "values": [0.0, A * T]}}
    system = {"mass": 1.0, "natural_frequency": w}
    sim = {"duration": 5.0, "step": 0.01, "integrator": "exact"}
    from springmass.app.run import simulate

    ts = simulate(scenario_from_data({"system": system, "base": ground, "simulation": sim}))
    t = ts.t
    z_T = -(A / w**2) * (1 - np.cos(w * T))
    v_T = -(A / w) * np.sin(w * T) + A * T
    after = z_T * np.cos(w * (t - T)) + (v_T / w) * np.sin(w * (t - T))
    z = np.where(t < T, -(A / w**2) * (1 - np.cos(w * t)), after)
    np.testing.assert_allclose(ts.x_exact[0, :, 0], z, rtol=0, atol=1e-12)


def test_the_exact_reference_against_a_ground_record_equal_to_a_ramp():
    """An undamped 1-DOF under a_g = A t / t1, then held (a table of 3 samples):
    z = -(A / (wn^2 t1)) [s(t) - s(t - t1)], s(u) = u - sin(wn u) / wn for u > 0."""
    from springmass.app.run import simulate

    wn, A, t1 = 2.0, 0.5, 1.0
    data = {
        "system": {"mass": 3.0, "natural_frequency": wn},
        "base": {"acceleration": {"type": "table", "time": [0, t1, 5], "values": [0, A, A]}},
        "simulation": {"duration": 5.0, "step": 0.01, "integrator": "rk4"},
    }
    ts = simulate(scenario_from_data(data))

    def s(u):
        u = np.clip(u, 0.0, None)
        return u - np.sin(wn * u) / wn

    z = -(A / (wn**2 * t1)) * (s(ts.t) - s(ts.t - t1))
    np.testing.assert_allclose(ts.x_exact[0, :, 0], z, rtol=0, atol=1e-12)
    assert ts.max_error < 1e-8  # rk4 at 0.01 s beside it


# -- a base-excited sweep: transmissibility ------------------------------------------------


def base_sweep(zeta: float, ratio: dict) -> dict:
    return {
        "name": "isolation",
        "system": {"mass": 2.0, "natural_frequency": 3.0, "damping_ratio": zeta},
        "base": {"displacement": {"type": "harmonic", "amplitude": 0.01}},
        "sweep": {"ratio": ratio},
    }


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.2, 0.5, 1.0])
def test_a_1dof_transmissibility_is_the_closed_form_and_crosses_1_at_sqrt_2(zeta, tmp_path):
    from springmass.app.run import run_sweep

    root2 = math.sqrt(2.0)
    ratio = {"start": 0.0, "stop": 2 * root2, "points": 401}  # the middle point: sqrt(2)
    run_sweep(scenario_from_data(base_sweep(zeta, ratio)), tmp_path)
    c = read_csv(tmp_path / "isolation" / "sweep.csv")
    r = c["ratio"]
    two = (2 * zeta * r) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        T = np.sqrt(1 + two) / np.sqrt((1 - r**2) ** 2 + two)
        relative = r**2 / np.sqrt((1 - r**2) ** 2 + two)
    finite = np.isfinite(T)  # undamped: infinite at r = 1
    np.testing.assert_allclose(c["transmissibility_1"][finite], T[finite], rtol=1e-12, atol=0)
    np.testing.assert_allclose(c["relative_1"][finite], relative[finite], rtol=1e-12, atol=0)
    assert abs(r[200] - root2) < 1e-15
    assert c["transmissibility_1"][200] == pytest.approx(1.0, rel=1e-12)
    assert np.all(c["transmissibility_1"][1:200] > 1.0)  # amplified below sqrt(2)
    assert np.all(c["transmissibility_1"][201:] < 1.0)  # isolated above
    header = (tmp_path / "isolation" / "sweep.csv").read_text().splitlines()[0].split(",")
    assert header[5:7] == ["transmissibility_1", "relative_1"]  # after the phases


def test_a_base_sweep_needs_a_harmonic():
    data = base_sweep(0.1, {"start": 0.1, "stop": 2.0, "points": 10})
    data["base"] = {"acceleration": {"type": "table", "time": [0, 1], "values": [0, 1]}}
    with pytest.raises(ConfigError, match=r"\[base\] with `sweep:` must be a harmonic"):
        scenario_from_data(data)


def test_a_forced_sweep_keeps_its_columns(tmp_path):
    from springmass.app.run import run_sweep

    data = {
        "name": "forced",
        "system": {"mass": 1.0, "stiffness": 1.0, "damping": 0.1},
        "forcing": {"amplitude": 1.0},
        "sweep": {"ratio": {"start": 0.1, "stop": 2.0, "points": 10}},
    }
    run_sweep(scenario_from_data(data), tmp_path)
    header = (tmp_path / "forced" / "sweep.csv").read_text().splitlines()[0].split(",")
    assert not any(h.startswith(("transmissibility_", "relative_")) for h in header)
    # a forced one DOF has its wall's force instead (tests/test_support_force.py)
    assert header[5:7] == ["transmitted_force", "force_transmissibility"]


def test_a_displacement_record_off_the_step_grid_is_warned_of_in_one_line():
    from springmass.app.run import simulate

    t = np.arange(0.0, 1.0, 0.0137)  # 73 samples, none on the 0.01 s grid but the first
    ground = {
        "displacement": {
            "type": "table",
            "time": t.tolist(),
            "values": (0.01 * np.sin(3 * t)).tolist(),
        }
    }
    sim = {"duration": 2.0, "step": 0.01, "integrator": "rk4"}
    ts = simulate(scenario_from_data({"system": ONE_DOF, "base": ground, "simulation": sim}))
    assert ts.warnings == (
        "72 impulses are not on the step grid (step 0.01 s; the first at t = 0.0137 s): a "
        "fixed-step method applies each at the next step; give the record at the step's times "
        "to apply them on time",
    )


def test_a_ground_acceleration_may_be_any_load_shape():
    """A step of ground acceleration A at t0 on an undamped 1-DOF: z'' + w^2 z = -A, so
    z = -(A / w^2)(1 - cos w (t - t0)) after t0, exactly; a half-sine ground pulse is the
    forcing pulse -m A on the same system (the equivalent load), to rounding."""
    from springmass.app.run import simulate

    w, A, t0 = 3.0, 2.0, 0.25
    system = {"mass": 2.0, "natural_frequency": w}
    step = {"acceleration": {"type": "step", "amplitude": A, "start": t0}}
    ts = simulate(scenario_from_data({"system": system, "base": step, "simulation": SIM}))
    t = ts.t
    z = np.where(t >= t0, -(A / w**2) * (1 - np.cos(w * (t - t0))), 0.0)
    np.testing.assert_allclose(ts.x_exact[0, :, 0], z, rtol=0, atol=1e-12)
    pulse = {"type": "pulse", "shape": "half-sine", "amplitude": A, "duration": 0.3, "start": 0.1}
    ground = simulate(
        scenario_from_data({"system": system, "base": {"acceleration": pulse}, "simulation": SIM})
    )
    forced = {**pulse, "amplitude": -2.0 * A}  # -m A
    load = simulate(scenario_from_data({"system": system, "forcing": forced, "simulation": SIM}))
    np.testing.assert_allclose(ground.x_exact, load.x_exact, rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("base", "message"),
    [
        (
            {"displacement": {"type": "step", "amplitude": 0.01}},
            r"\[base\] a displacement given as a step is not supported",
        ),
        (
            {"acceleration": {"type": "step", "amplitude": [1.0, 2.0]}},
            r"\[base -> acceleration -> amplitude\] must be one number \[m/s\^2\]; got 2",
        ),
        (
            {
                "acceleration": {
                    "type": "pulse",
                    "shape": "half-sine",
                    "amplitude": 1,
                    "duration": 5,
                }
            },
            r"\[base -> acceleration",
        ),
    ],
)
def test_a_shaped_ground_motion_is_refused_where_it_cannot_be_one(base, message):
    with pytest.raises(ConfigError, match=message):
        scenario(base)


def test_a_shaped_ground_motion_is_summed_up_in_summary_json(tmp_path):
    """Regression (found at merge): summary.json's base key read a harmonic's omega from
    every ground motion that was not a table, so a pulse of ground acceleration crashed."""
    import json

    from springmass.app.run import run

    pulse = {"type": "pulse", "shape": "half-sine", "amplitude": 9.81, "duration": 0.05}
    s = scenario_from_data(
        {"name": "shock", "system": ONE_DOF, "base": {"acceleration": pulse}, "simulation": SIM}
    )
    run(s, tmp_path)
    base = json.loads((tmp_path / "shock" / "summary.json").read_text())["base"]
    assert base["form"] == "pulse" and base["acceleration"]["type"] == "pulse"
    assert base["acceleration"]["duration"] == 0.05


@pytest.mark.parametrize("figure", ["displacement_figure", "phase_figure", "energy_figure"])
def test_a_base_run_s_subtitle_names_the_ground_not_its_equivalent_load(figure, tmp_path):
    """The subtitle names the ground's acceleration (and the load applied beside it), not
    the equivalent load -M r a_g the run solves with: an earthquake is no 'forced' run."""
    import matplotlib.pyplot as plt

    from springmass.app.run import simulate
    from springmass.output import figures as plots

    record = {"acceleration": {"type": "table", "time": [0.0, 0.5, 1.0], "values": [0, 1, 0]}}
    pulse = {"type": "step", "amplitude": 4.0}
    for forcing, expected in ((None, ()), (pulse, ("forced: step F = 4 N",))):
        extra = {} if forcing is None else {"forcing": forcing}
        s = scenario(record, **extra)
        ts = simulate(s)
        words = (s.case.base, s.case.applied)
        args = (ts, "t", *words) if figure == "energy_figure" else (ts, "t", True, None, *words)
        fig = getattr(plots, figure)(*args)
        text = " ".join(t.get_text() for t in fig.texts)
        plt.close(fig)
        assert "base: recorded ground acceleration (3 samples, t = 0 to 1 s)" in text
        assert "recorded load" not in text
        for phrase in expected:
            assert phrase in text
