"""The public API's entry points (springmass.simulate, sweep, modal_analysis) check what
they are given by name."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import springmass

CONFIGS = Path(__file__).parent.parent / "configs"


@pytest.mark.parametrize("points", [-1, 0, 2, 1.5, 3.0, "a", True, 10**9])
def test_sweep_points_are_checked_by_name(points):
    """Issue 9, item 9: points=-1 gave numpy's 'Number of samples', 1.5 a TypeError, and
    10**9 was accepted (minutes and gigabytes); the file's own rule holds for the API."""
    scenario = springmass.load_scenario(CONFIGS / "two-dof.yaml")
    with pytest.raises(ValueError, match=r"`points` must be a whole number from 3 to 100,000"):
        springmass.sweep(scenario, points)


def test_sweep_points_override_the_files():
    scenario = springmass.load_scenario(CONFIGS / "two-dof.yaml")
    assert springmass.sweep(scenario, np.int64(7)).omega.size == 7
