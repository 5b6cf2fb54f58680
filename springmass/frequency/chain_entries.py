"""Single entries of a chain's response to a load on one mass, from its elements, in ``O(n)``
per frequency and ``O(1)`` memory per frequency: no ``n``-vector is solved or kept.

Seen from mass ``i``, the part of the chain to its right (mass ``i`` included) is the dynamic
stiffness ``R_i = -omega^2 m_i + s_{i+1} R_{i+1} / (s_{i+1} + R_{i+1})``, ``s_e = k_e + i omega
c_e`` (the series combination of element ``i + 1`` with the rest), ending at the right wall
(``s_n``) or at a free end (nothing); ``L_i`` likewise from the left wall. The load's own mass
``l`` then moves by ``X_l = F_l / (-omega^2 m_l + left + right)``, and the response passes to
the right mass by mass as ``X_{i+1} = q X_i``, ``q = s_{i+1} / (s_{i+1} + R_{i+1})`` (the force
balance at mass ``i + 1``), to the left likewise.

These continued fractions are Gaussian elimination without row exchanges
(:func:`~springmass.frequency.chain.solve_chain`'s ``g``), but only the one entry is wanted,
and for it none are needed: each step's rounding is a relative change of the next element (of
its mass, spring or damper), so the entry is that of a chain whose elements differ from the
given ones by a few units in the last place, a pivot near zero included (its large quotient
enters the next step only through ``s / (s + R)``). A frequency at which a quotient is not
finite (an exact zero pivot) is flagged for the caller.
"""

from __future__ import annotations

import numpy as np


def chain_entries(
    chain, load: int, force: complex, omega: np.ndarray, dofs: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``X[dofs[p]]`` at ``omega[p]`` of the chain under ``force`` [N] on mass ``load``.

    Parameters
    ----------
    chain : ChainElements
        ``masses`` (n,) [kg], ``springs`` and ``dampers`` (n,) or (n + 1,) [N/m], [N s/m].
    load : int
        The loaded mass, from 0.
    force : complex
        Its force phasor ``F_l`` [N].
    omega : ndarray, shape (P,)
        Angular frequencies [rad/s].
    dofs : ndarray of int, shape (P,)
        The mass (from 0) whose response is wanted at each frequency.

    Returns
    -------
    values : ndarray, shape (P,), complex
        ``X_j`` [m].
    ok : ndarray, shape (P,), bool
        False where a quotient was not finite (the value is then meaningless).
    """
    masses, springs, dampers = (a.tolist() for a in (chain.masses, chain.springs, chain.dampers))
    n, size = len(masses), omega.size
    iw = 1j * omega  # s_e = k_e + c_e (i omega): the parts k_e and omega c_e, each rounded once
    w2 = omega * omega
    right_of, left_of = dofs > load, dofs < load
    s, pivot = np.empty(size, dtype=complex), np.empty(size, dtype=complex)

    def through(elements, inertias, ground, depth):
        """The series combinations along ``elements`` (indices, in the order met) from
        ``ground``, each followed by the inertia of the next mass (``None``: the last), and
        the product of the last ``depth[p]`` quotients (the response carried along)."""
        carried = np.ones(size, dtype=complex)
        steps, reach = len(elements), int(depth.max(initial=0))
        for t, (e, inertia) in enumerate(zip(elements, inertias)):
            np.multiply(iw, dampers[e], out=s)
            s.real = springs[e]
            np.add(s, ground, out=pivot)
            np.divide(s, pivot, out=pivot)  # the quotient q = s / (s + ground)
            if steps - t <= reach:
                np.multiply(carried, pivot, out=carried, where=depth >= steps - t)
            ground = pivot * ground
            if inertia is not None:
                ground.real -= inertia * w2
        return ground, carried

    with np.errstate(all="ignore"):
        # the right part, from the far end (its wall, if any) to mass load + 1
        right = np.zeros(size, dtype=complex)
        if springs[n:]:
            right.real, right.imag = springs[n], dampers[n] * omega
        carry = None  # the load on the last mass: its own inertia is added below
        if load < n - 1:
            right.real -= masses[n - 1] * w2
            elements = range(n - 1, load, -1)
            inertias = [masses[e - 1] for e in elements[:-1]] + [None]
            depth = np.where(right_of, dofs - load, 0)
            right, carry = through(elements, inertias, right, depth)
        # the left part, from the left wall to mass load - 1
        left = springs[0] + dampers[0] * iw
        if load > 0:
            left.real -= masses[0] * w2
            elements = range(1, load + 1)
            inertias = [masses[e] for e in elements[:-1]] + [None]
            depth = np.where(left_of, load - dofs, 0)
            left, back = through(elements, inertias, left, depth)
        else:
            back = None
        x = force / (left + right - w2 * masses[load])
        if carry is not None:
            x = np.where(right_of, x * carry, x)
        if back is not None:
            x = np.where(left_of, x * back, x)
    return x, np.isfinite(x)
