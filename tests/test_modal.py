"""Modal analysis against hand-derived frequencies and damping ratios."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.modal import modal_analysis, undamped_modes
from springmass.system import LinearSystem


@pytest.mark.parametrize(
    ("m", "c", "k", "regime", "zeta"),
    [
        (1, 0.2, 1.01, "underdamped", 0.1 / np.sqrt(1.01)),
        (1, 2, 1, "critically damped", 1.0),
        (4, 8, 4, "critically damped", 1.0),  # c = 2 sqrt(k m) = 8
        (1, 3, 2, "overdamped", 3 / (2 * np.sqrt(2))),
        (1, 0, 1, "undamped", 0.0),
    ],
)
def test_one_dof_regime_and_ratio(m, c, k, regime, zeta):
    modes = modal_analysis(LinearSystem.single(m, c, k))
    assert modes.regime == regime
    np.testing.assert_allclose(modes.damping_ratios, [zeta], rtol=1e-14)
    np.testing.assert_allclose(modes.natural_frequencies, [np.sqrt(k / m)], rtol=1e-14)


def test_critical_damping_is_exact_not_approximate():
    k, m = 3.7, 1.9
    c = 2 * np.sqrt(k * m)
    assert modal_analysis(LinearSystem.single(m, c, k)).regime == "critically damped"
    assert modal_analysis(LinearSystem.single(m, c * (1 + 1e-9), k)).regime == "overdamped"
    assert modal_analysis(LinearSystem.single(m, c * (1 - 1e-9), k)).regime == "underdamped"


def test_underdamped_eigenvalues():
    # x'' + 0.2x' + 1.01x = 0 has roots -0.1 +/- i (NOTES.md 1)
    modes = modal_analysis(LinearSystem.single(1, 0.2, 1.01))
    np.testing.assert_allclose(modes.eigenvalues[0], [-0.1 + 1j, -0.1 - 1j], rtol=1e-14)
    np.testing.assert_allclose(modes.damped_frequencies, [1.0], rtol=1e-14)


def test_overdamped_roots():
    modes = modal_analysis(LinearSystem.single(1, 3, 2))
    np.testing.assert_allclose(sorted(modes.eigenvalues[0].real), [-2, -1], rtol=1e-14)
    np.testing.assert_allclose(modes.damped_frequencies, [0.0], atol=0)


def test_paper_two_dof(paper_two_dof):
    # det(K - w^2 M) = (2 - 2 w^2)(1 - 3 w^2) - 1 = 6 w^4 - 8 w^2 + 1 = 0
    w2 = np.array([(8 - np.sqrt(64 - 24)) / 12, (8 + np.sqrt(64 - 24)) / 12])
    modes = modal_analysis(paper_two_dof)
    np.testing.assert_allclose(modes.natural_frequencies, np.sqrt(w2), rtol=1e-13)
    phi = modes.mode_shapes
    np.testing.assert_allclose(phi.T @ paper_two_dof.M @ phi, np.eye(2), atol=1e-13)
    # NOTES.md 7: C is not proportional, the ratios come from the state-space eigenvalues
    assert not modes.proportional
    A, _ = paper_two_dof.state_matrices()
    s = np.linalg.eigvals(A)
    s = s[s.imag > 0]
    s = s[np.argsort(np.abs(s))]
    np.testing.assert_allclose(modes.damping_ratios, -s.real / np.abs(s), rtol=1e-10)
    np.testing.assert_allclose(modes.damped_frequencies, s.imag, rtol=1e-10)
    assert modes.regime == "underdamped"


def test_proportional_damping_detected(paper_two_dof):
    s = LinearSystem(paper_two_dof.M, 0.01 * paper_two_dof.K, paper_two_dof.K)
    modes = modal_analysis(s)
    assert modes.proportional
    # Rayleigh beta K: zeta_i = beta omega_i / 2
    np.testing.assert_allclose(
        modes.damping_ratios, 0.01 * modes.natural_frequencies / 2, rtol=1e-12
    )


def test_free_mass_mode():
    modes = modal_analysis(LinearSystem.single(1, 0, 0))
    assert modes.natural_frequencies[0] == 0.0
    assert modes.lowest_frequency == 0.0
    assert np.isnan(modes.damping_ratios[0])


def test_tiny_stiffness_is_not_a_rigid_mode():
    # regression: the zero cutoff was 16 n eps max(|lambda|, 1), which depends on units and
    # reported k/m = 1e-16 s^-2 as a rigid-body mode
    modes = modal_analysis(LinearSystem.single(1.0, 0.0, 1e-16))
    np.testing.assert_allclose(modes.natural_frequencies, [1e-8], rtol=1e-12)
    big = modal_analysis(
        LinearSystem(1e6 * np.eye(2), np.zeros((2, 2)), [[2e-9, -1e-9], [-1e-9, 2e-9]])
    )
    assert np.all(big.natural_frequencies > 0)


@pytest.mark.parametrize("n", [2, 10, 50])
def test_soft_mount_under_stiff_links_keeps_its_fundamental(n):
    """Regression: 1 kg masses on a 1 N/m mount, joined by 1e12 N/m links, move as one
    n kg body, omega_1 = sqrt(1 / n) (1 - O(1e-12)). The reduction's absolute error
    (eps * lambda_max, about 1e-3 here) made lambda_1 = 1/n rounding noise, reported as a
    rigid-body mode with omega_1 = 0, and the lowest frequency became the first link mode."""
    system = LinearSystem.chain(np.ones(n), np.r_[1.0, np.full(n - 1, 1e12)])
    modes = modal_analysis(system)
    np.testing.assert_allclose(modes.natural_frequencies[0], np.sqrt(1.0 / n), rtol=1e-10)
    assert modes.lowest_frequency == modes.natural_frequencies[0]
    phi = modes.mode_shapes
    np.testing.assert_allclose(phi.T @ system.M @ phi, np.eye(n), atol=1e-12)
    np.testing.assert_allclose(phi[:, 0], np.full(n, 1.0 / np.sqrt(n)), rtol=1e-9)
    # the link modes are those of the free-free chain of links, the mount being negligible
    free = modal_analysis(LinearSystem.chain(np.ones(n), np.r_[0.0, np.full(n - 1, 1e12)]))
    assert free.natural_frequencies[0] == 0.0  # exactly rigid: still exactly zero
    np.testing.assert_allclose(
        modes.natural_frequencies[1:], free.natural_frequencies[1:], rtol=1e-9
    )


def test_soft_damped_mode_agrees_with_its_own_eigenvalues():
    """Mount 1 N/m + 0.1 N s/m under a 1e12 N/m link: one 2 kg body, omega_n = sqrt(1/2),
    zeta = 0.1 / (2 sqrt(2)); before the fix omega_n was 0 beside a damped eigenvalue."""
    modes = modal_analysis(LinearSystem.chain([1.0, 1.0], [1.0, 1e12], [0.1, 0.0]))
    np.testing.assert_allclose(modes.natural_frequencies[0], np.sqrt(0.5), rtol=1e-10)
    # non-proportional: zeta comes from eigvals of a state matrix spanning 1e12, whose
    # absolute error eps ||A|| is 1e-5 of Re(s) = -0.025 here
    np.testing.assert_allclose(modes.damping_ratios[0], 0.1 / (2 * np.sqrt(2.0)), rtol=1e-4)
    s = modes.eigenvalues[0]
    np.testing.assert_allclose(abs(s[0]), modes.natural_frequencies[0], rtol=1e-4)


def test_slow_mode_of_a_stiff_dashpot_oscillates():
    """Regression: a 1e9 N s/m dashpot locks two 1 kg masses into one 2 kg body on 1 N/m,
    which oscillates at sqrt(1/2) rad/s. Eigenvalues were told complex by |Im s| > 1e-9
    max|s| (2 here), so that pair was taken for two real roots: zeta = -1, omega_d = 0."""
    modes = modal_analysis(LinearSystem.chain([1.0, 1.0], [1.0, 1.0], [0.0, 1e9]))
    slow = np.argmin(np.abs(modes.eigenvalues[:, 0]))
    np.testing.assert_allclose(modes.damped_frequencies[slow], np.sqrt(0.5), rtol=1e-6)
    assert modes.regimes[slow] == "undamped" and modes.damping_ratios[slow] == 0.0
    assert np.all(modes.damping_ratios >= 0)


def test_light_damping_of_a_slow_mode_is_not_rounded_away():
    """Regression: zeta = 1e-4 at 1 rad/s beside a 1e6 rad/s mode was called "undamped"
    because |s1 + s2| = 2e-4 fell below 1e-9 max|s| = 1e-3."""
    c = 2e-4
    modes = modal_analysis(LinearSystem(np.eye(2), [[c, -c], [-c, c]], np.diag([1.0, 1e12])))
    assert not modes.proportional
    np.testing.assert_allclose(modes.damping_ratios[0], 1e-4, rtol=1e-6)
    assert modes.regimes == ("underdamped", "underdamped")


def test_non_proportional_ratios_do_not_depend_on_units(paper_two_dof):
    # regression: complex and real eigenvalues were told apart with 1e-9 max(|s|, 1), so a
    # slow system (|s| ~ 1e-20 1/s) had every eigenvalue "real" and wrong damping ratios
    slow = LinearSystem(paper_two_dof.M, paper_two_dof.C * 1e-20, paper_two_dof.K * 1e-40)
    reference = modal_analysis(paper_two_dof)
    modes = modal_analysis(slow)
    np.testing.assert_allclose(modes.damping_ratios, reference.damping_ratios, rtol=1e-8)
    np.testing.assert_allclose(
        modes.damped_frequencies, reference.damped_frequencies * 1e-20, rtol=1e-8
    )
    assert modes.regime == "underdamped"


@pytest.mark.parametrize("n", [1, 2, 7, 40])
def test_undamped_modes_solve_the_generalised_problem(n):
    """``K Phi = M Phi diag(lambda)``, ``Phi^T M Phi = I``, and scipy's eigenvalues."""
    import scipy.linalg

    rng = np.random.default_rng(n)
    X, Y = rng.standard_normal((2, n, n))
    M, K = X @ X.T + n * np.eye(n), Y @ Y.T
    lam, phi = undamped_modes(K, M)
    assert np.all(np.diff(lam) >= 0)
    scale = np.max(np.abs(K))
    np.testing.assert_allclose(K @ phi, M @ phi * lam, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(phi.T @ M @ phi, np.eye(n), rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        lam, scipy.linalg.eigh(K, M, eigvals_only=True), rtol=1e-12, atol=1e-14 * scale
    )


def test_undamped_modes_of_badly_scaled_masses():
    """``M = diag(1e-30, 1, 1e30)``, ``K = M diag(4, 9, 16)``: omega_n = 2, 3, 4 rad/s exactly."""
    M = np.diag([1e-30, 1.0, 1e30])
    lam, phi = undamped_modes(M @ np.diag([4.0, 9.0, 16.0]), M)
    np.testing.assert_allclose(lam, [4.0, 9.0, 16.0], rtol=1e-14)
    np.testing.assert_allclose(np.abs(phi), np.diag([1e15, 1.0, 1e-15]), rtol=1e-14)


def test_modal_analysis_of_what_is_not_a_system_is_named():
    """Issue 9, item 9: modal_analysis([[1]]) raised AttributeError, in the core and the API."""
    import springmass

    with pytest.raises(ValueError, match=r"`system` must be a LinearSystem .*; got list"):
        modal_analysis([[1]])
    with pytest.raises(ValueError, match=r"`scenario` must be a Scenario .*; got list"):
        springmass.modal_analysis([[1]])
    with pytest.raises(ValueError, match=r"`scenario` must be a Scenario .*; got str"):
        springmass.simulate("configs/beats.yaml")
    with pytest.raises(ValueError, match=r"`scenario` must be a Scenario .*; got dict"):
        springmass.sweep({})


def test_public_modal_analysis_takes_a_system_too():
    import springmass

    modes = springmass.modal_analysis(springmass.LinearSystem(2.0, 0.0, 8.0))
    np.testing.assert_allclose(modes.natural_frequencies, [2.0], rtol=1e-15)
