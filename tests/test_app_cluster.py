"""A sampled study on a real Dask cluster: a ``distributed.LocalCluster`` of two worker
processes (run by :mod:`cluster_driver` in a child process), the same bytes as the local
pool, a worker killed mid-study, an unreachable scheduler."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip(
    "distributed", reason='dask.distributed is not installed (pip install "springmass[dask]")'
)

from springmass.app import batch

CONFIG = Path(__file__).parent.parent / "configs" / "monte-carlo-isolator.yaml"

#: A small sweep study: 600 members in 3 batches (262 members of 2,000 frequencies each).
SWEPT = """\
system: {chain: {masses: [1.0, 0.1], springs: [100.0, 5.0], dampers: [0.2, 0.05]}}
forcing: {amplitude: [1.0, 0.0]}
sweep: {ratio: {start: 0.2, stop: 3.0, points: 2000}}
study:
  sample:
    count: 600
    seed: 3
    vary:
      system.chain.springs.1: {lognormal: {median: 5.0, sigma: 0.1}}
      system.chain.masses.1: {uniform: {low: 0.08, high: 0.12}}
  metrics: [peak_amplitude, resonance_frequency]
"""

#: A study of time metrics: 8 batches of 32 simulated members, a few seconds of work.
SIMULATED = """\
system: {natural_frequency: 10.0, damping_ratio: 0.05}
initial: {displacement: 1.0, velocity: 0.0}
forcing: {amplitude: 1.0, frequency: 7.0}
simulation: {duration: 10.0, step: 0.01, integrator: rk4}
study:
  sample:
    count: 256
    seed: 5
    vary:
      system.natural_frequency: {lognormal: {median: 10.0, sigma: 0.1}}
      system.damping_ratio: {uniform: {low: 0.02, high: 0.08}}
  metrics: [max_displacement, rms_displacement]
"""


@pytest.fixture(scope="module")
def on_the_cluster(tmp_path_factory):
    """Both studies run here on the local pool, and on a LocalCluster in a child process
    (:mod:`cluster_driver`), the second with a worker killed mid-study."""
    work = tmp_path_factory.mktemp("cluster")
    studies = [work / "swept.yaml", work / "simulated.yaml"]
    for path, text in zip(studies, (SWEPT, SIMULATED)):
        path.write_text(text)
    local = batch.run(studies, work / "local", jobs=2)
    assert not local.failures
    driver = Path(__file__).with_name("cluster_driver.py")
    done = subprocess.run(
        [sys.executable, str(driver), str(work / "dask"), *map(str, studies)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return work, json.loads(done.stdout.strip().splitlines()[-1])


def _files(folder: Path) -> dict[str, bytes]:
    return {
        p.relative_to(folder).as_posix(): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.mark.slow  # a cluster's start and two studies: ~20 s on a quiet machine
def test_a_study_on_the_cluster_is_byte_identical_to_the_local_run(on_the_cluster):
    work, result = on_the_cluster
    assert result["failures"] == []
    assert _files(work / "dask" / "swept") == _files(work / "local" / "swept")


@pytest.mark.slow
def test_a_worker_killed_mid_study_loses_no_row(on_the_cluster):
    work, result = on_the_cluster
    assert result["killed"], "no worker was busy to be killed"
    assert result["failures"] == []
    rows = (work / "dask" / "simulated" / "study_samples.csv").read_text().splitlines()
    assert [r.split(",")[0] for r in rows[1:]] == [str(i) for i in range(1, 257)]
    assert _files(work / "dask" / "simulated") == _files(work / "local" / "simulated")


def test_an_unreachable_scheduler_is_a_one_line_error(tmp_path):
    # in a child process: a failed Client leaves Dask's event-loop thread behind, and this
    # process must stay single-threaded for the forking tests that follow
    code = (
        "import sys; from springmass.app import cluster; "
        "cluster.DaskPool.__init__.__defaults__ = (0.5,); "
        "from springmass.cli import main; "
        f"sys.argv = ['springmass', 'batch', {str(CONFIG)!r}, '--out', {str(tmp_path)!r}]; main()"
    )
    env = {**os.environ, "SPRINGMASS_SCHEDULER": "tcp://127.0.0.1:9"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert done.returncode == 2
    lines = (done.stdout + done.stderr).strip().splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith(
        "error: cannot reach the Dask scheduler at tcp://127.0.0.1:9 within 0.5 s"
    )
    assert not (tmp_path / "monte-carlo-isolator").exists()
