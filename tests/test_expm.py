"""The matrix exponential against closed forms and against scipy.linalg.expm."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from springmass.integrators.expm import PADE_13, balancing_exponents, expm


def _relative(a, b) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


def test_pade_coefficients_are_higham_2005s():
    # the b_j of Higham (2005) and of MATLAB's expm, divided by b_0: the same ratios
    b = [
        64764752532480000,
        32382376266240000,
        7771770303897600,
        1187353796428800,
        129060195264000,
        10559470521600,
        670442572800,
        33522128640,
        1323241920,
        40840800,
        960960,
        16380,
        182,
        1,
    ]
    np.testing.assert_allclose(PADE_13 * b[0], b, rtol=1e-15)


def test_zero_and_empty():
    np.testing.assert_array_equal(expm(np.zeros((3, 3))), np.eye(3))
    assert expm(np.zeros((0, 0))).shape == (0, 0)
    assert expm(np.zeros((2, 0, 0))).shape == (2, 0, 0)


def test_nilpotent_is_a_finite_series():
    N = np.array([[0.0, 2.0, -3.0], [0.0, 0.0, 5.0], [0.0, 0.0, 0.0]])
    np.testing.assert_allclose(expm(N), np.eye(3) + N + N @ N / 2, rtol=0, atol=1e-15)


@pytest.mark.parametrize("lam,t", [(-0.5, 3.0), (0.0, 40.0), (-20.0, 0.7)])
def test_jordan_block(lam, t):
    """exp(t [[l, 1], [0, l]]) = e^{lt} [[1, t], [0, 1]]: critical damping's repeated root."""
    J = t * np.array([[lam, 1.0], [0.0, lam]])
    exact = np.exp(lam * t) * np.array([[1.0, t], [0.0, 1.0]])
    np.testing.assert_allclose(expm(J), exact, rtol=1e-13, atol=0)


@pytest.mark.parametrize("omega_n", [1.0, 1e3, 1e5])
@pytest.mark.parametrize("h", [1e-4, 1e-2, 1.0])
def test_stiff_undamped_oscillator_to_rounding_of_its_phase(omega_n, h):
    """exp(h [[0, 1], [-w^2, 0]]) = [[cos, sin / w], [-w sin, cos]] (wh rad of phase).

    ``A`` has a 1-norm ``w`` times its spectral radius; in the balanced coordinates
    ``(x, v / w)`` the error stays at the rounding of the phase ``w h``, which is what
    balancing buys (without it, 1e-4 at w = 1e5, h = 0.01).
    """
    A = h * np.array([[0.0, 1.0], [-(omega_n**2), 0.0]])
    theta = omega_n * h
    exact = np.array(
        [[np.cos(theta), np.sin(theta) / omega_n], [-omega_n * np.sin(theta), np.cos(theta)]]
    )
    scale = np.diag([1.0, omega_n])
    error = np.abs(np.linalg.solve(scale, expm(A) - exact) @ scale).max()
    assert error <= 50 * np.finfo(float).eps * max(theta, 1.0)


def test_matches_scipy_on_random_matrices():
    rng = np.random.default_rng(7)
    worst = 0.0
    for d in (1, 2, 3, 4, 6, 10):
        for scale in 10.0 ** np.arange(-8, 3):
            A = scale * rng.standard_normal((d, d))
            worst = max(worst, _relative(expm(A), scipy.linalg.expm(A)))
    assert worst <= 1e-12


def test_matches_scipy_on_augmented_generators():
    """``[[A, B F], [0, W]]`` of damped and undamped, forced systems, as the exact engine builds."""
    for omega_n, zeta, ratio in [
        (1.0, 0.1, 0.9),
        (1.0, 0.0, 1.0),
        (30.0, 1.0, 2.0),
        (1.0, 1.5, 0.3),
    ]:
        w = ratio * omega_n
        G = np.array(
            [
                [0.0, 1.0, 0.0, 0.0],
                [-(omega_n**2), -2 * zeta * omega_n, 1.0, 0.0],
                [0.0, 0.0, 0.0, -w],
                [0.0, 0.0, w, 0.0],
            ]
        )
        for t in (0.01, 1.0, 30.0):
            assert _relative(expm(t * G), scipy.linalg.expm(t * G)) <= 1e-11


@pytest.mark.parametrize("chunk", [2**22, 32])  # all five at once; two at a time
def test_a_stack_is_each_matrix_on_its_own(chunk, monkeypatch):
    import springmass.integrators.expm as module

    monkeypatch.setattr(module, "CHUNK_ELEMENTS", chunk)
    rng = np.random.default_rng(3)
    stack = rng.standard_normal((5, 4, 4)) * np.array([1e-3, 0.1, 1.0, 5.0, 40.0])[:, None, None]
    together = expm(stack)
    for A, E in zip(stack, together):
        np.testing.assert_allclose(E, expm(A), rtol=1e-14, atol=0)
    assert expm(stack.reshape(5, 1, 4, 4)).shape == (5, 1, 4, 4)


def test_inverse_and_semigroup():
    A = np.array([[0.0, 1.0], [-4.0, -0.4]]) * 3.0
    np.testing.assert_allclose(expm(A) @ expm(-A), np.eye(2), atol=1e-13)
    np.testing.assert_allclose(expm(A) @ expm(A), expm(2 * A), rtol=1e-13)


def test_balancing_equalises_an_oscillator_in_powers_of_two():
    A = np.array([[[0.0, 1.0], [-(2.0**20), 0.0]]])  # w = 2^10
    e = balancing_exponents(A)
    B = np.ldexp(A, e[:, None, :] - e[:, :, None])
    np.testing.assert_array_equal(np.abs(B[0]), [[0.0, 2.0**10], [2.0**10, 0.0]])


@pytest.mark.parametrize(
    "bad,match",
    [(np.ones(3), "square"), (np.ones((2, 3)), "square"), (np.array([[np.nan]]), "finite")],
)
def test_bad_input_names_the_argument(bad, match):
    with pytest.raises(ValueError, match=match):
        expm(bad)
