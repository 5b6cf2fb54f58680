"""Step, ramp, pulse (rectangular, half-sine, triangular) and ideal impulse loads.

Each is ``amplitude * g(t)`` with a scalar profile ``g``; times [s], amplitudes [N].
Pure core: numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from .base import HarmonicTerm, Load, Pieces, number, profile, set_fields, vector

#: The shapes a :class:`Pulse` may have.
PULSE_SHAPES = ("rectangular", "half-sine", "triangular")


@dataclass(frozen=True, eq=False)
class Step(Load):
    """``f(t) = amplitude`` for ``t >= start``, else 0.

    Parameters
    ----------
    amplitude : array_like, shape (n,)
        Force after the step [N].
    start : float
        Time of the step [s].
    """

    amplitude: np.ndarray
    start: float = 0.0

    def __post_init__(self):
        set_fields(
            self, amplitude=vector("amplitude", self.amplitude), start=number("start", self.start)
        )

    @property
    def n_dof(self) -> int:
        return self.amplitude.size

    def _evaluate(self, t, right):
        on = t >= self.start if right else t > self.start
        return profile(t, on.astype(float), self.amplitude)

    def breakpoints(self) -> np.ndarray:
        return np.array([self.start])


@dataclass(frozen=True, eq=False)
class Ramp(Load):
    """``f(t)`` rises linearly from 0 at ``start`` to ``amplitude`` at ``start + rise_time``,
    then holds it.

    Parameters
    ----------
    amplitude : array_like, shape (n,)
        Force held after the rise [N].
    start : float
        Start of the rise [s].
    rise_time : float, keyword only
        Duration of the rise [s], > 0.
    """

    amplitude: np.ndarray
    start: float = 0.0
    rise_time: float = field(kw_only=True)

    def __post_init__(self):
        set_fields(
            self,
            amplitude=vector("amplitude", self.amplitude),
            start=number("start", self.start),
            rise_time=number("rise_time", self.rise_time, "> 0", lambda x: x > 0),
        )

    @property
    def n_dof(self) -> int:
        return self.amplitude.size

    def _evaluate(self, t, right):
        g = np.clip((t - self.start) / self.rise_time, 0.0, 1.0)
        return profile(t, g, self.amplitude)

    def breakpoints(self) -> np.ndarray:
        return np.unique([self.start, self.start + self.rise_time])


@dataclass(frozen=True, eq=False)
class Pulse(Load):
    """A pulse of ``duration`` from ``start``; zero outside ``[start, start + duration]``.

    ``shape`` is ``"rectangular"`` (``amplitude`` throughout), ``"half-sine"``
    (``amplitude sin(pi (t - start) / duration)``) or ``"triangular"`` (linear up to
    ``amplitude`` at mid-duration and back down).

    Parameters
    ----------
    amplitude : array_like, shape (n,)
        Peak force [N].
    duration : float
        Length of the pulse [s], > 0.
    start : float
        Start of the pulse [s].
    shape : str, keyword only
        One of :data:`PULSE_SHAPES`.
    """

    amplitude: np.ndarray
    duration: float
    start: float = 0.0
    shape: str = field(kw_only=True)

    def __post_init__(self):
        if self.shape not in PULSE_SHAPES:
            raise ValueError(
                f"`shape` must be one of {', '.join(PULSE_SHAPES)}; got {self.shape!r}"
            )
        set_fields(
            self,
            amplitude=vector("amplitude", self.amplitude),
            duration=number("duration", self.duration, "> 0", lambda x: x > 0),
            start=number("start", self.start),
        )

    @property
    def n_dof(self) -> int:
        return self.amplitude.size

    @property
    def stop(self) -> float:
        """End of the pulse [s]."""
        return self.start + self.duration

    def _evaluate(self, t, right):
        s = (t - self.start) / self.duration  # 0 -> 1 over the pulse
        inside = (
            (t >= self.start) & (t < self.stop) if right else (t > self.start) & (t <= self.stop)
        )
        if self.shape == "rectangular":
            g = inside.astype(float)
        elif self.shape == "half-sine":
            g = np.where(inside, np.sin(np.pi * s), 0.0)
        else:
            g = np.where(inside, 1.0 - np.abs(2.0 * s - 1.0), 0.0)
        return profile(t, g, self.amplitude)

    def breakpoints(self) -> np.ndarray:
        times = [self.start, self.stop]
        if self.shape == "triangular":
            times.append(self.start + 0.5 * self.duration)
        return np.unique(times)

    def pieces(self, t0: ArrayLike, t1: ArrayLike) -> Pieces:
        if self.shape != "half-sine":
            return super().pieces(t0, t1)
        # A half-sine is a harmonic term at omega = pi / duration, switched on by its window.
        t0, t1 = np.atleast_1d(np.asarray(t0, float)), np.atleast_1d(np.asarray(t1, float))
        zeros = np.zeros((t0.size, self.n_dof))
        active = (t0 >= self.start) & (t1 <= self.stop)
        quadrature = np.column_stack((np.zeros(self.n_dof), self.amplitude))
        term = HarmonicTerm(np.pi / self.duration, quadrature, self.start, active)
        return Pieces(zeros, zeros, (term,))


@dataclass(frozen=True, eq=False)
class Impulse(Load):
    """An ideal impulse ``magnitude * delta(t - at)``: the force itself is zero; the
    velocity jumps by ``M^-1 magnitude`` at ``at``.

    Parameters
    ----------
    magnitude : array_like, shape (n,)
        Impulse per DOF [N s].
    at : float
        Time of the impulse [s].
    """

    magnitude: np.ndarray
    at: float = 0.0

    def __post_init__(self):
        set_fields(self, magnitude=vector("magnitude", self.magnitude), at=number("at", self.at))

    @property
    def n_dof(self) -> int:
        return self.magnitude.size

    def _evaluate(self, t, right):
        return np.zeros(t.shape + (self.n_dof,))

    def breakpoints(self) -> np.ndarray:
        return np.array([self.at])

    def impulses(self) -> tuple[tuple[float, np.ndarray], ...]:
        return ((self.at, self.magnitude),)
