"""The public frequency analyses, run on the dimensionless system: sweep, find_resonances."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import ArrayLike

from ..results import ModalResult
from ..results.sweep import Antiresonance, FrequencySweep, Resonance
from ..system import HarmonicForce, LinearSystem
from .checks import as_dofs, as_force, as_omega, as_reference, check_system
from .mode_peaks import mode_resonances
from .modes import SweepModes, sweep_modes
from .resonances import find_extrema
from .stiffness import DynamicStiffness


def find_resonances(
    system: LinearSystem,
    force: ArrayLike | HarmonicForce,
    omega: ArrayLike,
    response: np.ndarray | None = None,
    reference: float | None = None,
    dofs: ArrayLike | str | None = None,
) -> tuple[tuple[Resonance, ...], tuple[Antiresonance, ...]]:
    """Every resonance (local maximum) and anti-resonance (notch at a zero) of some DOFs.

    Parameters
    ----------
    system : LinearSystem
        The system, ``n`` DOF.
    force : array_like, shape (n,), real or complex, or HarmonicForce
        Force phasor ``F`` [N].
    omega : array_like, shape (k,)
        Strictly increasing sweep frequencies [rad/s], at least 3; peaks and notches are
        searched strictly inside ``(omega[0], omega[-1])``.
    response : array_like, shape (k, n), complex, optional
        ``frequency_response(system, force, omega)`` if already computed.
    reference : float, optional
        Reference frequency [rad/s] for the ratios; default the lowest non-zero natural
        frequency.
    dofs : sequence of int, or "all", optional
        DOF numbers (from 1) to search; default every DOF up to
        :data:`~springmass.frequency.checks.DEFAULT_DOF_LIMIT` DOF, else the DOFs where the
        force acts.

    Returns
    -------
    resonances : tuple of Resonance
    antiresonances : tuple of Antiresonance
        Sorted by DOF, then frequency.

    Notes
    -----
    Every local maximum of ``|X_j|`` is a resonance, refined on the exact response (not an
    interpolant): amplitudes are exact to rounding, frequencies to about ``sqrt(eps)`` times
    the bandwidth. An undamped natural frequency in ``[omega[0], omega[-1]]`` is a pole,
    reported with ``amplitude = inf`` for each DOF that takes part in the mode.
    Anti-resonances are the zeros of the undamped ``X_j``, reported at the damped notch
    beside each (none where damping has filled it). A peak too narrow to touch a sample, even
    with the points added around each natural frequency, is missed. The cost grows as
    ``n^3 (1 + c) + n * n_extrema`` for ``c`` DOFs searched.
    """
    system = check_system(system)
    F = as_force(force, system.n_dof)
    columns = as_dofs(dofs, F)
    w = as_omega(omega, increasing=True)
    modes = sweep_modes(system, F)
    ref = as_reference(reference, modes)
    if response is not None:
        response = np.asarray(response, dtype=complex)
        if response.shape != (w.size, system.n_dof):
            raise ValueError(
                f"`response` must have shape ({w.size}, {system.n_dof}); got {response.shape}"
            )
    _, resonances, antiresonances = _dimensionless_sweep(
        system, F, w, ref, modes, columns, response
    )
    return resonances, antiresonances


def _exponent(a: np.ndarray) -> int:
    """``e`` with ``2^(e - 1) <= max|a| < 2^e`` (0 for an all-zero ``a``)."""
    return math.frexp(float(np.max(np.abs(a))))[1]


def _scaled(response: np.ndarray, gain: float) -> np.ndarray:
    """``response * gain`` part by part, so that ``inf + 0j`` stays ``inf + 0j``."""
    out = np.empty_like(response)
    out.real, out.imag = response.real * gain, response.imag * gain
    return out


def _dimensionless_sweep(
    system: LinearSystem,
    F: np.ndarray,
    w: np.ndarray,
    ref: float,
    modes: SweepModes,
    columns: np.ndarray,
    response: np.ndarray | None = None,
    force_power: int = 0,
):
    """``(response, resonances, antiresonances)``, computed on the dimensionless system.

    ``K/k0``, ``M/m0`` and ``C/sqrt(k0 m0)`` at ``omega/omega0`` under ``F/f0`` (``k0``,
    ``m0``, ``f0`` powers of two near the largest entries, so that scaling is exact,
    ``omega0 = sqrt(k0/m0)`` also one) has the response
    ``X k0 / f0`` exactly; the peak search then never squares a number near the ends of the
    double range (a heavy, soft, lightly damped system under a large load has
    ``|X| ~ 1e200``, whose ``1/|X|^2`` underflows). ``modes`` are the system's own
    (:func:`sweep_modes`); scaling changes only their frequencies. Results come back in SI units,
    poles at the system's own natural frequencies.
    """
    # Powers of two only: the scaled numbers are the system's own digits (dividing by
    # max|K| = 1e12 + 1 rounds a 1 N/m mount under 1e12 N/m links to ~1e-4).
    chain = system.elements
    if chain is None:
        e_k, e_m = _exponent(system.K), _exponent(system.M)
    else:  # max|K| from its bands: no n x n array (K's entries, all of them, are in them)
        bands = system.bands
        e_k = _exponent(np.concatenate([bands[2].main, bands[2].off]))
        e_m = _exponent(bands[0].main)
    e_k += (e_k - e_m) % 2  # even e_k - e_m (and e_k + e_m): omega0 and sqrt(k0 m0) exact
    e_f = _exponent(F)
    f0 = math.ldexp(1.0, e_f)
    w0, gain = math.ldexp(1.0, (e_k - e_m) // 2), math.ldexp(1.0, e_f - e_k)
    gain *= w0**force_power  # F omega^p = (F / f0) (omega / w0)^p f0 w0^p: exact
    e_c = (e_k + e_m) // 2
    if chain is None:
        unit = LinearSystem(
            np.ldexp(system.M, -e_m), np.ldexp(system.C, -e_c), np.ldexp(system.K, -e_k)
        )
    else:  # the chain of the scaled elements: the scaled matrices, and the elements kept
        unit = LinearSystem.chain(
            np.ldexp(chain.masses, -e_m),
            np.ldexp(chain.springs, -e_k),
            np.ldexp(chain.dampers, -e_c),
        )
    Fu = F / f0
    unit_modes = dataclasses.replace(
        modes, omega=modes.omega / w0, lowest=modes.lowest / w0, highest=modes.highest / w0
    )
    engine = DynamicStiffness(unit, Fu, unit_modes, force_power)
    unit_response = engine.solve(w / w0) if response is None else _scaled(response, 1 / gain)
    resonances, antiresonances = find_extrema(
        engine, w / w0, unit_response, unit_modes, ref / w0, columns
    )

    def in_si(r: Resonance) -> Resonance:
        omega = r.omega * w0
        if math.isinf(r.amplitude):  # a pole: exactly the system's natural frequency
            omega = float(modes.omega[np.argmin(np.abs(modes.omega - omega))])
        bandwidth = None if r.bandwidth is None else r.bandwidth * w0
        return dataclasses.replace(
            r,
            omega=omega,
            amplitude=r.amplitude * gain,
            bandwidth=bandwidth,
            q=None if bandwidth is None else omega / bandwidth,
        )

    resonances = tuple(in_si(r) for r in resonances)
    antiresonances = tuple(
        dataclasses.replace(a, omega=a.omega * w0, amplitude=a.amplitude * gain)
        for a in antiresonances
    )
    if response is None:
        response = _scaled(unit_response, gain)
    return response, resonances, antiresonances


def sweep(
    system: LinearSystem,
    force: ArrayLike | HarmonicForce,
    omega: ArrayLike,
    reference: float | None = None,
    modes: ModalResult | None = None,
    force_power: int = 0,
    dofs: ArrayLike | str | None = None,
) -> FrequencySweep:
    """Frequency response over ``omega`` with the resonances and anti-resonances of
    ``dofs``, and one resonance per mode.

    Parameters
    ----------
    system : LinearSystem
        The system, ``n`` DOF.
    force : array_like, shape (n,), real or complex, or HarmonicForce
        Force phasor ``F`` [N].
    omega : array_like, shape (k,)
        Strictly increasing angular frequencies [rad/s], at least 3, all >= 0 (build them as
        ``reference * ratio_grid(...)``).
    reference : float, optional
        Reference angular frequency [rad/s] of ``ratio``; default the lowest non-zero
        undamped natural frequency.
    modes : ModalResult, optional
        The system's :func:`~springmass.modal.modal_analysis`, when the caller has it.
    force_power : int, optional
        ``p`` of a force that grows as ``F omega^p`` (``force`` then in N s^p): 2 for a
        rotating unbalance, ``F = m_e`` [kg m] in the direction it acts. Default 0.
    dofs : sequence of int, or "all", optional
        DOF numbers (from 1) whose peaks and notches are searched (see
        :func:`find_resonances`; default every DOF up to 20 DOF, else the loaded ones).

    Returns
    -------
    FrequencySweep
        ``response`` of shape (k, n) [m], peaks and notches from :func:`find_resonances`
        (of the response to ``F omega^p``), ``mode_resonances`` from the modal terms
        (:func:`~springmass.frequency.mode_peaks.mode_resonances`).
    """
    if force_power not in (0, 2):
        raise ValueError(f"`force_power` must be 0 or 2; got {force_power!r}")
    system = check_system(system)
    F = as_force(force, system.n_dof)
    columns = as_dofs(dofs, F)
    w = as_omega(omega, increasing=True)
    modes = sweep_modes(system, F, modes)
    ref = as_reference(reference, modes)
    response, resonances, antiresonances = _dimensionless_sweep(
        system, F, w, ref, modes, columns, force_power=force_power
    )
    return FrequencySweep(
        omega=w,
        ratio=w / ref,
        reference=ref,
        response=response,
        resonances=resonances,
        antiresonances=antiresonances,
        force=F,
        force_power=force_power,
        dofs=tuple(int(j) + 1 for j in columns),
        mode_resonances=mode_resonances(modes, ref, force_power),
    )
