"""scipy's adaptive solvers (``solve_ivp``), evaluated on the output grid.

Under a general load the run is cut at the load's breakpoints and the solver restarted at
each, so that a jump in the load (or its slope) falls on a step's end instead of being
smeared by the error control; an ideal impulse is a jump of the state at its time.
"""

from __future__ import annotations

import numpy as np

from ..system import HarmonicForce, LinearSystem
from .general_load import Load, is_general_load, state_impulses

#: Tolerances and work limit of the adaptive reference of a load without an exact one.
REFERENCE_RTOL = 1e-12
REFERENCE_ATOL = 1e-14
REFERENCE_MAX_EVALUATIONS = 5_000_000


def integrate_adaptive(
    method: str,
    system: LinearSystem,
    force: HarmonicForce | Load | None,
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
    stopped the same way, at the end of its current step (evaluations counted over all
    the pieces of a general load's run).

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
    if is_general_load(force):

        def fun(s, y):
            return A @ y + B @ force(s)

        jump_times, jumps = state_impulses(system, force)
        bounds = segment_bounds(force, t, jump_times)
    else:
        Bf = np.zeros(A.shape[0]) if force is None else B @ force.amplitude
        w, phase = (0.0, 0.0) if force is None else (force.omega, force.phase)

        def fun(s, y):
            return A @ y + Bf * np.cos(w * s + phase)

        jump_times, jumps = np.empty(0), np.empty((A.shape[0], 0))
        bounds = np.array([t[0], t[-1]])

    options = {"jac": lambda s, y: A} if method in ("Radau", "BDF", "LSODA") else {}
    out = np.full((y0.shape[0], t.size, y0.shape[1]), np.nan)
    evaluations = 0
    failures = []
    name = label or method
    last = bounds.size - 2
    for i in range(y0.shape[1]):
        which = f" from initial state {i + 1}" if y0.shape[1] > 1 else ""
        state = y0[:, i]
        done = 0  # output times filled
        used = 0  # evaluations of the pieces before this one
        message = None
        for piece in range(last + 1):
            a, b = bounds[piece], bounds[piece + 1]
            hit = np.flatnonzero(jump_times == a)
            if hit.size:
                state = state + jumps[:, hit[0]]
            if t[done] == a:  # the state reported at a piece's start is after its jump
                out[:, done, i] = state
                done += 1
            # the output times up to (before) the piece's end; at its end, the next piece's
            limit = t.size if piece == last else int(np.searchsorted(t, b, side="left"))
            solver = solver_class(fun, a, state, b, rtol=rtol, atol=atol, **options)
            while solver.status == "running":
                try:
                    message = solver.step()
                except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
                    # scipy's own checks of a step gone non-finite (Radau's lu_factor of
                    # MU / h - J once h has collapsed): the solver gave up, like "failed"
                    message = f"its arithmetic overflowed: {exc}"
                    break
                if solver.status == "failed":
                    break
                reached = min(int(np.searchsorted(t, solver.t, side="right")), limit)
                if solver.status == "finished":
                    reached = limit
                if reached > done:
                    out[:, done:reached, i] = solver.dense_output()(t[done:reached])
                    done = reached
                if used + solver.nfev > max_evaluations and solver.status == "running":
                    message = "over budget"
                    break
            used += solver.nfev
            if solver.status != "finished":
                break
            state = solver.y.copy()
        evaluations += used
        if done == t.size:
            hit = np.flatnonzero(jump_times == t[-1])
            if hit.size and t.size > 1:  # an impulse at the last time: reported after it
                out[:, -1, i] += jumps[:, hit[0]]
            continue
        time = float(t[done - 1])
        if message == "over budget":
            failures.append(
                f"{name} stopped{which} at t = {time:g} s after {used:,} evaluations "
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


def segment_bounds(load: Load, t: np.ndarray, jump_times: np.ndarray) -> np.ndarray:
    """``t[0]``, the load's breakpoints and impulse times strictly inside the run, ``t[-1]``
    [s]: the pieces an adaptive solver is restarted on."""
    inner = np.concatenate((np.asarray(load.breakpoints(), dtype=float).ravel(), jump_times))
    inner = np.unique(inner[(inner > t[0]) & (inner < t[-1])])
    return np.concatenate(([t[0]], inner, [t[-1]]))


def adaptive_reference(
    system: LinearSystem, load: Load, y0: np.ndarray, t: np.ndarray
) -> np.ndarray:
    """The reference of a load without an exact solution (a chirp): DOP853 at rtol
    :data:`REFERENCE_RTOL`, atol :data:`REFERENCE_ATOL`, piece by piece between the load's
    breakpoints; states shape (2n, k, m).

    Raises
    ------
    ArithmeticError
        When the solver gives up or spends :data:`REFERENCE_MAX_EVALUATIONS` on one state.
    """
    states, _, failures = integrate_adaptive(
        "DOP853",
        system,
        load,
        y0,
        t,
        REFERENCE_RTOL,
        REFERENCE_ATOL,
        label="the adaptive reference",
        max_evaluations=REFERENCE_MAX_EVALUATIONS,
    )
    if failures:
        raise ArithmeticError(failures[0])
    return states
