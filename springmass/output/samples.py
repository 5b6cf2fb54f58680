"""The files of a Monte Carlo study (``study: sample:``).

``study_samples.csv`` (one row per member, in member order)
    ``member,<drawn fields>,<metric>_1..<metric>_n`` per metric named in ``metrics:``:
    ``member`` the 1-based index, each drawn field in its SI unit (the field's own),
    ``peak_amplitude`` [m], ``resonance_frequency`` [rad/s] (``nan`` for a DOF whose
    largest response is at an end of the sweep's range), ``max_displacement`` and
    ``rms_displacement`` [m] of the first initial state.

``study_summary.json``
    The draw (count, seed, distributions) and, for each drawn field and each metric per
    DOF: ``mean``, ``std`` (with ``ddof = 1``), ``std_error`` of the mean, percentiles
    ``p5``, ``p50``, ``p95`` (numpy's linear interpolation) over the members where it is
    finite, and that ``count``.

``study_histograms.png``, ``study_scatter.png``
    See :mod:`.figures.samples`.
"""

from __future__ import annotations

import numpy as np

from ..results import SampleStudy
from ..scenario import Scenario
from ..scenario.sample import METRIC_UNITS, field_unit
from .render import Deferred, png
from .tables import csv_bytes, json_bytes

#: The files of a sampled study.
SAMPLE_FILES = (
    "study_samples.csv",
    "study_summary.json",
    "study_histograms.png",
    "study_scatter.png",
)
PERCENTILES = (5, 50, 95)


def statistics(values: np.ndarray) -> dict:
    """Mean, std, standard error and percentiles of the finite ``values``, and their count."""
    finite = np.asarray(values, dtype=float)
    finite = finite[np.isfinite(finite)]
    if finite.size < 2:
        return {"count": int(finite.size)}
    std = float(np.std(finite, ddof=1))
    percentiles = np.percentile(finite, PERCENTILES)
    return {
        "count": int(finite.size),
        "mean": float(np.mean(finite)),
        "std": std,
        "std_error": std / np.sqrt(finite.size),
        **{f"p{p}": float(v) for p, v in zip(PERCENTILES, percentiles)},
    }


def samples_csv(study: SampleStudy) -> bytes:
    """``study_samples.csv`` (see the module docstring)."""
    header = ["member", *study.fields]
    columns = [np.arange(1, study.count + 1), *study.values.T]
    for name, data in study.metrics.items():
        header += [f"{name}_{j + 1}" for j in range(data.shape[1])]
        columns += list(data.T)
    return csv_bytes(header, columns)


def sample_summary(scenario: Scenario, study: SampleStudy) -> dict:
    """``study_summary.json`` (see the module docstring)."""
    sample = scenario.study.sample
    return {
        "count": study.count,
        "seed": sample.seed,
        "vary": {
            path: {**spec.model_dump(), "unit": field_unit(path)}
            for path, spec in sample.vary.items()
        },
        "values": {path: statistics(study.values[:, i]) for i, path in enumerate(study.fields)},
        "metrics": {
            name: {
                "unit": METRIC_UNITS[name],
                "dof": [statistics(data[:, j]) for j in range(data.shape[1])],
            }
            for name, data in study.metrics.items()
        },
    }


def sample_files(scenario: Scenario, study: SampleStudy) -> dict[str, bytes | Deferred]:
    """Every file of a sampled study: no figure or time series per member."""
    from .figures import samples as plots

    title = scenario.title or scenario.name
    return {
        "study_samples.csv": Deferred(samples_csv, (study,)),
        "study_summary.json": json_bytes(sample_summary(scenario, study)),
        "study_histograms.png": png(plots.histogram_figure, study, title),
        "study_scatter.png": png(plots.scatter_figure, study, title),
    }
