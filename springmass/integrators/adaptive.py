"""scipy's adaptive solvers (``solve_ivp``), evaluated on the output grid."""

from __future__ import annotations

import numpy as np

from ..system import HarmonicForce, LinearSystem


class AdaptiveFailure(RuntimeError):
    """``solve_ivp`` stopped before the end of the run."""

    def __init__(self, message: str, time_reached: float):
        super().__init__(message)
        self.time_reached = time_reached


def integrate_adaptive(
    method: str,
    system: LinearSystem,
    force: HarmonicForce | None,
    y0: np.ndarray,
    t: np.ndarray,
    rtol: float,
    atol: float,
) -> tuple[np.ndarray, int]:
    """Solve from each column of ``y0`` (shape (2n, m)) and sample at ``t`` (shape (k,)).

    Returns the states, shape (2n, k, m), and the number of right-hand-side evaluations.
    The implicit methods are given the exact Jacobian ``A``, so none are spent on finite
    differences.
    """
    from scipy.integrate import solve_ivp  # imported here: it costs ~0.1 s at start-up

    A, B = system.state_matrices()
    if force is None:
        def fun(s, y):
            return A @ y
    else:
        Bf, w, phase = B @ force.amplitude, force.omega, force.phase

        def fun(s, y):
            return A @ y + Bf * np.cos(w * s + phase)

    options = {"jac": lambda s, y: A} if method in ("Radau", "BDF", "LSODA") else {}
    out = np.empty((y0.shape[0], t.size, y0.shape[1]))
    evaluations = 0
    for i in range(y0.shape[1]):
        sol = solve_ivp(
            fun, (t[0], t[-1]), y0[:, i], method=method, t_eval=t, rtol=rtol, atol=atol, **options
        )
        evaluations += sol.nfev
        if sol.status != 0 or sol.y.shape[1] != t.size:
            reached = float(sol.t[-1]) if sol.t.size else float(t[0])
            raise AdaptiveFailure(f"{method} failed: {sol.message}", reached)
        out[:, :, i] = sol.y
    return out, evaluations
