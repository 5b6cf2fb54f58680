"""Hill's method against the monodromy matrix, and stability changing at the turning points."""

from __future__ import annotations

import numpy as np
from hb_forces import Cubic, QuadraticDamping, Sum, duffing

from springmass.nonlinear.continuation import follow
from springmass.nonlinear.harmonic_balance import HarmonicBalance
from springmass.nonlinear.stability import (
    floquet_exponents,
    is_stable,
    monodromy_multipliers,
    multipliers,
)
from springmass.system import LinearSystem


def test_linear_system_exponents_are_its_eigenvalues():
    # without nonlinearity the Floquet exponents are the poles -zeta wn +- i wd (mod i omega)
    m, c, k = 2.0, 0.4, 8.0
    hb = HarmonicBalance(LinearSystem.single(m, c, k), duffing(0.0), [1.0], harmonics=4)
    omega = 3.3
    z, _ = hb.solve(omega)
    ex = floquet_exponents(hb, z, omega)
    poles = np.roots([m, c, k])
    np.testing.assert_allclose(sorted(ex.real), sorted(poles.real), rtol=1e-12)
    mu = multipliers(ex, omega)
    np.testing.assert_allclose(
        np.sort_complex(mu), np.sort_complex(np.exp(poles * 2 * np.pi / omega)), rtol=1e-10
    )


def test_hill_matches_the_monodromy_matrix_along_the_s_curve():
    hb = HarmonicBalance(LinearSystem.single(1.0, 0.1, 1.0), duffing(0.5), [0.3], harmonics=9)
    path = follow(hb, 0.5, 2.5)
    for i in range(0, len(path.omega), 7):
        z, omega = path.z[i], path.omega[i]
        hill = np.sort(np.abs(multipliers(floquet_exponents(hb, z, omega), omega)))
        direct = np.sort(np.abs(monodromy_multipliers(hb, z, omega)))
        np.testing.assert_allclose(hill, direct, rtol=1e-6)


def test_two_dof_with_quadratic_damping_hill_matches_monodromy():
    S = LinearSystem([[1.0, 0], [0, 0.5]], [[0.08, -0.02], [-0.02, 0.04]], [[3.0, -1.0], [-1, 1]])
    force = Sum(Cubic(0.7, [1.0, 0.0]), QuadraticDamping(0.05, [0.0, 1.0]))
    hb = HarmonicBalance(S, force, [0.4, 0.1], harmonics=7, samples=256)
    for omega in (0.8, 1.6, 2.4):
        z, _ = hb.solve(omega)
        hill = np.sort(np.abs(multipliers(floquet_exponents(hb, z, omega), omega)))
        direct = np.sort(np.abs(monodromy_multipliers(hb, z, omega)))
        # |v| v is not smooth: its AFT projection converges slowly in the samples
        np.testing.assert_allclose(hill, direct, rtol=1e-3)


def test_stability_changes_exactly_across_each_turning_point():
    hb = HarmonicBalance(LinearSystem.single(1.0, 0.1, 1.0), duffing(0.5), [0.3], harmonics=7)
    path = follow(hb, 0.5, 2.5)
    stable = np.array(
        [is_stable(floquet_exponents(hb, z, w), w) for z, w in zip(path.z, path.omega)]
    )
    flips = list(np.flatnonzero(stable[1:] != stable[:-1]))
    assert flips == [i for i, _, _ in path.folds]
    assert stable[0] and stable[-1] and not stable[flips[0] + 1]
    # at the fold itself one exponent is zero (dR/dz singular)
    for _, z, omega in path.folds:
        assert abs(floquet_exponents(hb, z, omega)[0]) < 1e-6
