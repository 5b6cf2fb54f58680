"""Engine time of the fixed-step methods under a recorded (table) load, issue 11's targets.

Run by hand from the repository root (it is not part of CI)::

    python bench/bench_general_loads.py            # about ten seconds
    python bench/bench_general_loads.py --quick    # fewer repetitions

Two problems, each solved by ``method.integrate`` on an ``InitialValueProblem`` (engine
time only: no reference, no checks, no files):

1. 1-DOF ``x'' + 0.2 x' + 1.01 x = f(t)``, 20,001 output times at 0.01 s, ``f`` a table of
   20,001 samples of a smoothed random signal (fixed seed): ``rk4`` (target <= 5 ms);
2. a 3-storey shear building (storey mass 1e5 kg, storey stiffness 1.5e8 N/m, Rayleigh
   damping of 5 % in the first two modes) under ``-M r a_g(t)``, ``a_g`` a 4,000-sample
   record at 0.01 s (an enveloped, smoothed random process, fixed seed), 4,000 output
   times: ``newmark`` (target <= 10 ms).

Each is timed with the ``map`` engine (the default) and, for information, the ``loop``
engine, whose answer the map must match to rounding (printed). Best of N after a warm-up,
garbage collection off.
"""

from __future__ import annotations

import argparse
import gc
import time

import numpy as np

from springmass.integrators import get_method
from springmass.integrators.methods import InitialValueProblem
from springmass.loads import Table
from springmass.system import LinearSystem

SETTINGS = {"rtol": 1e-9, "atol": 1e-12, "max_evaluations": 300_000}


def smoothed_noise(rng: np.random.Generator, k: int, width: int = 25) -> np.ndarray:
    """``k`` samples of white noise smoothed by a moving average of ``width``, unit peak."""
    raw = np.convolve(rng.normal(size=k + width), np.ones(width) / width, mode="valid")[:k]
    return raw / np.max(np.abs(raw))


def one_dof_problem() -> InitialValueProblem:
    system = LinearSystem.single(1.0, 0.2, 1.01)
    t = np.arange(20_001) * 0.01
    load = Table(t, smoothed_noise(np.random.default_rng(1), t.size)[:, None])
    return InitialValueProblem(system, load, np.array([[1.0], [0.0]]), t, 0.01)


def shear_building_problem() -> InitialValueProblem:
    m, k = 1e5, 1.5e8
    M = m * np.eye(3)
    K = k * np.array([[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]])
    w = np.sqrt(np.linalg.eigvalsh(np.linalg.solve(M, K)))[:2]
    alpha, beta = np.linalg.solve(
        [[1 / (2 * w[0]), w[0] / 2], [1 / (2 * w[1]), w[1] / 2]], [0.05, 0.05]
    )
    record_t = np.arange(4_000) * 0.01
    envelope = np.minimum(record_t / 2.0, 1.0) * np.exp(-np.maximum(record_t - 10.0, 0.0) / 8.0)
    a_g = 3.0 * envelope * smoothed_noise(np.random.default_rng(2), record_t.size, width=5)
    load = Table(record_t, -np.outer(a_g, M @ np.ones(3)))  # -M r a_g, r = (1, 1, 1)
    system = LinearSystem(M, alpha * M + beta * K, K)
    return InitialValueProblem(system, load, np.zeros((6, 1)), record_t, 0.01)


def best_time(call, repeats: int) -> float:
    call()  # warm-up: imports, factorisations, caches
    gc.disable()
    try:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            call()
            times.append(time.perf_counter() - start)
    finally:
        gc.enable()
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    repeats = 5 if parser.parse_args().quick else 30
    cases = [
        ("1-DOF, 20,001 steps, table load", one_dof_problem(), "rk4", 5e-3),
        ("3-DOF, 4,000-sample record", shear_building_problem(), "newmark", 10e-3),
    ]
    header = ("problem", "method", "map", "target", "ok?", "loop", "map-loop")
    print("{:36} {:8} {:>9} {:>8} {:>4} {:>9} {:>9}".format(*header))
    for label, problem, name, target in cases:
        method = get_method(name)

        def run(engine, method=method, problem=problem):
            return method.integrate(problem, engine=engine, **SETTINGS)

        fast = best_time(lambda: run("map"), repeats)
        slow = best_time(lambda: run("loop"), max(repeats // 10, 1))
        a, b = run("map").states, run("loop").states
        agreement = np.max(np.abs(a - b)) / np.max(np.abs(b))
        ok = "yes" if fast <= target else "NO"
        print(
            f"{label:36} {name:8} {fast * 1e3:7.2f}ms {target * 1e3:6.0f}ms {ok:>4} "
            f"{slow * 1e3:7.1f}ms {agreement:9.1e}"
        )


if __name__ == "__main__":
    main()
