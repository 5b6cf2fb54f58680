"""One resonance per mode (springmass.frequency.mode_peaks): closed forms, by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from springmass.frequency import sweep
from springmass.frequency.mode_peaks import modal_peak
from springmass.system import LinearSystem


@pytest.mark.parametrize("zeta", [1e-3, 0.05, 0.2])
def test_one_dof_peak_is_omega_n_sqrt_1_minus_2_zeta2_and_q_the_exact_half_power(zeta):
    """m x'' + c x' + k x = F: |X| peaks at omega_n sqrt(1 - 2 zeta^2), and is 1/sqrt(2) of
    that where (omega/omega_n)^2 = 1 - 2 zeta^2 +/- 2 zeta sqrt(1 - zeta^2); Q ~ 1/(2 zeta)."""
    m, k = 2.0, 50.0
    omega_n = math.sqrt(k / m)
    system = LinearSystem.single(m, 2 * zeta * math.sqrt(k * m), k)
    sw = sweep(system, [1.0], np.linspace(0.1, 3 * omega_n, 301))
    (r,) = sw.mode_resonances
    assert (r.mode, r.dof, r.multiplicity, r.excited) == (1, 1, 1, True)
    assert r.omega_n == pytest.approx(omega_n, rel=1e-14)
    assert r.zeta == pytest.approx(zeta, rel=1e-12)
    assert r.omega == pytest.approx(omega_n * math.sqrt(1 - 2 * zeta**2), rel=1e-14)
    assert r.ratio == pytest.approx(r.omega / sw.reference, rel=1e-15)
    lo, hi = (math.sqrt(1 - 2 * zeta**2 + s * 2 * zeta * math.sqrt(1 - zeta**2)) for s in (-1, 1))
    assert r.q == pytest.approx(math.sqrt(1 - 2 * zeta**2) / (hi - lo), rel=1e-12)
    assert r.q == pytest.approx(1 / (2 * zeta), rel=3 * zeta**2)
    # the refined peak of the response itself is the same resonance
    (peak,) = sw.resonances
    assert peak.omega == pytest.approx(r.omega, rel=1e-8)
    assert peak.q == pytest.approx(r.q, rel=1e-7)


def test_two_dof_by_hand():
    """M = diag(1, 2), K = [[3, -1], [-1, 1]], C = 0.01 K, F = (1, 0): det(K - lam M) =
    2 lam^2 - 7 lam + 2, lam = (7 -/+ sqrt 33) / 4, shapes (1, 3 - lam); zeta_i = 0.01
    omega_i / 2. Mode 1 is largest at DOF 2 (3 - lam_1 = 2.69), mode 2 at DOF 1 (-0.19)."""
    M, K = np.diag([1.0, 2.0]), np.array([[3.0, -1.0], [-1.0, 1.0]])
    system = LinearSystem(M, 0.01 * K, K)
    sw = sweep(system, [1.0, 0.0], np.linspace(0.05, 3.0, 400))
    lam = (7 - math.sqrt(33)) / 4, (7 + math.sqrt(33)) / 4
    for r, lam_i, dof in zip(sw.mode_resonances, lam, (2, 1)):
        omega_i = math.sqrt(lam_i)
        zeta = 0.01 * omega_i / 2
        assert r.dof == dof
        assert r.omega_n == pytest.approx(omega_i, rel=1e-13)
        assert r.zeta == pytest.approx(zeta, rel=1e-10)
        assert r.omega == pytest.approx(omega_i * math.sqrt(1 - 2 * zeta**2), rel=1e-12)
        assert r.q == pytest.approx(1 / (2 * zeta), rel=3 * zeta**2)
        # the response's own peak at that DOF, moved by the other mode by O(zeta^2)
        (peak,) = [p for p in sw.resonances if p.dof == dof and abs(p.omega / omega_i - 1) < 0.1]
        assert peak.omega == pytest.approx(r.omega, rel=1e-4)
        assert peak.q == pytest.approx(r.q, rel=2e-2)


def test_mode_the_load_misses_is_listed_at_its_largest_shape_entry():
    """Two equal masses, F = (1, 1): the antisymmetric mode is not excited."""
    system = LinearSystem.chain([1.0, 1.0], [1.0, 1.0, 1.0], [0.01, 0.01, 0.01])
    sw = sweep(system, [1.0, 1.0], np.linspace(0.1, 3.0, 200))
    first, second = sw.mode_resonances
    assert first.excited and not second.excited
    assert second.dof == 1 and second.omega_n == pytest.approx(math.sqrt(3.0), rel=1e-14)


def test_undamped_and_heavily_damped_modes():
    assert modal_peak(2.0, 0.0, True) == (2.0, math.inf)
    omega, q = modal_peak(2.0, 0.5, False)  # a peak, but no half-power point below it
    assert omega == pytest.approx(2.0 * math.sqrt(0.5), rel=1e-15) and q is None
    assert modal_peak(2.0, 1 / math.sqrt(2) + 1e-9, False) == (None, None)
    assert modal_peak(2.0, math.sin(math.pi / 8) * (1 - 1e-9), False)[1] is not None


def test_summary_lists_one_resonance_per_mode(tmp_path):
    from springmass.output.summaries import sweep_summary

    system = LinearSystem.chain(np.ones(3), np.full(4, 10.0), np.full(4, 0.1))
    sw = sweep(system, [1.0, 0.0, 0.0], np.linspace(0.1, 10.0, 100))
    document = sweep_summary(sw)
    assert [r["mode"] for r in document["mode_resonances"]] == [1, 2, 3]
    assert set(document["mode_resonances"][0]) == {
        "mode",
        "dof",
        "omega_n",
        "zeta",
        "omega",
        "ratio",
        "q",
        "multiplicity",
        "excited",
    }
    assert document["sweep"]["dofs"] == [1, 2, 3]


def test_an_unbalance_moves_each_modes_peak_up_and_its_q_matches_the_refined_peak():
    """Under m_e omega^2 the modal term peaks at omega_n / sqrt(1 - 2 zeta^2), and its
    half-power Q is that of the refined resonance of the sweep (one DOF)."""
    import numpy as np

    from springmass.frequency import sweep
    from springmass.system import LinearSystem

    zeta = 0.05
    system = LinearSystem.single(1.0, 2 * zeta, 1.0)
    sw = sweep(system, [0.01], np.linspace(0.0, 3.0, 601), force_power=2)
    (mode,) = sw.mode_resonances
    (peak,) = sw.resonances
    np.testing.assert_allclose(mode.omega, 1 / np.sqrt(1 - 2 * zeta**2), rtol=1e-14)
    np.testing.assert_allclose(peak.omega, mode.omega, rtol=1e-7)
    np.testing.assert_allclose(peak.q, mode.q, rtol=1e-6)
