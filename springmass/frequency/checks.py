"""Checks of the arguments of the public functions of the frequency package."""

from __future__ import annotations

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
