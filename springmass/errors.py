"""Errors raised by the edges (scenario files, output folders) and shown by the CLI.

The numerical core raises plain ``ValueError`` naming the parameter; the edges turn those
into :class:`ConfigError` problems that carry the file, the line and the field path.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a scenario.

    Attributes
    ----------
    path : tuple of str or int
        Field path from the top of the document, e.g. ``("system", "mass")``; ``()`` for
        the document as a whole.
    message : str
        What is wrong and how to fix it, starting with the rule ("must be > 0 ...").
    line : int or None
        1-based line in the file, where known.
    option : str or None
        The command-line option that gave the value (``--set system.mass=-1``), if one did.
    """

    path: tuple
    message: str
    line: int | None = None
    option: str | None = None

    def format(self, source: str) -> str:
        """One line: ``FILE:LINE: [a -> b] message`` (``FILE: OPTION: [a -> b] message`` for
        a value given on the command line), with anything unprintable escaped."""
        where = f"{source}:{self.line}" if self.line else source
        where = f"{where}: {self.option}" if self.option else where
        field = " -> ".join(
            str(p) if isinstance(p, int) else shown(str(p), quote=False) for p in self.path
        )
        text = f"{where}: [{field}] {self.message}" if field else f"{where}: {self.message}"
        return printable(text)


def printable(text: str) -> str:
    """``text`` with every unprintable character (newline, CR, ESC, C1 controls, U+2028...)
    written as its Python escape, so that one problem is always one line and a scenario can
    never send control sequences to the terminal."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


#: Longest piece of a user's value echoed in a message [characters].
MAX_SHOWN = 60


def cut(text: str, chars: int) -> str:
    """``text``, or its first ``chars - 3`` characters and ``...`` when it is longer."""
    return text if len(text) <= chars else text[: chars - 3] + "..."


def shown(value: object, quote: bool = True) -> str:
    """``value`` for a message: a text quoted as ``repr`` does (unless ``quote`` is false),
    anything else as its ``repr``; cut to :data:`MAX_SHOWN` characters, with the length,
    when longer, so that a 1 MB value is not echoed whole."""
    if not isinstance(value, str):
        value, quote = repr(value), False
    if len(value) <= MAX_SHOWN:
        return repr(value) if quote else value
    head = repr(value[: MAX_SHOWN - 3])[:-1] + "...'" if quote else cut(value, MAX_SHOWN)
    return f"{head} ({len(value):,} characters)"


class ConfigError(ValueError):
    """A scenario that cannot be used; one :class:`Problem` per thing wrong with it."""

    def __init__(self, source: str, problems: list[Problem]):
        self.source = source
        self.problems = list(problems)
        super().__init__("\n".join(p.format(source) for p in self.problems))


class OutputError(OSError):
    """An output folder or file that cannot be written."""


class SchedulerError(RuntimeError):
    """A Dask scheduler that cannot be used (not installed, not reachable)."""
