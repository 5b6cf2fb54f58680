"""pydantic's validation errors in the house's words: one :class:`Problem` per error, with
its field path (union tags removed), its line, and a hint (the key meant, the unit)."""

from __future__ import annotations

import difflib
import typing

from pydantic import BaseModel

from ..errors import Problem, shown
from .loads import LIST_TAGS, LOAD_TAGS
from .model import Scenario
from .values import NOT_NUMBER, describe, number_hint, unit_of

#: Union members by the tag pydantic puts in an error's location.
_TAGGED = {
    "system-one-dof": "OneDofSystem",
    "system-matrices": "MatrixSystem",
    "system-chain": "ChainSystem",
    "system-files": "FileSystem",
    "damping-file": "MatrixFile",
    "damping-matrix": None,
    "damping-rayleigh": "RayleighDamping",
    "damping-modal": "ModalDamping",
    "initial-one": "InitialState",
    "initial-list": "InitialState",
    "values-list": None,
    "amplitude-list": None,
    "amplitude-file": "VectorFile",
    "values-range": "Range",
    **LOAD_TAGS,
    **dict.fromkeys(LIST_TAGS),
}


def _models_in(annotation) -> list[type[BaseModel]]:
    """Every model class an annotation can hold (through Optional, unions, lists)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for arg in typing.get_args(annotation) for m in _models_in(arg)]


def _keys_at(loc: tuple) -> list[str]:
    """The keys allowed in the mapping at ``loc`` (an error location, tags included)."""
    models: list[type[BaseModel]] = [Scenario]
    for part in loc:
        if isinstance(part, int):
            continue
        if part in LIST_TAGS:  # a list of tagged members: their own tags come next
            continue
        if part in _TAGGED:
            models = [m for m in models if m.__name__ == _TAGGED[part]]
            continue
        models = [
            m
            for model in models
            if part in model.model_fields
            for m in _models_in(model.model_fields[part].annotation)
        ]
    return sorted({name for model in models for name in model.model_fields})


#: pydantic's bound errors: the comparison they failed and the ``ctx`` key of the bound.
_BOUNDS = {
    "greater_than": (">", "gt"),
    "greater_than_equal": (">=", "ge"),
    "less_than": ("<", "lt"),
    "less_than_equal": ("<=", "le"),
}


#: Keys written under other names: the textbook's symbols and other programs' names.
_SYNONYMS = {
    "zeta": ("damping_ratio",),
    "xi": ("damping_ratio",),
    "k": ("stiffness", "springs"),
    "m": ("mass", "masses"),
    "c": ("damping", "dampers"),
    "wn": ("natural_frequency",),
    "omega_n": ("natural_frequency",),
    "omegan": ("natural_frequency",),
    "omega": ("frequency", "natural_frequency"),
    "w": ("frequency",),
    "dt": ("step",),
    "h": ("step",),
    "t_end": ("duration",),
    "tend": ("duration",),
    "x0": ("displacement",),
    "v0": ("velocity",),
    "f0": ("amplitude",),
    "force": ("amplitude", "forcing"),
    "method": ("integrator",),
    "solver": ("integrator",),
}


def problem_from_error(error: dict, lines: dict[tuple, int]) -> Problem:
    path = tuple(p for p in error["loc"] if p not in _TAGGED)
    kind = error["type"]
    field = (error.get("ctx") or {}).get("field")
    if field:
        path += (field,)
    ctx = error.get("ctx") or {}
    if kind in ("number", "vector") and isinstance(ctx.get("text"), str):
        hint = number_hint(ctx["text"], unit_of(path))
        message = NOT_NUMBER[kind].format(**{**ctx, "hint": hint})
    elif kind == "extra_forbidden":
        key = str(path[-1]) if path else ""
        allowed = _keys_at(tuple(error["loc"][:-1]))
        synonyms = [k for k in _SYNONYMS.get(key.lower(), ()) if k in allowed]
        # close: a typo (stifness, stpo), not another word of a shared suffix (mass_ratio)
        close = synonyms[:1] or difflib.get_close_matches(key, allowed, n=1, cutoff=0.7)
        hint = (
            f"; did you mean {close[0]!r}?"
            if close
            else f"; remove it (allowed here: {', '.join(allowed)})"
        )
        message = f"unknown key {shown(key)}{hint}"
    elif kind == "missing":
        message = "is required"
    elif kind in ("model_type", "model_attributes_type", "dict_type"):
        message = f"must be a mapping of keys to values, not {describe(error.get('input'))}"
    elif kind == "list_type":
        message = f"must be a list, not {describe(error.get('input'))}"
    elif kind == "string_type":
        plain = getattr(lines, "plain", {}).get(path)
        key = path[-1] if path and isinstance(path[-1], str) else None
        hint = (
            f' (write {key}: "{shown(plain, quote=False)}" to keep it as text)'
            if plain and key
            else ""
        )
        message = f"must be text, not {describe(error.get('input'))}{hint}"
    elif kind in ("int_type", "int_from_float", "int_parsing"):
        value = error.get("input")
        hint = (
            f" (write {int(value)})"
            if isinstance(value, float) and value.is_integer()
            else number_hint(value)
        )
        message = f"must be a whole number, not {describe(value)}{hint}"
    elif kind in _BOUNDS:
        symbol, key = _BOUNDS[kind]
        bound = (error.get("ctx") or {}).get(key)
        message = f"must be {symbol} {bound}, not {describe(error.get('input'))}"
    elif kind == "literal_error":
        expected = error.get("ctx", {}).get("expected", "")
        message = f"must be one of {expected}, not {describe(error.get('input'))}"
    else:
        message = error["msg"]
        if message.startswith("Value error, "):
            message = message[len("Value error, ") :]
    return Problem(path, message, line_of(path + tuple(ctx.get("at", ())), lines))


def line_of(path: tuple, lines: dict) -> int | None:
    for cut in range(len(path), -1, -1):
        if path[:cut] in lines:
            return lines[path[:cut]]
    return None
