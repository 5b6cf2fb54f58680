"""A sampled study's members, drawn and checked when the scenario is loaded.

The draws are checked against the rules of their fields (:func:`.sample.broken_draws`);
the first member is then validated as a scenario file of its own (so that a path that
does not exist, or a field of another system form, is refused like in ``vary:``); and
every member's matrices are stacked with numpy, shape (count, n, n), built by the same
arithmetic as :meth:`OneDofSystem.build` and :meth:`LinearSystem.chain`.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError, Problem
from ..system import chain_matrix
from .sample import SWEEP_METRICS, broken_draws, metric_analysis, sample_size_problem
from .system import ChainSystem, OneDofSystem


@dataclass(frozen=True, eq=False)
class SampledMembers:
    """Every member of a sampled study.

    Attributes
    ----------
    fields : tuple of str
        The drawn fields, in the order of ``vary:``.
    values : ndarray, shape (count, fields)
        Each member's drawn values (SI units of their fields).
    M, C, K : ndarray, shape (count, n, n)
        Each member's matrices [kg, N s/m, N/m].
    document : dict
        The scenario's document without ``study:``: a member is it with its values set.
    """

    fields: tuple[str, ...]
    values: np.ndarray
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    document: dict

    @property
    def count(self) -> int:
        return self.values.shape[0]

    def member_document(self, index: int) -> dict:
        """The document of member ``index`` (0-based): a scenario file of its own."""
        from .overrides import set_field

        data = copy.deepcopy(self.document)
        for path, value in zip(self.fields, self.values[index].tolist()):
            message = set_field(data, path, value)
            if message:
                raise ValueError(message)
        return data


def expand_sample(scenario, validate: Callable[[dict], object]) -> SampledMembers:
    """Draw ``scenario``'s sample and check it; ``validate(document)`` loads a member
    document as a scenario (raising :class:`ConfigError`). Raises one ConfigError with
    every problem found."""
    study, source = scenario.study, scenario.source
    sample, fields = study.sample, tuple(study.sample.vary)
    problems = [
        Problem(
            ("study", "metrics"),
            f"{m} is measured on the {metric_analysis(m)}: add a `{metric_analysis(m)}:` "
            "section or remove it",
        )
        for m in study.metrics
        if getattr(scenario, metric_analysis(m)) is None
    ]
    if scenario.base is not None:
        problems.append(
            Problem(
                ("study", "sample"),
                "of a base-excited scenario (base:) is not supported; give the load as forcing:",
            )
        )
    if scenario.nonlinear is not None and any(m in SWEEP_METRICS for m in study.metrics):
        problems.append(
            Problem(
                ("study", "metrics"),
                "sweep metrics of a system with `nonlinear:` forces are not supported: the "
                "sampled members' response is the linear one; use the time metrics",
            )
        )
    if scenario.force_power and any(m in SWEEP_METRICS for m in study.metrics):
        problems.append(
            Problem(
                ("study", "sample"),
                "of an unbalance's sweep is not supported: its force m_e omega^2 grows with "
                "the speed, which the sampled members' response does not carry; sample a "
                "harmonic load of amplitude m_e omega^2 instead",
            )
        )
    simulated = any(m not in SWEEP_METRICS for m in study.metrics)
    size = sample_size_problem(sample.count, scenario.system.dof_count(), simulated)
    if size:
        problems.append(Problem(("study", "sample", "count"), size))
    if problems:
        raise ConfigError(source, problems)
    values = sample.draw()
    problems = [
        Problem(("study", "sample", "vary", path), message)
        for i, path in enumerate(fields)
        if (message := broken_draws(path, values[:, i]))
    ]
    if problems:
        raise ConfigError(source, problems)
    base = scenario.document
    base.pop("study", None)
    members = SampledMembers(fields, values, *_no_matrices(), base)
    try:
        first = members.member_document(0)
    except ValueError as exc:
        raise ConfigError(source, [Problem(("study", "sample", "vary"), str(exc))]) from None
    try:
        validate(first)
    except ConfigError as exc:
        setting = ", ".join(f"{p} = {v:.6g}" for p, v in zip(fields, values[0]))
        raise ConfigError(
            source,
            [
                Problem(
                    ("study", "sample", "vary", fields[0]),
                    f"with the first member's draws ({setting}): "
                    + (f"[{' -> '.join(map(str, p.path))}] " if p.path else "")
                    + p.message,
                )
                for p in exc.problems
            ],
        ) from None
    M, C, K = _stacked(scenario.system, fields, values)
    if any(m in SWEEP_METRICS for m in study.metrics) and not np.any(C, axis=(1, 2)).all():
        first = int(np.argmin(np.any(C, axis=(1, 2)))) + 1
        raise ConfigError(
            source,
            [
                Problem(
                    ("study", "metrics"),
                    f"member {first:,} has no damping at all: its peaks are infinite; draw "
                    "damping that stays > 0 or keep the time metrics only",
                )
            ],
        )
    return SampledMembers(fields, values, M, C, K, base)


def _no_matrices():
    empty = np.zeros((0, 0, 0))
    return empty, empty, empty


def _stacked(system, fields, values) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every member's ``M, C, K``, shape (count, n, n), the drawn values replacing the
    spec's own."""
    count = values.shape[0]
    drawn = {path: values[:, i] for i, path in enumerate(fields)}
    if isinstance(system, OneDofSystem):

        def get(name: str, default: float | None) -> np.ndarray | None:
            value = drawn.get(f"system.{name}", getattr(system, name))
            value = default if value is None else value
            return None if value is None else np.broadcast_to(np.asarray(value, float), count)

        m = get("mass", 1.0)
        omega_n = get("natural_frequency", None)
        if omega_n is not None:  # OneDofSystem.build's arithmetic, member by member
            k = m * omega_n**2
            c = 2.0 * get("damping_ratio", 0.0) * np.sqrt(k * m)
        else:
            k, c = get("stiffness", None), get("damping", 0.0)
        return m[:, None, None], c[:, None, None], k[:, None, None]
    if not isinstance(system, ChainSystem):  # Sample refuses other paths
        raise ValueError("a sample draws a one-DOF system or a chain")
    chain = system.chain
    parts = {
        "masses": np.tile(chain.masses, (count, 1)),
        "springs": np.tile(chain.springs, (count, 1)),
        "dampers": np.tile(chain.dampers or [0.0] * len(chain.springs), (count, 1)),
    }
    for path, column in drawn.items():
        _, _, name, index = path.split(".")
        parts[name][:, int(index)] = column
    n = len(chain.masses)
    M = np.zeros((count, n, n))
    M[:, np.arange(n), np.arange(n)] = parts["masses"]
    return M, chain_matrix(parts["dampers"], n), chain_matrix(parts["springs"], n)
