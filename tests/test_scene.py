"""The animation's drawing: which systems are chains, where blocks and links are."""

from __future__ import annotations

import numpy as np
import pytest

from springmass.damping import rayleigh_damping
from springmass.output import scene
from springmass.system import LinearSystem


def _layout(system: LinearSystem) -> scene.Layout:
    return scene.layout(system.M, system.C, system.K)


def test_a_chain_between_two_walls_has_every_spring_and_dashpot():
    lay = _layout(LinearSystem.chain([1.0, 2.0, 3.0], [10, 20, 30, 40], [1.0, 0.0, 2.0, 0.0]))
    assert lay.chain and lay.right_wall and lay.damping_drawn
    assert [(k.left, k.right) for k in lay.springs] == [(-1, 0), (0, 1), (1, 2), (2, 3)]
    np.testing.assert_allclose([k.value for k in lay.springs], [10, 20, 30, 40], rtol=1e-12)
    assert [(c.left, c.right, c.value) for c in lay.dampers] == [(-1, 0, 1.0), (1, 2, 2.0)]
    np.testing.assert_allclose(lay.rest, [[1, 0], [2, 0], [3, 0]])


def test_matrices_of_a_chain_are_drawn_as_one():
    # the shear building: ground - k - m1 - k - m2 - k - m3, free at the top
    k = 2.2e8
    K = np.array([[2 * k, -k, 0], [-k, 2 * k, -k], [0, -k, k]])
    lay = scene.layout(np.eye(3) * 2e5, np.zeros((3, 3)), K)
    assert lay.chain and not lay.right_wall
    assert [(s.left, s.right) for s in lay.springs] == [(-1, 0), (0, 1), (1, 2)]
    np.testing.assert_allclose([s.value for s in lay.springs], [k, k, k], rtol=1e-9)


def test_one_dof_is_a_block_on_a_spring_to_the_wall():
    lay = _layout(LinearSystem.single(2.0, 0.5, 8.0))
    assert lay.chain and not lay.right_wall
    assert lay.springs == (scene.Link(-1, 0, 8.0),)
    assert lay.dampers == (scene.Link(-1, 0, 0.5),)


@pytest.mark.parametrize(
    "K",
    [
        [[2, -1, -1], [-1, 2, -1], [-1, -1, 2.5]],  # couples the first and last masses
        [[2, -1, 0], [-1, 3, -1], [0, -1, 2]],  # an inner mass held to the ground
        [[2, 1], [1, 2]],  # a positive off-diagonal: no spring makes it
    ],
)
def test_other_systems_are_independent_blocks_without_springs(K):
    K = np.array(K, dtype=float)
    n = K.shape[0]
    lay = scene.layout(np.eye(n), np.zeros((n, n)), K)
    assert not lay.chain and lay.springs == () and lay.dampers == ()
    assert np.all(lay.rest[:, 0] == scene.PITCH) and np.all(np.diff(lay.rest[:, 1]) < 0)


def test_damping_that_is_not_a_chain_of_dashpots_is_not_drawn():
    system = LinearSystem.chain([1.0, 1.0, 1.0], [1.0, 1.0, 1.0])
    C = rayleigh_damping(system.M, system.K, 0.1, 0.0)  # alpha M: the inner mass's to ground
    lay = scene.layout(system.M, C, system.K)
    assert lay.chain and lay.dampers == () and not lay.damping_drawn


def test_blocks_follow_the_drawn_displacement_and_links_end_at_their_sides():
    lay = _layout(LinearSystem.chain([1.0, 1.0], [1.0, 1.0, 1.0]))
    centres = scene.block_centres(lay, np.array([0.1, -0.2]))
    np.testing.assert_allclose(centres, [[1.1, 0.0], [1.8, 0.0]])
    half = scene.BLOCK_WIDTH / 2
    ends = [scene.link_ends(lay, link, centres, ground=0.05) for link in lay.springs]
    np.testing.assert_allclose(
        ends, [(0.05, 1.1 - half), (1.1 + half, 1.8 - half), (1.8 + half, 3.05)]
    )


def test_a_spring_stretches_between_its_ends():
    for x0, x1 in ((0.0, 0.6), (0.0, 1.2)):
        xs, ys = scene.zigzag(x0, x1, 0.1, coils=4, width=0.05)
        assert (xs[0], xs[-1]) == (x0, x1) and ys[0] == ys[-1] == 0.1
        assert np.all(np.diff(xs) >= 0) and xs.size == 2 * 4 + 3
        np.testing.assert_allclose(np.max(np.abs(ys - 0.1)), 0.05)


def test_a_dashpot_keeps_its_rod_and_cylinder_and_moves_its_piston():
    rest = 0.6
    xs, _ = scene.dashpot(0.0, rest, 0.0, rest)
    shorter, _ = scene.dashpot(0.1, rest, 0.0, rest)
    assert np.nanmin(xs) == 0.0 and np.nanmax(xs) == rest
    np.testing.assert_allclose(np.nanmax(shorter[-2:]) - np.nanmax(xs[-2:]), 0.1)


def test_one_scale_unless_the_ground_moves_far_more():
    z = np.array([[0.01], [-0.02]])
    y = np.array([0.05, -0.1])
    s, g = scene.drawing_scales(z, y, z + y[:, None])
    assert s == g == pytest.approx(scene.TRAVEL / 0.12)
    y = np.array([0.5, -1.0])
    s, g = scene.drawing_scales(z, y, z + y[:, None])
    assert s == pytest.approx(scene.TRAVEL / 0.02) and g == pytest.approx(scene.TRAVEL / 1.0)
    assert scene.drawing_scale(np.zeros(3)) == 1.0
