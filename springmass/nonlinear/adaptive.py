"""scipy's adaptive solvers on a nonlinear system, with event location.

The run is cut into pieces at every event of :mod:`.events` (a friction element sticking,
slipping or reversing, a stop's gap reached, an escape) and at a general load's breakpoints
and impulses; on each piece the right-hand side is smooth, so the error control is not spent
on a kink and the stick-slip switches fall on their true times. This is ``solve_ivp``'s own
loop over the steps of an ``OdeSolver``, with each step's dense output searched for a sign
change of the event functions (``scipy.optimize.brentq`` on it, as ``solve_ivp`` does).
"""

from __future__ import annotations

import numpy as np

from ..integrators.adaptive import segment_bounds
from ..integrators.general_load import is_general_load, state_impulses
from ..system import LinearSystem
from . import scalar
from .events import Switching
from .forces import NonlinearForces


def _force_function(force, n: int):
    if force is None:
        zero = np.zeros(n)
        return lambda s: zero
    if is_general_load(force):
        return lambda s: np.asarray(force(s), dtype=float).reshape(n)
    amplitude, w, phase = force.amplitude, force.omega, force.phase
    return lambda s: amplitude * np.cos(w * s + phase)


def integrate_events(
    method: str,
    system: LinearSystem,
    force,
    nonlinear: NonlinearForces,
    y0: np.ndarray,
    t: np.ndarray,
    rtol: float,
    atol: float,
    label: str,
    max_evaluations: int,
) -> tuple[np.ndarray, int, list[str], float | None]:
    """Solve from each column of ``y0`` (2n, m) and sample at ``t`` (k,).

    Returns the states (2n, k, m), the right-hand-side evaluations, one message per initial
    state whose solver gave up (its later states ``nan``), and the first time [s] a
    trajectory escaped a softening spring's well (``None`` if none did; its later states
    are ``nan``).
    """
    import scipy.integrate

    solver_class = getattr(scipy.integrate, method)
    n = system.n_dof
    f_of = _force_function(force, n)
    if is_general_load(force):
        jump_times, jumps = state_impulses(system, force)
        bounds = segment_bounds(force, t, jump_times)
    else:
        jump_times, jumps = np.empty(0), np.empty((2 * n, 0))
        bounds = np.array([t[0], t[-1]])
    out = np.full((2 * n, t.size, y0.shape[1]), np.nan)
    evaluations, failures, escaped = 0, [], None
    for i in range(y0.shape[1]):
        which = f" from initial state {i + 1}" if y0.shape[1] > 1 else ""
        sw = Switching(system, nonlinear)
        run = _Run(solver_class, system, nonlinear, sw, f_of, rtol, atol, force)
        used, message, done, escape = run.solve(
            y0[:, i], t, out[:, :, i], bounds, jump_times, jumps, max_evaluations
        )
        if escape is not None:
            escaped = escape if escaped is None else min(escaped, escape)
        evaluations += used
        if done == t.size or escape is not None:
            continue
        time = float(t[done - 1])
        if message == "over budget":
            failures.append(
                f"{label} stopped{which} at t = {time:g} s after {used:,} evaluations "
                f"(simulation.max_evaluations = {max_evaluations:,}); its values after that "
                "time are nan. A stick-slip or contact run switches often: use a fixed-step "
                "method such as rk4, or a higher max_evaluations"
            )
        else:
            failures.append(
                f"{label} failed{which} at t = {time:g} s ({message}); its values after that "
                "time are nan. Try looser rtol/atol, another adaptive method, or a "
                "fixed-step method such as rk4"
            )
    return out, evaluations, failures, escaped


class _Run:
    """One trajectory's pieces between events (see the module's notes)."""

    def __init__(self, solver_class, system, nonlinear, sw, f_of, rtol, atol, force):
        n = system.n_dof
        self.n, self.sw, self.f_of = n, sw, f_of
        self.solver_class, self.rtol, self.atol = solver_class, rtol, atol
        self.system, self.nonlinear = system, nonlinear
        name = solver_class.__name__
        self.options = {"jac": self.jac} if name in ("Radau", "BDF", "LSODA") else {}
        self.silent = not (sw.friction or sw.contacts or sw.escapes)  # no events to find
        if not sw.friction and scalar.applies(system, force, nonlinear):
            accel = scalar.acceleration(system, force, nonlinear)  # 1 DOF: floats, 20x faster
            self.fun = lambda s, y: np.array((y[1], accel(s, y[0], y[1])))

    def fun(self, s, y):
        n = self.n
        return np.concatenate((y[n:], self.sw.acceleration(self.f_of(s), y[:n], y[n:])))

    def jac(self, s, y):
        n, sw = self.n, self.sw
        dx, dv = self.nonlinear.jacobian(y[:n], y[n:])
        J = np.zeros((2 * n, 2 * n))
        J[:n, n:] = np.eye(n)
        J[n:, :n] = -sw.Minv @ (self.system.K + dx)
        J[n:, n:] = -sw.Minv @ (self.system.C + dv)
        return J

    def g(self, s, y):
        n = self.n
        return self.sw.events(self.f_of(s), y[:n], y[n:])

    def root(self, sol, j: int, a: float, b: float) -> float:
        import scipy.optimize

        return scipy.optimize.brentq(lambda s: self.g(s, sol(s))[j], a, b, xtol=1e-14)

    def solve(self, y0, t, out, bounds, jump_times, jumps, max_evaluations):
        """Fill ``out`` (2n, k) from ``y0`` (2n,); ``(evaluations, message, filled,
        escape time or None)``."""
        sw, f_of, g = self.sw, self.f_of, self.g
        a, state = float(t[0]), y0.copy()
        hit = np.flatnonzero(jump_times == a)
        if hit.size:
            state = state + jumps[:, hit[0]]
        state = sw.settle(f_of(a), state)
        out[:, 0] = state
        done, used, message = 1, 0, None
        piece, last = 0, bounds.size - 2  # the load's piece [bounds[piece], bounds[piece + 1]]
        signs = sw.heading(g(a, state))
        while done < t.size:
            end = float(bounds[piece + 1])
            solver = self.solver_class(
                self.fun, a, state, end, rtol=self.rtol, atol=self.atol, **self.options
            )
            event = None
            while solver.status == "running":
                try:
                    message = solver.step()
                except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
                    message = f"its arithmetic overflowed: {exc}"
                    break
                if solver.status == "failed":
                    break
                new = signs if self.silent else np.sign(g(solver.t, solver.y))
                crossed = np.flatnonzero((signs != 0) & (new != 0) & (new != signs))
                t_stop = solver.t
                sol = _Lazy(solver)
                if crossed.size:
                    roots = [self.root(sol, j, solver.t_old, solver.t) for j in crossed]
                    first = int(np.argmin(roots))
                    event, t_stop = int(crossed[first]), roots[first]
                reached = int(np.searchsorted(t, t_stop, side="right"))
                if event is None and solver.status == "finished" and piece == last:
                    reached = t.size
                if reached > done:
                    out[:, done:reached] = sol(t[done:reached])
                    done = reached
                if event is not None:
                    a, state = float(t_stop), sol(t_stop)
                    break
                if used + solver.nfev > max_evaluations and solver.status == "running":
                    message = "over budget"
                    break
                signs = np.where(new != 0, new, signs)
            used += solver.nfev
            if event is not None:
                if sw.escaped(event):
                    return used, message, done, a
                friction = event < len(sw.friction)
                stuck = friction and sw.sigma[event] == 0
                before = signs[event]
                state = sw.settle(
                    f_of(a),
                    state,
                    rest=event if friction and not stuck else None,
                    slip=event if stuck else None,
                )
                signs = sw.heading(g(a, state))
                if not friction:  # the contact just crossed: heading to its new side
                    signs[event] = -before
                if used > max_evaluations:
                    return used, "over budget", done, None
                continue
            if solver.status != "finished" or piece == last:
                break
            # the end of a load's piece: its impulse, then the next piece
            piece += 1
            a, state = end, solver.y.copy()
            hit = np.flatnonzero(jump_times == a)
            if hit.size:
                state = state + jumps[:, hit[0]]
            state = sw.settle(f_of(a), state)
            signs = sw.heading(g(a, state))
            if done < t.size and t[done] == a:
                out[:, done] = state
                done += 1
        if done == t.size and t.size > 1:  # an impulse at the last time: reported after it
            hit = np.flatnonzero(jump_times == t[-1])
            if hit.size:
                out[:, -1] += jumps[:, hit[0]]
        return used, message, done, None


class _Lazy:
    """A step's dense output, interpolated only if asked for (most steps cover no output
    time and no event)."""

    def __init__(self, solver):
        self.solver, self.sol = solver, None

    def __call__(self, s):
        if self.sol is None:
            self.sol = self.solver.dense_output()
        return self.sol(s)
