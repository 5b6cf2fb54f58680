"""Results of a frequency sweep: the response, its resonances and anti-resonances."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Resonance:
    """A local maximum of the amplitude ``|X_j(omega)|`` of one DOF.

    Attributes
    ----------
    dof : int
        DOF number, from 1.
    omega : float
        Frequency of the maximum [rad/s].
    ratio : float
        ``omega / reference`` [-].
    amplitude : float
        Peak amplitude ``|X_j|`` [m]; ``inf`` at an undamped natural frequency.
    bandwidth : float or None
        Half-power (-3 dB) bandwidth [rad/s]: distance between the frequencies on either side
        of the peak where ``|X_j| = amplitude / sqrt(2)``; ``None`` when the peak is undamped
        or when the curve does not fall to that level on one side (within the sweep, and
        before rising again).
    q : float or None
        Quality factor ``omega / bandwidth`` [-]; ``None`` when ``bandwidth`` is.
    """

    dof: int
    omega: float
    ratio: float
    amplitude: float
    bandwidth: float | None = None
    q: float | None = None


@dataclass(frozen=True)
class Antiresonance:
    """A notch of ``|X_j(omega)|``: a zero of the undamped response, on the damped curve.

    Attributes
    ----------
    dof : int
        DOF number, from 1.
    omega : float
        Frequency [rad/s]: the zero itself for an undamped system with a load of uniform
        phase, else the local minimum of the damped ``|X_j|`` beside that zero.
    ratio : float
        ``omega / reference`` [-].
    amplitude : float
        ``|X_j|`` there [m]; exactly 0 for a zero of an undamped response.
    """

    dof: int
    omega: float
    ratio: float
    amplitude: float


@dataclass(frozen=True)
class SupportForce:
    """The force the supports carry over a sweep, and where the mounts isolate.

    Attributes
    ----------
    force : ndarray, shape (k,)
        ``|F_T|`` [N] at each frequency.
    transmissibility : ndarray, shape (k,)
        ``|F_T| / |sum F|`` [-] (of the load at that frequency).
    crossings : ndarray, shape (c,)
        Frequencies [rad/s] where the transmissibility crosses 1, refined on the exact
        response, increasing.
    isolation_from : float or None
        The frequency [rad/s] above which the transmissibility stays below 1 to the end of
        the sweep; ``None`` when it ends at or above 1.
    """

    force: np.ndarray
    transmissibility: np.ndarray
    crossings: np.ndarray
    isolation_from: float | None


@dataclass(frozen=True, eq=False)
class FrequencySweep:
    """Steady-state response over a grid of frequencies, with its peaks and notches.

    Attributes
    ----------
    omega : ndarray, shape (k,)
        Angular frequencies [rad/s], strictly increasing.
    ratio : ndarray, shape (k,)
        ``omega / reference`` [-].
    reference : float
        Reference angular frequency [rad/s].
    response : ndarray, shape (k, n), complex
        Complex amplitudes ``X`` [m], axis order ``[frequency, dof]``.
    resonances : tuple of Resonance
        Every local maximum of every DOF, sorted by DOF then frequency.
    antiresonances : tuple of Antiresonance
        Every notch (zero of the undamped response) of every DOF, sorted by DOF then
        frequency.
    force : ndarray, shape (n,), complex, or None
        The force phasor ``F`` [N s^p] the response answers, when known.
    force_power : int
        ``p`` of a force ``F omega^p`` that grows with the frequency (2: a rotating
        unbalance, ``F = m_e`` [kg m]); 0 for a fixed force.
    supports : SupportForce or None
        The force the walls carry (one DOF or a chain under a load), when computed.
    """

    omega: np.ndarray
    ratio: np.ndarray
    reference: float
    response: np.ndarray
    resonances: tuple[Resonance, ...] = ()
    antiresonances: tuple[Antiresonance, ...] = ()
    force: np.ndarray | None = None
    force_power: int = 0
    supports: SupportForce | None = None

    def __post_init__(self):
        omega = np.array(self.omega, dtype=float)
        ratio = np.array(self.ratio, dtype=float)
        response = np.array(self.response, dtype=complex)
        if omega.ndim != 1 or ratio.shape != omega.shape:
            raise ValueError(
                f"`omega` and `ratio` must have the same shape (k,); got {omega.shape}, "
                f"{ratio.shape}"
            )
        if response.ndim != 2 or response.shape[0] != omega.size:
            raise ValueError(
                f"`response` must have shape (k, n) = ({omega.size}, n); got {response.shape}"
            )
        for name, a in (("omega", omega), ("ratio", ratio), ("response", response)):
            a.setflags(write=False)
            object.__setattr__(self, name, a)
        object.__setattr__(self, "reference", float(self.reference))
        object.__setattr__(self, "resonances", tuple(self.resonances))
        object.__setattr__(self, "antiresonances", tuple(self.antiresonances))

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom ``n``."""
        return self.response.shape[1]

    @property
    def amplitude(self) -> np.ndarray:
        """``|X|``, shape (k, n) [m]."""
        return np.abs(self.response)

    @property
    def phase(self) -> np.ndarray:
        """Phase of ``X`` against ``cos(omega t)``, shape (k, n) [deg], in ``[-180, 180)``."""
        return _phase_degrees(self.response)

    @property
    def phase_unwrapped(self) -> np.ndarray:
        """:attr:`phase` made continuous over frequency, shape (k, n) [deg].

        The limit of damping ``C -> 0+``: from the first frequency where ``X_j`` is finite
        and non-zero (its :attr:`phase`), each next such frequency takes the value of its
        :attr:`phase` plus a multiple of 360 nearest to the previous value
        ``+ 180 * (zeros - poles)``, the exact zeros (antiresonances of amplitude 0) and
        poles (resonances of amplitude ``inf``) of that DOF passed since (a lightly damped
        phase falls by 180 across a resonance and rises by 180 across a notch); a tie goes
        the way of that sum (a double zero, reported once, is a rise of 360). Without exact
        poles and zeros this is ``np.unwrap`` (period 360). ``nan`` where ``X_j`` is infinite
        (a pole) or exactly 0 (a zero of an undamped response): no phase there.
        """
        phase = self.phase
        out = np.full(phase.shape, np.nan)
        poles = [[] for _ in range(self.n_dof)]
        zeros = [[] for _ in range(self.n_dof)]
        for r in self.resonances:
            if math.isinf(r.amplitude):
                poles[r.dof - 1].append(r.omega)
        for a in self.antiresonances:
            if a.amplitude == 0.0:
                zeros[a.dof - 1].append(a.omega)
        x = self.response
        for j in range(phase.shape[1]):
            keep = np.flatnonzero(np.isfinite(x[:, j]) & (x[:, j] != 0))
            if keep.size == 0:
                continue
            w = self.omega[keep]
            # exact poles and zeros in (w[i - 1], w[i]]: the turn expected between samples
            passed = np.zeros(w.size)
            for events, turn in ((zeros[j], 180.0), (poles[j], -180.0)):
                if events:
                    at = np.searchsorted(w, np.asarray(events), side="left")
                    np.add.at(passed, at[(at > 0) & (at < w.size)], turn)
            p = phase[keep, j]
            if not passed.any():
                out[keep, j] = np.unwrap(p, period=360.0) + 0.0
                continue
            u = np.empty(w.size)
            u[0] = p[0]
            for i in range(1, w.size):
                target = u[i - 1] + passed[i]
                turns = (target - p[i]) / 360.0
                k = math.floor(turns + 0.5)
                if turns + 0.5 == k and passed[i] < 0:  # a tie, while the phase falls
                    k -= 1
                u[i] = p[i] + 360.0 * k
            out[keep, j] = u + 0.0  # never -0.0
        return out


def _phase_degrees(x: np.ndarray) -> np.ndarray:
    """``angle(x)`` [deg] in ``[-180, 180)``: a negative real ``x`` is -180 (damping -> 0+)."""
    deg = np.degrees(np.angle(x))
    return np.where(deg >= 180.0, deg - 360.0, deg) + 0.0  # + 0.0: never -0.0
