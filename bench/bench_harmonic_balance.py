"""Harmonic-balance benchmark: 200-point continuations of Duffing oscillators, beside pyHarm.

Run by hand from the repository root (it is not part of CI)::

    python bench/bench_harmonic_balance.py            # about a minute with pyHarm
    python bench/bench_harmonic_balance.py --quick    # fewer repeats, no pyHarm

Problems (SI units), load ``F cos(omega t)``, ``H = 7`` harmonics, 64 AFT samples:

* 1-DOF Duffing ``x'' + 0.1 x' + x + 0.5 x^3 = 0.3 cos(omega t)``, omega from 0.5 to 2.5 rad/s:
  an S-curve with two turning points (about 1.262 and 1.556 rad/s);
* 2-DOF chain ``M = I``, ``K = [[2, -1], [-1, 1]]``, ``C = [[0.06, -0.02], [-0.02, 0.04]]``,
  a cubic spring 0.5 N/m^3 from DOF 1 to the ground, ``F = [0.08, 0]``, omega from 0.3 to
  2.5 rad/s (both resonances).

Each continuation is given a step so that it uses 200 points (``Settings(max_points=200,
step_max=...)``; the count is printed). Timed: ``follow`` alone (continuation, corrector,
fold refinement) and ``frequency_response`` (that plus Hill's stability of every point and
the result object). Targets: 1-DOF <= 1 s, 2-DOF <= 3 s, for the whole 200-point response
(continuation, stability and result: what ``springmass sweep`` computes); the verdict is of
that time.
Best of N wall times with ``time.perf_counter`` (and the CPU time of that run, by
``time.process_time``: on a loaded machine the wall time is the CPU time stretched by the
other processes) after a warm-up, garbage collection off; one BLAS thread, as the
``springmass`` command sets (its small matrices are fastest on one), unless the environment
says otherwise; the load average is printed beside.

pyHarm (``pip install pyharm-os``, a bench-only dependency of the ``bench`` extra) solves the
same 1-DOF S-curve (``nh = 7``, ``nti = 64``, arc-length corrector, tangent predictor, its
Newton-Raphson solver, ``ds_max = 0.05``); its own log is silenced, it is imported and run in
a temporary directory (it writes ``.pyHarm/context.json`` into the working directory), and
it is timed warm (its first run in a fresh environment also compiles, about a minute).
Agreement: the
residual of each pyHarm point in springmass' harmonic-balance equations, ``|R| / |F|``
(both truncate to the same harmonics and samples, so the two solve the same equations);
springmass' refined turning points beside pyHarm's points at each reversal of its omega
sequence (so to pyHarm's point spacing).
"""

from __future__ import annotations

import argparse
import gc
import logging
import os
import tempfile
import time
from collections.abc import Callable

for _variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")  # before numpy loads its BLAS (as the CLI does)

import numpy as np  # noqa: E402

from springmass.nonlinear.continuation import Settings, follow  # noqa: E402
from springmass.nonlinear.frequency_response import frequency_response  # noqa: E402
from springmass.nonlinear.harmonic_balance import HarmonicBalance  # noqa: E402
from springmass.system import LinearSystem  # noqa: E402


class Cubic:
    """``k3 (b . x)^3 b`` (the ``NonlinearForce`` protocol)."""

    def __init__(self, k3: float, b):
        self.k3, self.b = k3, np.asarray(b, dtype=float)

    def force(self, x, v):
        return (self.k3 * (x @ self.b) ** 3)[..., None] * self.b

    def jacobian(self, x, v):
        d2 = (x @ self.b) ** 2
        bb = np.outer(self.b, self.b)
        return (3 * self.k3 * d2)[..., None, None] * bb, np.zeros((*x.shape, len(self.b)))


ONE_DOF = dict(
    system=LinearSystem.single(1.0, 0.1, 1.0),
    force=Cubic(0.5, [1.0]),
    amplitude=[0.3],
    omega=(0.5, 2.5),
    target=1.0,
)
TWO_DOF = dict(
    system=LinearSystem(np.eye(2), [[0.06, -0.02], [-0.02, 0.04]], [[2.0, -1.0], [-1.0, 1.0]]),
    force=Cubic(0.5, [1.0, 0.0]),
    amplitude=[0.08, 0.0],
    omega=(0.3, 2.5),
    target=3.0,
)


def best_of(fn: Callable[[], object], repeats: int) -> tuple[float, float]:
    """Best wall time [s] of ``repeats`` calls after one warm-up call, gc disabled, and the
    CPU time [s] of that call."""
    fn()
    gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        times = []
        for _ in range(repeats):
            start, cpu = time.perf_counter(), time.process_time()
            fn()
            times.append((time.perf_counter() - start, time.process_time() - cpu))
    finally:
        if gc_was_enabled:
            gc.enable()
    return min(times)


def load_average() -> str:
    """The 1-minute load average (``os.getloadavg``) and the core count."""
    return f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores"


def settings_for_200_points(case) -> Settings:
    """The largest step (on a geometric grid) whose continuation reaches the end in <= 200."""
    problem = HarmonicBalance(case["system"], case["force"], case["amplitude"])
    for step_max in np.geomspace(0.05, 0.002, 40):
        s = Settings(max_points=200, step=min(0.01, step_max), step_max=step_max)
        path = follow(problem, *case["omega"], s)
        if not path.complete:
            break
        best = s
    return best


def bench_springmass(name: str, case, repeats: int) -> dict:
    s = settings_for_200_points(case)
    problem = HarmonicBalance(case["system"], case["force"], case["amplitude"])
    path = follow(problem, *case["omega"], s)
    t_follow = best_of(lambda: follow(problem, *case["omega"], s), repeats)
    t_full = best_of(
        lambda: frequency_response(
            case["system"], case["force"], case["amplitude"], *case["omega"], settings=s
        ),
        repeats,
    )
    r = frequency_response(
        case["system"], case["force"], case["amplitude"], *case["omega"], settings=s
    )
    ok = "yes" if t_full[0] <= case["target"] else "NO"
    print(
        f"{name:6s} points {len(path.omega):4d} (step_max {s.step_max:.4f})  follow "
        f"{t_follow[0]:6.3f} s (cpu {t_follow[1]:.3f})  with stability and result "
        f"{t_full[0]:6.3f} s (cpu {t_full[1]:.3f})  target <= {case['target']:.0f} s {ok}  "
        f"folds {', '.join(f'{w:.6f}' for w in r.jump_frequencies)} rad/s  "
        f"unstable points {int((~r.stable).sum())}  [{load_average()}]"
    )
    return {"settings": s, "result": r, "problem": problem}


def _run_pyharm(case, repeats: int):
    """``(points, best time [s], ds_max)`` of pyHarm's continuation, or ``None`` without it."""
    try:
        import pyHarm
    except ImportError as exc:
        print(f"pyHarm  not installed ({exc}); pip install pyharm-os")
        return None
    logging.disable(logging.CRITICAL)  # pyHarm logs every fold and step

    def run(ds_max):
        maestro = pyHarm.Maestro(pyharm_input(case, ds_max))
        maestro.operate()
        return np.array([s.x for s in maestro.nls["FRF"].SolList if s.flag_accepted])

    ds_max = 0.05
    return run(ds_max), best_of(lambda: run(ds_max), repeats), ds_max


def pyharm_input(case, ds_max: float) -> dict:
    S = case["system"]
    linsys = {"M": S.M.copy(), "C": S.C.copy(), "K": S.K.copy(), "G": 0 * S.M}
    w0, w1 = case["omega"]
    return {
        "analysis": {
            "FRF": {
                "study": "frf",
                "puls_inf": w0,
                "puls_start": w0,
                "puls_sup": w1,
                "ds0": min(0.01, ds_max),
                "ds_min": 1e-8,
                "ds_max": ds_max,
                "sign_ds": 1,
                "verbose": False,
                "stepsizer": "acceptance",
                "predictor": "tangent",
                "corrector": "arc_length",
                "stopper": "bounds",
                "solver": "NewtonRaphson",
            }
        },
        "system": {"type": "Base", "nh": 7, "nti": 64},
        "substructures": {"sub1": {"matrix": linsys, "ndofs": 1}},
        "connectors": {
            "loading": {
                "type": "CosinusForcing",
                "connect": {"sub1": [0]},
                "dirs": [0],
                "amp": float(case["amplitude"][0]),
            },
            "cubic": {
                "type": "CubicSpring",
                "connect": {"sub1": [0]},
                "dirs": [0],
                "k": float(case["force"].k3),
            },
        },
    }


def bench_pyharm(case, ours: dict, repeats: int) -> None:
    # pyHarm writes its state (.pyHarm/context.json) into the working directory, from import on
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as scratch:
        os.chdir(scratch)
        try:
            timed = _run_pyharm(case, repeats)
        finally:
            os.chdir(here)
    if timed is None:
        return
    X, (t, t_cpu), ds_max = timed
    omega = X[:, -1]
    problem = ours["problem"]
    residual = (
        max(float(np.linalg.norm(problem.residual(x[:-1], float(x[-1])))) for x in X)
        / problem.residual_scale
    )
    d = np.sign(np.diff(omega))
    reversals = np.flatnonzero(d[1:] != d[:-1]) + 1
    theirs = [omega[i] for i in reversals]
    mine = ours["result"].jump_frequencies
    fold_error = (
        max(abs(a - b) / b for a, b in zip(theirs, mine)) if len(theirs) == len(mine) else None
    )
    print(
        f"pyHarm points {len(X):4d} (ds_max {ds_max})  operate {t:6.3f} s (cpu {t_cpu:.3f})  "
        f"[{load_average()}]  folds "
        f"{', '.join(f'{w:.6f}' for w in theirs)} rad/s (its points nearest the folds: "
        f"relative difference {fold_error if fold_error is None else f'{fold_error:.1e}'})"
    )
    print(
        f"        agreement: pyHarm's points in springmass' harmonic-balance equations, "
        f"largest |R| / |F| = {residual:.1e}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats, no pyHarm")
    args = parser.parse_args()
    repeats = 2 if args.quick else 5
    ours = bench_springmass("1-DOF", ONE_DOF, repeats)
    bench_springmass("2-DOF", TWO_DOF, repeats)
    if not args.quick:
        bench_pyharm(ONE_DOF, ours, 2)


if __name__ == "__main__":
    main()
