"""PyYAML's syntax errors in words: where the mistake is and what to fix."""

from __future__ import annotations

import re

import yaml

from ..errors import shown


def syntax_error(exc: yaml.MarkedYAMLError, lines: list[str]) -> tuple[int | None, str]:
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
