"""Steady-state frequency response, resonances and anti-resonances of a linear system.

Conventions used in this package
--------------------------------
* ``n`` is the number of degrees of freedom (DOF); ``k`` the number of frequencies.
* ``omega`` [rad/s] has shape ``(k,)``; ``ratio = omega / reference`` [-] with a reference
  angular frequency ``reference`` [rad/s] (by default the lowest non-zero undamped natural
  frequency).
* ``force`` is the complex amplitude (phasor) ``F`` [N] of shape ``(n,)`` of the load
  ``f(t) = Re(F exp(i omega t))``; a real ``F`` is ``F cos(omega t)`` and
  ``F = amplitude * exp(1j * phase)`` is :class:`~springmass.system.HarmonicForce`
  ``amplitude * cos(omega t + phase)`` (a ``HarmonicForce`` is accepted wherever a force is;
  its own ``omega`` is ignored).
* ``response`` is the complex amplitude ``X`` [m] of the steady state
  ``x(t) = Re(X exp(i omega t))``, solution of ``(K - omega^2 M + i omega C) X = F``; arrays of
  responses have shape ``(k, n)``, axis order ``[frequency, dof]``.
* Amplitude ``|X|`` is in metres (not dB); phase ``angle(X)`` is in degrees in ``[-180, 180)``,
  measured against ``cos(omega t)`` (so against the force itself when ``F`` is real and
  positive): ``0`` below a resonance, ``-90`` at it, towards ``-180`` above it. A real
  negative response (undamped above a resonance) is ``-180``, the limit of damping
  ``C -> 0+``, never ``+180``; ``phase_unwrapped`` is the same phase made continuous over
  frequency, the limit ``C -> 0+`` too (-180 across each pole, +180 across each zero of
  an undamped response; see :attr:`FrequencySweep.phase_unwrapped`).
* DOFs in :class:`Resonance` / :class:`Antiresonance` are numbered from 1; array columns from 0.
* Where the dynamic stiffness ``K - omega^2 M + i omega C`` is singular to working precision
  (an undamped system exactly at a natural frequency, or ``omega = 0`` with a rigid-body mode)
  every entry of the response at that frequency is ``inf + 0j``; no error is raised and no
  numpy warning is emitted.

Pure core: numpy/scipy only, no I/O. The public names below are imported lazily, so that
importing one light module of the package (``springmass.frequency.grid``) does not import
scipy with the solvers.
"""

from __future__ import annotations

_API = {
    "Antiresonance": "results",
    "FrequencySweep": "results",
    "Resonance": "results",
    "find_resonances": "analysis",
    "frequency_response": "stiffness",
    "ratio_grid": "grid",
    "sweep": "analysis",
}

__all__ = sorted(_API)


def __getattr__(name: str):
    if name in _API:
        from ..results import sweep as results  # relative: no importlib here
        from . import analysis, grid, stiffness

        modules = {"analysis": analysis, "grid": grid, "results": results, "stiffness": stiffness}
        value = getattr(modules[_API[name]], name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
