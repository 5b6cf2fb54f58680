"""The ground's displacement of a base excitation, against closed forms."""

from __future__ import annotations

import numpy as np

from springmass.base_excitation import BaseExcitation
from springmass.loads import Table, TableRate
from springmass.system import HarmonicForce


def test_a_harmonic_ground_moves_by_minus_a_over_omega_squared():
    base = BaseExcitation(np.ones(2), HarmonicForce([3.0], 2.0, 0.4))
    t = np.linspace(0.0, 5.0, 11)
    np.testing.assert_allclose(
        base.displacement(t), -3.0 / 4.0 * np.cos(2.0 * t + 0.4), rtol=1e-13, atol=1e-15
    )


def test_a_constant_acceleration_moves_the_ground_from_rest():
    base = BaseExcitation(np.ones(1), HarmonicForce([2.0], 0.0, np.pi / 3))
    t = np.array([0.0, 1.0, 3.0])
    np.testing.assert_allclose(base.displacement(t), 0.5 * 2.0 * 0.5 * t**2, rtol=1e-13)


def test_a_table_is_integrated_twice_exactly_and_coasts_after_its_end():
    # a = c t on [0, 2] (linear: the table is exact), zero from t = 2 on
    c = 1.5
    time = np.linspace(0.0, 2.0, 5)
    base = BaseExcitation(np.ones(1), Table(time, c * time))
    t = np.array([0.0, 0.3, 0.5, 1.7, 2.0, 3.5])
    inside = c * t**3 / 6
    after = c * 8 / 6 + c * 4 / 2 * (t - 2.0)  # y(2) + v(2) (t - 2)
    np.testing.assert_allclose(
        base.displacement(t), np.where(t < 2.0, inside, after), rtol=1e-12, atol=1e-15
    )


def test_a_table_that_starts_later_leaves_the_ground_at_rest_until_then():
    base = BaseExcitation(np.ones(1), Table([1.0, 2.0], [4.0, 4.0]))
    t = np.array([0.0, 0.5, 1.0, 1.5, 2.0])
    expected = np.where(t < 1.0, 0.0, 2.0 * (t - 1.0) ** 2)
    np.testing.assert_allclose(base.displacement(t), expected, rtol=1e-12, atol=1e-15)


def test_a_displacement_record_is_the_ground_motion_itself():
    record = Table([0.5, 1.0, 1.5], [0.0, 0.02, 0.01])
    base = BaseExcitation(np.ones(1), TableRate(record, 2, held=True))
    t = np.array([0.0, 0.5, 0.75, 1.25, 2.0])
    np.testing.assert_allclose(base.displacement(t), [0, 0, 0.01, 0.015, 0.01], rtol=1e-12)


def test_a_velocity_record_is_integrated_once_exactly():
    # v = 2 m/s on [1, 3), 0 outside: y = 2 (t - 1) there, 4 m after
    base = BaseExcitation(np.ones(1), TableRate(Table([1.0, 3.0], [2.0, 2.0]), 1))
    t = np.array([0.0, 1.0, 2.5, 3.0, 5.0])
    np.testing.assert_allclose(base.displacement(t), [0, 0, 3, 4, 4], rtol=1e-12, atol=1e-15)
    held = BaseExcitation(np.ones(1), TableRate(Table([0.0, 1.0], [0.0, 1.0]), 1, held=True))
    t = np.array([0.5, 1.0, 2.0])  # v = t on [0, 1], then held at 1 m/s
    np.testing.assert_allclose(held.displacement(t), [0.125, 0.5, 1.5], rtol=1e-12)
