"""Benchmark: Monte Carlo studies of 10^5 members, the issue's target (<= 60 s on the 2-core
machine for a 1-DOF or 2-DOF sweep metric study).

Run by hand (not in CI):  python bench/bench_monte_carlo.py [--count N] [--jobs N] [--same]

For each study (the shipped 1-DOF isolator, and a 2-DOF chain: a machine on an isolator
with a tuned absorber, springs and dampers uncertain), both at ``--count`` members and 400
sweep points:

1. the wall time of ``springmass batch FILE --out TMP --jobs J`` in a fresh process
   (everything: start, load and draw, the batches, the four files of the study and the
   nominal member's own sweep and figures);
2. in this process: the load (draws, checks, stacked matrices) and the metrics of every
   member in batches, one after the other in one process (no pool).

``--same`` also runs ``--jobs 1`` and compares the bytes of every file with the ``--jobs J``
run (the same seed gives the same bytes).
"""

from __future__ import annotations

import argparse
import filecmp
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
SPRINGMASS = Path(sys.executable).with_name("springmass")
TARGET = 60.0

TWO_DOF = """\
title: "Monte Carlo: a machine on an isolator with a tuned absorber, uncertain springs"
system:
  chain: {masses: [10.0, 0.5], springs: [40000.0, 2000.0], dampers: [50.0, 6.0]}
forcing: {amplitude: [100.0, 0.0]}
sweep: {frequency: {start: 10.0, stop: 150.0, points: 400}}
study:
  sample:
    count: 2000
    seed: 1
    vary:
      system.chain.springs.0: {lognormal: {median: 40000.0, sigma: 0.1}}
      system.chain.springs.1: {normal: {mean: 2000.0, std: 100.0}}
      system.chain.dampers.0: {uniform: {low: 40.0, high: 60.0}}
  metrics: [peak_amplitude, resonance_frequency]
"""


def _with_count(text: str, count: int) -> str:
    data = yaml.safe_load(text)
    data["study"]["sample"]["count"] = count
    return yaml.safe_dump(data, sort_keys=False)


def _batch(path: Path, out: Path, jobs: int) -> float:
    start = time.perf_counter()
    command = [str(SPRINGMASS), "batch", str(path), "--out", str(out), "--jobs", str(jobs)]
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - start


def _in_process(path: Path) -> tuple[float, float]:
    from springmass.app.sample import run_sample
    from springmass.scenario import load_scenario

    start = time.perf_counter()
    scenario = load_scenario(path)
    loaded = time.perf_counter()
    run_sample(scenario)
    return loaded - start, time.perf_counter() - loaded


def _same(a: Path, b: Path) -> bool:
    files = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    _, mismatch, errors = filecmp.cmpfiles(a, b, [str(f) for f in files], shallow=False)
    return not mismatch and not errors


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=100_000)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--same", action="store_true", help="compare with a --jobs 1 run")
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench-monte-carlo-"))
    studies = {
        "monte-carlo-isolator (1 DOF)": (
            ROOT / "configs" / "monte-carlo-isolator.yaml"
        ).read_text(),
        "isolator-absorber (2 DOF)": TWO_DOF,
    }
    try:
        for index, (label, text) in enumerate(studies.items()):
            path = work / f"study{index}.yaml"
            path.write_text(_with_count(text, args.count))
            seconds = _batch(path, work / f"out{index}", args.jobs)
            verdict = "within" if seconds <= TARGET else "OVER"
            print(
                f"{label}: {args.count:,} members, 400 points: `springmass batch --jobs "
                f"{args.jobs}` {seconds:.1f} s ({verdict} the {TARGET:.0f} s target)"
            )
            load, metrics = _in_process(path)
            print(
                f"    in one process: load and draw {load:.2f} s, "
                f"every member's metrics {metrics:.2f} s"
            )
            if args.same:
                _batch(path, work / f"one{index}", 1)
                same = _same(work / f"out{index}", work / f"one{index}")
                print(f"    --jobs 1 gives the same bytes: {same}")
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
