"""From the typed loads of ``forcing:`` (:mod:`.loads`) to :mod:`springmass.loads` objects,
checked against the system and the run; and the force vector a sweep takes from them.

What is refused and what is warned (one problem each, file and field):

- refused: a load starting at or after the run's end (it never acts: a unit slip); a
  pulse that does not end within the run (a pulse longer than the run, or cut by its end);
  an impulse after the end; a table that cannot be read (:func:`~.tables.read_table`: a
  missing file, unsorted times, a NaN), of another width than the number of DOF, or whose
  times start before 0 (the part before the run would be silently lost); an unbalance on a
  DOF the system does not have.
- warned: a ramp still rising, or a chirp still sweeping, when the run ends: the run sees
  the first part of a load that is meaningful as far as it goes.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..errors import ConfigError, Problem
from ..system import HarmonicForce
from .loads import (
    ChirpLoad,
    HarmonicLoad,
    ImpulseLoad,
    PulseLoad,
    RampLoad,
    StepLoad,
    TableLoad,
    UnbalanceLoad,
)
from .tables import read_table
from .values import hertz

Vector = Callable[[list, tuple], np.ndarray]


def build_loads(
    forcing,
    n: int,
    source: str,
    vector: Vector,
    omega_n: Callable[[tuple], float],
    run_end: float,
):
    """``(load, warnings)``: the :mod:`springmass.loads` object of a typed ``forcing:``
    (one load, or a :class:`~springmass.loads.LoadSum` for a list; a harmonic load is a
    :class:`~springmass.system.HarmonicForce`).

    ``vector(values, path)`` broadcasts an amplitude to shape (n,) (a ConfigError at
    ``path`` otherwise), ``omega_n(path)`` is the lowest natural frequency [rad/s] (for a
    ``frequency_ratio``), ``run_end`` the last output time [s]. One ConfigError holds every
    problem (see the module docstring).
    """
    from ..loads import LoadSum

    many = isinstance(forcing, list)
    specs = forcing if many else [forcing]
    loads, warnings, problems = [], [], []
    for i, spec in enumerate(specs):
        path = ("forcing", i) if many else ("forcing",)
        try:
            load, notes = _build(spec, n, source, path, vector, omega_n, run_end)
        except ConfigError as exc:
            problems.extend(exc.problems)
            continue
        except ValueError as exc:  # a rule of the core's own (the models catch the rest)
            problems.append(Problem(path, str(exc)))
            continue
        loads.append(load)
        which = f"forcing[{i}]" if many else "forcing"
        warnings += [f"{which} ({spec.type}): {note}" for note in notes]
    if problems:
        raise ConfigError(source, problems)
    return (LoadSum(tuple(loads)) if many else loads[0]), tuple(warnings)


def _build(spec, n, source, path, vector, omega_n, run_end):
    """One load and its warnings."""
    from .. import loads as core

    def refuse(key: str, message: str):
        return ConfigError(source, [Problem(path + (key,), message)])

    def starts(key: str, time: float, what: str = "the load never acts") -> None:
        if time >= run_end:
            raise refuse(
                key,
                f"({time:g} s) is at or after the end of the run (t = {run_end:g} s): {what}; "
                "check the units (s) or lengthen simulation.duration",
            )

    notes = []
    if isinstance(spec, HarmonicLoad):
        omega = spec.omega
        if spec.frequency_ratio is not None:
            omega = spec.frequency_ratio * omega_n(path + ("frequency_ratio",))
        if omega is None:
            raise ConfigError(
                source,
                [
                    Problem(
                        path,
                        "needs frequency (rad/s), frequency_hz or frequency_ratio "
                        "(omega / omega_n) for the time simulation; none given",
                    )
                ],
            )
        amplitude = vector(spec.amplitude, path + ("amplitude",))
        return HarmonicForce(amplitude, omega, math.radians(spec.phase)), notes
    if isinstance(spec, StepLoad):
        starts("start", spec.start)
        return core.Step(vector(spec.amplitude, path + ("amplitude",)), spec.start), notes
    if isinstance(spec, RampLoad):
        starts("start", spec.start)
        top = spec.start + spec.rise_time
        if top > run_end:
            notes.append(
                f"the run ends (t = {run_end:g} s) before the ramp reaches its amplitude "
                f"(at t = {top:g} s)"
            )
        amplitude = vector(spec.amplitude, path + ("amplitude",))
        return core.Ramp(amplitude, spec.start, rise_time=spec.rise_time), notes
    if isinstance(spec, PulseLoad):
        starts("start", spec.start)
        if spec.duration > run_end:
            raise refuse(
                "duration",
                f"({spec.duration:g} s) is longer than the run (t = 0 to {run_end:g} s); "
                "lengthen simulation.duration or check the units (s)",
            )
        if spec.start + spec.duration > run_end:
            raise refuse(
                "start",
                f"({spec.start:g} s): the pulse ends at {spec.start + spec.duration:g} s, after "
                f"the end of the run (t = {run_end:g} s); start it earlier or lengthen "
                "simulation.duration",
            )
        amplitude = vector(spec.amplitude, path + ("amplitude",))
        return core.Pulse(amplitude, spec.duration, spec.start, shape=spec.shape), notes
    if isinstance(spec, ImpulseLoad):
        if spec.at > run_end:
            raise refuse(
                "at",
                f"({spec.at:g} s) is after the end of the run (t = {run_end:g} s): the "
                "impulse never acts; check the units (s)",
            )
        return core.Impulse(vector(spec.magnitude, path + ("magnitude",)), spec.at), notes
    if isinstance(spec, ChirpLoad):
        w0, w1 = spec.omegas
        if spec.sweep_duration > run_end:
            reached = core.Chirp(np.ones(1), w0, w1, spec.sweep_duration, spec.spacing)
            notes.append(
                f"the run ends (t = {run_end:g} s) before the sweep does (at "
                f"{spec.sweep_duration:g} s): it reaches {float(reached.frequency(run_end)):.4g} "
                f"rad/s of {w1:.4g}"
            )
        amplitude = vector(spec.amplitude, path + ("amplitude",))
        return core.Chirp(amplitude, w0, w1, spec.sweep_duration, spec.spacing), notes
    if isinstance(spec, TableLoad):
        return _table(spec, n, source, path, refuse, starts), notes
    if isinstance(spec, UnbalanceLoad):
        if spec.dof > n:
            raise refuse("dof", f"({spec.dof}) must be a DOF of the system, 1 to {n}")
        direction = np.zeros(n)
        direction[spec.dof - 1] = 1.0
        omega = hertz(spec.frequency, spec.frequency_hz)
        load = core.Unbalance(
            spec.mass_eccentricity, omega, math.radians(spec.phase), direction=direction
        )
        return load, notes
    raise TypeError(f"not a load model: {type(spec).__name__}")  # pragma: no cover


def _table(spec: TableLoad, n, source, path, refuse, starts):
    from ..loads import Table

    if spec.file is not None:
        key = "file"
        time, values = read_table(spec.file, source, path + (key,))
        width = f"{spec.file}: has {values.shape[1]} value column(s)"
    else:
        key = "values"
        time, values = np.array(spec.time), np.array(spec.columns).T
        width = f"has {values.shape[1]} list(s) of values"
    if values.shape[1] != n:
        raise refuse(key, f"{width}, one per DOF; the system has {n} DOF")
    if time[0] < 0:
        raise refuse(
            key if spec.file is not None else "time",
            f"starts at t = {time[0]:g} s, before the run (t = 0): shift the record's times",
        )
    starts(key if spec.file is not None else "time", float(time[0]), "the record never acts")
    return Table(time, values)


def sweep_amplitude(forcing, vector: Vector, source: str, n: int) -> np.ndarray:
    """The force vector of a sweep from a typed ``forcing:``, shape (n,): the amplitude [N]
    of its one harmonic load, or ``m_e`` [kg m] on the DOF of its one unbalance (whose force
    ``m_e omega^2`` the sweep grows with the frequency: :func:`sweep_force_power`). Every
    other load is refused: a step, pulse, impulse, chirp or table has no single frequency."""
    many = isinstance(forcing, list)
    specs = forcing if many else [forcing]
    for i, spec in enumerate(specs):
        path = ("forcing", i) if many else ("forcing",)
        if isinstance(spec, HarmonicLoad) and len(specs) == 1:
            return vector(spec.amplitude, path + ("amplitude",))
        if isinstance(spec, UnbalanceLoad) and len(specs) == 1:
            if spec.dof > n:
                raise ConfigError(
                    source,
                    [
                        Problem(
                            path + ("dof",), f"({spec.dof}) must be a DOF of the system, 1 to {n}"
                        )
                    ],
                )
            direction = np.zeros(n)
            direction[spec.dof - 1] = spec.mass_eccentricity
            return direction
        if isinstance(spec, (HarmonicLoad, UnbalanceLoad)):
            continue
        raise ConfigError(
            source,
            [
                Problem(
                    path + ("type",),
                    f"{spec.type}: `sweep:` needs one harmonic (or unbalance) load; it has no "
                    "single frequency; run it in time (simulation:) instead",
                )
            ],
        )
    raise ConfigError(
        source,
        [
            Problem(
                ("forcing",),
                f"holds {len(specs)} loads: `sweep:` needs one harmonic (or unbalance) load "
                "(its amplitude is the force vector at every frequency)",
            )
        ],
    )


def sweep_force_power(forcing) -> int:
    """``p`` of the sweep's force ``F omega^p``: 2 for an unbalance, else 0."""
    return 2 if isinstance(forcing, UnbalanceLoad) else 0


def load_vectors(forcing) -> list[tuple[list, tuple]]:
    """``(values, path)`` of every amplitude (or impulse magnitude) of a typed ``forcing:``:
    what is checked against the number of DOF when the system itself is wrong."""
    many = isinstance(forcing, list)
    found = []
    for i, spec in enumerate(forcing if many else [forcing]):
        path = ("forcing", i) if many else ("forcing",)
        for key in ("amplitude", "magnitude"):
            if hasattr(spec, key):
                found.append((getattr(spec, key), path + (key,)))
    return found
