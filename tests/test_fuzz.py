"""Fuzzing the command line with mutated scenario files (hypothesis).

Every shipped ``configs/*.yaml`` (plus a few N-DOF and sweep seeds) is loaded with
``yaml.safe_load`` and mutated: keys deleted or renamed, values swapped for other types
(text, booleans, null, lists, mappings), extreme numbers (1e300, 1e-300, -0.0, 0, nan, inf,
huge integers), values wrapped in lists or mappings, sections duplicated, extra keys added;
the result is written with ``yaml.safe_dump`` and sometimes corrupted as text (truncated,
random characters inserted, a line duplicated or dropped).

Each document goes through ``springmass validate`` and ``springmass run`` (and
``springmass sweep`` when it has a ``sweep:`` section), which must either

* exit 0 and write their files (for ``run``: ``timeseries.csv``, ``summary.json`` and PNGs), or
* exit 2 (bad input) or 1 (a numerical failure, whose message says ``at t = ...``) with
  ``error: ...`` lines and no traceback,

never raise, and never hang (each command runs under a wall-clock alarm).

Speed. Rasterising the PNGs costs ~0.25 s each, so most examples replace
``plots.save_figure`` by a stub (the figures are still built, so the plotting code still sees
every value); the strategy renders for real in a small share of examples. Valid documents
whose run would be long (over ``MAX_RUN_POINTS`` output rows, or an adaptive solver over
more than ``MAX_ADAPTIVE_RADIANS`` radians of the fastest motion, where scipy's explicit
solvers take minutes: see ``test_adaptive_solver_is_bounded``) are only validated.

Bugs it found are fixed; each keeps its minimal reproducer below as a regression test.
``--hypothesis-show-statistics`` shows how often each was hit, and how many documents were
valid.
"""

from __future__ import annotations

import contextlib
import copy
import json
import math
import os
import re
import signal
import string
import tempfile
import time
import traceback
from datetime import timedelta
from pathlib import Path
from unittest import mock

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import event as _event
from hypothesis import strategies as st
from hypothesis.errors import InvalidArgument
from typer.testing import CliRunner

from springmass.cli import app
from springmass.output import plots

ROOT = Path(__file__).parent.parent
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))
runner = CliRunner()

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning", "ignore::UserWarning")

#: Largest ``points x initial states`` a fuzzed run may have (else it is only validated).
MAX_RUN_POINTS = 5_000
#: Largest ``omega_max x duration x initial states`` for an adaptive solver.
MAX_ADAPTIVE_RADIANS = 2_000.0
#: Largest sweep grid run by the fuzz test.
MAX_SWEEP_POINTS = 20_000
#: Wall-clock limit of one command [s]: beyond it the command counts as hung.
HANG_SECONDS = 20.0
#: About one example in this many rasterises its PNGs for real (~1 s each time).
RENDER_ONE_IN = 300
ADAPTIVE = {"rk45", "dop853", "radau", "lsoda"}

# ---------------------------------------------------------------- seeds

EXTRA_SEEDS = [
    {
        "name": "chain",
        "system": {
            "chain": {
                "masses": [1.0, 2.0, 1.0],
                "springs": [1.0, 2.0, 2.0, 1.0],
                "dampers": [0.01, 0.0, 0.0, 0.01],
            }
        },
        "forcing": {"amplitude": [1.0, 0.0, 0.0], "frequency": 0.8},
        "initial": {"displacement": [0.1, 0.0, -0.1]},
        "simulation": {"duration": 20.0, "step": 0.02, "integrator": "newmark"},
    },
    {
        "system": {
            "mass": [[2.0, 0.0], [0.0, 1.0]],
            "stiffness": [[3.0, -1.0], [-1.0, 1.0]],
            "damping": {"rayleigh": {"alpha": 0.01, "beta": 0.02}},
        },
        "forcing": {"amplitude": [1.0, 0.5], "frequency_ratio": 1.2, "phase": 30.0},
        "simulation": {"duration": 10.0, "step": 0.01, "integrator": "rk45", "rtol": 1e-6},
    },
    {
        "system": {
            "mass": [[1.0, 0.0], [0.0, 1.0]],
            "stiffness": [[2.0, -1.0], [-1.0, 2.0]],
            "damping": {"modal": [0.02, 0.05]},
        },
        "initial": [{"displacement": [1.0, 0.0]}, {"velocity": [0.0, 1.0]}],
        "simulation": {"duration": 10.0, "step": 0.05, "integrator": "verlet"},
    },
    {
        "system": {"natural_frequency": 2.0, "damping_ratio": 0.05},
        "forcing": {"amplitude": 1.0},
        "sweep": {"ratio": {"start": 0.1, "stop": 3.0, "points": 200, "spacing": "log"}},
    },
]
#: Seeds run at most this many steps: the shipped 1,000-15,000-step runs cost ~0.3 s each in
#: CSV formatting alone, and a mutation can still lengthen a run (up to ``MAX_RUN_POINTS``).
SEED_STEPS = 200


def _shortened(doc: dict) -> dict:
    sim = doc.get("simulation")
    if sim:
        sim["duration"] = min(sim["duration"], SEED_STEPS * sim["step"])
    return doc


SEEDS = [_shortened(yaml.safe_load(p.read_text())) for p in CONFIGS] + EXTRA_SEEDS

# ---------------------------------------------------------------- strategies

KEYS = [
    "name",
    "title",
    "system",
    "mass",
    "damping",
    "stiffness",
    "natural_frequency",
    "damping_ratio",
    "chain",
    "masses",
    "springs",
    "dampers",
    "rayleigh",
    "alpha",
    "beta",
    "modal",
    "forcing",
    "amplitude",
    "frequency",
    "frequency_ratio",
    "phase",
    "initial",
    "displacement",
    "velocity",
    "simulation",
    "duration",
    "step",
    "integrator",
    "rtol",
    "atol",
    "sweep",
    "ratio",
    "start",
    "stop",
    "points",
    "spacing",
    "reference",
    "study",
    "vary",
]
WORDS = [
    "euler",
    "euler-cromer",
    "rk2",
    "rk4",
    "verlet",
    "newmark",
    "rk45",
    "dop853",
    "radau",
    "lsoda",
    "exact",
    "linear",
    "log",
    "..",
    "../../x",
    "/abs",
    "a/b",
    "a\\b",
    "",
    "1.0",
    "nan",
    "1e3",
    "yes",
    "null",
    "~",
    "Ω",
]
EXTREME_NUMBERS = [
    0,
    0.0,
    -0.0,
    1,
    -1,
    2,
    0.5,
    1e300,
    -1e300,
    1e-300,
    -1e-300,
    1e308,
    5e-324,
    1e6,
    1e-6,
    1e-9,
    1e12,
    10**12,
    2**63,
    10**30,
    math.nan,
    math.inf,
    -math.inf,
]
FACTORS = [1e300, 1e-300, 1e12, 1e-12, 1e3, 1e-3, 10.0, 0.1, -1.0, 0.0, -0.0, math.sqrt(2)]

scalars = st.one_of(
    st.sampled_from(EXTREME_NUMBERS),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**6), 10**6),
    st.booleans(),
    st.none(),
    st.sampled_from(WORDS),
    st.text(max_size=6),
)
values = st.recursive(
    scalars,
    lambda inner: (
        st.lists(inner, max_size=3)
        | st.dictionaries(st.sampled_from(KEYS) | st.text(max_size=5), inner, max_size=3)
    ),
    max_leaves=6,
)


def _nodes(doc, path=()):
    """Every (path, value) below the root, depth first."""
    if isinstance(doc, dict):
        items = doc.items()
    elif isinstance(doc, list):
        items = enumerate(doc)
    else:
        return
    for key, value in items:
        yield path + (key,), value
        yield from _nodes(value, path + (key,))


def _parent(doc, path):
    for key in path[:-1]:
        doc = doc[key]
    return doc


def _set(doc, path, value):
    if not path:
        return value
    _parent(doc, path)[path[-1]] = value
    return doc


@st.composite
def mutated(draw, doc):
    """``doc`` after one mutation."""
    nodes = list(_nodes(doc))
    kind = draw(
        st.sampled_from(
            [
                "delete",
                "replace",
                "scale",
                "wrap",
                "unwrap",
                "duplicate",
                "extra",
                "rename",
                "resize",
            ]
        )
    )
    if not nodes or not isinstance(doc, dict):
        kind = "extra" if isinstance(doc, dict) else "replace"
    if kind == "extra":
        dicts = [()] + [p for p, v in nodes if isinstance(v, dict)]
        where = draw(st.sampled_from(dicts))
        target = _parent(doc, where + ("",)) if where else doc
        if isinstance(target, dict):
            target[draw(st.sampled_from(KEYS) | st.text(max_size=8))] = draw(values)
        return doc
    if kind == "duplicate":
        top = list(doc)
        if top:
            source = draw(st.sampled_from(top))
            target = draw(
                st.sampled_from(KEYS[:1] + ["system", "forcing", "initial", "simulation", "sweep"])
            )
            where = draw(st.sampled_from([()] + [p for p, v in nodes if isinstance(v, dict)]))
            holder = _parent(doc, where + ("",)) if where else doc
            holder[target] = copy.deepcopy(doc[source])
        return doc
    path, value = draw(st.sampled_from(nodes))
    if kind == "delete":
        parent = _parent(doc, path)
        del parent[path[-1]]
    elif kind == "replace":
        _set(doc, path, draw(values))
    elif kind == "scale":
        numeric = [
            (p, v) for p, v in nodes if isinstance(v, (int, float)) and not isinstance(v, bool)
        ]
        if numeric:
            path, value = draw(st.sampled_from(numeric))
            factor = draw(st.sampled_from(FACTORS))
            try:
                _set(doc, path, value * factor)
            except OverflowError:
                _set(doc, path, math.inf)
    elif kind == "wrap":
        _set(
            doc,
            path,
            draw(
                st.sampled_from(
                    [[value], [[value]], {"value": value}, {draw(st.sampled_from(KEYS)): value}]
                )
            ),
        )
    elif kind == "unwrap":
        if isinstance(value, list) and value:
            _set(doc, path, value[0])
        elif isinstance(value, dict) and value:
            _set(doc, path, next(iter(value.values())))
    elif kind == "rename":
        parent = _parent(doc, path)
        if isinstance(parent, dict):
            key = path[-1]
            new = draw(
                st.sampled_from(
                    [key[:-1], key + "s", key.upper(), key.replace("_", "-"), " " + key] + KEYS
                )
            )
            parent[new] = parent.pop(key)
    elif kind == "resize":
        if isinstance(value, list):
            if value and draw(st.booleans()):
                value.pop(draw(st.integers(0, len(value) - 1)))
            else:
                value.append(copy.deepcopy(value[0]) if value else draw(values))
    return doc


CORRUPTION_CHARS = ":{}[]-&*!#%@`|>'\",?\n\t \\" + string.ascii_letters + "é€"


@st.composite
def scenario_texts(draw):
    """(YAML text, whether to rasterise the PNGs for real)."""
    doc = copy.deepcopy(draw(st.sampled_from(SEEDS)))
    for _ in range(draw(st.integers(1, 5))):
        doc = draw(mutated(doc))
    text = yaml.safe_dump(
        doc,
        sort_keys=draw(st.booleans()),
        allow_unicode=True,
        default_flow_style=draw(st.sampled_from([None, False, True])),
    )
    corruption = draw(
        st.sampled_from(["none"] * 6 + ["truncate", "insert", "dup-line", "drop-line"])
    )
    if corruption == "truncate":
        text = text[: draw(st.integers(0, len(text)))]
    elif corruption == "insert":
        at = draw(st.integers(0, len(text)))
        text = text[:at] + draw(st.text(CORRUPTION_CHARS, min_size=1, max_size=4)) + text[at:]
    elif corruption in ("dup-line", "drop-line"):
        lines = text.splitlines(keepends=True)
        if lines:
            i = draw(st.integers(0, len(lines) - 1))
            lines[i : i + 1] = [lines[i]] * 2 if corruption == "dup-line" else []
            text = "".join(lines)
    render = draw(st.sampled_from([False] * (RENDER_ONE_IN - 1) + [True]))
    return text, render


# ---------------------------------------------------------------- running


class Hang(BaseException):
    """A command ran past :data:`HANG_SECONDS` (BaseException: nothing in the CLI eats it)."""


@contextlib.contextmanager
def time_limit(seconds: float):
    def alarm(signum, frame):
        raise Hang(f"no answer after {seconds} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _stub_savefig(fig, fname, *args, **kwargs):
    """Stands in for ``plots.save_figure``: the figure was built, it is not rasterised."""
    data = b"\x89PNG\r\n\x1a\n(stub)"
    if hasattr(fname, "write"):
        fname.write(data)
    else:
        Path(fname).write_bytes(data)


def event(what: str) -> None:
    """``hypothesis.event`` that may also be called outside a hypothesis test."""
    with contextlib.suppress(InvalidArgument):
        _event(what)


def invoke(*args):
    # color=True: as on a terminal, where click does not strip ANSI escape sequences
    with time_limit(HANG_SECONDS):
        return runner.invoke(app, [str(a) for a in args], color=True)


#: Characters no output line may carry: C0 and C1 controls (but newline and tab), DEL, and
#: the Unicode line and paragraph separators.
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u2028\u2029]")


def check_result(result, command: str, text: str, path: Path) -> None:
    """The command ended cleanly: 0, or 1/2 with `error:` lines; raise/hang never."""
    context = f"springmass {command} on:\n{text}\n--- output:\n{result.output}"
    exc = result.exception
    if exc is not None and not isinstance(exc, SystemExit):
        detail = "".join(traceback.format_exception(exc))
        raise AssertionError(f"uncaught exception in {context}\n{detail}")
    assert "Traceback" not in result.output, context
    assert result.exit_code in (0, 1, 2), context
    if result.exit_code:
        # bad input: one `error: FILE...` line per problem; numerical failure: `error: ...`
        prefix = f"error: {path}" if result.exit_code == 2 else "error: "
        stderr = [line for line in result.stderr.split("\n") if line.strip()]
        assert stderr and stderr[0].startswith(prefix), context
        clean = not CONTROL.search(result.output) and all(
            line.startswith((prefix, "warning: ")) for line in stderr
        )
        assert clean, context
    if result.exit_code == 1:
        assert "at t =" in result.output, context


def expected_files(result, out: Path) -> set[str]:
    written = [
        Path(line[len("wrote ") :])
        for line in result.stdout.split("\n")
        if line.startswith("wrote ")
    ]
    assert written, result.output
    for path in written:
        assert path.is_file() and path.stat().st_size > 0, path
        assert out in path.parents, f"{path} outside the --out folder {out}"
    return {p.name for p in written}


def _command(command: str, skipped: str, cost, path: Path, out: Path, text: str):
    """Run ``command`` on ``path`` unless ``cost`` says it would take too long; the names of
    the files it wrote when it succeeded, else ``None``."""
    reason = cost(path)
    if reason:
        event(f"{skipped}: {reason}")
        return None
    result = invoke(command, path, "--out", out)
    check_result(result, command, text, path)
    event(f"{command} exit {result.exit_code}")
    return expected_files(result, out) if result.exit_code == 0 else None


def run_cost(path: Path) -> str | None:
    """Why a valid scenario is too long to run in the fuzz test, or None."""
    from springmass.config import load_scenario
    from springmass.modal import modal_analysis

    scenario = load_scenario(path)
    sim = scenario.simulation
    if sim is None:
        return None
    states = len(scenario.initial_states)
    if sim.duration / sim.step * states > MAX_RUN_POINTS:
        return "long run"
    if sim.integrator in ADAPTIVE:
        try:
            system = scenario.system_model()
            omega = float(modal_analysis(system).natural_frequencies[-1])
            force = scenario.force_model(system)
        except Exception:  # a crash there is the CLI's to show, not this estimate's
            return None
        omega = max(omega, force.omega if force is not None else 0.0)
        if omega * sim.duration * states > MAX_ADAPTIVE_RADIANS:
            return "long adaptive run"
    return None


def sweep_cost(path: Path) -> str | None:
    from springmass.config import load_scenario

    sweep = load_scenario(path).sweep
    grid = sweep.ratio or sweep.frequency
    return "long sweep" if grid.points > MAX_SWEEP_POINTS else None


def exercise(text: str, render: bool) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        path = folder / "fuzz.yaml"
        path.write_text(text, encoding="utf-8")
        out = folder / "out"
        patch = (
            contextlib.nullcontext()
            if render
            else mock.patch.object(plots, "save_figure", _stub_savefig)
        )
        with patch:
            validate = invoke("validate", path)
            check_result(validate, "validate", text, path)
            valid = validate.exit_code == 0 and validate.exception is None
            event("valid" if valid else f"validate exit {validate.exit_code}")
            if not valid:
                for args in (("run", path, "--out", out), ("sweep", path, "--out", out)):
                    result = invoke(*args)
                    check_result(result, args[0], text, path)
                    if result.exception is None:
                        assert result.exit_code == 2, result.output
                assert not out.exists(), "a refused scenario wrote files"
                return
            doc = yaml.safe_load(text)
            if "simulation" in doc:
                names = _command("run", "not run", run_cost, path, out, text)
                if names is not None:
                    assert {"timeseries.csv", "summary.json"} <= names, names
                    pngs = [n for n in names if n.endswith(".png")]
                    assert len(pngs) >= 3, names
                    folder_out = next(out.iterdir())
                    json.loads((folder_out / "summary.json").read_text())
                    if render:
                        for name in pngs:
                            assert (folder_out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
            if "sweep" in doc:
                names = _command("sweep", "not swept", sweep_cost, path, out, text)
                if names is not None:
                    assert "summary.json" in names, names


# ---------------------------------------------------------------- the fuzz test


@pytest.fixture(scope="module", autouse=True)
def _warm_up():
    """Import and initialise matplotlib, scipy and the fonts once, outside any deadline."""
    seed = next(s for s in SEEDS if "sweep" in s and "simulation" in s)
    exercise(yaml.safe_dump(seed), render=True)


#: ``SPRINGMASS_FUZZ_EXAMPLES`` overrides the number of examples for local experiments.
EXAMPLES = int(os.environ.get("SPRINGMASS_FUZZ_EXAMPLES", "2000"))


@settings(
    max_examples=EXAMPLES,
    deadline=timedelta(seconds=5),
    derandomize=True,
    database=None,
    suppress_health_check=[
        HealthCheck.too_slow,
        HealthCheck.data_too_large,
        HealthCheck.filter_too_much,
    ],
)
@given(case=scenario_texts())
def test_fuzzed_scenarios_end_cleanly(case):
    text, render = case
    exercise(text, render)


def test_seeds_are_valid_and_run():
    """The unmutated seeds are valid: the fuzz starts from working files."""
    for seed in SEEDS:
        text = yaml.safe_dump(seed)
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "seed.yaml"
            path.write_text(text)
            result = invoke("validate", path)
        assert result.exit_code == 0, result.output
        exercise(text, render=False)


def test_time_limit_catches_a_hang():
    start = time.perf_counter()
    with pytest.raises(Hang), time_limit(0.2):
        while True:
            pass
    assert time.perf_counter() - start < 2


# ---------------------------------------------------------------- regressions: known bugs
# Minimal reproducers of what the fuzz test found. Each must end cleanly (exit 0, or 1/2 with
# an `error:` message) once fixed; until then xfail(strict=True), so a fix is noticed.


def end_cleanly(text: str, *commands: str, seconds: float = HANG_SECONDS):
    """Run ``springmass COMMAND file`` for each command; return the last result.

    Fails on an uncaught exception, a traceback, a hang, or an exit code without an
    ``error:`` message.
    """
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "case.yaml"
        path.write_text(text, encoding="utf-8")
        result = None
        for command in commands:
            args = [command, str(path)] + (
                ["--out", str(Path(tmp) / "out")] if command != "validate" else []
            )
            with time_limit(seconds), mock.patch.object(plots, "save_figure", _stub_savefig):
                result = runner.invoke(app, args, color=True)
            exc = result.exception
            if exc is not None and not isinstance(exc, SystemExit):
                raise AssertionError("".join(traceback.format_exception(exc)))
            assert "Traceback" not in result.output, result.output
            if result.exit_code:
                assert result.stderr.startswith("error: "), result.output
        return result


SIM = "simulation: {duration: 1.0, step: 0.1}\n"
ONE_DOF = "system: {mass: 1, stiffness: 1}\n"

#: (bug id, commands, minimal document, the traceback's last line today)
REGRESSIONS = [
    (
        "natural-frequency-overflow",
        ("validate",),
        "system: {natural_frequency: 1.0e+200}\n" + SIM,
        "OverflowError: (34, 'Numerical result out of range')",
    ),
    (
        "chain-core-error-uncaught",
        ("validate",),
        "system: {chain: {masses: [1.0, 1.0], springs: [1.0e+308, 1.0e+308]}}\n" + SIM,
        "ValueError: `K` must contain only finite numbers",
    ),
    (
        "chain-core-error-uncaught",
        ("validate",),
        "system: {chain: {masses: [1.0, 1.0e+300], springs: [1.0, 1.0]}}\n" + SIM,
        "ValueError: `M` must be positive definite; its smallest eigenvalue is 1",
    ),
    (
        "non-finite-after-validation",
        ("validate", "run"),
        "system: {mass: [[1, 0], [0, 1]], stiffness: [[1.0e+308, 0], [0, 1]]}\n" + SIM,
        "ValueError: array must not contain infs or NaNs",
    ),
    (
        "non-finite-after-validation",
        ("validate", "run"),
        "system: {mass: 1.0e-300, stiffness: 1.0e+300}\n" + SIM,
        "numpy.linalg.LinAlgError: Array must not contain infs or NaNs",
    ),
    (
        "non-finite-after-validation",
        ("validate", "run"),
        "system: {mass: 1, stiffness: 1, damping: 1.0e+300}\ninitial: {displacement: 1}\n"
        "simulation: {duration: 1.0, step: 0.1, integrator: radau}\n",
        "ValueError: array must not contain infs or NaNs",
    ),
    (
        "plot-non-finite-limits",
        ("validate", "run"),
        ONE_DOF + "initial: {displacement: 1.0e+200}\n" + SIM,
        "ValueError: Axis limits cannot be NaN or Inf",
    ),
    (
        "sweep-extrema-zero-division",
        ("validate", "sweep"),
        "system: {mass: 1, stiffness: 1, damping: 0.1}\nforcing: {amplitude: 1.0e+300}\n"
        "sweep: {ratio: {start: 0.1, stop: 3.0}}\n",
        "ZeroDivisionError: 0.0 cannot be raised to a negative power",
    ),
    (
        "sweep-points-unbounded",
        ("validate",),
        ONE_DOF + "forcing: {amplitude: 1}\n"
        "sweep: {ratio: {start: 0.1, stop: 2.0, points: 1000000000000}}\n",
        "numpy._core._exceptions._ArrayMemoryError: Unable to allocate 7.28 TiB for an array",
    ),
]


@pytest.mark.parametrize(
    ("bug", "commands", "text", "last_line"),
    [pytest.param(*case, id=f"{case[0]}-{i}") for i, case in enumerate(REGRESSIONS)],
)
def test_fixed_bug_regression(bug, commands, text, last_line):
    """Each crashed with ``last_line`` before its fix; now it ends cleanly."""
    result = end_cleanly(text, *commands)
    assert result.exit_code in (0, 1, 2)


def test_control_character_in_text_is_bad_input():
    # was: yaml.reader.ReaderError (unacceptable character #x0007), exit 1 with a traceback
    result = end_cleanly("title: bell\x07\nsystem: {mass: 1, stiffness: 1}\n" + SIM, "validate")
    assert result.exit_code == 2 and "U+0007" in result.output


# was: the `[field -> path]` of an unknown key was printed raw, so a key holding a newline
# forged an `error:` line, and CR, C1 controls, U+2028 or ESC sequences reached the terminal
@pytest.mark.parametrize(
    "text",
    [
        pytest.param(ONE_DOF + SIM + '"x\\nerror: forged": 1\n', id="newline-in-key"),
        pytest.param(ONE_DOF + SIM + '"x\\rline": 1\n', id="cr-in-key"),
        pytest.param(ONE_DOF + SIM + '"x\\e[2J": 1\n', id="escape-in-key"),
        pytest.param(ONE_DOF + SIM + '"x\\x85y": 1\n', id="c1-in-key"),
        pytest.param(ONE_DOF + SIM + '"x\\u2028y": 1\n', id="separator-in-key"),
        pytest.param('name: "a\\e[31mred"\n' + ONE_DOF + SIM, id="escape-in-name"),
        pytest.param(
            ONE_DOF + 'simulation: {duration: 1.0, step: 0.1, integrator: "x\\ny"}\n',
            id="newline-in-integrator",
        ),
        pytest.param(ONE_DOF + SIM + 'title: "\\e[2J"\nextra: 1\n', id="escape-in-title"),
    ],
)
def test_raw_text_is_escaped_in_messages(text):
    """Keys and names are shown escaped: no forged `error:` line, no terminal escapes."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "case.yaml"
        path.write_text(text, encoding="utf-8")
        result = runner.invoke(app, ["validate", str(path)], color=True)
    assert result.exit_code == 2, result.output
    lines = result.stderr.split("\n")[:-1]
    assert len(lines) == 1, repr(result.stderr)  # one problem, one line
    assert lines[0].startswith(f"error: {path}:"), repr(result.stderr)
    assert not CONTROL.search(result.stderr), repr(result.stderr)


def test_adaptive_solver_is_bounded():
    # was: rk45/lsoda (and radau at rtol 1e-9) took minutes on a stiff run, with no work
    # limit or hint; now simulation.max_evaluations stops it with a warning
    # Hang: a 1 rad/ms oscillator over 10 s with rk45 does not finish within the limit
    end_cleanly(
        "system: {mass: 1, stiffness: 1.0e+8}\ninitial: {displacement: 1.0}\n"
        "simulation: {duration: 10.0, step: 0.01, integrator: rk45}\n",
        "run",
        seconds=5.0,
    )


@pytest.mark.parametrize("number", ["1e-3", "1.0e3", "1E-3", "-2.5e+2"])
def test_exponent_numbers_are_numbers(number, tmp_path):
    # was: PyYAML's YAML 1.1 resolver read 1e-3 and 1.0e3 as text, and the message said
    # "write numbers without quotes" of a number written without quotes
    from springmass.yaml_source import parse

    data, _ = parse(f"value: {number}\n", "case.yaml")
    assert data["value"] == float(number)
