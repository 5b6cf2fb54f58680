"""Reading a scenario file safely: size limit, UTF-8, safe YAML, bounded aliases, line numbers.

Only plain data is built (PyYAML's ``SafeLoader``: no ``!!python/...`` tags). Before anything
is constructed the node graph is measured, so an alias bomb ("billion laughs") is refused in
time and memory proportional to the file, not to its expansion, and so is a document nested
deeper than :data:`MAX_DEPTH`. Duplicate keys are errors, not silently overwritten. Every
failure, the file system's included, is a :class:`~springmass.errors.ConfigError`.
"""

from __future__ import annotations

import errno
import math
import re
import stat
import sys
from pathlib import Path

import yaml

from .errors import ConfigError, Problem, shown

#: Largest scenario file read [bytes].
MAX_FILE_BYTES = 1_000_000
#: Largest number of values a document may expand to once aliases are followed.
MAX_EXPANDED_NODES = 100_000
#: Deepest nesting of lists and mappings in a document (a scenario needs five or six).
MAX_DEPTH = 50


def read_text(path: Path) -> str:
    """The file's text, refusing what is not a readable regular file, huge files and bytes
    that are not UTF-8."""
    source = str(path)

    def refuse(message: str):
        raise ConfigError(source, [Problem((), message)])

    try:
        info = path.stat()
    except FileNotFoundError:
        if path.is_symlink():
            refuse("is a symbolic link to a file that does not exist; check the link")
        refuse("no such file; check the path")
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            refuse("is a symbolic link that leads back to itself (a loop); check the link")
        refuse(f"cannot be read ({exc.strerror or exc}); check the path")
    except ValueError:  # a NUL character in the path
        refuse("is not a valid path; check the file name")
    if stat.S_ISDIR(info.st_mode):
        refuse("is a folder, not a file; give a scenario .yaml file (a folder goes to `batch`)")
    if not stat.S_ISREG(info.st_mode):
        refuse("is not a file (a pipe, socket or device); give a scenario .yaml file")
    if info.st_size > MAX_FILE_BYTES:
        refuse(f"is {info.st_size} bytes, over the limit of {MAX_FILE_BYTES} for a scenario")
    try:
        with path.open("rb") as file:
            data = file.read(MAX_FILE_BYTES + 1)
    except PermissionError:
        refuse("cannot be read (permission denied); check the file's permissions")
    except OSError as exc:
        refuse(f"cannot be read ({exc.strerror or exc}); check the file")
    if len(data) > MAX_FILE_BYTES:  # grew since, or a file whose size is not known up front
        refuse(f"is over {MAX_FILE_BYTES} bytes, the limit for a scenario")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ConfigError(
            source,
            [
                Problem(
                    (),
                    f"is not UTF-8 text (byte 0x{data[exc.start]:02x} at offset "
                    f"{exc.start}); save the file as UTF-8",
                    line,
                )
            ],
        ) from None


class _Refused(yaml.MarkedYAMLError):
    """A document the loader refuses; ``problem`` is the whole message, in house style."""


#: Tags of YAML 1.2's core schema and the plain scalars each resolves (the whole text must
#: match). Decimal only: ``0x10`` and ``0o17`` stay text, and a number field says to write
#: 16 or 15 (a scenario's numbers are physical quantities; hexadecimal and octal are never
#: meant, and YAML 1.1 readers take ``0o17`` as text and ``010`` as 8).
_NULL = "tag:yaml.org,2002:null"
_BOOL = "tag:yaml.org,2002:bool"
_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"
_MERGE = "tag:yaml.org,2002:merge"
_DECIMAL_INT = re.compile(r"[-+]?[0-9]+")
_DECIMAL_FLOAT = re.compile(r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?")
_INF_NAN = {
    **{
        f"{sign}.{word}": sign_value * math.inf
        for sign, sign_value in (("", 1), ("+", 1), ("-", -1))
        for word in ("inf", "Inf", "INF")
    },
    **{f".{word}": math.nan for word in ("nan", "NaN", "NAN")},
}
_TRUE, _FALSE = ("true", "True", "TRUE"), ("false", "False", "FALSE")
_CORE_SCHEMA = [
    (_NULL, r"~|null|Null|NULL|", ["~", "n", "N", ""]),
    (_BOOL, "|".join(_TRUE + _FALSE), list("tTfF")),
    (_INT, _DECIMAL_INT.pattern, list("-+0123456789")),
    (_FLOAT, _DECIMAL_FLOAT.pattern, list("-+0123456789.")),
    (_FLOAT, "|".join(re.escape(text) for text in _INF_NAN), list("-+.")),
]


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader, reading plain scalars by YAML 1.2's core schema (decimal).

    PyYAML follows YAML 1.1, where ``010`` is 8, ``1:30`` is 90, ``1_000`` is 1000, ``0b101``
    is 5, ``yes``/``on``/``no``/``off`` are booleans, ``2001-01-02`` is a date and
    ``1e-3`` is text (an exponent needed a dot). Here ``010`` is 10, only
    ``true``/``false`` are booleans, and the rest are text, which a number field refuses
    with a hint. Merge keys (``<<``) are kept.

    Composing counts the nesting, so that a document nested too deep is refused before
    PyYAML's recursive composer exhausts the stack.
    """

    _depth = 0

    def compose_sequence_node(self, anchor):
        return self._nested(super().compose_sequence_node, anchor)

    def compose_mapping_node(self, anchor):
        return self._nested(super().compose_mapping_node, anchor)

    def _nested(self, compose, anchor):
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise _Refused(problem=_too_deep(), problem_mark=self.peek_event().start_mark)
            return compose(anchor)
        finally:
            self._depth -= 1

    # Explicitly tagged scalars (``!!int 0x10``) reach these without the resolver's checks.

    def construct_yaml_int(self, node):
        _check_literal(node)
        return int(node.value)

    def construct_yaml_float(self, node):
        _check_literal(node)
        return _INF_NAN[node.value] if node.value in _INF_NAN else float(node.value)

    def construct_yaml_bool(self, node):
        if node.value not in _TRUE + _FALSE:
            raise _Refused(
                problem=f"!!bool {shown(node.value)} is not true or false; write true or false",
                problem_mark=node.start_mark,
            )
        return node.value in _TRUE

    def construct_yaml_timestamp(self, node):
        if not self.timestamp_regexp.match(node.value):
            raise _Refused(
                problem=f"!!timestamp {shown(node.value)} is not a date; remove the tag",
                problem_mark=node.start_mark,
            )
        return super().construct_yaml_timestamp(node)


# A copy, so that PyYAML's own loaders keep their resolvers: merge keys only, then the core's.
_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag == _MERGE]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
for _tag, _pattern, _first in _CORE_SCHEMA:
    _Loader.add_implicit_resolver(_tag, re.compile(rf"^(?:{_pattern})$"), _first)
for _tag, _construct in (
    (_INT, _Loader.construct_yaml_int),
    (_FLOAT, _Loader.construct_yaml_float),
    (_BOOL, _Loader.construct_yaml_bool),
    ("tag:yaml.org,2002:timestamp", _Loader.construct_yaml_timestamp),
):
    _Loader.add_constructor(_tag, _construct)


def reads_as_number(text: str) -> bool:
    """Whether ``text``, written as a plain (unquoted) scalar, is read as a number."""
    return bool(_DECIMAL_FLOAT.fullmatch(text)) or text in _INF_NAN


def _check_literal(node: yaml.ScalarNode) -> None:
    """Refuse a literal that cannot be read (keys included: values are checked sooner,
    with their field path)."""
    message = _literal_problem(node)
    if message:
        raise _Refused(problem=message, problem_mark=node.start_mark)


def _too_deep() -> str:
    return (
        f"is nested more than {MAX_DEPTH} levels deep (lists and mappings inside one "
        "another); a scenario needs a handful: check the brackets and the indentation"
    )


class Lines(dict):
    """A map from field path to 1-based line; ``plain[path]`` is the text as written of each
    plain scalar not read as text (``010`` for the 10 at ``("name",)``), for hints."""

    def __init__(self):
        super().__init__()
        self.plain: dict[tuple, str] = {}


def parse(text: str, source: str) -> tuple[object, Lines]:
    """Parse one YAML document into plain data and a map from field path to 1-based line."""
    loader = None
    try:
        loader = _Loader(text)  # its reader already refuses control characters
        node = loader.get_single_node()
        if node is None:
            raise ConfigError(
                source, [Problem((), "is empty; a scenario needs a `system:` section")]
            )
        _check_size(node, source)
        lines = Lines()
        _index(node, (), lines, source)
        data = loader.construct_document(node)
    except _Refused as exc:
        raise ConfigError(source, [Problem((), exc.problem, exc.problem_mark.line + 1)]) from None
    except yaml.MarkedYAMLError as exc:
        line, message = _syntax_error(exc, text.splitlines())
        raise ConfigError(source, [Problem((), f"is not valid YAML: {message}", line)]) from None
    except yaml.reader.ReaderError as exc:
        line = text[: exc.position].count("\n") + 1
        code = exc.character if isinstance(exc.character, int) else ord(exc.character)
        problem = Problem(
            (),
            f"is not valid YAML: {exc.reason} (character U+{code:04X} at line {line}); remove it",
            line,
        )
        raise ConfigError(source, [problem]) from None
    except yaml.YAMLError:  # unmarked: none is known to be raised while reading
        problem = Problem((), "is not valid YAML; check the indentation, colons and brackets")
        raise ConfigError(source, [problem]) from None
    finally:
        if loader is not None:
            loader.dispose()
    return data, lines


def _syntax_error(exc: yaml.MarkedYAMLError, lines: list[str]) -> tuple[int | None, str]:
    """``(line, message)`` of PyYAML's error: where the mistake is (not where PyYAML gave up,
    often the line after) and what to fix, in words."""
    problem, context = exc.problem or "", exc.context or ""
    at, opened = exc.problem_mark, exc.context_mark
    if at is None:
        return None, problem or context or "unreadable"
    row, column = at.line, at.column + 1

    def text(i: int) -> str:
        return lines[i] if 0 <= i < len(lines) else ""

    def quoted(i: int) -> str:
        return f"`{shown(text(i).strip(), quote=False)}`"

    def above(i: int) -> int:
        """The line of content above line ``i`` (-1 if none): no blank or comment line."""
        i -= 1
        while i >= 0 and (not text(i).strip() or text(i).lstrip().startswith("#")):
            i -= 1
        return i

    def indent(i: int) -> int:
        return len(text(i)) - len(text(i).lstrip(" "))

    def has_colon(i: int) -> bool:
        return bool(re.search(r":(\s|$)", text(i)))

    def is_key(i: int) -> bool:
        """Whether line ``i`` looks like a key whose colon is missing."""
        return not has_colon(i) and not text(i).lstrip().startswith(("-", "[", "{", "'", '"'))

    def no_colon(i: int) -> tuple[int, str]:
        key, _, rest = text(i).strip().partition(" ")
        if ":" in key and not rest:  # `mass:1.0`
            name, _, value = key.partition(":")
            return i + 1, f"{quoted(i)} needs a space after the `:`; write `{name}: {value}`"
        fix = f"{key}: {rest.strip()}" if rest else f"{key}:"
        return i + 1, f"{quoted(i)} has no `:` after its key; write `{shown(fix, quote=False)}`"

    def first_without_colon(i: int) -> int:
        """The first of the lines without a colon that end at line ``i``, at its indent."""
        while above(i) >= 0 and indent(above(i)) == indent(i) and is_key(above(i)):
            i = above(i)
        return i

    found = re.search(r"but (?:found|got) '(.*)'$", problem)
    token = found[1] if found else ""
    if problem.startswith("found character '\\t'"):
        return row + 1, f"a tab at column {column}; YAML indents with spaces only: use spaces"
    if problem in ("could not find expected ':'", "mapping values are not allowed here"):
        # PyYAML forgets a key longer than 1024 characters: its colon seems to be missing
        for i in sorted({row} | ({opened.line} if opened else set())):
            colon = re.search(r":(\s|$)", text(i))
            if colon and colon.start() - indent(i) > 1024:
                return i + 1, (
                    f"a key of {colon.start() - indent(i):,} characters; keys are short words "
                    "(a YAML key is at most 1024 characters), as in `mass: 1.0`"
                )
    if problem == "could not find expected ':'" and opened is not None:
        return no_colon(opened.line)
    if problem == "mapping values are not allowed here":
        if has_colon(row) and text(row).index(":") < at.column:
            return row + 1, (
                f"a second `:` at column {column}, inside a value; put each key on a line of "
                'its own, or the value in quotes (title: "a: b")'
            )
        prev = above(row)
        if prev >= 0 and is_key(prev):
            return no_colon(first_without_colon(prev))
        if prev >= 0 and indent(row) > indent(prev):
            return row + 1, (
                f"{quoted(row)} is indented more than {quoted(prev)} above it, which already "
                "has a value; indent the keys of one mapping alike"
            )
    if (
        problem.startswith("expected <block end>")
        and token == ":"
        and re.match(r"\?(\s|$)", text(row).lstrip())
    ):
        return row + 1, (
            "a `?` (complex key) with no key after it; write the key's name, as in `mass: 1.0`"
        )
    if problem.startswith("expected <block end>"):
        if token in ("}", "]"):
            return row + 1, f"a `{token}` at column {column} closes no bracket; remove it"
        prev = above(row)
        if prev >= 0 and text(prev).lstrip().startswith("- ") and indent(prev) == indent(row):
            return row + 1, (
                f"{quoted(row)} is indented like the `-` above it; indent it 2 more spaces to "
                "continue that list entry, or start it with `- ` for a new one"
            )
        if prev >= 0 and is_key(prev):
            return no_colon(first_without_colon(prev))
        levels = sorted({indent(i) for i in range(row) if text(i).strip()} - {indent(row)})
        spaces = "space" if indent(row) == 1 else "spaces"
        if not levels:
            return row + 1, f"{quoted(row)} at column {column} cannot continue what is above it"
        what = (
            "entries of one list" if text(row).lstrip().startswith("-") else "keys of one mapping"
        )
        return row + 1, (
            f"{quoted(row)} is indented by {indent(row)} {spaces}, unlike the lines above it "
            f"({' or '.join(map(str, levels))}); indent the {what} alike"
        )
    if context == "while parsing a flow node" and token == ",":
        return (
            row + 1,
            f"an empty entry at column {column} (a `,` with no value before it); remove the `,`",
        )
    if context in ("while parsing a flow mapping", "while parsing a flow sequence") and opened:
        bracket = "{" if "mapping" in context else "["
        close = "}" if bracket == "{" else "]"
        where = f"line {row + 1}, column {column}" if row != opened.line else f"column {column}"
        what = "the end of the file" if token == "<stream end>" else f"`{token}`"
        if token.startswith("<") and token != "<stream end>":
            what = "the next key or value"
        return opened.line + 1, (
            f"the `{bracket}` at column {opened.column + 1} is not closed (found {what} at "
            f"{where}); add the `{close}`, or a `,` between two entries"
        )
    if context.startswith("while scanning a") and "quoted scalar" in context and opened:
        if problem.startswith(("found unknown escape character", "expected escape sequence")):
            # PyYAML marks the letter after the backslash, or the first digit after `\x`
            start = at.column - (1 if problem.startswith("found") else 2)
            escape = re.match(r"\\.[0-9A-Fa-f]*", text(row)[start:])
            escape = escape[0][:10] if escape else "\\"
            return row + 1, (
                f"a bad escape `{shown(escape, quote=False)}` at column {start + 1} in a "
                "double-quoted text; use single quotes, or write \\\\ for a backslash"
            )
        if problem.startswith("found unexpected"):
            return opened.line + 1, (
                f"the quote at column {opened.column + 1} is never closed; add the closing quote"
            )
    if problem.startswith("found undefined alias"):
        name = problem.split("'")[1] if "'" in problem else "?"
        return row + 1, (
            f"the alias `*{name}` at column {column} refers to no anchor `&{name}` above "
            "it; define the anchor first or remove the alias"
        )
    if context.startswith("found duplicate anchor") and opened is not None:
        return row + 1, (
            f"an anchor defined twice (first at line {opened.line + 1}); rename one of them"
        )
    if context == "expected a single document in the stream":
        return row + 1, "a second document begins here; keep one scenario per file"
    if problem.startswith("could not determine a constructor for the tag"):
        tag = problem.split("'")[1] if "'" in problem else "?"
        tag = tag.replace("tag:yaml.org,2002:", "!!")
        return row + 1, (
            f"the tag `{shown(tag, quote=False)}` at column {column} is not allowed: a "
            "scenario is plain data; remove the tag"
        )
    if problem.startswith("found character") and "cannot start any token" in problem:
        char = problem.split("'")[1] if "'" in problem else "?"
        return row + 1, (
            f"a value cannot start with `{char}` (column {column}); put the value in quotes"
        )
    if problem.startswith("expected alphabetic or numeric character") and opened is not None:
        sign = text(opened.line)[opened.column : opened.column + 1] or "&"
        return row + 1, (
            f"`{sign}` at column {opened.column + 1} must be followed by an anchor's name; "
            f"put the value in quotes if `{sign}` is meant as text"
        )
    if problem.startswith("expected the node content") and token in (",", "]", "}"):
        return row + 1, f"a value is missing before the `{token}` at column {column}"
    if problem == "sequence entries are not allowed here":
        return row + 1, (
            f"a `-` list entry at column {column} cannot follow a key on its line; start the "
            "list on the next line, indented, or put the value in quotes"
        )
    if problem.startswith("found unhashable key"):
        return row + 1, f"a list or mapping used as a key at column {column}; keys are names"
    if problem.startswith("expected '<document start>'"):
        # content after `...`, or a `%` directive without its `---` (or after the content)
        marker = next((i for i in range(row, -1, -1) if text(i).startswith(("%", "..."))), None)
        if marker is not None and text(marker).startswith("%"):
            return marker + 1, (
                f"the directive {quoted(marker)} must stand at the top of the file, followed "
                "by a `---` line; remove it (a scenario needs no directive)"
            )
        if marker is not None:
            return row + 1, (
                f"{quoted(row)} comes after `...` (line {marker + 1}), which ends the document; "
                "remove the `...`, or the lines after it"
            )
        return row + 1, (
            f"{quoted(row)} has more after its value (at column {column}); a scenario is one "
            "mapping of `key: value` lines: put the value in quotes, or start a key here"
        )
    if problem == "found duplicate YAML directive":
        return row + 1, "a second `%YAML` directive; keep one (a scenario needs none)"
    if problem.startswith("found incompatible YAML document"):
        return row + 1, (
            f"{quoted(row)} asks for a YAML version other than 1.x; write `%YAML 1.2` or "
            "remove the line"
        )
    if context == "while scanning a directive" or problem.startswith("duplicate tag handle"):
        return row + 1, (
            f"{quoted(row)} is not a directive this reader knows (`%YAML 1.2`); remove the line"
        )
    if problem.startswith("expected the node content") and token == "<document end>":
        return row + 1, (
            "`...` (the end-of-document marker) stands where a value is expected; remove it"
        )
    if problem.startswith("expected the node content") and token == "<stream end>":
        return row + 1, (
            "the file ends where a value is expected; add the value, and close any `[` or `{`"
        )
    if context == "while scanning a block scalar":
        return row + 1, (
            f"after `|` or `>` only `-`, `+` or a digit 1-9 may follow on the line (found "
            f"{'`' + token + '`' if token else 'something else'} at column {column}); put the "
            "text on the lines below, indented, or the value in quotes"
        )
    if found := re.match(r"expected an? (mapping|sequence|scalar) node, but found (\w+)", problem):
        tag = re.match(r"!\S*", text(row)[at.column :])
        tag = f"`{shown(tag[0], quote=False)}`" if tag else "its tag"
        value = {"mapping": "a mapping", "sequence": "a list", "scalar": "a single value"}
        return row + 1, (
            f"the value at column {column} is {value.get(found[2], found[2])}, which {tag} does "
            "not fit; remove the tag"
        )
    if (
        isinstance(exc, yaml.constructor.ConstructorError)
        or context.startswith(("while parsing a tag", "while scanning a tag"))
        or problem.startswith("found undefined tag handle")
    ):
        mark = opened or at
        return mark.line + 1, (
            f"the tag at column {mark.column + 1} cannot be read here: a scenario is plain "
            "data; remove the tag"
        )
    found_words = {
        "<stream end>": "the end of the file",
        "<document end>": "`...`",
        "<document start>": "`---`",
        "<block mapping start>": "a new key",
        "<block sequence start>": "a `-` list",
        "<block end>": "the end of an indented block",
        "<scalar>": "a value",
        "<alias>": "an alias",
        "<anchor>": "an anchor",
        "<tag>": "a tag",
        "<directive>": "a `%` directive",
        "?": "a `?` key",
    }
    what = found_words.get(token, f"`{shown(token, quote=False)}`" if token else "text")
    return row + 1, (
        f"cannot read {what} at column {column} here; check the indentation, colons, brackets "
        "and quotes on this line and the one above"
    )


def _check_size(root: yaml.Node, source: str) -> None:
    """Refuse documents whose alias-expanded size exceeds the limit, or that refer to themselves."""
    sizes: dict[int, int] = {}
    depths: dict[int, int] = {}
    open_nodes: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        if not done:
            if key in sizes:
                continue
            if key in open_nodes:
                raise ConfigError(
                    source,
                    [
                        Problem(
                            (),
                            "contains a YAML alias that refers to itself; remove it",
                            node.start_mark.line + 1,
                        )
                    ],
                )
            open_nodes.add(key)
            stack.append((node, True))
            stack.extend((c, False) for c in _children(node) if id(c) not in sizes)
            continue
        open_nodes.discard(key)
        children = _children(node)
        sizes[key] = 1 + sum(sizes[id(c)] for c in children)
        depths[key] = (
            0
            if isinstance(node, yaml.ScalarNode)
            else 1 + max((depths[id(c)] for c in children), default=0)
        )
        if depths[key] > MAX_DEPTH:  # nested through aliases: the text is checked sooner
            raise ConfigError(source, [Problem((), _too_deep(), node.start_mark.line + 1)])
        if sizes[key] > MAX_EXPANDED_NODES:
            past = _past_limit(root)
            if past is not None:  # the text itself holds too much, aliases or not
                message = (
                    f"holds more than {MAX_EXPANDED_NODES} values (keys and entries, counted "
                    "from the top; the limit is passed on this line); a scenario needs far "
                    "fewer: shorten the lists or split the file"
                )
                raise ConfigError(source, [Problem((), message, past.start_mark.line + 1)])
            message = (
                f"expands to more than {MAX_EXPANDED_NODES} values through YAML aliases; "
                "write the values out or remove the anchors"
            )
            raise ConfigError(source, [Problem((), message, node.start_mark.line + 1)])


def _past_limit(root: yaml.Node) -> yaml.Node | None:
    """The value written in the text that takes the count of values over the limit, in the
    order of the text (each alias counted once, as written), or None if the text is under it."""
    seen: set[int] = set()
    stack = [root]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if len(seen) > MAX_EXPANDED_NODES:
            return node
        stack.extend(reversed(_children(node)))
    return None


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


def _index(node: yaml.Node, path: tuple, lines: dict, source: str) -> None:
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        seen = set()
        previous = None
        for key_node, value_node in node.value:
            message = _key_problem(key_node, previous, node.flow_style)
            if message:
                raise ConfigError(source, [Problem(path, message, key_node.start_mark.line + 1)])
            previous = value_node
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else str(key_node.tag)
            if key in seen:
                raise ConfigError(
                    source,
                    [
                        Problem(
                            path + (key,), "appears twice; keep one", key_node.start_mark.line + 1
                        )
                    ],
                )
            seen.add(key)
            lines[path + (key,)] = key_node.start_mark.line + 1
            _index(value_node, path + (key,), lines, source)
    elif isinstance(node, yaml.SequenceNode):
        for i, child in enumerate(node.value):
            _index(child, path + (i,), lines, source)
    else:
        message = _literal_problem(node)
        if message:
            raise ConfigError(source, [Problem(path, message, node.start_mark.line + 1)])
        if node.tag != _STR and node.style is None and isinstance(lines, Lines):
            lines.plain[path] = node.value


_STR = "tag:yaml.org,2002:str"


def _key_problem(key: yaml.Node, previous: yaml.Node | None, flow: bool) -> str | None:
    """Why a mapping key is not a name (keys are words: ``mass``, ``damping_ratio``), or None.

    ``previous`` is the value before it in its mapping; ``flow`` whether the mapping is written
    in braces, where ``{stiffness: 1,5}`` reads as the value ``1`` and then a key ``5``.
    """
    if not isinstance(key, yaml.ScalarNode) or key.tag in (_STR, _MERGE):
        return None  # a list or mapping as a key is refused when it is built
    text = shown(key.value, quote=False)
    if key.tag == _NULL:
        if not key.value:
            return "a key is missing before a `:`; write the key's name, as in `mass: 1.0`"
        return f"`{text}` (null) is not a key's name; keys are words, as in `mass: 1.0`"
    if key.tag in (_INT, _FLOAT):
        if (
            flow
            and key.tag == _INT
            and isinstance(previous, yaml.ScalarNode)
            and previous.tag == _INT
            and previous.end_mark.index + 1 == key.start_mark.index  # `1,5`, no space
        ):
            number = shown(previous.value, quote=False)
            fix = f"write {number}.{text} with a decimal point"
            if len(key.value) == 3:  # 1,500 may be a thousands separator
                fix = f"write {number}{text} (no separators), or {number}.{text}"
            return (
                f"`{number},{text}` is read as the value {number} and a key {text}: a comma "
                f"inside a number? {fix}"
            )
        return f"the number `{text}` is not a key's name; keys are words, as in `mass: 1.0`"
    if key.tag == _BOOL:
        return f"`{text}` (a boolean) is not a key's name; keys are words, as in `mass: 1.0`"
    tag = key.tag.replace("tag:yaml.org,2002:", "!!")
    return f"a key tagged `{shown(tag, quote=False)}` is not a name; remove the tag"


def _literal_problem(node: yaml.ScalarNode) -> str | None:
    """Why a number literal cannot be read faithfully as a double, or None.

    Checked on the text, before Python converts it: an integer of thousands of digits would
    otherwise hit Python's limit on integer conversion (a ``ValueError``), ``1e400`` would be
    infinite and ``1e-400`` silently 0.
    """
    text = node.value
    if node.tag == _INT and not _DECIMAL_INT.fullmatch(text):
        return f"!!int {shown(text)} is not a decimal integer; write it in digits 0-9"
    if node.tag == _FLOAT and text not in _INF_NAN and not _DECIMAL_FLOAT.fullmatch(text):
        return f"!!float {shown(text)} is not a decimal number; write it like 1.5 or 2e-3"
    if node.tag not in (_INT, _FLOAT) or text in _INF_NAN:
        return None
    value = abs(float(text))  # no digit limit, unlike int()
    if value == math.inf:
        return (
            f"{shown(text, quote=False)} is beyond the range of double precision "
            "(about 1.8e308); rescale the units"
        )
    if value < sys.float_info.min and re.search(r"[1-9]", re.split("[eE]", text)[0]):
        read = "as 0" if value == 0 else f"with lost digits, as {value:.3g}"
        return (
            f"{shown(text, quote=False)} is below the range of double precision (about "
            f"2.2e-308: it would be read {read}); write 0 or rescale the units"
        )
    return None
