"""Results of a response spectrum: the peaks of a family of oscillators, and their histories."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class ResponseSpectrum:
    """Peak responses of a family of damped 1-DOF oscillators to one ground acceleration.

    Axis order: ``[damping_ratio, period]``. Units are SI.

    Attributes
    ----------
    periods : ndarray, shape (p,)
        Natural periods ``T = 2 pi / omega`` [s], in the order given.
    damping_ratios : ndarray, shape (d,)
        Damping ratios ``zeta`` [-].
    sd : ndarray, shape (d, p)
        Peak ``|z|``, relative displacement [m].
    sv : ndarray, shape (d, p)
        Peak ``|z'|``, relative velocity [m/s].
    sa : ndarray, shape (d, p)
        Peak ``|z'' + a_g|``, absolute acceleration [m/s^2].
    """

    periods: np.ndarray
    damping_ratios: np.ndarray
    sd: np.ndarray
    sv: np.ndarray
    sa: np.ndarray

    @property
    def omega(self) -> np.ndarray:
        """Natural angular frequencies ``2 pi / T`` [rad/s], shape (p,)."""
        return 2.0 * np.pi / self.periods

    @property
    def psv(self) -> np.ndarray:
        """Pseudo-velocity ``omega sd`` [m/s], shape (d, p)."""
        return self.omega * self.sd

    @property
    def psa(self) -> np.ndarray:
        """Pseudo-acceleration ``omega^2 sd`` [m/s^2], shape (d, p)."""
        return self.omega**2 * self.sd

    @property
    def peak_psa(self) -> np.ndarray:
        """Largest ``psa`` over the periods [m/s^2], shape (d,)."""
        return self.psa.max(axis=1)

    @property
    def peak_psa_period(self) -> np.ndarray:
        """Period of :attr:`peak_psa` [s], shape (d,) (the first one on a tie)."""
        return self.periods[np.argmax(self.psa, axis=1)]


@dataclass(frozen=True, eq=False)
class OscillatorResponse:
    """Time histories of the oscillators of a spectrum, at the record's samples.

    Axis order: ``[time, damping_ratio, period]``; ``z`` [m], ``v`` [m/s],
    ``absolute_acceleration`` [m/s^2], ``time`` [s] of shape (k,).
    """

    time: np.ndarray
    z: np.ndarray
    v: np.ndarray
    absolute_acceleration: np.ndarray
