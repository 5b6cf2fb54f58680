"""``plots:`` on the figures: which are written, in which formats (deterministic bytes), and
what each option changes of the drawn figure (read back from the matplotlib Figure)."""

from __future__ import annotations

import io
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import springmass
from springmass.app.check import file_difference
from springmass.output.figure_files import figure_files
from springmass.output.figures import displacement_figure, phase_response_figure
from springmass.output.figures.adjust import adjust, save_as
from springmass.output.manifest import simulation_files, sweep_files
from springmass.output.plot_options import DEFAULT_PLOTS, PlotOptions
from springmass.output.render import render_files
from springmass.scenario import load_scenario

CONFIGS = Path(__file__).parent.parent / "configs"


@pytest.fixture(scope="module")
def run():
    scenario = load_scenario(CONFIGS / "two-dof-chain.yaml")
    return scenario, springmass.simulate(scenario)


@pytest.fixture(scope="module")
def sw():
    scenario = load_scenario(CONFIGS / "two-dof-chain.yaml")
    return scenario, springmass.sweep(scenario, 200)


def test_default_options_leave_the_files_as_they_are(run):
    scenario, ts = run
    files = simulation_files(scenario, ts)
    assert figure_files(files, DEFAULT_PLOTS) is files


def test_figures_and_formats_choose_the_files(run):
    scenario, ts = run
    options = PlotOptions(formats=("svg", "pdf"), figures=("displacement",))
    files = figure_files(simulation_files(scenario, ts), options)
    figures = [n for n in files if not n.endswith(".csv")]
    assert figures == ["displacement.svg", "displacement.pdf"]
    first, again = render_files(files), render_files(files)
    assert first == again  # deterministic bytes in every format
    svg, pdf = first["displacement.svg"], first["displacement.pdf"]
    assert ElementTree.fromstring(svg).tag == "{http://www.w3.org/2000/svg}svg"
    assert pdf.startswith(b"%PDF-") and b"CreationDate" not in pdf
    assert b"<dc:date>" not in svg


def test_dpi_and_size_set_the_pixels(run):
    scenario, ts = run
    options = PlotOptions(dpi=50, size=(8.0, 6.0), figures=("energy",))
    png = render_files(figure_files(simulation_files(scenario, ts), options))["energy.png"]
    assert Image.open(io.BytesIO(png)).size == (400, 300)


def _drawn(fig, options, stem):
    adjust(fig, options, stem)
    save_as(fig, io.BytesIO(), "png")  # laid out and drawn, as written
    return fig


def test_time_range_sets_x_and_narrows_y(run):
    _, ts = run
    whole = _drawn(displacement_figure(ts, "t"), PlotOptions(), "displacement")
    fig = _drawn(displacement_figure(ts, "t"), PlotOptions(time_range=(10.0, 20.0)), "displacement")
    ax = fig.axes[0]
    assert ax.get_xlim() == pytest.approx((10.0, 20.0), abs=1e-12)
    inside = ts.x[0, (ts.t >= 10) & (ts.t <= 20), 0]
    lo, hi = ax.get_ylim()
    assert lo <= inside.min() and hi >= inside.max()
    assert hi - lo < np.ptp(whole.axes[0].get_ylim())  # narrowed to what is shown


def test_log_scales_are_honest_about_signs(run):
    _, ts = run
    fig = _drawn(
        displacement_figure(ts, "t"), PlotOptions(x_scale="log", y_scale="log"), "displacement"
    )
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_xlim()[0] == pytest.approx(ts.t[1])
    assert ax.get_yscale() == "symlog"  # a displacement takes both signs
    assert "symmetric log axis: linear within ±" in ax.get_title(loc="left")
    assert ax.get_ylabel() == "displacement x₁ [m]"


def test_dofs_choose_the_panels(run):
    _, ts = run
    assert len(displacement_figure(ts, "t", False, (2,)).axes) == 1
    assert len(displacement_figure(ts, "t").axes) == 2


def test_dofs_choose_the_fft_curves(run):
    """``plots.dofs`` draws the spectra of the DOFs it names in the FFT figure, as in the
    time figures (its lines are labelled by DOF)."""
    from springmass.output.figures import fft_figure
    from springmass.run_fft import run_spectra

    _, ts = run
    spectra = run_spectra(ts)

    def labels(chosen):
        fig = fft_figure(spectra, ts, "t", ts.modes.natural_frequencies, chosen)
        return [line.get_label() for line in fig.axes[0].get_lines() if "DOF" in line.get_label()]

    assert labels(None) == ["DOF 1", "DOF 2"]
    assert labels((2,)) == ["DOF 2"]


def test_sweep_range_scale_dofs_and_wrapped_phase(sw):
    scenario, result = sw
    options = PlotOptions(
        frequency_range=(0.5, 1.0), x_scale="log", y_scale="linear", reference=result.reference
    )
    files = figure_files(sweep_files(scenario, result, result_modes(scenario)), options)
    assert [n for n in files if n.startswith("sweep_")][:2] == [
        "sweep_amplitude.png",
        "sweep_phase.png",
    ]
    from springmass.output.figures import amplitude_figure

    omega_n = scenario.case.modes.natural_frequencies
    fig = _drawn(amplitude_figure(result, "t", omega_n), options, "sweep_amplitude")
    ax = fig.axes[0]
    top = ax.child_axes[0]  # the natural frequencies keep their names on the log axis
    inside = [t.get_text() for t in top.get_xticklabels() if lo_hi(ax, t.get_position()[0])]
    assert inside and all(name.startswith("ω") for name in inside)
    lo, hi = ax.get_xlim()
    assert (lo, hi) == pytest.approx((0.5 / result.reference, 1.0 / result.reference))
    assert (ax.get_xscale(), ax.get_yscale()) == ("log", "linear")
    wrapped = phase_response_figure(result, "t", wrapped=True)
    phases = np.concatenate([line.get_ydata() for line in wrapped.axes[0].get_lines()[:2]])
    assert np.nanmin(phases) >= -180 and np.nanmax(phases) <= 180
    continuous = phase_response_figure(result, "t")
    lines = continuous.axes[0].get_lines()[:2]
    assert np.nanmin(np.concatenate([line.get_ydata() for line in lines])) < -180
    from springmass.output.manifest import drawn_dofs

    assert drawn_dofs(result, (2,)).dofs == (2,)
    assert all(p.dof == 2 for p in drawn_dofs(result, (2,)).resonances)


def lo_hi(ax, x) -> bool:
    lo, hi = ax.get_xlim()
    return lo <= x <= hi


def result_modes(scenario):
    return scenario.case.modes


def test_check_compares_vector_figures(tmp_path):
    good = tmp_path / "a.svg"
    good.write_bytes(b'<svg xmlns="http://www.w3.org/2000/svg"></svg>')
    assert file_difference(good, good) is None
    new = tmp_path / "b.svg"
    new.write_bytes(b'<svg xmlns="http://www.w3.org/2000/svg"><g/></svg>')
    assert "bytes differ" in file_difference(good, new)
    broken = tmp_path / "c.svg"
    broken.write_bytes(b"<svg")
    assert "is not an SVG" in file_difference(broken, new)
    pdf = tmp_path / "d.pdf"
    pdf.write_bytes(b"junk")
    fresh = tmp_path / "e.pdf"
    fresh.write_bytes(b"%PDF-1.4 ...")
    assert "is not a PDF" in file_difference(pdf, fresh)


def test_format_and_dpi_options_reach_every_command(tmp_path):
    from cli_runner import invoke

    config = tmp_path / "underdamped.yaml"
    config.write_text(
        "system: {mass: 1, stiffness: 4, damping: 0.2}\ninitial: {displacement: 1}\n"
        "simulation: {duration: 5, step: 0.05}\n"
    )
    result = invoke("run", config, "--out", tmp_path, "--format", "svg", "--format", "pdf,png")
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in (tmp_path / "underdamped").iterdir())
    assert {"displacement.svg", "displacement.pdf", "displacement.png"} <= set(names)
    assert invoke("run", config, "--out", tmp_path).exit_code == 0  # back to the default
    names = {p.name for p in (tmp_path / "underdamped").iterdir()}
    assert "displacement.png" in names and not names & {"displacement.svg", "fft.pdf"}
    result = invoke("run", config, "--out", tmp_path, "--dpi", "5")
    assert result.exit_code != 0
    assert "--dpi 5: [plots -> dpi] must be" in result.output
    result = invoke("run", config, "--out", tmp_path, "--format", "tiff")
    assert "--format tiff: [plots -> format] 'tiff' is no figure format" in result.output


def test_a_resized_figure_keeps_its_title_band_in_inches():
    from springmass.output.figures.style import new_figure, resize_figure

    def band(fig):  # the height [in] above the panels
        return (1.0 - fig.get_layout_engine().get()["rect"][3]) * fig.get_figheight()

    fig = new_figure("A title", "a subtitle")
    default = band(fig)
    resize_figure(fig, (12.0, 5.0))
    assert fig.get_size_inches() == pytest.approx((12.0, 5.0))
    assert band(fig) == pytest.approx(default, rel=1e-12)
    head, _, sub, _ = fig._springmass_heading
    assert (1.0 - head.get_position()[1]) * 5.0 == pytest.approx(0.15)  # 0.15 in from the top
    assert (1.0 - sub.get_position()[1]) * 5.0 == pytest.approx(0.15 + 0.475)
