"""Time ``springmass animate`` on a 3-DOF chain: 10 s of simulation at 30 fps (300 frames).

The issue asks for <= 15 s. Run by hand (never a timed unit test)::

    python bench/bench_animate.py [--repeat 3]

It writes a 3-DOF chain scenario (forced, damped, walls at both ends) into a temporary
folder, runs the command line on it ``--repeat`` times and prints each wall time (the whole
command: start-up, simulation, 300 frames, GIF and, where ffmpeg is on PATH, mp4), the CPU
time it and ffmpeg spent (what a quiet machine would take, about, with ffmpeg on the
second core), the load average, the peak memory of the largest process and the files'
sizes; and checks that every run wrote the
same bytes.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SCENARIO = """\
name: chain-3
title: "Three masses between two walls, the middle one driven near the second mode"
system:
  chain:
    masses: [1.0, 1.0, 1.0]
    springs: [40.0, 40.0, 40.0, 40.0]
    dampers: [0.2, 0.2, 0.2, 0.2]
forcing:
  amplitude: [0.0, 1.0, 0.0]
  frequency: 8.5
initial:
  displacement: [0.02, 0.0, -0.01]
  velocity: [0, 0, 0]
simulation:
  duration: 10.0
  step: 0.005
  integrator: rk4
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    exe = Path(sys.executable).with_name("springmass")
    with tempfile.TemporaryDirectory(prefix="bench-animate-") as folder:
        config = Path(folder, "chain-3.yaml")
        config.write_text(SCENARIO)
        digests = set()
        for run in range(args.repeat):
            out = Path(folder, f"out{run}")
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            started = time.perf_counter()
            subprocess.run(
                [str(exe), "animate", str(config), "--out", str(out), "--fps", "30"],
                check=True,
                stdout=subprocess.DEVNULL,
            )
            elapsed = time.perf_counter() - started
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            files = sorted((out / "chain-3").iterdir())
            sizes = ", ".join(f"{p.name} {p.stat().st_size / 1e6:.2f} MB" for p in files)
            digests.add(tuple(hashlib.sha256(p.read_bytes()).hexdigest() for p in files))
            print(
                f"run {run + 1}: {elapsed:.2f} s wall, {cpu:.2f} s CPU (springmass and "
                f"ffmpeg), load {os.getloadavg()[0]:.1f}, largest process "
                f"{after.ru_maxrss / 1024:.0f} MB ({sizes})"
            )
        print("same bytes every run:", len(digests) == 1)


if __name__ == "__main__":
    main()
