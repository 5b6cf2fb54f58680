"""Benchmark: `springmass validate` of large chains, the figure issue 9 item 6 sets (< 2 s).

Run by hand (not in CI):  python bench/bench_validate.py [--repeats N]

Writes chain scenarios (unit masses, 100 N/m springs, 0.05 N s/m dampers, walls at both
ends) into a temporary folder and times `springmass validate FILE` in a fresh process,
best and median of N runs, with the exit status and peak memory (maxrss) of the best:

* 2,000 masses with a `simulation:` (the issue's case: 85 s and 469 MB before; now refused
  at the DOF limit, before any matrix is built);
* 20,000 masses (exhausted memory before; refused the same way, after reading 120 KB);
* the largest chain accepted (MAX_DOF masses), with a sweep and with a simulation;

beside a 1-mass chain, whose time is the fixed cost (interpreter start-up and imports): on a
busy machine every line grows with it.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from springmass.scenario import MAX_DOF

SPRINGMASS = Path(sys.executable).with_name("springmass")


def chain_file(folder: Path, name: str, n: int, analysis: str) -> Path:
    numbers = lambda value, count: "[" + ", ".join([value] * count) + "]"  # noqa: E731
    force = "[" + ", ".join(["1"] + ["0"] * (n - 1)) + "]"
    sections = {
        "simulation": "simulation: {duration: 1.0, step: 0.001, integrator: rk4}\n",
        "sweep": f"forcing: {{amplitude: {force}}}\n"
        "sweep: {ratio: {start: 0.5, stop: 2.0, points: 1000}}\n",
    }[analysis]
    text = (
        f"name: {name}\nsystem:\n  chain:\n    masses: {numbers('1', n)}\n"
        f"    springs: {numbers('100', n + 1)}\n    dampers: {numbers('0.05', n + 1)}\n" + sections
    )
    path = folder / f"{name}.yaml"
    path.write_text(text)
    return path


def timed(path: Path, repeats: int) -> tuple[list[float], int, int]:
    """Wall times [s], the exit status and the largest peak memory [KB] of the runs."""
    times, status, peak = [], 0, 0
    for _ in range(repeats):
        start = time.perf_counter()
        child = subprocess.Popen(
            [str(SPRINGMASS), "validate", str(path)],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        _, code, usage = os.wait4(child.pid, 0)
        times.append(time.perf_counter() - start)
        child.returncode = status = os.waitstatus_to_exitcode(code)
        peak = max(peak, usage.ru_maxrss)
    return times, status, peak


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory(prefix="bench-validate-") as tmp:
        folder = Path(tmp)
        cases = [
            ("chain-1-simulation", 1, "simulation"),  # the fixed cost: start-up, imports
            ("chain-2000-simulation", 2000, "simulation"),
            ("chain-20000-simulation", 20_000, "simulation"),
            (f"chain-{MAX_DOF}-sweep", MAX_DOF, "sweep"),
            (f"chain-{MAX_DOF}-simulation", MAX_DOF, "simulation"),
        ]
        print(f"{'scenario':<26}{'file':>9}{'best':>8}{'median':>8}{'exit':>6}{'maxrss':>9}")
        for name, n, analysis in cases:
            path = chain_file(folder, name, n, analysis)
            times, status, peak = timed(path, args.repeats)
            size = f"{path.stat().st_size / 1000:.0f} KB"
            print(
                f"{name:<26}{size:>9}{min(times):>7.2f}s{statistics.median(times):>7.2f}s"
                f"{status:>6}{peak / 1024:>6.0f} MB"
            )
    print("target: every line under 2 s (exit 2: refused at validation, exit 0: accepted)")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
