"""The files a command reads: folders expanded to their scenario files, one file reached
twice counted once, and each file loaded so that any way of failing to read it is that
file's one-line :class:`~springmass.errors.ConfigError`, never an internal error.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ..errors import ConfigError, Problem, cut

__all__ = ["Refusal", "file_identity", "load_each", "load_file", "scenario_paths", "unique_files"]


def scenario_paths(paths: list[Path]) -> list[Path]:
    """Files as given, folders as their ``*.yaml``/``*.yml`` files, in sorted order; a file
    reached twice (``configs`` and ``./configs``) counts once. A link that leads nowhere is
    kept: loading it is that file's failure."""
    found: list[Path] = []
    for path in paths:
        if path.is_dir():
            try:
                found += sorted(p for p in path.iterdir() if p.suffix in (".yaml", ".yml"))
            except OSError as exc:
                problem = Problem((), f"cannot be listed ({exc.strerror or exc})")
                raise ConfigError(str(path), [problem]) from None
        elif path.exists() or path.is_symlink():
            found.append(path)
        else:
            problem = Problem((), "no such file or folder; check the path")
            raise ConfigError(str(path), [problem])
    if not found:
        raise ConfigError(", ".join(map(str, paths)), [Problem((), "holds no .yaml scenario")])
    return unique_files(found)


def file_identity(path: Path) -> Path:
    """The file ``path`` names, for spotting one file reached twice; a link loop (which
    ``resolve`` refuses) is itself."""
    try:
        return path.resolve()
    except (OSError, RuntimeError):
        return path.absolute()


def unique_files(paths) -> list[Path]:
    """``paths`` without repeats of one file (``a.yaml`` and ``./a.yaml``), first kept."""
    seen, kept = set(), []
    for path in map(Path, paths):
        key = file_identity(path)
        if key not in seen:
            seen.add(key)
            kept.append(path)
    return kept


#: Longest message of an unexpected failure to read a file, so that one line stays one line.
_MESSAGE_CHARS = 200


def load_file(path: Path, overrides=()):
    """One scenario file (with ``overrides``, ``--set KEY=VALUE``); every way of failing to
    read it is that file's :class:`ConfigError`.

    This is the per-file boundary of ``batch``, ``validate`` and ``run``: whatever a file
    holds (nesting deep enough to exhaust the parser's recursion, a literal Python refuses
    to convert, a link loop, bytes that cannot be read), it is refused in one line naming
    it, and the files beside it are not affected.
    """
    from ..scenario import load_scenario

    try:  # the loader explains links, folders, pipes and unreadable files itself
        return load_scenario(path, overrides)
    except ConfigError:
        raise
    except RecursionError:
        problem = "is nested too deeply to be read; a scenario needs only a few levels"
    except OSError as exc:
        problem = f"cannot be read ({exc.strerror or exc})"
    except Exception as exc:  # no input file may be an internal error
        text = cut(str(exc).split(";")[0] or type(exc).__name__, _MESSAGE_CHARS)
        problem = f"cannot be read as a scenario ({text})"
    raise ConfigError(str(path), [Problem((), problem)]) from None


@dataclass(frozen=True)
class Refusal:
    """A file that gives no scenario to run: unreadable or invalid, or of a name (an output
    folder) that an earlier file took; ``name`` is the scenario's, or the file's stem."""

    path: Path
    name: str
    lines: tuple[str, ...]  # one per problem: "file: [field] message"


def load_each(
    paths: list[Path], folder: Callable[[Path], str] | None = None, overrides=()
) -> list[tuple[Path, object]]:
    """``(path, Scenario or Refusal)`` for each file, in order: what ``batch`` and the other
    commands share, each then reporting refusals its own way. With ``folder``, a folder is
    refused with the message ``folder(path)`` instead of being read; ``overrides`` are set
    in every file."""
    import os

    from ..scenario import name_clash

    entries, scenarios = [], []
    for path in paths:
        if folder is not None and os.path.isdir(path):
            entries.append((path, Refusal(path, path.stem, (folder(path),))))
            continue
        try:
            scenario = load_file(path, overrides)
        except ConfigError as exc:
            lines = tuple(p.format(exc.source) for p in exc.problems)
            entries.append((path, Refusal(path, path.stem, lines)))
            continue
        clash = name_clash(scenario, scenarios)
        if clash is not None:
            entries.append((path, Refusal(path, scenario.name, (clash,))))
            continue
        scenarios.append(scenario)
        entries.append((path, scenario))
    return entries
