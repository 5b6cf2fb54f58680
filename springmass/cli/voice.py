"""How much a command says, and where: ``--quiet`` (warnings and errors only), the default
(the files written), ``--verbose`` (and what each scenario took), and ``--json`` (one JSON
document on stdout, every other line on stderr)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .boundary import echo


@dataclass(frozen=True)
class Voice:
    """``level``: 0 quiet, 1 normal, 2 verbose; ``json``: stdout holds the JSON alone."""

    level: int = 1
    json: bool = False

    def say(self, text: str = "", nl: bool = True) -> None:
        """A line of the normal output (stdout, or stderr under ``--json``)."""
        if self.level >= 1:
            echo(text, err=self.json, nl=nl)

    def detail(self, text: str) -> None:
        """A ``--verbose`` line (stderr)."""
        if self.level >= 2:
            echo(text, err=True)

    def warn(self, scenario_name: str, warnings) -> None:
        """Warnings are always said (stderr): a result may not be what it seems."""
        for warning in warnings:
            echo(f"warning: {scenario_name}: {warning}", err=True)

    def written(self, paths) -> None:
        for path in paths:
            self.say(f"wrote {path}")


def scenario_entry(name: str, source: str, files, warnings=(), error: str | None = None) -> dict:
    """One scenario of the ``--json`` document: the files written, the warnings, the error
    (``None`` when none) and ``summary``, what its ``summary.json`` now holds (``None``
    when none was written)."""
    import json

    files = [Path(p) for p in files]
    summary = next((p for p in files if p.name == "summary.json" and p.is_file()), None)
    return {
        "name": name,
        "source": source,
        "files": [str(p) for p in files],
        "warnings": list(warnings),
        "error": error,
        "summary": None if summary is None else json.loads(summary.read_text(encoding="utf-8")),
    }


def print_json(command: str, entries: list[dict], **extra) -> None:
    """The ``--json`` document on stdout: ``springmass_version``, ``command``, ``extra``
    and ``scenarios`` (one :func:`scenario_entry` each)."""
    import json

    from .. import __version__

    document = {"springmass_version": __version__, "command": command, **extra}
    document["scenarios"] = entries
    echo(json.dumps(document, indent=2, allow_nan=False))
