"""Benchmark: a 1-DOF Duffing run of 20,001 rk4 steps against a plain-Python float RK4 loop.

Run by hand (not in CI):  python bench/bench_nonlinear.py [--repeats N]

The problem is the damped, forced Duffing oscillator ``x'' + 0.1 x' + x + 0.5 x^3 =
0.3 cos(1.2 t)`` from ``x = 1``, 20,000 steps of 0.005 s (20,001 states). Timed, best of N
(CPU time of this process, so that other work on a shared machine counts less):

1. the plain loop: RK4 written out on floats, the states appended to two lists;
2. springmass's rk4 on the same problem: the registry entry's ``integrate`` (the engine the
   issue's target is about; the 1-DOF float path of springmass.nonlinear.scalar);
3. the whole ``springmass.simulation.integrate`` call, which also computes the reference
   (DOP853 at rtol 1e-12) and the result object, for scale.

The issue's target: (2) within 3x of (1). The two agree to rounding (printed).
"""

from __future__ import annotations

import argparse
import math

import numpy as np
from timing import best  # bench/timing.py: the scripts run from bench/ on sys.path

from springmass.integrators import get_method
from springmass.nonlinear import CubicSpring, NonlinearForces
from springmass.simulation import initial_value_problem, integrate
from springmass.system import HarmonicForce, LinearSystem

M, C, K, K3, F, W = 1.0, 0.1, 1.0, 0.5, 0.3, 1.2
H, STEPS = 0.005, 20_000


def plain() -> list[float]:
    def a(t, x, v):
        return (F * math.cos(W * t) - C * v - K * x - K3 * x * x * x) / M

    x, v, h = 1.0, 0.0, H
    xs, vs = [x], [v]
    for i in range(STEPS):
        t = i * h
        k1x, k1v = v, a(t, x, v)
        k2x, k2v = v + 0.5 * h * k1v, a(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v)
        k3x, k3v = v + 0.5 * h * k2v, a(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v)
        k4x, k4v = v + h * k3v, a(t + h, x + h * k3x, v + h * k3v)
        x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        xs.append(x)
        vs.append(v)
    return xs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    repeats = parser.parse_args().repeats
    system = LinearSystem(np.eye(1) * M, np.eye(1) * C, np.eye(1) * K)
    nl = NonlinearForces(1, (CubicSpring(1, (0,), K3),))
    force = HarmonicForce(np.array([F]), W)
    problem, _ = initial_value_problem(system, force, [1.0], [0.0], STEPS * H, H, nl)
    method = get_method("rk4")

    def ours():
        return method.integrate(
            problem, rtol=1e-9, atol=1e-12, max_evaluations=1, engine="loop"
        ).states

    def whole():
        return integrate(system, force, [1.0], [0.0], STEPS * H, H, "rk4", nonlinear=nl)

    t_plain, xs = best(plain, repeats)
    t_ours, states = best(ours, repeats)
    t_whole, ts = best(whole, max(1, repeats // 2))
    print(f"1-DOF Duffing, {STEPS + 1:,} states of rk4 (step {H} s), best of {repeats}, CPU time")
    print(f"  plain-Python float RK4 loop      {t_plain * 1e3:8.1f} ms")
    print(f"  springmass rk4 (method)          {t_ours * 1e3:8.1f} ms   {t_ours / t_plain:.2f}x")
    print(f"  springmass integrate (+ reference) {t_whole * 1e3:6.1f} ms")
    print(f"  largest |x - x_plain|            {np.max(np.abs(states[0, :, 0] - xs)):.2e} m")
    print(f"  rk4 against its reference        {ts.max_error:.2e} m ({ts.reference_kind})")


if __name__ == "__main__":
    main()
