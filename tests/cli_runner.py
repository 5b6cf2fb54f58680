"""The command line as the tests call it: ``invoke("run", path, "--out", out)``."""

from __future__ import annotations

from typer.testing import CliRunner

from springmass.cli import app

runner = CliRunner()


def invoke(*args):
    """``springmass ARGS...`` in this process (every argument as text); click's Result."""
    return runner.invoke(app, [str(a) for a in args])
