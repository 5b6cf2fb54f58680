"""Benchmark: newmark (and verlet) on a free Coulomb oscillator, through sticking.

Run by hand (not in CI):  python bench/bench_friction.py [--repeats N]

The problem is ``x'' + (2 pi)^2 x + F sign(x') = 0`` with ``F = 1 N`` from ``x = 1 m``
(``friction-decay``'s DOF 1): ten half-swings each losing ``2F/k``, then at rest inside
``|x| <= F/k`` from ``t`` about 5 s; 12 s of 1 ms steps (12,001 states). Timed, best of N
(CPU time of this process): the registry method's ``integrate`` (the step loop), and its
largest error against the exact piecewise solution (``springmass.nonlinear.exact.
coulomb_free``). Printed also: how many steps the Newton iterations stopped short of their
tolerance (the cause of the old warning).
"""

from __future__ import annotations

import argparse
import math

import numpy as np
from timing import best  # bench/timing.py: the scripts run from bench/ on sys.path

from springmass.integrators import get_method
from springmass.nonlinear import CoulombFriction, NonlinearForces
from springmass.nonlinear.exact import coulomb_free
from springmass.simulation import initial_value_problem
from springmass.system import LinearSystem

M, K, F = 1.0, (2 * math.pi) ** 2, 1.0
H, STEPS = 0.001, 12_000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    repeats = parser.parse_args().repeats
    system = LinearSystem(np.eye(1) * M, np.zeros((1, 1)), np.eye(1) * K)
    nl = NonlinearForces(1, (CoulombFriction(1, (0,), F),))
    problem, _ = initial_value_problem(system, None, [1.0], [0.0], STEPS * H, H, nl)
    x_exact, _ = coulomb_free(M, K, F, 1.0, 0.0, problem.t)
    print(f"free Coulomb oscillator, {STEPS + 1:,} states (step {H} s), best of {repeats}, CPU")
    for name in ("newmark", "verlet"):
        method = get_method(name)

        def run(method=method):
            return method.integrate(
                problem, rtol=1e-9, atol=1e-12, max_evaluations=1, engine="loop"
            )

        t, trajectory = best(run, repeats)
        error = np.max(np.abs(trajectory.states[0, :, 0] - x_exact))
        print(
            f"  {name:8s} {t * 1e3:9.1f} ms  {t / STEPS * 1e6:7.1f} us/step  "
            f"max |x - exact| {error:.2e} m  warnings: {len(trajectory.warnings)}"
        )


if __name__ == "__main__":
    main()
