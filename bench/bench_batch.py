"""Benchmark: regenerate every shipped scenario with `springmass batch`, and where the time goes.

Run by hand (not in CI):  python bench/bench_batch.py [--jobs N]

1. Wall time of `springmass batch configs --out <tmp>` in a fresh process (best of 3), the
   figure the issue sets a target for (<= 10 s on the 2-core machine).
2. The same work in one process with --jobs 1 under cProfile, split into imports, engines
   (simulate, sweep, study members), CSV rendering, figure building and PNG writing, and
   file writing: what a parallel run spreads over the cores.
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pstats
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPRINGMASS = Path(sys.executable).with_name("springmass")


def wall(jobs: int | None, repeats: int = 3) -> list[float]:
    times = []
    for _ in range(repeats):
        out = Path(tempfile.mkdtemp(prefix="bench-batch-"))
        command = [str(SPRINGMASS), "batch", str(ROOT / "configs"), "--out", str(out)]
        if jobs:
            command += ["--jobs", str(jobs)]
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
        shutil.rmtree(out)
    return times


def breakdown() -> None:
    start = time.perf_counter()
    import scipy.integrate  # noqa: F401

    import springmass.output.figures  # noqa: F401
    from springmass.app import batch

    imports = time.perf_counter() - start
    out = Path(tempfile.mkdtemp(prefix="bench-batch-"))
    profile = cProfile.Profile()
    start = time.perf_counter()
    profile.enable()
    batch.run([ROOT / "configs"], out, jobs=1)
    profile.disable()
    total = time.perf_counter() - start
    shutil.rmtree(out)
    stats = pstats.Stats(profile).stats

    def cumulative(module: str, function: str) -> float:
        return sum(
            v[3]
            for (path, _, name), v in stats.items()
            if path.endswith(module) and name == function
        )

    engines = (
        cumulative("app/run.py", "simulate")
        + cumulative("app/sweep.py", "sweep")
        + cumulative("app/run.py", "study_member")
    )
    csv = cumulative("tables.py", "csv_bytes")
    writing = cumulative("files.py", "write_files")
    profiled = cumulative("app/run.py", "run_all")
    figures = sum(
        v[3]
        for (path, _, name), v in stats.items()
        if "/output/figures/" in path
        and name.endswith("_figure")
        and not name.startswith("_")
        and name != "save_figure"
    )
    png = cumulative("figures/style.py", "save_figure")
    print("\none process, --jobs 1, under cProfile (inflates Python-heavy parts ~1.5-2x):")
    print(f"  imports (numpy, scipy, matplotlib, pydantic) {imports:6.2f} s")
    print(f"  batch total                                  {total:6.2f} s")
    rows = [
        ("engines (simulate, sweep, study members)", engines),
        ("CSV rendering", csv),
        ("figure building", figures),
        ("PNG rendering (draw + encode)", png),
        ("file writing", writing),
    ]
    for label, seconds in rows:
        print(f"  {label:44s} {seconds:6.2f} s  {100 * seconds / profiled:4.0f}%")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=None)
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    times = wall(args.jobs)
    print(
        f"springmass batch configs (jobs {args.jobs or 'default'}): best {min(times):.2f} s, "
        f"runs {', '.join(f'{t:.2f}' for t in times)} s   target <= 10 s"
    )
    breakdown()


if __name__ == "__main__":
    main()
