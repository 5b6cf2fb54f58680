"""Loading a scenario: :func:`load_scenario` (a file) and :func:`scenario_from_data`."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from ..errors import ConfigError, Problem, shown
from ..output.paths import MAX_NAME_LENGTH, is_safe_name
from .model import Scenario
from .overrides import apply_overrides, attributed, set_field
from .pydantic_errors import line_of, problem_from_error
from .values import describe
from .yaml_reader import parse, read_text


def scenario_from_data(
    data: Any,
    source: str = "<memory>",
    lines=None,
    default_name: str = "scenario",
    overrides=(),
) -> Scenario:
    """Validate already-parsed data (a dict) into a checked :class:`Scenario`.

    ``overrides`` are the :class:`~.overrides.Override` already set in ``data``: its
    problems name them (see :func:`~.overrides.attributed`) and the scenario keeps them.
    """
    lines = lines or {}
    if not isinstance(data, dict):
        raise ConfigError(
            source,
            [
                Problem(
                    (),
                    f"must be a mapping of sections (system:, simulation:, ...), not "
                    f"{describe(data)}",
                    1,
                )
            ],
        )
    try:
        scenario = Scenario.model_validate({"name": default_name, **data})
    except ValidationError as exc:
        problems = [problem_from_error(e, lines) for e in exc.errors(include_url=False)]
        raise ConfigError(source, [attributed(p, overrides) for p in problems]) from None
    scenario._source = source
    scenario._document = data
    scenario._overrides = tuple(overrides)
    try:
        scenario.check(expand_study)
    except ConfigError as exc:
        problems = [
            attributed(Problem(p.path, p.message, p.line or line_of(p.path, lines)), overrides)
            for p in exc.problems
        ]
        raise ConfigError(source, problems) from None
    return scenario


def load_scenario(path: str | Path, overrides=()) -> Scenario:
    """Read, parse and validate one scenario file, with ``overrides`` (each an
    :class:`~.overrides.Override`, ``--set KEY=VALUE``) set in it first.

    Raises
    ------
    ConfigError
        With one :class:`~springmass.errors.Problem` per thing wrong, each naming the file,
        the line where known, the field path and the fix.
    """

    path = Path(path)
    source = str(path)
    data, lines = parse(read_text(path), source)
    if overrides and isinstance(data, dict):
        overrides = apply_overrides(data, overrides, source)
    stem = _stem_name(path)
    if isinstance(data, dict) and "name" not in data and not is_safe_name(stem):
        raise ConfigError(
            source,
            [
                Problem(
                    (),
                    (
                        f"the file name {shown(stem)} cannot be the scenario's name, which names "
                        f"its output folder (at most {MAX_NAME_LENGTH} letters, digits, '-', '_' "
                        "and single inner dots); add a `name:` or rename the file"
                    ),
                )
            ],
        )
    return scenario_from_data(data, source, lines, default_name=stem, overrides=overrides)


def _stem_name(path: Path) -> str:
    return path.stem


def name_clash(scenario: Scenario, earlier) -> str | None:
    """Why ``scenario`` cannot run beside ``earlier`` ones, or None: two scenarios of one
    ``name`` would write into one output folder, the second silently replacing the first."""
    clash = next((s for s in earlier if s.name == scenario.name), None)
    if clash is None:
        return None
    return (
        f"{scenario.source}: [name] {shown(scenario.name)} is already the name of "
        f"{clash.source}; give one of them another `name:`"
    )


def expand_study(scenario: Scenario) -> list[tuple[dict[str, float], Scenario]]:
    """``(values, member)`` for every member of ``scenario``'s ``study:``, kept on it
    (:meth:`Scenario.study_members` gives them back).

    Each member is the scenario's document without ``study:`` and with the varied fields
    set, validated like a file of its own; a member that is not a valid scenario is a
    :class:`ConfigError` at ``study -> vary -> <field>``. :meth:`Scenario.check` calls this
    once the system is known to build, so that one round reports every problem.
    """
    if scenario.study.sample is not None:
        from .sample_build import expand_sample

        scenario._sample = expand_sample(
            scenario,
            lambda data: scenario_from_data(data, scenario.source, default_name=scenario.name),
        )
        return []
    base = scenario.document
    base.pop("study", None)
    members, problems = [], []
    for values in scenario.study.grid():
        data = copy.deepcopy(base)
        for path, value in values.items():
            message = set_field(data, path, value)
            if message:
                problems.append(Problem(("study", "vary", path), message))
        if problems:
            break
        try:
            member = scenario_from_data(data, scenario.source, default_name=scenario.name)
        except ConfigError as exc:
            setting = ", ".join(f"{p} = {v:g}" for p, v in values.items())
            for p in exc.problems:
                field = " -> ".join(str(x) for x in p.path)
                problems.append(
                    Problem(
                        ("study", "vary", _varied_field(values, p.path)),
                        f"with {setting}: [{field}] {p.message}"
                        if field
                        else f"with {setting}: {p.message}",
                    )
                )
            break
        members.append((values, member))
    if problems:
        raise ConfigError(scenario.source, problems)
    scenario._members = members
    return list(members)


def _varied_field(values: dict, path: tuple) -> str:
    """The varied field (``"system.mass"``) that a member's problem at ``path`` lies under,
    else the first one."""
    at = [str(x) for x in path]
    for field in values:
        parts = field.split(".")
        if at[: len(parts)] == parts:
            return field
    return next(iter(values))
