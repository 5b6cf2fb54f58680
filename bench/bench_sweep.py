"""Frequency-response benchmark: springmass' engine beside numpy and python-control, one run.

Run by hand from the repository root (it is not part of CI)::

    python bench/bench_sweep.py                         # about half a minute
    python bench/bench_sweep.py --quick                 # fewer repeats and samples
    python bench/bench_sweep.py --control-chain-points 1000   # python-control on the whole
                                                               # chain sweep (~10 minutes)

Two problems, each solved as ``X(omega) = (K - omega^2 M + i omega C)^-1 F``:

* the paper's 2-DOF system ``M = diag(2, 3)``, ``K = [[2, -1], [-1, 1]]``,
  ``C = [[0.003, -0.001], [-0.001, 0.001]]``, ``F = [2, 1]`` at 100,000 frequencies;
* a chain of 1000 unit masses between two walls, springs 1e4 N/m, dashpots 0.1 N s/m in
  the springs and 0.1 N s/m to the ground, ``F`` on the first mass, at 1000 frequencies
  from 0 to 220 rad/s (past the band edge 200 rad/s).

Timings are best-of-N with ``time.perf_counter`` after a warm-up, garbage collection off;
the baselines are measured in the same run, so a busy machine slows both sides alike.
python-control (``pip install control``, a bench-only dependency) gets the state-space
form ``A = [[0, I], [-M^-1 K, -M^-1 C]]``, ``B = [0; M^-1] F``, ``C = [I 0]``, ``D = 0``.
Without slycot it solves one dense ``2n x 2n`` system per frequency, about a second each
for the chain, so by default it is timed on a subset of the chain frequencies and the
per-frequency cost is extrapolated (the loop is linear in the number of frequencies).

Accuracy is the largest relative error per entry against one dense ``np.linalg.solve`` per
frequency, over the entries above 1e-8 of the largest entry at that frequency.
"""

from __future__ import annotations

import argparse
import gc
import time
from collections.abc import Callable

import numpy as np

from springmass.frequency.stiffness import DynamicStiffness, frequency_response
from springmass.frequency.tridiagonal import _batched_thomas_is_cheaper
from springmass.modal import modal_analysis
from springmass.system import LinearSystem, chain_matrix

TWO_DOF_TARGET_S = 10e-3
CHAIN_TARGET_S = 0.2
ACCURACY_TARGET = 1e-9
ENTRY_FLOOR = 1e-8


def best_of(fn: Callable[[], object], repeats: int) -> float:
    """Best wall time [s] of ``repeats`` calls after one warm-up call, gc disabled."""
    fn()
    gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            fn()
            times.append(time.perf_counter() - start)
    finally:
        if gc_was_enabled:
            gc.enable()
    return min(times)


def once(fn: Callable[[], object]) -> tuple[float, object]:
    start = time.perf_counter()
    out = fn()
    return time.perf_counter() - start, out


def dense_loop(system: LinearSystem, force: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """The textbook loop: one ``np.linalg.solve`` per frequency, shape (k, n)."""
    out = np.empty((omega.size, system.n_dof), dtype=complex)
    for i, w in enumerate(omega):
        out[i] = np.linalg.solve(system.K - w * w * system.M + 1j * w * system.C, force)
    return out


def max_relative_error(x: np.ndarray, reference: np.ndarray) -> float:
    big = np.abs(reference) > ENTRY_FLOOR * np.max(np.abs(reference), axis=1, keepdims=True)
    return float(np.max(np.abs(x[big] - reference[big]) / np.abs(reference[big])))


def control_model(system: LinearSystem, force: np.ndarray):
    """python-control state-space model with the load as its single input, or None."""
    try:
        import control
    except ImportError:
        return None
    n = system.n_dof
    A, B = system.state_matrices()
    output = np.hstack([np.eye(n), np.zeros((n, n))])
    return control.ss(A, (B @ force.real)[:, None], output, np.zeros((n, 1)))


def control_response(model, omega: np.ndarray) -> np.ndarray:
    import control

    assert np.all(np.diff(omega) > 0), "python-control sorts the frequencies it is given"
    # shape [output, input, frequency] -> [frequency, dof]
    return control.frequency_response(model, omega).complex[:, 0, :].T


def status(ok: bool) -> str:
    return "ok" if ok else "MISSED"


def line(label: str, seconds: float, extra: str = "") -> None:
    print(f"  {label:<52s} {seconds * 1e3:10.2f} ms  {extra}")


def time_engine(
    engine, system, force, omega, repeats: int, target: float, first: str = "", then: str = ""
) -> float:
    """Print the engine's time against ``target`` [s] and the public function's beside it;
    return the engine's. ``first``/``then`` prefix the two lines."""
    t_engine = best_of(lambda: engine.solve(omega), repeats)
    t_public = best_of(lambda: frequency_response(system, force, omega), repeats)
    line(
        f"{first}springmass engine (DynamicStiffness.solve)",
        t_engine,
        f"target {target * 1e3:.0f} ms: {status(t_engine <= target)}",
    )
    line(f"{then}springmass frequency_response (with validation)", t_public)
    return t_engine


def two_dof(repeats: int) -> None:
    system = LinearSystem(
        np.diag([2.0, 3.0]), [[0.003, -0.001], [-0.001, 0.001]], [[2.0, -1.0], [-1.0, 1.0]]
    )
    force = np.array([2.0, 1.0])
    omega = np.linspace(1e-3, 2.5, 100_000)
    engine = DynamicStiffness(system, force.astype(complex))
    print(f"\n(a-c) paper 2-DOF system, {omega.size:,} frequencies (path: {engine.kind})")
    t_engine = time_engine(engine, system, force, omega, repeats, TWO_DOF_TARGET_S, "(a) ", "    ")
    t_loop, reference = once(lambda: dense_loop(system, force, omega))
    line("(b) numpy loop of np.linalg.solve", t_loop, f"x{t_loop / t_engine:.0f} slower")
    ours = frequency_response(system, force, omega)
    model = control_model(system, force)
    if model is None:
        print("  (c) python-control not installed: pip install control")
    else:
        t_ctrl, x_ctrl = once(lambda: control_response(model, omega))
        line("(c) python-control frequency_response", t_ctrl, f"x{t_ctrl / t_engine:.0f} slower")
    err = max_relative_error(ours, reference)
    print(f"(e) accuracy vs dense, all {omega.size:,} frequencies:")
    print(f"      springmass      {err:.2e}  target {ACCURACY_TARGET:.0e}: {status(err <= 1e-9)}")
    if model is not None:
        print(f"      python-control  {max_relative_error(x_ctrl, reference):.2e}")


def _gtsv_path(engine: DynamicStiffness, omega: np.ndarray, batched: bool) -> np.ndarray:
    """The engine with the tridiagonal cost model overridden (both paths pivot)."""
    import springmass.frequency.tridiagonal as frequency

    saved = frequency._batched_thomas_is_cheaper
    frequency._batched_thomas_is_cheaper = lambda n, k: batched
    try:
        return engine.solve(omega)
    finally:
        frequency._batched_thomas_is_cheaper = saved


def chain_system(n: int) -> LinearSystem:
    damping = chain_matrix(np.full(n + 1, 0.1), n) + 0.1 * np.eye(n)
    return LinearSystem(np.eye(n), damping, chain_matrix(np.full(n + 1, 1e4), n))


def chain(repeats: int, dense_points: int, control_points: int) -> None:
    n = 1000
    system = chain_system(n)
    force = np.zeros(n)
    force[0] = 1.0
    omega = np.linspace(0.0, 220.0, 1000)
    engine = DynamicStiffness(system, force.astype(complex))
    how = "batched Thomas" if _batched_thomas_is_cheaper(n, omega.size) else "LAPACK zgtsv loop"
    print(
        f"\n(d) chain of {n} masses, {omega.size} frequencies (path: {engine.kind}, pivoted, {how})"
    )
    time_engine(engine, system, force, omega, repeats, CHAIN_TARGET_S)
    ours = frequency_response(system, force, omega)

    def forced_batched():
        return _gtsv_path(engine, omega, batched=True)

    t_batched = best_of(forced_batched, max(repeats // 4, 2))
    line("springmass, batched-Thomas path forced (pivoted)", t_batched)
    x_batched = forced_batched()

    # near-resonance frequencies (exact for the uniform fixed-fixed chain) + an even spread
    modes = 200.0 * np.sin(np.array([1, 2, 3, 10, 100, 500, 999, 1000]) * np.pi / (2 * n + 2))
    picks = np.unique(np.linspace(0, omega.size - 1, max(dense_points - modes.size, 2)).astype(int))
    subset = np.sort(np.concatenate([omega[picks], modes]))  # python-control sorts omega
    t_dense, reference = once(lambda: dense_loop(system, force, subset))
    line(
        f"numpy np.linalg.solve loop, {subset.size} frequencies",
        t_dense,
        f"-> {t_dense / subset.size * omega.size:.1f} s for {omega.size} (extrapolated)",
    )
    model = control_model(system, force)
    if model is None:
        print("  python-control not installed: pip install control")
    elif control_points >= omega.size:
        t_ctrl, x_all = once(lambda: control_response(model, omega))
        line("python-control frequency_response (timed once)", t_ctrl)
        on_grid = np.isin(subset, omega)
        ctrl_err = max_relative_error(x_all[np.isin(omega, subset)], reference[on_grid])
        ctrl_count = int(on_grid.sum())
    else:
        ctrl_pick = np.unique(np.linspace(0, subset.size - 1, control_points).astype(int))
        t_ctrl, x_ctrl = once(lambda: control_response(model, subset[ctrl_pick]))
        line(
            f"python-control frequency_response, {ctrl_pick.size} frequencies",
            t_ctrl,
            f"-> {t_ctrl / ctrl_pick.size * omega.size:.0f} s for {omega.size} (extrapolated)",
        )
        ctrl_err, ctrl_count = max_relative_error(x_ctrl, reference[ctrl_pick]), ctrl_pick.size
    err = max_relative_error(engine.solve(subset), reference)
    print(f"(e) accuracy vs dense on {subset.size} frequencies (incl. 8 natural frequencies):")
    print(f"      springmass      {err:.2e}  target {ACCURACY_TARGET:.0e}: {status(err <= 1e-9)}")
    print(
        f"      batched Thomas vs LAPACK zgtsv, all {omega.size}: "
        f"{max_relative_error(x_batched, ours):.2e}"
    )
    if model is not None:
        print(f"      python-control  {ctrl_err:.2e} ({ctrl_count} frequencies)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats and samples")
    parser.add_argument(
        "--control-chain-points",
        type=int,
        default=None,
        help="chain frequencies given to python-control (default 10, quick 3; 1000 = all)",
    )
    args = parser.parse_args()
    repeats = 5 if args.quick else 20
    control_points = args.control_chain_points or (3 if args.quick else 10)
    control_points = min(max(control_points, 1), 1000)
    print("springmass frequency-response benchmark (best of", repeats, "after a warm-up)")
    modal = modal_analysis(
        LinearSystem(
            np.diag([2.0, 3.0]), [[0.003, -0.001], [-0.001, 0.001]], [[2.0, -1.0], [-1.0, 1.0]]
        )
    )
    print("paper system natural frequencies [rad/s]:", np.round(modal.natural_frequencies, 6))
    two_dof(repeats)
    chain(repeats, dense_points=12 if args.quick else 30, control_points=control_points)


if __name__ == "__main__":
    main()
