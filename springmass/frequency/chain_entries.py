"""A chain's response to a load on one mass from its elements, ``O(n)`` per frequency: one
entry at each frequency with nothing kept (:func:`chain_entries`), or every entry
(:func:`chain_response`), without solving a linear system.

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

#: Largest number of (element, frequency) pairs whose ``s`` and inertia are formed at once.
_WHOLE_ENTRIES = 1 << 19


def _through(chain, elements, inertias, ground, iw, w2, depth=None, quotients=None):
    """The series combinations of a chain's ``elements`` (indices, in the order met) from
    the dynamic stiffness ``ground`` (P,), each followed by the inertia of the next mass
    (``None``: the last); ``chain`` is ``(masses, springs, dampers)`` as lists.

    Returns the last combination and the product of the last ``depth[p]`` quotients of each
    frequency (the response carried along), and writes quotient ``t`` into ``quotients[t]``
    when given."""
    _, springs, dampers = chain
    size, steps = iw.size, len(elements)
    reach = 0 if depth is None else int(depth.max(initial=0))
    carried = np.ones(size, dtype=complex)
    ground = np.array(ground, dtype=complex)
    pivot = np.empty(size, dtype=complex)
    # few frequencies: every element's s and inertia at once (a step is then 4 numpy calls,
    # ~1 us each whatever the size); many: each as it comes (stays in cache)
    whole = steps * size <= _WHOLE_ENTRIES
    if whole:
        idx = np.asarray(elements)
        s_all = np.empty((steps, size), dtype=complex)
        s_all.real = np.asarray(springs)[idx][:, None]
        np.multiply(np.asarray(dampers)[idx][:, None], iw.imag, out=s_all.imag)
        inertia_all = np.outer([0.0 if m is None else m for m in inertias], w2)
    else:
        s = np.empty(size, dtype=complex)
        lost = np.empty(size)
    for t, (e, inertia) in enumerate(zip(elements, inertias)):
        q = pivot if quotients is None else quotients[t]
        if whole:
            s = s_all[t]
        else:
            np.multiply(iw, dampers[e], out=s)
            s.real = springs[e]
        np.add(s, ground, out=q)
        np.divide(s, q, out=q)  # the quotient q = s / (s + ground)
        if steps - t <= reach:
            np.multiply(carried, q, out=carried, where=depth >= steps - t)
        np.multiply(q, ground, out=ground)
        if inertia is not None:
            if whole:
                np.subtract(ground.real, inertia_all[t], out=ground.real)
            else:
                np.multiply(w2, inertia, out=lost)
                np.subtract(ground.real, lost, out=ground.real)
    return ground, carried


def _driving_point(chain, load, omega, right=None, left=None):
    """``(left, right, carry, back)``: the two sides' dynamic stiffness seen by mass
    ``load`` at ``omega`` (P,), and the products carried to the right and to the left
    (:func:`_through`; None for a side without masses). ``right`` and ``left`` are each
    ``(depth, quotients)`` for :func:`_through`, or None."""
    masses, springs, dampers = chain
    n = len(masses)
    iw, w2 = 1j * omega, omega * omega  # s_e = k_e + c_e (i omega): each part rounded once
    depth_r, store_r = (None, None) if right is None else right
    depth_l, store_l = (None, None) if left is None else left
    # the right part, from the far end (its wall, if any) to mass load + 1
    side = np.zeros(omega.size, dtype=complex)
    if springs[n:]:
        side.real, side.imag = springs[n], dampers[n] * omega
    carry = None  # the load on the last mass: its own inertia is added by the caller
    if load < n - 1:
        side.real -= masses[n - 1] * w2
        elements = range(n - 1, load, -1)
        inertias = [masses[e - 1] for e in elements[:-1]] + [None]
        side, carry = _through(chain, elements, inertias, side, iw, w2, depth_r, store_r)
    right_side = side
    # the left part, from the left wall to mass load - 1
    side = springs[0] + dampers[0] * iw
    back = None
    if load > 0:
        side.real -= masses[0] * w2
        elements = range(1, load + 1)
        inertias = [masses[e] for e in elements[:-1]] + [None]
        side, back = _through(chain, elements, inertias, side, iw, w2, depth_l, store_l)
    return side, right_side, carry, back


def _lists(chain):
    """``(masses, springs, dampers)`` of a ``ChainElements`` as lists (scalars per step)."""
    return tuple(a.tolist() for a in (chain.masses, chain.springs, chain.dampers))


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
    elements = _lists(chain)
    right_of, left_of = dofs > load, dofs < load
    with np.errstate(all="ignore"):
        right = (np.where(right_of, dofs - load, 0), None)
        left = (np.where(left_of, load - dofs, 0), None)
        left, right, carry, back = _driving_point(elements, load, omega, right, left)
        x = force / (left + right - omega * omega * elements[0][load])
        if carry is not None:
            x = np.where(right_of, x * carry, x)
        if back is not None:
            x = np.where(left_of, x * back, x)
    return x, np.isfinite(x)


def chain_response(
    chain, load: int, force: complex, omega: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The whole response ``X`` (P, n) [m] at ``omega`` (P,) [rad/s] of the chain under
    ``force`` [N] on mass ``load``, with ``ok`` (P,) as :func:`chain_entries`.

    Each entry is the load's own response times the quotients carried out to it, each
    relatively accurate: an entry is that of a chain whose elements differ from the given
    ones by a few units in the last place (a whole solve's back-substitution is accurate
    only against the largest entry)."""
    elements = _lists(chain)
    n = len(elements[0])
    quotients = np.empty((n, omega.size), dtype=complex)  # row i: X_i / X_{i-1} (right of
    # the load) or X_{i-1} / X_i (left of it and at it)
    with np.errstate(all="ignore"):
        right = (None, quotients[n - 1 : load : -1])  # in the order met: n - 1 down
        left = (None, quotients[1 : load + 1])
        left, right, _, _ = _driving_point(elements, load, omega, right, left)
        x = np.empty((n, omega.size), dtype=complex)
        x[load] = force / (left + right - omega * omega * elements[0][load])
        np.multiply(x[load], np.cumprod(quotients[load + 1 :], axis=0), out=x[load + 1 :])
        if load > 0:
            outward = np.cumprod(quotients[load:0:-1], axis=0)  # X_{load-1}, ..., X_0
            np.multiply(x[load], outward[::-1], out=x[:load])
        x = x.T
    return x, np.all(np.isfinite(x), axis=1)
