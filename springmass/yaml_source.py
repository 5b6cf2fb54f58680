"""Reading a scenario file safely: size limit, UTF-8, safe YAML, bounded aliases, line numbers.

Only plain data is built (PyYAML's ``SafeLoader``: no ``!!python/...`` tags). Before anything
is constructed the node graph is measured, so an alias bomb ("billion laughs") is refused in
time and memory proportional to the file, not to its expansion. Duplicate keys are errors,
not silently overwritten.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from .errors import ConfigError, Problem

#: Largest scenario file read [bytes].
MAX_FILE_BYTES = 1_000_000
#: Largest number of values a document may expand to once aliases are followed.
MAX_EXPANDED_NODES = 100_000


def read_text(path: Path) -> str:
    """The file's text, refusing directories, missing files, huge files and non-UTF-8 bytes."""
    source = str(path)
    if not path.exists():
        raise ConfigError(source, [Problem((), "no such file; check the path")])
    if not path.is_file():
        raise ConfigError(source, [Problem((), "is not a file; give a scenario .yaml file")])
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise ConfigError(
            source,
            [Problem((), f"is {size} bytes, over the limit of {MAX_FILE_BYTES} for a scenario")],
        )
    data = path.read_bytes()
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
    """PyYAML's safe loader, with YAML 1.2's floats: ``1e-3`` and ``1.0e3`` are numbers.

    PyYAML follows YAML 1.1, where an exponent needs a dot and a sign (``1.0e-3``), so that
    ``step: 1e-3`` would silently be the text "1e-3".
    """


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def parse(text: str, source: str) -> tuple[object, dict[tuple, int]]:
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
        lines: dict[tuple, int] = {}
        _index(node, (), lines, source)
        data = loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        what = exc.problem or exc.context or "invalid YAML"
        problem = Problem((), f"is not valid YAML{where}: {what}", line)
        raise ConfigError(source, [problem]) from None
    except yaml.reader.ReaderError as exc:
        line = text[: exc.position].count("\n") + 1
        code = exc.character if isinstance(exc.character, int) else ord(exc.character)
        problem = Problem(
            (),
            f"is not valid YAML: {exc.reason} (character U+{code:04X} at line {line}); remove it",
            line,
        )
        raise ConfigError(source, [problem]) from None
    except yaml.YAMLError as exc:
        raise ConfigError(source, [Problem((), f"is not valid YAML: {exc}")]) from None
    finally:
        if loader is not None:
            loader.dispose()
    return data, lines


def _check_size(root: yaml.Node, source: str) -> None:
    """Refuse documents whose alias-expanded size exceeds the limit, or that refer to themselves."""
    sizes: dict[int, int] = {}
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
        sizes[key] = 1 + sum(sizes[id(c)] for c in _children(node))
        if sizes[key] > MAX_EXPANDED_NODES:
            raise ConfigError(
                source,
                [
                    Problem(
                        (),
                        f"expands to more than {MAX_EXPANDED_NODES} values through YAML "
                        "aliases; write the values out or remove the anchors",
                        node.start_mark.line + 1,
                    )
                ],
            )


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
        for key_node, value_node in node.value:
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
