"""Reading a scenario file safely: size limit, UTF-8, safe YAML, bounded aliases, line numbers.

Only plain data is built (PyYAML's ``SafeLoader``: no ``!!python/...`` tags). Before anything
is constructed the node graph is measured, so an alias bomb ("billion laughs") is refused in
time and memory proportional to the file, not to its expansion, and so is a document nested
deeper than :data:`MAX_DEPTH`. Duplicate keys are errors, not silently overwritten. Every
failure, the file system's included, is a :class:`~springmass.errors.ConfigError`.
"""

from __future__ import annotations

import errno
import re
import stat
from pathlib import Path

import yaml

from ..errors import ConfigError, Problem, shown
from .yaml_limits import (
    MAX_DEPTH,
    MAX_FILE_BYTES,
    Refused,
    check_literal,
    check_size,
    key_problem,
    literal_problem,
    too_deep,
)
from .yaml_schema import BOOL, CORE_SCHEMA, FALSE, FLOAT, INF_NAN, INT, MERGE, STR, TRUE
from .yaml_syntax import syntax_error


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
                raise Refused(problem=too_deep(), problem_mark=self.peek_event().start_mark)
            return compose(anchor)
        finally:
            self._depth -= 1

    # Explicitly tagged scalars (``!!int 0x10``) reach these without the resolver's checks.

    def construct_yaml_int(self, node):
        check_literal(node)
        return int(node.value)

    def construct_yaml_float(self, node):
        check_literal(node)
        return INF_NAN[node.value] if node.value in INF_NAN else float(node.value)

    def construct_yaml_bool(self, node):
        if node.value not in TRUE + FALSE:
            raise Refused(
                problem=f"!!bool {shown(node.value)} is not true or false; write true or false",
                problem_mark=node.start_mark,
            )
        return node.value in TRUE

    def construct_yaml_timestamp(self, node):
        if not self.timestamp_regexp.match(node.value):
            raise Refused(
                problem=f"!!timestamp {shown(node.value)} is not a date; remove the tag",
                problem_mark=node.start_mark,
            )
        return super().construct_yaml_timestamp(node)


# A copy, so that PyYAML's own loaders keep their resolvers: merge keys only, then the core's.
_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag == MERGE]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
for _tag, _pattern, _first in CORE_SCHEMA:
    _Loader.add_implicit_resolver(_tag, re.compile(rf"^(?:{_pattern})$"), _first)
for _tag, _construct in (
    (INT, _Loader.construct_yaml_int),
    (FLOAT, _Loader.construct_yaml_float),
    (BOOL, _Loader.construct_yaml_bool),
    ("tag:yaml.org,2002:timestamp", _Loader.construct_yaml_timestamp),
):
    _Loader.add_constructor(_tag, _construct)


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
        check_size(node, source)
        lines = Lines()
        _index(node, (), lines, source)
        data = loader.construct_document(node)
    except Refused as exc:
        raise ConfigError(source, [Problem((), exc.problem, exc.problem_mark.line + 1)]) from None
    except yaml.MarkedYAMLError as exc:
        line, message = syntax_error(exc, text.splitlines())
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


def _index(node: yaml.Node, path: tuple, lines: dict, source: str) -> None:
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        seen = set()
        previous = None
        for key_node, value_node in node.value:
            message = key_problem(key_node, previous, node.flow_style)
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
        message = literal_problem(node)
        if message:
            raise ConfigError(source, [Problem(path, message, node.start_mark.line + 1)])
        if node.tag != STR and node.style is None and isinstance(lines, Lines):
            lines.plain[path] = node.value
