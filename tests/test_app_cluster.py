"""A sampled study on a real Dask cluster: a ``distributed.LocalCluster`` of two worker
processes, the same bytes as the local pool, a worker killed mid-study, an unreachable
scheduler."""

from __future__ import annotations

import logging
import os
import signal
import threading
import time
from pathlib import Path

import pytest

distributed = pytest.importorskip(
    "distributed", reason='dask.distributed is not installed (pip install "springmass[dask]")'
)

from cli_runner import invoke  # noqa: E402

from springmass.app import batch  # noqa: E402
from springmass.app.cluster import DaskPool  # noqa: E402
from springmass.errors import SchedulerError  # noqa: E402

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
def cluster():
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.CRITICAL,
    ) as local:
        yield local


def _files(folder: Path) -> dict[str, bytes]:
    return {
        p.relative_to(folder).as_posix(): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.mark.slow  # two batches of a study and a cluster's start: ~10 s on a quiet machine
def test_a_study_on_the_cluster_is_byte_identical_to_the_local_run(cluster, tmp_path):
    config = tmp_path / "swept.yaml"
    config.write_text(SWEPT)
    local = batch.run([config], tmp_path / "local", jobs=2)
    remote = batch.run([config], tmp_path / "dask", jobs=1, scheduler=cluster.scheduler_address)
    assert not local.failures and not remote.failures
    assert _files(tmp_path / "dask") == _files(tmp_path / "local")


@pytest.mark.slow
def test_a_worker_killed_mid_study_loses_no_row(cluster, tmp_path):
    config = tmp_path / "simulated.yaml"
    config.write_text(SIMULATED)
    local = batch.run([config], tmp_path / "local", jobs=2)
    assert not local.failures
    client = distributed.Client(cluster.scheduler_address, set_as_default=False)
    killed = []

    def kill_a_busy_worker():  # as soon as a worker holds a batch, SIGKILL its process
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not killed:
            busy = [address for address, keys in client.processing().items() if keys]
            if busy:
                pids = client.run(os.getpid, workers=[busy[0]])
                os.kill(pids[busy[0]], signal.SIGKILL)
                killed.append(pids[busy[0]])
            time.sleep(0.05)

    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    try:
        remote = batch.run([config], tmp_path / "dask", jobs=1, scheduler=cluster.scheduler_address)
    finally:
        killer.join()
        client.close()
    assert killed, "no worker was busy to be killed"
    assert not remote.failures
    rows = (tmp_path / "dask" / "simulated" / "study_samples.csv").read_text().splitlines()
    assert [r.split(",")[0] for r in rows[1:]] == [str(i) for i in range(1, 257)]
    assert _files(tmp_path / "dask") == _files(tmp_path / "local")


def test_an_unreachable_scheduler_is_a_one_line_error(tmp_path, monkeypatch):
    with pytest.raises(
        SchedulerError,
        match=r"cannot reach the Dask scheduler at tcp://127\.0\.0\.1:9 within 0\.5 s",
    ):
        DaskPool("tcp://127.0.0.1:9", timeout=0.5)
    monkeypatch.setattr(DaskPool.__init__, "__defaults__", (0.5,))
    monkeypatch.setenv("SPRINGMASS_SCHEDULER", "tcp://127.0.0.1:9")
    result = invoke("batch", CONFIG, "--out", tmp_path)
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: cannot reach the Dask scheduler")
    assert not (tmp_path / "monte-carlo-isolator").exists()
