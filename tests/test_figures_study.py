"""Family figures of parameter studies in springmass.output.figures: one curve per member,
a legend titled by the varied fields, masked infinite amplitudes, DOF panels, PNG bytes."""

from __future__ import annotations

import io
import warnings

import numpy as np
import pytest
from matplotlib.figure import Figure

from springmass.frequency import sweep
from springmass.output import figures as plots
from springmass.output.figures import study as study_plots
from springmass.output.figures import style as style_plots
from springmass.output.figures import sweep as sweep_plots
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
ZETAS = [0.0, 0.1, 0.3, 0.707, 1.0]
VARIED = "system.damping_ratio"
TWO_DOF = dict(M=[[2.0, 0.0], [0.0, 3.0]], K=np.array([[2.0, -1.0], [-1.0, 1.0]]))

pytestmark = pytest.mark.filterwarnings("error")


def sdof(zeta: float, stiffness: float = 1.0) -> LinearSystem:
    """Unit mass, damping ratio ``zeta``: ``c = 2 zeta sqrt(k m)``."""
    return LinearSystem.single(1.0, 2.0 * zeta * np.sqrt(stiffness), stiffness)


def two_dof(scale: float) -> LinearSystem:
    """The 2-DOF chain with stiffness-proportional damping ``C = scale K``."""
    return LinearSystem(TWO_DOF["M"], scale * TWO_DOF["K"], TWO_DOF["K"])


@pytest.fixture(scope="module")
def omega() -> np.ndarray:
    """0.01 to 3 rad/s with omega = 1 exactly on the grid: the undamped member is inf there."""
    return np.union1d(np.linspace(0.01, 3.0, 300), [1.0])


@pytest.fixture(scope="module")
def damping_sweeps(omega):
    return [(f"damping_ratio = {z}", sweep(sdof(z), [1.0], omega, reference=1.0)) for z in ZETAS]


@pytest.fixture(scope="module")
def two_dof_sweeps():
    omega = np.linspace(0.05, 2.0, 300)
    return [
        (f"damping_scale = {c}", sweep(two_dof(c), [2.0, 1.0], omega)) for c in (0.0, 0.05, 0.3)
    ]


@pytest.fixture(scope="module")
def damping_runs():
    return [
        (
            f"damping_ratio = {z}",
            integrate(sdof(z), HarmonicForce([1.0], 0.9), [[0.0]], [[0.0]], 30.0, 0.05, "rk4"),
        )
        for z in ZETAS
    ]


def render(fig: Figure) -> bytes:
    """The PNG of ``fig``, saved through a file object with every warning an error."""
    buffer = io.BytesIO()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        plots.save_figure(fig, buffer)
    return buffer.getvalue()


def build(function, members, title: str = "Damping study") -> Figure:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return function(members, title, VARIED)


def subtitle(fig: Figure) -> str:
    return " ".join(t.get_text() for t in fig.texts)


def legend(fig: Figure):
    (found,) = [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    return found


def member_curves(ax) -> list:
    """The solid data lines of ``ax`` (not markers, not the ratio-1 guide): one per member."""
    return [
        line
        for line in ax.get_lines()
        if np.size(line.get_xdata()) > 2 and line.get_linestyle() == "-"
    ]


def check_frame(fig: Figure, members, xlabel_unit: str, ylabel_unit: str) -> None:
    """Title, units on the axes, one legend entry per member under the varied fields."""
    assert fig.get_suptitle() == "Damping study"
    assert tuple(fig.get_size_inches() * fig.dpi) == (1600.0, 1000.0)
    for ax in fig.axes:
        assert ylabel_unit in ax.get_ylabel()
    assert xlabel_unit in fig.axes[-1].get_xlabel()
    box = legend(fig)
    assert box.get_title().get_text() == VARIED
    texts = [t.get_text() for t in box.get_texts()]
    assert texts[: len(members)] == [label for label, _ in members]


# --- amplitude -----------------------------------------------------------------------------


def test_amplitude_family_frame_and_log_axis(damping_sweeps):
    fig = build(plots.amplitude_family_figure, damping_sweeps)
    check_frame(fig, damping_sweeps, "[-]", "[m]")
    (ax,) = fig.axes
    assert ax.get_yscale() == "log"
    assert ax.get_xscale() == "linear"  # an evenly spaced grid: the classic linear ratio axis
    assert ax.get_xlabel() == style_plots.RATIO_LABEL
    assert ax.get_ylabel() == "amplitude $|X|$ [m]"
    assert "reference $\\omega_{ref}$ = 1 rad/s" in subtitle(fig)
    assert "5 members" in subtitle(fig)
    assert len(member_curves(ax)) == len(damping_sweeps)


def test_amplitude_family_colours_are_an_ordered_sequence(damping_sweeps):
    (ax,) = build(plots.amplitude_family_figure, damping_sweeps).axes
    colors = [tuple(line.get_color()) for line in member_curves(ax)]
    assert colors == [tuple(c) for c in style_plots.sequence_colors(len(damping_sweeps))]


def test_infinite_amplitude_runs_off_the_top_edge_to_its_marker(damping_sweeps):
    undamped = damping_sweeps[0][1]
    assert np.isinf(undamped.amplitude).sum() == 1  # omega = 1 exactly is on the grid
    fig = build(plots.amplitude_family_figure, damping_sweeps)
    (ax,) = fig.axes
    x, y = (np.asarray(d, dtype=float) for d in member_curves(ax)[0].get_data())
    lo, hi = ax.get_ylim()
    # the line runs off the top edge at the pole (through its triangle), finite elsewhere
    assert not np.isnan(y).any() and not np.isinf(y).any()
    assert np.all(y[x == 1.0] > hi) and np.all(y[x != 1.0] < hi)
    finite = undamped.amplitude[np.isfinite(undamped.amplitude)]
    assert lo < finite.min() and finite.max() < hi  # the limits come from finite values only
    pinned = [line for line in ax.get_lines() if line.get_marker() == "^"]
    assert len(pinned) == 1
    assert pinned[0].get_xdata()[0] == pytest.approx(1.0, abs=1e-12)
    assert r"$|X| = \infty$ (undamped): top edge" in [t.get_text() for t in legend(fig).get_texts()]
    assert render(fig).startswith(PNG_MAGIC)


def test_resonance_peaks_are_marked(damping_sweeps):
    """Small markers at each member's peaks: r = sqrt(1 - 2 zeta^2), |X| = 1/(2 zeta sqrt(1 -
    zeta^2)) for zeta = 0.1 and 0.3; zeta = 0.707 peaks just above r = 0, zeta = 1 has none."""
    (ax,) = build(plots.amplitude_family_figure, damping_sweeps).axes
    dots = [line for line in ax.get_lines() if line.get_marker() == "o"]
    assert len(dots) == sum(len(s.resonances) for _, s in damping_sweeps[1:])
    for zeta in (0.1, 0.3):
        ratio, amplitude = np.sqrt(1 - 2 * zeta**2), 1 / (2 * zeta * np.sqrt(1 - zeta**2))
        assert any(
            abs(d.get_xdata()[0] - ratio) < 1e-6
            and abs(d.get_ydata()[0] - amplitude) < 1e-6 * amplitude
            for d in dots
        )


def test_each_members_curve_passes_through_its_peak_marker():
    """Regression (Issue 9, item 14): on a coarse grid a member's refined peak (1/(2 zeta
    sqrt(1 - zeta^2)), far above every grid sample for zeta = 0.02) floated above its
    curve, pinned to the top edge as if infinite. The peak is now a point of the member's
    line, inside the axes."""
    omega = np.linspace(0.05, 3.0, 31)
    zetas = (0.02, 0.1)
    members = [(f"zeta = {z}", sweep(sdof(z), [1.0], omega, reference=1.0)) for z in zetas]
    (ax,) = build(plots.amplitude_family_figure, members).axes
    lo, hi = ax.get_ylim()
    assert not [line for line in ax.get_lines() if line.get_marker() == "^"]
    dots = {(d.get_xdata()[0], d.get_ydata()[0]) for d in ax.get_lines() if d.get_marker() == "o"}
    for line, (_, s), zeta in zip(member_curves(ax), members, zetas):
        (peak,) = s.resonances
        exact = 1 / (2 * zeta * np.sqrt(1 - zeta**2))
        np.testing.assert_allclose(peak.amplitude, exact, rtol=1e-9)
        assert (peak.ratio, peak.amplitude) in dots
        x, y = (np.asarray(d, dtype=float) for d in line.get_data())
        assert np.any((x == peak.ratio) & (y == peak.amplitude))
        assert np.nanmax(y) == peak.amplitude and lo < peak.amplitude < hi


def test_ratio_one_is_marked(damping_sweeps):
    fig = build(plots.amplitude_family_figure, damping_sweeps)
    (ax,) = fig.axes
    assert [line for line in ax.get_lines() if list(line.get_xdata()) == [1.0, 1.0]]
    assert r"ratio 1: $\omega = \omega_{ref}$" in [t.get_text() for t in legend(fig).get_texts()]


def test_different_references_are_said(omega):
    members = [
        (f"stiffness = {k}", sweep(sdof(0.1, k), [1.0], omega * np.sqrt(k))) for k in (0.5, 2.0)
    ]
    fig = build(plots.amplitude_family_figure, members)
    assert "each member's own reference" in fig.axes[0].get_xlabel()
    assert "[-]" in fig.axes[0].get_xlabel()
    assert "each member's own reference" in subtitle(fig)
    # each member against its own ratio: both peaks at sqrt(1 - 2 zeta^2)
    dots = [line.get_xdata()[0] for line in fig.axes[0].get_lines() if line.get_marker() == "o"]
    np.testing.assert_allclose(dots, np.sqrt(1 - 2 * 0.1**2), rtol=1e-6)


def test_log_spaced_grid_gives_a_log_ratio_axis():
    members = [
        (
            f"damping_ratio = {z}",
            sweep(sdof(z), [1.0], np.geomspace(0.01, 10.0, 200), reference=1.0),
        )
        for z in (0.1, 0.5)
    ]
    assert build(plots.amplitude_family_figure, members).axes[0].get_xscale() == "log"


def test_two_dof_members_give_two_panels(two_dof_sweeps):
    for function, unit in (
        (plots.amplitude_family_figure, "[m]"),
        (plots.phase_family_figure, "[deg]"),
    ):
        fig = build(function, two_dof_sweeps)
        assert len(fig.axes) == 2
        check_frame(fig, two_dof_sweeps, "[-]", unit)
        for j, ax in enumerate(fig.axes):
            assert f"_{{{j + 1}}}" in ax.get_ylabel()
            assert ax.get_title(loc="left") == f"DOF {j + 1}"
            assert len(member_curves(ax)) == len(two_dof_sweeps)
        assert fig.axes[0].get_xlabel() == ""  # the inner panel shares the lower one's axis


def test_many_dof_show_the_first_four_panels():
    chain = LinearSystem.chain(np.ones(6), np.ones(6), 0.05 * np.ones(6))
    members = [("c = 0.05", sweep(chain, np.eye(6)[0], np.linspace(0.05, 4.0, 200)))]
    fig = build(plots.amplitude_family_figure, members)
    assert len(fig.axes) == study_plots.MAX_FAMILY_PANELS == 4
    assert [ax.get_title(loc="left") for ax in fig.axes] == [f"DOF {j}" for j in range(1, 5)]
    assert "DOF 1 to 4 of 6 shown" in subtitle(fig)


# --- phase ---------------------------------------------------------------------------------


def test_phase_family_axis_and_breaks(damping_sweeps):
    fig = build(plots.phase_family_figure, damping_sweeps)
    check_frame(fig, damping_sweeps, "[-]", "[deg]")
    (ax,) = fig.axes
    lo, hi = ax.get_ylim()
    assert lo <= -180 and hi >= 180
    np.testing.assert_array_equal(ax.get_yticks(), np.arange(-180, 181, 45))
    curves = member_curves(ax)
    assert len(curves) == len(damping_sweeps)
    # undamped: 0 below, -180 (half a period behind) above, a gap at the infinite amplitude
    y = np.asarray(curves[0].get_ydata(), dtype=float)
    x = np.asarray(curves[0].get_xdata(), dtype=float)
    assert np.isnan(y).any()
    np.testing.assert_allclose(y[x < 0.999], 0.0, atol=1e-12)
    np.testing.assert_allclose(y[x > 1.001], -180.0, atol=1e-12)
    # damped: continuous from ~0 through -90 at ratio 1 towards -180, no jump drawn
    for line, zeta in zip(curves[1:], ZETAS[1:]):
        y = np.asarray(line.get_ydata(), dtype=float)
        assert not np.isnan(y).any(), zeta
        assert np.all(np.abs(np.diff(y)) <= sweep_plots.PHASE_JUMP)
        at_one = y[np.asarray(line.get_xdata()) == 1.0]
        np.testing.assert_allclose(at_one, -90.0, atol=1e-9)
    assert render(fig).startswith(PNG_MAGIC)


# --- displacement --------------------------------------------------------------------------


def test_displacement_family_frame_and_subtitle(damping_runs):
    damping_runs = damping_runs[1:]  # damped: amplitudes 0.57 to 4.05 m, within 10x
    assert not study_plots.small_multiples([ts for _, ts in damping_runs], 1)
    fig = build(plots.displacement_family_figure, damping_runs)
    check_frame(fig, damping_runs, "[s]", "[m]")
    (ax,) = fig.axes
    assert ax.get_xlabel() == "time t [s]"
    assert ax.get_ylabel() == "displacement x [m]"
    assert ax.get_xlim() == (0.0, 30.0)
    text = subtitle(fig)
    largest = max(ts.max_error for _, ts in damping_runs)
    assert "rk4, step 0.05 s" in text and f"{largest:.2e} m" in text
    curves = member_curves(ax)
    assert len(curves) == len(damping_runs)
    for line, (_, ts) in zip(curves, damping_runs):
        np.testing.assert_array_equal(line.get_ydata(), ts.x[0, :, 0])
    assert not [line for line in ax.get_lines() if line.get_linestyle() == "--"]


def test_amplitudes_more_than_10x_apart_give_one_panel_per_member(damping_runs):
    """The undamped member swells to 10.4 m, the critically damped one stays at 0.57 m: on
    one axis the latter is flat, so each member gets its own panel and scale."""
    runs = [ts for _, ts in damping_runs]
    assert study_plots.small_multiples(runs, 1)
    fig = build(plots.displacement_family_figure, damping_runs)
    check_frame(fig, damping_runs, "[s]", "[m]")
    assert len(fig.axes) == len(damping_runs)  # every panel holds a member, none empty
    for ax, (label, ts) in zip(fig.axes, damping_runs):
        assert ax.get_title(loc="left") == label
        (curve,) = member_curves(ax)
        np.testing.assert_array_equal(curve.get_ydata(), ts.x[0, :, 0])
        top = float(np.max(np.abs(ts.x[0])))
        assert ax.get_ylim()[1] < 1.3 * top  # its own scale
    # undamped, forced by a cosine from rest: its beat envelope is exact and drawn
    dotted = [line for line in fig.axes[0].get_lines() if line.get_linestyle() == ":"]
    assert len(dotted) == 2
    r = 0.9
    closed = 2 / abs(1 - r**2) * np.abs(np.sin((1 - r) * runs[0].t / 2))
    np.testing.assert_allclose(dotted[0].get_ydata(), closed, rtol=1e-12)
    assert not [ln for ax in fig.axes[1:] for ln in ax.get_lines() if ln.get_linestyle() == ":"]
    assert "differ by more than 10x" in subtitle(fig)


def test_the_spread_rule_at_its_bound():
    system = sdof(0.2)
    runs = [integrate(system, None, [[a]], [[0.0]], 5.0, 0.05, "exact") for a in (1.0, 10.0)]
    assert not study_plots.small_multiples(runs, 1)  # exactly 10x: one axis
    runs.append(integrate(system, None, [[10.001]], [[0.0]], 5.0, 0.05, "exact"))
    assert study_plots.small_multiples(runs, 1)  # more than 10x: panels
    rest = integrate(system, None, [[0.0]], [[0.0]], 5.0, 0.05, "exact")
    assert study_plots.small_multiples([runs[0], rest], 1)  # one member at rest


def test_many_members_in_small_multiples_are_spread_and_named():
    system = sdof(0.2)
    members = [
        (f"x0 = {a:g}", integrate(system, None, [[a]], [[0.0]], 5.0, 0.05, "exact"))
        for a in np.geomspace(1.0, 100.0, 11)
    ]
    fig = build(plots.displacement_family_figure, members)
    assert len(fig.axes) == study_plots.MAX_MEMBER_PANELS
    assert f"{study_plots.MAX_MEMBER_PANELS} of 11 members shown" in subtitle(fig)
    assert fig.axes[0].get_title(loc="left") == "x0 = 1"
    assert fig.axes[-1].get_title(loc="left") == "x0 = 100"


def test_exact_dashed_only_where_visibly_different():
    system = sdof(0.1)
    members = [
        (f"step = {h}", integrate(system, None, [[1.0]], [[0.0]], 20.0, h, method))
        for h, method in ((0.05, "rk4"), (0.2, "euler"))
    ]
    fig = build(plots.displacement_family_figure, members)
    (ax,) = fig.axes
    dashed = [line for line in ax.get_lines() if line.get_linestyle() == "--"]
    assert len(dashed) == 1  # euler's; rk4 coincides with the exact solution
    np.testing.assert_array_equal(dashed[0].get_ydata(), members[1][1].x_exact[0, :, 0])
    assert "exact (where visibly different)" in [t.get_text() for t in legend(fig).get_texts()]
    assert "rk4, step 0.05 s; euler, step 0.2 s" in subtitle(fig)


def test_displacement_family_of_two_dof_and_several_initial_states():
    members = [
        (
            f"damping_scale = {c}",
            integrate(
                two_dof(c),
                HarmonicForce([2.0, 1.0], 0.5),
                [[0.0, 0.0], [1.0, 0.0]],
                [[0.0, 0.0], [0.0, 0.0]],
                20.0,
                0.05,
                "rk4",
            ),
        )
        for c in (0.02, 0.3)
    ]
    fig = build(plots.displacement_family_figure, members)
    assert len(fig.axes) == 2
    for j, ax in enumerate(fig.axes):
        assert ax.get_ylabel() == f"displacement $x_{{{j + 1}}}$ [m]"
        for line, (_, ts) in zip(member_curves(ax), members):
            np.testing.assert_array_equal(line.get_ydata(), ts.x[0, :, j])
    assert "first initial state of each member" in subtitle(fig)


# --- files and errors ----------------------------------------------------------------------


@pytest.mark.parametrize("kind", ["amplitude", "phase", "displacement"])
def test_family_pngs_are_byte_identical(kind, damping_sweeps, damping_runs):
    function = getattr(plots, f"{kind}_family_figure")
    members = damping_runs if kind == "displacement" else damping_sweeps
    first, second = (render(build(function, members)) for _ in range(2))
    assert first.startswith(PNG_MAGIC)
    assert first == second


@pytest.mark.parametrize("kind", ["amplitude", "phase"])
def test_members_must_be_given_with_one_dof_count(kind, damping_sweeps, two_dof_sweeps):
    function = getattr(plots, f"{kind}_family_figure")
    with pytest.raises(ValueError, match="`members` must hold at least one"):
        function([], "t", VARIED)
    with pytest.raises(ValueError, match=r"same number of DOF; got \[1, 2\]"):
        function(damping_sweeps[:1] + two_dof_sweeps[:1], "t", VARIED)
