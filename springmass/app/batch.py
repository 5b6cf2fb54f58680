"""``springmass batch``: every scenario of a project, in parallel, reproducibly, and checked.

Scenarios (and the members of parameter studies) run on one standard-library process pool.
Every output is deterministic, so the same inputs give byte-identical files whatever the
number of jobs; ``index.json`` lists each file with its sha256, and :func:`check` regenerates
everything into a temporary folder and compares it with what is on disk, numbers within a
stated tolerance (:data:`RTOL`, :data:`ATOL`), without changing anything there.
"""

from __future__ import annotations

import hashlib
import json
import sys
from collections.abc import Callable
from concurrent.futures import as_completed
from dataclasses import dataclass, field
from pathlib import Path

from .. import __version__
from ..errors import ConfigError
from ..output.files import atomic_write
from ..output.render import available_cpus
from .inputs import Refusal, load_each, scenario_paths
from .pool import make_pool, worker_task

INDEX = "index.json"


@dataclass
class Outcome:
    """What happened to one scenario."""

    name: str
    source: str
    files: list[Path] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    error: str | None = None


@dataclass
class Report:
    """The result of a batch: one outcome per scenario, in a stable order."""

    out: Path
    outcomes: list[Outcome]

    @property
    def failures(self) -> list[Outcome]:
        return [o for o in self.outcomes if o.error is not None]


# --------------------------------------------------------------------------- pool tasks
# Module-level functions, so that the pool can pickle them; they never raise, so that an
# exception type that does not pickle cannot take the batch down.


def _member_task(member):
    from .run import study_member

    with worker_task():
        try:
            return study_member(member), None
        except Exception as exc:  # reported per scenario, never lost
            return None, _message(exc)


def _sample_task(batch):
    from .sample import run_batch

    with worker_task():
        try:
            return run_batch(batch), None
        except Exception as exc:  # reported per scenario, never lost
            return None, _message(exc)


def _scenario_task(scenario, out: str, study):
    from .run import run_all

    with worker_task():
        try:
            paths, warnings = run_all(scenario, Path(out), study=study)
            return [str(p) for p in paths], warnings, None
        except Exception as exc:  # reported per scenario, never lost
            return [], [], _message(exc)


def _message(exc: BaseException) -> str:
    if isinstance(exc, ConfigError):
        return "; ".join(p.format(exc.source) for p in exc.problems)
    text = str(exc) or type(exc).__name__
    from ..errors import OutputError
    from ..simulation import SimulationDiverged

    if isinstance(exc, (SimulationDiverged, OutputError, ValueError)):
        return text
    return f"internal error ({type(exc).__name__}): {text}"


# --------------------------------------------------------------------------- workers, signals
# The terminal sends Ctrl-C's SIGINT to every process of the group: workers ignore it, and the
# parent alone stops the batch. A worker stops on SIGTERM, which the parent sends when it is
# interrupted or terminated, and the kernel sends when the parent dies (PR_SET_PDEATHSIG on
# Linux; elsewhere a thread watches for a new parent id). A worker in a task unwinds first,
# so that the file writer removes its temporaries, with :data:`STOP_GRACE` to do it.


# --------------------------------------------------------------------------- the batch


def run(
    paths: list[Path],
    out: Path,
    jobs: int | None = None,
    progress: Callable[[Outcome, int, int], None] | None = None,
    overrides=(),
    scheduler: str | None = None,
) -> Report:
    """Run every analysis of every scenario under ``paths`` into ``out``; write ``index.json``.

    ``overrides`` (``--set KEY=VALUE``) are set in every file; a file they do not fit is
    that scenario's failure, as a bad file is.

    A scenario that fails (bad file, diverging method, unwritable folder) is recorded in the
    report and the others go on. ``progress(outcome, done, total)`` is called as each
    scenario finishes. ``scheduler`` (a Dask address, ``tcp://HOST:8786``) sends the member
    batches of sampled studies to that cluster (see :mod:`.cluster`); the rest runs here.
    """
    from ..output.paths import check_output_folder
    from .sample import batches, gather

    check_output_folder(out)  # a bad --out is refused now, not once per scenario at the end
    cluster = None
    if scheduler:
        from .cluster import DaskPool

        cluster = DaskPool(scheduler)  # an unreachable one is refused before any work
    jobs = jobs or available_cpus()
    files = scenario_paths(paths)
    outcomes: dict[str, Outcome] = {}
    scenarios = []
    for path, loaded in load_each(files, overrides=overrides):
        if isinstance(loaded, Refusal):
            outcomes[str(path)] = Outcome(loaded.name, str(path), error="; ".join(loaded.lines))
            continue
        scenarios.append(loaded)
        outcomes[str(path)] = Outcome(loaded.name, str(path))
    total = len(outcomes)
    done = 0

    def finished(outcome: Outcome):
        nonlocal done
        done += 1
        if progress is not None:
            progress(outcome, done, total)

    for outcome in outcomes.values():
        if outcome.error is not None:
            finished(outcome)

    sampled = [s for s in scenarios if s.study is not None and s.study.sample is not None]
    work = {s.source: batches(s) for s in sampled}
    tasks = len(scenarios) + (0 if cluster else sum(len(w) for w in work.values()))
    pool = make_pool(min(jobs, max(tasks, 1)))
    try:
        # a sample's batches first, on the cluster when there is one, in batch order
        submit = (cluster or pool).submit
        samples = {source: [submit(_sample_task, b) for b in w] for source, w in work.items()}
        # members first, then every scenario that needs nothing else, then the studies
        members = {
            s.source: [
                (values, pool.submit(_member_task, member)) for values, member in s.study_members()
            ]
            for s in scenarios
            if s.study is not None and s.study.sample is None
        }
        pending = {
            pool.submit(_scenario_task, s, str(out), None): outcomes[s.source]
            for s in scenarios
            if s.study is None
        }
        for scenario in sampled:
            outcome = outcomes[scenario.source]
            results = []
            for batch, future in zip(work[scenario.source], samples[scenario.source]):
                try:
                    result, error = future.result()
                except Exception as exc:  # a batch the cluster gave up on (KilledWorker)
                    result, error = None, f"the batch was lost ({type(exc).__name__}: {exc})"
                if error is not None:
                    first = batch.start + 1
                    outcome.error = (
                        f"study members {first:,} to {first + len(batch.M) - 1:,}: {error}"
                    )
                    finished(outcome)
                    break
                results.append(result)
            else:
                study = gather(scenario, results)
                pending[pool.submit(_scenario_task, scenario, str(out), study)] = outcome
        for scenario in (s for s in scenarios if s.study is not None and s.study.sample is None):
            outcome = outcomes[scenario.source]
            study = []
            for values, future in members[scenario.source]:
                result, error = future.result()
                if error is not None:
                    outcome.error = f"study member {values}: {error}"
                    finished(outcome)
                    break
                study.append((values, *result))
            else:
                pending[pool.submit(_scenario_task, scenario, str(out), study)] = outcome
        for future in as_completed(pending):
            outcome = pending[future]
            written, warnings, error = future.result()
            outcome.files = [Path(p) for p in written]
            outcome.warnings = warnings
            outcome.error = error
            finished(outcome)
    except BaseException:  # Ctrl-C, SIGTERM: stop the workers now, not after their tasks
        pool.stop()
        raise
    finally:
        if cluster is not None:
            cluster.close()
    pool.shutdown()

    report = Report(out, list(outcomes.values()))
    if report.outcomes:  # a batch that failed whole says so in its index too
        atomic_write(out / INDEX, index_bytes(report, _entries_kept(out / INDEX, report)))
    return report


def _entries_kept(index: Path, report: Report) -> list[dict]:
    """The entries of an earlier ``index.json`` for scenarios this batch did not run (by
    name and by source), so that ``batch one.yaml`` does not drop the others' listing;
    none when it cannot be read (``--check`` then verifies what is listed)."""
    names = {o.name for o in report.outcomes}
    sources = {o.source for o in report.outcomes}
    try:
        entries = json.loads(index.read_text(encoding="utf-8"))["scenarios"]
        return [
            e
            for e in entries
            if isinstance(e, dict)
            and isinstance(e.get("name"), str)
            and e["name"] not in names
            and e.get("source") not in sources
        ]
    except (OSError, ValueError, RecursionError, KeyError, TypeError):
        return []


def index_bytes(report: Report, kept: list[dict] = ()) -> bytes:
    """``index.json``: every scenario with its files (relative to the folder) and sha256,
    and the ``kept`` entries of scenarios an earlier batch ran, all sorted by name."""
    from ..output.tables import json_bytes

    entries = list(kept)
    for outcome in report.outcomes:
        files = [
            {"path": p.relative_to(report.out).as_posix(), "sha256": _sha256(p)}
            for p in sorted(outcome.files)
        ]
        entries.append(
            {"name": outcome.name, "source": outcome.source, "files": files, "error": outcome.error}
        )
    entries.sort(key=lambda e: e["name"])
    return json_bytes({"springmass_version": __version__, "scenarios": entries})


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


# --------------------------------------------------------------------------- --check


def is_terminal() -> bool:
    return sys.stderr.isatty()
