"""The numerical core imports numpy and scipy only: no yaml, pydantic, matplotlib, typer."""

from __future__ import annotations

import subprocess
import sys

CORE = [
    "springmass.system", "springmass.modal", "springmass.integrators", "springmass.simulation",
    "springmass.results", "springmass.frequency", "springmass.comparison",
]
EDGES = ["yaml", "pydantic", "matplotlib", "typer", "rich"]


def test_core_imports_no_edge_library():
    code = (
        "import sys\n"
        + "".join(f"import {m}\n" for m in CORE)
        + f"print(','.join(m for m in {EDGES!r} if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_cli_help_does_not_import_numpy():
    code = (
        "import sys\nfrom springmass import cli\n"
        "print(','.join(m for m in ('numpy', 'scipy', 'matplotlib', 'pydantic') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
