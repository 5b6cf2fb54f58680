"""Figures of springmass.output.figures: labels with units, legends, dashed exact curves,
consistent DOF colours, robustness to infinite amplitudes and byte-identical PNGs."""

from __future__ import annotations

import io
import math
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.colors import to_rgb
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from springmass import frequency
from springmass.modal import modal_analysis
from springmass.output import figures as plots
from springmass.output.figures import labels as label_plots
from springmass.output.figures import style as style_plots
from springmass.output.figures import sweep as sweep_plots
from springmass.output.figures import time as time_plots
from springmass.simulation import integrate
from springmass.system import HarmonicForce, LinearSystem

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
PAPER_2DOF = dict(M=[[2, 0], [0, 3]], C=[[0.003, -0.001], [-0.001, 0.001]], K=[[2, -1], [-1, 1]])


@pytest.fixture(scope="module")
def runs():
    """Small time runs: 1-DOF free, 2-DOF forced, 1-DOF from four initial states, exact."""
    sdof = LinearSystem.single(1, 0.2, 1.01)
    return {
        "sdof": integrate(sdof, None, [[1.0]], [[0.0]], 20.0, 0.05, "rk4"),
        "2dof": integrate(
            LinearSystem(**PAPER_2DOF),
            HarmonicForce([2.0, 1.0], 0.5),
            [[0.0, 0.0]],
            [[0.0, 0.0]],
            40.0,
            0.05,
            "rk4",
        ),
        "states": integrate(
            sdof,
            None,
            [[1.0], [0.5], [-0.5], [0.0]],
            [[0.0], [1.0], [0.0], [-1.0]],
            20.0,
            0.05,
            "rk4",
        ),
        "exact": integrate(sdof, None, [[1.0]], [[0.0]], 20.0, 0.05, "exact"),
        "chain": integrate(
            LinearSystem.chain(np.ones(8), np.ones(9)),
            None,
            [np.linspace(1.0, 0.0, 8)],
            [np.zeros(8)],
            10.0,
            0.05,
            "rk4",
        ),
    }


def _point(**fields):
    return SimpleNamespace(**fields)


def analytic_sweep(system: LinearSystem, F, ratio: np.ndarray, reference: float):
    """A stand-in for ``FrequencySweep``: ``X = (K - w^2 M + i w C)^-1 F`` on the grid.

    Where ``K - w^2 M + i w C`` is singular (undamped, exactly at a natural frequency) the
    amplitude is ``inf``; peaks and dips of each DOF are the grid's local extrema.
    """
    omega = ratio * reference
    response = np.empty((ratio.size, system.n_dof), dtype=complex)
    for k, w in enumerate(omega):
        D = system.K - w * w * system.M + 1j * w * system.C
        singular = abs(np.linalg.det(D)) < 1e-12
        response[k] = np.inf if singular else np.linalg.solve(D, F)
    amplitude = np.abs(response)
    with np.errstate(invalid="ignore"):
        phase = np.where(np.isfinite(amplitude), np.degrees(np.angle(response)), 0.0)
    phase = np.where(phase >= 180.0, phase - 360.0, phase)  # -180: the limit of damping -> 0+
    unwrapped = np.full(phase.shape, np.nan)
    for j in range(system.n_dof):
        finite = np.isfinite(amplitude[:, j])
        unwrapped[finite, j] = np.unwrap(phase[finite, j], period=360.0)
    resonances, antiresonances = [], []
    for j in range(system.n_dof):
        a = amplitude[:, j]
        for k in range(1, ratio.size - 1):
            common = dict(dof=j + 1, omega=omega[k], ratio=ratio[k], amplitude=a[k])
            if not np.isfinite(a[k]) or a[k - 1] < a[k] > a[k + 1]:
                resonances.append(_point(bandwidth=None, q=None, **common))
            elif a[k - 1] > a[k] < a[k + 1]:
                antiresonances.append(_point(**common))
    return SimpleNamespace(
        omega=omega,
        ratio=ratio,
        reference=reference,
        response=response,
        amplitude=amplitude,
        phase=phase,
        phase_unwrapped=unwrapped,
        resonances=resonances,
        antiresonances=antiresonances,
    )


@pytest.fixture(scope="module")
def sweeps():
    damped = LinearSystem(**PAPER_2DOF)
    undamped = LinearSystem(PAPER_2DOF["M"], np.zeros((2, 2)), PAPER_2DOF["K"])
    w_damped = modal_analysis(damped).natural_frequencies
    w_undamped = modal_analysis(undamped).natural_frequencies
    on_natural = np.sort(np.concatenate([np.linspace(0.02, 3.0, 150), w_undamped / w_undamped[0]]))
    sdof = LinearSystem.single(1.0, 0.0, 1.0)
    return {
        "damped": (
            analytic_sweep(damped, [2.0, 1.0], np.linspace(0.05, 2.5, 300), w_damped[0]),
            w_damped,
        ),
        "undamped": (analytic_sweep(undamped, [2.0, 1.0], on_natural, w_undamped[0]), w_undamped),
        "sdof-undamped": (
            analytic_sweep(sdof, [1.0], np.linspace(0.0, 2.0, 201), 1.0),
            np.array([1.0]),
        ),
    }


def all_time_figures(runs):
    for name, ts in runs.items():
        for kind in ("displacement", "phase", "energy"):
            yield f"{name}-{kind}", getattr(plots, f"{kind}_figure")(ts, f"{name} {kind}")


def all_sweep_figures(sweeps):
    for name, (sweep, w) in sweeps.items():
        yield f"{name}-amplitude", plots.amplitude_figure(sweep, name, w, sweep.reference)
        yield f"{name}-phase", plots.phase_response_figure(sweep, name, w, sweep.reference)


def legend_texts(fig: Figure) -> list[str]:
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend()] + list(fig.legends)
    return [t.get_text() for legend in legends for t in legend.get_texts()]


def check_common(fig: Figure, title: str) -> None:
    """Title, units on every labelled axis, a legend, the fixed size."""
    assert isinstance(fig, Figure)
    assert fig.get_suptitle() == title
    assert legend_texts(fig), "figure has no legend"
    units = ("[s]", "[m]", "[m/s]", "[J]", "[-]", "[deg]", "[kg$^{-1/2}$]")
    for ax in fig.axes:
        for label in (ax.get_xlabel(), ax.get_ylabel()):
            assert not label or any(u in label for u in units), f"no unit in {label!r}"
        assert ax.get_ylabel(), "every panel names its y axis"
    assert any(ax.get_xlabel() for ax in fig.axes)
    assert tuple(fig.get_size_inches() * fig.dpi) == (1600.0, 1000.0)


def curves(ax, size: int, linestyle: str | None = None) -> list:
    """The lines of ``ax`` with ``size`` points (the data, not axhline/axvline guides)."""
    return [
        line
        for line in ax.get_lines()
        if np.size(line.get_xdata()) == size and linestyle in (None, line.get_linestyle())
    ]


def dashed_lines(fig: Figure) -> list:
    return [line for ax in fig.axes for line in ax.get_lines() if line.get_linestyle() == "--"]


# --- time figures --------------------------------------------------------------------------


def test_time_figures_have_title_units_legend_and_dashed_exact(runs):
    for name, fig in all_time_figures(runs):
        kind = name.split("-")[-1]
        check_common(fig, f"{name.rsplit('-', 1)[0]} {kind}")
        assert dashed_lines(fig), f"{name}: no dashed exact curve"
        assert "exact" in legend_texts(fig)


@pytest.mark.parametrize("kind", ["displacement", "phase"])
def test_numerical_solid_beside_exact_dashed_with_legend_names(runs, kind):
    fig = getattr(plots, f"{kind}_figure")(runs["sdof"], "t")
    (ax,) = fig.axes
    styles = [line.get_linestyle() for line in ax.get_lines()]
    assert "-" in styles and "--" in styles
    assert {"rk4", "exact"} <= set(legend_texts(fig))


def test_displacement_axis_labels_and_subtitle(runs):
    fig = plots.displacement_figure(runs["sdof"], "Underdamped")
    (ax,) = fig.axes
    assert ax.get_xlabel() == "time t [s]"
    assert ax.get_ylabel() == "displacement x [m]"
    subtitle = " ".join(t.get_text() for t in fig.texts)
    assert "rk4" in subtitle and "step 0.05 s" in subtitle
    assert f"{runs['sdof'].max_error:.2e} m" in subtitle


def test_displacement_envelope_of_free_underdamped_motion(runs):
    """The dotted envelope is +/- A exp(-zeta omega_n t), A from (x0, v0) = (1, 0)."""
    ts = runs["sdof"]
    (ax,) = plots.displacement_figure(ts, "t").axes
    dotted = [line for line in ax.get_lines() if line.get_linestyle() == ":"]
    assert len(dotted) == 2
    zeta, omega_n = ts.modes.damping_ratios[0], ts.modes.natural_frequencies[0]
    omega_d = ts.modes.damped_frequencies[0]
    A = np.hypot(1.0, zeta * omega_n / omega_d)
    expected = A * np.exp(-zeta * omega_n * ts.t)
    np.testing.assert_allclose(dotted[0].get_ydata(), expected, rtol=1e-12)
    np.testing.assert_allclose(dotted[1].get_ydata(), -expected, rtol=1e-12)
    # the envelope bounds the exact motion and touches it near each extremum
    assert np.all(np.abs(ts.x_exact[0, :, 0]) <= expected + 1e-12)


def test_no_envelope_for_forced_or_multi_dof_runs(runs):
    for name in ("2dof", "chain"):
        fig = plots.displacement_figure(runs[name], "t")
        assert not [
            line for ax in fig.axes for line in ax.get_lines() if line.get_linestyle() == ":"
        ]


def test_one_panel_per_dof_in_its_colour(runs):
    fig = plots.displacement_figure(runs["2dof"], "t")
    assert len(fig.axes) == 2
    for j, ax in enumerate(fig.axes):
        assert f"x{chr(0x2080 + j + 1)}" in ax.get_ylabel() and "[m]" in ax.get_ylabel()
        solid = curves(ax, runs["2dof"].t.size, "-")
        assert to_rgb(solid[0].get_color()) == to_rgb(plots.dof_color(j))


def test_many_dof_show_an_even_spread_of_panels(runs):
    fig = plots.displacement_figure(runs["chain"], "chain")
    assert len(fig.axes) == time_plots.MAX_PANELS
    assert "of 8" in " ".join(t.get_text() for t in fig.texts)
    assert sum(bool(ax.get_xlabel()) for ax in fig.axes) == 2  # bottom of each column


def test_several_initial_states_one_colour_each(runs):
    ts = runs["states"]
    fig = plots.displacement_figure(ts, "states")
    (ax,) = fig.axes
    solid = curves(ax, ts.t.size, "-")
    assert len(solid) == ts.n_initial
    assert len({to_rgb(line.get_color()) for line in solid}) == ts.n_initial
    texts = legend_texts(fig)
    assert sum("x₀" in t for t in texts) == ts.n_initial


def test_phase_portrait_marks_the_start(runs):
    ts = runs["states"]
    (ax,) = plots.phase_figure(ts, "t").axes
    assert ax.get_xlabel() == "displacement x [m]" and ax.get_ylabel() == "velocity v [m/s]"
    starts = [line for line in ax.get_lines() if line.get_marker() == "o"]
    got = sorted((float(line.get_xdata()[0]), float(line.get_ydata()[0])) for line in starts)
    assert got == sorted(zip(ts.x[:, 0, 0], ts.v[:, 0, 0]))


def test_energy_figure_panels(runs):
    fig = plots.energy_figure(runs["sdof"], "t")
    energy_ax, error_ax = fig.axes
    assert energy_ax.get_ylabel() == "mechanical energy E [J]"
    assert "[-]" in error_ax.get_ylabel()
    assert energy_ax.get_ylim()[0] == 0.0
    assert len(plots.energy_figure(runs["exact"], "t").axes) == 1  # no error to show


def test_energy_drift_of_undamped_rk4_on_log_scale():
    """RK4 loses energy on an undamped oscillator: one sign, so a log scale of |drift|."""
    ts = integrate(LinearSystem.single(1, 0, 1), None, [[1.0]], [[0.0]], 50.0, 0.5, "rk4")
    _, error_ax = plots.energy_figure(ts, "t").axes
    assert error_ax.get_yscale() == "log"
    assert "loses" in error_ax.get_title(loc="left")


def test_exact_integrator_draws_only_the_dashed_solution(runs):
    (ax,) = plots.displacement_figure(runs["exact"], "t").axes
    styles = {line.get_linestyle() for line in curves(ax, runs["exact"].t.size)}
    assert styles == {"--", ":"}


# --- sweeps and modes ----------------------------------------------------------------------


def test_sweep_figures_have_title_units_legend(sweeps):
    for name, fig in all_sweep_figures(sweeps):
        check_common(fig, name.rsplit("-", 1)[0])


def test_amplitude_figure_axes_and_dof_colours(sweeps):
    sweep, w = sweeps["damped"]
    fig = plots.amplitude_figure(sweep, "t", w, sweep.reference)
    (ax,) = fig.axes
    assert ax.get_yscale() == "log"
    assert ax.get_ylabel() == "amplitude |X| [m]"
    assert "frequency ratio" in ax.get_xlabel() and "omega_{ref}" in ax.get_xlabel()
    drawn = list(dof_lines(ax).values())  # grid points and refined extrema
    assert [to_rgb(c.get_color()) for c in drawn] == [to_rgb(plots.dof_color(j)) for j in range(2)]
    # natural frequencies inside the sweep are dotted vertical lines at omega_i / reference
    verticals = [line.get_xdata()[0] for line in ax.get_lines() if line.get_linestyle() == ":"]
    inside = (w / sweep.reference)[(w / sweep.reference) <= sweep.ratio[-1]]
    np.testing.assert_allclose(verticals, inside, rtol=1e-12)
    labels = [t.get_text() for t in ax.texts]
    assert any("|X₁| = " in t and " m" in t for t in labels)  # resonance label, amplitude
    assert {"resonance (ratio, |X|)", "antiresonance (ratio, |X|)"} <= set(legend_texts(fig))


@pytest.mark.parametrize("name", ["undamped", "sdof-undamped"])
def test_infinite_amplitudes_do_not_break_the_plot(sweeps, name):
    sweep, w = sweeps[name]
    assert np.isinf(sweep.amplitude).any()
    fig = plots.amplitude_figure(sweep, name, w, sweep.reference)
    (ax,) = fig.axes
    lo, hi = ax.get_ylim()
    assert np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi
    assert any("= ∞" in t.get_text() for t in ax.texts)
    plots.save_figure(fig, io.BytesIO())  # renders without error
    plots.save_figure(plots.phase_response_figure(sweep, name, w, sweep.reference), io.BytesIO())


def test_amplitude_figure_without_natural_frequencies_or_extrema():
    ratio = np.linspace(0.1, 0.5, 20)
    amplitude = 1.0 / np.abs(1.0 - ratio**2)[:, None]
    sweep = SimpleNamespace(
        ratio=ratio,
        reference=1.0,
        amplitude=amplitude,
        phase=np.zeros_like(amplitude),
        phase_unwrapped=np.zeros_like(amplitude),
        resonances=[],
        antiresonances=[],
    )
    for fig in (plots.amplitude_figure(sweep, "t"), plots.phase_response_figure(sweep, "t")):
        check_common(fig, "t")


def test_phase_response_ticks_and_wraps(sweeps):
    sweep, w = sweeps["damped"]
    (ax,) = plots.phase_response_figure(sweep, "t", w, sweep.reference).axes
    lowest = np.nanmin(sweep.phase_unwrapped)
    assert lowest < -180  # the phase of two modes runs on past -180
    ticks = ax.get_yticks()
    np.testing.assert_array_equal(np.diff(ticks), 90.0)
    assert ticks[0] <= lowest and ticks[-1] >= 180
    assert ax.get_ylabel() == r"phase $\varphi$ [deg]"
    for line in ax.get_lines():
        y = np.asarray(line.get_ydata(), dtype=float)
        if y.size > 2:  # no stroke across a wrap from -180 to 180
            finite = np.abs(np.diff(y))
            assert np.all(finite[np.isfinite(finite)] <= sweep_plots.PHASE_JUMP)


def dof_lines(ax) -> dict[str, Line2D]:
    """The drawn curve of each DOF, by its label."""
    return {line.get_label(): line for line in ax.get_lines() if line.get_label().startswith("DOF")}


def test_phase_is_drawn_continuous_through_minus_180():
    """Regression: the wrapped phase was drawn, broken where it jumps from -180 to +180
    (the paper's DOF 2 at ratio 1.89). The line drawn is now the unwrapped phase: it
    passes -180 without a gap and no neighbours differ by more than 180 degrees."""
    system = LinearSystem(**PAPER_2DOF)
    sw = frequency.sweep(system, [2.0, 1.0], np.linspace(0.05, 2.0, 400))
    assert np.any(np.abs(np.diff(sw.phase[:, 1])) > 300)  # the wrapped phase does jump
    (ax,) = plots.phase_response_figure(sw, "t").axes
    y = np.asarray(dof_lines(ax)["DOF 2"].get_ydata(), dtype=float)
    assert not np.isnan(y).any() and y.min() < -200
    assert np.all(np.abs(np.diff(y)) <= 180.0)
    np.testing.assert_allclose(np.mod(y - sw.phase[:, 1] + 180.0, 360.0) - 180.0, 0.0, atol=1e-9)


def test_undamped_phase_above_resonance_is_drawn_at_minus_180():
    """Regression: an undamped 1-DOF above resonance (X real, negative) was drawn at +180;
    the limit of damping -> 0+ is -180, the lag that every damped curve approaches."""
    system = LinearSystem.single(1.0, 0.0, 1.0)
    sw = frequency.sweep(system, [1.0], np.linspace(0.1, 3.0, 300), reference=1.0)
    above = sw.ratio > 1.0
    np.testing.assert_array_equal(sw.phase[above, 0], -180.0)
    np.testing.assert_array_equal(sw.phase[~above, 0], 0.0)
    (ax,) = plots.phase_response_figure(sw, "t").axes
    line = dof_lines(ax)["DOF 1"]
    x, y = (np.asarray(d, dtype=float) for d in line.get_data())
    np.testing.assert_array_equal(y[x > 1.0], -180.0)
    np.testing.assert_array_equal(y[x < 1.0], 0.0)


def test_mode_shapes_figure():
    modes = modal_analysis(LinearSystem(**PAPER_2DOF))
    fig = plots.mode_shapes_figure(modes, "modes")
    check_common(fig, "modes")
    texts = legend_texts(fig)
    assert len(texts) == 2
    assert texts[0].startswith("mode 1: ω = 0.3737 rad/s")
    assert "ζ = " in texts[0]
    for i, ax in enumerate(fig.axes):
        (shape,) = [line for line in ax.get_lines() if line.get_marker() == "o"]
        np.testing.assert_allclose(shape.get_ydata(), modes.mode_shapes[:, i], rtol=1e-12)
    assert "non-proportional" in " ".join(t.get_text() for t in fig.texts)


def test_mode_shapes_of_one_dof():
    check_common(plots.mode_shapes_figure(modal_analysis(LinearSystem.single(1, 0, 4)), "m"), "m")


# --- files ---------------------------------------------------------------------------------


def test_save_figure_png_is_byte_identical(tmp_path, runs, sweeps):
    sweep, w = sweeps["damped"]
    builders = {
        "displacement": lambda: plots.displacement_figure(runs["2dof"], "t"),
        "amplitude": lambda: plots.amplitude_figure(sweep, "t", w, sweep.reference),
    }
    for name, build in builders.items():
        first, second = tmp_path / f"{name}1.png", tmp_path / f"{name}2.png"
        plots.save_figure(build(), first)
        plots.save_figure(build(), str(second))
        data = first.read_bytes()
        assert data.startswith(PNG_MAGIC)
        assert data == second.read_bytes()
        buffer = io.BytesIO()
        plots.save_figure(build(), buffer)  # a binary file object, as for atomic writes
        assert buffer.getvalue() == data
    assert b"Software" not in data and b"matplotlib" not in data.lower()


def test_png_size_is_fixed(runs):
    buffer = io.BytesIO()
    plots.save_figure(plots.phase_figure(runs["sdof"], "t"), buffer)
    width, height = np.frombuffer(buffer.getvalue()[16:24], dtype=">u4")
    assert (width, height) == (1600, 1000)


def test_dof_colors_are_distinct_and_stable():
    colors = [plots.dof_color(j) for j in range(10)]
    assert len(set(colors)) == 10
    assert plots.dof_color(10) == plots.dof_color(0)


def test_plots_use_no_pyplot():
    code = (
        "import sys; import springmass.output.figures as p; "
        "from springmass.system import LinearSystem; from springmass.simulation import "
        "integrate; p.displacement_figure(integrate(LinearSystem.single(1, 0.2, 1), None, "
        "[[1.0]], [[0.0]], 1.0, 0.1, 'rk4'), 't'); "
        "assert 'matplotlib.pyplot' not in sys.modules"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def _inside(fig, artist) -> bool:
    box = artist.get_window_extent(fig.canvas.get_renderer())
    return 0 <= box.x0 and box.x1 <= fig.bbox.width


@pytest.mark.parametrize(
    "build", [plots.displacement_figure, plots.phase_figure, plots.energy_figure]
)
def test_titles_are_literal_and_never_cut_off(runs, build):
    """Regression: a ``$`` in the scenario title was parsed as mathtext (a traceback for an
    unbalanced pair, garbled text for a balanced one), and a title or subtitle wider than
    the figure was cut off on both sides."""
    title = "Budget damper: from $10 to $20, and $\\frac{ too"
    fig = build(runs["2dof"], title)
    plots.save_figure(fig, io.BytesIO())  # renders without error
    assert fig._suptitle.get_text() == title and _inside(fig, fig._suptitle)
    long = " ".join(["a long title that explains everything the figure shows"] * 4)
    fig = build(runs["2dof"], long)
    plots.save_figure(fig, io.BytesIO())
    assert fig._suptitle.get_text().replace("\n", " ") == long
    assert fig._suptitle.get_text().count("\n") >= 2
    texts = [fig._suptitle, *fig.texts]
    assert all(_inside(fig, t) for t in texts)
    top_of_axes = max(ax.get_position().y1 for ax in fig.axes) * fig.bbox.height
    lowest_text = min(t.get_window_extent(fig.canvas.get_renderer()).y0 for t in texts)
    assert top_of_axes < lowest_text  # the band grew: the panels start below the text


def test_a_dense_sweep_keeps_its_labels_few_short_and_apart():
    """Regression: chain-10's sweep (100 peaks, 90 notches) grouped 40 |X_j| lines into one
    label, and constrained layout shrank the axes to a sliver to make room for them."""
    from springmass.frequency import ratio_grid, sweep

    system = LinearSystem.chain(np.ones(10), np.full(11, 100.0), np.full(11, 0.05))
    force = np.zeros(10)
    force[0] = 1.0
    w1 = modal_analysis(system).natural_frequencies[0]
    sw = sweep(system, force, ratio_grid(0.1, 8.0, 3000, "log") * w1)
    fig = plots.amplitude_figure(sw, "chain", modal_analysis(system).natural_frequencies, w1)
    plots.save_figure(fig, io.BytesIO())
    ax = fig.axes[0]
    labels = [t for t in ax.texts if t.get_text().startswith("ratio")]
    assert 0 < len(labels) <= 2 * label_plots.MAX_LABELLED_GROUPS
    assert all(t.get_text().count("\n") <= label_plots.MAX_LABEL_LINES + 1 for t in labels)
    for kind in (sw.resonances, sw.antiresonances):  # peak labels, notch labels: apart
        at = {p.ratio for p in kind}
        xs = sorted(label_plots._x_fraction(ax, t.xy[0]) for t in labels if t.xy[0] in at)
        assert len(xs) > 1 and np.all(np.diff(xs) >= label_plots.LABEL_SPACING - 1e-9)
    assert "summary.json lists every one" in ax.get_title(loc="left")
    assert ax.get_position().width > 0.6  # the axes keep most of the figure


def markers(ax) -> list[Line2D]:
    """The peak and notch markers: lines of one point, no line style."""
    return [
        line
        for line in ax.get_lines()
        if line.get_linestyle() == "None" and len(line.get_xdata()) == 1
    ]


@pytest.mark.parametrize("points", [50, 2000])
def test_the_amplitude_curve_passes_through_every_marker(points):
    """Regression (Issue 9, item 14): with 2,000 points the paper's first-mode marker sat at
    6.8e3 m over a curve peaking near 3.9e3 m; with 50 points the damped peak was drawn as
    the 'infinite (undamped)' triangle on the top edge and the finite notches (1.4e-3 m) on
    the bottom edge like exact zeros. Each refined peak and notch is now a point of its
    DOF's line, inside the axes, drawn where it is (data coordinates, not an edge)."""
    system = LinearSystem(**PAPER_2DOF)
    reference = modal_analysis(system).natural_frequencies[0]
    sw = frequency.sweep(system, [2.0, 1.0], reference * np.linspace(0.05, 4.0, points))
    (ax,) = plots.amplitude_figure(sw, "t").axes
    lines = dof_lines(ax)
    lo, hi = ax.get_ylim()
    extrema = [*sw.resonances, *sw.antiresonances]
    assert len(sw.antiresonances) == 2 and all(np.isfinite(p.amplitude) for p in extrema)
    for p in extrema:
        x, y = (np.asarray(d, dtype=float) for d in lines[f"DOF {p.dof}"].get_data())
        assert np.any((x == p.ratio) & (y == p.amplitude)), p
        assert lo < p.amplitude < hi
    for p in sw.resonances:  # the curve's highest point near a peak is the peak
        x, y = (np.asarray(d, dtype=float) for d in lines[f"DOF {p.dof}"].get_data())
        near = np.abs(x - p.ratio) < 0.02
        assert np.nanmax(y[near]) == p.amplitude
    drawn = markers(ax)
    assert len(drawn) == len(extrema)
    for line in drawn:
        assert line.get_transform() == ax.transData  # not pinned to an edge
        x, y = line.get_xdata()[0], line.get_ydata()[0]
        assert any(p.ratio == x and p.amplitude == y for p in extrema)


def test_only_true_poles_and_zeros_are_drawn_on_an_edge():
    """Undamped: the poles (inf) are triangles on the top edge and the zeros (amplitude 0)
    on the bottom edge, nothing else is, and the curves run off the edges through them."""
    system = LinearSystem(PAPER_2DOF["M"], np.zeros((2, 2)), PAPER_2DOF["K"])
    reference = modal_analysis(system).natural_frequencies[0]
    sw = frequency.sweep(system, [2.0, 1.0], reference * np.linspace(0.05, 4.0, 50))
    (ax,) = plots.amplitude_figure(sw, "t").axes
    pinned = [line for line in markers(ax) if line.get_transform() != ax.transData]
    edges = sorted(line.get_ydata()[0] for line in pinned)
    poles = [p for p in sw.resonances if math.isinf(p.amplitude)]
    zeros = [p for p in sw.antiresonances if p.amplitude == 0.0]
    assert len(poles) == 4 and len(zeros) == 2
    assert edges == [0.015] * len(zeros) + [0.985] * len(poles)
    lo, hi = ax.get_ylim()
    lines = dof_lines(ax)
    for p in poles + zeros:  # the line runs off the edge there, through the marker
        x, y = (np.asarray(d, dtype=float) for d in lines[f"DOF {p.dof}"].get_data())
        assert np.all(y[x == p.ratio] > hi) if p in poles else np.all(y[x == p.ratio] < lo)
    for line in lines.values():
        assert not np.isnan(np.asarray(line.get_ydata(), dtype=float)).any()


def test_a_million_point_run_is_drawn_from_a_decimated_copy_with_its_true_extremes():
    """Regression: a 10^6-point run drew every point (matplotlib: "Exceeded cell block
    limit"). Every drawn line is now short, and its extremes are exactly the series'."""
    from springmass.output.decimate import BUCKETS

    ts = integrate(LinearSystem.single(1.0, 0.002, 1.0), None, [[1.0]], [[0.0]], 99_999.9, 0.1)
    assert ts.t.size == 1_000_000
    x, v = ts.x[0, :, 0], ts.v[0, :, 0]
    for figure, series in (
        (plots.displacement_figure, {"y": x}),
        (plots.phase_figure, {"x": x, "y": v}),
        (plots.energy_figure, {"y": ts.energy[0]}),
    ):
        fig = figure(ts, "long")
        lines = [ln for ax in fig.axes for ln in ax.get_lines() if len(ln.get_xdata()) > 2]
        assert lines
        for line in lines:
            assert len(line.get_xdata()) <= 4 * BUCKETS + 2
        drawn = lines[0]  # the numerical curve is drawn first
        for axis, values in series.items():
            data = np.asarray(drawn.get_xdata() if axis == "x" else drawn.get_ydata())
            assert data.max() == values.max() and data.min() == values.min()
        fig.canvas.draw()  # renders without matplotlib's cell block limit


def test_a_run_of_up_to_max_drawn_points_is_drawn_point_for_point():
    ts = integrate(LinearSystem.single(1.0, 0.0, 1.0), None, [[1.0]], [[0.0]], 4999.9, 0.1)
    assert ts.t.size == time_plots.MAX_DRAWN_POINTS
    fig = plots.displacement_figure(ts, "whole")
    drawn = [ln for ln in fig.axes[0].get_lines() if len(ln.get_xdata()) > 2]
    assert len(drawn) == 2  # numerical and exact
    for line in drawn:
        np.testing.assert_array_equal(line.get_xdata(), ts.t)


def test_rounding_is_drawn_flat_not_blown_up_to_a_full_panel():
    """Regression: the absorber's main mass moves 4e-15 m (rounding) while its absorber
    swings 10 m; autoscaling drew that rounding as a full-height oscillation under a title
    saying the mass is still. A panel spans at least 1e-9 of the run's largest value."""
    from springmass.app.run import simulate
    from springmass.scenario import load_scenario

    ts = simulate(load_scenario(Path(__file__).parent.parent / "configs" / "absorber.yaml"))
    largest = float(np.max(np.abs(ts.x_exact)))
    assert float(np.max(np.abs(ts.x_exact[0, :, 0]))) < 1e-12 * largest  # the claim itself
    for figure, axis in ((plots.displacement_figure, "y"), (plots.phase_figure, "x")):
        fig = figure(ts, "absorber")
        lo, hi = getattr(fig.axes[0], f"get_{axis}lim")()
        assert hi - lo >= 2e-9 * largest * (1 - 1e-12)


def test_a_panel_of_ordinary_motion_keeps_its_autoscaled_limits():
    ts = integrate(LinearSystem.single(1.0, 0.1, 1.0), None, [[1.0]], [[0.0]], 20.0, 0.01)
    lo, hi = plots.displacement_figure(ts, "free").axes[0].get_ylim()
    assert hi - lo < 2.5  # |x| <= 1 m: autoscaled with matplotlib's margins, not widened
    assert hi > 1.0 and lo < -0.5


def test_a_finite_notch_deeper_than_the_decades_shown_is_drawn_where_it_is():
    """Regression (Issue 9, item 14): the paper's 2-DOF with a million times less damping
    (C = [[3e-9, -1e-9], [-1e-9, 1e-9]]), 50 points: the finite notches (1.41e-9 m and
    7.86e-10 m, ~11 decades under the peaks) were triangles on the bottom edge, like exact
    zeros, with labels that gave no amplitude, because the axis showed at most MAX_DECADES.
    The axis now reaches every finite notch: each is a point of its curve, marked in data
    coordinates inside the axes, and labelled with its amplitude."""
    system = LinearSystem(PAPER_2DOF["M"], 1e-6 * np.array(PAPER_2DOF["C"]), PAPER_2DOF["K"])
    reference = modal_analysis(system).natural_frequencies[0]
    sw = frequency.sweep(system, [2.0, 1.0], reference * np.linspace(0.05, 4.0, 50))
    notches = sw.antiresonances
    assert len(notches) == 2 and all(0 < a.amplitude < 2e-9 for a in notches)
    peak = max(r.amplitude for r in sw.resonances)
    assert peak / min(a.amplitude for a in notches) > 10**sweep_plots.MAX_DECADES  # the hard case
    (ax,) = plots.amplitude_figure(sw, "t").axes
    lo, hi = ax.get_ylim()
    lines = dof_lines(ax)
    drawn = markers(ax)
    for a in notches:
        assert lo < a.amplitude < hi
        x, y = (np.asarray(d, dtype=float) for d in lines[f"DOF {a.dof}"].get_data())
        assert np.any((x == a.ratio) & (y == a.amplitude))
        (marker,) = [m for m in drawn if m.get_xdata()[0] == a.ratio]
        assert marker.get_transform() == ax.transData and marker.get_ydata()[0] == a.amplitude
    texts = [t.get_text() for t in ax.texts]
    for a in notches:
        assert any(f"|X{style_plots.subscript(a.dof)}| = {a.amplitude:.3g} m" in t for t in texts)


def test_a_long_chains_sweep_legend_lists_a_spread_of_dofs_and_fits():
    """Regression: a 100-DOF sweep listed 100 legend entries, which ran off the figure and
    made constrained layout give up (a raw UserWarning on stderr)."""
    import warnings

    n = 30
    system = LinearSystem.chain([1.0] * n, [1.0] * n, [0.01] * n)
    omega = np.linspace(0.01, 0.2, 200)  # every DOF drawn (above 20 DOF, not the default)
    sw = frequency.sweep(system, [1.0] + [0.0] * (n - 1), omega, dofs="all")
    modes = modal_analysis(system)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # constrained layout's warning fails the test
        for figure in (plots.amplitude_figure, plots.phase_response_figure):
            fig = figure(sw, "chain", modes.natural_frequencies, sw.reference)
            fig.canvas.draw()
            texts = [
                t.get_text()
                for ax in fig.axes
                if ax.get_legend()
                for t in ax.get_legend().get_texts()
            ]
            dofs = [t for t in texts if t.startswith("DOF ")]
            assert dofs[0] == "DOF 1" and dofs[-1] == f"DOF {n}"
            assert len(dofs) == sweep_plots.MAX_LEGEND_DOFS
            assert f"… {n - sweep_plots.MAX_LEGEND_DOFS} more DOFs drawn" in texts


def test_sweep_figures_draw_only_the_sweeps_dofs_in_their_own_colours():
    system = LinearSystem.chain(np.ones(4), np.full(5, 100.0), np.full(5, 0.05))
    sw = frequency.sweep(system, [1.0, 0, 0, 0], np.linspace(1.0, 25.0, 200), dofs=[3, 1])
    for figure in (sweep_plots.amplitude_figure, sweep_plots.phase_response_figure):
        ax = figure(sw, "four masses").axes[0]
        curves = {line.get_label(): line for line in ax.lines if line.get_label().startswith("DOF")}
        assert sorted(curves) == ["DOF 1", "DOF 3"]
        assert to_rgb(curves["DOF 3"].get_color()) == to_rgb(style_plots.dof_color(2))


def test_the_dashed_curve_says_what_reference_it_is():
    """Regression (issue 14 report): a chirp's and a nonlinear run's dashed curve were
    labelled "exact" though their reference is a tight adaptive solve."""
    from springmass.app.run import simulate
    from springmass.output.figures.run_text import method_text, reference_label
    from springmass.scenario import scenario_from_data

    system = {"mass": 1.0, "natural_frequency": 2.0, "damping_ratio": 0.05}
    sim = {"duration": 2.0, "step": 0.01, "integrator": "rk4"}
    chirp = {
        "type": "chirp",
        "amplitude": 1.0,
        "start_frequency": 0.5,
        "stop_frequency": 3.0,
        "sweep_duration": 2.0,
    }
    ts = simulate(scenario_from_data({"system": system, "forcing": chirp, "simulation": sim}))
    assert reference_label(ts) == "reference (DOP853, rtol 1e-12)"
    free = simulate(
        scenario_from_data(
            {
                "system": system,
                "initial": {"displacement": 0.1},
                "simulation": {**sim, "integrator": "exact"},
            }
        )
    )
    assert reference_label(free) == "exact"
    assert method_text(free).startswith("exact solution (matrix exponential)")
