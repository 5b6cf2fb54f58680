"""Checks of the arguments of the public functions of the frequency package."""

from __future__ import annotations

import operator

import numpy as np

from ..system import HarmonicForce, LinearSystem
from .modes import SweepModes


def check_system(system) -> LinearSystem:
    if not isinstance(system, LinearSystem):
        raise TypeError(f"`system` must be a LinearSystem; got {type(system).__name__}")
    return system


def as_force(force, n: int) -> np.ndarray:
    if isinstance(force, HarmonicForce):
        force = force.amplitude * np.exp(1j * force.phase)
    try:
        f = np.atleast_1d(np.asarray(force, dtype=complex))
    except (TypeError, ValueError):
        raise ValueError("`force` must be an array of numbers of shape (n,)") from None
    if f.shape != (n,):
        raise ValueError(f"`force` must have shape ({n},) for {n} DOF; got {f.shape}")
    if not np.all(np.isfinite(f)):
        raise ValueError("`force` must contain only finite numbers")
    return f


def as_omega(omega, increasing: bool) -> np.ndarray:
    try:
        w = np.asarray(omega, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("`omega` must be an array of numbers of shape (k,)") from None
    if w.ndim == 0:
        w = w.reshape(1)
    if w.ndim != 1 or w.size == 0:
        raise ValueError(f"`omega` must be a non-empty vector of shape (k,); got shape {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError("`omega` must contain only finite values >= 0")
    if increasing:
        if w.size < 3:
            raise ValueError(f"`omega` must have at least 3 points to find peaks; got {w.size}")
        if np.any(np.diff(w) <= 0):
            raise ValueError("`omega` must be strictly increasing")
    return w


def as_reference(reference, modes: SweepModes | None) -> float:
    if reference is None:
        if modes is None or modes.lowest == 0.0:
            raise ValueError(
                "`reference` must be given: the system has no non-zero natural frequency"
            )
        return modes.lowest
    try:
        ref = float(reference)
    except (TypeError, ValueError):
        raise ValueError(f"`reference` must be a number [rad/s]; got {reference!r}") from None
    if not (np.isfinite(ref) and ref > 0):
        raise ValueError(f"`reference` must be finite and > 0 [rad/s]; got {reference}")
    return ref


#: Up to this many DOF every DOF's peaks and notches are searched by default; above it,
#: those of the DOFs where the load acts (a reader of a large model wants a few).
DEFAULT_DOF_LIMIT = 20


def as_dofs(dofs, force: np.ndarray) -> np.ndarray:
    """The DOFs to search, as ascending 0-based columns, shape (c,).

    ``dofs`` is a sequence of DOF numbers from 1, ``"all"``, or None: every DOF up to
    :data:`DEFAULT_DOF_LIMIT` DOF, else the DOFs where ``force`` (n,) is non-zero (every
    DOF when it is zero everywhere).
    """
    n = force.size
    if dofs is None:
        loaded = np.flatnonzero(force != 0)
        if n <= DEFAULT_DOF_LIMIT or loaded.size == 0:
            return np.arange(n)
        return loaded
    if isinstance(dofs, str):
        if dofs != "all":
            raise ValueError(f"`dofs` must be 'all' or a list of DOF numbers; got {dofs!r}")
        return np.arange(n)
    try:
        numbers = [int(operator.index(d)) for d in dofs]
    except TypeError:
        raise ValueError("`dofs` must be a list of whole DOF numbers from 1") from None
    if not numbers:
        raise ValueError("`dofs` must name at least one DOF")
    bad = [d for d in numbers if not 1 <= d <= n]
    if bad:
        raise ValueError(f"`dofs` must be DOF numbers from 1 to {n}; got {bad[0]}")
    return np.unique(np.asarray(numbers, dtype=int)) - 1
