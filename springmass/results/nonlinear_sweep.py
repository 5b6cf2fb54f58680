"""Results of nonlinear frequency responses: the harmonic-balance curve, the backbone, and
the time-domain stepped-sine experiment.

Axis order, once for all: ``[point, harmonic row, dof]`` for coefficients, where the ``2H + 1``
rows are the mean, then ``cos(k omega t)`` and ``sin(k omega t)`` for ``k = 1..H``
(``x(t) = Z[0] + sum_k Z[2k-1] cos k omega t + Z[2k] sin k omega t``, [m]); amplitudes per
harmonic ``[point, k, dof]`` with ``k = 0..H`` (``|mean|``, then ``sqrt(a_k^2 + b_k^2)``) [m];
``peak`` is ``max_t |x_j(t)|`` over the period [m]. Frequencies are angular [rad/s]. DOF
columns are numbered from 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class TurningPoint:
    """A fold of the frequency response: where ``omega`` reverses along the curve.

    Attributes
    ----------
    omega : float
        Jump frequency [rad/s].
    index : int
        The fold lies between points ``index`` and ``index + 1`` of the curve.
    coefficients : ndarray, shape (2H + 1, n)
        The periodic solution there [m].
    amplitude : ndarray, shape (H + 1, n)
        Its amplitude per harmonic [m].
    peak : ndarray, shape (n,)
        ``max_t |x_j(t)|`` [m].
    sweep : int
        ``+1`` when a sweep up in frequency, following the stable branch, ends (jumps) here;
        ``-1`` for a sweep down; ``0`` when neither side of the fold is stable.
    """

    omega: float
    index: int
    coefficients: np.ndarray
    amplitude: np.ndarray
    peak: np.ndarray
    sweep: int


@dataclass(frozen=True, eq=False)
class NonlinearSweep:
    """The periodic steady states of a forced nonlinear system along a continuation in
    frequency, load ``F cos(omega t)``.

    Attributes
    ----------
    omega : ndarray, shape (k,)
        [rad/s], in order along the curve: not monotonic through turning points.
    coefficients : ndarray, shape (k, 2H + 1, n)
        Harmonic-balance coefficients [m].
    amplitude : ndarray, shape (k, H + 1, n)
        Amplitude per harmonic [m]; ``amplitude[:, 1]`` is the fundamental.
    peak : ndarray, shape (k, n)
        ``max_t |x_j(t)|`` [m] (on 512 phases of the period).
    exponents : ndarray, shape (k, 2n), complex
        Floquet exponents [1/s] (Hill's method), by decreasing real part.
    stable : ndarray, shape (k,), bool
        Whether every exponent has a real part ``<= 0`` (to ``1e-9 omega``).
    turning_points : tuple of TurningPoint
        In order along the curve.
    force : ndarray, shape (n,)
        ``F`` [N].
    harmonics : int
        ``H``.
    samples : int
        AFT time samples per period.
    complete : bool
        Whether the continuation reached the end of the frequency range.
    reason : str
        Why it stopped (``"end of range"`` when complete).
    """

    omega: np.ndarray
    coefficients: np.ndarray
    amplitude: np.ndarray
    peak: np.ndarray
    exponents: np.ndarray
    stable: np.ndarray
    turning_points: tuple
    force: np.ndarray
    harmonics: int
    samples: int
    complete: bool
    reason: str

    @property
    def multipliers(self) -> np.ndarray:
        """Floquet multipliers ``exp(lambda 2 pi / omega)``, shape (k, 2n) [-]."""
        return np.exp(self.exponents * (2 * np.pi / self.omega[:, None]))

    @property
    def jump_frequencies(self) -> tuple[float, ...]:
        """The turning points' frequencies [rad/s], in order along the curve."""
        return tuple(p.omega for p in self.turning_points)

    def segments(self) -> list[tuple[int, int, bool]]:
        """Runs of equal stability as ``(start, stop, stable)``, ``stop`` exclusive; adjacent
        runs share their boundary point (so each run is drawn as one unbroken line)."""
        runs, start = [], 0
        for i in range(1, len(self.stable)):
            if self.stable[i] != self.stable[start]:
                runs.append((start, i + 1, bool(self.stable[start])))
                start = i
        runs.append((start, len(self.stable), bool(self.stable[start])))
        return runs


@dataclass(frozen=True, eq=False)
class Backbone:
    """The free, undamped periodic response's frequency against its amplitude.

    Attributes
    ----------
    amplitude : ndarray, shape (k,)
        ``x_dof(0)`` [m], the displacement of the reference DOF at the turning point
        ``t = 0`` of its motion (the peak for a single cubic spring).
    omega : ndarray, shape (k,)
        Frequency of the free oscillation [rad/s].
    coefficients : ndarray, shape (k, 2H + 1, n)
        The periodic solutions [m] (phase: ``x'_dof(0) = 0``, no ``sin`` term at the fundamental).
    peak : ndarray, shape (k, n)
        ``max_t |x_j(t)|`` [m].
    dof : int
        The reference DOF (column, from 0).
    harmonics : int
        ``H``.
    """

    amplitude: np.ndarray
    omega: np.ndarray
    coefficients: np.ndarray
    peak: np.ndarray
    dof: int
    harmonics: int


@dataclass(frozen=True, eq=False)
class Jump:
    """A jump seen in a stepped-sine experiment, located between two steady states.

    Attributes
    ----------
    omega_before, omega_after : float
        The last frequency on the branch and the first after the jump [rad/s].
    amplitude_before, amplitude_after : float
        The fundamental amplitude of the watched DOF there [m].
    """

    omega_before: float
    omega_after: float
    amplitude_before: float
    amplitude_after: float

    @property
    def omega(self) -> float:
        """The jump frequency [rad/s]: the middle of the bracket."""
        return 0.5 * (self.omega_before + self.omega_after)


@dataclass(frozen=True, eq=False)
class SteppedSine:
    """One pass of a time-domain stepped-sine experiment (steady state at each frequency).

    Attributes
    ----------
    omega : ndarray, shape (k,)
        The steps [rad/s], in the order run.
    coefficients : ndarray, shape (k, 2H + 1, n)
        Fourier coefficients of one steady period [m] (``t`` from the start of a period).
    amplitude : ndarray, shape (k, H + 1, n)
        Amplitude per harmonic [m].
    peak : ndarray, shape (k, n)
        ``max |x_j|`` on the sampled steady period [m].
    periods : ndarray, shape (k,), int
        Forcing periods integrated at each step.
    converged : ndarray, shape (k,), bool
        Whether the period-to-period change met the tolerance within the period budget.
    jumps : tuple of Jump
        Jumps of the watched DOF's fundamental amplitude, refined by bisection.
    final_state : ndarray, shape (2n,)
        ``[x, v]`` at the end of the last step (the start of a following pass).
    """

    omega: np.ndarray
    coefficients: np.ndarray
    amplitude: np.ndarray
    peak: np.ndarray
    periods: np.ndarray
    converged: np.ndarray
    jumps: tuple
    final_state: np.ndarray


@dataclass(frozen=True, eq=False)
class JumpAgreement:
    """One jump direction of a stepped-sine experiment beside harmonic balance.

    Attributes
    ----------
    direction : int
        ``+1`` for the sweep up in frequency, ``-1`` for the sweep down.
    experiment, harmonic_balance : tuple of float
        The experiment's bracketed jump frequencies and the turning points where a sweep in
        this direction jumps [rad/s], each sorted.
    relative_error : tuple of float
        ``|experiment - harmonic_balance| / harmonic_balance`` of each pair (when both
        counts are equal, else empty).
    """

    direction: int
    experiment: tuple[float, ...]
    harmonic_balance: tuple[float, ...]
    relative_error: tuple[float, ...]


@dataclass(frozen=True, eq=False)
class SteppedSineCheck:
    """The stepped-sine experiment checked against the harmonic-balance curve.

    Attributes
    ----------
    jumps : tuple of JumpAgreement
        Up (``+1``) then down (``-1``).
    amplitude_error : float
        The largest ``max_j |A_j - A_j^HB| / max_j A_j^HB`` of the fundamental amplitudes
        over the compared steps (``A^HB`` solved at the step's frequency from the step's own
        coefficients: the branch it is on) [-]; ``nan`` when none was compared.
    compared : int
        Steps compared (both passes).
    near_jumps : int
        Steps left out for lying within ``margin`` (relative) of a turning point.
    unsolved : int
        Steps whose harmonic balance did not converge from their own coefficients, or that
        did not reach their steady state (both counted as disagreement).
    jump_tolerance, amplitude_tolerance, margin : float
        The bounds [-]: relative error of the jump frequencies and of the amplitudes, and
        the distance from a turning point inside which amplitudes are not compared.
    problems : tuple of str
        Each bound that was not met, in words; empty when the two agree.
    """

    jumps: tuple[JumpAgreement, ...]
    amplitude_error: float
    compared: int
    near_jumps: int
    unsolved: int
    jump_tolerance: float
    amplitude_tolerance: float
    margin: float
    problems: tuple[str, ...]

    @property
    def agrees(self) -> bool:
        """Whether every bound is met."""
        return not self.problems


@dataclass(frozen=True, eq=False)
class NonlinearFrequencySweep:
    """A scenario's ``sweep:`` of a system with ``nonlinear:`` forces: the harmonic-balance
    curve or the stepped-sine experiment up and down, with the backbone beside it.

    Attributes
    ----------
    method : str
        ``"harmonic-balance"`` or ``"stepped-sine"``.
    reference : float
        The frequency ratios' reference [rad/s].
    curve : NonlinearSweep or None
        The harmonic-balance continuation (of ``harmonic-balance``).
    up, down : SteppedSine or None
        The experiment's two passes (of ``stepped-sine``, or of ``harmonic-balance`` with
        ``sweep.stepped_sine``, the experiment run beside the curve).
    backbone : Backbone or None
        The undamped conservative system's backbone of the lowest mode, up to the largest
        response (``None`` when it cannot be followed, e.g. without a conservative force).
    harmonics : int
        ``H``.
    check : SteppedSineCheck or None
        The experiment against the curve, when both ran.
    """

    method: str
    reference: float
    curve: NonlinearSweep | None
    up: SteppedSine | None
    down: SteppedSine | None
    backbone: Backbone | None
    harmonics: int
    check: SteppedSineCheck | None = None

    @property
    def warnings(self) -> tuple[str, ...]:
        """What a reader must know: steps short of their steady state, a failed check."""
        out = []
        if self.up is not None:
            unconverged = sum(int(np.count_nonzero(~p.converged)) for p in (self.up, self.down))
            if unconverged:
                out.append(
                    f"stepped sine: {unconverged} steps did not reach their steady state "
                    "within the period budget"
                )
        if self.check is not None and not self.check.agrees:
            out += [f"stepped sine against harmonic balance: {p}" for p in self.check.problems]
        return tuple(out)
