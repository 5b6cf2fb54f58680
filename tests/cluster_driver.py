"""Run by ``test_app_cluster`` in a child process: a ``distributed.LocalCluster`` of two
worker processes computes each study given, the second with a worker killed mid-study.

A child, because a cluster leaves Dask's threads behind in the process that ran it, and the
test process must stay single-threaded for the forking tests that follow it.

Usage: python cluster_driver.py OUT STUDY.yaml [KILLED.yaml]; prints one JSON line.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import sys
import threading
import time
from pathlib import Path

import distributed

from springmass.app import batch


def _kill_a_busy_worker(address: str, killed: list[int], stop: threading.Event) -> None:
    """As soon as a worker holds a batch, SIGKILL its process."""
    with distributed.Client(address, set_as_default=False) as client:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not killed and not stop.is_set():
            busy = [worker for worker, keys in client.processing().items() if keys]
            if busy:
                pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
            time.sleep(0.05)


def main(out: Path, studies: list[Path]) -> dict:
    failures, killed = [], []
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.CRITICAL,
    ) as cluster:
        for index, study in enumerate(studies):
            stop = threading.Event()
            killer = None
            if index == 1:
                args = (cluster.scheduler_address, killed, stop)
                killer = threading.Thread(target=_kill_a_busy_worker, args=args)
                killer.start()
            try:
                report = batch.run([study], out, jobs=1, scheduler=cluster.scheduler_address)
            finally:
                stop.set()
                if killer is not None:
                    killer.join()
            failures += [o.error for o in report.failures]
    return {"failures": failures, "killed": killed}


if __name__ == "__main__":
    print(json.dumps(main(Path(sys.argv[1]), [Path(p) for p in sys.argv[2:]])))
