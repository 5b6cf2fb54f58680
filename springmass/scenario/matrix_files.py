"""Matrices of finite-element models read from files beside the scenario.

``mass: {file: model/M.mtx}``: Matrix Market (``.mtx``, :func:`scipy.io.mmread`, the
exchange format of most FE codes; coordinate or array, real or integer, general or
symmetric) or NumPy ``.npz`` (one dense array, or a :func:`scipy.sparse.save_npz` file).
The path is relative to the scenario file's folder, as for table files
(:mod:`.tables`). Sizes are checked from the file's header (Matrix Market's size line, the
``.npy`` headers inside an ``.npz``) before anything is loaded; a problem names the file
and the field in one line.
"""

from __future__ import annotations

import os
import stat
import zipfile

import numpy as np
import scipy.sparse as sp

from ..errors import ConfigError, Problem
from ..sparse_system import MAX_SPARSE_DOF, MAX_SPARSE_NNZ
from .tables import table_path

#: Largest matrix file read [bytes] (20 million entries of Matrix Market text ~ 1 GB).
MAX_MATRIX_FILE_BYTES = 1_000_000_000
#: Most entries of a dense matrix in a file (a 5,000 x 5,000 matrix, 200 MB).
MAX_DENSE_FILE_ENTRIES = 25_000_000
#: The arrays of a ``scipy.sparse.save_npz`` file.
_SPARSE_KEYS = {"format", "shape", "data", "indices", "indptr"}


class _Refusal(Exception):
    """What is wrong with a file; :func:`matrix_header` and :func:`read_matrix` locate it."""


def _refuse(file: str, source: str, where: tuple, message: str) -> ConfigError:
    return ConfigError(source, [Problem(where, f"{file}: {message}")])


def _regular(path) -> None:
    try:
        info = os.stat(path)
    except OSError as exc:
        raise _Refusal(
            f"cannot be read ({exc.strerror or exc}); the path is relative to the scenario "
            "file's folder"
        ) from None
    if not stat.S_ISREG(info.st_mode):
        raise _Refusal("is not a regular file")
    if info.st_size > MAX_MATRIX_FILE_BYTES:
        raise _Refusal(
            f"is {info.st_size:,} bytes, more than the limit of {MAX_MATRIX_FILE_BYTES:,}"
        )


def _npz_headers(path) -> dict[str, tuple[tuple, np.dtype]]:
    """``{name: (shape, dtype)}`` of the arrays of an ``.npz``, from their headers only."""
    out = {}
    try:
        with zipfile.ZipFile(path) as z:
            for name in z.namelist():
                with z.open(name) as f:
                    version = np.lib.format.read_magic(f)
                    read = {
                        (1, 0): np.lib.format.read_array_header_1_0,
                        (2, 0): np.lib.format.read_array_header_2_0,
                    }.get(version)
                    if read is None:
                        raise _Refusal(f"holds {name} in an unknown .npy version {version}")
                    shape, _, dtype = read(f)
                out[name.removesuffix(".npy")] = (shape, dtype)
    except (zipfile.BadZipFile, ValueError, OSError) as exc:
        raise _Refusal(f"is not a NumPy .npz file ({exc})") from None
    return out


def _check_square(shape: tuple, entries: int | None) -> int:
    if len(shape) != 2 or shape[0] != shape[1]:
        raise _Refusal(f"must hold a square matrix; it is {' x '.join(map(str, shape))}")
    n = int(shape[0])
    if n == 0:
        raise _Refusal("holds an empty matrix")
    if n > MAX_SPARSE_DOF:
        raise _Refusal(f"is {n:,} x {n:,}, more than the limit of {MAX_SPARSE_DOF:,} DOF")
    if entries is not None and entries > MAX_SPARSE_NNZ:
        raise _Refusal(f"has {entries:,} entries, more than the limit of {MAX_SPARSE_NNZ:,}")
    return n


def _header(path, file: str) -> tuple[int, str]:
    """``(n, kind)`` of the matrix file, ``kind`` one of "mtx", "npz-sparse", "npz-dense"."""
    _regular(path)
    suffix = os.path.splitext(file)[1].lower()
    if suffix == ".mtx":
        from scipy.io import mminfo

        try:
            rows, cols, entries, form, field, _ = mminfo(str(path))
        except (ValueError, OSError, UnicodeDecodeError) as exc:
            raise _Refusal(f"is not a Matrix Market file ({exc})") from None
        if field not in ("real", "integer", "double"):
            raise _Refusal(f"must hold real numbers; its field is {field!r}")
        if form == "array" and rows * cols > MAX_DENSE_FILE_ENTRIES:
            raise _Refusal(
                f"is a dense {rows:,} x {cols:,} array, more than {MAX_DENSE_FILE_ENTRIES:,} "
                "entries; write it in coordinate (sparse) form"
            )
        return _check_square((rows, cols), entries), "mtx"
    if suffix == ".npz":
        arrays = _npz_headers(path)
        if _SPARSE_KEYS <= set(arrays):
            nnz = int(np.prod(arrays["data"][0]))
            try:
                with np.load(path, allow_pickle=False) as z:
                    shape = tuple(int(v) for v in z["shape"])
            except (ValueError, OSError) as exc:
                raise _Refusal(f"cannot be read as a scipy.sparse .npz ({exc})") from None
            return _check_square(shape, nnz), "npz-sparse"
        if len(arrays) != 1:
            raise _Refusal(
                f"must hold one array (dense) or a scipy.sparse matrix; it holds {sorted(arrays)}"
            )
        ((shape, dtype),) = arrays.values()
        if not (np.issubdtype(dtype, np.floating) or np.issubdtype(dtype, np.integer)):
            raise _Refusal(f"must hold real numbers; its array is of type {dtype}")
        if int(np.prod(shape)) > MAX_DENSE_FILE_ENTRIES:
            raise _Refusal(
                f"holds a dense array of {int(np.prod(shape)):,} entries, more than "
                f"{MAX_DENSE_FILE_ENTRIES:,}; save it with scipy.sparse.save_npz"
            )
        return _check_square(shape, None), "npz-dense"
    raise _Refusal("must be a Matrix Market .mtx or a NumPy .npz file")


def matrix_size(file: str, source: str, where: tuple) -> int:
    """The number of rows of the square matrix in ``file``, from its header only."""
    try:
        return _header(table_path(file, source), file)[0]
    except _Refusal as exc:
        raise _refuse(file, source, where, str(exc)) from None


def read_matrix(file: str, source: str, where: tuple) -> sp.csc_matrix:
    """The matrix in ``file`` (relative to the scenario ``source``) as a CSC matrix.

    Raises
    ------
    ConfigError
        One problem at the YAML path ``where`` naming the file: unreadable, not a regular
        file, too large, not square, not real, or holding a value that is not finite.
    """
    path = table_path(file, source)
    try:
        _, kind = _header(path, file)
        try:
            if kind == "mtx":
                from scipy.io import mmread

                a = mmread(str(path))
            elif kind == "npz-sparse":
                a = sp.load_npz(path)
            else:
                with np.load(path, allow_pickle=False) as z:
                    a = next(iter(z.values()))
        except (ValueError, OSError, TypeError, EOFError) as exc:
            raise _Refusal(f"cannot be read ({exc})") from None
        a = sp.csc_matrix(a, dtype=float)
        a.sum_duplicates()
        bad = np.flatnonzero(~np.isfinite(a.data))
        if bad.size:
            row = int(a.indices[bad[0]])
            col = int(np.searchsorted(a.indptr, bad[0], side="right")) - 1
            raise _Refusal(
                f"entry ({row + 1}, {col + 1}) is {a.data[bad[0]]}: every entry must be finite"
            )
        return a
    except _Refusal as exc:
        raise _refuse(file, source, where, str(exc)) from None
