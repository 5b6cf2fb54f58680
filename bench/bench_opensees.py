"""Base excitation and a pulse load: springmass beside OpenSees (openseespy), side by side.

Run by hand from the repository root (it is not part of CI)::

    pip install -e .[bench]                 # openseespy, bench-only
    python bench/bench_opensees.py          # about fifteen seconds
    python bench/bench_opensees.py --quick  # fewer repeats

Three problems, each solved by springmass's ``newmark`` (average acceleration) and
``exact`` (the matrix exponential of the piecewise-linear load) and by OpenSees's
``integrator('Newmark', 0.5, 0.25)`` on the same grid:

(a) a 1-DOF oscillator (T = 0.5 s, 5 % damping, m = 1 kg) under the shipped record
    ``configs/records/synthetic-ground-motion.csv`` (4,000 samples at 0.01 s), on the
    record's grid: OpenSees ``UniformExcitation`` with a ``Path`` time series, a
    ``zeroLength`` spring and ``rayleigh(2 zeta omega, 0, 0, 0)`` (for one DOF that is
    exactly ``c``);
(b) the 3-storey shear building of ``configs/shear-building-earthquake.yaml`` under that
    record, 8,000 steps of 0.005 s as the config runs it: three floor nodes on ``zeroLength``
    storey springs, and 5 % damping in every mode as the config asks. springmass builds it
    as ``C = M Phi diag(2 zeta omega) Phi^T M`` (:func:`springmass.damping.modal_damping`);
    OpenSees as ``eigen('-fullGenLapack', 3)`` then ``modalDamping(0.05)``, which is the
    same matrix. For information the common OpenSees alternative, Rayleigh damping with
    5 % in modes 1 and 2, is run too: it gives mode 3 more than 5 % (printed), so its peaks
    differ from the config's problem by that much. Three pitfalls follow, each a wrong
    answer that OpenSees gives without an error: ``modalDamping`` in a ``BandGeneral``
    system (the coupling outside the band is lost) or an ``UmfPack`` one (outside the
    elements' sparsity pattern: it diverges), and Rayleigh damping on ``zeroLength``
    elements without ``-doRayleigh 1`` (their stiffness-proportional part is left out);
(c) a 1-DOF oscillator (m = 1 kg, f_n = 1 Hz, 2 % damping) under a half-sine pulse of
    100 N and 0.5 s from t = 0.1 s, 2,001 steps of 0.01 s: OpenSees a ``Plain`` pattern
    with a ``Path`` series of the pulse sampled on the grid (what Newmark reads of any load),
    springmass the :class:`~springmass.loads.Pulse` itself.

Reported per problem: peak |relative displacement| of each solver, and the largest
difference of the displacement histories relative to the exact peak; OpenSees Newmark and
springmass ``newmark`` solve the same recurrence, so they must agree to rounding, and both
differ from ``exact`` by Newmark's period error.

Timing: the solve only, best of N after a warm-up, garbage collection off. springmass:
``method.integrate(problem)`` on a built problem (no YAML, reference or files). OpenSees:
the model is rebuilt before each timed call (not timed) and the timed part is either
``analyze(n, dt)`` once with a binary ``Node`` recorder writing the displacements to a
file (whole doubles; OpenSees's fastest way to keep a history) or, as most openseespy
scripts do, ``analyze(1, dt)`` in a Python loop reading ``nodeDisp`` after each step. Both
OpenSees variants use ``algorithm('Linear', '-factorOnce')`` (a linear model: one
factorisation for the whole run) and ``system('FullGeneral')`` (modal damping couples every
DOF). Import times are measured once, in fresh processes.

On a busy machine numpy's multi-threaded OpenBLAS can slow springmass's ``newmark`` ten
times: the two ``scipy.linalg.lu_solve`` calls that build its one-step map (on an n x n
matrix) each waited ~9 ms for OpenBLAS's threads in a profile at load 9 on 2 cores. Run
with ``OPENBLAS_NUM_THREADS=1`` for figures that hold (the bench prints the setting).

openseespy 3.7.1.2's Linux wheel ships ``libblas.so.3`` in ``openseespylinux/lib`` but its
bundled ``liblapack.so.3`` does not find it there: without a system BLAS (``apt-get install
libblas3``), run with that folder on ``LD_LIBRARY_PATH``. Without a usable openseespy the
bench says why and runs the springmass side alone.
"""

from __future__ import annotations

import argparse
import gc
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from springmass.integrators import get_method
from springmass.integrators.methods import InitialValueProblem
from springmass.loads import Pulse, Table
from springmass.scenario.loading import load_scenario
from springmass.simulation import initial_value_problem
from springmass.system import LinearSystem

RECORD = Path("configs/records/synthetic-ground-motion.csv")
BUILDING = Path("configs/shear-building-earthquake.yaml")
SETTINGS = {"rtol": 1e-9, "atol": 1e-12, "max_evaluations": 300_000, "engine": "map"}
SPRINGMASS_METHODS = ("newmark", "exact")


@dataclass(frozen=True)
class ShearModel:
    """An OpenSees model of floors on storey springs (1-D, one DOF per node).

    ``masses`` [kg] and ``springs`` [N/m] from the ground up (``springs[i]`` joins floor
    ``i`` to the one below, the ground for ``i = 0``); ``damping`` is ``("rayleigh", alpha,
    beta)`` (C = alpha M + beta K) or ``("modal", zeta)``; ``series`` the ``Path`` samples
    ``(t [s], values)``: a ground acceleration [m/s^2] (``base``) or the force [N] on the
    top floor (a ``Plain`` pattern). ``system`` and ``do_rayleigh`` are there to show two
    pitfalls (see :func:`building_under_record`); the defaults are the right ones.
    """

    masses: tuple[float, ...]
    springs: tuple[float, ...]
    damping: tuple
    series: tuple[np.ndarray, np.ndarray]
    base: bool
    system: str = "FullGeneral"
    do_rayleigh: bool = True

    def build(self, ops) -> None:
        ops.wipe()
        ops.model("basic", "-ndm", 1, "-ndf", 1)
        ops.node(0, 0.0)
        ops.fix(0, 1)
        for i, (m, k) in enumerate(zip(self.masses, self.springs), start=1):
            ops.node(i, 0.0)
            ops.mass(i, m)
            ops.uniaxialMaterial("Elastic", i, k)
            # zeroLength leaves out Rayleigh damping unless asked (-doRayleigh 1)
            rayleigh = int(self.do_rayleigh)
            ops.element("zeroLength", i, i - 1, i, "-mat", i, "-dir", 1, "-doRayleigh", rayleigh)
        t, values = self.series
        ops.timeSeries("Path", 1, "-time", *t, "-values", *values)
        if self.base:
            ops.pattern("UniformExcitation", 1, 1, "-accel", 1)
        else:
            ops.pattern("Plain", 1, 1)
            ops.load(len(self.masses), 1.0)
        ops.constraints("Plain")
        ops.numberer("Plain")
        # FullGeneral: modal damping couples every DOF; in a band or sparse system the
        # couplings outside the pattern are lost (a wrong answer, or a divergent one)
        ops.system(self.system)
        if self.damping[0] == "modal":
            ops.eigen("-fullGenLapack", len(self.masses))  # ARPACK wants fewer modes than DOF
            ops.modalDamping(self.damping[1])
        else:
            ops.rayleigh(self.damping[1], 0.0, self.damping[2], 0.0)
        ops.algorithm("Linear", "-factorOnce")  # linear model: one factorisation per run
        ops.integrator("Newmark", 0.5, 0.25)
        ops.analysis("Transient")

    @property
    def nodes(self) -> list[int]:
        return list(range(1, len(self.masses) + 1))


@dataclass(frozen=True)
class BenchProblem:
    """One problem: springmass's (relative displacements are ``states[:n]``) and OpenSees's."""

    label: str
    problem: InitialValueProblem
    model: ShearModel
    variants: tuple[tuple[str, ShearModel], ...] = ()  # extra OpenSees models, for information


def best_of(fn: Callable[[], object], repeats: int) -> float:
    """Best wall time [s] of ``repeats`` calls after one warm-up call, gc disabled."""
    fn()
    return min(timed(fn)[0] for _ in range(repeats))


def timed(fn: Callable[[], object]) -> tuple[float, object]:
    enabled = gc.isenabled()
    gc.disable()
    try:
        start = time.perf_counter()
        out = fn()
        return time.perf_counter() - start, out
    finally:
        if enabled:
            gc.enable()


def opensees_recorder(ops, model: ShearModel, t: np.ndarray, folder: Path):
    """``analyze(n, dt)`` once, a binary ``Node`` recorder keeping the displacements.

    Returns the analyze time [s] and the displacements, shape (k, n) (``t[0]``: zero).
    """
    model.build(ops)
    out = folder / "disp.bin"
    ops.recorder("Node", "-binary", str(out), "-node", *model.nodes, "-dof", 1, "disp")
    seconds, status = timed(lambda: ops.analyze(t.size - 1, t[1] - t[0]))
    ops.remove("recorders")  # closes the file
    if status != 0:
        raise RuntimeError(f"OpenSees analyze returned {status}")
    n = len(model.nodes)  # each row: n doubles, then a newline byte
    rows = np.fromfile(out, dtype=np.dtype([("x", "<f8", (n,)), ("eol", "u1")]))["x"]
    if rows.shape[0] != t.size - 1 or out.stat().st_size != rows.shape[0] * (8 * n + 1):
        raise RuntimeError(f"{out}: not {t.size - 1} rows of {n} doubles and a newline")
    return seconds, np.vstack((np.zeros((1, n)), rows))


def opensees_loop(ops, model: ShearModel, t: np.ndarray):
    """``analyze(1, dt)`` in a Python loop reading ``nodeDisp``: time [s], shape (k, n)."""
    model.build(ops)
    nodes, dt = model.nodes, t[1] - t[0]
    z = np.zeros((t.size, len(nodes)))

    def run():
        for i in range(1, t.size):
            ops.analyze(1, dt)
            z[i] = [ops.nodeDisp(node, 1) for node in nodes]

    return timed(run)[0], z


def best_opensees(solve: Callable[[], tuple[float, np.ndarray]], repeats: int):
    """Best time [s] of ``repeats`` fresh models (after a warm-up) and the last answer."""
    solve()
    results = [solve() for _ in range(repeats)]
    return min(r[0] for r in results), results[-1][1]


def read_record() -> tuple[np.ndarray, np.ndarray]:
    """The shipped record: times [s] and ground acceleration [m/s^2], shape (k,) each."""
    t, a_g = np.loadtxt(RECORD, delimiter=",", skiprows=1, unpack=True)
    return t, a_g


def oscillator_under_record() -> BenchProblem:
    """(a): T = 0.5 s, 5 %, m = 1 kg, on the record's own grid."""
    t, a_g = read_record()
    m, zeta, omega = 1.0, 0.05, 2 * np.pi / 0.5
    k, c = m * omega**2, 2 * zeta * omega * m
    load = Table(t, -m * a_g[:, None])  # -M r a_g
    problem = InitialValueProblem(
        LinearSystem.single(m, c, k), load, np.zeros((2, 1)), t - t[0], t[1] - t[0]
    )
    model = ShearModel((m,), (k,), ("rayleigh", c / m, 0.0), (t, a_g), base=True)
    return BenchProblem("(a) 1-DOF, record, 3,999 steps of 0.01 s", problem, model)


def building_under_record() -> BenchProblem:
    """(b): the shipped config's system, damping, record, duration and step."""
    scenario = load_scenario(BUILDING)
    case, sim = scenario.case, scenario.simulation
    problem, _ = initial_value_problem(
        case.system, case.force, case.x0, case.v0, sim.duration, sim.step
    )
    M, K = case.system.M, case.system.K
    masses = tuple(np.diag(M))
    n = K.shape[0]  # storey springs: K[i-1, i] = -k_{i+1}, K[0, 0] = k_1 + k_2
    upper = [-K[i - 1, i] for i in range(1, n)]
    springs = tuple([K[0, 0] - sum(upper[:1])] + upper)
    shear = LinearSystem.chain(list(masses), list(springs))
    if not (np.allclose(shear.K, K, rtol=1e-14, atol=0.0) and np.allclose(shear.M, M)):
        raise ValueError(f"{BUILDING}: not a shear building with lumped masses")
    t, a_g = read_record()
    modal = ShearModel(masses, springs, ("modal", 0.05), (t, a_g), base=True)
    # the usual alternative: Rayleigh, 5 % in modes 1 and 2 (mode 3 then gets more)
    omega = case.modes.natural_frequencies
    alpha, beta = rayleigh_two_modes(omega, 0.05)
    zeta3 = alpha / (2 * omega[2]) + beta * omega[2] / 2
    rayleigh = ShearModel(masses, springs, ("rayleigh", alpha, beta), (t, a_g), base=True)
    pitfalls = (  # the same models, set up as one easily might
        ("modalDamping, BandGeneral", replace(modal, system="BandGeneral")),
        ("modalDamping, UmfPack", replace(modal, system="UmfPack")),
        ("Rayleigh, zeroLength without -doRayleigh", replace(rayleigh, do_rayleigh=False)),
    )
    return BenchProblem(
        f"(b) 3-storey building, record, {problem.t.size - 1:,} steps of {sim.step} s",
        problem,
        modal,
        ((f"Rayleigh 5 % modes 1-2 ({100 * zeta3:.1f} % in 3)", rayleigh),) + pitfalls,
    )


def rayleigh_two_modes(omega: np.ndarray, zeta: float) -> tuple[float, float]:
    """``(alpha, beta)`` giving ``zeta`` at both ``omega[0]`` and ``omega[1]`` [rad/s]."""
    rows = [[1 / (2 * w), w / 2] for w in omega[:2]]
    alpha, beta = np.linalg.solve(rows, [zeta, zeta])
    return float(alpha), float(beta)


def oscillator_under_pulse() -> BenchProblem:
    """(c): f_n = 1 Hz, 2 %, m = 1 kg; a 100 N, 0.5 s half-sine from 0.1 s; 20 s at 0.01 s."""
    m, zeta, omega = 1.0, 0.02, 2 * np.pi
    k, c = m * omega**2, 2 * zeta * omega * m
    t = np.arange(2_001) * 0.01
    pulse = Pulse([100.0], 0.5, start=0.1, shape="half-sine")
    problem = InitialValueProblem(LinearSystem.single(m, c, k), pulse, np.zeros((2, 1)), t, 0.01)
    sampled = pulse(t)[:, 0]  # what Newmark reads of the load: its values at the steps
    model = ShearModel((m,), (k,), ("rayleigh", c / m, 0.0), (t, sampled), base=False)
    return BenchProblem("(c) 1-DOF, half-sine pulse, 2,000 steps of 0.01 s", problem, model)


def import_opensees():
    """``openseespy.opensees``, or ``None`` and the reason (with its cause) printed."""
    try:
        import openseespy.opensees as ops
    except Exception as exc:  # ImportError, or the RuntimeError its Linux wheel raises
        cause = exc.__cause__ or exc.__context__
        why = f"{exc}" + (f" (cause: {cause})" if cause else "")
        print(f"openseespy is not usable here, skipped: {why}")
        if "libblas" in why:
            print(
                "  its Linux wheel's bundled liblapack.so.3 needs libblas.so.3, which the "
                "wheel ships in openseespylinux/lib but does not find; install the system "
                "BLAS (apt-get install libblas3) or put that folder on LD_LIBRARY_PATH"
            )
        return None
    return ops


def import_seconds(statement: str) -> float | None:
    """Wall time [s] of ``statement`` (an import) in a fresh interpreter, or None."""
    code = f"import time; s = time.perf_counter(); {statement}; print(time.perf_counter() - s)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    try:
        return float(done.stdout.split()[0])
    except (IndexError, ValueError):
        return None


def fmt_time(seconds: float) -> str:
    return f"{seconds * 1e3:8.2f} ms"


def run_problem(bench: BenchProblem, ops, repeats: int, folder: Path) -> None:
    problem = bench.problem
    n = problem.system.n_dof
    rows = []  # (solver, seconds, z of shape (k, n))
    for name in SPRINGMASS_METHODS:
        method = get_method(name)

        def solve(method=method):
            # a fresh problem each call: it caches its exact reference once computed
            return method.integrate(replace(problem), **SETTINGS)

        seconds = best_of(solve, repeats)
        rows.append((f"springmass {name}", seconds, solve().states[:n, :, 0].T))
    if ops is not None:
        t = problem.t
        few = max(repeats // 6, 1)
        rows.append(
            (
                "OpenSees analyze(n) + recorder",
                *best_opensees(lambda: opensees_recorder(ops, bench.model, t, folder), few),
            )
        )
        rows.append(
            (
                "OpenSees analyze(1) loop",
                *best_opensees(lambda: opensees_loop(ops, bench.model, t), max(few // 2, 1)),
            )
        )
        for label, model in bench.variants:
            rows.append(
                (
                    f"OpenSees {label}",
                    *best_opensees(lambda m=model: opensees_recorder(ops, m, t, folder), few),
                )
            )
    reference, newmark_time, newmark = rows[1][2], rows[0][1], rows[0][2]
    scale = np.max(np.abs(reference))
    print()
    print(bench.label)
    header = ("solver", "solve", "/newmark", "peak |z_n| [m]", "vs newmark", "vs exact")
    print("{:50} {:>11} {:>8} {:>15} {:>10} {:>10}".format(*header))
    for solver, seconds, z in rows:
        print(
            f"{solver:50} {fmt_time(seconds):>11} {seconds / newmark_time:8.2f} "
            f"{np.max(np.abs(z[:, -1])):15.6e} {np.max(np.abs(z - newmark)) / scale:10.1e} "
            f"{np.max(np.abs(z - reference)) / scale:10.1e}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    repeats = 6 if parser.parse_args().quick else 30
    ops = import_opensees()
    print(f"load average {os.getloadavg()[0]:.2f}; springmass best of {repeats}, OpenSees of")
    print(f"{max(repeats // 6, 1)} (recorder) and {max(repeats // 12, 1)} (loop) fresh models")
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "not set")
    print(f"OPENBLAS_NUM_THREADS {threads} (numpy's BLAS; OpenSees's wheel brings its own)")
    if ops is not None:
        from importlib.metadata import version

        print(f"openseespy {version('openseespy')} (OpenSees {ops.version()})")
    for statement in ("import springmass.simulation", "import openseespy.opensees"):
        seconds = import_seconds(statement)
        shown = "failed" if seconds is None else fmt_time(seconds).strip()
        print(f"fresh-process `{statement}`: {shown}")
    print("differences: max |z - z_ref| over every DOF and time / max |z_exact|")
    with tempfile.TemporaryDirectory(prefix="bench-opensees-") as tmp:
        for build in (oscillator_under_record, building_under_record, oscillator_under_pulse):
            run_problem(build(), ops, repeats, Path(tmp))
    print(f"\nload average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
