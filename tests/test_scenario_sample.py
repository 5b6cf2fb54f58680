"""``study: sample:``: the draws, their statistics against closed forms, and every refusal."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.app.sample import run_sample
from springmass.errors import ConfigError
from springmass.scenario import scenario_from_data
from springmass.scenario.sample import MAX_SAMPLE_COUNT


def _isolator(
    vary, count=4000, seed=7, metrics=("peak_amplitude", "resonance_frequency"), **system
):
    return {
        "system": system or {"mass": 10.0, "natural_frequency": 60.0, "damping_ratio": 0.05},
        "forcing": {"amplitude": 100.0},
        "sweep": {"frequency": {"start": 5.0, "stop": 200.0, "points": 200}},
        "study": {"sample": {"count": count, "seed": seed, "vary": vary}, "metrics": list(metrics)},
    }


def _refusal(data) -> str:
    with pytest.raises(ConfigError) as info:
        scenario_from_data(data)
    return "\n".join(p.format("f.yaml") for p in info.value.problems)


def test_lognormal_natural_frequency_gives_the_closed_form_resonances():
    # omega_n lognormal (median 60, sigma 0.1) is k = m omega_n^2 lognormal (median 36 kN/m,
    # sigma 0.2); with zeta fixed every member resonates at omega_n sqrt(1 - 2 zeta^2) with
    # the peak F / (2 zeta k sqrt(1 - zeta^2)); log of the resonance is normal with mean
    # log(60 sqrt(1 - 2 zeta^2)) and std 0.1, and E[1/k] = exp(0.2^2 / 2) / 36,000.
    zeta, count = 0.05, 4000
    scenario = scenario_from_data(
        _isolator({"system.natural_frequency": {"lognormal": {"median": 60.0, "sigma": 0.1}}})
    )
    study = run_sample(scenario)
    omega_n = study.values[:, 0]
    k = 10.0 * omega_n**2
    resonance = study.metrics["resonance_frequency"][:, 0]
    peak = study.metrics["peak_amplitude"][:, 0]
    np.testing.assert_allclose(resonance, omega_n * np.sqrt(1 - 2 * zeta**2), rtol=1e-7)
    np.testing.assert_allclose(peak, 100.0 / (2 * zeta * k * np.sqrt(1 - zeta**2)), rtol=1e-12)
    median = 60.0 * np.sqrt(1 - 2 * zeta**2)
    assert abs(np.mean(np.log(resonance)) - np.log(median)) < 4 * 0.1 / np.sqrt(count)
    assert abs(np.std(np.log(resonance), ddof=1) - 0.1) < 4 * 0.1 / np.sqrt(2 * (count - 1))
    mean_peak = 100.0 / (2 * zeta * np.sqrt(1 - zeta**2)) * np.exp(0.2**2 / 2) / 36000.0
    assert abs(np.mean(peak) - mean_peak) < 4 * np.std(peak, ddof=1) / np.sqrt(count)


def test_normal_and_uniform_draws_have_their_moments():
    scenario = scenario_from_data(
        _isolator(
            {
                "system.stiffness": {"normal": {"mean": 36000.0, "std": 1000.0}},
                "system.damping": {"uniform": {"low": 40.0, "high": 80.0}},
            },
            mass=10.0,
            stiffness=36000.0,
            damping=60.0,
        )
    )
    values = scenario.sampled_members.values
    count = values.shape[0]
    assert abs(values[:, 0].mean() - 36000.0) < 4 * 1000.0 / np.sqrt(count)
    uniform_std = 40.0 / np.sqrt(12)
    assert abs(values[:, 1].mean() - 60.0) < 4 * uniform_std / np.sqrt(count)
    assert values[:, 1].min() >= 40.0 and values[:, 1].max() < 80.0
    # the stacked matrices are the members' own
    np.testing.assert_array_equal(scenario.sampled_members.K[:, 0, 0], values[:, 0])
    np.testing.assert_array_equal(scenario.sampled_members.C[:, 0, 0], values[:, 1])


def test_a_seed_gives_the_same_draws_and_another_seed_others():
    vary = {"system.natural_frequency": {"lognormal": {"median": 60.0, "sigma": 0.1}}}
    one = scenario_from_data(_isolator(vary, count=50, seed=3)).sampled_members.values
    again = scenario_from_data(_isolator(vary, count=50, seed=3)).sampled_members.values
    other = scenario_from_data(_isolator(vary, count=50, seed=4)).sampled_members.values
    np.testing.assert_array_equal(one, again)
    assert not np.array_equal(one, other)
    np.testing.assert_array_equal(
        one[:, 0], 60.0 * np.exp(0.1 * np.random.default_rng(3).standard_normal(50))
    )


def test_a_chain_entry_is_drawn_by_index():
    data = {
        "system": {
            "chain": {"masses": [1.0, 0.2], "springs": [100.0, 20.0], "dampers": [0.5, 0.1]}
        },
        "forcing": {"amplitude": [1.0, 0.0]},
        "sweep": {"ratio": {"start": 0.2, "stop": 3.0, "points": 300}},
        "study": {
            "sample": {
                "count": 20,
                "seed": 1,
                "vary": {"system.chain.springs.1": {"lognormal": {"median": 20.0, "sigma": 0.2}}},
            },
            "metrics": ["peak_amplitude", "resonance_frequency"],
        },
    }
    scenario = scenario_from_data(data)
    members = scenario.sampled_members

    for i in (0, 7):
        member = scenario_from_data(members.member_document(i))
        system = member.case.system
        np.testing.assert_array_equal(members.K[i], system.K)
        np.testing.assert_array_equal(members.C[i], system.C)
        np.testing.assert_array_equal(members.M[i], system.M)
    study = run_sample(scenario)
    assert study.metrics["peak_amplitude"].shape == (20, 2)
    # the ratios are to each member's own lowest mode: a member's sweep finds the same peak
    from springmass.app.sweep import sweep

    sw = sweep(scenario_from_data(members.member_document(3)))
    top = max((r for r in sw.resonances if r.dof == 1), key=lambda r: r.amplitude)
    np.testing.assert_allclose(study.metrics["peak_amplitude"][3, 0], top.amplitude, rtol=1e-9)
    np.testing.assert_allclose(study.metrics["resonance_frequency"][3, 0], top.omega, rtol=1e-6)


def test_time_metrics_of_a_free_vibration():
    # x0 = 1, no damping: max |x| = 1 (at t = 0) and rms -> 1/sqrt(2) over many periods
    data = {
        "system": {"natural_frequency": 10.0, "damping_ratio": 0.0},
        "initial": {"displacement": 1.0, "velocity": 0.0},
        "simulation": {"duration": 20.0, "step": 0.01, "integrator": "exact"},
        "study": {
            "sample": {
                "count": 5,
                "seed": 2,
                "vary": {"system.natural_frequency": {"uniform": {"low": 8.0, "high": 12.0}}},
            },
            "metrics": ["max_displacement", "rms_displacement"],
        },
    }
    study = run_sample(scenario_from_data(data))
    np.testing.assert_allclose(study.metrics["max_displacement"][:, 0], 1.0, rtol=1e-12)
    np.testing.assert_allclose(study.metrics["rms_displacement"][:, 0], 1 / np.sqrt(2), rtol=0.01)


def test_a_normal_that_reaches_negative_stiffness_is_refused_at_load():
    text = _refusal(
        _isolator(
            {"system.stiffness": {"normal": {"mean": 100.0, "std": 60.0}}},
            mass=1.0,
            stiffness=100.0,
            damping=1.0,
        )
    )
    assert "[study -> sample -> vary -> system.stiffness]" in text
    assert "draws break the field's rule (must be >= 0" in text
    assert "refused rather than truncated" in text and "lognormal" in text


@pytest.mark.parametrize(
    ("sample", "message"),
    [
        ({"count": MAX_SAMPLE_COUNT + 1}, "must be from 2 to 1,000,000 members"),
        ({"count": 1}, "must be from 2 to 1,000,000 members"),
        ({"seed": -1}, "must be a whole number from 0 to 2^63 - 1"),
        ({"vary": {"system.mass": {"normal": {"mean": 1.0, "std": 0.0}}}}, "must be > 0"),
        (
            {"vary": {"system.mass": {"uniform": {"low": 2.0, "high": 1.0}}}},
            "must be greater than low",
        ),
        ({"vary": {"system.mass": {"lognormal": {"median": -1.0, "sigma": 0.1}}}}, "must be > 0"),
        ({"vary": {"system.mass": {"gamma": {"k": 1.0}}}}, "must be one distribution"),
        (
            {"vary": {"forcing.amplitude": {"normal": {"mean": 1.0, "std": 0.1}}}},
            "cannot be sampled",
        ),
        (
            {"vary": {"system.stiffness": {"normal": {"mean": 1.0, "std": 0.1}}}},
            "with the first member's draws",
        ),
    ],
)
def test_bad_samples_are_refused(sample, message):
    data = _isolator(
        {"system.natural_frequency": {"lognormal": {"median": 60.0, "sigma": 0.1}}}, count=10
    )
    data["study"]["sample"].update(sample)
    assert message in _refusal(data)


def test_metrics_are_required_and_need_their_analysis():
    data = _isolator(
        {"system.natural_frequency": {"lognormal": {"median": 60.0, "sigma": 0.1}}}, count=10
    )
    del data["study"]["metrics"]
    assert "[study -> metrics] is required by sample" in _refusal(data)
    data["study"]["metrics"] = ["max_displacement"]
    assert "max_displacement is measured on the simulation" in _refusal(data)
    data["study"]["vary"] = {"system.damping_ratio": [0.1]}
    assert "give either vary:" in _refusal(data)


def test_an_index_beyond_the_chain_is_refused():
    data = {
        "system": {"chain": {"masses": [1.0], "springs": [100.0]}},
        "forcing": {"amplitude": 1.0},
        "sweep": {"ratio": {"start": 0.2, "stop": 3.0, "points": 30}},
        "study": {
            "sample": {
                "count": 5,
                "seed": 1,
                "vary": {"system.chain.springs.3": {"uniform": {"low": 1.0, "high": 2.0}}},
            },
            "metrics": ["peak_amplitude"],
        },
    }
    assert "there is no list entry 3 to vary" in _refusal(data)


def test_an_undamped_sample_has_no_finite_peak():
    data = _isolator(
        {"system.natural_frequency": {"lognormal": {"median": 60.0, "sigma": 0.1}}}, count=10
    )
    data["system"]["damping_ratio"] = 0.0
    assert "has no damping at all: its peaks are infinite" in _refusal(data)


def test_time_metrics_are_limited():
    data = {
        "system": {"natural_frequency": 10.0, "damping_ratio": 0.1},
        "initial": {"displacement": 1.0},
        "simulation": {"duration": 1.0, "step": 0.01},
        "study": {
            "sample": {
                "count": 10_000,
                "seed": 2,
                "vary": {"system.natural_frequency": {"uniform": {"low": 8.0, "high": 12.0}}},
            },
            "metrics": ["max_displacement"],
        },
    }
    assert "more than the limit of 5,000 (each member is a time simulation)" in _refusal(data)


def test_a_sampled_unbalance_sweep_is_refused_not_solved_with_a_constant_force():
    """Regression (found at merge): the members' closed form applies a constant force, so an
    unbalance's peaks would have been those of F, not of m_e omega^2."""
    data = _isolator(
        {"system.natural_frequency": {"lognormal": {"median": 60.0, "sigma": 0.1}}}, count=10
    )
    data["forcing"] = {"type": "unbalance", "mass_eccentricity": 0.01, "frequency": 50.0}
    assert "of an unbalance's sweep is not supported" in _refusal(data)


def test_sampled_sweep_metrics_of_a_nonlinear_system_are_refused():
    data = _isolator(
        {"system.natural_frequency": {"lognormal": {"median": 60.0, "sigma": 0.1}}}, count=10
    )
    data["nonlinear"] = [{"type": "cubic_spring", "dof": 1, "coefficient": 1.0e6}]
    assert "sweep metrics of a system with `nonlinear:` forces are not supported" in _refusal(data)
