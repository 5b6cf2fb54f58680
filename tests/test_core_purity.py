"""The numerical core imports numpy and scipy only: no yaml, pydantic, matplotlib, typer."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parent.parent

#: The core: these modules and every module of these packages.
CORE_MODULES = [
    "springmass.system",
    "springmass.modal",
    "springmass.damping",
    "springmass.simulation",
    "springmass.comparison",
    "springmass.order_fit",
    "springmass.spectrum",
    "springmass.fft",
    "springmass.run_fft",
    "springmass.records",
    "springmass.base_excitation",
    "springmass.sparse_system",
    "springmass.sparse_modal",
    "springmass.modal_basis",
    "springmass.modal_simulation",
    "springmass.lattice",
]
CORE_PACKAGES = [
    "springmass.integrators",
    "springmass.results",
    "springmass.frequency",
    "springmass.loads",
    "springmass.nonlinear",
]


def _core() -> list[str]:
    names = list(CORE_MODULES)
    for package in CORE_PACKAGES:
        folder = ROOT / Path(*package.split("."))
        names += [package] + [f"{package}.{p.stem}" for p in sorted(folder.glob("[!_]*.py"))]
    return names


CORE = _core()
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


def test_a_plain_run_does_not_import_scipy():
    """scipy costs ~0.15 s to import, so a fixed-step or exact run (every reference included)
    must not need it; adaptive methods, implicit steps and sweeps import it when they run."""
    code = (
        "import sys\nimport springmass\n"
        "for method in ('rk4', 'exact', 'euler-cromer'):\n"
        "    springmass.simulate(springmass.load_scenario('configs/beats.yaml'), method)\n"
        "springmass.simulate(springmass.load_scenario('configs/two-dof.yaml'))\n"
        "print(','.join(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy')))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert out.stdout.strip() == ""
