"""The exact reference under non-harmonic loads: engine time beside scipy.signal.lsim.

Run by hand from the repository root (it is not part of CI)::

    python bench/bench_loads.py            # about ten seconds
    python bench/bench_loads.py --quick    # fewer repetitions

The issue-11 target is 1-DOF, 20,001 output times, ``exact`` with a table load <= 5 ms
(engine only). The 1-DOF system is ``x'' + 0.2 x' + 1.01 x = f(t)`` on a 0.01 grid;
``scipy.signal.lsim`` (first-order hold, the same exact discretisation, stepped in a Python
loop) is timed on the same table as the baseline, and its answer is compared with ours.
Timings are best-of-N with ``time.perf_counter`` after a warm-up, garbage collection off.
"""

from __future__ import annotations

import argparse
import gc
import os
import time
from collections.abc import Callable

import numpy as np

from springmass.integrators.exact_loads import exact_load_trajectory
from springmass.loads import Impulse, LoadSum, Pulse, Ramp, Step, Table
from springmass.system import HarmonicForce, LinearSystem

TARGET_TABLE_S = 5e-3
ONE = LinearSystem.single(1.0, 0.2, 1.01)
GRID = np.arange(20_001) * 0.01


def best_of(fn: Callable[[], object], reps: int) -> float:
    fn()
    enabled = gc.isenabled()
    gc.disable()
    try:
        times = []
        for _ in range(reps):
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
    finally:
        if enabled:
            gc.enable()
    return min(times)


def fmt(seconds: float) -> str:
    return f"{seconds * 1e3:8.3f} ms"


def lsim_baseline(values: np.ndarray) -> tuple[float, np.ndarray]:
    from scipy.signal import lsim

    A, B = ONE.state_matrices()
    system = (A, B, np.eye(2), np.zeros((2, 1)))
    y0 = [1.0, 0.0]
    start = time.perf_counter()
    _, _, states = lsim(system, values, GRID, X0=y0, interp=True)
    return time.perf_counter() - start, states.T


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    reps = 10 if parser.parse_args().quick else 50
    print(f"load average {os.getloadavg()[0]:.2f}; best of {reps}; 20,001 output times")
    y0 = np.array([[1.0], [0.0]])
    record = np.sin(0.7 * GRID) + 0.3 * np.sin(5.3 * GRID)
    on_grid = Table(GRID, record)
    coarse = np.arange(4_001) * 0.05 + 0.003  # a 4,000-sample record off the output grid
    off_grid = Table(coarse, np.sin(0.7 * coarse))
    cases = {
        "1-DOF table on the output grid": (ONE, on_grid, y0),
        "1-DOF table off the grid (4,001 samples)": (ONE, off_grid, y0),
        "1-DOF step between output times": (ONE, Step([1.0], start=12.345), y0),
        "1-DOF half-sine pulse + impulse": (
            ONE,
            LoadSum([Pulse([5.0], 0.05, start=0.1, shape="half-sine"), Impulse([1.0], 3.3)]),
            y0,
        ),
        "1-DOF harmonic force (as a load)": (ONE, HarmonicForce([1.0], 1.3), y0),
    }
    three = LinearSystem.chain([1.0, 1.0, 1.0], [400.0, 300.0, 200.0], [0.4, 0.3, 0.2])
    cases["3-DOF 4,001-sample record off the grid"] = (
        three,
        Table(coarse, np.sin(np.outer(np.sin(coarse), [1.0, 0.5, 0.25]))),
        np.zeros((6, 1)),
    )
    cases["3-DOF ramp + table + harmonic"] = (
        three,
        LoadSum(
            [
                Ramp([1.0, 0.0, 0.0], rise_time=2.5),
                Table(GRID, np.outer(record, [0.0, 1.0, 0.0])),
                HarmonicForce([0.0, 0.0, 1.0], 9.0),
            ]
        ),
        np.zeros((6, 1)),
    )
    print(f"{'case':45s} {'exact_load_trajectory':>22s}")
    timings = {}
    for name, (system, load, start) in cases.items():
        timings[name] = best_of(
            lambda system=system, load=load, start=start: exact_load_trajectory(
                system, load, start, GRID
            ),
            reps if "off the grid" not in name else max(3, reps // 10),
        )
        print(f"{name:45s} {fmt(timings[name]):>22s}")
    ours = exact_load_trajectory(ONE, on_grid, y0, GRID)[:, :, 0]
    seconds, theirs = lsim_baseline(record)
    gap = np.max(np.abs(ours - theirs)) / np.max(np.abs(theirs))
    table = timings["1-DOF table on the output grid"]
    ok = "ok" if table <= TARGET_TABLE_S else "SLOW"
    print()
    print(f"table on the grid: {fmt(table)}  target <= {fmt(TARGET_TABLE_S)}  {ok}")
    print(f"scipy.signal.lsim (FOH, one call): {fmt(seconds)}; max relative gap {gap:.2e}")


if __name__ == "__main__":
    main()
