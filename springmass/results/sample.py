"""The result of a Monte Carlo study: every member's drawn values and metrics."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class SampleStudy:
    """Every member of a sampled study, in member order.

    Attributes
    ----------
    fields : tuple of str
        The drawn fields (``"system.stiffness"``), in the order of the study's ``vary:``.
    values : ndarray, shape (count, fields)
        Each member's drawn values, in the SI units of their fields.
    metrics : dict of str to ndarray, shape (count, n)
        Each metric per member and DOF: ``peak_amplitude`` [m], ``resonance_frequency``
        [rad/s] (``nan`` where a DOF has no peak inside the sweep's range),
        ``max_displacement`` [m], ``rms_displacement`` [m].
    """

    fields: tuple[str, ...]
    values: np.ndarray
    metrics: dict[str, np.ndarray]

    @property
    def count(self) -> int:
        return int(self.values.shape[0])

    @property
    def n_dof(self) -> int:
        return int(next(iter(self.metrics.values())).shape[1])
