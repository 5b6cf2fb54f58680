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


def modal_peak(
    omega_n: float, zeta: float, undamped: bool, force_power: int = 0
) -> tuple[float | None, float | None]:
    """``(omega, q)``: the peak frequency [rad/s] and quality factor [-] of a modal term
    (see :class:`~springmass.results.ModeResonance`) under a force ``F omega^p``.

    For ``p = 2`` (an unbalance) the term's squared magnitude is
    ``1 / ((s - 1)^2 + 4 zeta^2 s)`` in ``s = (omega_n / omega)^2``: the same curve in ``s``
    as the constant force's in ``u``, so its peak is at ``omega_n / sqrt(1 - 2 zeta^2)``
    and its half-power points at ``omega_n / sqrt(s+/-)``.
    """
    if undamped:
        return omega_n, math.inf
    u_peak = 1.0 - 2.0 * zeta * zeta
    if u_peak <= 0.0:
        return None, None
    root = math.sqrt(u_peak)
    omega = omega_n * root if force_power == 0 else omega_n / root
    spread = 2.0 * zeta * math.sqrt(1.0 - zeta * zeta)
    if u_peak - spread <= 0.0:
        return omega, None  # no half-power point below (above, for p = 2) the peak
    # sqrt(u+) - sqrt(u-) = (u+ - u-) / (sqrt(u+) + sqrt(u-)): no cancellation for small zeta
    width = 2.0 * spread / (math.sqrt(u_peak + spread) + math.sqrt(u_peak - spread))
    if force_power == 0:
        return omega, root / width
    # omega_n (1 / sqrt(s-) - 1 / sqrt(s+)) = omega_n width / sqrt(s+ s-)
    return omega, math.sqrt((u_peak + spread) * (u_peak - spread)) / (root * width)


def mode_resonances(
    modes: SweepModes, reference: float, force_power: int = 0
) -> tuple[ModeResonance, ...]:
    """The :class:`~springmass.results.ModeResonance` of every mode group of ``modes``
    (SI units), ratios against ``reference`` [rad/s], under a force ``F omega^p``."""
    out = []
    for g in range(modes.omega.size):
        omega_n, zeta = float(modes.omega[g]), float(modes.zeta[g])
        omega, q = modal_peak(omega_n, zeta, bool(modes.undamped[g]), force_power)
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
