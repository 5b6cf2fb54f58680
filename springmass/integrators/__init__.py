"""The integrator registry, keyed by the names scenario files use.

==============  =====  =============  ==========  ========
name            order  kind           symplectic  stepping
==============  =====  =============  ==========  ========
euler           1      explicit       no          fixed
euler-cromer    1      semi-implicit  yes         fixed
rk2             2      explicit       no          fixed
rk4             4      explicit       no          fixed
verlet          2      semi-implicit  yes         fixed
newmark         2      implicit       no          fixed
rk45            5(4)   explicit       no          adaptive
dop853          8(5,3) explicit       no          adaptive
radau           5      implicit       no          adaptive
lsoda           1-12   switching      no          adaptive
exact           exact  closed form    --          exact
==============  =====  =============  ==========  ========

``verlet`` and ``euler-cromer`` are symplectic for undamped systems; ``newmark`` (average
acceleration) conserves the energy of a linear undamped system exactly, being the trapezoidal
rule, though it is not symplectic in the canonical variables.
"""

from __future__ import annotations

from functools import partial

from .methods import AdaptiveMethod, ExactMethod, FixedStepMethod, Method
from .second_order import euler_cromer_step, newmark_step, verlet_step
from .tableaux import EULER, MIDPOINT, RK4, rk_step


def _fixed(name, order, kind, symplectic, step, evaluations, description):
    return FixedStepMethod(
        name, order, str(order), kind, symplectic, description, step, evaluations
    )


def _runge_kutta(name, tableau, description):
    """An explicit Runge-Kutta entry: order and evaluations per step come from its tableau."""
    return _fixed(
        name,
        tableau.order,
        "explicit",
        False,
        partial(rk_step, tableau),
        tableau.stages,
        description,
    )


def _adaptive(name, order, label, kind, scipy_name, description):
    return AdaptiveMethod(name, order, label, kind, False, description, scipy_name)


INTEGRATORS: dict[str, Method] = {
    m.name: m
    for m in (
        _runge_kutta("euler", EULER, "forward Euler"),
        _fixed(
            "euler-cromer",
            1,
            "semi-implicit",
            True,
            euler_cromer_step,
            1,
            "semi-implicit Euler: v first, then x with the new v",
        ),
        _runge_kutta("rk2", MIDPOINT, "explicit midpoint Runge-Kutta"),
        _runge_kutta("rk4", RK4, "classical fourth-order Runge-Kutta"),
        _fixed(
            "verlet",
            2,
            "semi-implicit",
            True,
            verlet_step,
            1,
            "velocity Verlet, damping force averaged over the step",
        ),
        _fixed(
            "newmark",
            2,
            "implicit",
            False,
            newmark_step,
            1,
            "Newmark average acceleration (beta 1/4, gamma 1/2)",
        ),
        _adaptive("rk45", 5, "5(4)", "explicit", "RK45", "scipy Dormand-Prince 5(4)"),
        _adaptive("dop853", 8, "8(5,3)", "explicit", "DOP853", "scipy Dormand-Prince 8(5,3)"),
        _adaptive("radau", 5, "5", "implicit", "Radau", "scipy Radau IIA, exact Jacobian"),
        _adaptive("lsoda", None, "1-12", "switching", "LSODA", "scipy LSODA, Adams/BDF switching"),
        ExactMethod(
            "exact",
            None,
            "exact",
            "closed form",
            False,
            "matrix exponential of the linear system: the reference",
        ),
    )
}

__all__ = ["INTEGRATORS", "Method", "get_method"]


def get_method(name: str) -> Method:
    """The registry entry ``name``; ``ValueError`` listing the known names otherwise."""
    try:
        return INTEGRATORS[name]
    except KeyError:
        known = ", ".join(INTEGRATORS)
        raise ValueError(f"unknown integrator {name!r}; choose one of: {known}") from None
