"""Time-simulation benchmark: springmass' engine and CLI beside scipy, measured in one run.

Run by hand from the repository root (it is not part of CI)::

    python bench/bench_simulate.py            # full run, about half a minute
    python bench/bench_simulate.py --quick    # fewer repetitions, a few seconds

The problem is the 1-DOF oscillator ``x'' + 0.2 x' + 1.01 x = 0``, ``x(0) = 1``,
``v(0) = 0``, to ``t = 200`` on a 0.01 grid (20,001 points); its exact solution is
``x(t) = exp(-0.1 t) (cos t + 0.1 sin t)``. Every figure is printed beside the baselines
measured in the same run (scipy's DOP853 and a textbook numpy RK4 loop), so a busy
machine slows both sides alike. Timings are best-of-N with ``time.perf_counter`` after a
warm-up, garbage collection off; each engine figure is measured in several rounds and the
spread of the round minima is printed as the noise.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from springmass.integrators import INTEGRATORS
from springmass.simulation import integrate
from springmass.system import LinearSystem

ROOT = Path(__file__).resolve().parent.parent
CONFIG = "configs/beats.yaml"

MASS, DAMPING, STIFFNESS = 1.0, 0.2, 1.01
DURATION, STEP = 200.0, 0.01
N_STEPS = 20_000

ENGINE_TARGET_S = 1e-3
HELP_TARGET_S = 0.15
RUN_TARGET_S = 1.0
RK4_AGREEMENT_TARGET = 1e-12
EXACT_TARGET = 1e-12


# --------------------------------------------------------------------------- timing


@dataclass
class Timing:
    samples: list[float]
    round_minima: list[float]
    faults: float  # minor page faults per call (fresh memory touched for the first time)

    @property
    def best(self) -> float:
        return min(self.samples)

    @property
    def median(self) -> float:
        return statistics.median(self.samples)

    @property
    def spread(self) -> float:
        """Relative spread of the round minima (0 with a single round)."""
        lo = min(self.round_minima)
        return (max(self.round_minima) - lo) / lo


def measure(fn: Callable[[], object], reps: int, rounds: int = 1, budget: float = 2.0) -> Timing:
    """Best-of-``reps`` timing of ``fn`` in ``rounds`` rounds, after one warm-up call.

    A round stops early once it has spent ``budget`` seconds (but runs at least 3 calls),
    so slow figures cost a bounded time.
    """
    fn()
    samples, minima = [], []
    enabled = gc.isenabled()
    gc.disable()
    faults0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    try:
        for _ in range(rounds):
            this_round: list[float] = []
            start = time.perf_counter()
            while len(this_round) < reps:
                t0 = time.perf_counter()
                fn()
                this_round.append(time.perf_counter() - t0)
                if len(this_round) >= 3 and time.perf_counter() - start > budget:
                    break
            samples += this_round
            minima.append(min(this_round))
    finally:
        if enabled:
            gc.enable()
    faults = (resource.getrusage(resource.RUSAGE_SELF).ru_minflt - faults0) / len(samples)
    return Timing(samples, minima, faults)


def fmt_time(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} us"
    if seconds < 1.0:
        return f"{seconds * 1e3:.3g} ms"
    return f"{seconds:.3g} s"


def fmt_timing(t: Timing, faults: bool = False) -> str:
    text = f"{fmt_time(t.best)} (med {fmt_time(t.median)}"
    if len(t.round_minima) > 1:
        text += f", +-{100 * t.spread:.0f}%" if t.spread < 1 else f", rounds x{1 + t.spread:.0f}"
    text += f", n={len(t.samples)}"
    if faults:
        text += f", {t.faults:.0f} pf"
    return text + ")"


# --------------------------------------------------------------------------- baselines


def closed_form(t: np.ndarray) -> np.ndarray:
    return np.exp(-0.1 * t) * (np.cos(t) + 0.1 * np.sin(t))


def rhs(t, y):
    return np.array([y[1], -(DAMPING * y[1] + STIFFNESS * y[0]) / MASS])


def dop853(grid: np.ndarray) -> np.ndarray:
    sol = solve_ivp(rhs, (0.0, DURATION), [1.0, 0.0], method="DOP853", rtol=1e-9, t_eval=grid)
    return sol.y[0]


def rk4_textbook(h: float = STEP, n_steps: int = N_STEPS) -> np.ndarray:
    """The classical RK4 loop on a length-2 numpy state; returns x at every step."""
    y = np.array([1.0, 0.0])
    x = np.empty(n_steps + 1)
    x[0] = y[0]
    t = 0.0
    for k in range(n_steps):
        k1 = rhs(t, y)
        k2 = rhs(t + h / 2, y + h / 2 * k1)
        k3 = rhs(t + h / 2, y + h / 2 * k2)
        k4 = rhs(t + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t = (k + 1) * h
        x[k + 1] = y[0]
    return x


# --------------------------------------------------------------------------- CLI


def springmass_command() -> list[str]:
    script = Path(sys.executable).with_name("springmass")
    return [str(script)] if script.exists() else [sys.executable, "-m", "springmass"]


@dataclass
class CliResult:
    best: float | None
    times: list[float]
    error: str | None


def time_cli(args: list[str], reps: int) -> CliResult:
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        proc = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
        elapsed = time.perf_counter() - t0
        if proc.returncode != 0:
            tail = (proc.stderr or proc.stdout).strip().splitlines()[-8:]
            return CliResult(None, times, f"exit {proc.returncode}:\n" + "\n".join(tail))
        times.append(elapsed)
    return CliResult(min(times), times, None)


PHASES_SCRIPT = textwrap.dedent(
    """
    import json, sys, time
    from pathlib import Path
    T = time.perf_counter
    out, res = Path(sys.argv[2]), {}
    t = T(); import springmass.cli; res["import typer + springmass.cli"] = T() - t
    t = T(); import numpy; res["import numpy"] = T() - t
    t = T(); import pydantic, yaml; res["import pydantic + yaml"] = T() - t
    t = T(); from springmass.scenario import load_scenario
    from springmass.app import run as runner
    from springmass.output import manifest, summaries, tables
    from springmass.output.files import write_files
    res["import springmass scenario/app"] = T() - t
    try:
        t = T(); from springmass.output import figures  # noqa: F401
        res["import plots (matplotlib, no pyplot)"] = T() - t
    except Exception as exc:
        res["plots_error"] = repr(exc)
    t = T(); scenario = load_scenario(sys.argv[1]); res["load scenario (YAML)"] = T() - t
    t = T(); ts = runner.simulate(scenario); res["engine (integrate)"] = T() - t
    t = T(); js = tables.json_bytes(summaries.simulation_summary(scenario, ts))
    res["summary JSON"] = T() - t
    try:
        from springmass.output.render import available_cpus, render_files
        deferred = manifest.simulation_files(scenario, ts)
        jobs = available_cpus()
        t = T(); files = render_files(deferred, jobs)
        res[f"CSV + 3 PNG by render_files, jobs={jobs}"] = T() - t
    except Exception as exc:
        res["plots_error"] = repr(exc)
        t = T(); files = {"timeseries.csv": tables.timeseries_csv(ts)}
        res["CSV render"] = T() - t
    files["summary.json"] = js
    t = T(); write_files(out / scenario.name, files); res["writing files"] = T() - t
    res["csv_bytes"] = len(files["timeseries.csv"])
    print(json.dumps(res))
    """
)


def run_phases(reps: int, env: dict[str, str] | None = None):
    """Per-phase times of the work of ``springmass run`` in fresh processes (min per phase).

    Returns ``(phases, None)`` or ``(None, error text)``.
    """
    best: dict[str, float] = {}
    env = {**os.environ, **(env or {})}
    for _ in range(reps):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            proc = subprocess.run(
                [sys.executable, "-c", PHASES_SCRIPT, CONFIG, tmp],
                cwd=ROOT,
                capture_output=True,
                text=True,
                env=env,
            )
            wall = time.perf_counter() - t0
        if proc.returncode != 0:
            return None, "\n".join(proc.stderr.strip().splitlines()[-6:])
        res = json.loads(proc.stdout.strip().splitlines()[-1])
        res["process_wall"] = wall
        for key, value in res.items():
            best[key] = value if isinstance(value, str) else min(best.get(key, value), value)
    return best, None


def import_profile(out: str) -> tuple[list[tuple[str, float]], float, str | None]:
    """Top-level imports of ``springmass run`` by cumulative time (``-X importtime``)."""
    args = [sys.executable, "-X", "importtime", "-m", "springmass", "run", CONFIG, "--out", out]
    proc = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    top = []
    for line in proc.stderr.splitlines():
        if not line.startswith("import time:") or "cumulative" in line:
            continue
        _, cumulative, name = line[len("import time:") :].split("|", 2)
        if name[1:2] != " ":  # no indentation: imported at top level
            top.append((name.strip(), int(cumulative) * 1e-6))
    top.sort(key=lambda item: -item[1])
    total = sum(seconds for _, seconds in top)
    return top, total, None if proc.returncode == 0 else f"exit {proc.returncode}"


# --------------------------------------------------------------------------- main


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    quick = parser.parse_args().quick
    reps, rounds = (10, 1) if quick else (50, 3)
    cli_reps = 2 if quick else 5
    load_before = os.getloadavg()
    t_start = time.perf_counter()

    rows: list[tuple[str, str, str, str]] = []

    def row(figure, measured, target="", ok=None):
        rows.append((figure, measured, target, "-" if ok is None else ("ok" if ok else "NO")))

    def section(title):
        rows.append((f"[{title}]", "", "", ""))

    grid = np.arange(N_STEPS + 1) * STEP
    x_closed = closed_form(grid)

    # 1. baselines
    t_dop = measure(lambda: dop853(grid), reps=min(reps, 20), rounds=1, budget=2.0)
    t_txt = measure(rk4_textbook, reps=min(reps, 10), rounds=1, budget=3.0)
    x_dop, x_txt = dop853(grid), rk4_textbook()
    section("baselines (same run)")
    row(
        "scipy DOP853 rtol 1e-9, t_eval 20,001",
        fmt_timing(t_dop),
        f"err vs closed form {np.max(np.abs(x_dop - x_closed)):.2g}",
    )
    row(
        "textbook numpy RK4 loop, 20,000 steps",
        fmt_timing(t_txt),
        f"err vs closed form {np.max(np.abs(x_txt - x_closed)):.2g}",
    )

    # 2. engine
    system = LinearSystem.single(MASS, DAMPING, STIFFNESS)

    def engine(name, kind="map"):
        return lambda: integrate(system, None, [[1.0]], [[0.0]], DURATION, STEP, name, engine=kind)

    section("engine: integrate(), 1 DOF, 20,001 points")
    engine_times = {}
    fixed = [name for name, m in INTEGRATORS.items() if m.stepping == "fixed"]
    for name in ["exact", "rk4", *[f for f in fixed if f != "rk4"]]:
        timing = measure(engine(name), reps=reps, rounds=rounds, budget=2.0)
        engine_times[name] = timing
        ts = engine(name)()
        measured = fmt_timing(timing, faults=True)
        if name != "exact":
            measured += f", err {ts.max_error:.2g}"
        versus = f"DOP853 x{t_dop.best / timing.best:.0f}"
        if name in ("exact", "rk4"):
            row(f"{name}", measured, f"<= 1 ms; {versus}", timing.best <= ENGINE_TARGET_S)
        else:
            row(f"{name} (info)", measured, versus)
    t_loop = measure(engine("rk4", "loop"), reps=min(reps, 5), rounds=1, budget=3.0)
    ts_loop = engine("rk4", "loop")()
    row(
        "rk4 engine='loop' (info)",
        fmt_timing(t_loop) + f", err {ts_loop.max_error:.2g}",
        f"textbook loop x{t_txt.best / t_loop.best:.2f}",
    )

    # 3. accuracy
    ts_rk4, ts_exact = engine("rk4")(), engine("exact")()
    x_rk4 = ts_rk4.x[0, :, 0]
    scale = np.max(np.abs(x_txt))
    agreement = np.max(np.abs(x_rk4 - x_txt)) / scale
    textbook_err = np.max(np.abs(x_txt - x_closed))
    exact_err = np.max(np.abs(ts_exact.x[0, :, 0] - x_closed)) / np.max(np.abs(x_closed))
    loop_agreement = np.max(np.abs(ts_loop.x[0, :, 0] - x_txt)) / scale
    section("accuracy")
    row(
        "rk4 springmass vs textbook, rel",
        f"{agreement:.2g}",
        "<= 1e-12",
        agreement <= RK4_AGREEMENT_TARGET,
    )
    row(
        "rk4 engine='loop' vs textbook, rel",
        f"{loop_agreement:.2g}",
        "<= 1e-12",
        loop_agreement <= RK4_AGREEMENT_TARGET,
    )
    row(
        "rk4 max_error vs exact [m]",
        f"{ts_rk4.max_error:.4g}",
        f"textbook vs closed form {textbook_err:.4g}",
        abs(ts_rk4.max_error - textbook_err) <= 1e-12,
    )
    row("exact vs closed form, rel", f"{exact_err:.2g}", "<= 1e-12", exact_err <= EXACT_TARGET)

    # 4. CLI
    command = springmass_command()
    section(f"CLI wall time, best of {cli_reps}")
    startup = time_cli([sys.executable, "-c", "pass"], cli_reps)
    heavy = time_cli([sys.executable, "-c", "import numpy, scipy.linalg"], cli_reps)
    row("python -c pass (info)", fmt_time(startup.best or 0), "interpreter start")
    row("python -c 'import numpy, scipy.linalg'", fmt_time(heavy.best or 0), "info")
    failures = []
    helped = time_cli([*command, "--help"], cli_reps)
    if helped.error:
        failures.append(("springmass --help", helped.error))
        row("springmass --help", "FAILED", "<= 0.15 s", False)
    else:
        row("springmass --help", fmt_time(helped.best), "<= 0.15 s", helped.best <= HELP_TARGET_S)
    with tempfile.TemporaryDirectory() as tmp:
        ran = time_cli([*command, "run", CONFIG, "--out", tmp], cli_reps)
        serial = time_cli([*command, "run", CONFIG, "--out", tmp, "--jobs", "1"], cli_reps)
        top_imports, import_total, import_error = import_profile(tmp)
    if ran.error:
        failures.append((f"springmass run {CONFIG}", ran.error))
        row(f"springmass run {CONFIG}", "FAILED", "<= 1.0 s", False)
    else:
        row(
            f"springmass run {CONFIG}",
            f"{fmt_time(ran.best)} (med {fmt_time(statistics.median(ran.times))})",
            "<= 1.0 s",
            ran.best <= RUN_TARGET_S,
        )
    if not serial.error:
        row(
            f"springmass run {CONFIG} --jobs 1 (info)",
            f"{fmt_time(serial.best)} (med {fmt_time(statistics.median(serial.times))})",
            "figures drawn in one process",
        )

    # print the table
    load_after = os.getloadavg()
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    header = ("figure", "measured", "target / baseline", "ok?")
    widths = [max(w, len(h)) for w, h in zip(widths, header)]
    print(
        f"springmass bench_simulate ({'quick' if quick else 'full'}), "
        f"{os.cpu_count()} CPUs, python {sys.version.split()[0]}, numpy {np.__version__}"
    )
    print("  ".join(h.ljust(w) for h, w in zip(header, widths)))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
    print(
        f"\nload average (1 min) {load_before[0]:.2f} before, {load_after[0]:.2f} after; "
        f"engine: best of {reps} calls x {rounds} rounds (med = median of all calls); "
        "'+-' = spread of the round minima\n(noise), 'pf' = minor page faults per call "
        "(each costs ~1 us here: big arrays that malloc hands back as fresh pages)."
    )

    for what, error in failures:
        print(f"\n{what} FAILED ({error.splitlines()[0]}):")
        print(textwrap.indent("\n".join(error.splitlines()[1:]), "    "))

    # 5. where the time goes
    print(f"\nwhere the time goes: springmass run {CONFIG} (fresh processes)")
    phases, phase_error = run_phases(1 if quick else 3)
    if phases is None:
        print(f"  phase breakdown failed:\n{textwrap.indent(phase_error or '', '    ')}")
    else:
        plots_error = phases.pop("plots_error", None)
        csv_size = phases.pop("csv_bytes", 0)
        wall = phases.pop("process_wall")
        total = sum(phases.values())
        phases["interpreter start + exit"] = max(wall - total, 0.0)
        for key, value in phases.items():
            print(f"  {key:40s} {fmt_time(value):>9s}  {100 * value / wall:3.0f}%")
        print(
            f"  {'process wall':40s} {fmt_time(wall):>9s}   "
            f"(CSV {csv_size / 1e6:.1f} MB; CLI end to end {fmt_time(ran.best or 0)})"
        )
        single, _ = run_phases(1 if quick else 2, {"OPENBLAS_NUM_THREADS": "1"})
        if single:
            engine_1t, engine_nt = single["engine (integrate)"], phases["engine (integrate)"]
            note = (
                "engine slowed by OpenBLAS threads this run: numpy's and scipy's pools "
                "contend for the 2 cores"
                if engine_nt > 5 * engine_1t
                else "no OpenBLAS-thread slowdown this run"
            )
            print(
                f"  with OPENBLAS_NUM_THREADS=1: engine {fmt_time(engine_1t)}, process wall "
                f"{fmt_time(single['process_wall'])} ({note})"
            )
        if plots_error:
            print(f"  plotting not measured: {plots_error}")
    print(
        f"  top-level imports by cumulative time (-X importtime, total {fmt_time(import_total)}"
        f"{'; run ' + import_error if import_error else ''}):"
    )
    print("    " + ", ".join(f"{n} {fmt_time(s)}" for n, s in top_imports[:8]))
    print(f"\nbench took {time.perf_counter() - t_start:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
