"""Loads made of cosines: a frequency sweep (chirp) and a rotating unbalance.

Pure core: numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from ..system import HarmonicForce
from .base import Load, Pieces, harmonic_pieces, number, profile, set_fields, vector

#: How a :class:`Chirp`'s frequency moves from start to stop.
SPACINGS = ("linear", "log")


@dataclass(frozen=True, eq=False)
class Chirp(Load):
    """``f(t) = amplitude cos(theta(t))`` whose instantaneous frequency ``theta'(t)`` sweeps
    from ``start_frequency`` at ``t = 0`` to ``stop_frequency`` at ``t = sweep_duration``,
    linearly or geometrically in time, and is held at the end frequency outside the sweep.

    Parameters
    ----------
    amplitude : array_like, shape (n,)
        Force amplitude [N].
    start_frequency, stop_frequency : float
        Angular frequencies [rad/s], > 0.
    sweep_duration : float
        Length of the sweep [s], > 0.
    spacing : str
        ``"linear"`` or ``"log"``.
    phase : float
        ``theta(0)`` [rad].

    Notes
    -----
    A chirp has no piecewise exact solution; its reference is a tight adaptive solve. Its
    one breakpoint, the end of the sweep, is where the frequency's slope jumps.
    """

    amplitude: np.ndarray
    start_frequency: float
    stop_frequency: float
    sweep_duration: float
    spacing: str = "linear"
    phase: float = 0.0

    def __post_init__(self):
        if self.spacing not in SPACINGS:
            raise ValueError(
                f"`spacing` must be one of {', '.join(SPACINGS)}; got {self.spacing!r}"
            )
        positive = ("> 0", lambda x: x > 0)
        set_fields(
            self,
            amplitude=vector("amplitude", self.amplitude),
            start_frequency=number("start_frequency", self.start_frequency, *positive),
            stop_frequency=number("stop_frequency", self.stop_frequency, *positive),
            sweep_duration=number("sweep_duration", self.sweep_duration, *positive),
            phase=number("phase", self.phase),
        )

    @property
    def n_dof(self) -> int:
        return self.amplitude.size

    def frequency(self, t: ArrayLike) -> np.ndarray:
        """Instantaneous angular frequency ``theta'(t)`` [rad/s], the shape of ``t``."""
        w0, w1, T = self.start_frequency, self.stop_frequency, self.sweep_duration
        s = np.clip(np.asarray(t, dtype=float) / T, 0.0, 1.0)
        if self.spacing == "linear":
            return w0 + (w1 - w0) * s
        return w0 * (w1 / w0) ** s

    def angle(self, t: ArrayLike) -> np.ndarray:
        """``theta(t) = phase + integral of frequency from 0 to t`` [rad], the shape of ``t``."""
        t = np.asarray(t, dtype=float)
        w0, w1, T = self.start_frequency, self.stop_frequency, self.sweep_duration
        tau = np.clip(t, 0.0, T)
        log_ratio = np.log(w1 / w0)
        if self.spacing == "linear" or log_ratio == 0.0:
            swept = tau * (w0 + 0.5 * (w1 - w0) * tau / T)
        else:  # w0 T (r^(tau/T) - 1) / ln r, with expm1 keeping the digits near tau = 0
            swept = w0 * T * np.expm1(log_ratio * tau / T) / log_ratio
        held = w0 * np.minimum(t, 0.0) + w1 * np.maximum(t - T, 0.0)
        return self.phase + swept + held

    def _evaluate(self, t, right):
        return profile(t, np.cos(self.angle(t)), self.amplitude)

    def breakpoints(self) -> np.ndarray:
        return np.array([self.sweep_duration])

    def pieces(self, t0: ArrayLike, t1: ArrayLike) -> Pieces:
        raise ValueError(
            "a chirp has no exact pieces: its reference is an adaptive solve "
            "(reference_kind gives 'adaptive')"
        )


@dataclass(frozen=True, eq=False)
class Unbalance(Load):
    """A rotating unbalance ``f(t) = mass_eccentricity omega^2 cos(omega t + phase)
    direction``: the :class:`~springmass.system.HarmonicForce` of :meth:`as_harmonic`.

    Parameters
    ----------
    mass_eccentricity : float
        Unbalanced mass times its eccentricity [kg m], >= 0.
    omega : float
        Rotation speed [rad/s], >= 0.
    phase : float
        Phase [rad].
    direction : array_like, shape (n,), keyword only
        How the force is shared between the DOFs (``[1]`` for one DOF) [-].
    """

    mass_eccentricity: float
    omega: float
    phase: float = 0.0
    direction: np.ndarray = field(kw_only=True)

    def __post_init__(self):
        set_fields(
            self,
            mass_eccentricity=number(
                "mass_eccentricity", self.mass_eccentricity, ">= 0", lambda x: x >= 0
            ),
            omega=number("omega", self.omega, ">= 0", lambda x: x >= 0),
            phase=number("phase", self.phase),
            direction=vector("direction", self.direction),
        )

    @cached_property
    def _harmonic(self) -> HarmonicForce:
        return HarmonicForce(
            self.mass_eccentricity * self.omega**2 * self.direction, self.omega, self.phase
        )

    def as_harmonic(self) -> HarmonicForce:
        """The equivalent harmonic force, amplitude ``m_e omega^2 direction`` [N]."""
        return self._harmonic

    @property
    def n_dof(self) -> int:
        return self.direction.size

    def _evaluate(self, t, right):
        return self._harmonic(t)

    def pieces(self, t0: ArrayLike, t1: ArrayLike) -> Pieces:
        return harmonic_pieces(self._harmonic, np.atleast_1d(np.asarray(t0, float)))
