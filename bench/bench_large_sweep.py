"""Sweeps of large chains: time and peak memory of ``springmass.frequency.sweep``.

Run by hand from the repository root (it is not part of CI)::

    python bench/bench_large_sweep.py                  # 10, 100, 1,000 DOF
    python bench/bench_large_sweep.py --dofs 10 100 1000 10000   # 10,000: ~0.6 GB, ~1 min

The problem (issue 12): a chain of ``n`` unit masses between two walls, springs 1e4 N/m,
dashpots 0.1 N s/m in the springs (``C = 1e-5 K``: proportional damping), a unit force on
the first mass, 1,000 frequencies from 0 to 1.1 times the band edge 200 rad/s (every mode
inside the sweep). The sweep is the one ``springmass sweep`` runs, with its resonance
report: the peaks, half-power points and antiresonances of the default DOFs (every DOF up
to 20 DOF, the loaded one above) and one resonance per mode. It is the hard case: so light
a damping that nearly every mode is a peak of its own on the loaded DOF (806 of 1,000;
3,944 of 10,000), each refined on the exact response at ``O(n)`` per evaluation, so that
the whole costs ``O(n^2)``.

Each size runs in a fresh process (so that its peak RSS is its own): the wall time of
``LinearSystem.chain`` (its tridiagonal bands, checked on the elements; no ``n x n``
matrix unless a dense engine asks) and of one ``sweep`` call, then the peak of Python
allocations during a second, traced sweep (tracemalloc, which sees numpy's buffers) and
the process's peak resident set size. Targets: 1,000 DOF <= 0.5 s, 10,000 DOF <= 5 s,
memory linear in DOF x points.
The machine is shared: the load average is printed with the table, and numbers are one
run, not a best-of.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
import tracemalloc

TARGETS_S = {1000: 0.5, 10000: 5.0}
POINTS = 1000


def one(n: int) -> dict:
    """Measure one chain of ``n`` masses; a dict of the figures."""
    import numpy as np

    from springmass.frequency import sweep
    from springmass.system import LinearSystem

    start = time.perf_counter()
    system = LinearSystem.chain(np.ones(n), np.full(n + 1, 1e4), np.full(n + 1, 0.1))
    build = time.perf_counter() - start
    force = np.zeros(n)
    force[0] = 1.0
    omega = np.linspace(0.0, 220.0, POINTS)
    start = time.perf_counter()
    sw = sweep(system, force, omega)
    elapsed = time.perf_counter() - start
    tracemalloc.start()  # a second sweep for memory: tracing slows numpy's small arrays
    sweep(system, force, omega)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return {
        "n": n,
        "build_s": build,
        "sweep_s": elapsed,
        "peak_mb": peak / 2**20,
        "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "dofs": len(sw.dofs),
        "resonances": len(sw.resonances),
        "antiresonances": len(sw.antiresonances),
        "modes": len(sw.mode_resonances),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--dofs", type=int, nargs="+", default=[10, 100, 1000])
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one is not None:
        print(json.dumps(one(args.one)))
        return
    load = os.getloadavg()
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "unset")
    print(
        f"chain sweeps, {POINTS:,} points; load average {load[0]:.1f} {load[1]:.1f} "
        f"{load[2]:.1f} on {os.cpu_count()} cores; OPENBLAS_NUM_THREADS={threads}"
    )
    head = (
        f"{'DOF':>6} {'build s':>8} {'sweep s':>8} {'target':>7} {'peak MB':>8} {'RSS MB':>7} "
        f"{'DOFs':>5} {'peaks':>6} {'notches':>7} {'modes':>6}"
    )
    print(head)
    print("-" * len(head))
    for n in args.dofs:
        done = subprocess.run(
            [sys.executable, __file__, "--one", str(n)], capture_output=True, text=True
        )
        if done.returncode != 0:
            print(f"{n:>6} failed: {done.stderr.strip().splitlines()[-1]}")
            continue
        r = json.loads(done.stdout)
        target = TARGETS_S.get(n)
        mark = "" if target is None else f"{target:g}{'' if r['sweep_s'] <= target else ' !'}"
        print(
            f"{n:>6} {r['build_s']:>8.3f} {r['sweep_s']:>8.3f} {mark:>7} {r['peak_mb']:>8.1f} "
            f"{r['rss_mb']:>7.0f} {r['dofs']:>5} {r['resonances']:>6} "
            f"{r['antiresonances']:>7} {r['modes']:>6}"
        )
    print("! : over the target")


if __name__ == "__main__":
    main()
