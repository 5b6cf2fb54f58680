"""A load's force vector from a file beside the scenario: ``amplitude: {file: model/f.npz}``.

A large model's force has one entry per DOF, too many to write in YAML: it is read from a
NumPy ``.npz`` holding one 1-D array of ``n`` real numbers [N] (``numpy.savez(path, f=F)``),
relative to the scenario file's folder as for matrix files (:mod:`.matrix_files`). The
array's header is checked (one array, 1-D, real, at most
:data:`~springmass.sparse_system.MAX_SPARSE_DOF` entries) before it is loaded; its length
against the model and its values (finite) after. Each problem is one line naming the file
and the field.
"""

from __future__ import annotations

import os

import numpy as np

from ..errors import ConfigError, Problem
from .tables import table_path
from .values import Model


class VectorFile(Model):
    """A force vector [N] in a ``.npz`` file beside the scenario (one 1-D array)."""

    file: str


def read_vector(file: str, source: str, where: tuple, n: int) -> np.ndarray:
    """The vector in ``file`` (relative to the scenario ``source``), shape (n,) [N].

    Raises
    ------
    ConfigError
        One problem at the YAML path ``where`` naming the file: unreadable, too large, not
        one 1-D real array, not ``n`` entries long, or holding a value that is not finite.
    """
    from ..sparse_system import MAX_SPARSE_DOF  # here: a plain run must not import scipy
    from .matrix_files import _npz_headers, _Refusal, _regular

    path = table_path(file, source)
    try:
        _regular(path)
        if os.path.splitext(file)[1].lower() != ".npz":
            raise _Refusal("must be a NumPy .npz file holding one 1-D array (numpy.savez)")
        arrays = _npz_headers(path)
        if len(arrays) != 1:
            raise _Refusal(f"must hold one array (the force vector); it holds {sorted(arrays)}")
        ((shape, dtype),) = arrays.values()
        if not (np.issubdtype(dtype, np.floating) or np.issubdtype(dtype, np.integer)):
            raise _Refusal(f"must hold real numbers; its array is of type {dtype}")
        if len(shape) != 1:
            raise _Refusal(
                f"must hold a 1-D array (one force per DOF); it is {' x '.join(map(str, shape))}"
            )
        if shape[0] > MAX_SPARSE_DOF:
            raise _Refusal(f"has {shape[0]:,} entries, more than the limit of {MAX_SPARSE_DOF:,}")
        if shape[0] != n:
            raise _Refusal(
                f"must have {n:,} entries, one per degree of freedom; it has {shape[0]:,}"
            )
        try:
            with np.load(path, allow_pickle=False) as z:
                f = np.asarray(next(iter(z.values())), dtype=float)
        except (ValueError, OSError, EOFError) as exc:
            raise _Refusal(f"cannot be read ({exc})") from None
        bad = np.flatnonzero(~np.isfinite(f))
        if bad.size:
            raise _Refusal(f"entry {bad[0] + 1} is {f[bad[0]]}: every entry must be finite")
        return f
    except _Refusal as exc:
        raise ConfigError(source, [Problem(where, f"{file}: {exc}")]) from None
