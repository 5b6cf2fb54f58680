"""Reading scenario files: file-system refusals, nesting and number literals, YAML syntax.

Each refusal is one :class:`~springmass.errors.Problem` with the line where known; the CLI
side (exit 2, one line per problem) is checked by ``tests/test_bad_corpus.py``.
"""

from __future__ import annotations

import os
import pathlib

import pytest

from springmass.config import load_scenario
from springmass.errors import ConfigError
from springmass.yaml_source import MAX_DEPTH, parse, read_text

VALID = "system: {mass: 1.0, stiffness: 4.0}\nsimulation: {duration: 1.0, step: 0.01}\n"


def refusal(text: str):
    """The one problem of parsing ``text``."""
    with pytest.raises(ConfigError) as info:
        parse(text, "case.yaml")
    (problem,) = info.value.problems
    return problem


# ---------------------------------------------------------------- the file system


def test_symbolic_link_loop_is_refused(tmp_path):
    # was: RuntimeError "Symlink loop" from Path.resolve, an internal error
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.symlink_to(b)
    b.symlink_to(a)
    with pytest.raises(ConfigError, match=r"a\.yaml: is a symbolic link that leads back to itself"):
        load_scenario(a)


def test_dangling_link_is_refused(tmp_path):
    link = tmp_path / "gone.yaml"
    link.symlink_to(tmp_path / "nowhere.yaml")
    with pytest.raises(ConfigError, match="is a symbolic link to a file that does not exist"):
        read_text(link)


def test_unreadable_file_is_refused(tmp_path, monkeypatch):
    # the tests run as root, for whom chmod 000 does not stop a read: make open() fail as it
    # does for anyone else
    path = tmp_path / "locked.yaml"
    path.write_text(VALID)
    real_open = pathlib.Path.open

    def denied(self, *args, **kwargs):
        if self == path:
            raise PermissionError(13, "Permission denied", str(self))
        return real_open(self, *args, **kwargs)

    monkeypatch.setattr(pathlib.Path, "open", denied)
    with pytest.raises(ConfigError, match=r"locked\.yaml: cannot be read \(permission denied\)"):
        load_scenario(path)


def test_folder_and_pipe_are_refused_without_blocking(tmp_path):
    folder = tmp_path / "x.yaml"
    folder.mkdir()
    with pytest.raises(ConfigError, match=r"x\.yaml: is a folder, not a file"):
        load_scenario(folder)
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)  # opening it would wait for a writer forever
    with pytest.raises(
        ConfigError, match=r"pipe\.yaml: is not a file \(a pipe, socket or device\)"
    ):
        load_scenario(fifo)


# ---------------------------------------------------------------- nesting


def nested_list(depth: int) -> str:
    """``x: [[...[1]...]]`` with ``depth`` lists and mappings in all (the top mapping counts)."""
    lists = depth - 1
    return "x: " + "[" * lists + "1" + "]" * lists + "\n"


def test_nesting_up_to_the_limit_is_read():
    data, _ = parse(nested_list(MAX_DEPTH), "case.yaml")
    for _ in range(MAX_DEPTH - 1):
        data = data["x"] if isinstance(data, dict) else data[0]
    assert data == [1]


@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 500, 5000])
def test_deep_flow_nesting_is_refused(depth):
    # was: RecursionError in PyYAML's composer at 500 levels, an internal error
    problem = refusal(VALID + nested_list(depth))
    assert problem.line == 3
    assert problem.message.startswith(f"is nested more than {MAX_DEPTH} levels deep")


def test_deep_block_nesting_is_refused():
    text = "".join(f"{'  ' * i}k{i}:\n" for i in range(500)) + "  " * 500 + "v\n"
    problem = refusal(text)
    assert problem.line == MAX_DEPTH + 1  # the mapping of key k50 starts on line 51
    assert f"more than {MAX_DEPTH} levels deep" in problem.message


def test_deep_nesting_through_aliases_is_refused():
    """Each anchor wraps the previous one: the text is 2 levels deep, the data 3,000."""
    text = VALID + "x:\n  - &a0 [1]\n" + "".join(f"  - &a{i} [*a{i - 1}]\n" for i in range(1, 3000))
    problem = refusal(text)
    assert f"more than {MAX_DEPTH} levels deep" in problem.message
    assert problem.line == 4 + MAX_DEPTH  # &a49 is the 51st level (with the top mapping)


# ---------------------------------------------------------------- number literals


def test_integer_of_5000_digits_is_refused_with_its_field():
    # was: Python's int max-str-digits ValueError, an internal error
    text = "system: {mass: 1.0, stiffness: " + "7" * 5000 + "}\n"
    problem = refusal(text)
    assert problem.path == ("system", "stiffness") and problem.line == 1
    assert problem.message == (
        "7" * 57 + "... (5,000 characters) is beyond the range of double precision "
        "(about 1.8e308); rescale the units"
    )


def test_huge_integer_key_is_refused():
    # a key is constructed without the field walk: the constructor refuses it
    problem = refusal(VALID + "? " + "9" * 5000 + "\n: 1\n")
    assert problem.line == 3 and "is beyond the range of double precision" in problem.message


def test_integer_in_range_of_a_double_is_read():
    data, _ = parse("x: " + "9" * 300 + "\n", "case.yaml")
    assert data["x"] == int("9" * 300)
