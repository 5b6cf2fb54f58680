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
import math
import os
import signal
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

from . import __version__
from .errors import ConfigError, cut
from .inputs import file_identity, load_file, scenario_paths
from .output.files import atomic_write
from .output.render import available_cpus

#: Two numbers match when ``|a - b| <= RTOL * max(|a|, |b|) + ATOL * S`` where ``S`` is the
#: largest magnitude in that CSV column (1 for JSON values): a platform's last-bit
#: differences pass, a changed result does not.
RTOL = 1e-9
ATOL = 1e-12
#: PNGs match when their bytes do, or when no decoded channel value differs by more than
#: :data:`PNG_TOLERANCE` (of 1) in more than :data:`PNG_PIXEL_SHARE` of the pixels.
PNG_TOLERANCE = 2 / 255
PNG_PIXEL_SHARE = 1e-3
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
    from .runner import study_member

    with _task():
        try:
            return study_member(member), None
        except Exception as exc:  # reported per scenario, never lost
            return None, _message(exc)


def _scenario_task(scenario, out: str, study):
    from .runner import run_all

    with _task():
        try:
            paths, warnings = run_all(scenario, Path(out), study=study)
            return [str(p) for p in paths], warnings, None
        except Exception as exc:  # reported per scenario, never lost
            return [], [], _message(exc)


def _message(exc: BaseException) -> str:
    if isinstance(exc, ConfigError):
        return "; ".join(p.format(exc.source) for p in exc.problems)
    text = str(exc) or type(exc).__name__
    from .errors import OutputError
    from .simulation import SimulationDiverged

    if isinstance(exc, (SimulationDiverged, OutputError, ValueError)):
        return text
    return f"internal error ({type(exc).__name__}): {text}"


# --------------------------------------------------------------------------- workers, signals
# The terminal sends Ctrl-C's SIGINT to every process of the group: workers ignore it, and the
# parent alone stops the batch. A worker stops on SIGTERM, which the parent sends when it is
# interrupted or terminated, and the kernel sends when the parent dies (PR_SET_PDEATHSIG on
# Linux; elsewhere a thread watches for a new parent id). A worker in a task unwinds first,
# so that the file writer removes its temporaries, with :data:`STOP_GRACE` to do it.

#: Seconds a stopping worker has to unwind its task before it exits regardless.
STOP_GRACE = 0.5
#: Seconds between two looks at the parent's id, where the kernel cannot watch it.
PARENT_POLL = 0.5
_HELD = {signal.SIGINT, signal.SIGTERM}


class _Stopped(BaseException):
    """Raised in a worker's task by SIGTERM; ends the worker (see :class:`_task`)."""


_busy = False  # this worker is inside a task
_stopping = False  # this worker received SIGTERM


def _worker_stop(signum, frame) -> None:
    global _stopping
    _stopping = True
    if not _busy:
        os._exit(128 + signum)
    threading.Timer(STOP_GRACE, os._exit, (128 + signum,)).start()
    raise _Stopped(128 + signum)


class _task:
    """Around a task in a worker: none starts once stopping; a stopped one ends the process
    (left to the pool, the exception would be sent back and the next task taken)."""

    def __enter__(self):
        global _busy
        if _stopping:
            os._exit(128 + signal.SIGTERM)
        _busy = True

    def __exit__(self, kind, exc, tb):
        global _busy
        _busy = False
        if isinstance(exc, _Stopped):
            os._exit(exc.args[0])
        return False


def _worker_init(parent: int) -> None:
    """A pool worker's first act: its signal handling, and to die with ``parent``."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _worker_stop)
    watched = _die_with_parent()
    if hasattr(signal, "pthread_sigmask"):  # held by the parent around the fork
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _HELD)
    if os.getppid() != parent:  # the parent died before the kernel watched it
        os._exit(128 + signal.SIGTERM)
    if not watched:
        threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()


def _die_with_parent() -> bool:
    """Ask the kernel for SIGTERM when the parent dies; whether it will."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        pr_set_pdeathsig = 1
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(pr_set_pdeathsig, int(signal.SIGTERM), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(PARENT_POLL)
    os.kill(os.getpid(), signal.SIGTERM)


class _signals_held:
    """Hold SIGINT and SIGTERM in this thread (a fork inherits the mask: the workers are
    born with them held until :func:`_worker_init` sets their handling)."""

    def __enter__(self):
        if hasattr(signal, "pthread_sigmask"):
            self.before = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD)

    def __exit__(self, *exc):
        if hasattr(signal, "pthread_sigmask"):
            signal.pthread_sigmask(signal.SIG_SETMASK, self.before)
        return False


class _InlinePool:
    """The pool's interface, run in this process (``--jobs 1``: no fork, same results)."""

    def submit(self, fn, *args) -> Future:
        future: Future = Future()
        future.set_result(fn(*args))
        return future

    def stop(self):
        pass

    def shutdown(self):
        pass


class _Pool:
    """A process pool whose workers all start at once (forked while signals are held) and
    that can be stopped at once."""

    def __init__(self, jobs: int):
        import multiprocessing

        # Imported before forking, so that no worker pays for them again.
        import matplotlib.backends.backend_agg  # noqa: F401
        import scipy.integrate  # noqa: F401

        from . import frequency, runner  # noqa: F401
        from .output import figures  # noqa: F401

        methods = multiprocessing.get_all_start_methods()
        context = multiprocessing.get_context("fork" if "fork" in methods else None)
        self.executor = ProcessPoolExecutor(
            max_workers=jobs, mp_context=context, initializer=_worker_init, initargs=(os.getpid(),)
        )
        self.processes = []
        try:
            with _signals_held():
                self.executor.submit(int)  # a forking pool starts every worker at the first
                self.processes = list(self.executor._processes.values())
        except BaseException:  # a signal held during the fork arrives as the hold ends
            self.stop()
            raise

    def submit(self, fn, *args) -> Future:
        return self.executor.submit(fn, *args)

    def stop(self) -> None:
        """Cancel every queued task and end the workers now (a SIGTERM or Ctrl-C reaches
        this process only; left alone, workers would finish their tasks and take more)."""
        self.executor.shutdown(wait=False, cancel_futures=True)
        for process in self.processes:
            process.terminate()
        deadline = time.monotonic() + STOP_GRACE + 0.2
        for process in self.processes:
            process.join(max(deadline - time.monotonic(), 0.0))
        for process in self.processes:
            if process.is_alive():
                process.kill()
                process.join(0.5)

    def shutdown(self) -> None:
        self.executor.shutdown()


def _pool(jobs: int):
    return _InlinePool() if jobs <= 1 else _Pool(jobs)


# --------------------------------------------------------------------------- the batch


def run(
    paths: list[Path],
    out: Path,
    jobs: int | None = None,
    progress: Callable[[Outcome, int, int], None] | None = None,
) -> Report:
    """Run every analysis of every scenario under ``paths`` into ``out``; write ``index.json``.

    A scenario that fails (bad file, diverging method, unwritable folder) is recorded in the
    report and the others go on. ``progress(outcome, done, total)`` is called as each
    scenario finishes.
    """
    from .output.paths import check_output_folder
    from .scenario import name_clash

    check_output_folder(out)  # a bad --out is refused now, not once per scenario at the end
    jobs = jobs or available_cpus()
    files = scenario_paths(paths)
    outcomes: dict[str, Outcome] = {}
    scenarios = []
    for path in files:
        try:
            scenario = load_file(path)
        except ConfigError as exc:
            outcomes[str(path)] = Outcome(path.stem, str(path), error=_message(exc))
            continue
        clash = name_clash(scenario, scenarios)
        if clash is not None:
            outcomes[str(path)] = Outcome(scenario.name, str(path), error=clash)
            continue
        scenarios.append(scenario)
        outcomes[str(path)] = Outcome(scenario.name, str(path))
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

    pool = _pool(min(jobs, max(len(scenarios), 1)))
    try:
        # members first, then every scenario that needs nothing else, then the studies
        members = {
            s.source: [
                (values, pool.submit(_member_task, member)) for values, member in s.study_members()
            ]
            for s in scenarios
            if s.study is not None
        }
        pending = {
            pool.submit(_scenario_task, s, str(out), None): outcomes[s.source]
            for s in scenarios
            if s.study is None
        }
        for scenario in (s for s in scenarios if s.study is not None):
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
    from .output.tables import json_bytes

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


def check(
    paths: list[Path], out: Path, jobs: int | None = None, progress=None
) -> tuple[Report, list[str]]:
    """Regenerate into a temporary folder and compare with ``out``; ``out`` is not touched.

    Returns the regeneration's report and one line per difference: a file that differs
    (saying what differs first), one missing from ``out`` or unreadable there, and every
    way ``out``'s ``index.json`` fails to describe the files (see :func:`_check_index`).
    """
    with tempfile.TemporaryDirectory(prefix="springmass-check-") as tmp:
        fresh = Path(tmp)
        report = run(paths, fresh, jobs, progress)
        differences = []
        produced = set()
        for outcome in report.outcomes:
            for new in outcome.files:
                relative = new.relative_to(fresh)
                produced.add(relative.as_posix())
                old = out / relative
                if not old.exists() and not old.is_symlink():
                    differences.append(f"{old}: missing (not generated yet?)")
                    continue
                why = file_difference(old, new)
                if why:
                    differences.append(f"{old}: {why}")
        differences += _check_index(out, paths, produced)
    return report, differences


def _check_index(out: Path, paths: list[Path], produced: set[str]) -> list[str]:
    """How ``out``'s ``index.json`` fails to describe the files: unreadable or missing; a
    file produced but not listed, or listed but no longer produced; a listed sha256 that is
    not the file's. Only the scenarios that ``paths`` cover are looked at (see
    :func:`_covers`): checking one scenario of a project says nothing of the others."""
    where = out / INDEX
    try:
        listed = _indexed_files(where, _covers(paths))
    except _Unreadable as exc:
        return [f"{where}: {exc}"]
    differences = [f"{out / p}: not listed in {INDEX}" for p in sorted(produced - listed.keys())]
    differences += [
        f"{out / p}: listed in {INDEX} but no longer produced"
        for p in sorted(listed.keys() - produced)
    ]
    for path in sorted(produced & listed.keys()):
        try:
            digest = hashlib.sha256(_read_file(out / path)).hexdigest()
        except _Unreadable:
            continue  # reported with the file's comparison
        if digest != listed[path]:
            differences.append(
                f"{where}: lists sha256 {_short(listed[path], 19)} for {path}, "
                f"the file's is {digest[:16]}..."
            )
    return differences


def _covers(paths: list[Path]) -> Callable[[str], bool]:
    """Whether ``paths`` cover a scenario source listed in an index: one of the files
    checked, a file in a folder checked, or a file that no longer exists."""
    files = {file_identity(p) for p in scenario_paths(paths)}
    folders = {file_identity(p) for p in paths if p.is_dir()}

    def covered(source: str) -> bool:
        path = Path(source)
        if not path.exists():
            return True
        found = file_identity(path)
        return found in files or found.parent in folders

    return covered


def _indexed_files(index: Path, covered: Callable[[str], bool]) -> dict[str, str]:
    """``{path: sha256}`` of the files ``index`` lists for the scenarios ``covered``;
    :class:`_Unreadable` saying why when it cannot be read or is not laid out as written."""
    if not index.exists() and not index.is_symlink():
        raise _Unreadable("missing; `springmass batch` writes it with the files")
    try:
        data = json.loads(_read_file(index))
    except (ValueError, RecursionError) as exc:
        raise _Unreadable(f"is not valid JSON ({_short(exc)})") from None
    listed = {}
    try:
        for scenario in data["scenarios"]:
            if covered(scenario["source"]):
                for entry in scenario["files"]:
                    listed[str(entry["path"])] = str(entry["sha256"])
    except (KeyError, TypeError, AttributeError) as exc:
        raise _Unreadable(
            f"is not laid out as springmass writes it ({type(exc).__name__}: {_short(exc)})"
        ) from None
    return listed


class _Unreadable(Exception):
    """A file on disk that cannot be compared; the message says why."""


def _short(exc: BaseException, chars: int = 120) -> str:
    return cut(str(exc) or type(exc).__name__, chars)


def _read_file(path: Path) -> bytes:
    """``path``'s bytes; :class:`_Unreadable` saying why when it is no regular file (a
    folder, a pipe that would never end, a link leading nowhere) or cannot be read."""
    import stat

    try:
        mode = os.stat(path).st_mode
        if stat.S_ISDIR(mode):
            raise _Unreadable("is a folder, not a file")
        if not stat.S_ISREG(mode):
            raise _Unreadable("is not a regular file (a pipe, socket or device)")
        return path.read_bytes()
    except OSError as exc:
        raise _Unreadable(f"cannot be read ({exc.strerror or exc})") from None


def file_difference(old: Path, new: Path) -> str | None:
    """Why ``old`` and ``new`` differ beyond tolerance, or ``None`` when they match; a file
    that cannot be read, or is not of the type its name says, is a difference saying so."""
    try:
        a = _read_file(old)
    except _Unreadable as exc:
        return str(exc)
    b = new.read_bytes()
    if a == b:
        return None
    suffix = new.suffix
    try:
        if suffix == ".csv":
            return _compare_csv(_text(a), b.decode())
        if suffix == ".json":
            return _compare_json(_json(a), json.loads(b), "")
        if suffix == ".png":
            return _compare_png(a, b)
    except _Unreadable as exc:
        return str(exc)
    return "bytes differ"


def _text(data: bytes) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        byte = f"0x{data[exc.start]:02x} at offset {exc.start}"
        raise _Unreadable(f"is not UTF-8 text ({byte})") from None


def _json(data: bytes):
    try:
        return json.loads(_text(data))
    except (ValueError, RecursionError) as exc:
        raise _Unreadable(f"is not valid JSON ({_short(exc)})") from None


def _close(a: float, b: float, scale: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= RTOL * max(abs(a), abs(b)) + ATOL * scale


def _compare_csv(a: str, b: str) -> str | None:
    rows_a = [line.split(",") for line in a.splitlines()]
    rows_b = [line.split(",") for line in b.splitlines()]
    if rows_a[:1] != rows_b[:1]:
        return f"header differs: {rows_a[0] if rows_a else []} vs {rows_b[0] if rows_b else []}"
    if len(rows_a) != len(rows_b):
        return f"{len(rows_a) - 1} rows vs {len(rows_b) - 1} regenerated"
    header = rows_a[0]
    for row, fields in enumerate(rows_a[1:], start=2):
        if len(fields) != len(header):
            return f"line {row} has {len(fields)} fields, the header {len(header)}"
    values_a = _numbers(rows_a, header)
    values_b = _numbers(rows_b, header)
    for column, name in enumerate(header):
        scale = max((abs(r[column]) for r in values_a if math.isfinite(r[column])), default=1.0)
        for row, (ra, rb) in enumerate(zip(values_a, values_b), start=2):
            if not _close(ra[column], rb[column], scale):
                return f"line {row}, column {name}: {ra[column]!r} vs {rb[column]!r} regenerated"
    return None


def _numbers(rows: list[list[str]], header: list[str]) -> list[list[float]]:
    """The values of a CSV's rows below its header; :class:`_Unreadable` naming the first
    cell that is not a number."""
    values = []
    for row, fields in enumerate(rows[1:], start=2):
        try:
            values.append([float(v) for v in fields])
        except ValueError:
            column, cell = next((i, v) for i, v in enumerate(fields) if not _is_number(v))
            raise _Unreadable(
                f"line {row}, column {header[column]}: {_short(repr(cell), 40)} is not a number"
            ) from None
    return values


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _json_type(value) -> str:
    """The JSON type of a decoded value (``true`` is a boolean, not the number 1)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, (int, float)):
        return "number"
    if isinstance(value, str):
        return "string"
    return "array" if isinstance(value, list) else "object"


def _show(value) -> str:
    """A JSON value as written, cut short."""
    return _short(json.dumps(value), 60)


def _compare_json(a, b, where: str) -> str | None:
    kind_a, kind_b = _json_type(a), _json_type(b)
    if kind_a != kind_b:
        return f"{where or 'top level'}: {_show(a)} ({kind_a}) vs {_show(b)} ({kind_b}) regenerated"
    if kind_a == "object":
        if a.keys() != b.keys():
            return f"{where or 'top level'}: keys differ ({sorted(a.keys() ^ b.keys())})"
        for key in a:
            why = _compare_json(a[key], b[key], f"{where}.{key}" if where else key)
            if why:
                return why
        return None
    if kind_a == "array":
        if len(a) != len(b):
            return f"{where or 'top level'}: {len(a)} entries vs {len(b)} regenerated"
        for i, (x, y) in enumerate(zip(a, b)):
            why = _compare_json(x, y, f"{where}[{i}]")
            if why:
                return why
        return None
    if kind_a == "number":
        same = _close(float(a), float(b), 1.0)
    else:
        same = a == b
    return None if same else f"{where or 'top level'}: {_show(a)} vs {_show(b)} regenerated"


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _image(data: bytes):
    """``(mode, channels, (width, height), pixels)`` of a PNG's bytes, pixels as RGBA in
    [0, 1]; :class:`_Unreadable` when they are not a whole PNG."""
    import io

    import numpy as np
    from PIL import Image

    if not data.startswith(PNG_SIGNATURE):
        raise _Unreadable(f"is not a PNG (it starts with {data[:8]!r})")
    try:
        with Image.open(io.BytesIO(data)) as image:
            image.load()
            rgba = np.asarray(image.convert("RGBA"), dtype=float) / 255.0
            return image.mode, len(image.getbands()), image.size, rgba
    except Exception as exc:  # Pillow raises OSError, SyntaxError, ValueError, zlib.error...
        raise _Unreadable(f"is not a whole PNG ({_short(exc)})") from None


def _compare_png(a: bytes, b: bytes) -> str | None:
    import numpy as np

    mode_a, channels_a, size_a, pixels_a = _image(a)
    mode_b, channels_b, size_b, pixels_b = _image(b)
    if mode_a != mode_b:
        return (
            f"image mode {mode_a} ({channels_a} channels) vs {mode_b} ({channels_b} channels) "
            "regenerated"
        )
    if size_a != size_b:
        return f"image size {size_a[0]}x{size_a[1]} vs {size_b[0]}x{size_b[1]} regenerated"
    off = np.any(np.abs(pixels_a - pixels_b) > PNG_TOLERANCE, axis=-1)
    share = float(np.mean(off))
    if share > PNG_PIXEL_SHARE:
        return f"{share:.2%} of the pixels differ"
    return None


def is_terminal() -> bool:
    return sys.stderr.isatty()
