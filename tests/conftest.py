"""Shared fixtures: the paper's systems and a CLI runner."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

from springmass.system import LinearSystem


@pytest.fixture
def paper_two_dof() -> LinearSystem:
    """The paper's 2-DOF system: M = diag(2, 3), K = [[2, -1], [-1, 1]], C non-proportional."""
    return LinearSystem([[2, 0], [0, 3]], [[0.003, -0.001], [-0.001, 0.001]], [[2, -1], [-1, 1]])
