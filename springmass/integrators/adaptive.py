"""scipy's adaptive solvers (``solve_ivp``), evaluated on the output grid."""

from __future__ import annotations

import numpy as np

from ..system import HarmonicForce, LinearSystem


def integrate_adaptive(
    method: str,
    system: LinearSystem,
    force: HarmonicForce | None,
    y0: np.ndarray,
    t: np.ndarray,
    rtol: float,
    atol: float,
    label: str | None = None,
    max_evaluations: int = 1_000_000,
) -> tuple[np.ndarray, int, list[str]]:
    """Solve from each column of ``y0`` (shape (2n, m)) and sample at ``t`` (shape (k,)).

    Returns the states, shape (2n, k, m), the number of right-hand-side evaluations, and one
    message per initial state whose solver gave up: its states after the last time reached
    are ``nan`` (never extrapolated, never silently dropped). The implicit methods are given
    the exact Jacobian ``A``, so no evaluations are spent on finite differences. ``label``
    names the method in those messages (default: scipy's name). A solver that has spent
    ``max_evaluations`` evaluations on one initial state is stopped the same way.
    """
    from scipy.integrate import solve_ivp  # imported here: it costs ~0.1 s at start-up

    A, B = system.state_matrices()
    Bf = np.zeros(A.shape[0]) if force is None else B @ force.amplitude
    w, phase = (0.0, 0.0) if force is None else (force.omega, force.phase)
    count = [0]

    def fun(s, y):
        count[0] += 1
        if count[0] > max_evaluations:
            raise _OverBudget(s)
        return A @ y + Bf * np.cos(w * s + phase)

    options = {"jac": lambda s, y: A} if method in ("Radau", "BDF", "LSODA") else {}
    out = np.full((y0.shape[0], t.size, y0.shape[1]), np.nan)
    evaluations = 0
    failures = []
    name = label or method
    for i in range(y0.shape[1]):
        which = f" from initial state {i + 1}" if y0.shape[1] > 1 else ""
        count[0] = 0
        try:
            sol = solve_ivp(fun, (t[0], t[-1]), y0[:, i], method=method, t_eval=t, rtol=rtol,
                            atol=atol, **options)
        except _OverBudget as stop:
            evaluations += max_evaluations
            failures.append(
                f"{name} stopped{which} at t = {stop.time:g} s after {max_evaluations:,} "
                "evaluations (simulation.max_evaluations); no values of this run are kept "
                "(nan). For a long or stiff run use exact, a fixed-step method such as rk4, "
                "radau, or a higher max_evaluations"
            )
            continue
        evaluations += sol.nfev
        solved = sol.y.shape[1]
        out[:, :solved, i] = sol.y
        if sol.status != 0 or solved != t.size:
            reached = float(sol.t[-1]) if sol.t.size else float(t[0])
            failures.append(
                f"{name} failed{which} at t = {reached:g} s ({sol.message}); its values "
                "after that time are nan. Try looser rtol/atol, another adaptive method, or "
                "a fixed-step method such as rk4"
            )
    return out, evaluations, failures


class _OverBudget(Exception):
    def __init__(self, time: float):
        super().__init__(time)
        self.time = float(time)
