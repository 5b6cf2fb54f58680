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


@pytest.fixture
def unreadable(monkeypatch):
    """``unreadable(path)``: reading ``path`` fails with PermissionError, as it does for a
    user without the right; the tests run as root, whom ``chmod 000`` does not stop."""
    import pathlib

    real_open = pathlib.Path.open
    denied_paths = set()

    def denied(self, *args, **kwargs):
        if self in denied_paths:
            raise PermissionError(13, "Permission denied", str(self))
        return real_open(self, *args, **kwargs)

    monkeypatch.setattr(pathlib.Path, "open", denied)
    return denied_paths.add
