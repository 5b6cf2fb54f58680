"""What a scenario's YAML may hold: bounded size and nesting, keys that are names, number
literals that a double represents. Each check runs on the node graph, before anything is
constructed, so an alias bomb is refused in time and memory proportional to the file."""

from __future__ import annotations

import math
import re
import sys

import yaml

from ..errors import ConfigError, Problem, shown
from .yaml_schema import (
    BOOL,
    DECIMAL_FLOAT,
    DECIMAL_INT,
    FLOAT,
    INF_NAN,
    INT,
    MERGE,
    NULL,
    STR,
)

#: Largest scenario file read [bytes].
MAX_FILE_BYTES = 1_000_000
#: Largest number of values a document may expand to once aliases are followed.
MAX_EXPANDED_NODES = 100_000
#: Deepest nesting of lists and mappings in a document (a scenario needs five or six).
MAX_DEPTH = 50


class Refused(yaml.MarkedYAMLError):
    """A document the loader refuses; ``problem`` is the whole message, in house style."""


def check_literal(node: yaml.ScalarNode) -> None:
    """Refuse a literal that cannot be read (keys included: values are checked sooner,
    with their field path)."""
    message = literal_problem(node)
    if message:
        raise Refused(problem=message, problem_mark=node.start_mark)


def too_deep() -> str:
    return (
        f"is nested more than {MAX_DEPTH} levels deep (lists and mappings inside one "
        "another); a scenario needs a handful: check the brackets and the indentation"
    )


def check_size(root: yaml.Node, source: str) -> None:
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
            raise ConfigError(source, [Problem((), too_deep(), node.start_mark.line + 1)])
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


def key_problem(key: yaml.Node, previous: yaml.Node | None, flow: bool) -> str | None:
    """Why a mapping key is not a name (keys are words: ``mass``, ``damping_ratio``), or None.

    ``previous`` is the value before it in its mapping; ``flow`` whether the mapping is written
    in braces, where ``{stiffness: 1,5}`` reads as the value ``1`` and then a key ``5``.
    """
    if not isinstance(key, yaml.ScalarNode) or key.tag in (STR, MERGE):
        return None  # a list or mapping as a key is refused when it is built
    text = shown(key.value, quote=False)
    if key.tag == NULL:
        if not key.value:
            return "a key is missing before a `:`; write the key's name, as in `mass: 1.0`"
        return f"`{text}` (null) is not a key's name; keys are words, as in `mass: 1.0`"
    if key.tag in (INT, FLOAT):
        if (
            flow
            and key.tag == INT
            and isinstance(previous, yaml.ScalarNode)
            and previous.tag == INT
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
    if key.tag == BOOL:
        return f"`{text}` (a boolean) is not a key's name; keys are words, as in `mass: 1.0`"
    tag = key.tag.replace("tag:yaml.org,2002:", "!!")
    return f"a key tagged `{shown(tag, quote=False)}` is not a name; remove the tag"


def literal_problem(node: yaml.ScalarNode) -> str | None:
    """Why a number literal cannot be read faithfully as a double, or None.

    Checked on the text, before Python converts it: an integer of thousands of digits would
    otherwise hit Python's limit on integer conversion (a ``ValueError``), ``1e400`` would be
    infinite and ``1e-400`` silently 0.
    """
    text = node.value
    if node.tag == INT and not DECIMAL_INT.fullmatch(text):
        return f"!!int {shown(text)} is not a decimal integer; write it in digits 0-9"
    if node.tag == FLOAT and text not in INF_NAN and not DECIMAL_FLOAT.fullmatch(text):
        return f"!!float {shown(text)} is not a decimal number; write it like 1.5 or 2e-3"
    if node.tag not in (INT, FLOAT) or text in INF_NAN:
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
