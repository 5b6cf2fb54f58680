"""The convergence order of a fixed-step method: the log-log slope of its max error
against the step (:func:`fit_order`), and when that fitted order is far from the method's
own (:func:`far_order_warning`).

Pure numerical core: numpy only.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .results import OrderFit

if TYPE_CHECKING:
    from .results import MethodResult

__all__ = [
    "FAR_ORDER",
    "ROUNDING_FLOOR",
    "far_order_warning",
    "fit_order",
    "fitted_order",
]

#: Errors below ``ROUNDING_FLOOR * scale`` (``scale = max |x_exact|``) are rounding, not
#: truncation: accumulated over 1e4 to 1e5 steps it is about 1e-13 to 3e-13 of the
#: amplitude. Such points are left out of the order fit.
ROUNDING_FLOOR = 1e-12
#: A fitted order is far from the method's order ``p`` when ``|fitted - p| > FAR_ORDER * p``
#: (relative: a quarter of an order for Euler, one order for rk4): the steps are then not
#: in the method's asymptotic range, or something else than its truncation error
#: dominates; ``compare`` warns. The paper's underdamped case fits within 0.06 of each.
FAR_ORDER = 0.25


def fit_order(
    steps: ArrayLike, errors: ArrayLike, scale: float = 1.0, floor: float = ROUNDING_FLOOR
) -> OrderFit:
    """Fit the convergence order: the log-log least-squares slope of error against step.

    Parameters
    ----------
    steps, errors : array_like, shape (k,)
        Step sizes [s] and max errors [m].
    scale : float
        Size of the solution [m], e.g. ``max |x_exact|``.
    floor : float
        Points with ``error < floor * scale`` are at the rounding floor and are left out, as
        are non-finite errors and errors ``>= scale`` (no accuracy left: a diverging or
        pre-asymptotic step).
    """
    h = np.asarray(steps, dtype=float)
    e = np.asarray(errors, dtype=float)
    if h.shape != e.shape or h.ndim != 1:
        raise ValueError(
            f"`steps` and `errors` must be 1-D of one length; got {h.shape}, {e.shape}"
        )
    with np.errstate(invalid="ignore"):
        used = np.isfinite(e) & (e >= floor * scale) & (e < scale) & (e > 0) & (h > 0)
    if np.unique(h[used]).size < 2:
        return OrderFit(None, float("nan"), tuple(bool(u) for u in used))
    slope, intercept = np.polyfit(np.log(h[used]), np.log(e[used]), 1)
    return OrderFit(float(slope), float(np.exp(intercept)), tuple(bool(u) for u in used))


def far_order_warning(m: MethodResult) -> str | None:
    """The warning for a fixed-step method whose fitted order is far from its own
    (:data:`FAR_ORDER`), else ``None`` (no fit, no order, or close enough)."""
    fitted, nominal = m.fitted_order, m.expected_order
    if fitted is None or not nominal or abs(fitted - nominal) <= FAR_ORDER * nominal:
        return None
    used = m.steps[np.array(m.fit.used)]
    return (
        f"{m.name}: fitted order {fitted:.2f} is far from its order {nominal} (off by more "
        f"than {FAR_ORDER:.0%}) over steps {used.max():g} ... {used.min():g} s: they are not "
        "in its asymptotic range, or another error dominates, so the fit does not measure "
        "the method (try other --steps)"
    )


def fitted_order(steps: ArrayLike, errors: ArrayLike, scale: float = 1.0) -> float | None:
    """The order of :func:`fit_order` alone (``None`` when it cannot be fitted)."""
    return fit_order(steps, errors, scale).order
