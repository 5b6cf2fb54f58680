"""The switching of a nonlinear system: friction's stick and slip, a stop's contact, an escape.

Friction is not smoothed. Each friction element is in one *mode*: sliding with a fixed
direction ``sigma = +-1`` (force ``sigma F b``), or stuck (``b . v = 0``, its force the one
that keeps it stuck). While stuck, the elements of the stuck set ``S`` (directions
``B = [b_e]``) carry the forces ``lambda = G^-1 B^T M^-1 r``, ``G = B^T M^-1 B``, where ``r``
is every other force; the acceleration is ``M^-1 (r - B lambda)``, so ``B^T a = 0``.

The events a piece of the run ends at: a sliding element's velocity reaching 0 (it sticks
when ``|lambda| <= F`` there, else it reverses), a stuck element's force reaching ``F`` (it
slips, in the direction of ``lambda``), a stop's gap being reached (its force has a kink
there), and a softening spring's displacement leaving its well far behind (an escape).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..system import LinearSystem
from .forces import CoulombFriction, CubicSpring, NonlinearForces, Stop

#: A softening spring's motion has escaped once ``|d|`` exceeds this many times the edge
#: of its well, ``sqrt(k / |k3|)``: there its force is 100 times the linear spring's.
ESCAPE_FACTOR = 10.0


def well_edge(system: LinearSystem, spring: CubicSpring) -> float:
    """``sqrt(k / |k3|)`` [m] of a softening spring, with ``k = b^T K b / (b^T b)^2`` the
    linear stiffness along its direction: beyond it, the spring pushes outward."""
    b = spring.b
    k = max(float(b @ system.K @ b) / float(b @ b) ** 2, 0.0)
    return float(np.sqrt(k / abs(spring.coefficient)))


def escape_bounds(
    system: LinearSystem, nonlinear: NonlinearForces
) -> list[tuple[np.ndarray, float]]:
    """``(b, bound)`` [m] per softening spring: ``|b . x| > bound`` is an escape."""
    return [
        (e.b, ESCAPE_FACTOR * well_edge(system, e))
        for e in nonlinear.of_type(CubicSpring)
        if e.coefficient < 0
    ]


@dataclass
class Switching:
    """The modes and forces of one trajectory (see the module's notes).

    ``sigma[e]`` is +1 or -1 for a sliding friction element ``e``, 0 for a stuck one.
    """

    system: LinearSystem
    nonlinear: NonlinearForces

    def __post_init__(self):
        self.friction = self.nonlinear.of_type(CoulombFriction)
        self.others = NonlinearForces(
            self.nonlinear.n_dof,
            tuple(e for e in self.nonlinear.elements if not isinstance(e, CoulombFriction)),
        )
        self.B = np.array([e.b for e in self.friction]).reshape(-1, self.system.n_dof).T
        self.F = np.array([e.force_level for e in self.friction])
        self.Minv = np.linalg.inv(self.system.M)
        self.sigma = np.zeros(len(self.friction))
        stops = self.nonlinear.of_type(Stop)
        self.contacts = [
            (e.b, offset)
            for e in stops
            for offset, side in ((e.gap, "positive"), (-e.gap, "negative"))
            if e.side in (side, "both")
        ]
        self.escapes = escape_bounds(self.system, self.nonlinear)

    # -- forces ------------------------------------------------------------------------

    def _free_forces(self, f: np.ndarray, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``f - C v - K x - f_others - sum(sliding sigma F b)`` [N], shape (n,)."""
        s = self.system
        r = f - s.C @ v - s.K @ x - self.others.force(x, v)
        sliding = self.sigma != 0
        return r - self.B[:, sliding] @ (self.sigma[sliding] * self.F[sliding])

    def stuck_forces(self, r: np.ndarray) -> np.ndarray:
        """``lambda`` [N] of the stuck elements for the other forces ``r``."""
        stuck = self.sigma == 0
        if not stuck.any():
            return np.empty(0)
        Bs = self.B[:, stuck]
        G = Bs.T @ self.Minv @ Bs
        return np.linalg.solve(G, Bs.T @ (self.Minv @ r))

    def acceleration(self, f: np.ndarray, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        r = self._free_forces(f, x, v)
        stuck = self.sigma == 0
        if stuck.any():
            r = r - self.B[:, stuck] @ self.stuck_forces(r)
        return self.Minv @ r

    # -- events ------------------------------------------------------------------------

    def events(self, f: np.ndarray, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The event functions' values: per friction element ``b . v`` (sliding) or
        ``F - |lambda|`` (stuck), per stop side ``b . x - offset``, per softening spring
        ``bound - |b . x|``."""
        values = []
        if self.friction:
            s = self.B.T @ v
            stuck = self.sigma == 0
            slip = np.zeros(len(self.friction))
            if stuck.any():
                slip[stuck] = self.F[stuck] - np.abs(self.stuck_forces(self._free_forces(f, x, v)))
            values.append(np.where(stuck, slip, s))
        values.append(np.array([b @ x - offset for b, offset in self.contacts]))
        values.append(np.array([bound - abs(b @ x) for b, bound in self.escapes]))
        return np.concatenate(values) if values else np.empty(0)

    def escaped(self, which: int) -> bool:
        """Whether event ``which`` is an escape."""
        return which >= len(self.friction) + len(self.contacts)

    def settle(
        self, f: np.ndarray, y: np.ndarray, rest: int | None = None, slip: int | None = None
    ) -> np.ndarray:
        """Choose the friction modes at a state ``y`` (2n,) at the start or after an event,
        and return the state (the stuck elements' velocities set to 0 exactly).

        An element with ``b . v = 0`` (or ``rest``, whose velocity has just reached 0) is
        tried stuck; ``slip`` (whose stuck force has just reached ``F``) slides in the
        direction of its force. The stuck whose force would exceed ``F`` slip, the largest
        excess first, until the rest hold.
        """
        if not self.friction:
            return y
        n = self.system.n_dof
        x, v = y[:n], y[n:]
        if slip is not None:
            lam = self.stuck_forces(self._free_forces(f, x, v))
            which = int(np.flatnonzero(np.flatnonzero(self.sigma == 0) == slip)[0])
            sigma = self.sigma.copy()
            sigma[slip] = np.sign(lam[which]) or 1.0
        else:
            sigma = np.sign(self.B.T @ v) if rest is None else self.sigma.copy()
            if rest is not None:
                sigma[rest] = 0.0
        self.sigma = sigma
        while (self.sigma == 0).any():
            stuck = np.flatnonzero(self.sigma == 0)
            lam = self.stuck_forces(self._free_forces(f, x, v))
            excess = np.abs(lam) - self.F[stuck] * (1 + 1e-12)
            worst = int(np.argmax(excess))
            if excess[worst] <= 0:
                break
            self.sigma[stuck[worst]] = np.sign(lam[worst])
        stuck = self.sigma == 0
        if stuck.any():  # project out the stuck velocities, keeping the momentum M v
            Bs = self.B[:, stuck]
            G = Bs.T @ self.Minv @ Bs
            v = v - self.Minv @ Bs @ np.linalg.solve(G, Bs.T @ v)
        return np.concatenate((x, v))

    def heading(self, values: np.ndarray) -> np.ndarray:
        """The signs the events start a piece with: a sliding element's direction, +1 for a
        stuck one (its force below ``F``), the others' own signs (0: not yet known)."""
        signs = np.sign(values)
        k = len(self.friction)
        signs[:k] = np.where(self.sigma == 0, 1.0, self.sigma)
        return signs
