"""The files each analysis writes into ``OUT/<name>/``, rendered as bytes or deferred figures."""

from __future__ import annotations

import numpy as np

from ..results import ModalRun, TimeSeries
from ..run_fft import run_spectra
from ..scenario import Scenario, member_label
from .render import Deferred, png
from .tables import csv_bytes, fft_csv, frf_csv, modes_csv, sweep_csv, timeseries_csv

#: Every file an analysis may write into ``OUT/<name>/`` (``modes`` always runs).
ANALYSIS_FILES = {
    "modes": (
        "modes.csv",
        "mode_shapes.png",
        # the further pages of many modes (figures.modes.MAX_MODE_PAGES, not imported
        # here: matplotlib stays off the CLI's start-up path)
        *(f"mode_shapes_{p}.png" for p in range(2, 5)),
    ),
    "simulation": (
        "timeseries.csv",
        "displacement.png",
        "phase_portrait.png",
        "energy.png",
        "fft.csv",
        "fft.png",
        "frf_estimate.csv",
        "poincare.csv",
        "poincare.png",
    ),
    "sweep": (
        "sweep.csv",
        "sweep_amplitude.png",
        "sweep_phase.png",
        "sweep_supports.png",
        "stepped_sine.csv",  # a nonlinear sweep's experiment beside harmonic balance
    ),
    "spectrum": ("spectrum.csv", "spectrum.png"),
    "study": (
        "study_sweep.csv",
        "study_amplitude.png",
        "study_phase.png",
        "study_transmissibility.png",
        "study_timeseries.csv",
        "study_displacement.png",
        "study_samples.csv",  # a sampled study's (see .samples)
        "study_summary.json",
        "study_histograms.png",
        "study_scatter.png",
    ),
}


def modal_files(scenario: Scenario, modes) -> dict[str, bytes | Deferred]:
    """``modes.csv``, and ``mode_shapes.png`` when there is more than one DOF to draw
    (``mode_shapes_2.png`` ... for more modes than one page holds)."""
    from . import figures as plots
    from .figures.modes import mode_pages, walls_of

    case = scenario.case
    if case.sparse:  # a large model: its lowest modes at the output DOFs, no figure
        return {"modes.csv": modes_csv(modes, [int(d) + 1 for d in case.output_dofs])}
    files = {"modes.csv": modes_csv(modes)}
    if modes.natural_frequencies.size > 1:
        title = scenario.title or scenario.name
        walls = walls_of(scenario.case.system)
        for page in range(1, mode_pages(modes.natural_frequencies.size) + 1):
            name = "mode_shapes.png" if page == 1 else f"mode_shapes_{page}.png"
            files[name] = png(plots.mode_shapes_figure, modes, title, walls, page)
    return files


def scenario_spectra(scenario: Scenario, ts: TimeSeries):
    """The run's :class:`~springmass.run_fft.RunSpectra` (or ``None``), computed once for
    ``fft.csv``, ``fft.png``, ``frf_estimate.csv`` and ``summary.json``."""
    case = scenario.case
    if isinstance(ts, ModalRun):  # the output DOFs' states only: no spectra of every DOF
        return None
    at_rest = not (np.any(case.x0[0]) or np.any(case.v0[0]))
    return run_spectra(ts, at_rest)


def simulation_files(
    scenario: Scenario, ts: TimeSeries, spectra=None
) -> dict[str, bytes | Deferred]:
    """The files of ``springmass run`` but ``summary.json`` (see :func:`render_files`).

    ``fft.csv`` and ``fft.png`` come with every run whose first initial state was solved
    (finite), ``frf_estimate.csv`` with an impact test (see :mod:`springmass.run_fft`):
    ``spectra`` is :func:`scenario_spectra`, computed here when not given.
    """
    from . import figures as plots

    if isinstance(ts, ModalRun):  # a large model's: its output DOFs only
        from .figures.modal_run import modal_displacement_figure
        from .modal_run import modal_run_csv

        return {
            "timeseries.csv": Deferred(modal_run_csv, (ts,)),
            "displacement.png": png(modal_displacement_figure, ts, scenario.title or scenario.name),
        }
    if spectra is None:
        spectra = scenario_spectra(scenario, ts)
    title = scenario.title or scenario.name
    relative = scenario.case.base is not None  # states relative to a moving ground
    dofs = scenario.case.plots.dofs
    words = (scenario.case.base, scenario.case.applied)  # what moves the run, in words
    files = {
        "timeseries.csv": Deferred(
            timeseries_csv, (ts, relative, scenario.case.applied, scenario.case.nonlinear)
        ),
        "displacement.png": png(plots.displacement_figure, ts, title, relative, dofs, *words),
        # energy before phase: render_files deals round-robin, so this process takes the
        # CSV and the heavier two-panel figure, a child the two one-panel ones (balanced)
        "energy.png": png(plots.energy_figure, ts, title, *words),
        "phase_portrait.png": png(plots.phase_figure, ts, title, relative, dofs, *words),
    }
    if spectra is not None:
        files["fft.csv"] = Deferred(fft_csv, (spectra,))
        files["fft.png"] = png(
            plots.fft_figure, spectra, ts, title, ts.modes.natural_frequencies, dofs
        )
        if spectra.frf is not None:
            files["frf_estimate.csv"] = Deferred(frf_csv, (spectra,))
    from .nonlinear import poincare_files

    files.update(poincare_files(scenario, ts))
    return files


def sweep_files(scenario: Scenario, sw, modes) -> dict[str, bytes | Deferred]:
    """The files of ``springmass sweep`` but ``summary.json`` (see :func:`render_files`)."""
    from . import figures as plots

    if scenario.case.nonlinear is not None:
        from .nonlinear_sweep import nonlinear_sweep_files

        return nonlinear_sweep_files(scenario, sw)
    title = scenario.title or scenario.name
    omega_n = modes.natural_frequencies
    base = scenario.case.base
    view = scenario.case.plots
    drawn = drawn_dofs(sw, view.dofs)
    wrapped = view.phase == "wrapped"
    files = {
        "sweep.csv": sweep_csv(sw, None if base is None else base.influence),
        "sweep_amplitude.png": png(plots.amplitude_figure, drawn, title, omega_n, sw.reference),
        "sweep_phase.png": png(
            plots.phase_response_figure, drawn, title, omega_n, sw.reference, wrapped
        ),
    }
    if sw.supports is not None:
        files["sweep_supports.png"] = png(plots.transmitted_force_figure, sw, title)
    return files


def drawn_dofs(sw, dofs: tuple[int, ...] | None):
    """The sweep ``sw`` as its figures draw it: of the DOFs ``dofs`` (1-based, of the
    sweep's own ``dofs``; ``plots.dofs``) and their resonances only (``None``: all)."""
    import dataclasses

    kept = None if dofs is None else tuple(d for d in sw.dofs if d in dofs)
    if not kept or kept == sw.dofs:
        return sw
    return dataclasses.replace(
        sw,
        dofs=kept,
        resonances=tuple(p for p in sw.resonances if p.dof in kept),
        antiresonances=tuple(p for p in sw.antiresonances if p.dof in kept),
    )


def spectrum_files(scenario: Scenario, rs) -> dict[str, bytes | Deferred]:
    """``spectrum.csv`` (``period,damping_ratio,sd,sv,sa,psv,psa``, one row per damping
    ratio and period) and ``spectrum.png`` of a :class:`~springmass.results.ResponseSpectrum`."""
    from . import figures as plots

    d, p = rs.sd.shape
    header = ["period", "damping_ratio", "sd", "sv", "sa", "psv", "psa"]
    columns = [np.tile(rs.periods, d), np.repeat(rs.damping_ratios, p)]
    columns += [a.ravel() for a in (rs.sd, rs.sv, rs.sa, rs.psv, rs.psa)]
    spec = scenario.spectrum
    record = scenario.case.base.ground_acceleration
    what = scenario.base.acceleration.file or "inline record"
    text = f"record: {what}, {record.time.size:,} samples"
    log = spec.periods.spacing == "log"
    title = scenario.title or scenario.name
    return {
        "spectrum.csv": csv_bytes(header, columns),
        "spectrum.png": png(plots.spectrum_figure, rs, title, text, log),
    }


def study_files(scenario: Scenario, members) -> dict[str, bytes | Deferred]:
    """The family figures and tidy CSVs of a parameter study.

    ``study_sweep.csv``: ``<varied fields>,omega,ratio,amplitude_1..n,phase_1..n,
    phase_unwrapped_1..n`` (as in ``sweep.csv``; then ``transmitted_force,
    force_transmissibility`` when every member's walls carry a load), one row per member and
    frequency;
    ``study_timeseries.csv``: ``<varied fields>,t,x1..xn,v1..vn,initial``, one row per
    member, initial state and time.
    """
    from . import figures as plots

    title = scenario.title or scenario.name
    fields = list(scenario.study.vary)
    varied = ", ".join(fields)
    files: dict[str, bytes] = {}
    sweeps = [(values, sw) for values, _, sw in members if sw is not None]
    if sweeps:
        n = sweeps[0][1].n_dof
        dofs = range(1, n + 1)
        header = [
            *fields,
            "omega",
            "ratio",
            *(f"amplitude_{j}" for j in dofs),
            *(f"phase_{j}" for j in dofs),
            *(f"phase_unwrapped_{j}" for j in dofs),
        ]
        columns = [
            np.concatenate([np.full(sw.omega.size, values[f]) for values, sw in sweeps])
            for f in fields
        ]
        for part in ("omega", "ratio"):
            columns.append(np.concatenate([getattr(sw, part) for _, sw in sweeps]))
        for part in ("amplitude", "phase", "phase_unwrapped"):
            stacked = np.vstack([getattr(sw, part) for _, sw in sweeps])
            columns += list(stacked.T)
        supported = all(sw.supports is not None for _, sw in sweeps)
        if supported:
            header += ["transmitted_force", "force_transmissibility"]
            for part in ("force", "transmissibility"):
                columns.append(np.concatenate([getattr(sw.supports, part) for _, sw in sweeps]))
        files["study_sweep.csv"] = csv_bytes(header, columns)
        labelled = [(member_label(values), sw) for values, sw in sweeps]
        files["study_amplitude.png"] = png(plots.amplitude_family_figure, labelled, title, varied)
        wrapped = scenario.case.plots.phase == "wrapped"
        files["study_phase.png"] = png(plots.phase_family_figure, labelled, title, varied, wrapped)
        if supported:
            files["study_transmissibility.png"] = png(
                plots.transmissibility_family_figure, labelled, title, varied
            )
    series = [(values, ts) for values, ts, _ in members if ts is not None]
    if series:
        n = series[0][1].n_dof
        header = [
            *fields,
            "t",
            *(f"x{j}" for j in range(1, n + 1)),
            *(f"v{j}" for j in range(1, n + 1)),
            "initial",
        ]
        columns: list = [[] for _ in header]
        for values, ts in series:
            m, k, _ = ts.x.shape
            parts = [np.full(m * k, values[f]) for f in fields]
            parts.append(np.tile(ts.t, m))
            parts += [ts.x[:, :, j].ravel() for j in range(n)]
            parts += [ts.v[:, :, j].ravel() for j in range(n)]
            parts.append(np.repeat(np.arange(1, m + 1), k))
            for column, part in zip(columns, parts):
                column.append(part)
        files["study_timeseries.csv"] = csv_bytes(header, [np.concatenate(c) for c in columns])
        labelled = [(member_label(values), ts) for values, ts in series]
        files["study_displacement.png"] = png(
            plots.displacement_family_figure, labelled, title, varied
        )
    return files


#: Sub-folder of ``OUT/<name>/`` that ``compare`` writes into.
COMPARE_FOLDER = "compare"
