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


@dataclass(frozen=True)
class ModeResonance:
    """The resonance of one mode (a group of equal natural frequencies), from its modal
    term ``phi_j (phi^T F) / (omega_n^2 - omega^2 + 2 i zeta omega_n omega)``.

    Attributes
    ----------
    mode : int
        Mode number, from 1 (the first of the group, as in the modal analysis).
    dof : int
        DOF number, from 1, where the mode's term of the response is largest (where its
        shape is largest, when the load misses the mode).
    omega_n : float
        Undamped natural frequency [rad/s].
    zeta : float
        Modal damping ratio ``phi^T C phi / (2 omega_n)`` [-] (mass-normalised ``phi``;
        exact for proportional damping).
    omega : float or None
        Damped peak frequency ``omega_n sqrt(1 - 2 zeta^2)`` [rad/s]; ``omega_n`` for an
        undamped mode; ``None`` when ``zeta >= 1 / sqrt(2)`` (no peak above 0).
    ratio : float or None
        ``omega / reference`` [-].
    q : float or None
        Quality factor ``omega / bandwidth`` [-] of the half-power points of the modal
        term, ``~ 1 / (2 zeta)``; ``inf`` for an undamped mode; ``None`` when the term
        does not fall to half power below the peak (``zeta > sin(pi / 8)``) or has no peak.
    multiplicity : int
        Number of modes at this frequency.
    excited : bool
        Whether the load excites the mode at any DOF.
    """

    mode: int
    dof: int
    omega_n: float
    zeta: float
    omega: float | None
    ratio: float | None
    q: float | None
    multiplicity: int = 1
    excited: bool = True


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
    dofs : tuple of int
        The DOF numbers (from 1, ascending) whose resonances and antiresonances were
        searched, and which a table of the sweep holds; default every DOF.
    mode_resonances : tuple of ModeResonance
        One resonance per mode with a non-zero natural frequency, ascending.
    columns : tuple of int or None
        The DOF numbers (from 1, ascending) of ``response``'s columns, when it holds only
        some DOFs of a larger model (a sparse sweep keeps its output DOFs only); ``None``:
        column ``j`` is DOF ``j + 1`` of every DOF. ``dofs`` are among them.
    truncation : dict or None
        How a sparse method computed the response
        (:meth:`~springmass.results.modal_sweep.ModalSweep.truncation`: the method, the modes
        superposed and the truncation error); ``None`` for the dense engine.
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
    dofs: tuple[int, ...] | None = None
    mode_resonances: tuple[ModeResonance, ...] = ()
    columns: tuple[int, ...] | None = None
    truncation: dict | None = None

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
        object.__setattr__(self, "mode_resonances", tuple(self.mode_resonances))
        n = response.shape[1]
        columns = tuple(range(1, n + 1))
        if self.columns is not None:
            given = tuple(int(d) for d in self.columns)
            if len(given) != n or list(given) != sorted(set(given)) or given[0] < 1:
                raise ValueError(
                    f"`columns` must be {n} ascending distinct DOF numbers from 1, one per "
                    "column of `response`"
                )
            columns = given
            object.__setattr__(self, "columns", columns)
        dofs = columns if self.dofs is None else tuple(int(d) for d in self.dofs)
        if not dofs or list(dofs) != sorted(set(dofs)) or not set(dofs) <= set(columns):
            raise ValueError(
                "`dofs` must be ascending distinct DOF numbers among the response's columns"
            )
        object.__setattr__(self, "dofs", dofs)

    @property
    def n_dof(self) -> int:
        """Number of columns of ``response`` (every DOF, unless ``columns`` says otherwise)."""
        return self.response.shape[1]

    @property
    def dof_columns(self) -> np.ndarray:
        """The columns (from 0) of ``response`` that hold ``dofs``."""
        if self.columns is None:
            return np.asarray(self.dofs, dtype=int) - 1
        return np.searchsorted(np.asarray(self.columns), np.asarray(self.dofs))

    def column(self, dof: int) -> int:
        """The column (from 0) of ``response`` of DOF ``dof`` (from 1)."""
        return dof - 1 if self.columns is None else self.columns.index(dof)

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
                poles[self.column(r.dof)].append(r.omega)
        for a in self.antiresonances:
            if a.amplitude == 0.0:
                zeros[self.column(a.dof)].append(a.omega)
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
