"""Dotted field paths (``system.damping_ratio``, ``forcing.0.amplitude``): the one rule of
a study's ``vary:`` and of ``--set KEY=VALUE``, which replaces a field of a scenario file
before it is validated.

A ``--set`` value is read as YAML (a number, a word, ``[..]`` or ``{..}``) by the scenario
reader's own rules, and the document is then validated exactly like the file; a problem at
or under (or at a mapping above) an overridden field names the option, not a line of the
file. A field that a ``study:`` varies cannot be set: every member would replace it.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import ConfigError, Problem, shown

#: A field path: keys separated by dots, a list entry by its index (``forcing.0.amplitude``).
FIELD_PATH = r"^[A-Za-z_][A-Za-z0-9_]*(\.([A-Za-z_][A-Za-z0-9_]*|[0-9]+))*$"


def path_parts(path: str) -> tuple:
    """``"forcing.0.amplitude"`` as ``("forcing", 0, "amplitude")``."""
    return tuple(int(p) if p.isdigit() else p for p in path.split("."))


def set_field(data: dict, path: str, value, verb: str = "vary") -> str | None:
    """Set ``data[a][b]... = value`` for ``path = "a.b..."`` (missing mappings on the way
    are created); a message when it cannot be (``verb`` says what the caller does)."""
    parts = path_parts(path)
    node = data
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        where = shown(".".join(str(p) for p in parts[: depth + 1]), quote=False)
        if isinstance(part, int):
            if not isinstance(node, list) or not 0 <= part < len(node):
                return f"{where}: there is no list entry {part} to {verb}"
        elif not isinstance(node, dict):
            return f"{where}: the scenario has no mapping here to {verb} a key in"
        if last:
            node[part] = value
        else:
            node = node[part] if isinstance(part, int) else node.setdefault(part, {})
    return None


@dataclass(frozen=True)
class Override:
    """One ``--set KEY=VALUE``: the field ``path``, the ``value`` read as YAML, and the
    ``text`` as given."""

    path: str
    value: object
    text: str
    #: Where it changed a document: the path, or the first mapping it had to create on the
    #: way (``forcing`` for ``forcing.phase`` in a file without ``forcing:``); set by
    #: :func:`apply_overrides`.
    root: tuple | None = None
    #: The command-line option it came from when not ``--set`` (``--format svg``).
    flag: str | None = None

    @property
    def option(self) -> str:
        return self.flag or f"--set {self.text}"


def parse_override(text: str) -> Override:
    """``"system.damping_ratio=0.1"`` as an :class:`Override`.

    Raises
    ------
    ValueError
        With what is wrong and what to write (without the option's name).
    """
    import re

    from .yaml_reader import parse

    key, equals, value = text.partition("=")
    key = key.strip()
    if not equals:
        raise ValueError("must be KEY=VALUE, e.g. --set system.damping_ratio=0.1")
    if not re.fullmatch(FIELD_PATH, key):
        raise ValueError(
            f"{shown(key)} is not a field path like system.damping_ratio or forcing.0.amplitude"
        )
    if not value.strip():
        raise ValueError("needs a value after '=' (write null to remove the field)")
    try:
        data, _ = parse(value, "--set")
    except ConfigError as exc:
        raise ValueError(f"the value {exc.problems[0].message}") from None
    return Override(key, data, text)


def _changed(data: dict, parts: tuple) -> tuple:
    """The first of ``parts``' prefixes that is not in ``data`` yet, else ``parts``."""
    node = data
    for depth, part in enumerate(parts):
        if isinstance(node, dict):
            if part not in node:
                return parts[: depth + 1]
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
        else:
            break
    return parts


def apply_overrides(data: dict, overrides, source: str) -> tuple:
    """Set every override in ``data`` (a parsed document), in order; the overrides, each
    with the ``root`` of what it changed.

    Raises
    ------
    ConfigError
        One problem per override that cannot be set: through a value that is no mapping or
        list, or into a field that the document's ``study:`` varies.
    """
    import dataclasses

    problems, applied = [], []
    for override in overrides:
        root = _changed(data, path_parts(override.path))
        applied.append(dataclasses.replace(override, root=root))
        message = set_field(data, override.path, override.value, verb="set")
        if message:
            problems.append(Problem((), message, option=override.option))
    varied = (data.get("study") or {}).get("vary") if isinstance(data.get("study"), dict) else {}
    for override in overrides if isinstance(varied, dict) else ():
        parts = path_parts(override.path)
        for field in varied:
            if isinstance(field, str) and parts[: len(path_parts(field))] == path_parts(field):
                problems.append(
                    Problem(
                        (),
                        f"the study varies {field}, which would replace this value in every "
                        "member; change study.vary instead, or drop the study with "
                        "--set study=null",
                        option=override.option,
                    )
                )
    if problems:
        raise ConfigError(source, problems)
    return tuple(applied)


def attributed(problem: Problem, overrides) -> Problem:
    """``problem``, naming the last override it lies at or under (then without the file's
    line, which no longer holds the value) or at a mapping above; else as it is."""
    for override in reversed(tuple(overrides)):
        parts = override.root or path_parts(override.path)
        if problem.path[: len(parts)] == parts:
            return Problem(problem.path, problem.message, None, option=override.option)
        if problem.path and parts[: len(problem.path)] == problem.path:
            return Problem(problem.path, problem.message, problem.line, option=override.option)
    return problem
