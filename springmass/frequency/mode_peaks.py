"""One resonance per mode, from the closed form of its modal term.

Mode ``i`` adds ``phi_j (phi^T F) / (omega_n^2 - omega^2 + 2 i zeta omega_n omega)`` to
``X_j``; with ``u = (omega / omega_n)^2`` its squared magnitude is proportional to
``1 / ((1 - u)^2 + 4 zeta^2 u)``, largest at ``u = 1 - 2 zeta^2`` and at half of that
where ``u = 1 - 2 zeta^2 +/- 2 zeta sqrt(1 - zeta^2)``. No solve is needed: the list costs
``O(g)`` once the modes are known, whatever the model's size.
"""

from __future__ import annotations

import math

from ..results.sweep import ModeResonance
from .modes import SweepModes


def modal_peak(omega_n: float, zeta: float, undamped: bool) -> tuple[float | None, float | None]:
    """``(omega, q)``: the peak frequency [rad/s] and quality factor [-] of a modal term
    (see :class:`~springmass.results.ModeResonance`)."""
    if undamped:
        return omega_n, math.inf
    u_peak = 1.0 - 2.0 * zeta * zeta
    if u_peak <= 0.0:
        return None, None
    omega = omega_n * math.sqrt(u_peak)
    spread = 2.0 * zeta * math.sqrt(1.0 - zeta * zeta)
    if u_peak - spread <= 0.0:
        return omega, None  # no half-power point below the peak
    # sqrt(u+) - sqrt(u-) = (u+ - u-) / (sqrt(u+) + sqrt(u-)): no cancellation for small zeta
    width = 2.0 * spread / (math.sqrt(u_peak + spread) + math.sqrt(u_peak - spread))
    return omega, math.sqrt(u_peak) / width


def mode_resonances(modes: SweepModes, reference: float) -> tuple[ModeResonance, ...]:
    """The :class:`~springmass.results.ModeResonance` of every mode group of ``modes``
    (SI units), ratios against ``reference`` [rad/s]."""
    out = []
    for g in range(modes.omega.size):
        omega_n, zeta = float(modes.omega[g]), float(modes.zeta[g])
        omega, q = modal_peak(omega_n, zeta, bool(modes.undamped[g]))
        out.append(
            ModeResonance(
                mode=int(modes.first[g]) + 1,
                dof=int(modes.peak_dof[g]) + 1,
                omega_n=omega_n,
                zeta=zeta,
                omega=omega,
                ratio=None if omega is None else omega / reference,
                q=q,
                multiplicity=int(modes.multiplicity[g]),
                excited=bool(modes.participates[g].any()),
            )
        )
    return tuple(out)
