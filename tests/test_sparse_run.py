"""The time run of a file model above the dense limit (scenario/sparse_run.py,
app/sparse_run.py, output/modal_run.py): every mode kept is the dense matrix exponential,
fewer modes err by the stated static residual in the quasi-static limit, and every refusal."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
from cli_runner import invoke

from springmass.app.compare import compare_scenario
from springmass.app.run import run
from springmass.app.simulate import simulate
from springmass.errors import ConfigError
from springmass.scenario import load_scenario
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

ROOT = Path(__file__).parent.parent
N = 110  # above the dense scenario limit of 100, within the dense engine's 200


def write_chain(folder: Path, F: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A 110-mass chain (1 kg, 1,000 N/m, both ends on the wall) under ``F`` (default 1 N
    on the last mass); ``(M, K)`` dense."""
    M = np.eye(N)
    K = 1000.0 * (2 * np.eye(N) - np.eye(N, k=1) - np.eye(N, k=-1))
    sp.save_npz(folder / "M.npz", sp.csc_matrix(M))
    sp.save_npz(folder / "K.npz", sp.csc_matrix(K))
    if F is None:
        F = np.zeros(N)
        F[-1] = 1.0
    np.savez(folder / "F.npz", force=F)
    return M, K


def scenario(folder: Path, simulation: str, forcing: str = "frequency: 1.0", extra="") -> Path:
    path = folder / "s.yaml"
    path.write_text(
        "system:\n  mass: {file: M.npz}\n  stiffness: {file: K.npz}\n"
        "  damping: {rayleigh: {alpha: 0.1, beta: 0.05}}\n"
        f"forcing: {{amplitude: {{file: F.npz}}, {forcing}}}\n"
        f"simulation: {{{simulation}}}\n" + extra
    )
    return path


def dense_exact(M, K, F, omega, duration, step):
    """The dense engine's exact run (matrix exponential) of the whole chain, (p, n)."""
    system = LinearSystem(M, 0.1 * M + 0.05 * K, K)
    zero = np.zeros((1, N))
    return integrate(system, HarmonicForce(F, omega), zero, zero, duration, step, "exact").x[0]


def test_every_mode_kept_is_the_dense_exact_run(tmp_path):
    M, K = write_chain(tmp_path)
    F = np.r_[np.zeros(N - 1), 1.0]
    ts = simulate(
        load_scenario(
            scenario(tmp_path, "duration: 2.0, step: 0.02, modes: 110, dofs: [1, 55, 110]")
        )
    )
    exact = dense_exact(M, K, F, 1.0, 2.0, 0.02)[:, [0, 54, 109]]
    assert ts.x.shape == (101, 3) and ts.integrator.startswith("modal superposition of 110")
    scale = np.abs(exact).max()
    assert np.abs(ts.x - exact).max() <= 1e-10 * scale
    assert ts.truncation["static_residual"] < 1e-10
    assert ts.truncation["static_compliance_captured"] == pytest.approx(1.0, abs=1e-10)


def test_fewer_modes_err_by_the_stated_static_residual_when_quasi_static(tmp_path):
    """4 of 110 modes under a slow load (0.01 rad/s, far below the lowest mode at
    0.89 rad/s): once the truncated modes' transients have decayed (zeta omega >= 0.55 /s),
    the error is the stated static residual times the static response. The
    load is 1 N on every mass: a point load's static response is local, far from the low
    modes (of a point load on the last mass, 10 modes hold 13%)."""
    F = np.ones(N)
    M, K = write_chain(tmp_path, F)
    body = "duration: 30.0, step: 0.1, modes: 4, dofs: [1, 55, 110]"
    ts = simulate(load_scenario(scenario(tmp_path, body, "frequency: 0.01")))
    exact = dense_exact(M, K, F, 0.01, 30.0, 0.1)[:, [0, 54, 109]]
    static = np.abs(np.linalg.solve(K, F)[[0, 54, 109]]).max()
    stated = ts.truncation["static_residual"]
    assert 1e-4 < stated < 0.1
    late = ts.t >= 20.0  # the truncated modes' transients below e^-11
    error = np.abs(ts.x[late] - exact[late]).max() / static
    assert 0.97 * stated <= error <= 1.01 * stated, (error, stated)  # cos(0.01 t) >= 0.98


def test_files_hold_the_output_dofs_and_the_truncation(tmp_path):
    write_chain(tmp_path)
    run(load_scenario(scenario(tmp_path, "duration: 1.0, step: 0.1, modes: 5")), tmp_path / "o")
    folder = tmp_path / "o" / "s"
    lines = (folder / "timeseries.csv").read_text().splitlines()
    assert lines[0] == "t,x110,v110" and len(lines) == 12  # default: the loaded DOF
    assert sorted(p.name for p in folder.iterdir()) == [
        "displacement.png",
        "modes.csv",
        "summary.json",
        "timeseries.csv",
    ]
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["reference"] == "none" and summary["max_error"] is None
    assert summary["output_dofs"] == [110]
    assert summary["forcing"] == {
        "amplitude": {"file": "F.npz"},
        "loaded_dofs": 1,
        "omega": 1.0,
        "phase_rad": 0.0,
    }
    assert summary["truncation"]["modes"] == 5 and summary["truncation"]["of"] == N


@pytest.mark.parametrize(
    "simulation, forcing, extra, match",
    [
        (
            "duration: 1.0, step: 0.1",
            "frequency: 1.0",
            "",
            r"\[simulation -> modes\] is required for a model of 110 DOF \(above the dense "
            r"limit of 100\): the run superposes the lowest K modes, each solved exactly",
        ),
        (
            "duration: 1.0, step: 0.1, modes: 5, integrator: rk4",
            "frequency: 1.0",
            "",
            r"\[simulation -> integrator\] of a model of 110 DOF .*: the run is modal, each "
            r"mode solved exactly; leave integrator out",
        ),
        (
            "duration: 1.0, step: 0.1, modes: 5, poincare: {}",
            "frequency: 1.0",
            "",
            r"\[simulation -> poincare\] of a model of 110 DOF .* is not available",
        ),
        (
            "duration: 1.0, step: 0.1, modes: 5",
            "frequency: 1.0",
            "initial: {displacement: [0.1]}\n",
            r"\[initial\] of a model of 110 DOF .*: its time run starts at rest",
        ),
        (
            "duration: 1.0, step: 0.1, modes: 111",
            "frequency: 1.0",
            "",
            r"\[simulation -> modes\] \(111\) must be at most the model's 110 modes",
        ),
        (
            "duration: 1.0, step: 0.1, modes: 5, dofs: [111]",
            "frequency: 1.0",
            "",
            r"\[simulation -> dofs\] names DOF 111, but the system has 110 DOF",
        ),
        (
            "duration: 100.0, step: 0.001, modes: 5, dofs: all",
            "frequency: 1.0",
            "",
            r"\[simulation -> dofs\] gives 110 output DOFs x 100,001 output times = "
            r"11,000,110 values to write, over the limit of 1,000,000",
        ),
    ],
)
def test_refusals_before_any_work(tmp_path, simulation, forcing, extra, match):
    write_chain(tmp_path)
    with pytest.raises(ConfigError, match=match):
        load_scenario(scenario(tmp_path, simulation, forcing, extra))


def test_a_run_needs_a_load(tmp_path):
    write_chain(tmp_path)
    path = tmp_path / "s.yaml"
    path.write_text(
        "system:\n  mass: {file: M.npz}\n  stiffness: {file: K.npz}\n"
        "simulation: {duration: 1.0, step: 0.1, modes: 5}\n"
    )
    with pytest.raises(ConfigError, match=r"\[forcing\] is required by the time run of a model"):
        load_scenario(path)


def test_whole_model_integration_is_refused(tmp_path):
    write_chain(tmp_path)
    path = scenario(tmp_path, "duration: 1.0, step: 0.1, modes: 5")
    s = load_scenario(path)
    whole = r"a model of 110 DOF \(above the dense limit\) runs by mode superposition at its "
    with pytest.raises(ValueError, match=r"rk4: " + whole):
        simulate(s, "rk4")
    with pytest.raises(ValueError, match=whole):
        compare_scenario(s)
    for args, lead in (
        (("run", path, "--integrator", "rk4"), "--integrator: "),
        (("compare", path), ""),
        (("animate", path), "animate draws every mass; "),
    ):
        result = invoke(*args, "--out", tmp_path / "o")
        assert result.exit_code == 2, result.output
        assert re.search(f"error: {re.escape(str(path))}: {lead}{whole}", result.output)
    assert not (tmp_path / "o").exists()  # before any work


def test_a_dense_run_writes_every_dof(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text(
        "system: {mass: 1.0, stiffness: 100.0}\nsimulation: {duration: 1.0, step: 0.1, dofs: [1]}\n"
    )
    with pytest.raises(
        ConfigError,
        match=r"\[simulation -> dofs\] selects the written DOFs of a file model above the "
        r"dense limit of 100 DOF; a dense run writes every DOF: leave it out",
    ):
        load_scenario(path)


def test_shipped_lattice_run_is_the_axial_chain_within_its_stated_residual():
    """configs/fe-lattice.yaml's run: the load, uniform over the free end's face, moves each
    cross-section as one, so the lattice is a fixed-free chain of 80 masses of 9 x 0.5 kg and
    9 x 2,000 N/m springs, which the dense engine solves exactly (matrix exponential, every
    mode). 20 of the lattice's 720 modes are the chain's lowest 20; the load F sin(omega t)
    at 0.5 Hz is slow against the 21st (7.8 Hz) and starts at zero, so the truncated modes
    follow it quasi-statically: the error is the stated static residual of the static
    response, amplified by at most 1 / (1 - (omega / omega_21)^2) and their small
    transients."""
    scenario = load_scenario(ROOT / "configs" / "fe-lattice.yaml")
    ts = simulate(scenario)
    n, m, k = 80, 4.5, 18000.0
    Kc = k * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    Kc[-1, -1] = k  # the free end
    M = m * np.eye(n)
    F = np.r_[np.zeros(n - 1), 1.0]
    chain = LinearSystem(M, 0.05 * M + 0.0002 * Kc, Kc)
    force = HarmonicForce(F, np.pi, -np.pi / 2)
    zero = np.zeros((1, n))
    exact = integrate(chain, force, zero, zero, 10.0, 0.01, "exact").x[0][:, [0, 39, 79]]
    static = np.abs(np.linalg.solve(Kc, F)[[0, 39, 79]]).max()
    stated = ts.truncation["static_residual"]
    w21 = 2 * np.sqrt(k / m) * np.sin(41 * np.pi / 322)
    error = np.abs(ts.x - exact).max() / static
    assert 0 < stated < 0.01 and ts.x.shape == (1001, 3)
    assert 0.9 * stated <= error <= 1.05 * stated / (1 - (np.pi / w21) ** 2), (error, stated)


def test_a_frequency_ratio_is_of_the_lowest_mode(tmp_path):
    _, K = write_chain(tmp_path)
    path = scenario(tmp_path, "duration: 1.0, step: 0.1, modes: 3", "frequency_ratio: 0.5")
    ts = simulate(load_scenario(path))
    lowest = np.sqrt(np.linalg.eigvalsh(K)[0])  # M = I
    assert ts.force.omega == pytest.approx(0.5 * lowest, rel=1e-10)
