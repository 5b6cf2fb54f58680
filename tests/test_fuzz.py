"""Fuzzing every command with hostile scenario files written as raw YAML text (hypothesis).

Documents. Every shipped ``configs/*.yaml`` (shortened), a few N-DOF, sweep and study seeds,
and chains of 1 to 2,500 masses are mutated as data (keys deleted or renamed, values swapped
for other types or extreme numbers, wrapped, resized, sections duplicated, a study added,
long or unicode titles and names), then written as YAML text by :class:`Emitter`, not by
``yaml.safe_dump``: block or flow style per node, anchors and aliases, merge keys, numbers in
every notation (``010``, ``0o12``, ``0x0A``, ``0b1010``, ``1_000``, ``1:30``, ``+1``,
``.5``, ``1e-400``, 5,000-digit integers), tags (``!!float``, ``!!str``, ``!!binary``,
``!!python/object/apply:os.system``, unknown ones), quoted, escaped, literal and folded
strings, deep nesting, alias bombs, duplicate keys, then BOM, CRLF or CR line ends, tabs,
comments, document markers; a share is corrupted as text or bytes (truncated, characters
inserted, a line duplicated or dropped, invalid UTF-8, UTF-16, NUL).

The emitter also returns what a YAML 1.2 (core schema) reader makes of the text: the
``canonical`` data, or :data:`REFUSE` when the text must be refused (a ``!!python`` tag, a
number that over- or underflows, nesting no scenario has, an alias bomb, an undefined
alias, a duplicate key). So the test also checks that numbers mean what they say: a file
``validate`` accepts must read exactly as its canonical data written plainly.

Commands. Each document goes through ``validate`` and, at random, ``run``, ``sweep``,
``compare`` (one or two methods and steps, or bad options), ``batch`` (the file beside a
good one: a bad file must not stop the other; ``index.json`` must list every file with its
sha256), ``batch --check`` (must match what ``batch`` just wrote without changing it, and
must report a difference once the output is tampered with: sha256s zeroed, ``index.json``
deleted or missing an entry, a file deleted or truncated, text in a PNG, a number or a
JSON type changed), and studies (under ``batch``). The property:

* every command exits 0, or 1/2 with one-line ``error:`` messages on stderr (``warning:``
  and ``note:`` lines allowed; ``batch``'s failure table); never "internal error", never a
  traceback, an uncaught exception or a raw Python warning (warnings are shown as in a
  shell, not recorded by pytest), never a control character in the output;
* it ends within :data:`VALIDATE_SECONDS` / :data:`COMMAND_SECONDS`;
* it writes nothing outside its ``--out`` folder (the working folder, the other commands'
  folders and the temporary folder are compared before and after; ``validate`` writes
  nothing), and every ``wrote`` path is a non-empty file inside ``--out``.

Speed. Drawing a figure costs ~0.3 s (most of it constrained layout, at any resolution), so
most examples replace ``plots.save_figure`` by a stub: the figures are still built, so the
plotting code still sees every value. One example in :data:`RENDER_ONE_IN`, and every one
whose title is long or not plain ASCII (text layout and mathtext fail only when drawn),
renders for real. Valid documents whose analyses would be long (:func:`costs`) are
validated only.

The fuzz test is marked ``slow`` (800 examples, about 2.5 minutes on an idle 2-core machine):
``pytest -m "not slow"`` is the quick local loop.
``SPRINGMASS_FUZZ_EXAMPLES`` sets the number of examples (default :data:`EXAMPLES`);
``--hypothesis-show-statistics`` shows how often each path was taken. Bugs it found keep
their minimal reproducer below as a regression test.
"""

from __future__ import annotations

import base64
import contextlib
import copy
import hashlib
import itertools
import json
import math
import os
import re
import signal
import string
import tempfile
import time
import traceback
import warnings
from dataclasses import dataclass, field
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
from springmass.output.figures import style as plots

ROOT = Path(__file__).parent.parent
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))
runner = CliRunner()

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning", "ignore::UserWarning")

#: Wall-clock limit of ``validate`` [s]: a scenario file is at most 1 MB.
VALIDATE_SECONDS = 10.0
#: Wall-clock limit of any other command [s] (the analyses run are bounded by :func:`costs`).
COMMAND_SECONDS = 30.0
#: Kept for the regression tests below.
HANG_SECONDS = COMMAND_SECONDS
#: Largest ``DOF x output times x initial states`` (x study members) a fuzzed run computes.
MAX_RUN_VALUES = 20_000
#: Largest ``omega_max x duration x initial states`` for an adaptive solver.
MAX_ADAPTIVE_RADIANS = 2_000.0
#: Largest ``DOF x frequencies`` (x study members) of a fuzzed sweep.
MAX_SWEEP_VALUES = 40_000
#: Largest DOF count run (dense engines); larger systems are validated only.
MAX_RUN_DOF = 60
#: Largest study run by the fuzz test.
MAX_MEMBERS = 8
#: Largest ``members x DOF`` of a sampled study of sweep metrics run by the fuzz test.
MAX_SAMPLED = 20_000
#: About one example in this many rasterises its PNGs for real (and every one whose title
#: is long or not plain ASCII: text layout and mathtext fail only when drawn).
RENDER_ONE_IN = 8
ADAPTIVE = {"rk45", "dop853", "radau", "lsoda"}
#: ``SPRINGMASS_FUZZ_EXAMPLES`` overrides the number of examples for local experiments.
EXAMPLES = int(os.environ.get("SPRINGMASS_FUZZ_EXAMPLES", "800"))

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
    {
        "name": "study",
        "system": {"mass": 1.0, "stiffness": 4.0, "damping": 0.1},
        "forcing": {"amplitude": 1.0, "frequency_ratio": 0.9},
        "initial": {"displacement": 0.5},
        "simulation": {"duration": 4.0, "step": 0.05, "integrator": "rk4"},
        "sweep": {"ratio": {"start": 0.2, "stop": 2.0, "points": 60}},
        "study": {
            "vary": {
                "system.damping": [0.0, 0.1, 0.4],
                "forcing.amplitude": [0.5, 1.0],
            }
        },
    },
]
#: Seeds run at most this many steps and sweep at most this many points: the shipped runs
#: cost ~0.3 s each in CSV formatting alone, and a mutation can still lengthen them.
SEED_STEPS = 100
SEED_POINTS = 100


def _absolute_files(value) -> None:
    """A table's (or a matrix's, ``{file: ..}``) ``file`` is relative to its shipped config;
    a seed runs from elsewhere."""
    if isinstance(value, dict):
        table = value.get("type") == "table" or set(value) == {"file"}
        if table and isinstance(value.get("file"), str):
            value["file"] = str(ROOT / "configs" / value["file"])
        for item in value.values():
            _absolute_files(item)
    elif isinstance(value, list):
        for item in value:
            _absolute_files(item)


def _shortened(doc: dict) -> dict:
    _absolute_files(doc)
    sim = doc.get("simulation")
    if sim:
        sim["duration"] = min(sim["duration"], SEED_STEPS * sim["step"])
        if "poincare" in sim:  # the section's transient must fit the shortened run
            sim["poincare"]["transient_periods"] = 0
    sweep = doc.get("sweep", {})
    grid = sweep.get("ratio") or sweep.get("frequency") or sweep.get("frequency_hz")
    if grid:
        grid["points"] = min(grid.get("points", SEED_POINTS), SEED_POINTS)
    return doc


SEEDS = [_shortened(yaml.safe_load(p.read_text())) for p in CONFIGS] + EXTRA_SEEDS

#: The good scenario ``batch`` meets beside the fuzzed one: it must always be written.
GOOD = (
    "name: good-seed\nsystem: {mass: 1.0, stiffness: 1.0, damping: 0.1}\n"
    "initial: {displacement: 1.0}\nsimulation: {duration: 2.0, step: 0.1}\n"
)


@st.composite
def chain_seed(draw):
    """A chain of 1 to 2,500 masses (large ones are rare: validated, not run)."""
    n = draw(st.sampled_from([1, 2, 3, 4, 6, 10] * 4 + [40, 300, 2500]))
    pattern = draw(st.sampled_from([[1.0], [1.0, 2.0], [0.5, 3.0, 1.0]]))
    masses = (pattern * n)[:n]
    springs = [draw(st.sampled_from([1.0, 100.0, 1e-3]))] * (n + draw(st.integers(0, 1)))
    doc = {
        "system": {"chain": {"masses": masses, "springs": springs}},
        "forcing": {"amplitude": [1.0] + [0.0] * (n - 1), "frequency": 0.7},
        "initial": {"displacement": draw(st.sampled_from([0, 0.1]))},
        "simulation": {
            "duration": 2.0,
            "step": 0.1,
            "integrator": draw(st.sampled_from(["rk4", "exact", "newmark", "verlet"])),
        },
        "sweep": {"ratio": {"start": 0.5, "stop": 2.0, "points": 30}},
    }
    if draw(st.booleans()):
        doc["system"]["chain"]["dampers"] = [0.01] * len(springs)
    return doc


# ---------------------------------------------------------------- mutations of the data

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
    "max_evaluations",
    "sweep",
    "ratio",
    "start",
    "stop",
    "points",
    "spacing",
    "reference",
    "study",
    "vary",
    "<<",
    "zeta",
    "k",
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
    "150 s",
    "5%",
    "1,5",
]
EXTREME_NUMBERS = [
    0,
    0.0,
    -0.0,
    1,
    -1,
    2,
    0.5,
    8,
    10,
    90,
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
    1e100,
    1e-100,
    1e101,
    10**12,
    2**63,
    10**30,
    "HUGE",
    math.nan,
    math.inf,
    -math.inf,
]
FACTORS = [1e300, 1e-300, 1e12, 1e-12, 1e3, 1e-3, 10.0, 0.1, -1.0, 0.0, -0.0, math.sqrt(2)]
#: Names (``name:``) that a file system or springmass itself may choke on.
NAMES = [
    "index.json",
    "compare",
    "outputs",
    "configs",
    "CON",
    "a.b",
    "a..b",
    ".hidden",
    "-",
    "_",
    "x" * 255,
    "x" * 300,
    "ünïcode",
    "名前",
    "a b",
    "a\tb",
]
#: Pieces of titles: mathtext, escapes, right-to-left, combining and zero-width characters.
TITLE_PIECES = [
    "$x^2$",
    "$",
    "\\",
    "_",
    "^",
    "{}",
    "%",
    "word",
    "Ω",
    "🙂",
    "ע",
    "\u200b",
    "e\u0301",
    "\u202e",
    "\t",
    "\n",
    "#",
    ": ",
    "'",
    '"',
]

STUDY_FIELDS = [
    "system.damping_ratio",
    "system.damping",
    "system.mass",
    "system.stiffness",
    "system.natural_frequency",
    "system.chain.masses.0",
    "forcing.amplitude",
    "forcing.amplitude.0",
    "forcing.frequency_ratio",
    "forcing.frequency",
    "simulation.step",
    "simulation.duration",
    "initial.displacement",
    "sweep.ratio.points",
    "title",
    "study.vary",
]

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


@st.composite
def titles(draw):
    """Short, long (up to ~100,000 characters) or strange titles."""
    piece = draw(st.sampled_from(TITLE_PIECES) | st.text(min_size=1, max_size=6))
    count = draw(st.sampled_from([1, 1, 1, 2, 5, 40, 400, 3000, 20000]))
    sep = draw(st.sampled_from([" ", "", " ", "\n"]))
    return sep.join([piece] * count)


@st.composite
def studies(draw):
    vary = {}
    for _ in range(draw(st.integers(1, 3))):
        where = draw(st.sampled_from(STUDY_FIELDS) | st.text(max_size=8))
        vary[where] = draw(
            st.lists(st.sampled_from([0.0, 0.1, 0.5, 1.0, 2.0, -1.0, 1e300]), max_size=3)
            | st.fixed_dictionaries(
                {
                    "start": st.sampled_from([0.1, 1.0, 0.0]),
                    "stop": st.sampled_from([0.5, 2.0, 1.0]),
                    "points": st.sampled_from([1, 2, 3, 201, 10**6]),
                }
            )
            | values
        )
    return {"vary": vary}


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


@dataclass
class Deep:
    """A value buried ``depth`` levels deep in lists or mappings (no scenario has that)."""

    value: object
    depth: int
    kind: str  # "flow-list", "flow-map", "block-list", "block-map"


@dataclass
class Bomb:
    """An alias bomb: ``levels`` anchored lists, each ``width`` aliases of the one before."""

    levels: int
    width: int


@st.composite
def mutated(draw, doc):
    """``doc`` after one mutation."""
    nodes = [(p, v) for p, v in _nodes(doc) if not isinstance(v, (Deep, Bomb))]
    kind = draw(
        st.sampled_from(
            [
                "delete",
                "replace",
                "replace",
                "scale",
                "wrap",
                "unwrap",
                "duplicate",
                "extra",
                "rename",
                "resize",
                "title",
                "name",
                "study",
                "deep",
                "bomb",
            ]
        )
    )
    if not isinstance(doc, dict):
        return draw(values)
    if not nodes:
        kind = "extra"
    if kind == "title":
        doc["title"] = draw(titles())
    elif kind == "name":
        doc["name"] = draw(st.sampled_from(NAMES) | st.text(max_size=10))
    elif kind == "study":
        doc["study"] = draw(studies())
    elif kind == "bomb":
        doc[draw(st.sampled_from(["bomb", "title", "system"]))] = Bomb(
            draw(st.sampled_from([2, 6])), draw(st.sampled_from([2, 10]))
        )
    elif kind == "deep":
        path, value = draw(st.sampled_from(nodes))
        depth = draw(st.sampled_from([10, 100, 500, 1000, 5000]))
        style = draw(st.sampled_from(["flow-list", "flow-map", "block-list", "block-map"]))
        if style.startswith("block"):
            depth = min(depth, 100)  # block nesting costs depth^2 characters
        _set(doc, path, Deep(value, depth, style))
    elif kind == "extra":
        dicts = [()] + [p for p, v in nodes if isinstance(v, dict)]
        where = draw(st.sampled_from(dicts))
        target = _parent(doc, where + ("",)) if where else doc
        if isinstance(target, dict):
            target[draw(st.sampled_from(KEYS) | st.text(max_size=8))] = draw(values)
    elif kind == "duplicate":
        top = list(doc)
        if top:
            source = draw(st.sampled_from(top))
            target = draw(
                st.sampled_from(KEYS[:1] + ["system", "forcing", "initial", "simulation", "sweep"])
            )
            where = draw(st.sampled_from([()] + [p for p, v in nodes if isinstance(v, dict)]))
            holder = _parent(doc, where + ("",)) if where else doc
            holder[target] = copy.deepcopy(doc[source])
    else:
        path, value = draw(st.sampled_from(nodes))
        if kind == "delete":
            del _parent(doc, path)[path[-1]]
        elif kind == "replace":
            _set(doc, path, draw(values))
        elif kind == "scale":
            numeric = [
                (p, v)
                for p, v in nodes
                if isinstance(v, (int, float)) and not isinstance(v, bool) and abs(v) < 1e300
            ]
            if numeric:
                path, value = draw(st.sampled_from(numeric))
                factor = draw(st.sampled_from(FACTORS))
                try:
                    _set(doc, path, value * factor)
                except OverflowError:
                    _set(doc, path, math.inf)
        elif kind == "wrap":
            wrappers = [[value], [[value]], {"value": value}, {draw(st.sampled_from(KEYS)): value}]
            _set(doc, path, draw(st.sampled_from(wrappers)))
        elif kind == "unwrap":
            if isinstance(value, list) and value:
                _set(doc, path, value[0])
            elif isinstance(value, dict) and value:
                _set(doc, path, next(iter(value.values())))
        elif kind == "rename":
            parent = _parent(doc, path)
            if isinstance(parent, dict):
                key = str(path[-1])
                new = draw(
                    st.sampled_from(
                        [key[:-1], key + "s", key.upper(), key.replace("_", "-"), " " + key] + KEYS
                    )
                )
                parent[new] = parent.pop(path[-1])
        elif kind == "resize" and isinstance(value, list):
            if value and draw(st.booleans()):
                value.pop(draw(st.integers(0, len(value) - 1)))
            else:
                value.append(copy.deepcopy(value[0]) if value else draw(values))
    return doc


# ---------------------------------------------------------------- writing YAML text


class _Refuse:
    def __repr__(self) -> str:
        return "REFUSE"


#: What :class:`Emitter` returns for a text that every reader must refuse.
REFUSE = _Refuse()

_CORE = [  # YAML 1.2 core schema, plain scalars: (pattern, meaning)
    (re.compile(r"null|Null|NULL|~|"), lambda t: None),
    (re.compile(r"true|True|TRUE|false|False|FALSE"), lambda t: t.lower() == "true"),
    (re.compile(r"[-+]?[0-9]+"), lambda t: _core_int(t, 10)),
    (re.compile(r"0o[0-7]+"), lambda t: _core_int(t[2:], 8)),
    (re.compile(r"0x[0-9a-fA-F]+"), lambda t: _core_int(t[2:], 16)),
    (re.compile(r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?"), lambda t: _core_float(t)),
    (re.compile(r"[-+]?\.(inf|Inf|INF)"), lambda t: REFUSE),
    (re.compile(r"\.(nan|NaN|NAN)"), lambda t: REFUSE),
]


def _core_int(digits: str, base: int):
    # beyond ~4,000 digits Python's int() itself refuses; any such magnitude is over 1e100
    return REFUSE if len(digits) > 4000 else int(digits, base)


def _core_float(text: str):
    value = float(text)
    mantissa = re.split("[eE]", text)[0]
    if math.isinf(value) or (value == 0 and re.search("[1-9]", mantissa)):
        return REFUSE  # overflow, or underflow to 0: refused like overflow
    return value


def core12(text: str):
    """What a YAML 1.2 core-schema reader makes of the plain scalar ``text``."""
    for pattern, meaning in _CORE:
        if pattern.fullmatch(text):
            return meaning(text)
    return text


#: Characters YAML allows in a file (PyYAML's reader refuses the others).
_PRINTABLE = re.compile("[\t\n\r\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")
_BREAKS = "\n\r\x85\u2028\u2029"
_NAMED_ESCAPES = {
    "\x00": "\\0",
    "\x07": "\\a",
    "\x08": "\\b",
    "\t": "\\t",
    "\n": "\\n",
    "\x0b": "\\v",
    "\x0c": "\\f",
    "\r": "\\r",
    "\x1b": "\\e",
    "\x85": "\\N",
    "\xa0": "\\_",
    "\u2028": "\\L",
    "\u2029": "\\P",
}


def _printable(c: str) -> bool:
    return bool(_PRINTABLE.fullmatch(c)) and c != "\ufeff"


def _same(a, b) -> bool:
    """Equal values of equal types, recursively (1 and 1.0 and True differ)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return list(a) == list(b) and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and math.isnan(a):
        return False
    return a == b


def _contains_refuse(data) -> bool:
    if data is REFUSE:
        return True
    if isinstance(data, dict):
        return any(_contains_refuse(v) for v in data.values())
    if isinstance(data, list):
        return any(_contains_refuse(v) for v in data)
    return isinstance(data, float) and not math.isfinite(data)


class Emitter:
    """Writes data as YAML text, choosing a style per node with hypothesis's ``draw``, and
    returns ``(text, meaning)``: the data a YAML 1.2 core reader builds from that text
    (merge keys merged), with :data:`REFUSE` where it must be refused."""

    def __init__(self, draw):
        self.draw = draw
        #: 0: every construct keeps its YAML 1.2 meaning valid; 1: a few must be refused;
        #: 2: many (undefined aliases, duplicate keys, refused tags and notations)
        self.level = draw(st.sampled_from([0, 0, 0, 1, 1, 2]))
        #: whole numbers written as 010, 0o12, 0b1010, 1_000 or 1:30 (once in 4 documents)
        self.odd_integers = draw(st.integers(0, 3)) == 3
        self.anchors: list[tuple[str, object, object]] = []  # (name, source, meaning)
        self.count = 0
        self.block_scalars = False  # per-line text edits would change their content
        self.refusals: list[str] = []

    def choose(self, options):
        return self.draw(st.sampled_from(options))

    def chance(self, n: int) -> bool:
        return self.draw(st.integers(0, n - 1)) == 0

    def hostile(self, n: int) -> bool:
        """True about once in ``n`` at level 2, once in ``10 n`` at level 1, never at 0."""
        return self.level > 0 and self.chance(n if self.level == 2 else 10 * n)

    def refuse(self, why: str):
        self.refusals.append(why)
        return REFUSE

    def new_anchor(self) -> str | None:
        if self.chance(8):
            self.count += 1
            return f"a{self.count}"
        return None

    def alias(self, value):
        same = [(n, m) for n, s, m in self.anchors if _same(s, value)]
        if same and self.chance(2):
            name, meaning = self.choose(same)
            return f"*{name}", meaning
        return None

    # -- documents and block style

    def document(self, doc) -> tuple[str, object]:
        if isinstance(doc, dict) and doc and not self.chance(8):
            lines, meaning = self.block_map(doc, 0)
            return "\n".join(lines) + "\n", meaning
        text, meaning = self.flow(doc)
        return text + "\n", meaning

    def _merge_source(self, d: dict):
        maps = [(n, s, m) for n, s, m in self.anchors if isinstance(m, dict) and m]
        if not maps or not self.chance(3):
            return None
        fitting = [a for a in maps if set(a[2]) <= set(d)]
        if self.hostile(4):
            return self.choose(maps)
        return self.choose(fitting) if fitting else None

    def block_map(self, d: dict, indent: int) -> tuple[list[str], dict]:
        pad = " " * indent
        lines: list[str] = []
        meaning: dict = {}
        merge = self._merge_source(d)
        if merge is not None:
            name, _, merged = merge
            lines.append(f"{pad}<<: *{name}")
            meaning.update(merged)
        for key, value in d.items():
            if merge is not None and key in merge[1] and _same(merge[1][key], value):
                continue  # inherited through the merge key
            key_text, key_meaning = self.key(key)
            prefix = f"{pad}{key_text}:"
            anchor = None
            if isinstance(value, dict) and value and not self.chance(4):
                anchor = self.new_anchor()
                sub_lines, sub = self.block_map(value, indent + 2)
                lines.append(prefix + (f" &{anchor}" if anchor else ""))
                lines += sub_lines
            elif isinstance(value, list) and value and not self.chance(4):
                sub_lines, sub = self.block_seq(value, indent + self.choose([0, 2]))
                lines.append(prefix)
                lines += sub_lines
            elif isinstance(value, str) and self.chance(3) and (block := self._block_scalar(value)):
                header, body = block
                self.block_scalars = True
                lines.append(f"{prefix} {header}")
                lines += [f"{pad}  {line}" for line in body]
                sub = value
            elif isinstance(value, Deep) and value.kind.startswith("block"):
                lines.append(prefix)
                lines += self._block_deep(value, indent + 2)
                sub = self.refuse(f"nested {value.depth} levels deep")
            elif isinstance(value, Bomb):
                lines.append(prefix)
                lines += self._bomb_lines(value, indent + 2)
                sub = self.refuse("an alias bomb")
            else:
                anchor = self.new_anchor()
                text, sub = self.flow(value)
                anchor = None if text.startswith("*") else anchor
                lines.append(f"{prefix} " + (f"&{anchor} " if anchor else "") + text)
            if anchor:
                self.anchors.append((anchor, value, sub))
            if isinstance(key_meaning, (dict, list)) or key_meaning is REFUSE:
                self.refuse("a key that is not a scalar")
                continue
            if key_meaning in meaning and not (merge is not None and key_meaning in merge[2]):
                self.refuse(f"the key {key!r} twice")
            meaning[key_meaning] = sub
            last = lines[-1]
            if not last.startswith(" " * (indent + 1)) and "&" not in last and self.hostile(20):
                lines.append(last)
                self.refuse(f"the key {key!r} twice")
        return lines, meaning

    def block_seq(self, items: list, indent: int) -> tuple[list[str], list]:
        pad = " " * indent
        lines: list[str] = []
        meaning = []
        for item in items:
            if isinstance(item, dict) and item and not self.chance(3):
                sub_lines, sub = self.block_map(item, indent + 2)
                sub_lines[0] = pad + "- " + sub_lines[0][indent + 2 :]
                lines += sub_lines
            elif isinstance(item, list) and item and self.chance(2):
                sub_lines, sub = self.block_seq(item, indent + 2)
                sub_lines[0] = pad + "- " + sub_lines[0][indent + 2 :]
                lines += sub_lines
            else:
                anchor = self.new_anchor()
                text, sub = self.flow(item)
                anchor = None if text.startswith("*") else anchor
                lines.append(pad + "- " + (f"&{anchor} " if anchor else "") + text)
                if anchor:
                    self.anchors.append((anchor, item, sub))
            meaning.append(sub)
        return lines, meaning

    def _block_scalar(self, s: str):
        """``(header, lines)`` of a literal or folded block scalar meaning exactly ``s``."""
        if not s or not all(_printable(c) and c not in _BREAKS[1:] for c in s):
            return None
        if "\n" in s:
            lines = s.split("\n")
            if all(line and line == line.strip() for line in lines):
                return "|-", lines
            return None
        words = s.split(" ")
        if len(words) > 1 and all(w and w == w.strip() for w in words):
            per = self.choose([1, 3, 12])
            return ">-", [" ".join(words[i : i + per]) for i in range(0, len(words), per)]
        return None

    def _block_deep(self, deep: Deep, indent: int) -> list[str]:
        inner, _ = self.flow(deep.value)
        if deep.kind == "block-list":
            return [" " * indent + "- " * deep.depth + inner]
        return [" " * (indent + 2 * i) + "a:" for i in range(deep.depth)] + [
            " " * (indent + 2 * deep.depth) + inner
        ]

    def _bomb_lines(self, bomb: Bomb, indent: int) -> list[str]:
        pad = " " * indent
        self.count += 1
        names = [f"b{self.count}_{level}" for level in range(bomb.levels)]
        lines = [f"{pad}- &{names[0]} [" + ", ".join(["1.0"] * bomb.width) + "]"]
        for previous, name in itertools.pairwise(names):
            lines.append(f"{pad}- &{name} [" + ", ".join([f"*{previous}"] * bomb.width) + "]")
        return lines

    # -- flow style and scalars

    def key(self, key) -> tuple[str, object]:
        if isinstance(key, str):
            if key == "<<":  # written plainly, it would be a merge key
                return "'<<'", key
            return self.string(key, flow=True)
        return self.flow(key)

    def flow(self, value) -> tuple[str, object]:
        alias = self.alias(value)
        if alias is not None:
            return alias
        if isinstance(value, Deep):
            inner, _ = self.flow(value.value)
            if value.kind.endswith("map"):
                text = "{a: " * value.depth + inner + "}" * value.depth
            else:
                text = "[" * value.depth + inner + "]" * value.depth
            return text, self.refuse(f"nested {value.depth} levels deep")
        if isinstance(value, Bomb):
            lines = self._bomb_lines(value, 0)
            return "[" + ", ".join(line[2:] for line in lines) + "]", self.refuse("an alias bomb")
        if isinstance(value, dict):
            parts, meaning = [], {}
            for k, v in value.items():
                key_text, key_meaning = self.key(k)
                anchor = self.new_anchor()
                text, sub = self.flow(v)
                anchor = None if text.startswith("*") else anchor
                parts.append(f"{key_text}: " + (f"&{anchor} " if anchor else "") + text)
                if anchor:
                    self.anchors.append((anchor, v, sub))
                meaning[key_meaning] = sub
            return "{" + ", ".join(parts) + "}", meaning
        if isinstance(value, list):
            parts, meaning = [], []
            for v in value:
                anchor = self.new_anchor()
                text, sub = self.flow(v)
                anchor = None if text.startswith("*") else anchor
                parts.append((f"&{anchor} " if anchor else "") + text)
                if anchor:
                    self.anchors.append((anchor, v, sub))
                meaning.append(sub)
            return "[" + ", ".join(parts) + "]", meaning
        if self.hostile(30):
            return "*nowhere", self.refuse("an alias to no anchor")
        if value is None:
            return self.choose(["null", "~", "Null", "NULL"]), None
        if value == "HUGE":  # an integer literal of 4,500 digits
            return "9" * 4500, self.refuse("a 4,500-digit integer")
        if isinstance(value, bool):
            return self.choose(["true", "True", "TRUE"] if value else ["false", "False"]), value
        if isinstance(value, (int, float)):
            return self.number(value)
        return self.string(str(value), flow=True)

    def number(self, v) -> tuple[str, object]:
        if isinstance(v, float) and not math.isfinite(v):
            text = "-.inf" if v < 0 else self.choose([".inf", ".Inf", "+.INF"])
            return (".nan" if math.isnan(v) else text), self.refuse("a non-finite number")
        if isinstance(v, int):
            forms = [str(v)] * 12 + [f"{v}.0", f"{v}e0"]
            if v >= 0:
                forms += [f"+{v}", f"0x{v:x}", f"0x{v:X}"]
            # YAML 1.2 reads 010 as ten and 0o12 as ten, YAML 1.1 reads 010 as eight;
            # 0b1010, 1_000 and 1:30 are text in YAML 1.2
            if v > 0 and self.odd_integers and self.chance(2):
                forms = [
                    f"0{v}",
                    f"00{v}",
                    f"0o{v:o}",
                    f"0b{v:b}",
                    f"{v:_}",
                    f"{v // 60}:{v % 60:02d}",
                ]
        else:
            forms = [repr(v)] * 8 + [f"{v:.17g}", f"{v:e}", f"{v:E}", f"{v:.40g}"]
            forms += [repr(v).replace("0.", ".", 1), "+" + repr(v) if v >= 0 else repr(v)]
            if self.hostile(3):
                forms = ["1e-400", "-2.5e-330", "1e400", "1.0e+309", "4e-320", f"{v:_.6f}"]
        text = self.choose(forms)
        meaning = core12(text)
        if self.chance(20) and (self.level > 0 or isinstance(meaning, float)):
            return self.tagged(text, meaning)
        if meaning is REFUSE:
            self.refuse(f"the number {text}")
        return text, meaning

    def tagged(self, text: str, meaning) -> tuple[str, object]:
        if self.level == 0:
            return f"!!float {text}", meaning
        tag = self.choose(
            [
                "!!float",
                "!!int",
                "!!str",
                "!<tag:yaml.org,2002:float>",
                "!!python/object/apply:os.system",
                "!!python/name:os.system",
                "!!python/object/new:type",
                "!custom",
                "!!binary",
                "!!timestamp",
                "!!set",
                "!!bool",
                "!!null",
            ]
        )
        if tag.startswith("!!python"):
            payload = "['touch PWNED']" if "apply" in tag else ("" if "name" in tag else "[]")
            return f"{tag} {payload}", self.refuse(f"the tag {tag}")
        if tag in ("!!float", "!<tag:yaml.org,2002:float>"):
            if isinstance(meaning, (int, float)) and not isinstance(meaning, bool):
                return f"{tag} {text}", float(meaning)
            return f"{tag} {text}", self.refuse(f"{tag} {text}")
        if tag == "!!int":
            if isinstance(meaning, int) and not isinstance(meaning, bool):
                return f"{tag} {text}", meaning
            return f"{tag} {text}", self.refuse(f"{tag} {text}")
        if tag == "!!str":
            return f"!!str {text}", text
        payload = {"!!binary": base64.b64encode(b"1.0").decode(), "!!timestamp": "2001-12-14"}
        return f"{tag} {payload.get(tag, text)}", self.refuse(f"the tag {tag}")

    def string(self, s: str, flow: bool) -> tuple[str, object]:
        forms = ["double"]
        if re.fullmatch(r"[A-Za-z_./][A-Za-z0-9_./\- ]*", s) and not s.endswith(" "):
            if core12(s) == s and not s.startswith(("...", "---")):
                forms += ["plain"] * 3
        if all(_printable(c) and c not in _BREAKS for c in s):
            forms += ["single"]
        form = self.choose(forms)
        if form == "plain":
            return s, s
        if form == "single":
            return "'" + s.replace("'", "''") + "'", s
        return '"' + "".join(self._escaped(c) for c in s) + '"', s

    def _escaped(self, c: str) -> str:
        if c in '"\\':
            return "\\" + c
        if _printable(c) and c not in _BREAKS and c != "\t" and (c < "\x80" or self.chance(2)):
            return c
        code = ord(c)
        forms = [f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}", f"\\U{code:08X}"]
        if code < 0x100:
            forms.append(f"\\x{code:02x}")
        if c in _NAMED_ESCAPES:
            forms.append(_NAMED_ESCAPES[c])
        return self.choose(forms)


# ---------------------------------------------------------------- whole cases

CORRUPTION_CHARS = ":{}[]-&*!#%@`|>'\",?\n\t \\" + string.ascii_letters + "é€"


@dataclass
class Case:
    """One fuzzed file and what to do with it."""

    data: bytes  # the file
    expect: object  # canonical meaning; REFUSE; or None (corrupted: no expectation)
    why: str  # why it must be refused
    render: bool  # rasterise the PNGs of run and sweep for real
    commands: tuple[str, ...]  # besides validate
    jobs: dict = field(default_factory=dict)
    compare_options: tuple[str, ...] = ()
    tamper: str = "none"

    @property
    def text(self) -> str:
        shown = self.data.decode("utf-8", "backslashreplace")
        return shown if len(shown) < 3000 else shown[:1500] + "\n[...]\n" + shown[-1000:]


def _edit_lines(draw, text: str) -> tuple[str, str]:
    """Whole-text edits that keep the meaning: BOM, markers, comments, line ends, tabs."""
    done = []
    if draw(st.integers(0, 9)) == 0:
        text = "# scénario: a comment ✓\n" + text
        done.append("comment")
    if draw(st.integers(0, 9)) == 0:
        text = draw(st.sampled_from(["---\n", "%YAML 1.2\n---\n", "--- # start\n"])) + text
        done.append("marker")
    if draw(st.integers(0, 19)) == 0:
        text += "...\n"
    if draw(st.integers(0, 39)) == 0:
        text = re.sub(r"(?m)^(\s*(?:- )*[A-Za-z_]+):(?= )", r"\1:\t", text, count=1)
        done.append("tab after colon")
    ends = draw(st.sampled_from(["\n"] * 6 + ["\r\n", "\r\n", "\r"]))
    text = text.replace("\n", ends)
    if draw(st.integers(0, 9)) == 0:
        text = "\ufeff" + text
        done.append("BOM")
    return text, ", ".join(done)


@st.composite
def cases(draw):
    seed = copy.deepcopy(draw(st.sampled_from(SEEDS) | chain_seed()))
    doc = seed
    for _ in range(draw(st.sampled_from([0, 0, 1, 1, 2, 3, 4]))):
        doc = draw(mutated(doc))
    emitter = Emitter(draw)
    text, meaning = emitter.document(doc)
    expect: object = meaning
    why = "; ".join(dict.fromkeys(emitter.refusals))
    if why or _contains_refuse(meaning):
        expect, why = REFUSE, why or "a non-finite number"
    if not emitter.block_scalars:
        text, _ = _edit_lines(draw, text)
        if draw(st.integers(0, 29)) == 0:
            indented = re.sub(r"(?m)^  ", "\t", text, count=1)
            if indented != text:
                text, expect, why = indented, REFUSE, "a tab in the indentation"
    elif draw(st.integers(0, 9)) == 0:
        text = "\ufeff" + text
    data = text.encode("utf-8")
    corruption = draw(
        st.sampled_from(
            ["none"] * 30
            + ["truncate", "insert", "dup-line", "drop-line", "bad-byte", "nul", "utf-16"]
        )
    )
    if corruption in ("truncate", "insert", "dup-line", "drop-line"):
        expect = None
        if corruption == "truncate":
            text = text[: draw(st.integers(0, len(text)))]
        elif corruption == "insert":
            at = draw(st.integers(0, len(text)))
            text = text[:at] + draw(st.text(CORRUPTION_CHARS, min_size=1, max_size=4)) + text[at:]
        else:
            lines = text.splitlines(keepends=True)
            if lines:
                i = draw(st.integers(0, len(lines) - 1))
                lines[i : i + 1] = [lines[i]] * 2 if corruption == "dup-line" else []
                text = "".join(lines)
        data = text.encode("utf-8")
    elif corruption != "none":
        expect, why = REFUSE, corruption
        if corruption == "utf-16":
            data = text.encode("utf-16")
        else:
            at = draw(st.integers(0, len(data)))
            data = data[:at] + (b"\xff" if corruption == "bad-byte" else b"\x00") + data[at:]
    title = doc.get("title") if isinstance(doc, dict) else None
    odd_title = isinstance(title, str) and (
        len(title) > 200 or not re.fullmatch(r"[ -#%-[\]-~]*", title)
    )
    render = odd_title or draw(st.integers(0, RENDER_ONE_IN - 1)) == 0
    commands = tuple(
        c for c in ("run", "sweep", "compare", "batch") if draw(st.integers(0, 2)) == 0
    )
    jobs = {c: draw(st.sampled_from([1, 1, 1, 1, 2])) for c in ("run", "sweep", "batch")}
    compare_options = tuple(
        draw(
            st.sampled_from(
                [
                    ("--integrators", "rk4", "--steps", "STEP"),
                    ("--integrators", "euler,verlet", "--steps", "STEP,HALF"),
                    ("--integrators", "newmark,exact", "--steps", "STEP"),
                    ("--integrators", "rk45", "--steps", "STEP"),
                    ("--integrators", "bogus", "--steps", "STEP"),
                    ("--integrators", "rk4", "--steps", "0"),
                    ("--integrators", "rk4", "--steps", "-1,nan"),
                    ("--integrators", "euler", "--steps", "1e400"),
                    ("--integrators", "rk4", "--steps", "one"),
                ]
            )
        )
    )
    tamper = draw(st.sampled_from([*TAMPERS, "none"]))
    return Case(data, expect, why, render, commands, jobs, compare_options, tamper)


# ---------------------------------------------------------------- running a command


class Hang(BaseException):
    """A command ran past its time limit (BaseException: nothing in the CLI eats it)."""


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


STUB_PNG = b"\x89PNG\r\n\x1a\n(stub)"


def _stub_savefig(fig, fname, *args, **kwargs):
    """Stands in for ``plots.save_figure``: the figure was built, it is not drawn."""
    if hasattr(fname, "write"):
        fname.write(STUB_PNG)
    else:
        Path(fname).write_bytes(STUB_PNG)


def event(what: str) -> None:
    """``hypothesis.event`` that may also be called outside a hypothesis test."""
    with contextlib.suppress(InvalidArgument):
        _event(what)


@contextlib.contextmanager
def warnings_as_in_a_shell():
    """Python's default warning filters, printed to ``sys.stderr``: what a user sees (pytest
    records warnings instead, which would hide a raw warning line from the test)."""
    with warnings.catch_warnings():
        warnings.resetwarnings()
        warnings.simplefilter("default")
        for category in (DeprecationWarning, PendingDeprecationWarning, ImportWarning):
            warnings.filterwarnings("ignore", category=category)
        warnings.filterwarnings("ignore", category=ResourceWarning)
        warnings.showwarning = warnings._showwarning_orig
        yield


def invoke(*args, seconds: float = COMMAND_SECONDS):
    # color=True: as on a terminal, where click does not strip ANSI escape sequences
    with time_limit(seconds), warnings_as_in_a_shell():
        return runner.invoke(app, [str(a) for a in args], color=True)


#: Characters no output line may carry: C0 and C1 controls (but newline and tab), DEL, and
#: the Unicode line and paragraph separators.
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u2028\u2029]")
#: What a line on stderr may start with (``batch`` adds its failure table).
STDERR_PREFIXES = ("error: ", "warning: ", "note: ")
BATCH_TABLE = re.compile(r"(\d+ of \d+ scenarios failed:|  scenario +message|  \S.*)$")


def _tree(root: Path, skip: Path | None) -> dict[str, tuple]:
    """Every file and folder below ``root`` but ``skip``: ``{path: (size, mtime)}``."""
    found = {}
    for folder, dirs, files in os.walk(root):
        here = Path(folder)
        if skip is not None and (here == skip or skip in here.parents):
            dirs[:] = []
            continue
        for name in dirs + files:
            path = here / name
            if path == skip:
                continue
            info = path.lstat()
            kind = (info.st_mode,) if path.is_dir() and not path.is_symlink() else ()
            found[str(path.relative_to(root))] = kind or (info.st_size, info.st_mtime_ns)
    return found


@dataclass
class Workspace:
    """``root/work`` (the current folder, holding the file), one ``root/out-<command>`` per
    command, and ``root/tmp`` as the temporary folder."""

    root: Path
    case: Case

    @property
    def work(self) -> Path:
        return self.root / "work"

    @property
    def path(self) -> Path:
        return self.work / "fuzz.yaml"

    def out(self, command: str) -> Path:
        return self.root / f"out-{command}"

    def run(self, command: str, *args, out: Path | None = None, seconds=COMMAND_SECONDS):
        """``springmass COMMAND ARGS [--out OUT]``, checked to end cleanly, in time and without
        writing outside ``OUT``. Returns the click result."""
        args = [*args] + (["--out", out] if out is not None else [])
        before = _tree(self.root, out)
        start = time.perf_counter()
        previous_tmp = tempfile.tempdir
        tempfile.tempdir = str(self.root / "tmp")
        real = self.case.render and command in ("run", "sweep")
        stub = mock.patch.object(plots, "save_figure", _stub_savefig)
        label = " ".join([command, *map(str, args)])
        context = f"springmass {label}\n--- on the file:\n{self.case.text}\n--- output:\n"
        try:
            with contextlib.nullcontext() if real else stub:
                result = invoke(command, *args, seconds=seconds)
        except Hang as exc:
            raise AssertionError(f"{exc}: {context}") from None
        finally:
            tempfile.tempdir = previous_tmp
        elapsed = time.perf_counter() - start
        context += result.output[:4000]
        check_result(result, command, context)
        assert elapsed < seconds, f"took {elapsed:.1f} s (limit {seconds} s): {context}"
        after = _tree(self.root, out)
        changed = sorted(
            set(before) ^ set(after) | {p for p in before if p in after and before[p] != after[p]}
        )
        assert not changed, f"wrote outside --out: {changed}\n{context}"
        if out is not None and result.exit_code == 0:
            for line in result.stdout.splitlines():
                if line.startswith("wrote "):
                    written = Path(line[len("wrote ") :])
                    assert written.is_file() and written.stat().st_size > 0, context
                    assert out in written.parents, f"{written} is outside {out}: {context}"
        event(f"{command} exit {result.exit_code}")
        return result


def check_result(result, command: str, context: str) -> None:
    """0, or 1/2 with one-line messages; never an exception, a traceback, an internal error."""
    exc = result.exception
    if exc is not None and not isinstance(exc, SystemExit):
        detail = "".join(traceback.format_exception(exc))[-3000:]
        raise AssertionError(f"uncaught exception in {context}\n{detail}")
    assert "Traceback" not in result.output, context
    assert "internal error" not in result.output, context
    codes = {"validate": (0, 2), "batch": (0, 1, 2)}.get(command, (0, 1, 2))
    assert result.exit_code in codes, f"exit {result.exit_code}: {context}"
    assert not CONTROL.search(result.output), f"a control character: {context}"
    stderr = [line for line in result.stderr.split("\n") if line.strip()]
    for line in stderr:
        table = command == "batch" and BATCH_TABLE.match(line)
        assert line.startswith(STDERR_PREFIXES) or table, f"{line!r} in {context}"
    if result.exit_code:
        differs = command == "batch" and "\ndiffers: " in "\n" + result.stdout
        assert stderr or differs, f"exit {result.exit_code} without a message: {context}"
        if command != "batch":
            assert any(line.startswith("error: ") for line in stderr), context


# ---------------------------------------------------------------- the analyses' cost


def costs(path: Path) -> dict[str, str | None]:
    """Why each analysis of the valid scenario at ``path`` is too long for the fuzz test
    (``None``: run it)."""
    from springmass.modal import modal_analysis
    from springmass.scenario import load_scenario

    scenario = load_scenario(path)
    system = scenario.system_model()
    n = system.n_dof
    try:
        members = len(scenario.study_members()) if scenario.study is not None else 0
    except ValueError:  # a member that is not valid: batch reports it, at no cost
        members = 1
    reasons: dict[str, str | None] = {}
    run = sweep = None
    if n > MAX_RUN_DOF:
        run = sweep = f"{n} DOF"
    if members > MAX_MEMBERS:
        reasons["study"] = f"{members} members"
    sample = scenario.study.sample if scenario.study is not None else None
    if sample is not None:  # vectorised sweep metrics, or one simulation per member
        simulated = any(
            m in ("max_displacement", "rms_displacement") for m in scenario.study.metrics
        )
        if sample.count * n > MAX_SAMPLED or (simulated and sample.count > MAX_MEMBERS):
            reasons["study"] = f"{sample.count} sampled members"
    sim = scenario.simulation
    if sim is None:
        run = "no simulation"
    elif run is None:
        states = len(scenario.initial_states)
        if (sim.duration / sim.step + 1) * states * n * max(members, 1) > MAX_RUN_VALUES:
            run = "long run"
        elif sim.integrator in ADAPTIVE or scenario.nonlinear is not None:
            # a nonlinear run's reference is an adaptive solve, whatever its integrator
            omega = float(modal_analysis(system).natural_frequencies[-1])
            force = scenario.force_model(system)
            omega = max(omega, force.omega if force is not None else 0.0)
            if omega * sim.duration * states * max(members, 1) > MAX_ADAPTIVE_RADIANS:
                run = "long adaptive run"
    if scenario.sweep is None:
        sweep = "no sweep"
    elif sweep is None:
        grid = scenario.sweep.grid_range[1]  # ratio, frequency or frequency_hz
        if grid.points * n * max(members, 1) > MAX_SWEEP_VALUES:
            sweep = "long sweep"
        elif scenario.sweep.method == "stepped-sine":  # minutes: tests/test_app_nonlinear_sweep
            sweep = "stepped-sine sweep"
    family = (  # what batch runs; run and sweep of a study run every member's analyses too
        reasons.get("study")
        or (run if sim is not None else None)
        or (sweep if scenario.sweep is not None else None)
    )
    reasons.update(compare=run, batch=family)
    if scenario.study is not None:
        run = run if sim is None else family
        sweep = sweep if scenario.sweep is None else family
    reasons.update(run=run, sweep=sweep)
    return reasons


# ---------------------------------------------------------------- tampering with outputs

TAMPERS = [
    "zero-sha",
    "delete-index",
    "drop-entry",
    "delete-file",
    "truncate-file",
    "text-in-png",
    "csv-number",
    "json-type",
]


def tamper(out: Path, how: str) -> str | None:
    """Damage ``out`` (a batch's output) as ``how`` says; what was done, or None."""
    index_path = out / "index.json"
    index = json.loads(index_path.read_text())
    files = [f for s in index["scenarios"] for f in s["files"]]
    if how == "zero-sha":
        for f in files:
            f["sha256"] = "0" * 64
        index_path.write_text(json.dumps(index))
        return "every sha256 zeroed"
    if how == "delete-index":
        index_path.unlink()
        return "index.json deleted"
    if how == "drop-entry" and files:
        for s in index["scenarios"]:
            if s["files"]:
                dropped = s["files"].pop()
                index_path.write_text(json.dumps(index))
                return f"{dropped['path']} removed from index.json"
    pick = {
        "delete-file": lambda p: True,
        "truncate-file": lambda p: p.stat().st_size > 1,
        "text-in-png": lambda p: p.suffix == ".png",
        "csv-number": lambda p: p.suffix == ".csv",
        "json-type": lambda p: p.name == "summary.json",
    }.get(how)
    targets = [out / f["path"] for f in files if pick is not None and pick(out / f["path"])]
    if not targets:
        return None
    target = targets[0]
    if how == "delete-file":
        target.unlink()
    elif how == "truncate-file":
        target.write_bytes(target.read_bytes()[: target.stat().st_size // 2])
    elif how == "text-in-png":
        target.write_text("not a PNG\n")
    elif how == "csv-number":
        lines = target.read_text().split("\n")
        first = lines[1].split(",")
        first[0] = repr(float(first[0]) + 1.0)
        lines[1] = ",".join(first)
        target.write_text("\n".join(lines))
    elif how == "json-type":
        summary = json.loads(target.read_text())
        for key, value in summary.items():
            if isinstance(value, bool) or (isinstance(value, int) and value in (0, 1)):
                summary[key] = (
                    (value is True or value == 1) if not isinstance(value, bool) else int(value)
                )
                target.write_text(json.dumps(summary, indent=2) + "\n")
                return f"{target.name}: {key} {value!r} -> {summary[key]!r}"
        return None
    return f"{how}: {target.relative_to(out)}"


def _verify_index(out: Path, context: str) -> None:
    """``index.json`` lists every file under ``out`` with its sha256."""
    index = json.loads((out / "index.json").read_text())
    listed = {f["path"]: f["sha256"] for s in index["scenarios"] for f in s["files"]}
    for relative, sha in listed.items():
        data = (out / relative).read_bytes()
        assert hashlib.sha256(data).hexdigest() == sha, f"{relative}: sha256 differs: {context}"
    present = {
        p.relative_to(out).as_posix()
        for p in out.rglob("*")
        if p.is_file() and p.name != "index.json"
    }
    assert present == set(listed), f"index.json lists {set(listed) ^ present}: {context}"


# ---------------------------------------------------------------- one example


def _compare_args(case: Case, path: Path) -> list[str]:
    from springmass.scenario import load_scenario

    step = load_scenario(path).simulation.step
    values = {"STEP": repr(step), "HALF": repr(step / 2)}
    return [
        ",".join(values.get(part, part) for part in arg.split(",")) for arg in case.compare_options
    ]


def exercise(case: Case) -> None:
    """Every command the case asks for, each checked by :meth:`Workspace.run`."""
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory() as tmp:
        ws = Workspace(Path(tmp), case)
        ws.work.mkdir()
        (ws.root / "tmp").mkdir()
        ws.path.write_bytes(case.data)
        (ws.work / "good.yaml").write_text(GOOD)
        os.chdir(ws.work)
        try:
            _exercise(ws, case)
        finally:
            os.chdir(cwd)


def _exercise(ws: Workspace, case: Case) -> None:
    validate = ws.run("validate", ws.path, seconds=VALIDATE_SECONDS)
    valid = validate.exit_code == 0
    event("valid" if valid else "refused")
    if valid:
        _check_meaning(ws, case)
    else:
        for command in ("run", "sweep", "compare"):
            if command in case.commands:
                result = ws.run(command, ws.path, out=ws.out(command))
                assert result.exit_code == 2, result.output
                assert not ws.out(command).exists(), f"{command} wrote files for a refused file"
        if "batch" in case.commands:
            _batch(ws, case, fuzz_ok=False)
        return
    reasons = costs(ws.path)
    for command in ("run", "sweep", "compare", "batch"):
        if command not in case.commands:
            continue
        if reasons[command]:
            event(f"{command} skipped: {reasons[command]}")
            continue
        if command == "batch":
            _batch(ws, case, fuzz_ok=True)
            continue
        args = [ws.path]
        if command == "compare":
            args += _compare_args(case, ws.path)
        else:
            args += ["--jobs", case.jobs[command]]
        result = ws.run(command, *args, out=ws.out(command))
        if result.exit_code == 0 and command == "run":
            names = {
                Path(line[6:]).name for line in result.stdout.splitlines() if line[:6] == "wrote "
            }
            assert {"timeseries.csv", "summary.json"} <= names, result.output
            assert len([n for n in names if n.endswith(".png")]) >= 3, result.output


class _PlainDumper(yaml.SafeDumper):
    """Every string double-quoted: no reader can take one for a number, a date or a merge."""


_PlainDumper.add_representer(
    str, lambda dumper, s: dumper.represent_scalar("tag:yaml.org,2002:str", s, style='"')
)


def canonical_text(data) -> str:
    """``data`` written plainly: strings quoted, numbers in decimal, block style."""
    return yaml.dump(data, Dumper=_PlainDumper, allow_unicode=True, sort_keys=False, width=10**9)


def _check_meaning(ws: Workspace, case: Case) -> None:
    """An accepted file reads as its canonical data written plainly (:func:`canonical_text`):
    numbers mean what YAML 1.2 says, and what must be refused is."""
    assert case.expect is not REFUSE, f"accepted, but must be refused ({case.why}):\n{case.text}"
    if case.expect is None:
        return
    from springmass.errors import ConfigError
    from springmass.scenario import load_scenario

    canonical = ws.root / "canonical" / "fuzz.yaml"
    canonical.parent.mkdir()
    canonical.write_text(canonical_text(case.expect), encoding="utf-8")
    try:
        plain = load_scenario(canonical)
    except ConfigError as exc:
        problems = "; ".join(p.format(exc.source) for p in exc.problems)
        raise AssertionError(
            f"accepted, but its YAML 1.2 meaning is refused ({problems}):\n{case.text}"
        ) from None
    fancy = load_scenario(ws.path)
    assert fancy.model_dump() == plain.model_dump(), (
        f"read differently from its YAML 1.2 meaning:\n{case.text}\n--- read as:\n"
        f"{fancy.model_dump()}\n--- YAML 1.2:\n{plain.model_dump()}"
    )


def _batch(ws: Workspace, case: Case, fuzz_ok: bool) -> None:
    """``batch`` on the folder (the fuzzed file and a good one), then ``batch --check``, then
    ``--check`` again after tampering with the output."""
    out = ws.out("batch")
    jobs = ["--jobs", case.jobs["batch"]]
    result = ws.run("batch", ws.work, *jobs, out=out)
    context = f"batch on:\n{case.text}\n--- output:\n{result.output[:3000]}"
    assert (out / "good-seed" / "summary.json").is_file(), (
        f"the good scenario was not run: {context}"
    )
    assert (out / "index.json").is_file(), f"no index.json: {context}"
    if not fuzz_ok:
        assert result.exit_code == 1, context
        return
    _verify_index(out, context)
    before = _tree(out, None)
    check = ws.run("batch", ws.work, *jobs, "--check", out=out)
    if result.exit_code != 0:
        assert check.exit_code == 1, check.output
        return
    assert check.exit_code == 0 and "check: all" in check.stdout, (
        f"--check: {check.output}\n{context}"
    )
    assert _tree(out, None) == before, "--check changed the output folder"
    if case.tamper == "none":
        return
    done = tamper(out, case.tamper)
    if done is None:
        return
    event(f"tamper {case.tamper}")
    check = ws.run("batch", ws.work, *jobs, "--check", out=out)
    assert check.exit_code == 1 and "differs: " in check.stdout, (
        f"--check after {done}: exit {check.exit_code}\n{check.output}\n{context}"
    )


# ---------------------------------------------------------------- the fuzz test


@pytest.fixture(scope="module")
def _warm_up():
    """Import and initialise matplotlib, scipy and the fonts once, outside any time limit."""
    seed = next(s for s in SEEDS if "sweep" in s and "simulation" in s)
    text = yaml.safe_dump(seed)
    exercise(
        Case(
            text.encode(),
            None,
            "",
            True,
            ("run", "sweep", "batch"),
            {"run": 1, "sweep": 1, "batch": 1},
        )
    )


@pytest.mark.slow
@settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[
        HealthCheck.too_slow,
        HealthCheck.data_too_large,
        HealthCheck.filter_too_much,
        HealthCheck.function_scoped_fixture,
    ],
)
@given(case=cases())
def test_fuzzed_files_end_cleanly_in_every_command(_warm_up, case):
    exercise(case)


def test_seeds_are_valid_and_run():
    """The unmutated seeds are valid and run: the fuzz starts from working files."""
    for seed in SEEDS:
        text = yaml.safe_dump(seed)
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "seed.yaml"
            path.write_text(text)
            result = invoke("validate", path)
        assert result.exit_code == 0, result.output
        commands = ("run", "sweep") + (("batch",) if "study" in seed else ())
        exercise(Case(text.encode(), seed, "", False, commands, {"run": 1, "sweep": 1, "batch": 1}))


def test_time_limit_catches_a_hang():
    start = time.perf_counter()
    with pytest.raises(Hang), time_limit(0.2):
        while True:
            pass
    assert time.perf_counter() - start < 2


# ---------------------------------------------------------------- regressions: known bugs
# Minimal reproducers of what the fuzz test found; each must end cleanly (exit 0, or 1/2 with
# an `error:` message).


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
    # The bound is the work limit, checked as work: the wall time (3 s of CPU here) is only
    # a hang guard, loose enough for a loaded machine (it timed out at 5 s under load)
    result = end_cleanly(
        "system: {mass: 1, stiffness: 1.0e+8}\ninitial: {displacement: 1.0}\n"
        "simulation: {duration: 10.0, step: 0.01, integrator: rk45}\n",
        "run",
        seconds=60.0,
    )
    assert re.search(r"rk45 stopped at t = \S+ s after 300,0\d\d evaluations", result.stderr)


@pytest.mark.parametrize("number", ["1e-3", "1.0e3", "1E-3", "-2.5e+2"])
def test_exponent_numbers_are_numbers(number, tmp_path):
    # was: PyYAML's YAML 1.1 resolver read 1e-3 and 1.0e3 as text, and the message said
    # "write numbers without quotes" of a number written without quotes
    from springmass.scenario.yaml_reader import parse

    data, _ = parse(f"value: {number}\n", "case.yaml")
    assert data["value"] == float(number)
