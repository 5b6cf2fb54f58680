"""A fitted convergence order far from the method's own gets a warning in ``compare``:
in the Comparison's warnings (so in summary.json) and on stderr."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from cli_runner import invoke

from springmass.app.compare import compare_scenario
from springmass.comparison import FAR_ORDER, far_order_warning
from springmass.results import OrderFit
from springmass.scenario import load_scenario

CONFIGS = Path(__file__).resolve().parent.parent / "configs"


def _method(fitted, nominal=1, name="euler"):
    steps = np.array([0.1, 0.05, 0.025])
    return SimpleNamespace(
        name=name,
        fitted_order=fitted,
        expected_order=nominal,
        steps=steps,
        fit=OrderFit(fitted, 1.0, (True, True, True)),
    )


@pytest.mark.parametrize(
    "fitted, nominal, far",
    [
        (1.06, 1, False),
        (1.25, 1, False),  # exactly a quarter off: not far
        (1.26, 1, True),
        (0.7, 1, True),
        (3.1, 4, False),
        (2.9, 4, True),
        (5.2, 4, True),
        (None, 1, False),  # no fit: nothing to compare
        (1.9, None, False),  # no nominal order (lsoda)
    ],
)
def test_the_rule_is_a_quarter_of_the_order(fitted, nominal, far):
    assert FAR_ORDER == 0.25
    warning = far_order_warning(_method(fitted, nominal))
    assert (warning is not None) == far
    if far:
        assert warning.startswith(f"euler: fitted order {fitted:.2f} is far from its order")
        assert "over steps 0.1 ... 0.025 s" in warning


@pytest.fixture(scope="module")
def two_dof():
    """The paper's 2-DOF system, whose euler fits 1.42 over the default steps."""
    scenario = load_scenario(CONFIGS / "two-dof.yaml")
    return compare_scenario(scenario, ["euler", "rk4", "verlet"], repeats=1)


def test_two_dof_euler_warns_and_the_well_behaved_do_not(two_dof):
    assert two_dof["euler"].fitted_order == pytest.approx(1.42, abs=0.01)
    far = [w for w in two_dof.warnings if "is far from its order" in w]
    assert len(far) == 1 and far[0].startswith("euler: fitted order 1.42 is far from its order 1")
    assert two_dof["rk4"].fitted_order == pytest.approx(4.0, abs=0.05)
    assert two_dof["verlet"].fitted_order == pytest.approx(2.0, abs=0.05)


def test_the_paper_case_fits_every_order_without_a_warning():
    scenario = load_scenario(CONFIGS / "underdamped.yaml")
    c = compare_scenario(scenario, ["euler", "euler-cromer", "rk4", "verlet", "newmark"], repeats=1)
    assert not [w for w in c.warnings if "is far from its order" in w]


def test_the_warning_is_on_stderr_and_in_the_summary(tmp_path):
    result = invoke(
        "compare", CONFIGS / "two-dof.yaml", "--integrators", "euler", "--out", tmp_path
    )
    assert result.exit_code == 0, result.output
    line = "warning: two-dof: euler: fitted order 1.42 is far from its order 1"
    assert any(x.startswith(line) for x in result.stderr.splitlines())
    assert not any(x.startswith("warning") for x in result.stdout.splitlines())
    summary = json.loads((tmp_path / "two-dof" / "compare" / "summary.json").read_text())
    assert any(w.startswith("euler: fitted order 1.42 is far") for w in summary["warnings"])
