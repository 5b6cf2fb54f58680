"""Single entries of a chain's response by continued fractions
(springmass.frequency.chain_entries) and the large-chain refinement that uses them."""

from __future__ import annotations

import tracemalloc
from types import SimpleNamespace

import numpy as np
import pytest
from test_frequency import exact_chain_response

from springmass.frequency import frequency_response, sweep
from springmass.frequency.antiresonances import ZERO_POLE_ULPS, _downhill, cancel_poles
from springmass.frequency.chain_entries import chain_entries, chain_response
from springmass.frequency.finders import REFINE_RTOL, brent_minimum, illinois_root
from springmass.frequency.modes import sweep_modes
from springmass.frequency.stiffness import DynamicStiffness
from springmass.frequency.tasks import Goal, MinimumTask
from springmass.system import LinearSystem


@pytest.mark.parametrize("n", [1, 2, 7, 30])
@pytest.mark.parametrize("right_wall", [True, False])
def test_entries_are_those_of_the_whole_solve(n, right_wall):
    """Every loaded mass, entries on both sides of it and on it, random frequencies (some at
    0): the pivoted solve of the assembled matrices, to 1e-12."""
    rng = np.random.default_rng(n + 10 * right_wall)
    springs = rng.uniform(1.0, 10.0, n + right_wall)
    dampers = rng.uniform(0.0, 0.1, n + right_wall)
    system = LinearSystem.chain(rng.uniform(0.5, 2.0, n), springs, dampers)
    omega = np.r_[0.0, rng.uniform(0.0, 5.0, 63)]
    dofs = rng.integers(0, n, omega.size)
    for load in range(n):
        force = np.zeros(n, dtype=complex)
        force[load] = 1.3 - 0.2j
        whole = frequency_response(system, force, omega)[np.arange(omega.size), dofs]
        got, ok = chain_entries(system.elements, load, force[load], omega, dofs)
        assert ok.all()
        np.testing.assert_allclose(got, whole, rtol=1e-12)


@pytest.mark.parametrize("seed", range(8))
def test_entries_of_stiff_soft_chains_are_exact_in_their_elements(seed):
    """Springs log-uniform over 1e-6..1e12 (a soft mount under stiff links, where forming
    ``k_i + k_{i+1} - omega^2 m_i`` rounds the soft spring away): each entry within 1e-9 of
    the exact rational solve of the chain's own elements, with no refinement."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 6))
    masses = 10.0 ** rng.uniform(-1, 1, n)
    springs = 10.0 ** rng.uniform(-6, 12, n + int(rng.integers(0, 2)))
    dampers = 2.0 * np.sqrt(springs) * 10.0 ** rng.uniform(-3, -1, springs.size)
    system = LinearSystem.chain(masses, springs, dampers)
    omega = np.sort(np.r_[0.0, sweep_modes(system, np.ones(n, complex)).omega * 1.01])
    load = int(rng.integers(0, n))
    force = np.zeros(n)
    force[load] = 1.0
    for w in omega:
        exact = exact_chain_response(masses, springs, dampers, force, w)
        got, ok = chain_entries(system.elements, load, 1.0, np.full(n, w), np.arange(n))
        assert ok.all()
        np.testing.assert_allclose(got, exact, rtol=1e-9)


def test_an_exact_zero_pivot_is_flagged_and_the_engine_solves_it_otherwise():
    """Undamped, a sub-chain at its natural frequency: ``s + R = 0`` exactly. The entry is
    flagged; the engine's entries fall back to the pivoted solve (a damped chain of 30
    masses whose dampers are zero but one, so that no mode is undamped)."""
    system = LinearSystem.chain([1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0])
    omega = np.array([1.0])  # the last mass alone on its right spring: -1 + 1 = 0
    _, ok = chain_entries(system.elements, 0, 1.0, omega, np.array([0]))
    assert not ok.all()
    n = 30
    springs, dampers = np.ones(n + 1), np.zeros(n + 1)
    dampers[0] = 0.05
    chain = LinearSystem.chain(np.ones(n), springs, dampers)
    force = np.zeros(n, dtype=complex)
    force[3] = 1.0
    engine = DynamicStiffness(chain, force, sweep_modes(chain, force))
    assert engine.by_fractions  # the modes say every mode is damped
    omega = np.r_[np.linspace(0.1, 1.9, 200), 1.0]  # 1.0: the right stretch's zero pivot
    dofs = np.arange(omega.size) % n
    whole = engine.solve(omega)[np.arange(omega.size), dofs]
    np.testing.assert_allclose(engine.entries(omega, dofs), whole, rtol=1e-9)


def test_a_chain_response_by_fractions_is_exact_entry_by_entry():
    """40 masses, non-proportional damping: every entry of the whole response within 1e-13
    (relative, entry by entry) of the exact rational solve of the chain's elements (the LU
    of its assembled matrices is 5e-13 off at the first frequency: a back-substitution is
    accurate only against the largest entry)."""
    rng = np.random.default_rng(5)
    springs = rng.uniform(50.0, 150.0, 41)
    dampers = 2e-4 * rng.uniform(0.0, 150.0, 41)
    chain = LinearSystem.chain(rng.uniform(0.5, 2.0, 40), springs, dampers)
    force = np.zeros(40)
    force[0] = 1.0
    omega = np.array([0.4, 1.3]) * sweep_modes(chain, force + 0j).lowest * 10.0
    x, ok = chain_response(chain.elements, 0, 1.0, omega)
    assert ok.all()
    el = chain.elements
    for w, got in zip(omega, x):
        exact = exact_chain_response(el.masses, el.springs, el.dampers, force, w)
        np.testing.assert_allclose(got, exact, rtol=1e-13)


@pytest.mark.parametrize(
    ("elements", "loads", "damped", "expected"),
    [
        (30, [0], True, True),
        (30, [0], False, False),  # undamped: poles, the pivoted solves say where
        (30, [0, 4], True, False),  # two loads
        (20, [0], True, False),  # small chains keep their solves, to the bit
    ],
)
def test_which_engines_use_fractions(elements, loads, damped, expected):
    springs = np.full(elements + 1, 100.0)
    system = LinearSystem.chain(np.ones(elements), springs, springs * 1e-3 * damped)
    force = np.zeros(elements, dtype=complex)
    force[loads] = 1.0
    assert DynamicStiffness(system, force).by_fractions is expected


def test_a_large_chain_sweep_is_that_of_its_matrices():
    """200 masses, proportional light damping, every mode inside the sweep: the fractions'
    peaks, Q and notches against the banded LAPACK solves of the same chain given as
    matrices (frequencies to the refinement's tolerance, amplitudes to rounding)."""
    n = 200
    rng = np.random.default_rng(3)
    springs = rng.uniform(0.9e4, 1.1e4, n + 1)
    chain = LinearSystem.chain(rng.uniform(0.9, 1.1, n), springs, springs * 1e-5)
    force = np.zeros(n)
    force[0] = 1.0
    omega = np.linspace(0.0, 230.0, 600)
    fast = sweep(chain, force, omega)
    dense = sweep(LinearSystem(chain.M, chain.C, chain.K), force, omega)
    assert len(fast.resonances) == len(dense.resonances) > 100
    assert len(fast.antiresonances) == len(dense.antiresonances) > 100
    for a, b in zip(fast.resonances, dense.resonances):
        assert a.omega == pytest.approx(b.omega, rel=4 * REFINE_RTOL)  # each within 2 tol
        assert a.amplitude == pytest.approx(b.amplitude, rel=1e-11)
        assert (a.q is None) == (b.q is None)
        assert a.q is None or a.q == pytest.approx(b.q, rel=1e-8)
    for a, b in zip(fast.antiresonances, dense.antiresonances):
        assert a.omega == pytest.approx(b.omega, rel=4 * REFINE_RTOL)  # each within 2 tol
        assert a.amplitude == pytest.approx(b.amplitude, rel=1e-9)


def test_brent_from_sampled_ends_finds_the_same_minimum_in_fewer_steps():
    """1 / |X|^2 of one lightly damped DOF, minimum at omega_n sqrt(1 - 2 zeta^2): both
    variants within the tolerance of it; starting from the sampled values (not evaluated
    again) and their parabola saves evaluations."""
    zeta = 1e-3
    peak = np.sqrt(1.0 - 2.0 * zeta**2)
    counts = []

    def inverse(omega, tasks=None):
        counts[-1] += omega.size
        return (1.0 - omega**2) ** 2 + (2.0 * zeta * omega) ** 2

    a, b, x = np.array([0.99]), np.array([1.02]), np.array([1.0])
    counts.append(0)
    sampled = (inverse(a), inverse(x), inverse(b))
    for known in (None, sampled):
        counts.append(0)
        found, _ = brent_minimum(inverse, a, b, x, known)
        assert found[0] == pytest.approx(peak, rel=2 * REFINE_RTOL)
    assert counts[2] < counts[1]  # counts[0]: the samples, which a sweep has already


@pytest.mark.parametrize("far", [1.003, 1.1])
def test_illinois_with_a_tolerance_closes_the_bracket(far):
    """The half-power function of one DOF (``Goal.HALF_POWER``, nearly linear) from its peak
    to ``far``: the estimate reaches rounding within a few steps, but the far end stays, and
    plain Illinois halves its way there (19 to 27 evaluations); with ``rtol`` the next
    estimate is moved across the root and the bracket closes (at most 8). Both agree."""
    zeta = 1e-3
    peak = np.sqrt(1.0 - 2.0 * zeta**2)
    top = 1.0 / ((1.0 - peak**2) ** 2 + (2.0 * zeta * peak) ** 2)  # |X|^2 at the peak
    counts = []

    def half_power(omega, tasks=None):
        counts[-1] += omega.size
        inverse = (1.0 - omega**2) ** 2 + (2.0 * zeta * omega) ** 2
        return np.sqrt(np.maximum(inverse - 1.0 / top, 0.0)) - np.sqrt(1.0 / top)

    found = []
    for rtol in (4.0 * np.finfo(float).eps, 1e-13):
        counts.append(0)
        found.append(illinois_root(half_power, [peak], [far], rtol)[0])
    assert found[1] == pytest.approx(found[0], rel=1e-13)
    assert counts[0] > 15 and counts[1] <= 8


def _walk(g, a, w_z, a_z, natural):
    """The notch walk one zero at a time, as written first (the reference)."""
    i = int(np.searchsorted(g, w_z))
    g, a = np.insert(g, i, w_z), np.insert(a, i, a_z)
    below, above = natural[natural < w_z], natural[natural > w_z]
    lo = below[-1] if below.size else -np.inf
    hi = above[0] if above.size else np.inf
    while True:
        if i > 0 and a[i - 1] < a[i]:
            i -= 1
        elif i + 1 < g.size and a[i + 1] < a[i]:
            i += 1
        else:
            break
    if 0 < i < g.size - 1 and lo < g[i - 1] and g[i + 1] < hi:
        return g[i - 1], g[i + 1], g[i], (a[i - 1], a[i], a[i + 1])
    return None


def test_the_vectorised_notch_walk_is_the_walk():
    """Random samples with ties, zeros on samples and off the sweep, barriers or none."""
    rng = np.random.default_rng(0)
    for _ in range(2000):
        g = np.sort(rng.choice(np.arange(100.0), int(rng.integers(1, 30)), replace=False))
        a = rng.integers(0, 6, g.size).astype(float)
        w_z = np.r_[rng.choice(g, int(rng.integers(0, 4))), rng.uniform(-5.0, 105.0, 4)]
        a_z = rng.integers(0, 6, w_z.size).astype(float)
        natural = np.sort(rng.uniform(0.0, 100.0, int(rng.integers(0, 4))))
        expected = [
            MinimumTask(1, *map(float, t[:3]), Goal.NOTCH, tuple(map(float, t[3])))
            for t in (_walk(g, a, w, z, natural) for w, z in zip(w_z, a_z))
            if t is not None
        ]
        assert _downhill(1, g, a, w_z, a_z, natural) == expected


def _cancel_by_table(zeros, modes, j):
    """cancel_poles with the zeros x poles table of distances, as written first."""
    lam, lam_p = np.asarray(zeros, dtype=float) ** 2, modes.omega**2
    biggest = max(modes.highest**2, float(lam.max(initial=0.0)))
    near = np.abs(lam[:, None] - lam_p[None, :]) <= ZERO_POLE_ULPS * np.finfo(float).eps * biggest
    excess = near.sum(axis=0) - modes.multiplicity
    cancelled = np.flatnonzero((excess > 0) & ~modes.participates[:, j])
    return [z for z, m in zip(zeros, near.any(axis=1)) if not m], [int(g) for g in cancelled]


def test_poles_and_zeros_are_paired_as_by_the_table_without_it():
    """Random poles (some double) and zeros on them, beside them (1e-14, 1e-13) and away:
    the same cancellations as the table. Regression: the table of a 10,000-DOF chain's
    zeros and poles was 1.7 GB (the largest allocation of its sweep); now a few MB."""
    rng = np.random.default_rng(1)
    for _ in range(2000):
        w = np.sort(rng.uniform(0.5, 2.0, int(rng.integers(1, 8))))
        if rng.random() < 0.3:
            w = np.sort(np.r_[w, w[:1]])
        near = w[rng.integers(0, w.size, 2)] * (1.0 + rng.choice([0.0, 1e-13, 1e-14, -1e-14], 2))
        zeros = sorted(np.r_[rng.choice(w, int(rng.integers(0, 4))), rng.uniform(0, 2, 3), near])
        modes = SimpleNamespace(
            omega=w,
            highest=w[-1],
            multiplicity=np.ones(w.size, dtype=int),
            participates=rng.random((w.size, 1)) < 0.5,
        )
        assert cancel_poles(zeros, modes, 0) == _cancel_by_table(zeros, modes, 0)
    n = 10_000
    poles = np.sqrt(np.arange(1.0, n + 1.0))
    modes = SimpleNamespace(
        omega=poles,
        highest=poles[-1],
        multiplicity=np.ones(n, dtype=int),
        participates=np.ones((n, 1), dtype=bool),
    )
    tracemalloc.start()
    zeros = np.r_[np.sqrt(np.arange(1.5, n + 1.0)), poles[:100]]  # between poles, on 100
    free, _ = cancel_poles(list(zeros), modes, 0)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert len(free) == n
    assert peak < 20 * 2**20


@pytest.mark.slow  # a traced sweep of 3,000 DOF: tracing slows numpy's small arrays
def test_a_large_chain_sweep_uses_memory_linear_in_dofs_times_points():
    """3,000 masses, 1,000 frequencies: the sweep's peak allocation stays within four times
    its response (n k complex). Regression: the zeros x poles table of the notch search
    (144 MB here, 1.7 GB at 10,000 DOF), the n x n mode shapes (72 MB) and the refined
    solves' temporaries (250 MB) had made it 310 MB."""
    n, k = 3000, 1000
    chain = LinearSystem.chain(np.ones(n), np.full(n + 1, 1e4), np.full(n + 1, 0.1))
    force = np.zeros(n)
    force[0] = 1.0
    tracemalloc.start()
    result = sweep(chain, force, np.linspace(0.0, 220.0, k))
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert len(result.resonances) > 1500
    assert peak < 4 * n * k * 16
