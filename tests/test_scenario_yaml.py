"""Reading scenario files: file-system refusals, nesting and number literals, YAML syntax.

Each refusal is one :class:`~springmass.errors.Problem` with the line where known; the CLI
side (exit 2, one line per problem) is checked by ``tests/test_bad_corpus.py``.
"""

from __future__ import annotations

import os

import pytest

from springmass.errors import ConfigError
from springmass.scenario import MAX_DEPTH, MAX_EXPANDED_NODES, load_scenario
from springmass.scenario.yaml_reader import parse, read_text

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


def test_unreadable_file_is_refused(tmp_path, unreadable):
    path = tmp_path / "locked.yaml"
    path.write_text(VALID)
    unreadable(path)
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
    # refused as a key before it is converted (Python's limit on integer digits)
    problem = refusal(VALID + "? " + "9" * 5000 + "\n: 1\n")
    assert problem.line == 3 and problem.message == (
        "the number `" + "9" * 57 + "... (5,000 characters)` is not a key's name; keys are "
        "words, as in `mass: 1.0`"
    )


def test_integer_in_range_of_a_double_is_read():
    data, _ = parse("x: " + "9" * 300 + "\n", "case.yaml")
    assert data["x"] == int("9" * 300)


# ---------------------------------------------------------------- YAML 1.2 core schema


@pytest.mark.parametrize(
    ("literal", "value"),
    [
        # was (YAML 1.1): 8, 90, 1000, 16, 15, 5 and True for yes/no/on/off, a date
        ("010", 10),
        ("-007", -7),
        ("+5", 5),
        ("1:30", "1:30"),
        ("1_000", "1_000"),
        ("0x10", "0x10"),
        ("0o17", "0o17"),
        ("0b101", "0b101"),
        ("yes", "yes"),
        ("no", "no"),
        ("on", "on"),
        ("off", "off"),
        ("y", "y"),
        ("2001-01-02", "2001-01-02"),
        ("=", "="),
        # the same in both
        ("true", True),
        ("True", True),
        ("FALSE", False),
        ("tRue", "tRue"),
        ("null", None),
        ("~", None),
        ("", None),
        ("1e-3", 1e-3),
        ("1.", 1.0),
        (".5", 0.5),
        ("-2.5E+2", -250.0),
        ("0.0e-999", 0.0),
        ("1e-300", 1e-300),
        ("1.7976931348623157e308", 1.7976931348623157e308),
        (".inf", float("inf")),
        ("-.Inf", float("-inf")),
    ],
)
def test_plain_scalars_follow_the_yaml_1_2_core_schema(literal, value):
    data, _ = parse(f"x: {literal}\n", "case.yaml")
    assert data["x"] == value and type(data["x"]) is type(value)


def test_nan_is_read():
    data, _ = parse("x: .NaN\n", "case.yaml")
    assert data["x"] != data["x"]


def test_pyyaml_keeps_its_own_resolvers():
    """The loader's schema is its own copy: PyYAML's SafeLoader still reads YAML 1.1."""
    import yaml

    parse("x: 010\n", "case.yaml")
    assert yaml.safe_load("x: 010\ny: yes\n") == {"x": 8, "y": True}


def test_merge_keys_still_merge():
    data, _ = parse("a: &a {mass: 1}\nb: {<<: *a, stiffness: 4}\n", "case.yaml")
    assert data["b"] == {"mass": 1, "stiffness": 4}


@pytest.mark.parametrize(
    ("literal", "message"),
    [
        # was: 1e-400 silently 0, although magnitudes below 1e-100 are refused
        (
            "1e-400",
            "1e-400 is below the range of double precision (about 2.2e-308: it would be read "
            "as 0); write 0 or rescale the units",
        ),
        (
            "-4.9e-324",
            "-4.9e-324 is below the range of double precision (about 2.2e-308: it would be "
            "read with lost digits, as 4.94e-324); write 0 or rescale the units",
        ),
        (
            "1e400",
            "1e400 is beyond the range of double precision (about 1.8e308); rescale the units",
        ),
        (
            "-1.8e308",
            "-1.8e308 is beyond the range of double precision (about 1.8e308); rescale the units",
        ),
    ],
)
def test_literals_a_double_cannot_hold_are_refused(literal, message):
    problem = refusal(f"system:\n  stiffness: {literal}\n")
    assert (problem.path, problem.line, problem.message) == (("system", "stiffness"), 2, message)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        # were: ValueError, KeyError and AttributeError from PyYAML's constructors
        ("x: !!int 0x10\n", "!!int '0x10' is not a decimal integer; write it in digits 0-9"),
        ("x: !!float abc\n", "!!float 'abc' is not a decimal number; write it like 1.5 or 2e-3"),
        ("x: !!bool yes\n", "!!bool 'yes' is not true or false; write true or false"),
        ("x: !!timestamp soon\n", "!!timestamp 'soon' is not a date; remove the tag"),
    ],
)
def test_explicit_tags_on_bad_text_are_refused(text, message):
    problem = refusal(text)
    assert (problem.line, problem.message) == (1, message)


def test_explicit_int_tag_on_digits_is_read():
    data, _ = parse('x: !!int "012"\n', "case.yaml")
    assert data["x"] == 12


# ---------------------------------------------------------------- YAML syntax, in words


@pytest.mark.parametrize(
    ("text", "line", "message"),
    [
        # was: PyYAML's own text, e.g. "expected <block end>, but found '<block mapping start>'",
        # and for a missing colon the line after the mistake
        (
            "system:\n  mass 1.0\n  stiffness: 4.0\n",
            2,  # PyYAML: line 3, "mapping values are not allowed here"
            "`mass 1.0` has no `:` after its key; write `mass: 1.0`",
        ),
        (
            "system:\n  mass 1.0\n  damping 0.1\n\n  # comment\n  stiffness: 4.0\n",
            2,
            "`mass 1.0` has no `:` after its key; write `mass: 1.0`",
        ),
        (
            "system:\n  mass: 1.0\n  stiffness 4.0\nsimulation: {duration: 1}\n",
            3,  # PyYAML: line 4, "could not find expected ':'"
            "`stiffness 4.0` has no `:` after its key; write `stiffness: 4.0`",
        ),
        ("system\n  mass: 1.0\n", 1, "`system` has no `:` after its key; write `system:`"),
        (
            "system:\n  mass:1.0\n  stiffness: 4.0\n",
            2,
            "`mass:1.0` needs a space after the `:`; write `mass: 1.0`",
        ),
        (
            "system:\n  mass: 1.0\n stiffness: 4.0\n",
            3,
            "`stiffness: 4.0` is indented by 1 space, unlike the lines above it (0 or 2); "
            "indent the keys of one mapping alike",
        ),
        (
            "system:\n  mass: 1.0\n    stiffness: 4.0\n",
            3,
            "`stiffness: 4.0` is indented more than `mass: 1.0` above it, which already has a "
            "value; indent the keys of one mapping alike",
        ),
        (
            "a:\n  - 1\n - 2\n",
            3,
            "`- 2` is indented by 1 space, unlike the lines above it (0 or 2); indent the "
            "entries of one list alike",
        ),
        (
            "initial:\n  - displacement: 1\n  velocity: 2\n",
            3,
            "`velocity: 2` is indented like the `-` above it; indent it 2 more spaces to "
            "continue that list entry, or start it with `- ` for a new one",
        ),
        (
            "system:\n\tmass: 1.0\n",
            2,
            "a tab at column 1; YAML indents with spaces only: use spaces",
        ),
        (
            "system: {mass: 1.0, stiffness: 4.0\nsimulation: {duration: 1.0}\n",
            1,  # PyYAML: line 2
            "the `{` at column 9 is not closed (found `:` at line 2, column 11); add the `}`, "
            "or a `,` between two entries",
        ),
        (
            "system: [1, 2\n",
            1,
            "the `[` at column 9 is not closed (found the end of the file at line 2, column 1); "
            "add the `]`, or a `,` between two entries",
        ),
        ("system: {mass: 1.0}}\n", 1, "a `}` at column 20 closes no bracket; remove it"),
        (
            "a: [1,,2]\n",
            1,
            "an empty entry at column 7 (a `,` with no value before it); remove the `,`",
        ),
        ("a: @x\n", 1, "a value cannot start with `@` (column 4); put the value in quotes"),
        (
            "a: & b\n",
            1,
            "`&` at column 4 must be followed by an anchor's name; put the value in quotes if "
            "`&` is meant as text",
        ),
        (
            "a: - 1\n",
            1,
            "a `-` list entry at column 4 cannot follow a key on its line; start the list on "
            "the next line, indented, or put the value in quotes",
        ),
        (
            'title: "abc\nsystem: {mass: 1}\n',
            1,
            "the quote at column 8 is never closed; add the closing quote",
        ),
        (
            "title: a: b\n",
            1,
            "a second `:` at column 9, inside a value; put each key on a line of its own, or the "
            'value in quotes (title: "a: b")',
        ),
        (
            "system: *x\n",
            1,
            "the alias `*x` at column 9 refers to no anchor `&x` above it; define the anchor "
            "first or remove the alias",
        ),
        ("a: 1\n---\nb: 2\n", 2, "a second document begins here; keep one scenario per file"),
        (
            "system: !!python/object/apply:os.system ['true']\n",
            1,
            "the tag `!!python/object/apply:os.system` at column 9 is not allowed: a scenario "
            "is plain data; remove the tag",
        ),
        # was: PyYAML's own text, or a wrong cause
        (
            VALID + "...\ngarbage: [\n",
            4,  # PyYAML: "expected '<document start>', but found '<block mapping start>'"
            "`garbage: [` comes after `...` (line 3), which ends the document; remove the "
            "`...`, or the lines after it",
        ),
        (
            VALID + "%YAML 1.2\n",
            3,  # PyYAML: "expected '<document start>', but found '<stream end>'", line 4
            "the directive `%YAML 1.2` must stand at the top of the file, followed by a `---` "
            "line; remove it (a scenario needs no directive)",
        ),
        (
            "%YAML 1.1\n%YAML 1.1\n---\n" + VALID,
            2,  # PyYAML: "found duplicate YAML directive"
            "a second `%YAML` directive; keep one (a scenario needs none)",
        ),
        (
            "%YAML 2.0\n---\n" + VALID,
            1,  # PyYAML: "found incompatible YAML document"
            "`%YAML 2.0` asks for a YAML version other than 1.x; write `%YAML 1.2` or remove "
            "the line",
        ),
        (
            "...\n",
            1,  # PyYAML: "expected the node content, but found '<document end>'"
            "`...` (the end-of-document marker) stands where a value is expected; remove it",
        ),
        (
            "system: |x\n  a\n",
            1,  # PyYAML: "expected chomping or indentation indicators, but found 'x'"
            "after `|` or `>` only `-`, `+` or a digit 1-9 may follow on the line (found `x` at "
            "column 10); put the text on the lines below, indented, or the value in quotes",
        ),
        (
            '"abc" def\n',
            1,  # PyYAML: "expected '<document start>', but found '<scalar>'"
            '`"abc" def` has more after its value (at column 7); a scenario is one mapping of '
            "`key: value` lines: put the value in quotes, or start a key here",
        ),
        (
            "system: !!map\n- 1\n",
            1,  # PyYAML: "expected a mapping node, but found sequence"
            "the value at column 9 is a list, which `!!map` does not fit; remove the tag",
        ),
        (
            "a: !!binary xx\n",
            1,  # PyYAML: "failed to decode base64 data"
            "the tag at column 4 cannot be read here: a scenario is plain data; remove the tag",
        ),
        (
            "k" * 1100 + ": 1\n",
            1,  # was: "has no `:` after its key" (PyYAML: "mapping values are not allowed here")
            "a key of 1,100 characters; keys are short words (a YAML key is at most 1024 "
            "characters), as in `mass: 1.0`",
        ),
        (
            VALID + "k" * 1100 + ": 1\n",
            3,  # was: "has no `:` after its key; write `kkk...:`"
            "a key of 1,100 characters; keys are short words (a YAML key is at most 1024 "
            "characters), as in `mass: 1.0`",
        ),
        (
            'system:\n  mass: "\\x4"\n',
            2,  # was: "the quote ... is never closed"
            "a bad escape `\\x4` at column 10 in a double-quoted text; use single quotes, or "
            "write \\\\ for a backslash",
        ),
        (
            'title: "a \\q"\n',
            1,
            "a bad escape `\\q` at column 11 in a double-quoted text; use single quotes, or "
            "write \\\\ for a backslash",
        ),
        (
            "system:\n  mass: 1\n  ? : 3\n",
            3,  # was: "`? : 3` is indented by 2 spaces, unlike the lines above it"
            "a `?` (complex key) with no key after it; write the key's name, as in `mass: 1.0`",
        ),
        (
            "a: !foo!x 1\n",
            1,  # PyYAML: "found undefined tag handle '!foo!'"
            "the tag at column 4 cannot be read here: a scenario is plain data; remove the tag",
        ),
    ],
)
def test_syntax_errors_say_where_and_what_to_fix(text, line, message):
    problem = refusal(text)
    assert (problem.line, problem.message) == (line, f"is not valid YAML: {message}")


def test_no_pyyaml_text_reaches_the_user_for_an_unmapped_error():
    # an error no rule above names gets the house-style fallback, in plain words
    # PyYAML: "expected the node content, but found '-'" (while parsing a flow node)
    problem = refusal("system: {-\n")
    assert (problem.line, problem.message) == (
        1,
        "is not valid YAML: cannot read `-` at column 10 here; check the indentation, colons, "
        "brackets and quotes on this line and the one above",
    )
    # PyYAML: "expected the node content, but found '<stream end>'"
    problem = refusal("system: [\n")
    assert problem.message == (
        "is not valid YAML: the file ends where a value is expected; add the value, and close "
        "any `[` or `{`"
    )


# ---------------------------------------------------------------- keys are names


@pytest.mark.parametrize(
    ("text", "line", "message"),
    [
        # was (from pydantic): "[system -> 5] Keys should be strings", no hint
        (
            "system: {mass: 1, stiffness: 1,5}\n",
            1,
            "`1,5` is read as the value 1 and a key 5: a comma inside a number? write 1.5 with "
            "a decimal point",
        ),
        (
            "system: {mass: 1,500, stiffness: 1}\n",
            1,
            "`1,500` is read as the value 1 and a key 500: a comma inside a number? write 1500 "
            "(no separators), or 1.500",
        ),
        # was: "[system -> 1] Keys should be strings"
        (
            "system: {mass: 1, stiffness: 1, true: 2}\n",
            1,
            "`true` (a boolean) is not a key's name; keys are words, as in `mass: 1.0`",
        ),
        # was: "fn.yaml:1: [system -> None] Keys should be strings", on the wrong line
        (
            "system:\n  mass: 1\n  stiffness: 1\n  ~: 2\n",
            4,
            "`~` (null) is not a key's name; keys are words, as in `mass: 1.0`",
        ),
        (
            "system: {mass: 1,\n  ? : 3}\n",
            2,
            "a key is missing before a `:`; write the key's name, as in `mass: 1.0`",
        ),
        (
            "system:\n  mass: 1\n  2.5: 3\n",
            3,
            "the number `2.5` is not a key's name; keys are words, as in `mass: 1.0`",
        ),
        (
            "system: {mass: 1, 5: 3}\n",  # a key after a text value: no comma hint
            1,
            "the number `5` is not a key's name; keys are words, as in `mass: 1.0`",
        ),
    ],
)
def test_keys_that_are_not_text_are_refused_on_their_line(text, line, message):
    problem = refusal(text)
    assert (problem.path, problem.line, problem.message) == (("system",), line, message)


def test_merge_keys_are_not_refused_as_keys():
    data, _ = parse("a: &a {x: 1}\nb: {<<: *a, y: 2}\n", "case.yaml")
    assert data["b"] == {"x": 1, "y": 2}


# ---------------------------------------------------------------- size


def test_a_long_list_without_aliases_holds_too_many_values():
    # was: "expands to more than 100000 values through YAML aliases; ... remove the anchors"
    text = VALID + "initial: {displacement: [" + ",".join(["1"] * MAX_EXPANDED_NODES) + "]}\n"
    problem = refusal(text)
    assert problem.line == 3 and problem.message.startswith(
        f"holds more than {MAX_EXPANDED_NODES} values (keys and entries, counted from the top; "
        "the limit is passed on this line); a scenario needs far fewer"
    )
    assert "alias" not in problem.message


def test_many_keys_are_refused_on_the_line_that_passes_the_limit():
    # was: the alias message, on line 1
    text = VALID + "".join(f"k{i}: 1\n" for i in range(MAX_EXPANDED_NODES // 2))
    problem = refusal(text)
    # VALID holds 13 values in document order (the document, 6 keys, 2 mappings, 4 numbers);
    # then each line holds a key and its value
    assert problem.line == 3 + (MAX_EXPANDED_NODES + 1 - 13 - 1) // 2
    assert "holds more than" in problem.message and "alias" not in problem.message


def test_aliases_are_named_only_when_they_expand_the_document():
    text = "a: &a [" + ",".join(["1"] * 1000) + "]\nb: [" + ",".join(["*a"] * 200) + "]\n"
    problem = refusal(text)
    assert problem.message.startswith(f"expands to more than {MAX_EXPANDED_NODES} values through")
