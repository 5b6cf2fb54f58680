"""Write the synthetic ground-acceleration record the shipped configs use.

Run from the repository root (the CSV is committed; rerun only to change the record)::

    python bench/make_ground_motion.py            # configs/records/synthetic-ground-motion.csv
    python bench/make_ground_motion.py --check    # exit 1 if the committed file differs

The record is :func:`springmass.records.synthetic_ground_motion` with its defaults: 4,000
samples at 0.01 s, seed 20240611, PGA 3 m/s^2 (Kanai-Tajimi / Clough-Penzien filtered noise
under a Jennings envelope). No recorded motion is shipped: a synthetic one has no licence
to check. Columns ``t,a_g``: time [s] and ground acceleration [m/s^2], as shortest
round-trip decimals (they read back bit for bit).
"""

from __future__ import annotations

import sys
from pathlib import Path

from springmass.records import synthetic_ground_motion

TARGET = Path(__file__).parent.parent / "configs" / "records" / "synthetic-ground-motion.csv"


def record_bytes() -> bytes:
    """The CSV of the default synthetic record, header ``t,a_g``."""
    t, a = synthetic_ground_motion()
    lines = ["t,a_g"] + [f"{ti!r},{ai!r}" for ti, ai in zip(t.tolist(), a.tolist())]
    return ("\n".join(lines) + "\n").encode("ascii")


def main(argv: list[str]) -> int:
    data = record_bytes()
    if "--check" in argv:
        same = TARGET.exists() and TARGET.read_bytes() == data
        print(f"{TARGET}: {'matches' if same else 'differs from'} the generator")
        return 0 if same else 1
    TARGET.parent.mkdir(parents=True, exist_ok=True)
    TARGET.write_bytes(data)
    print(f"wrote {TARGET} ({len(data):,} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
