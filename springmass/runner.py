"""Scenario -> engines -> files: the one place where the numerical core meets I/O.

Everything a command writes is computed first and held as bytes; only then are the files
written, each atomically. A run that fails part-way therefore leaves the previous results
of that scenario untouched.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from . import __version__
from .output.files import write_files
from .output.paths import result_folder
from .output.render import Deferred, png, render_files
from .scenario import Scenario, member_label

__all__ = [
    "modal_analysis",
    "run",
    "run_sweep",
    "simulate",
    "simulation_files",
    "sweep",
    "sweep_files",
    "write_files",
    "write_results",
]
from .output.tables import csv_bytes, json_bytes, timeseries_csv
from .results import TimeSeries
from .simulation import integrate

DEFAULT_OUT = Path("outputs")


def simulate(scenario: Scenario, integrator: str | None = None) -> TimeSeries:
    """Run the scenario's ``simulation:`` section (optionally with another integrator).

    Raises
    ------
    ValueError
        When the scenario has no ``simulation:`` section.
    springmass.simulation.SimulationDiverged
        When a fixed-step method overflows (an adaptive one that gives up is a warning).
    """
    _require_scenario(scenario)
    system, force, x0, v0 = simulation_inputs(scenario)
    sim = scenario.simulation
    return integrate(
        system,
        force,
        x0,
        v0,
        sim.duration,
        sim.step,
        integrator or sim.integrator,
        rtol=sim.rtol,
        atol=sim.atol,
        max_evaluations=sim.max_evaluations,
        modes=scenario.case.modes,
    )


def simulation_inputs(scenario: Scenario):
    """``(system, force, x0, v0)`` of the scenario's ``simulation:`` for the core.

    Raises ``ValueError`` when there is no ``simulation:`` section.
    """
    if scenario.simulation is None:
        raise ValueError(f"{scenario.source}: has no `simulation:` section to run")
    case = scenario.case
    return case.system, case.force, case.x0, case.v0


def sweep(scenario: Scenario, points: int | None = None):
    """Run the scenario's ``sweep:`` section; a :class:`springmass.frequency.FrequencySweep`.

    The force vector is ``forcing.amplitude`` with its phase left out, so that every phase
    is that of the response relative to the force's own cosine.
    """
    from .frequency import sweep as frequency_sweep

    _require_scenario(scenario)
    case = scenario.case
    if points is None and case.omega is not None:
        omega, reference = case.omega, case.reference
    else:  # another grid (or no sweep: the error of one)
        omega, reference = scenario.sweep_grid(case.system, points, modes=case.modes)
    return frequency_sweep(case.system, case.force_amplitude, omega, reference, modes=case.modes)


def modal_analysis(scenario: Scenario):
    """Modes of the scenario's system (or of a :class:`springmass.system.LinearSystem`):
    a :class:`springmass.modal.ModalResult`."""
    from .modal import modal_analysis as modes_of
    from .system import LinearSystem

    if isinstance(scenario, LinearSystem):
        return modes_of(scenario)
    _require_scenario(scenario, " or a LinearSystem")
    return scenario.case.modes


def _require_scenario(scenario, alternative: str = "") -> None:
    """``ValueError`` naming the parameter unless ``scenario`` is a :class:`Scenario`."""
    if not isinstance(scenario, Scenario):
        raise ValueError(
            f"`scenario` must be a Scenario (from springmass.load_scenario){alternative}; "
            f"got {type(scenario).__name__}"
        )


def fingerprint(scenario: Scenario) -> str:
    """sha256 of the validated scenario's content (not of its file path or formatting)."""
    import hashlib
    import json

    text = json.dumps([scenario.name, scenario.document], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def scenario_header(scenario: Scenario) -> dict:
    """The fields every summary starts with."""
    return {
        "name": scenario.name,
        "title": scenario.title or scenario.name,
        "source": scenario.source,
        "scenario_sha256": fingerprint(scenario),
        "springmass_version": __version__,
    }


def modal_summary(modes) -> dict:
    """Modal results as JSON-ready lists, ordered by mode from the lowest frequency up."""
    return {
        "natural_frequencies": modes.natural_frequencies,
        "damping_ratios": modes.damping_ratios,
        "damped_frequencies": modes.damped_frequencies,
        "regime": modes.regime,
        "regimes": list(modes.regimes),
        "proportional_damping": modes.proportional,
        "mode_shapes": modes.mode_shapes.T,  # one row per mode, mass-normalised
    }


def simulation_summary(scenario: Scenario, ts: TimeSeries) -> dict:
    """The keys of ``summary.json`` that a time simulation owns."""
    sim = scenario.simulation
    force = ts.force
    return {
        "forcing": None
        if force is None
        else {
            "amplitude": force.amplitude,
            "omega": force.omega,
            "phase_rad": force.phase,
        },
        "integrator": ts.integrator,
        "step": ts.step,
        "steps": ts.steps,
        "duration": sim.duration,
        "end_time": float(ts.t[-1]),
        "initial_states": ts.n_initial,
        "max_error": ts.max_error,
        "max_error_per_initial_state": [0.0] * ts.n_initial
        if ts.integrator == "exact"
        else [
            float(np.nanmax(e)) if np.any(np.isfinite(e)) else float("nan")
            for e in np.abs(ts.error)
        ],
        "evaluations": ts.evaluations,
        "warnings": list(ts.warnings),
    }


def sweep_summary(sw) -> dict:
    """The keys of ``summary.json`` that a frequency sweep owns."""
    return {
        "sweep": {
            "points": int(sw.omega.size),
            "omega_start": float(sw.omega[0]),
            "omega_stop": float(sw.omega[-1]),
            "reference": sw.reference,
        },
        "resonances": [
            {
                "dof": r.dof,
                "omega": r.omega,
                "ratio": r.ratio,
                "amplitude": r.amplitude,
                "bandwidth": r.bandwidth,
                "q": r.q,
            }
            for r in sw.resonances
        ],
        "antiresonances": [
            {"dof": a.dof, "omega": a.omega, "ratio": a.ratio, "amplitude": a.amplitude}
            for a in sw.antiresonances
        ],
    }


#: The ``summary.json`` keys each analysis owns; the rest (header, modes) are shared.
OWNED_KEYS = {
    "simulation": (
        "forcing",
        "integrator",
        "step",
        "steps",
        "duration",
        "end_time",
        "initial_states",
        "max_error",
        "max_error_per_initial_state",
        "evaluations",
        "warnings",
    ),
    "sweep": ("sweep", "resonances", "antiresonances"),
    "study": ("study",),
}


def summary(scenario: Scenario, modes, ts: TimeSeries | None = None, sw=None, study=None) -> dict:
    """``summary.json``: header, modal results, then what each analysis given produced."""
    document = {
        **scenario_header(scenario),
        "n_dof": int(modes.natural_frequencies.size),
        **modal_summary(modes),
    }
    if ts is not None:
        document.update(simulation_summary(scenario, ts))
    if sw is not None:
        document.update(sweep_summary(sw))
    if study is not None:
        document.update(study_summary(scenario, study))
    return document


# --------------------------------------------------------------------------- studies


def study_member(member: Scenario):
    """``(TimeSeries or None, FrequencySweep or None)`` of one study member."""
    ts = simulate(member) if member.simulation is not None else None
    sw = sweep(member) if member.sweep is not None else None
    return ts, sw


def run_study_members(scenario: Scenario) -> list[tuple[dict, TimeSeries | None, object]]:
    """Every member's ``(values, ts, sw)``, computed here in turn (batch uses its pool)."""
    return [(values, *study_member(member)) for values, member in scenario.study_members()]


def study_summary(scenario: Scenario, members) -> dict:
    """The ``study`` key of ``summary.json``: each member's values and headline results."""
    rows = []
    for values, ts, sw in members:
        row: dict = {"values": values}
        if ts is not None:
            row["max_error"] = ts.max_error
            row["warnings"] = list(ts.warnings)
        if sw is not None:
            row["resonances"] = sweep_summary(sw)["resonances"]
        rows.append(row)
    return {"study": {"vary": list(scenario.study.vary), "members": rows}}


def study_files(scenario: Scenario, members) -> dict[str, bytes | Deferred]:
    """The family figures and tidy CSVs of a parameter study.

    ``study_sweep.csv``: ``<varied fields>,omega,ratio,amplitude_1..n,phase_1..n,
    phase_unwrapped_1..n`` (as in ``sweep.csv``), one row per member and frequency;
    ``study_timeseries.csv``: ``<varied fields>,t,x1..xn,v1..vn,initial``, one row per
    member, initial state and time.
    """
    from .output import figures as plots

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
        files["study_sweep.csv"] = csv_bytes(header, columns)
        labelled = [(member_label(values), sw) for values, sw in sweeps]
        files["study_amplitude.png"] = png(plots.amplitude_family_figure, labelled, title, varied)
        files["study_phase.png"] = png(plots.phase_family_figure, labelled, title, varied)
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


def modes_csv(modes) -> bytes:
    """``modes.csv``: one row per mode, lowest first, with its mass-normalised shape."""
    n = modes.natural_frequencies.size
    header = [
        "mode",
        "natural_frequency",
        "damping_ratio",
        "damped_frequency",
        *(f"phi_{j}" for j in range(1, n + 1)),
    ]
    columns = [
        np.arange(1, n + 1),
        modes.natural_frequencies,
        modes.damping_ratios,
        modes.damped_frequencies,
        *modes.mode_shapes,
    ]
    return csv_bytes(header, columns)


def sweep_csv(sw) -> bytes:
    """``sweep.csv``: ``omega,ratio,amplitude_1..n,phase_1..n,phase_unwrapped_1..n,real_1..n,
    imag_1..n``.

    omega [rad/s], ratio [-], amplitude [m], phase [deg] in [-180, 180) relative to the
    force's cosine (-180 for a negative real response), the same phase continuous over
    frequency [deg] (``nan`` at a pole and at an exact zero), and the complex response's
    real and imaginary parts [m].
    """
    n = sw.n_dof
    dofs = range(1, n + 1)
    header = [
        "omega",
        "ratio",
        *(f"amplitude_{j}" for j in dofs),
        *(f"phase_{j}" for j in dofs),
        *(f"phase_unwrapped_{j}" for j in dofs),
        *(f"real_{j}" for j in dofs),
        *(f"imag_{j}" for j in dofs),
    ]
    X = sw.response
    columns = [sw.omega, sw.ratio, *sw.amplitude.T, *sw.phase.T, *sw.phase_unwrapped.T]
    columns += [*X.real.T, *X.imag.T]
    return csv_bytes(header, columns)


def modal_files(scenario: Scenario, modes) -> dict[str, bytes | Deferred]:
    """``modes.csv``, and ``mode_shapes.png`` when there is more than one DOF to draw."""
    from .output import figures as plots

    files = {"modes.csv": modes_csv(modes)}
    if modes.natural_frequencies.size > 1:
        title = scenario.title or scenario.name
        files["mode_shapes.png"] = png(plots.mode_shapes_figure, modes, title)
    return files


def simulation_files(scenario: Scenario, ts: TimeSeries) -> dict[str, bytes | Deferred]:
    """The files of ``springmass run`` but ``summary.json`` (see :func:`render_files`)."""
    from .output import figures as plots

    title = scenario.title or scenario.name
    return {
        "timeseries.csv": Deferred(timeseries_csv, (ts,)),
        "displacement.png": png(plots.displacement_figure, ts, title),
        # energy before phase: render_files deals round-robin, so this process takes the
        # CSV and the heavier two-panel figure, a child the two one-panel ones (balanced)
        "energy.png": png(plots.energy_figure, ts, title),
        "phase_portrait.png": png(plots.phase_figure, ts, title),
    }


def sweep_files(scenario: Scenario, sw, modes) -> dict[str, bytes | Deferred]:
    """The files of ``springmass sweep`` but ``summary.json`` (see :func:`render_files`)."""
    from .output import figures as plots

    title = scenario.title or scenario.name
    omega_n = modes.natural_frequencies
    return {
        "sweep.csv": sweep_csv(sw),
        "sweep_amplitude.png": png(plots.amplitude_figure, sw, title, omega_n, sw.reference),
        "sweep_phase.png": png(plots.phase_response_figure, sw, title, omega_n, sw.reference),
    }


def merge_summary(folder: Path, document: dict, owned: tuple[str, ...]) -> dict:
    """Keep what another analysis of the *same* scenario wrote into ``summary.json``.

    ``springmass run`` and ``springmass sweep`` share one ``summary.json``. A key the other
    command owns survives only when the existing file describes a scenario with the same
    fingerprint; a stale or unreadable summary is replaced whole.
    """
    import json

    path = folder / "summary.json"
    try:
        if path.is_symlink():  # not ours: never read or write through a link
            raise OSError
        old = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        old = None
    if isinstance(old, dict) and old.get("scenario_sha256") == document["scenario_sha256"]:
        others = [k for keys in OWNED_KEYS.values() for k in keys if k not in owned]
        document = {**document, **{k: old[k] for k in others if k in old and k not in document}}
    # one key order whichever command ran last, so that the bytes depend on the results only
    analysis_keys = [k for keys in OWNED_KEYS.values() for k in keys]
    head = {k: v for k, v in document.items() if k not in analysis_keys}
    return {**head, **{k: document[k] for k in analysis_keys if k in document}}


#: Every file an analysis may write into ``OUT/<name>/`` (``modes`` always runs).
ANALYSIS_FILES = {
    "modes": ("modes.csv", "mode_shapes.png"),
    "simulation": ("timeseries.csv", "displacement.png", "phase_portrait.png", "energy.png"),
    "sweep": ("sweep.csv", "sweep_amplitude.png", "sweep_phase.png"),
    "study": (
        "study_sweep.csv",
        "study_amplitude.png",
        "study_phase.png",
        "study_timeseries.csv",
        "study_displacement.png",
    ),
}


def stale_files(folder: Path, ran: set[str], written, document: dict) -> list[Path]:
    """Files in ``folder`` that an earlier version of the scenario wrote and that no longer
    belong to it: of an analysis run now (``ran``) but not ``written`` now (a 2-DOF
    scenario edited down to 1 DOF has no ``mode_shapes.png``), or of an analysis that the
    final ``summary.json`` (``document``) no longer carries (another command's, dropped
    because the scenario changed, see :func:`merge_summary`). Only the names in
    :data:`ANALYSIS_FILES` are ever considered: no other file is touched.
    """
    described = {a for a, keys in OWNED_KEYS.items() if any(k in document for k in keys)}
    keep = {Path(p).name for p in written}
    keep |= {name for a in described - ran for name in ANALYSIS_FILES[a]}
    return [
        folder / name
        for names in ANALYSIS_FILES.values()
        for name in names
        if name not in keep and os.path.lexists(folder / name)
    ]


def write_results(
    out: Path, scenario: Scenario, ts: TimeSeries | None = None, sw=None, study=None, jobs: int = 1
) -> list[Path]:
    """Render every file of the analyses given and write them into ``out / name``.

    ``study`` is the list of ``(values, ts, sw)`` of a parameter study's members. Everything
    is rendered before the first file is written (figures and long tables shared between
    ``jobs`` processes, see :func:`springmass.output.render.render_files`); each file is
    written atomically, ``summary.json`` last.
    """
    modes = ts.modes if ts is not None else modal_analysis(scenario)
    files = modal_files(scenario, modes)
    ran = {"modes"}
    if ts is not None:
        files.update(simulation_files(scenario, ts))
        ran.add("simulation")
    if sw is not None:
        files.update(sweep_files(scenario, sw, modes))
        ran.add("sweep")
    if study is not None:
        files.update(study_files(scenario, study))
        ran.add("study")
    owned = tuple(k for a in ran - {"modes"} for k in OWNED_KEYS[a])
    files = render_files(files, jobs)
    folder = result_folder(Path(out), scenario.name)  # after rendering: a failure there
    document = merge_summary(folder, summary(scenario, modes, ts, sw, study), owned)  # leaves
    files["summary.json"] = json_bytes(document)  # no empty folder behind
    written = write_files(folder, files)
    for path in stale_files(folder, ran, written, document):  # only once the new are in
        path.unlink(missing_ok=True)
    return written


def run(scenario: Scenario, out: Path = DEFAULT_OUT, integrator: str | None = None, jobs: int = 1):
    """Simulate ``scenario`` and write its files into ``out / name``; return the paths."""
    return write_results(out, scenario, ts=simulate(scenario, integrator), jobs=jobs)


def run_sweep(
    scenario: Scenario, out: Path = DEFAULT_OUT, points: int | None = None, jobs: int = 1
):
    """Sweep ``scenario`` and write its files into ``out / name``; return the paths."""
    return write_results(out, scenario, sw=sweep(scenario, points), jobs=jobs)


def run_all(scenario: Scenario, out: Path = DEFAULT_OUT, study=None) -> tuple[list[Path], list]:
    """Every analysis the scenario declares, in one go; ``(paths, warnings)``.

    ``study`` may carry member results computed elsewhere (batch's process pool); by default
    a declared study is computed here.
    """
    ts = simulate(scenario) if scenario.simulation is not None else None
    sw = sweep(scenario) if scenario.sweep is not None else None
    if scenario.study is not None and study is None:
        study = run_study_members(scenario)
    warnings = list(ts.warnings) if ts is not None else []
    for values, member_ts, _ in study or []:
        if member_ts is not None:
            warnings += [f"study member {member_label(values)}: {w}" for w in member_ts.warnings]
    return write_results(out, scenario, ts=ts, sw=sw, study=study), warnings
