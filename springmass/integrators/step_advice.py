"""Advice on a fixed step: which steps are stable, and which resolve the fastest motion.

A method's one-step map (:func:`~springmass.integrators.fixed_step.one_step_map`) decides its
stability: the largest stable step is found by bisection on the map's spectral radius.

A nonlinear system is judged by its tangent at the stiffest state it reaches
(:func:`stiffened`): a hardening spring's ``k + 3 k3 x_max^2``, a stop's contact stiffness
once it is touched, a quadratic damper's ``2 c2 |v|_max``. The linear system alone would
call a step stable or fine that the stiffened motion is not.
"""

from __future__ import annotations

import numpy as np

from ..modal import damping_free, modal_analysis, modes_without_damping
from ..system import LinearSystem
from . import get_method
from .fixed_step import one_step_map

#: Fewest steps per period of the fastest motion (the highest natural frequency or the
#: forcing frequency) before a run is called coarse.
MIN_STEPS_PER_PERIOD = 20


#: How the highest natural frequency of a stiffened system is named in a sentence.
STIFFENED = "highest natural frequency of the system stiffened at the amplitudes reached"


def fastest_motion(
    omega_max: float, forcing_frequency: float = 0.0, natural: str = "highest natural frequency"
) -> tuple[float, str]:
    """``(omega, what)``: the faster of the highest natural frequency ``omega_max`` and the
    ``forcing_frequency`` [rad/s], and its name in a sentence (``natural`` for the first:
    :data:`STIFFENED` of a nonlinear system)."""
    if forcing_frequency > omega_max:
        return forcing_frequency, "forcing frequency"
    return omega_max, natural


def stiffened(system: LinearSystem, nonlinear, x: np.ndarray, v: np.ndarray) -> LinearSystem:
    """``system`` with each nonlinear element's tangent at its stiffest state over the
    displacements ``x`` [m] and velocities ``v`` [m/s] (each shape (..., n)) added:
    ``K + sum max(0, dg/dd) b b^T`` and ``C + sum max(0, dg/ds) b b^T``, the slopes taken at
    the extremes of ``d = b . x`` and ``s = b . v`` (where a cubic spring, a stop and a
    quadratic damper are stiffest; a softening spring and friction add nothing).
    ``system`` itself when ``nonlinear`` is ``None`` or adds nothing."""
    if nonlinear is None or not nonlinear.elements:
        return system
    x = np.reshape(np.asarray(x, dtype=float), (-1, system.n_dof))
    v = np.reshape(np.asarray(v, dtype=float), (-1, system.n_dof))
    K, C = system.K.copy(), system.C.copy()
    for e in nonlinear.elements:
        b = e.b
        d, s = x @ b, v @ b
        ends_d = np.array([np.nanmin(d, initial=0.0), np.nanmax(d, initial=0.0)])
        ends_s = np.array([np.nanmin(s, initial=0.0), np.nanmax(s, initial=0.0)])
        gd, _ = e.slopes(ends_d, np.zeros(2))
        _, gs = e.slopes(np.zeros(2), ends_s)
        bb = np.outer(b, b)
        K += max(0.0, float(np.max(gd))) * bb
        C += max(0.0, float(np.max(gs))) * bb
    if np.array_equal(K, system.K) and np.array_equal(C, system.C):
        return system
    return LinearSystem(system.M, C, K)


def resolving_step(omega: float) -> float:
    """The largest step [s] with :data:`MIN_STEPS_PER_PERIOD` steps per period of ``omega``."""
    return 2 * np.pi / (omega * MIN_STEPS_PER_PERIOD)


def spectral_radius(
    integrator: str, system: LinearSystem, step: float, drift: np.ndarray | None = None
) -> float:
    """Spectral radius of the free one-step map of a fixed-step method (> 1: unstable).

    An undamped rigid-body mode (``K phi = 0``, ``C phi = 0``) is a free drift
    ``x = x0 + v0 t`` that every method reproduces exactly: a Jordan block at eigenvalue 1,
    which ``eigvals`` returns as ``1 +/- sqrt(eps)``. Its invariant subspace
    ``{(phi a, phi b)}`` (``drift``, from :func:`drift_subspace` unless given) is therefore
    split off, and the radius is that of the map on the rest (the block ``Q_E^T T Q_E`` of
    the map in an orthonormal basis ``[Q_R, Q_E]``).
    """
    T = one_step_map(get_method(integrator).step, system, None, step)
    n2 = 2 * system.n_dof
    T = T[:n2, :n2]
    drift = drift_subspace(system) if drift is None else drift
    if drift.shape[1]:
        Q = np.linalg.qr(drift, mode="complete")[0]
        rest = Q[:, drift.shape[1] :]
        T = rest.T @ T @ rest
    return float(np.max(np.abs(np.linalg.eigvals(T)), initial=0.0))


def drift_subspace(system: LinearSystem) -> np.ndarray:
    """Basis (2n, 2r) of ``{(phi a, phi b)}`` over the undamped rigid-body modes ``phi``."""
    modes = modes_without_damping(system)
    rigid = modes.mode_shapes[:, modes.natural_frequencies == 0.0]
    free = rigid[:, [damping_free(system.C, rigid[:, [i]]) for i in range(rigid.shape[1])]]
    n, r = free.shape
    basis = np.zeros((2 * n, 2 * r))
    basis[:n, :r] = free
    basis[n:, r:] = free
    return basis


def largest_stable_step(integrator: str, system: LinearSystem, step: float) -> float | None:
    """The largest step [s] below ``step`` at which the method's free map is stable.

    Found by bisection on the spectral radius of the one-step map, so it holds for every
    fixed-step method (``2 / omega_max`` for Verlet and Euler-Cromer undamped, about
    ``2.83 / omega_max`` for RK4). ``None`` when only steps below ``1e-3 / omega_max`` are
    stable (forward Euler on an undamped system is unstable at every step).
    """
    tol = 1e-12
    omega_max = max(float(modal_analysis(system).natural_frequencies[-1]), 1e-300)
    drift = drift_subspace(system)  # once: the bisection evaluates ~30 radii

    def radius(h: float) -> float:
        return spectral_radius(integrator, system, h, drift)

    if radius(step) <= 1 + tol:
        return step
    lo = step
    while radius(lo) > 1 + tol:
        lo /= 2
        if lo * omega_max < 1e-3:
            return None  # "stable" only at steps far too small to be of use
    hi = 2 * lo
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if radius(mid) > 1 + tol:
            hi = mid
        else:
            lo = mid
        if hi - lo <= 1e-6 * lo:
            break
    return lo


def stability_hint(integrator: str, system: LinearSystem, step: float) -> str:
    """A sentence saying which step would be stable, or which method to use instead, for a
    run whose state overflowed."""
    return _stability_sentence(integrator, step, largest_stable_step(integrator, system, step))


def _stability_sentence(integrator: str, step: float, limit: float | None) -> str:
    """:func:`stability_hint` given ``limit``, the :func:`largest_stable_step`."""
    if limit == step:
        return (
            f"{integrator} is stable at this step: the motion itself outgrows double "
            "precision; rescale the units (forces, stiffnesses, initial states)"
        )
    if limit is None:
        return (
            f"{integrator} is unstable at every step for this system; "
            "use euler-cromer, verlet, newmark, rk4 or exact"
        )
    return (
        f"{integrator} is stable here only for step < {limit:.4g} s (step is {step:g} s); "
        "use a smaller step, or newmark or exact, which are stable at any step"
    )


def error_hint(
    integrator: str, system: LinearSystem, step: float, fastest: tuple[float, str]
) -> str:
    """What to change when a fixed-step method's error exceeds the motion: a stable step
    (see :func:`stability_hint`) or, at a step that is stable, one that resolves the
    fastest motion ``fastest`` (``(omega, what)`` of :func:`fastest_motion`)."""
    limit = largest_stable_step(integrator, system, step)
    if limit != step:
        return _stability_sentence(integrator, step, limit)
    omega, what = fastest
    if omega > 0 and 2 * np.pi / (omega * step) < MIN_STEPS_PER_PERIOD:
        return (
            f"{integrator} is stable at this step, but step {step:g} s is too coarse for the "
            f"{what} ({omega:.4g} rad/s, {2 * np.pi / (omega * step):.1f} steps per period); "
            f"use step <= {resolving_step(omega):.3g} s"
        )
    return (
        f"{integrator} is stable at this step; the error is its truncation error "
        "accumulated over the run: use a smaller step, or exact"
    )


def meaningless_warning(integrator: str, error: float, scale: float, hint: str) -> str:
    """The warning of a run whose largest error ``error`` [m] exceeds the motion itself
    (its largest exact displacement ``scale`` [m]), with what to change (``hint``: an
    :func:`error_hint` for a fixed step)."""
    return (
        f"{integrator}'s error ({error:.3g} m) exceeds the motion itself "
        f"(largest |x_exact| {scale:.3g} m): the numerical result is meaningless; {hint}"
    )


def fastest_rate(system: LinearSystem) -> float:
    """Largest ``|s|`` [1/s] over the eigenvalues of the state matrix (0 for a free mass)."""
    A, _ = system.state_matrices()
    return float(np.max(np.abs(np.linalg.eigvals(A)))) if A.size else 0.0


def coarse_step_warning(
    omega_max: float,
    step: float,
    integrator: str,
    forcing_frequency: float = 0.0,
    natural: str = "highest natural frequency",
) -> str | None:
    """The warning of a ``step`` [s] too coarse for the fastest motion of a run (fewer than
    :data:`MIN_STEPS_PER_PERIOD` steps per period), or None: the highest natural frequency
    ``omega_max`` [rad/s] (named ``natural``, see :func:`fastest_motion`) or, when it is
    higher, the ``forcing_frequency`` [rad/s]."""
    omega, what = fastest_motion(omega_max, forcing_frequency, natural)
    if omega <= 0:
        return None
    per_period = 2 * np.pi / (omega * step)
    if per_period >= MIN_STEPS_PER_PERIOD:
        return None
    return (
        f"step {step:g} s gives only {per_period:.1f} steps per period of the {what} "
        f"({omega:.4g} rad/s); use step <= {resolving_step(omega):.3g} s "
        f"{get_method(integrator).step_role}"
    )
