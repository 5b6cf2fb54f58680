"""Nonlinear vibration (issue 14): force elements, their time response and references.

The force elements (:mod:`.forces`) are the shared interface of the time response (this
package's ``time`` side) and the frequency response (harmonic balance, continuation).
"""

from .forces import (
    CoulombFriction,
    CubicSpring,
    NonlinearForce,
    NonlinearForces,
    QuadraticDamping,
    Stop,
)

__all__ = [
    "CoulombFriction",
    "CubicSpring",
    "NonlinearForce",
    "NonlinearForces",
    "QuadraticDamping",
    "Stop",
]
