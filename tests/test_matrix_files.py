"""System matrices from files: the shipped FE model, its generator, and bad files."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.io
import scipy.sparse as sp

from springmass.errors import ConfigError
from springmass.frequency.modal_superposition import modal_sweep
from springmass.frequency.sparse_direct import direct_sweep
from springmass.lattice import lattice_beam
from springmass.modal_basis import modal_basis
from springmass.scenario import load_scenario
from springmass.sparse_system import SparseSystem

ROOT = Path(__file__).parent.parent
CONFIG = ROOT / "configs" / "fe-beam.yaml"


def test_committed_model_is_the_generators_bit_for_bit():
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        from make_fe_model import FOLDER, model_files
    finally:
        sys.path.pop(0)
    for name, data in model_files().items():
        assert (FOLDER / name).read_bytes() == data, name
    M, K = lattice_beam(12, 2, 2, mass=0.5, stiffness=2000.0)
    for name, a in (("fe-beam-M.mtx", M), ("fe-beam-K.mtx", K)):
        read = sp.csc_matrix(scipy.io.mmread(str(FOLDER / name)))
        assert (read != a).nnz == 0  # exactly the generator's numbers


def test_shipped_fe_beam_equals_the_sparse_paths():
    """The config's dense sweep (every resonance) against the direct sparse LU and the
    modal superposition of every mode on the same files."""
    scenario = load_scenario(CONFIG)
    case = scenario.case
    assert case.system.n_dof == 48
    M, K = lattice_beam(12, 2, 2, mass=0.5, stiffness=2000.0)
    s = SparseSystem(M, 0.5 * M + 0.0002 * K, K)
    np.testing.assert_array_equal(case.system.K, K.toarray())
    from springmass.frequency import sweep

    dense = sweep(case.system, case.force_amplitude, case.omega, case.reference, case.modes)
    scale = float(np.max(np.abs(dense.response)))
    direct = direct_sweep(s, case.force_amplitude, case.omega)
    modal = modal_sweep(modal_basis(s, 48), case.force_amplitude, case.omega)
    for r in (direct.response, modal.response):
        np.testing.assert_allclose(r, dense.response, rtol=0, atol=1e-10 * scale)


def write(folder: Path, name: str, a) -> None:
    path = folder / name
    if name.endswith(".mtx"):
        scipy.io.mmwrite(str(path), a)
    elif not name.endswith(".npz"):
        path.write_text("1 2 3\n")
    elif sp.issparse(a):
        sp.save_npz(path, a)
    else:
        np.savez(path, a)


def scenario_with(folder: Path, mass: str = "M.mtx", stiffness: str = "K.mtx", damping=None):
    text = (
        "system:\n"
        f"  mass: {{file: {mass}}}\n"
        f"  stiffness: {{file: {stiffness}}}\n"
        + (f"  damping: {{file: {damping}}}\n" if damping else "")
        + "forcing: {amplitude: [1, 0, 0], frequency: 1.0}\n"
        "simulation: {duration: 1.0, step: 0.1}\n"
    )
    path = folder / "s.yaml"
    path.write_text(text)
    return path


GOOD_K = sp.csc_matrix(np.array([[2.0, -1, 0], [-1, 2, -1], [0, -1, 1]]))


@pytest.mark.parametrize(
    "files, kwargs, match",
    [
        ({}, {}, r"\[system -> mass\] M.mtx: cannot be read .*relative to the scenario"),
        (
            {"M.mtx": sp.identity(3), "K.mtx": sp.csc_matrix(np.ones((3, 2)))},
            {},
            r"\[system -> stiffness\] K.mtx: must hold a square matrix; it is 3 x 2",
        ),
        (
            {"M.mtx": sp.identity(3), "K.mtx": sp.csc_matrix(np.triu(np.ones((3, 3))))},
            {},
            r"\[system -> stiffness\] K.mtx: must be symmetric",
        ),
        (
            {"M.mtx": sp.identity(3), "K.mtx": sp.identity(4)},
            {},
            r"\[system -> stiffness\] K.mtx: is 4x4, but mass is 3x3",
        ),
        (
            {"M.mtx": sp.diags([1.0, np.nan, 1.0]), "K.mtx": GOOD_K},
            {},
            r"\[system -> mass\] M.mtx: entry \(2, 2\) is nan: every entry must be finite",
        ),
        (
            {"M.npz": sp.diags([1.0, -1.0, 1.0]).tocsc(), "K.mtx": GOOD_K},
            {"mass": "M.npz"},
            r"\[system -> mass\] M.npz: must be positive definite",
        ),
        (
            {"M.mtx": sp.identity(3), "K.npz": -GOOD_K.toarray()},
            {"stiffness": "K.npz"},
            r"\[system -> stiffness\] K.npz: must be positive semi-definite",
        ),
        (
            {"M.mtx": sp.identity(3), "K.txt": GOOD_K},
            {"stiffness": "K.txt"},
            r"\[system -> stiffness\] K.txt: must be a Matrix Market .mtx or a NumPy .npz",
        ),
        (
            {"M.mtx": sp.identity(3), "K.mtx": GOOD_K, "C.mtx": sp.identity(2)},
            {"damping": "C.mtx"},
            r"\[system -> damping\] C.mtx: is 2x2, but mass is 3x3",
        ),
    ],
    ids=[
        "missing",
        "not-square",
        "not-symmetric",
        "sizes",
        "nan",
        "M-indefinite",
        "K-negative",
        "suffix",
        "damping-size",
    ],
)
def test_bad_files_give_one_line_naming_file_and_field(tmp_path, files, kwargs, match):
    for name, a in files.items():
        write(tmp_path, name, a)
    with pytest.raises(ConfigError, match=match) as info:
        load_scenario(scenario_with(tmp_path, **kwargs))
    assert len(info.value.problems) == 1


def test_npz_dense_and_sparse_and_mtx_give_the_same_system(tmp_path):
    write(tmp_path, "M.npz", np.eye(3))
    write(tmp_path, "K.npz", GOOD_K)
    write(tmp_path, "C.mtx", 0.1 * GOOD_K)
    case = load_scenario(scenario_with(tmp_path, "M.npz", "K.npz", "C.mtx")).case
    np.testing.assert_array_equal(case.system.K, GOOD_K.toarray())
    np.testing.assert_allclose(case.system.C, 0.1 * GOOD_K.toarray(), rtol=1e-15)


def test_size_limits_come_from_the_header(tmp_path):
    (tmp_path / "M.mtx").write_text(
        "%%MatrixMarket matrix coordinate real symmetric\n2000000 2000000 1\n1 1 1.0\n"
    )
    write(tmp_path, "K.mtx", GOOD_K)
    with pytest.raises(ConfigError, match=r"M.mtx: is 2,000,000 x 2,000,000, more than the limit"):
        load_scenario(scenario_with(tmp_path))
    (tmp_path / "M.mtx").write_text(
        "%%MatrixMarket matrix coordinate real symmetric\n200 200 1\n1 1 1.0\n"
    )
    # above the dense limit a file model takes the sparse paths only: its time run is by
    # mode superposition, refused before any work without simulation.modes
    with pytest.raises(
        ConfigError, match=r"\[simulation -> modes\] is required for a model of 200 DOF"
    ):
        load_scenario(scenario_with(tmp_path))


def test_generator_check_mode_passes():
    out = subprocess.run(
        [sys.executable, str(ROOT / "bench" / "make_fe_model.py"), "--check"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert out.returncode == 0, out.stdout + out.stderr
