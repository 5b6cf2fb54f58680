"""Write the finite-element models the shipped configs ``configs/fe-beam.yaml`` and
``configs/fe-lattice.yaml`` read.

Run from the repository root (the files are committed; rerun only to change the models)::

    python bench/make_fe_model.py            # configs/model/fe-beam-*.mtx, fe-lattice-*
    python bench/make_fe_model.py --check    # exit 1 if a committed file differs

``fe-lattice`` is :func:`springmass.lattice.lattice_beam` ``(80, 3, 3)``, 720 DOF (above
the dense limit of 100: swept by the sparse paths), with its force vector
``fe-lattice-F.npz`` (1 N spread over the 9 masses of the free end's face, DOF 712 to
720), a ``.npz`` written with
fixed zip dates so that its bytes are the generator's.

The model is :func:`springmass.lattice.lattice_beam` ``(12, 2, 2)``: 48 point masses of
0.5 kg on a 12 x 2 x 2 grid, 2,000 N/m springs between neighbours, the first face tied to
the wall. The files are Matrix Market ``coordinate real symmetric`` (the lower triangle,
1-based ``row col value``, values as shortest round-trip decimals, so they read back bit
for bit), written here rather than by ``scipy.io.mmwrite`` so that the bytes do not depend
on scipy's version.
"""

from __future__ import annotations

import io
import sys
import zipfile
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from springmass.lattice import lattice_beam

FOLDER = Path(__file__).parent.parent / "configs" / "model"
SHAPE, MASS, STIFFNESS = (12, 2, 2), 0.5, 2000.0
LATTICE_SHAPE = (80, 3, 3)


def matrix_market(a: sp.spmatrix, comment: str) -> bytes:
    """``a`` (symmetric) as Matrix Market coordinate text, lower triangle, sorted."""
    lower = sp.tril(sp.coo_matrix(a)).tocsr()
    lower.sort_indices()
    coo = lower.tocoo()
    lines = [
        "%%MatrixMarket matrix coordinate real symmetric",
        f"% {comment}",
        f"{a.shape[0]} {a.shape[1]} {coo.nnz}",
    ]
    lines += [f"{i + 1} {j + 1} {v!r}" for i, j, v in zip(coo.row, coo.col, coo.data.tolist())]
    return ("\n".join(lines) + "\n").encode("ascii")


def vector_npz(name: str, f: np.ndarray) -> bytes:
    """``f`` as an ``.npz`` of one array ``name`` (as ``numpy.savez``), with fixed dates."""
    array = io.BytesIO()
    np.lib.format.write_array(array, np.ascontiguousarray(f), allow_pickle=False)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as z:
        info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
        info.compress_type = zipfile.ZIP_DEFLATED
        z.writestr(info, array.getvalue())
    return out.getvalue()


def model_files() -> dict[str, bytes]:
    """``{file name: bytes}`` of the models' mass and stiffness matrices (and the lattice's
    force vector)."""
    M, K = lattice_beam(*SHAPE, mass=MASS, stiffness=STIFFNESS)
    where = f"lattice_beam{SHAPE}, mass {MASS} kg, springs {STIFFNESS} N/m"
    M2, K2 = lattice_beam(*LATTICE_SHAPE, mass=MASS, stiffness=STIFFNESS)
    where2 = f"lattice_beam{LATTICE_SHAPE}, mass {MASS} kg, springs {STIFFNESS} N/m"
    F = np.zeros(M2.shape[0])
    face = LATTICE_SHAPE[1] * LATTICE_SHAPE[2]
    F[-face:] = 1.0 / face  # 1 N spread over the free end's face
    return {
        "fe-beam-M.mtx": matrix_market(M, f"mass [kg] of {where}"),
        "fe-beam-K.mtx": matrix_market(K, f"stiffness [N/m] of {where}"),
        "fe-lattice-M.mtx": matrix_market(M2, f"mass [kg] of {where2}"),
        "fe-lattice-K.mtx": matrix_market(K2, f"stiffness [N/m] of {where2}"),
        "fe-lattice-F.npz": vector_npz("force", F),
    }


def main(argv: list[str]) -> int:
    files = model_files()
    if "--check" in argv:
        same = all(
            (FOLDER / name).exists() and (FOLDER / name).read_bytes() == data
            for name, data in files.items()
        )
        print(f"{FOLDER}: {'matches' if same else 'differs from'} the generator")
        return 0 if same else 1
    FOLDER.mkdir(parents=True, exist_ok=True)
    for name, data in files.items():
        (FOLDER / name).write_bytes(data)
        print(f"wrote {FOLDER / name} ({len(data):,} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
