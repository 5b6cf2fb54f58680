"""One scenario's results into its folder: rendered first, written atomically, the shared
``summary.json`` merged and stale files removed once the new ones are in."""

from __future__ import annotations

import os
from pathlib import Path

from ..results import SampleStudy, TimeSeries
from ..scenario import Scenario
from .figure_files import figure_files
from .files import write_files
from .manifest import (
    ANALYSIS_FILES,
    modal_files,
    scenario_spectra,
    simulation_files,
    spectrum_files,
    study_files,
    sweep_files,
)
from .paths import result_folder
from .render import render_files
from .summaries import OWNED_KEYS, summary
from .tables import json_bytes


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


def stale_files(folder: Path, ran: set[str], written, document: dict) -> list[Path]:
    """Files in ``folder`` that an earlier version of the scenario wrote and that no longer
    belong to it: of an analysis run now (``ran``) but not ``written`` now (a 2-DOF
    scenario edited down to 1 DOF has no ``mode_shapes.png``), or of an analysis that the
    final ``summary.json`` (``document``) no longer carries (another command's, dropped
    because the scenario changed, see :func:`merge_summary`). Only the names in
    :data:`ANALYSIS_FILES` (a figure in each format) are ever considered: no other file is touched.
    """
    described = {a for a, keys in OWNED_KEYS.items() if any(k in document for k in keys)}
    keep = {Path(p).name for p in written}
    keep |= {name for a in described - ran for name in _formats(ANALYSIS_FILES[a])}
    return [
        folder / name
        for names in ANALYSIS_FILES.values()
        for name in _formats(names)
        if name not in keep and os.path.lexists(folder / name)
    ]


def _formats(names) -> list[str]:
    """``names`` with each figure (``*.png``) in every format ``plots.format`` may write."""
    from .plot_options import FORMATS

    stems = [n[: -len(".png")] for n in names if n.endswith(".png")]
    return [*names, *(f"{s}.{f}" for s in stems for f in FORMATS if f != "png")]


def write_results(
    out: Path,
    scenario: Scenario,
    ts: TimeSeries | None = None,
    sw=None,
    study=None,
    jobs: int = 1,
    spectrum=None,
) -> list[Path]:
    """Render every file of the analyses given and write them into ``out / name``.

    ``study`` is the list of ``(values, ts, sw)`` of a parameter study's members (a
    :class:`~springmass.results.SampleStudy` for a sampled one), ``spectrum``
    a :class:`~springmass.results.ResponseSpectrum` of the ground record. Everything
    is rendered before the first file is written (figures and long tables shared between
    ``jobs`` processes, see :func:`springmass.output.render.render_files`); each file is
    written atomically, ``summary.json`` last.
    """
    modes = ts.modes if ts is not None else scenario.case.modes
    files = modal_files(scenario, modes)
    ran = {"modes"}
    spectra = None if ts is None else scenario_spectra(scenario, ts)
    if ts is not None:
        files.update(simulation_files(scenario, ts, spectra))
        ran.add("simulation")
    if sw is not None:
        files.update(sweep_files(scenario, sw, modes))
        ran.add("sweep")
    if isinstance(study, SampleStudy):
        from .samples import sample_files

        files.update(sample_files(scenario, study))
        ran.add("study")
    elif study is not None:
        files.update(study_files(scenario, study))
        ran.add("study")
    if spectrum is not None:
        files.update(spectrum_files(scenario, spectrum))
        ran.add("spectrum")
    owned = tuple(k for a in ran - {"modes"} for k in OWNED_KEYS[a])
    files = render_files(figure_files(files, scenario.case.plots), jobs)
    folder = result_folder(Path(out), scenario.name)  # after rendering: a failure there
    document = merge_summary(
        folder, summary(scenario, modes, ts, sw, study, spectrum, spectra), owned
    )  # leaves
    files["summary.json"] = json_bytes(document)  # no empty folder behind
    written = write_files(folder, files)
    for path in stale_files(folder, ran, written, document):  # only once the new are in
        path.unlink(missing_ok=True)
    return written
