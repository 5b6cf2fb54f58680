"""Write the small finite-element model the shipped config ``configs/fe-beam.yaml`` reads.

Run from the repository root (the files are committed; rerun only to change the model)::

    python bench/make_fe_model.py            # configs/model/fe-beam-M.mtx, fe-beam-K.mtx
    python bench/make_fe_model.py --check    # exit 1 if a committed file differs

The model is :func:`springmass.lattice.lattice_beam` ``(12, 2, 2)``: 48 point masses of
0.5 kg on a 12 x 2 x 2 grid, 2,000 N/m springs between neighbours, the first face tied to
the wall. The files are Matrix Market ``coordinate real symmetric`` (the lower triangle,
1-based ``row col value``, values as shortest round-trip decimals, so they read back bit
for bit), written here rather than by ``scipy.io.mmwrite`` so that the bytes do not depend
on scipy's version.
"""

from __future__ import annotations

import sys
from pathlib import Path

import scipy.sparse as sp

from springmass.lattice import lattice_beam

FOLDER = Path(__file__).parent.parent / "configs" / "model"
SHAPE, MASS, STIFFNESS = (12, 2, 2), 0.5, 2000.0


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


def model_files() -> dict[str, bytes]:
    """``{file name: bytes}`` of the model's mass and stiffness matrices."""
    M, K = lattice_beam(*SHAPE, mass=MASS, stiffness=STIFFNESS)
    where = f"lattice_beam{SHAPE}, mass {MASS} kg, springs {STIFFNESS} N/m"
    return {
        "fe-beam-M.mtx": matrix_market(M, f"mass [kg] of {where}"),
        "fe-beam-K.mtx": matrix_market(K, f"stiffness [N/m] of {where}"),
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
