"""Monte Carlo studies: members computed in batches of a fixed size, vectorised over the
members of each batch, on the local process pool or a Dask cluster.

A batch is plain data (the members' stacked matrices, the grid, what to measure) and
:func:`run_batch` a pure function of it, so that any worker computes the same bytes. The
batch size depends on the scenario only (never on ``--jobs`` or the scheduler), and the
draws were made once at load time: the same seed gives the same files everywhere.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..ensemble import displacement_metrics, lowest_frequencies, stacked_peaks
from ..results import SampleStudy
from ..scenario import Scenario
from ..scenario.sample import SWEEP_METRICS

#: Frequencies x DOF of one batch's grid: the members of a batch of a sweep study are
#: this many divided by (points x DOF), so that a batch holds a few tens of MB.
BATCH_POINTS = 2**19
#: Most members of one batch.
MAX_BATCH = 8192
#: Members of one batch with time metrics (each one a time simulation).
SIMULATED_BATCH = 32


@dataclass(frozen=True, eq=False)
class SampleBatch:
    """Members ``start .. start + len(M) - 1`` (0-based) of a sampled study.

    ``omega`` [rad/s] is the sweep's grid, or with ``relative`` its ratios to each member's
    own lowest natural frequency; ``force`` [N] the sweep's amplitude vector. ``members``
    holds, for time metrics, each member's scenario document, its source and name.
    """

    index: int
    start: int
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    metrics: tuple[str, ...]
    force: np.ndarray | None = None
    omega: np.ndarray | None = None
    relative: bool = False
    members: tuple = ()


def batch_size(scenario: Scenario) -> int:
    """Members per batch: a function of the scenario alone."""
    study = scenario.study
    if any(m not in SWEEP_METRICS for m in study.metrics):
        return SIMULATED_BATCH
    points = scenario.case.omega.size
    return int(max(1, min(MAX_BATCH, BATCH_POINTS // (points * scenario.system.dof_count()))))


def batches(scenario: Scenario) -> list[SampleBatch]:
    """The study's members cut into batches of :func:`batch_size`, in member order."""
    members, case, study = scenario.sampled_members, scenario.case, scenario.study
    size = batch_size(scenario)
    metrics = tuple(study.metrics)
    sweep = scenario.sweep is not None and any(m in SWEEP_METRICS for m in metrics)
    relative = sweep and scenario.sweep.ratio is not None and scenario.sweep.reference_rad is None
    omega = None
    if sweep:
        omega = scenario.sweep.ratio.grid() if relative else case.omega
    simulated = any(m not in SWEEP_METRICS for m in metrics)
    out = []
    for index, start in enumerate(range(0, members.count, size)):
        part = slice(start, start + size)
        documents = ()
        if simulated:
            documents = tuple(
                (members.member_document(i), scenario.source, scenario.name)
                for i in range(start, min(start + size, members.count))
            )
        out.append(
            SampleBatch(
                index,
                start,
                members.M[part],
                members.C[part],
                members.K[part],
                metrics,
                case.force_amplitude if sweep else None,
                omega,
                relative,
                documents,
            )
        )
    return out


def run_batch(batch: SampleBatch) -> dict[str, np.ndarray]:
    """Every metric of the batch's members: ``{metric: array of shape (members, n)}``."""
    out = {}
    if batch.omega is not None:
        omega = np.broadcast_to(batch.omega, (batch.M.shape[0], batch.omega.size))
        if batch.relative:
            reference = lowest_frequencies(batch.M, batch.K)
            if not np.all(reference > 0):
                raise ValueError(
                    "a member has no natural frequency to take the sweep's ratios against; "
                    "give sweep.reference in rad/s"
                )
            omega = omega * reference[:, None]  # Range.grid's scaling, member by member
        peak, omega_peak = stacked_peaks(batch.M, batch.C, batch.K, batch.force, omega)
        out["peak_amplitude"], out["resonance_frequency"] = peak, omega_peak
    if batch.members:
        from ..scenario import scenario_from_data
        from .simulate import simulate

        rows = [
            displacement_metrics(simulate(scenario_from_data(doc, source, default_name=name)).x[0])
            for doc, source, name in batch.members
        ]
        out["max_displacement"] = np.array([r[0] for r in rows])
        out["rms_displacement"] = np.array([r[1] for r in rows])
    return {m: out[m] for m in batch.metrics}


def gather(scenario: Scenario, results: list[dict[str, np.ndarray]]) -> SampleStudy:
    """The study from its batches' results, in batch order."""
    members = scenario.sampled_members
    metrics = {m: np.concatenate([r[m] for r in results]) for m in scenario.study.metrics}
    return SampleStudy(members.fields, members.values, metrics)


def run_sample(
    scenario: Scenario, compute: Callable[[list[SampleBatch]], list] | None = None
) -> SampleStudy:
    """Every member's metrics; ``compute(batches) -> results`` in batch order (default:
    here, one batch after the other)."""
    work = batches(scenario)
    results = compute(work) if compute is not None else [run_batch(b) for b in work]
    return gather(scenario, results)
