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
    are ``nan`` (never extrapolated, never silently dropped), those before are kept. The
    implicit methods are given the exact Jacobian ``A``, so no evaluations are spent on
    finite differences. ``label`` names the method in those messages (default: scipy's
    name). A solver that has spent ``max_evaluations`` evaluations on one initial state is
    stopped the same way, at the end of its current step.

    Notes
    -----
    This is ``solve_ivp``'s own loop over the steps of scipy's public ``OdeSolver`` class
    (``scipy.integrate.RK45`` ...), with each step's dense output evaluated at the output
    times it covers, so the numbers are ``solve_ivp``'s; stepping it here is what lets a
    stopped or failed solver keep the values it reached.
    """
    import scipy.integrate  # imported here: it costs ~0.1 s at start-up

    solver_class = getattr(scipy.integrate, method)
    A, B = system.state_matrices()
    Bf = np.zeros(A.shape[0]) if force is None else B @ force.amplitude
    w, phase = (0.0, 0.0) if force is None else (force.omega, force.phase)

    def fun(s, y):
        return A @ y + Bf * np.cos(w * s + phase)

    options = {"jac": lambda s, y: A} if method in ("Radau", "BDF", "LSODA") else {}
    out = np.full((y0.shape[0], t.size, y0.shape[1]), np.nan)
    evaluations = 0
    failures = []
    name = label or method
    for i in range(y0.shape[1]):
        which = f" from initial state {i + 1}" if y0.shape[1] > 1 else ""
        solver = solver_class(fun, t[0], y0[:, i], t[-1], rtol=rtol, atol=atol, **options)
        out[:, 0, i] = y0[:, i]
        done = 1  # output times filled
        message = None
        while solver.status == "running":
            try:
                message = solver.step()
            except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
                # scipy's own checks of a step gone non-finite (Radau's lu_factor of
                # MU / h - J once h has collapsed): the solver gave up, like status "failed"
                message = f"its arithmetic overflowed: {exc}"
                break
            if solver.status == "failed":
                break
            reached = int(np.searchsorted(t, solver.t, side="right"))
            if solver.status == "finished":
                reached = t.size
            if reached > done:
                out[:, done:reached, i] = solver.dense_output()(t[done:reached])
                done = reached
            if solver.nfev > max_evaluations and solver.status == "running":
                message = "over budget"
                break
        evaluations += solver.nfev
        if done == t.size:
            continue
        time = float(t[done - 1])
        if message == "over budget":
            failures.append(
                f"{name} stopped{which} at t = {time:g} s after {solver.nfev:,} evaluations "
                f"(simulation.max_evaluations = {max_evaluations:,}); its values after that "
                "time are nan. For a long or stiff run use exact, a fixed-step method such "
                "as rk4, radau, or a higher max_evaluations"
            )
        else:
            failures.append(
                f"{name} failed{which} at t = {time:g} s ({message}); its values after that "
                "time are nan. Try looser rtol/atol, another adaptive method, or a "
                "fixed-step method such as rk4"
            )
    return out, evaluations, failures
