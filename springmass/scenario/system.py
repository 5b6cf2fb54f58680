"""The ``system:`` section: one DOF, matrices (with damping specs) or a chain.

Each form builds the core's :class:`~springmass.system.LinearSystem`; the core's
``ValueError`` becomes a :class:`FieldError` located at the scenario's key.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..damping import modal_damping, rayleigh_damping
from ..system import LinearSystem
from .field_errors import FieldError
from .field_errors import core_call as _core
from .field_errors import located as _located
from .field_errors import matrix_errors as _matrix_errors
from .values import Matrix, Model, NonNegative, Positive, Vector, tagged

__all__ = ["FieldError", "SystemSpec"]  # FieldError: raised here, caught by the builders


class OneDofSystem(Model):
    """One degree of freedom, by ``mass``/``damping``/``stiffness`` or by
    ``natural_frequency``/``damping_ratio`` (and ``mass``, default 1 kg)."""

    mass: Positive | None = None
    damping: NonNegative | None = None
    stiffness: NonNegative | None = None
    natural_frequency: Positive | None = None
    damping_ratio: NonNegative | None = None

    @model_validator(mode="after")
    def _one_form(self):
        modal = self.natural_frequency is not None or self.damping_ratio is not None
        physical = self.stiffness is not None or self.damping is not None
        if modal and physical:
            raise PydanticCustomError(
                "system_form",
                "give either stiffness/damping or natural_frequency/damping_ratio, not both",
            )
        if modal and self.natural_frequency is None:
            raise PydanticCustomError(
                "system_form", "damping_ratio needs natural_frequency (rad/s) beside it"
            )
        if not modal:
            if self.stiffness is None:
                raise PydanticCustomError(
                    "system_form",
                    "needs stiffness (N/m) with mass (kg), or natural_frequency (rad/s)",
                )
            if self.mass is None:
                raise PydanticCustomError("system_form", "needs mass (kg) beside stiffness")
        return self

    def dof_count(self) -> int:
        return 1

    def build(self) -> LinearSystem:
        m = 1.0 if self.mass is None else self.mass
        if self.natural_frequency is not None:
            k = m * self.natural_frequency**2
            c = 2.0 * (self.damping_ratio or 0.0) * math.sqrt(k * m)
            return LinearSystem.single(m, c, k)
        return LinearSystem.single(m, self.damping or 0.0, self.stiffness)


class RayleighCoefficients(Model):
    alpha: NonNegative = 0.0
    beta: NonNegative = 0.0


class RayleighDamping(Model):
    """``C = alpha M + beta K``."""

    rayleigh: RayleighCoefficients


class ModalDamping(Model):
    """The same damping ratio for every mode, or one per mode (lowest first)."""

    modal: Vector

    @field_validator("modal")
    @classmethod
    def _ratios(cls, value):
        if any(z < 0 for z in value):
            raise PydanticCustomError("non_negative", "damping ratios must be >= 0")
        return value


def _damping_kind(value: Any) -> str | None:
    if isinstance(value, RayleighDamping):
        return "damping-rayleigh"
    if isinstance(value, ModalDamping):
        return "damping-modal"
    if isinstance(value, dict):
        if "rayleigh" in value:
            return "damping-rayleigh"
        if "modal" in value:
            return "damping-modal"
        return None
    return "damping-matrix"


DampingSpec = tagged(
    _damping_kind,
    "damping_form",
    "must be a matrix, {rayleigh: {alpha: .., beta: ..}} or {modal: ratio or [ratios]}",
    damping_matrix=Matrix,
    damping_rayleigh=RayleighDamping,
    damping_modal=ModalDamping,
)


class MatrixSystem(Model):
    """N degrees of freedom by matrices (lists of rows, SI units)."""

    # chosen (see _system_kind) when mass or stiffness is a list: so in the JSON Schema too
    model_config = ConfigDict(
        json_schema_extra={
            "anyOf": [
                {"properties": {"mass": {"type": "array"}}},
                {"properties": {"stiffness": {"type": "array"}}},
            ]
        }
    )

    mass: Matrix
    stiffness: Matrix
    damping: DampingSpec | None = None

    def dof_count(self) -> int:
        return len(self.mass)

    def build(self) -> LinearSystem:
        """The system; a :class:`FieldError` with every problem of the matrices at once."""
        n = len(self.mass)
        errors = []
        for name, a in (("stiffness", self.stiffness), ("damping", self.damping)):
            if isinstance(a, list) and len(a) != n:
                errors.append(((name,), f"must be {n}x{n} like mass; got {len(a)}x{len(a)}"))
        if errors:  # the matrices cannot even be compared
            raise FieldError(items=errors)
        damping = self.damping
        M, K = np.array(self.mass), np.array(self.stiffness)
        given = np.array(damping) if isinstance(damping, list) else np.zeros_like(M)
        errors = _matrix_errors(M, given, K, _MATRIX_FIELDS)
        if isinstance(damping, ModalDamping) and len(damping.modal) not in (1, n):
            errors.append(
                (
                    ("damping", "modal"),
                    f"must be one ratio or {n} (one per mode); got {len(damping.modal)}",
                )
            )
        if errors:
            raise FieldError(items=errors)
        if isinstance(damping, RayleighDamping):
            C = rayleigh_damping(M, K, damping.rayleigh.alpha, damping.rayleigh.beta)
        elif isinstance(damping, ModalDamping):
            C = _core(("damping", "modal"), lambda: modal_damping(M, K, damping.modal))
        else:
            C = given
        return _core((), lambda: LinearSystem(M, C, K), names=_MATRIX_FIELDS)


_MATRIX_FIELDS = {"`M`": "mass", "`C`": "damping", "`K`": "stiffness"}


class MatrixFile(Model):
    """A matrix in a file beside the scenario (``.mtx`` or ``.npz``; see
    :mod:`.matrix_files`)."""

    file: str


def _file_damping_kind(value: Any) -> str | None:
    if isinstance(value, MatrixFile) or (isinstance(value, dict) and "file" in value):
        return "damping-file"
    kind = _damping_kind(value)
    return None if kind == "damping-matrix" else kind


FileDampingSpec = tagged(
    _file_damping_kind,
    "damping_form",
    "must be {file: ..}, {rayleigh: {alpha: .., beta: ..}} or {modal: ratio or [ratios]}",
    damping_file=MatrixFile,
    damping_rayleigh=RayleighDamping,
    damping_modal=ModalDamping,
)


class FileSystem(Model):
    """N degrees of freedom by matrices in files (an FE model's ``M``, ``K`` and ``C``)."""

    mass: MatrixFile
    stiffness: MatrixFile
    damping: FileDampingSpec | None = None

    def files(self) -> list[tuple[str, MatrixFile]]:
        named = [("mass", self.mass), ("stiffness", self.stiffness), ("damping", self.damping)]
        return [(name, f) for name, f in named if isinstance(f, MatrixFile)]

    def dof_count(self, source: str) -> int:
        """The size of ``mass``, from its file's header (nothing else is read)."""
        from .matrix_files import matrix_size

        return matrix_size(self.mass.file, source, ("system", "mass"))

    def _read(self, source: str):
        """``(M, C, K)`` as read (sparse, of one size; ``C`` from Rayleigh coefficients);
        ``ConfigError`` naming the file and field of the first unreadable file."""
        import scipy.sparse as sp  # here: a plain run must not import scipy

        from .matrix_files import read_matrix

        read = {name: read_matrix(f.file, source, ("system", name)) for name, f in self.files()}
        M, K = read["mass"], read["stiffness"]
        n, damping = M.shape[0], self.damping
        sizes = [(name, a.shape[0]) for name, a in read.items() if a.shape[0] != n]
        if sizes:
            raise FieldError(
                items=[
                    ((name,), f"{getattr(self, name).file}: is {m}x{m}, but mass is {n}x{n}")
                    for name, m in sizes
                ]
            )
        C = read.get("damping", sp.csc_matrix((n, n)))
        if isinstance(damping, RayleighDamping):
            C = damping.rayleigh.alpha * M + damping.rayleigh.beta * K
        return M, C, K

    def _problems(self, M, C, K) -> list[tuple[tuple, str]]:
        """Every rule the matrices break (:func:`sparse_problems`), located at their files."""
        from ..sparse_system import sparse_problems

        names = {
            f"`{k}`": field for k, field in (("M", "mass"), ("C", "damping"), ("K", "stiffness"))
        }
        errors = []
        for message in sparse_problems(M, C, K):
            path, text = _located((), message, names)
            f = getattr(self, path[0]) if path else None
            errors.append((path, f"{f.file}: {text}" if isinstance(f, MatrixFile) else text))
        damping, n = self.damping, M.shape[0]
        if isinstance(damping, ModalDamping) and len(damping.modal) not in (1, n):
            errors.append(
                (
                    ("damping", "modal"),
                    f"must be one ratio or {n} (one per mode); got {len(damping.modal)}",
                )
            )
        return errors

    def _matrices(self, source: str):
        """``(M, C, K)`` read and checked; ``ConfigError`` naming the file and field of the
        first unreadable file, a :class:`FieldError` with every rule the matrices break."""
        M, C, K = self._read(source)
        errors = self._problems(M, C, K)
        if errors:
            raise FieldError(items=errors)
        return M, C, K

    def build(self, source: str) -> LinearSystem:
        """The dense system (within the dense limit, checked from the header); errors as
        :meth:`_matrices`."""
        M, C, K = self._matrices(source)
        damping = self.damping
        Md, Kd = M.toarray(), K.toarray()  # within the dense limit (checked from the header)
        if isinstance(damping, ModalDamping):
            Cd = _core(("damping", "modal"), lambda: modal_damping(Md, Kd, damping.modal))
        else:
            Cd = C.toarray()
        return _core((), lambda: LinearSystem(Md, Cd, Kd), names=_MATRIX_FIELDS)

    def build_sparse(self, source: str):
        """The :class:`~springmass.sparse_system.SparseSystem` of a model above the dense
        limit (never densified); errors as :meth:`_matrices`, and modal damping refused
        (its ``C`` is dense)."""
        from ..sparse_system import SparseSystem

        if isinstance(self.damping, ModalDamping):
            raise FieldError(
                ("damping", "modal"),
                "makes a dense C (every mode's ratio): above the dense limit give "
                "{rayleigh: {alpha: .., beta: ..}} or a damping matrix {file: ..}",
            )
        M, C, K = self._read(source)
        try:  # the system checks itself once; the located messages only when it fails
            return SparseSystem(M, C, K)
        except ValueError as exc:
            raise FieldError(items=self._problems(M, C, K) or [((), str(exc))]) from None


_CHAIN_FIELDS = {
    "`M`": ("chain", "masses"),
    "`C`": ("chain", "dampers"),
    "`K`": ("chain", "springs"),
}


class ChainSpec(Model):
    masses: Vector
    springs: Vector
    dampers: Vector | None = None


class ChainSystem(Model):
    """``wall - k1/c1 - m1 - k2/c2 - m2 ... [- k_{n+1}/c_{n+1} - wall]``."""

    chain: ChainSpec

    def dof_count(self) -> int:
        return len(self.chain.masses)

    def build(self) -> LinearSystem:
        """The system; a :class:`FieldError` with every problem of the chain at once."""
        c = self.chain
        errors = []
        for name, values in (
            ("masses", c.masses),
            ("springs", c.springs),
            ("dampers", c.dampers or []),
        ):
            if any(v < 0 for v in values):
                errors.append((("chain", name), "must all be >= 0"))
        if any(v == 0 for v in c.masses):
            errors.append((("chain", "masses"), "must all be > 0"))
        n = len(c.masses)
        if len(c.springs) not in (n, n + 1):
            errors.append(
                (
                    ("chain", "springs"),
                    f"needs {n} entries (left wall only) or {n + 1} (walls at both "
                    f"ends) for {n} masses; got {len(c.springs)}",
                )
            )
        if c.dampers is not None and len(c.dampers) != len(c.springs):
            errors.append(
                (
                    ("chain", "dampers"),
                    f"needs as many entries as springs ({len(c.springs)}); got {len(c.dampers)}",
                )
            )
        if errors:
            raise FieldError(items=errors)
        return _core(
            (), lambda: LinearSystem.chain(c.masses, c.springs, c.dampers), names=_CHAIN_FIELDS
        )


def _system_kind(value: Any) -> str | None:
    if isinstance(value, BaseModel):
        return {
            OneDofSystem: "system-one-dof",
            MatrixSystem: "system-matrices",
            ChainSystem: "system-chain",
            FileSystem: "system-files",
        }.get(type(value))
    if not isinstance(value, dict):
        return None
    if "chain" in value:
        return "system-chain"
    if isinstance(value.get("mass"), dict) or isinstance(value.get("stiffness"), dict):
        return "system-files"
    if isinstance(value.get("mass"), list) or isinstance(value.get("stiffness"), list):
        return "system-matrices"
    return "system-one-dof"


SystemSpec = tagged(
    _system_kind,
    "system_form",
    "must be a mapping: mass/damping/stiffness, natural_frequency/damping_ratio, matrices, "
    "matrix files ({file: ..}), or chain",
    system_one_dof=OneDofSystem,
    system_matrices=MatrixSystem,
    system_chain=ChainSystem,
    system_files=FileSystem,
)
