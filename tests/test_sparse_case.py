"""Sparse sweeps of scenarios (scenario/sparse_case.py, scenario/vector_files.py): the
shipped 720-DOF lattice against closed forms and the direct solve, and every refusal."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from springmass.app.run import run_sweep
from springmass.app.sweep import sweep
from springmass.errors import ConfigError
from springmass.frequency import sweep as dense_sweep
from springmass.frequency.sparse_direct import direct_sweep
from springmass.lattice import lattice_beam
from springmass.scenario import load_scenario
from springmass.scenario.values import MAX_SWEEP_MODES
from springmass.sparse_modal import MAX_SPARSE_MODES
from springmass.sparse_system import SparseSystem

ROOT = Path(__file__).parent.parent
CONFIG = ROOT / "configs" / "fe-lattice.yaml"
NX, NY, NZ, MASS, K = 80, 3, 3, 0.5, 2000.0


def test_modes_limit_is_the_cores():
    assert MAX_SWEEP_MODES == MAX_SPARSE_MODES


def test_shipped_lattice_modes_are_the_closed_form(tmp_path):
    """A scalar lattice tied to the wall at x = 0 separates: its lowest 20 modes are the
    axial ones of a fixed-free chain of 80, omega_p = 2 sqrt(k/m) sin((2p - 1) pi / 322)."""
    run_sweep(load_scenario(CONFIG), tmp_path)
    summary = json.loads((tmp_path / "fe-lattice" / "summary.json").read_text())
    p = np.arange(1, 21)
    exact = 2 * math.sqrt(K / MASS) * np.sin((2 * p - 1) * math.pi / (2 * (2 * NX + 1)))
    np.testing.assert_allclose(summary["natural_frequencies"], exact, rtol=1e-10)
    assert summary["n_dof"] == 720 and summary["modes_computed"] == 20
    assert summary["sweep"]["truncation"]["method"] == "modal"
    header = (tmp_path / "fe-lattice" / "sweep.csv").read_text().splitlines()[0]
    assert header.startswith("omega,ratio,amplitude_1,amplitude_360,amplitude_720,")
    assert not (tmp_path / "fe-lattice" / "mode_shapes.png").exists()


def test_shipped_lattice_modal_sweep_is_within_its_stated_error_of_the_direct_solve():
    """20 of 720 modes against one sparse LU per frequency at a few frequencies below the
    highest mode kept: the error is the stated static residual (relative to the static
    response), grown by at most the truncated modes' dynamic amplification
    ``1 / (1 - (omega / omega_k)^2)`` (omega_k the highest mode kept); the resonance near
    the first mode is the fixed-free chain's damped peak."""
    scenario = load_scenario(CONFIG)
    sw = sweep(scenario)
    case = scenario.case
    M, Kmat = lattice_beam(NX, NY, NZ, mass=MASS, stiffness=K)
    exact_system = SparseSystem(M, 0.05 * M + 0.0002 * Kmat, Kmat)
    at = np.array([0, 57, 133, 251, 399])
    w = case.omega[at]
    direct = direct_sweep(exact_system, case.force_amplitude, np.r_[0.0, w], [0, 359, 719])
    static, exact = np.abs(direct.response[0]).max(), direct.response[1:]
    stated, w_k = sw.truncation["static_residual"], sw.truncation["highest_mode_frequency"]
    assert 0 < stated < 0.01 and not sw.truncation["sweep_above_highest_mode"]
    error = np.abs(sw.response[at] - exact).max(axis=1) / static
    bound = stated / (1 - (w / w_k) ** 2)
    assert np.all(error <= 1.01 * bound), (error, bound)
    assert error[0] == pytest.approx(stated, rel=0.05)  # near omega = 0: the static error
    w1 = 2 * math.sqrt(K / MASS) * math.sin(math.pi / 322)
    zeta = (0.05 / w1 + 0.0002 * w1) / 2  # Rayleigh: (alpha / omega + beta omega) / 2
    mode = sw.mode_resonances[0]
    assert mode.zeta == pytest.approx(zeta, rel=1e-10)
    assert mode.omega == pytest.approx(w1 * math.sqrt(1 - 2 * zeta**2), rel=1e-10)
    first = next(r for r in sw.resonances if r.dof == 720)  # refined on the modal response
    at_peak = direct_sweep(exact_system, case.force_amplitude, [first.omega], [719])
    assert first.amplitude == pytest.approx(abs(at_peak.response[0, 0]), rel=stated)


def write_model(folder: Path, n: int, force=None) -> None:
    M = sp.identity(n, format="csc")
    Kmat = sp.diags([np.full(n - 1, -1.0), np.full(n, 2.0), np.full(n - 1, -1.0)], [-1, 0, 1])
    sp.save_npz(folder / "M.npz", M)
    sp.save_npz(folder / "K.npz", sp.csc_matrix(Kmat * 1000.0))
    F = np.zeros(n) if force is None else force
    if force is None:
        F[-1] = 1.0
    np.savez(folder / "F.npz", force=F)


def scenario(folder: Path, body: str) -> Path:
    text = (
        "system:\n  mass: {file: M.npz}\n  stiffness: {file: K.npz}\n"
        "  damping: {rayleigh: {alpha: 0.1}}\n" + body
    )
    path = folder / "s.yaml"
    path.write_text(text)
    return path


SWEEP = "sweep: {frequency: {start: 0.1, stop: 2.0, points: 50}"


@pytest.mark.parametrize(
    "body, match",
    [
        (
            "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + "}\n",
            r"\[sweep -> method\] is required for a model of 150 DOF \(above the dense limit "
            r"of 100\): direct",
        ),
        (
            "forcing: {amplitude: {file: F.npz}, frequency: 1.0}\n" + SWEEP + ", method: direct}\n"
            "simulation: {duration: 1.0, step: 0.1}\n",
            r"\[simulation -> modes\] is required for a model of 150 DOF \(above the dense "
            r"limit of 100\): the run superposes the lowest K modes",
        ),
        (
            "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + ", method: modal}\n",
            r"\[sweep\] method: modal needs modes: K",
        ),
        (
            "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + ", modes: 5}\n",
            r"\[sweep\] modes is the number of modes of method: modal",
        ),
        (
            "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + ", method: stepped-sine}\n",
            r"\[sweep\] method: stepped-sine is of a sweep with `nonlinear:` forces",
        ),
        (
            "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + ", method: modal, modes: 151}\n",
            r"\[sweep -> modes\] \(151\) must be at most the model's 150 modes",
        ),
        (
            "forcing: {amplitude: {file: F.npz}}\n"
            "sweep: {frequency: {start: 0.1, stop: 2.0, points: 10000}, method: direct, "
            "dofs: all}\n",
            r"\[sweep -> dofs\] gives 150 output DOFs x 10,000 frequencies = 1,500,000 values "
            r"to write, over the limit of 1,000,000",
        ),
        (
            "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + ", method: direct, dofs: [151]}\n",
            r"\[sweep -> dofs\] names DOF 151, but the system has 150 DOF",
        ),
        (
            "forcing: {amplitude: {file: G.npz}}\n" + SWEEP + ", method: direct}\n",
            r"\[forcing -> amplitude\] G.npz: cannot be read",
        ),
        (
            "forcing: {amplitude: {file: M.npz}}\n" + SWEEP + ", method: direct}\n",
            r"\[forcing -> amplitude\] M.npz: must hold one array \(the force vector\)",
        ),
        (
            "base: {acceleration: {type: harmonic, amplitude: 1.0}}\n"
            + SWEEP
            + ", method: direct}\n",
            r"\[base\] base excitation of a model of 150 DOF",
        ),
    ],
)
def test_refusals_before_any_work(tmp_path, body, match):
    write_model(tmp_path, 150)
    with pytest.raises(ConfigError, match=match):
        load_scenario(scenario(tmp_path, body))


def test_direct_work_limit(tmp_path):
    write_model(tmp_path, 250)
    body = (
        "forcing: {amplitude: {file: F.npz}}\n"
        "sweep: {frequency: {start: 0.1, stop: 2.0, points: 100000}, method: direct}\n"
    )
    with pytest.raises(
        ConfigError,
        match=r"\[sweep -> method\] direct: 250 DOF x 100,000 frequencies = 25,000,000 "
        r"DOF-frequencies .* over the limit of 20,000,000; use at most 80,000 points",
    ):
        load_scenario(scenario(tmp_path, body))


@pytest.mark.parametrize(
    "force, match",
    [
        (np.ones(149), r"F.npz: must have 150 entries, one per degree of freedom; it has 149"),
        (np.r_[np.ones(149), np.nan], r"F.npz: entry 150 is nan: every entry must be finite"),
        (np.ones((150, 1)), r"F.npz: must hold a 1-D array \(one force per DOF\); it is 150 x 1"),
        (np.array(["a"] * 150), r"F.npz: must hold real numbers"),
    ],
)
def test_force_file_is_checked(tmp_path, force, match):
    write_model(tmp_path, 150)
    np.savez(tmp_path / "F.npz", force=force)
    with pytest.raises(ConfigError, match=r"\[forcing -> amplitude\] " + match):
        load_scenario(
            scenario(
                tmp_path, "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + ", method: direct}\n"
            )
        )


def test_large_direct_sweep_default_dofs_are_the_loaded_ones(tmp_path):
    """Above 20 DOF the output DOFs are the loaded ones; the direct sweep's response is the
    exact solve of the chain (its dense frequency response at the same DOF)."""
    write_model(tmp_path, 150)
    s = load_scenario(
        scenario(tmp_path, "forcing: {amplitude: {file: F.npz}}\n" + SWEEP + ", method: direct}\n")
    )
    sw = sweep(s)
    assert sw.dofs == (150,) and sw.response.shape == (50, 1)
    assert sw.truncation["method"] == "direct"
    case = s.case
    dense = dense_sweep(case.system.dense(), case.force_amplitude, case.omega, dofs=[150])
    np.testing.assert_allclose(sw.response[:, 0], dense.response[:, -1], rtol=1e-11)


def test_dense_model_may_name_a_sparse_method():
    """fe-beam (48 DOF) through method: direct: the dense engine's response, DOF for DOF."""
    base = load_scenario(ROOT / "configs" / "fe-beam.yaml")
    ref = sweep(base)
    from springmass.scenario import scenario_from_data

    data = base.document
    data["sweep"]["method"] = "direct"
    data["sweep"]["dofs"] = [1, 48]
    s = scenario_from_data(data, source=str(ROOT / "configs" / "fe-beam.yaml"))
    sw = sweep(s)
    scale = float(np.max(np.abs(ref.response)))
    np.testing.assert_allclose(sw.response, ref.response[:, [0, 47]], rtol=0, atol=1e-11 * scale)


def test_points_override_meets_the_methods_limits_before_any_work():
    """``--points`` (or the API's ``points``) on a direct sweep of the 720-DOF lattice is
    held to the direct limit, not to the dense n x points one."""
    from springmass.scenario import scenario_from_data

    data = load_scenario(CONFIG).document
    data["sweep"].update(method="direct", modes=None)
    s = scenario_from_data(data, source=str(CONFIG))
    assert sweep(s, points=30).response.shape == (30, 3)
    with pytest.raises(
        ConfigError,
        match=r"\[sweep -> method\] direct: 720 DOF x 30,000 frequencies = 21,600,000 "
        r"DOF-frequencies .* use at most 27,777 points, or method: modal",
    ):
        sweep(s, points=30_000)


def test_a_study_of_a_dense_model_sweeps_each_member_by_its_method(tmp_path):
    """Each member of a vary: study is swept by mode superposition too: with every mode
    kept, member for member the dense engine's response."""
    from springmass.app.run import run_study_members
    from springmass.scenario import scenario_from_data

    doc = {
        "system": {
            "mass": [[1.0, 0.0], [0.0, 1.0]],
            "stiffness": [[2000.0, -1000.0], [-1000.0, 1000.0]],
            "damping": {"rayleigh": {"alpha": 0.1, "beta": 0.001}},
        },
        "forcing": {"amplitude": [0.0, 1.0]},
        "sweep": {
            "ratio": {"start": 0.2, "stop": 3.0, "points": 60},
            "method": "modal",
            "modes": 2,
        },
        "study": {"vary": {"system.stiffness.1.1": [1000.0, 1200.0]}},
    }
    s = scenario_from_data(doc)
    members = run_study_members(s, None, None)
    assert len(members) == 2
    for (_, member), (_, _, sw) in zip(s.study_members(), members):
        case = member.case
        ref = dense_sweep(case.system, case.force_amplitude, case.omega, case.reference)
        assert sw.truncation["modes"] == 2
        np.testing.assert_allclose(
            sw.response, ref.response, rtol=0, atol=1e-12 * np.abs(ref.response).max()
        )


def test_a_pickled_modal_case_sweeps_the_same():
    """batch sends scenarios to worker processes: the basis travels without its SuperLU
    factor and the static error it states is the same to the last bit."""
    import pickle

    s = load_scenario(CONFIG)
    here = sweep(s)
    there = sweep(pickle.loads(pickle.dumps(s)))
    np.testing.assert_array_equal(here.response, there.response)
    assert here.truncation == there.truncation


def test_a_force_file_mapping_is_checked_like_any_mapping(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(
        "system: {mass: 1, stiffness: 100}\nforcing: {amplitude: {fil: f.npz}}\n"
        "sweep: {ratio: {start: 0.5, stop: 2}}\n"
    )
    with pytest.raises(
        ConfigError, match=r"\[forcing -> amplitude -> fil\] unknown key 'fil'; did you mean 'file'"
    ):
        load_scenario(path)


def test_a_dense_model_takes_its_force_from_a_file(tmp_path):
    np.savez(tmp_path / "f.npz", force=np.array([0.0, 2.5]))
    path = tmp_path / "s.yaml"
    path.write_text(
        "system: {mass: [[1, 0], [0, 1]], stiffness: [[200, -100], [-100, 100]]}\n"
        "forcing: {amplitude: {file: f.npz}}\nsweep: {ratio: {start: 0.5, stop: 2}}\n"
    )
    np.testing.assert_array_equal(load_scenario(path).case.force_amplitude, [0.0, 2.5])
