"""Mode-shape figures (springmass.output.figures.modes): every mode on pages of small
panels, walls drawn as fixed ends for chains, none for matrix systems."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.patches import Rectangle

from springmass.modal import modal_analysis
from springmass.output import figures as plots
from springmass.output import manifest
from springmass.output.figures import modes as mode_plots
from springmass.system import LinearSystem


def _shape_lines(ax) -> list:
    return [line for line in ax.get_lines() if line.get_marker() == "o"]


def _walls(ax) -> list:
    return [p for p in ax.patches if isinstance(p, Rectangle) and p.get_hatch()]


def test_every_mode_of_a_ten_mass_chain_on_one_page_with_both_walls():
    system = LinearSystem.chain(np.ones(10), np.full(11, 100.0))
    modes = modal_analysis(system)
    walls = mode_plots.walls_of(system)
    assert walls == (True, True)
    fig = plots.mode_shapes_figure(modes, "chain", walls)
    assert len(fig.axes) == 10  # every mode, no empty panel
    for i, ax in enumerate(fig.axes):
        (shape,) = _shape_lines(ax)
        np.testing.assert_allclose(shape.get_ydata(), modes.mode_shapes[:, i], rtol=1e-12)
        assert len(_walls(ax)) == 2
        # the line runs from each wall (shape 0) to its end mass
        ends = {(line.get_xdata()[0], line.get_ydata()[0]) for line in ax.get_lines()}
        assert (0, 0.0) in ends and (11, 0.0) in ends
        assert ax.get_ylabel().endswith("[kg$^{-1/2}$]")
    assert fig.axes[0].get_xlim()[0] < 0 < 11 < fig.axes[0].get_xlim()[1]
    notes = [ax.get_title(loc="left") for ax in fig.axes]
    assert notes[9].startswith("mode 10: ω = ")  # ten panels name their modes in notes


def test_a_chain_with_one_wall_draws_the_left_end_only():
    system = LinearSystem.chain([1.0, 2.0], [3.0, 1.0])  # wall - k1 - m1 - k2 - m2 (free)
    assert mode_plots.walls_of(system) == (True, False)
    fig = plots.mode_shapes_figure(modal_analysis(system), "c", mode_plots.walls_of(system))
    assert [len(_walls(ax)) for ax in fig.axes] == [1, 1]
    assert "a wall at the left end, the right end free" in " ".join(t.get_text() for t in fig.texts)
    assert fig.axes[0].get_xlim()[1] < 3


def test_one_dof_is_held_by_its_wall():
    assert mode_plots.walls_of(LinearSystem.single(1.0, 0.0, 4.0)) == (True, False)
    assert mode_plots.walls_of(LinearSystem.single(1.0, 0.0, 0.0)) == (False, False)
    system = LinearSystem.single(1.0, 0.1, 4.0)
    fig = plots.mode_shapes_figure(modal_analysis(system), "one", mode_plots.walls_of(system))
    assert len(_walls(fig.axes[0])) == 1


def test_a_matrix_system_has_no_walls_and_says_so():
    system = LinearSystem([[2, 0], [0, 3]], np.zeros((2, 2)), [[2, -1], [-1, 1]])
    assert mode_plots.walls_of(system) is None
    fig = plots.mode_shapes_figure(modal_analysis(system), "m", None)
    assert all(not _walls(ax) for ax in fig.axes)
    assert "no walls drawn" in " ".join(t.get_text() for t in fig.texts)


def test_many_modes_go_on_pages_up_to_a_bound():
    n = 50
    system = LinearSystem.chain(np.ones(n), np.ones(n + 1))
    modes = modal_analysis(system)
    assert mode_plots.mode_pages(n) == mode_plots.MAX_MODE_PAGES == 4
    assert [mode_plots.mode_pages(k) for k in (2, 12, 13, 24, 25)] == [1, 1, 2, 2, 3]
    drawn = []
    for page in range(1, 5):
        fig = plots.mode_shapes_figure(modes, "c", (True, True), page)
        assert len(fig.axes) == mode_plots.MODES_PER_PAGE
        drawn += [int(ax.get_title(loc="left").split(":")[0].split()[1]) for ax in fig.axes]
        subtitle = " ".join(t.get_text() for t in fig.texts)
        assert f"page {page} of 4" in subtitle and "the lowest 48 drawn" in subtitle
    assert drawn == list(range(1, 49))
    with pytest.raises(ValueError, match="`page` must be 1 to 4 for 50 modes; got 5"):
        plots.mode_shapes_figure(modes, "c", None, 5)


def test_the_pages_are_files_springmass_knows_it_writes():
    names = manifest.ANALYSIS_FILES["modes"]
    assert names[1] == "mode_shapes.png"
    pages = [f"mode_shapes_{p}.png" for p in range(2, mode_plots.MAX_MODE_PAGES + 1)]
    assert list(names[2:]) == pages
