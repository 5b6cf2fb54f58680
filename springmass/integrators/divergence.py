"""Where a numerical trajectory stops being representable in double precision."""

from __future__ import annotations

import numpy as np

from ..system import LinearSystem
from .fixed_step import StepFunction, integrate_loop
from .general_load import GridImpulses


def representable_until(states: np.ndarray, system: LinearSystem) -> int:
    """How many leading times of ``states`` (2n, k, m) are representable: every state and
    its energy finite (``k`` when all are).

    The energy is evaluated point by point only when a cheap bound,
    ``n^2 (max|M| max|v|^2 + max|K| max|x|^2)`` (numpy floats: an overflow is ``inf``, not
    an ``OverflowError``), cannot rule out its overflow.
    """
    n = system.n_dof
    ok = np.isfinite(states).all(axis=(0, 2))
    finite = ok.size if ok.all() else int(np.argmin(ok))
    if finite == 0:
        return 0
    states = states[:, :finite]
    with np.errstate(over="ignore", invalid="ignore"):
        x_max, v_max = np.max(np.abs(states[:n])), np.max(np.abs(states[n:]))
        M_max, K_max = np.max(np.abs(system.M)), np.max(np.abs(system.K))
        if n * n * (M_max * v_max**2 + K_max * x_max**2) < 1e300:
            return finite
        x, v = states[:n].transpose(2, 1, 0), states[n:].transpose(2, 1, 0)
        ok = np.isfinite(system.energy(x, v)).all(axis=0)
    return finite if ok.all() else int(np.argmin(ok))


def step_until_overflow(
    step_function: StepFunction,
    system: LinearSystem,
    force,
    y: np.ndarray,
    start: int,
    h: float,
    impulses: GridImpulses | None = None,
) -> None:
    """Redo ``y[:, start + 1:]`` (2n, k, m) step by step from ``y[:, start]`` until a state or
    its energy stops being representable (``nan`` after it). ``force`` and ``impulses``
    are as in :func:`~.fixed_step.integrate_loop`.

    A power ``T^p`` of a growing one-step map overflows before the states it gives, so the
    map's first non-representable state may come early: the method's own steps say where
    it overflows. They run in chunks that double, so a long way left costs few checks.
    """
    n_steps = y.shape[1] - 1
    k, chunk = start, 16
    while k < n_steps:
        count = min(chunk, n_steps - k)
        part = integrate_loop(
            step_function, system, force, y[:, k], h, count, start=k, impulses=impulses
        )[0]
        y[:, k : k + count + 1] = part
        reached = representable_until(part, system)
        if reached <= count:
            y[:, k + reached :] = np.nan
            return
        k, chunk = k + count, 2 * chunk
