"""The error of a ``system:`` spec, located at its scenario keys: the core's ``ValueError``
messages (each beginning with the core's name of a matrix, e.g. ``"`K` must be symmetric"``)
placed at the field they came from (``stiffness``)."""

from __future__ import annotations

from ..system import matrix_problems


class FieldError(ValueError):
    """Problems of a ``system:`` spec: ``items`` is a list of ``(path, message)``."""

    def __init__(self, path: tuple = (), message: str = "", items=None):
        self.items = list(items) if items is not None else [(path, message)]
        super().__init__("; ".join(m for _, m in self.items))


def located(path: tuple, message: str, names: dict | None) -> tuple[tuple, str]:
    """``(path, message)`` of a core message: ``names`` maps the core's parameter names
    (the message's first word, e.g. ``"`M`"``) to scenario keys, so that
    ``"`K` must be symmetric"`` lands on ``stiffness``."""
    for core_name, field in (names or {}).items():
        if message.startswith(core_name):
            field = field if isinstance(field, tuple) else (field,)
            return path + field, message[len(core_name) :].strip()
    return path, message


def core_call(path: tuple, build, names: dict[str, str] | None = None):
    """Call into the core; turn its ``ValueError`` into a field error at ``path``."""
    try:
        return build()
    except ValueError as exc:
        raise FieldError(*located(path, str(exc), names)) from None


def matrix_errors(M, C, K, names: dict) -> list[tuple[tuple, str]]:
    """Every rule the matrices break (:func:`springmass.system.matrix_problems`), located."""
    return [located((), message, names) for message in matrix_problems(M, C, K)]
