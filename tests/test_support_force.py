"""The force the walls carry: closed forms for one DOF and a chain, and the refusals."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.frequency import frequency_response, sweep
from springmass.support_force import support_elements, support_force, transmitted_force
from springmass.system import LinearSystem


def test_one_dof_transmissibility_is_the_textbook_curve_and_crosses_1_at_sqrt2():
    w = np.linspace(0.0, 4.0, 401)
    for zeta in (0.0, 0.01, 0.2, 0.7, 1.5):
        system = LinearSystem.single(2.0, 2.0 * zeta * np.sqrt(2.0 * 8.0), 8.0)  # omega_n 2
        s = support_force(system, [3.0], w)
        r = w / 2.0
        with np.errstate(divide="ignore"):
            T = np.sqrt(1 + (2 * zeta * r) ** 2) / np.abs(1 - r**2 + 2j * zeta * r)
        np.testing.assert_allclose(s.transmissibility, T, rtol=1e-13, atol=0)
        np.testing.assert_allclose(s.force, 3.0 * T, rtol=1e-13, atol=0)
        np.testing.assert_allclose(s.crossings, [2.0 * np.sqrt(2)], rtol=1e-14)
        assert s.isolation_from == s.crossings[0]


def test_a_chain_carries_its_wall_springs_and_dashpots_forces():
    # wall - k1, c1 - m1 - k2, c2 - m2 - k3, c3 - wall: F_T = (k1 + i w c1) X1 + (k3 + i w c3) X2
    system = LinearSystem.chain([1.0, 2.0], [10.0, 5.0, 3.0], [0.1, 0.2, 0.3])
    w = np.linspace(0.1, 6.0, 50)
    X = frequency_response(system, [1.0, 0.5], w)
    expected = (10.0 + 0.1j * w) * X[:, 0] + (3.0 + 0.3j * w) * X[:, 1]
    np.testing.assert_allclose(transmitted_force(system, w, X), expected, rtol=1e-14)
    # statically the walls carry the whole load: K X = F summed over the masses
    s = support_force(system, [1.0, 0.5], np.array([0.0, 1e-3]))
    np.testing.assert_allclose(s.transmissibility, 1.0, rtol=1e-6)


def test_an_unbalance_grows_the_force_as_omega_squared_and_its_peak_moves_up():
    system = LinearSystem.single(1.0, 0.2, 1.0)  # zeta 0.1
    w = np.linspace(0.0, 3.0, 301)
    s = support_force(system, [0.01], w, force_power=2)
    plain = support_force(system, [0.01], w)
    np.testing.assert_allclose(s.force, plain.force * w**2, rtol=1e-14, atol=0)
    np.testing.assert_array_equal(s.transmissibility, plain.transmissibility)
    sw = sweep(system, [0.01], w, force_power=2)
    np.testing.assert_allclose(
        sw.amplitude[:, 0], 0.01 * w**2 / np.abs(1 - w**2 + 0.2j * w), rtol=1e-13, atol=0
    )
    (peak,) = sw.resonances
    np.testing.assert_allclose(peak.omega, 1 / np.sqrt(1 - 2 * 0.1**2), rtol=1e-7)


def test_matrix_systems_have_no_walls_and_bad_inputs_are_refused():
    M, K = np.eye(2), np.array([[2.0, -1.0], [-1.0, 2.0]])
    assert support_elements(LinearSystem(M, np.zeros((2, 2)), K)) is None
    with pytest.raises(ValueError, match="must be one DOF or a chain"):
        transmitted_force(LinearSystem(M, np.zeros((2, 2)), K), [1.0], np.ones((1, 2)))
    chain = LinearSystem.chain([1.0, 1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="`force` must have a non-zero sum"):
        support_force(chain, [1.0, -1.0], [1.0])
    with pytest.raises(ValueError, match="`force_power` must be 0 or 2"):
        sweep(chain, [1.0, 0.0], [1.0, 2.0, 3.0], force_power=1)
