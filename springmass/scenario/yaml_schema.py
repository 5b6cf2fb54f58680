"""How a plain (unquoted) YAML scalar is read: YAML 1.2's core schema, decimal only."""

from __future__ import annotations

import math
import re

#: Tags of YAML 1.2's core schema and the plain scalars each resolves (the whole text must
#: match). Decimal only: ``0x10`` and ``0o17`` stay text, and a number field says to write
#: 16 or 15 (a scenario's numbers are physical quantities; hexadecimal and octal are never
#: meant, and YAML 1.1 readers take ``0o17`` as text and ``010`` as 8).
NULL = "tag:yaml.org,2002:null"
BOOL = "tag:yaml.org,2002:bool"
INT = "tag:yaml.org,2002:int"
FLOAT = "tag:yaml.org,2002:float"
MERGE = "tag:yaml.org,2002:merge"
DECIMAL_INT = re.compile(r"[-+]?[0-9]+")
#: A plain decimal number: without exponent (``2``, ``-1.``, ``.5``), and with one. The one
#: definition of a number as written, for the reader and for the hints of number fields
#: (which read it before a unit or a ``%``); its groups do not capture, so that patterns
#: built on it keep their group numbers.
DECIMAL = r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)"
DECIMAL_NUMBER = rf"{DECIMAL}(?:[eE][-+]?[0-9]+)?"
DECIMAL_FLOAT = re.compile(DECIMAL_NUMBER)
INF_NAN = {
    **{
        f"{sign}.{word}": sign_value * math.inf
        for sign, sign_value in (("", 1), ("+", 1), ("-", -1))
        for word in ("inf", "Inf", "INF")
    },
    **{f".{word}": math.nan for word in ("nan", "NaN", "NAN")},
}
TRUE, FALSE = ("true", "True", "TRUE"), ("false", "False", "FALSE")
CORE_SCHEMA = [
    (NULL, r"~|null|Null|NULL|", ["~", "n", "N", ""]),
    (BOOL, "|".join(TRUE + FALSE), list("tTfF")),
    (INT, DECIMAL_INT.pattern, list("-+0123456789")),
    (FLOAT, DECIMAL_FLOAT.pattern, list("-+0123456789.")),
    (FLOAT, "|".join(re.escape(text) for text in INF_NAN), list("-+.")),
]


STR = "tag:yaml.org,2002:str"


def reads_as_number(text: str) -> bool:
    """Whether ``text``, written as a plain (unquoted) scalar, is read as a number."""
    return bool(DECIMAL_FLOAT.fullmatch(text)) or text in INF_NAN
