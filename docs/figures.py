"""The README's figures are outputs of the shipped configs: copy them from a batch folder,
or check that they still match one (as ``springmass batch --check`` compares its files).

    springmass batch configs --out outputs
    python docs/figures.py --update outputs     # after a change that redraws them
    python docs/figures.py --check outputs      # what CI runs: exit 1 on a stale figure
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent

#: Each README figure and the batch output it is: ``(scenario, file)``.
FIGURES = {
    "beats.png": ("beats", "displacement.png"),
    "gallery/quarter-car-bump.png": ("quarter-car-bump", "displacement.png"),
    "gallery/quarter-car-ride.png": ("quarter-car-ride", "sweep_amplitude.png"),
    "gallery/shear-building-earthquake.png": ("shear-building-earthquake", "spectrum.png"),
    "gallery/footbridge-tmd.png": ("footbridge-tmd", "sweep_amplitude.png"),
    "gallery/impact-hammer.png": ("impact-hammer", "fft.png"),
    "gallery/machine-isolation.png": ("machine-isolation", "study_transmissibility.png"),
    "gallery/duffing-hardening.png": ("duffing-hardening", "sweep_amplitude.png"),
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--update", type=Path, metavar="OUT", help="copy from a batch folder")
    action.add_argument("--check", type=Path, metavar="OUT", help="compare with a batch folder")
    args = parser.parse_args(argv)
    from springmass.app.check import file_difference

    stale = 0
    for name, (scenario, file) in FIGURES.items():
        source = (args.update or args.check) / scenario / file
        if not source.is_file():
            print(f"figures: {source} is missing: run `springmass batch configs` first")
            return 2
        if args.update:
            shutil.copyfile(source, DOCS / name)
            continue
        why = file_difference(DOCS / name, source)
        if why:
            stale += 1
            print(f"figures: docs/{name} is stale against {source} ({why}); run --update")
    if args.check and not stale:
        print(f"figures: all {len(FIGURES)} README figures match {args.check}")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
