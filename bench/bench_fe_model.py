"""Time and peak memory of the sparse path on a generated 100,000-DOF model (issue 12).

Run by hand from the repository root::

    python bench/bench_fe_model.py                 # 1600 x 8 x 8 lattice beam, 102,400 DOF
    python bench/bench_fe_model.py --shape 400 16 16 --modes 20 --points 1000
    python bench/bench_fe_model.py --scenario      # the same through `springmass sweep`
    python bench/bench_fe_model.py --run           # a modal time run through `springmass run`

``--scenario`` runs the target through the scenario and CLI path instead: the generator
writes ``M.npz``, ``K.npz`` (``scipy.sparse.save_npz``) and ``F.npz`` (the force vector)
into a temporary folder beside a scenario with ``sweep.method: modal``, ``modes: --modes``
and 5 output DOFs (``sweep.dofs``), and ``springmass sweep`` runs on it in a child process
whose wall time and peak RSS (``RUSAGE_CHILDREN``) are reported: reading and checking the
files, the modes, the sweep, its resonances and writing every output file. ``--run`` does
the same with ``springmass run`` on a ``simulation:`` of ``--points`` output times (10
periods of the lowest mode, forced at half its frequency) over the lowest ``--modes`` modes.

Steps, each timed: generate the lattice (:func:`springmass.lattice.lattice_beam`), check it
(:class:`~springmass.sparse_system.SparseSystem`: symmetry and definiteness without
densifying), the lowest ``--modes`` modes (:func:`~springmass.modal_basis.modal_basis`,
shift-invert eigsh), a ``--points``-point modal sweep at 5 output DOFs with its truncation
error; then a 1,000-DOF dense chain with non-proportional damping, its lowest 20 modes by
:func:`~springmass.sparse_modal.lowest_modes` (target <= 5 s). Peak memory is the process's
``ru_maxrss``. Target: modes + sweep <= 30 s, <= 4 GB.
"""

from __future__ import annotations

import argparse
import resource
import time

import numpy as np

from springmass.frequency.modal_superposition import modal_sweep
from springmass.lattice import lattice_beam
from springmass.modal_basis import modal_basis
from springmass.sparse_modal import lowest_modes
from springmass.sparse_system import SparseSystem
from springmass.system import LinearSystem


def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def lattice_frequencies(shape, k: int, mass: float = 1.0, stiffness: float = 1.0e4):
    """The lowest ``k`` natural frequencies [rad/s] of :func:`lattice_beam` in closed form:
    the scalar lattice separates into a fixed-free chain along x and free-free ones across,
    ``lambda = sum of 4 (s/m) sin^2(..)`` of each direction."""
    nx, ny, nz = shape
    scale = 4.0 * stiffness / mass
    lx = scale * np.sin((2 * np.arange(1, nx + 1) - 1) * np.pi / (2 * (2 * nx + 1))) ** 2
    ly = scale * np.sin(np.arange(ny) * np.pi / (2 * ny)) ** 2
    lz = scale * np.sin(np.arange(nz) * np.pi / (2 * nz)) ** 2
    lam = (lx[:, None, None] + ly[None, :, None] + lz[None, None, :]).ravel()
    return np.sqrt(np.sort(lam)[:k])


def scenario_run(shape, modes: int, points: int, command: str = "sweep") -> None:
    """The target through ``springmass sweep`` (or ``run``: a time run of ``points``
    output times by mode superposition) on generated files (see the docstring)."""
    import os
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    import scipy.sparse as sp

    with tempfile.TemporaryDirectory(prefix="springmass-fe-") as folder:
        root = Path(folder)
        t0 = time.perf_counter()
        M, K = lattice_beam(*shape)
        n = M.shape[0]
        sp.save_npz(root / "M.npz", M)
        sp.save_npz(root / "K.npz", K)
        F = np.zeros(n)
        F[-1] = 1.0  # a unit force at the free end's corner
        np.savez(root / "F.npz", force=F)
        dofs = [int(d) + 1 for d in np.linspace(0, n - 1, 5).astype(int)]
        stop = 1.2 * float(lattice_frequencies(shape, modes)[-1])  # as the API run above
        (root / "lattice.yaml").write_text(
            f"title: lattice beam {tuple(shape)}, {n:,} DOF\n"
            "system:\n  mass: {file: M.npz}\n  stiffness: {file: K.npz}\n"
            "  damping: {rayleigh: {alpha: 0.01, beta: 0.0001}}\n"
            "forcing: {amplitude: {file: F.npz}}\n"
            f"sweep:\n  frequency: {{start: 0.0, stop: {stop!r}, points: {points}}}\n"
            f"  method: modal\n  modes: {modes}\n  dofs: {dofs}\n"
        )
        if command == "run":  # 10 periods of the lowest mode, forced at half its frequency
            w1 = float(lattice_frequencies(shape, 1)[0])
            duration = 10 * 2 * np.pi / w1
            (root / "lattice.yaml").write_text(
                f"title: lattice beam {tuple(shape)}, {n:,} DOF\n"
                "system:\n  mass: {file: M.npz}\n  stiffness: {file: K.npz}\n"
                "  damping: {rayleigh: {alpha: 0.01, beta: 0.0001}}\n"
                f"forcing: {{amplitude: {{file: F.npz}}, frequency: {0.5 * w1!r}, phase: -90}}\n"
                f"simulation:\n  duration: {duration!r}\n  step: {duration / (points - 1)!r}\n"
                f"  modes: {modes}\n  dofs: {dofs}\n"
            )
        t1 = time.perf_counter()
        cli = Path(sys.executable).with_name("springmass")
        argv = [str(cli), command, str(root / "lattice.yaml"), "--out", str(root / "out")]
        t2 = time.perf_counter()
        done = subprocess.run(argv, capture_output=True, text=True, env=os.environ.copy())
        t3 = time.perf_counter()
        child = resource.getrusage(resource.RUSAGE_CHILDREN)
        rss = child.ru_maxrss / 1024.0
        print(f"model: lattice beam {tuple(shape)}, {n:,} DOF, nnz(K) = {K.nnz:,}")
        print(f"generate + write files {t1 - t0:7.2f} s")
        print(
            f"springmass {command:11s} {t3 - t2:7.2f} s  (exit {done.returncode}; CPU "
            f"{child.ru_utime + child.ru_stime:.2f} s: a busy machine's wall time is longer)"
        )
        print(f"peak RSS of the {command:6s} {rss:7.0f} MB")
        if done.returncode != 0:
            print(done.stdout + done.stderr)
            return
        import json

        summary = json.loads((root / "out" / "lattice" / "summary.json").read_text())
        key = "sweep" if command == "sweep" else "simulation"
        truncation = summary["sweep"]["truncation"] if key == "sweep" else summary["truncation"]
        print(f"truncation             {truncation}")
        closed = lattice_frequencies(shape, modes)
        worst = float(np.max(np.abs(np.array(summary["natural_frequencies"]) / closed - 1)))
        print(f"modes vs closed form   max relative difference {worst:.2e}")
        if command == "sweep":
            print(f"resonances found       {len(summary['resonances'])} at DOF {dofs}")
        for f in sorted((root / "out" / "lattice").iterdir()):
            print(f"  {f.name:22s} {f.stat().st_size:>12,} bytes")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--shape", type=int, nargs=3, default=(1600, 8, 8))
    p.add_argument("--modes", type=int, default=20)
    p.add_argument("--points", type=int, default=1000)
    p.add_argument("--scenario", action="store_true", help="through `springmass sweep`")
    p.add_argument("--run", action="store_true", help="a modal time run through `springmass run`")
    a = p.parse_args()
    if a.scenario or a.run:
        scenario_run(a.shape, a.modes, a.points, "run" if a.run else "sweep")
        return
    t0 = time.perf_counter()
    M, K = lattice_beam(*a.shape)
    C = 1e-4 * K + 0.01 * M  # Rayleigh damping, still sparse
    t1 = time.perf_counter()
    system = SparseSystem(M, C, K)
    t2 = time.perf_counter()
    basis = modal_basis(system, a.modes)
    t3 = time.perf_counter()
    n = system.n_dof
    F = np.zeros(n)
    F[-1] = 1.0  # a unit force at the free end's corner
    w_top = 1.2 * float(basis.modes.natural_frequencies[-1])
    omega = np.linspace(0.0, w_top, a.points)
    dofs = np.linspace(0, n - 1, 5).astype(int)
    sw = modal_sweep(basis, F, omega, dofs)
    t4 = time.perf_counter()
    print(f"model: lattice beam {a.shape}, {n:,} DOF, nnz(K) = {K.nnz:,}")
    print(f"generate        {t1 - t0:7.2f} s")
    print(f"check (no dense){t2 - t1:7.2f} s")
    print(
        f"lowest {a.modes} modes {t3 - t2:7.2f} s  (omega {basis.modes.natural_frequencies[0]:.4g}"
        f" .. {basis.modes.natural_frequencies[-1]:.4g} rad/s)"
    )
    print(f"modal sweep     {t4 - t3:7.2f} s  ({a.points} points x 5 DOF)")
    print(f"modes + sweep   {t4 - t2:7.2f} s   (with the check: {t4 - t1:.2f} s)")
    print(f"truncation      {sw.truncation()}")
    print(f"peak memory     {peak_mb():7.0f} MB")

    rng = np.random.default_rng(0)
    nd = 1000
    d = LinearSystem.chain(rng.uniform(1, 2, nd), rng.uniform(1e3, 2e3, nd + 1))
    Cd = 1e-4 * d.K + 0.01 * d.M
    Cd[0, 0] += 5.0  # a discrete damper: non-proportional
    dense = LinearSystem(d.M, Cd, d.K)
    t5 = time.perf_counter()
    m = lowest_modes(dense, 20)
    t6 = time.perf_counter()
    print(
        f"1,000-DOF chain, non-proportional damping, lowest 20 modes {t6 - t5:.2f} s "
        f"(proportional: {m.proportional}; zeta_1 = {m.damping_ratios[0]:.4g})"
    )
    print(f"peak memory     {peak_mb():7.0f} MB")


if __name__ == "__main__":
    main()
