"""What a method gives back: its trajectory, or the overflow that stopped it (shared by the
linear method kinds and the nonlinear time response)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A method's answer to an :class:`InitialValueProblem`.

    Attributes
    ----------
    states : ndarray, shape (2n, k, m)
        (state, time, initial state); ``nan`` after the time an adaptive solver reached.
    evaluations : int
        Right-hand-side evaluations over all initial states.
    failures : tuple of str
        One message per initial state an adaptive solver gave up on.
    warnings : tuple of str
        What else the caller should know: an impulse a fixed-step method applied at the
        next step, off its grid.
    """

    states: np.ndarray
    evaluations: int
    failures: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()


class StateOverflow(ArithmeticError):
    """A fixed-step method's state (or its energy) overflowed after ``reached`` output times."""

    def __init__(self, reached: int):
        super().__init__(f"the state overflowed after {reached} output times")
        self.reached = reached
