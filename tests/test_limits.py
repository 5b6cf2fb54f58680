"""The limits that keep a scenario's work proportional to its file (springmass.scenario):
values written, DOF of the dense engines, title length; and a large chain's cheap check."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.errors import ConfigError
from springmass.scenario import (
    MAX_DOF,
    MAX_TITLE_LENGTH,
    MAX_VALUES,
    scenario_from_data,
)


def chain(n: int, **sections) -> dict:
    return {
        "system": {"chain": {"masses": [1.0] * n, "springs": [100.0] * (n + 1)}},
        **sections,
    }


def refusal(data: dict) -> ConfigError:
    with pytest.raises(ConfigError) as info:
        scenario_from_data(data, "limits.yaml")
    return info.value


@pytest.mark.parametrize("n", [2000, 20_000])
def test_a_chain_beyond_the_limit_is_refused_before_its_matrices_are_built(monkeypatch, n):
    """Regression: validating 2,000 masses took 85 s (the eigenvalues of the 4,000 x 4,000
    state matrix, three of 2,000 x 2,000 for definiteness) and 20,000 exhausted memory
    (dense 20,000^2 matrices). Both are refused now before anything is built, after reading
    the file only (bench/bench_validate.py times it)."""
    import springmass.system

    def no_matrices(*args, **kwargs):
        raise AssertionError("the matrices were built")

    monkeypatch.setattr(springmass.system, "chain_matrix", no_matrices)
    monkeypatch.setattr(np.linalg, "eigvals", no_matrices)
    error = refusal(chain(n, simulation={"duration": 1.0, "step": 0.1}))
    assert len(error.problems) == 1
    (problem,) = error.problems
    assert problem.path == ("system", "chain", "masses")
    assert problem.message.startswith(f"has {n:,} masses, more than the limit of {MAX_DOF} DOF")


@pytest.mark.parametrize("analysis", ["simulation", "sweep"])
def test_a_system_of_more_dof_than_the_limit_is_refused(analysis):
    """Regression: a 2,000-mass chain took 85 s to validate; its sweep would take hours."""
    n = MAX_DOF + 1
    sections = {
        "simulation": {"simulation": {"duration": 1.0, "step": 0.1}},
        "sweep": {
            "forcing": {"amplitude": [1.0] * n},
            "sweep": {"reference": 1.0, "ratio": {"start": 0.5, "stop": 2.0, "points": 10}},
        },
    }[analysis]
    (problem,) = refusal(chain(n, **sections)).problems
    assert problem.path == ("system", "chain", "masses")
    assert problem.message.startswith(f"has {n} masses, more than the limit of {MAX_DOF} DOF")
    eye = np.eye(n).tolist()
    (problem,) = refusal({"system": {"mass": eye, "stiffness": eye}, **sections}).problems
    assert problem.path == ("system", "mass")
    assert problem.message.startswith(f"is {n}x{n}, more than the limit of {MAX_DOF} DOF")


@pytest.mark.parametrize(
    "data, path, fragment",
    [
        (  # 200 initial states of 10^6 points
            {
                "system": {"mass": 1.0, "stiffness": 1.0},
                "initial": [{"displacement": 1.0}] * 200,
                "simulation": {"duration": 99_999.9, "step": 0.1},
            },
            ("simulation", "step"),
            "1 DOF x 1,000,000 output times x 200 initial states = 200,000,000 values",
        ),
        (  # a 200-member study of 10^6 points
            {
                "system": {"mass": 1.0, "stiffness": 1.0, "damping": 0.1},
                "study": {"vary": {"system.damping": {"start": 0.1, "stop": 1, "points": 200}}},
                "simulation": {"duration": 99_999.9, "step": 0.1},
            },
            ("simulation", "step"),
            "x 200 study members = 200,000,000 values",
        ),
        (  # a 100-DOF sweep at 100,000 points (500 DOF are over the DOF limit)
            chain(
                100,
                forcing={"amplitude": [1.0] + [0.0] * 99},
                sweep={"reference": 1.0, "ratio": {"start": 0.1, "stop": 2, "points": 100_000}},
            ),
            ("sweep", "ratio", "points"),
            "100 DOF x 100,000 frequencies = 10,000,000 values to write, over the limit of "
            "1,000,000; use at most 10,000 points",
        ),
    ],
)
def test_values_written_beyond_the_limit_are_refused_with_the_way_under_it(data, path, fragment):
    (problem,) = refusal(data).problems
    assert problem.path == path
    assert fragment in problem.message
    assert f"over the limit of {MAX_VALUES:,}" in problem.message


def test_the_suggested_step_keeps_a_run_under_the_values_limit():
    """The printed step, taken as written, is accepted: it is rounded up, not to nearest."""
    import re

    data = {
        "system": {"mass": 1.0, "stiffness": 1.0},
        "initial": [{"displacement": 1.0}] * 3,
        "simulation": {"duration": 100.0, "step": 2.5e-4},
    }
    (problem,) = refusal(data).problems
    step = float(re.search(r"step of at least ([0-9.e+-]+) s", problem.message).group(1))
    scenario_from_data({**data, "simulation": {"duration": 100.0, "step": step}}, "ok.yaml")


def test_exactly_the_values_limit_is_accepted():
    data = {
        "system": {"mass": [[1.0, 0.0], [0.0, 1.0]], "stiffness": [[2.0, -1.0], [-1.0, 2.0]]},
        "initial": [{"displacement": [1.0, 0.0]}] * 5,
        "simulation": {"duration": MAX_VALUES / 10 - 1.0, "step": 1.0},
    }
    scenario_from_data(data, "ok.yaml")  # 2 DOF x 100,000 times x 5 states
    data["simulation"]["duration"] += 1.0
    with pytest.raises(ConfigError, match=f"over the limit of {MAX_VALUES:,}"):
        scenario_from_data(data, "over.yaml")


def test_a_long_title_is_refused():
    """Regression: a 100,000-character title took 25 s to draw (or crashed)."""
    base = {"system": {"mass": 1.0, "stiffness": 1.0}, "simulation": {"duration": 1, "step": 0.1}}
    scenario_from_data({**base, "title": "x" * MAX_TITLE_LENGTH}, "ok.yaml")
    (problem,) = refusal({**base, "title": "word " * 20_000}).problems
    assert problem.path == ("title",)
    assert problem.message.startswith(f"has 100,000 characters, more than the limit of {200}")


def test_the_core_refuses_a_simulation_beyond_its_dof_limit_before_any_work(monkeypatch):
    """The API is bounded too: integrate() refuses more than MAX_SIMULATION_DOF at once
    (2,000 DOF took 20 exponentials of 4,002 x 4,002 matrices, 2.5 GB)."""
    import springmass.simulation as simulation
    from springmass.system import LinearSystem

    n = simulation.MAX_SIMULATION_DOF + 1
    system = LinearSystem.chain(np.ones(n), np.ones(n + 1))
    monkeypatch.setattr(simulation, "modal_analysis", lambda s: pytest.fail("work was done"))
    with pytest.raises(ValueError, match=f"`system` has {n} DOF; a time simulation handles at"):
        simulation.integrate(system, None, np.zeros((1, n)), np.zeros((1, n)), 1.0, 0.1)


def test_a_sweep_points_override_is_held_to_the_values_limit():
    """Regression: `springmass sweep --points N` replaced the file's grid after validation,
    so 100 DOF x 100,000 points passed although the file could not hold them."""
    n = 100
    data = chain(
        n,
        forcing={"amplitude": [1.0] + [0.0] * (n - 1)},
        sweep={"reference": 1.0, "ratio": {"start": 0.5, "stop": 2.0, "points": 100}},
    )
    scenario = scenario_from_data(data, "override.yaml")
    system = scenario.system_model()
    assert scenario.sweep_grid(system, points=MAX_VALUES // n)[0].size == MAX_VALUES // n
    with pytest.raises(ConfigError, match=r"overridden to 100,000 points, gives 100 DOF x 100,0"):
        scenario.sweep_grid(system, points=100_000)
