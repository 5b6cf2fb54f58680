"""The ``base:`` section: the ground under the system moves (an earthquake, a road).

``acceleration:``, ``velocity:`` or ``displacement:`` is a recorded table (``{type: table,
file: ..}`` or inline ``time:`` / ``values:``) or a harmonic. The acceleration of each
follows exactly: a harmonic's by its factor ``-omega^2`` or ``i omega``; a velocity
record's is the slope of each interval, with an impulse where the record jumps (from 0 at
its start, back to 0 after it); a displacement record, which must start at 0 and which the
ground holds after it ends, is an impulse of velocity change at each sample. The section
builds the core's :class:`~springmass.base_excitation.BaseExcitation`; the run solves
``M z'' + C z' + K z = -M r a_g(t)`` for ``z = x - r y``.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import numpy as np
from pydantic import model_validator
from pydantic_core import PydanticCustomError

from ..base_excitation import BaseExcitation
from ..errors import ConfigError, Problem
from ..loads import Table, TableRate
from ..results import ModalResult
from ..system import HarmonicForce, LinearSystem
from .tables import read_table
from .values import Model, NonNegative, Number, Vector, hertz, tagged

#: The three ways to give the ground's motion, with the unit of each amplitude.
MOTIONS = {"acceleration": "m/s^2", "displacement": "m", "velocity": "m/s"}
#: The symbol of each in a record's header.
SYMBOLS = {"acceleration": "a_g", "displacement": "y", "velocity": "v_g"}


class GroundHarmonic(Model):
    """``amplitude * cos(omega t + phase)``; ``omega`` in rad/s (``frequency``) or Hz
    (``frequency_hz``); a sweep alone may leave it out."""

    type: Literal["harmonic"]
    amplitude: Number
    frequency: NonNegative | None = None
    frequency_hz: NonNegative | None = None
    phase: Number = 0.0

    @model_validator(mode="after")
    def _one_frequency(self):
        if self.frequency is not None and self.frequency_hz is not None:
            raise PydanticCustomError(
                "frequency_form",
                "give exactly one of frequency (rad/s) or frequency_hz (Hz); both given",
            )
        return self

    @property
    def omega(self) -> float | None:
        """The angular frequency [rad/s], ``None`` when not given."""
        return hertz(self.frequency, self.frequency_hz)


class GroundTable(Model):
    """A record linearly interpolated between samples: a CSV ``file`` (``t,a`` columns,
    relative to the scenario's folder) or inline ``time:`` [s] and ``values:``."""

    type: Literal["table"]
    file: str | None = None
    time: Vector | None = None
    values: Vector | None = None

    @model_validator(mode="after")
    def _one_form(self):
        inline = self.time is not None or self.values is not None
        if (self.file is not None) == inline:
            raise PydanticCustomError(
                "table_form", "give either file (a CSV beside the scenario) or time and values"
            )
        if inline and (self.time is None or self.values is None):
            raise PydanticCustomError("table_form", "needs both time (s) and values")
        return self


def _motion_kind(value: Any) -> str | None:
    if isinstance(value, (GroundHarmonic, GroundTable)):
        return "ground-" + value.type
    if isinstance(value, dict) and value.get("type") in ("harmonic", "table"):
        return "ground-" + value["type"]
    return None


GroundMotion = tagged(
    _motion_kind,
    "ground_form",
    "must be {type: table, file: ..}, {type: table, time: [..], values: [..]} or "
    "{type: harmonic, amplitude: .., frequency: ..}",
    ground_harmonic=GroundHarmonic,
    ground_table=GroundTable,
)


class Base(Model):
    """The support's motion: one of ``acceleration``, ``displacement``, ``velocity``;
    ``influence`` (matrix systems) the DOFs it moves rigidly, default all ones."""

    acceleration: GroundMotion | None = None
    displacement: GroundMotion | None = None
    velocity: GroundMotion | None = None
    influence: Vector | None = None

    @model_validator(mode="after")
    def _one_motion(self):
        given = [k for k in MOTIONS if getattr(self, k) is not None]
        if len(given) != 1:
            raise PydanticCustomError(
                "base_form",
                "give exactly one of acceleration (m/s^2), displacement (m) or velocity (m/s); "
                "{got}",
                {"got": "none given" if not given else " and ".join(given) + " given"},
            )
        return self

    @property
    def kind(self) -> str:
        """``"acceleration"``, ``"displacement"`` or ``"velocity"``."""
        return next(k for k in MOTIONS if getattr(self, k) is not None)

    @property
    def motion(self) -> GroundHarmonic | GroundTable:
        return getattr(self, self.kind)

    @property
    def harmonic(self) -> bool:
        return isinstance(self.motion, GroundHarmonic)


def base_excitation(
    base: Base,
    system: LinearSystem,
    modes: ModalResult,
    chain: bool,
    source: str,
    omega: float | None = None,
) -> BaseExcitation:
    """The core's :class:`BaseExcitation` of ``base:`` on ``system`` (``chain``: whether
    ``system:`` is a chain or one DOF, whose ground is every wall). ``omega`` [rad/s]
    stands in for a harmonic's missing frequency (a sweep's).

    Raises
    ------
    ConfigError
        A free mass (nothing holds it to the moving support), an influence vector of the
        wrong size or given for a chain, a bad table, a harmonic without a frequency.
    """

    def refuse(path: tuple, message: str):
        return ConfigError(source, [Problem(("base",) + path, message)])

    n = system.n_dof
    if np.any(modes.natural_frequencies == 0):
        raise refuse(
            (),
            "needs every mass held to the ground by a spring: this system has a free mass "
            "(a zero natural frequency), which nothing holds to the moving support",
        )
    if base.influence is None:
        r = np.ones(n)
    elif chain:
        raise refuse(
            ("influence",),
            "is for matrix systems: the ground of a chain (or of one DOF) is every wall, "
            "so the influence is all ones; remove it",
        )
    elif len(base.influence) != n:
        raise refuse(
            ("influence",),
            f"must have {n} entries, one per degree of freedom; got {len(base.influence)}",
        )
    else:
        r = np.array(base.influence)
    kind, motion = base.kind, base.motion
    where = (kind,)
    if isinstance(motion, GroundTable):
        if motion.file is not None:
            time, values = read_table(motion.file, source, ("base", kind, "file"))
            if values.shape[1] != 1:
                raise refuse(
                    (kind, "file"),
                    f"{motion.file}: needs 2 columns (t, {SYMBOLS[kind]}); "
                    f"got {values.shape[1] + 1}",
                )
            values = values[:, 0]
        else:
            time, values = np.array(motion.time), np.array(motion.values)
            if values.size != time.size:
                raise refuse(
                    (kind, "values"),
                    f"must have one value per time ({time.size}); got {values.size}",
                )
        try:
            ground = Table(time, values)
            if kind == "velocity":
                ground = TableRate(ground, 1)
            elif kind == "displacement":
                ground = TableRate(ground, 2, held=True)
        except ValueError as exc:
            raise refuse(where, str(exc)) from None
    else:
        w = motion.omega if motion.omega is not None else omega
        if w is None:
            raise refuse(
                where,
                "needs frequency (rad/s) or frequency_hz (Hz) for the time simulation",
            )
        A, phase = motion.amplitude, math.radians(motion.phase)
        # a_g of y = A cos(w t + phase): -w^2 A cos(..); of y' = A cos(..): w A cos(.. + pi/2)
        if kind == "displacement":
            ground = HarmonicForce([-(w**2) * A], w, phase)
        elif kind == "velocity":
            ground = HarmonicForce([w * A], w, phase + math.pi / 2)
        else:
            ground = HarmonicForce([A], w, phase)
    return BaseExcitation(r, ground)
