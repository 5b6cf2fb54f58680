"""The bad-scenario corpus: every file in ``tests/bad/`` must be refused cleanly.

Each ``tests/bad/*.yaml`` starts with ``# expect: <fragment>``, the message fragment the
refusal must contain; an optional ``# xfail: <reason>`` line below it marks a known bug.
Files that cannot carry a comment (bytes that are not UTF-8, an empty or over-size file, a
directory, a missing path) are generated into ``tmp_path`` by :data:`GENERATED`.

For every case, ``springmass validate FILE`` and ``springmass run FILE --out DIR`` must both
exit with code 2, print only ``error: FILE[:LINE]: [field -> path] ...`` lines that contain
the fragment and the file name, show no traceback, write nothing under ``DIR`` and leave the
working directory untouched (no ``!!python/...`` payload may run).
"""

from __future__ import annotations

import os
import re
import time
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml
from cli_runner import invoke

from springmass.scenario import MAX_DEPTH, MAX_EXPANDED_NODES, MAX_FILE_BYTES

BAD = Path(__file__).parent / "bad"

VALID = "system: {mass: 1.0, stiffness: 4.0}\nsimulation: {duration: 1.0, step: 0.01}\n"

#: Files the ``!!python/...`` payloads of the corpus would create in the working directory.
PAYLOAD_FILES = ("pwned-apply.txt", "pwned-mkdir", "pwned-new")


def _header(path: Path) -> tuple[str, str | None]:
    lines = path.read_text(encoding="utf-8").splitlines()
    assert lines and lines[0].startswith("# expect: "), f"{path.name}: no '# expect:' line"
    expect = lines[0][len("# expect: ") :]
    xfail = None
    if len(lines) > 1 and lines[1].startswith("# xfail: "):
        xfail = lines[1][len("# xfail: ") :]
    return expect, xfail


def _corpus_params():
    params = []
    for path in sorted(BAD.glob("*.yaml")):
        expect, xfail = _header(path)
        marks = [pytest.mark.xfail(strict=True, reason=xfail)] if xfail else []
        params.append(pytest.param(path.name, expect, marks=marks, id=path.stem))
    return params


# ---------------------------------------------------------------- generated cases


def _write(data: bytes) -> Callable[[Path], Path]:
    def make(folder: Path) -> Path:
        path = folder / "generated.yaml"
        path.write_bytes(data)
        return path

    return make


def _directory(folder: Path) -> Path:
    path = folder / "a-folder.yaml"
    path.mkdir()
    return path


def _link_loop(folder: Path) -> Path:
    path, other = folder / "loop.yaml", folder / "other.yaml"
    path.symlink_to(other)
    other.symlink_to(path)
    return path


def _fifo(folder: Path) -> Path:
    path = folder / "pipe.yaml"
    os.mkfifo(path)
    return path


def _missing(folder: Path) -> Path:
    return folder / "does-not-exist.yaml"


def _oversize(folder: Path) -> Path:
    path = folder / "huge.yaml"
    body = VALID.encode()
    path.write_bytes(body + b"#" * (MAX_FILE_BYTES + 1 - len(body) - 1) + b"\n")
    assert path.stat().st_size == MAX_FILE_BYTES + 1
    return path


#: (how to make the file in a folder, expected fragment), by name
GENERATED = [
    pytest.param(_write(b""), "is empty; a scenario needs a `system:` section", id="zero-bytes"),
    pytest.param(
        _write(b"  \n\n   \n"),
        "is empty; a scenario needs a `system:` section",
        id="whitespace-only",
    ),
    pytest.param(
        _write(b"system: {mass: 1.0\xff, stiffness: 4.0}\n"),
        "is not UTF-8 text (byte 0xff at offset 18)",
        id="non-utf8-byte",
    ),
    pytest.param(
        _write(b"title: caf\xe9\n" + VALID.encode()),
        "is not UTF-8 text (byte 0xe9 at offset 10)",
        id="latin-1-title",
    ),
    pytest.param(
        _write(VALID.encode("utf-16")), "is not UTF-8 text (byte 0xff at offset 0)", id="utf-16"
    ),
    pytest.param(
        _write(bytes(range(256)) * 4),
        "is not UTF-8 text (byte 0x80 at offset 128)",
        id="binary-garbage",
    ),
    pytest.param(
        _write(b"system: {mass: 1.0,\x00 stiffness: 4.0}\n"),
        "is not valid YAML: special characters are not allowed (character U+0000 at line 1)",
        id="nul-byte",
    ),
    pytest.param(
        _write(b"title: bell\x07\n" + VALID.encode()),
        "is not valid YAML: special characters are not allowed (character U+0007 at line 1)",
        id="bel-byte",
    ),
    pytest.param(
        _write(b"system: {mass: 1.0}\nsimulation: {duration: 1.0, step: 0.01}\ntitle: \x1b[2J\n"),
        "is not valid YAML: special characters are not allowed (character U+001B at line 3)",
        id="escape-byte",
    ),
    pytest.param(
        _oversize, f"bytes, over the limit of {MAX_FILE_BYTES} for a scenario", id="over-size"
    ),
    pytest.param(_directory, "is a folder; give its scenario files", id="directory"),
    pytest.param(_link_loop, "is a symbolic link that leads back to itself", id="link-loop"),
    pytest.param(_fifo, "is not a file (a pipe, socket or device)", id="fifo"),
    pytest.param(
        _write(b"system: " + b"[" * 500 + b"]" * 500 + b"\n"),
        f"is nested more than {MAX_DEPTH} levels deep",
        id="nested-500-deep",
    ),
    pytest.param(
        _write(b"system: {mass: 1.0, stiffness: " + b"1" * 5000 + b"}\n"),
        "[system -> stiffness] " + "1" * 57 + "... (5,000 characters) is beyond the range",
        id="integer-of-5000-digits",
    ),
    pytest.param(_missing, "no such file; check the path", id="missing-file"),
]


# ---------------------------------------------------------------- the check


def _snapshot(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def assert_refused(path: Path, fragment: str, work: Path) -> None:
    """Both commands refuse ``path`` with exit 2 and a clean message containing ``fragment``."""
    out = work / "out"
    before = _snapshot(work)
    for args in (("validate", path), ("run", path, "--out", out)):
        result = invoke(*args)
        text = result.output
        context = f"{args[0]} {path.name}:\n{text}"
        assert result.exit_code == 2, context
        assert result.exception is None or isinstance(result.exception, SystemExit), context
        assert "Traceback" not in text, context
        assert fragment in text, context
        assert str(path) in text, context
        lines = [line for line in text.splitlines() if line.strip()]
        assert lines and all(line.startswith(f"error: {path}") for line in lines), context
        # FILE[:LINE]: [field -> path] message, the field path exactly when the fragment has one
        line = next(line for line in lines if fragment in line)
        shape = re.match(rf"error: {re.escape(str(path))}(:\d+)?: (\[[^\]]+\] )?", line)
        assert shape, context
        if fragment.startswith("["):
            assert shape.group(1), f"no line number: {context}"
            assert shape.group(2) and re.fullmatch(r"\[[\w. ]+( -> [\w. ]+)*\] ", shape.group(2)), (
                context
            )
        else:
            assert not shape.group(2), context
        assert not out.exists() or not any(out.iterdir()), f"wrote under --out: {context}"
    assert _snapshot(work) == before, "a bad file changed the working directory"
    for name in PAYLOAD_FILES:
        assert not (work / name).exists()


@pytest.fixture
def work(tmp_path, monkeypatch) -> Path:
    """An empty working directory: relative paths of any payload would land here."""
    folder = tmp_path / "work"
    folder.mkdir()
    monkeypatch.chdir(folder)
    return folder


# ---------------------------------------------------------------- tests


def test_corpus_is_complete():
    files = sorted(BAD.glob("*"))
    assert len(files) >= 35
    assert all(p.suffix == ".yaml" for p in files), "only .yaml files belong in tests/bad/"
    for path in files:
        _header(path)  # every file says what it expects


@pytest.mark.parametrize(("name", "fragment"), _corpus_params())
def test_bad_file_is_refused(name, fragment, work, tmp_path):
    # a copy: the file name in messages is then a plain tmp path, and the run's cwd is `work`
    path = tmp_path / name
    path.write_bytes((BAD / name).read_bytes())
    assert_refused(path, fragment, work)


@pytest.mark.parametrize(("make", "fragment"), GENERATED)
def test_generated_bad_input_is_refused(make, fragment, work, tmp_path):
    assert_refused(make(tmp_path), fragment, work)


def test_not_yaml_gives_the_line_of_the_mistake(work, tmp_path):
    path = tmp_path / "not-yaml.yaml"
    path.write_bytes((BAD / "not-yaml.yaml").read_bytes())
    result = invoke("validate", path)
    assert re.search(
        rf"error: {re.escape(str(path))}:4: is not valid YAML: `stiffness: 4.0` is indented",
        result.output,
    ), result.output


@pytest.mark.parametrize("name", ["billion-laughs.yaml", "alias-bomb-mapping.yaml"])
def test_alias_bomb_is_refused_quickly(name, work, tmp_path):
    path = tmp_path / name
    path.write_bytes((BAD / name).read_bytes())
    for args in (("validate", path), ("run", path, "--out", work / "out")):
        start = time.perf_counter()
        result = invoke(*args)
        elapsed = time.perf_counter() - start
        assert result.exit_code == 2, result.output
        assert f"expands to more than {MAX_EXPANDED_NODES} values" in result.output
        assert elapsed < 2.0, f"{args[0]} took {elapsed:.2f} s"
    assert not (work / "out").exists()


@pytest.mark.parametrize(
    ("name", "created"),
    [
        ("python-object-apply.yaml", "pwned-apply.txt"),
        ("python-object-apply-mkdir.yaml", "pwned-mkdir"),
    ],
)
def test_python_tag_payloads_are_live(name, created, work):
    """Control: with PyYAML's unsafe loader these payloads do create a file, so the corpus
    test's "nothing was created" is a real check, not a vacuous one."""
    yaml.load((BAD / name).read_text(), Loader=yaml.UnsafeLoader)
    assert (work / created).exists()


def test_size_limit_is_inclusive(work, tmp_path):
    path = tmp_path / "at-limit.yaml"
    body = VALID.encode()
    path.write_bytes(body + b"#" * (MAX_FILE_BYTES - len(body) - 1) + b"\n")
    assert path.stat().st_size == MAX_FILE_BYTES
    result = invoke("validate", path)
    assert result.exit_code == 0, result.output


def test_one_bad_file_among_good_ones_stops_everything(work, tmp_path):
    """Every scenario is validated before anything runs: a bad file means no output at all,
    and every bad file is reported, not just the first."""
    good = tmp_path / "good.yaml"
    good.write_text(VALID)
    bad1 = tmp_path / "zero-mass.yaml"
    bad1.write_bytes((BAD / "zero-mass.yaml").read_bytes())
    bad2 = tmp_path / "step-zero.yaml"
    bad2.write_bytes((BAD / "step-zero.yaml").read_bytes())
    out = work / "out"
    for args in (("validate", good, bad1, bad2), ("run", good, bad1, bad2, "--out", out)):
        result = invoke(*args)
        assert result.exit_code == 2, result.output
        assert f"{bad1}:" in result.output and f"{bad2}:" in result.output
        assert "[system -> mass] must be > 0" in result.output
        assert "[simulation -> step] must be > 0" in result.output
        assert "Traceback" not in result.output
    assert not out.exists()


def test_unreadable_file_is_refused(work, tmp_path, unreadable):
    """Regression: a PermissionError escaped as an internal error (exit 1)."""
    path = tmp_path / "locked.yaml"
    path.write_text(VALID)
    unreadable(path)
    assert_refused(path, "cannot be read (permission denied)", work)
