"""Response-spectrum benchmark: springmass beside eqsig and pyrotd on one synthetic record.

Run by hand from the repository root (it is not part of CI)::

    pip install -e .[bench]                # eqsig and pyrotd, bench-only
    python bench/bench_spectrum.py         # about half a minute
    python bench/bench_spectrum.py --quick # fewer repeats

The record is :func:`springmass.records.synthetic_ground_motion` with its defaults: 4,000
samples at 0.01 s, seed 20240611, PGA 3 m/s^2 (a Kanai-Tajimi / Clough-Penzien filtered
noise under a Jennings envelope, quiet after 35 s). The spectrum: 200 periods from 0.02 s
to 5 s (log-spaced), damping ratios 0.02 and 0.05. Target: springmass <= 0.1 s.

What each library computes (so that their numbers can be read):

* springmass: the exact response to the piecewise-linear record (Nigam & Jennings 1969),
  every oscillator at once, peaks at the samples, over the record.
* eqsig (``eqsig.sdof.pseudo_response_spectra`` / ``true_response_spectra``): the same
  recurrence, one damping ratio per call; it uses ``2 pi = 6.2831853`` (a relative error
  of 1.2e-8 in omega) and returns the PGA as ``sa`` for periods below ``6 dt``.
* pyrotd (``pyrotd.calc_spec_accels``): in the frequency domain, one oscillator per call:
  the record's FFT times the oscillator's transfer function, inverse-transformed on a grid
  refined to at least 5 samples per oscillator period. That is a band-limited (not
  piecewise-linear) record and a circular response: whatever still rings at the end of the
  record wraps onto its start, so long, lightly damped periods differ most.
* springmass-8x (information): springmass on the same piecewise-linear record sampled 8
  times finer (``np.interp``), so its peaks are read between the samples too: its gap to
  springmass is the sampled-peak effect (3 % at T = 10 dt), the rest of pyrotd's gap at
  short periods is its band-limited reading of the record.

Timings are best-of-N with ``time.perf_counter`` after a warm-up, garbage collection off;
all are measured in the same run. A library that is not installed is reported and skipped.
"""

from __future__ import annotations

import argparse
import gc
import time
from collections.abc import Callable

import numpy as np

from springmass.records import synthetic_ground_motion
from springmass.spectrum import response_spectrum

TARGET_S = 0.1
PERIODS = np.geomspace(0.02, 5.0, 200)
DAMPING_RATIOS = np.array([0.02, 0.05])
SHOWN_PERIODS = (0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)


def best_of(fn: Callable[[], object], repeats: int) -> float:
    """Best wall time [s] of ``repeats`` calls after one warm-up call, gc disabled."""
    fn()
    enabled = gc.isenabled()
    gc.disable()
    try:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            fn()
            times.append(time.perf_counter() - start)
    finally:
        if enabled:
            gc.enable()
    return min(times)


def fmt_time(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms" if seconds < 1.0 else f"{seconds:.3g} s"


def springmass_psa(t, a):
    return response_spectrum(t, a, PERIODS, DAMPING_RATIOS).psa


def springmass_fine_psa(t, a):
    fine = np.linspace(t[0], t[-1], 8 * (t.size - 1) + 1)
    return springmass_psa(fine, np.interp(fine, t, a))


def eqsig_psa(t, a):
    from eqsig import sdof

    dt = t[1] - t[0]
    return np.array([sdof.pseudo_response_spectra(a, dt, PERIODS, z)[2] for z in DAMPING_RATIOS])


def pyrotd_psa(t, a):
    import pyrotd

    dt = t[1] - t[0]
    rows = []
    for z in DAMPING_RATIOS:
        spec = pyrotd.calc_spec_accels(dt, a, 1.0 / PERIODS, osc_damping=z, osc_type="psa")
        rows.append(spec.spec_accel)
    return np.array(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats")
    args = parser.parse_args()
    repeats = 3 if args.quick else 10

    t, a = synthetic_ground_motion()
    print(
        f"record: {t.size} samples at {t[1] - t[0]:g} s, PGA {np.abs(a).max():g} m/s^2; "
        f"{PERIODS.size} periods {PERIODS[0]:g}-{PERIODS[-1]:g} s x damping "
        f"{', '.join(f'{z:g}' for z in DAMPING_RATIOS)}"
    )
    runs: dict[str, tuple[float, np.ndarray]] = {}
    for name, fn, reps in (
        ("springmass", springmass_psa, repeats),
        ("springmass-8x", springmass_fine_psa, max(2, repeats // 3)),
        ("eqsig", eqsig_psa, max(2, repeats // 3)),
        ("pyrotd", pyrotd_psa, max(2, repeats // 3)),
    ):
        try:
            psa = fn(t, a)
        except ImportError as exc:
            print(f"{name}: not installed ({exc}); skipped")
            continue
        runs[name] = (best_of(lambda fn=fn: fn(t, a), reps), psa)

    base_time, base = runs["springmass"]
    ok = "ok" if base_time <= TARGET_S else "SLOW"
    print(f"\ntimes (best of N), target springmass <= {fmt_time(TARGET_S)}:")
    print(f"{'library':<15}{'time':>12}{'x springmass':>15}")
    for name, (seconds, _) in runs.items():
        print(f"{name:<15}{fmt_time(seconds):>12}{seconds / base_time:>14.1f}x")
    print(f"springmass: {ok}")

    for i, zeta in enumerate(DAMPING_RATIOS):
        print(f"\nPSA [m/s^2], zeta = {zeta:g} (the nearest of the 200 periods):")
        print(f"{'T [s]':>8}" + "".join(f"{name:>14}" for name in runs))
        for T in SHOWN_PERIODS:
            j = int(np.argmin(np.abs(PERIODS - T)))
            cells = "".join(f"{psa[i, j]:>14.6g}" for _, psa in runs.values())
            print(f"{PERIODS[j]:>8.4g}{cells}")
        j = int(np.argmax(base[i]))
        print(f"peak PSA (springmass): {base[i, j]:.6g} m/s^2 at T = {PERIODS[j]:.4g} s")

    long_enough = PERIODS >= 6 * (t[1] - t[0])  # eqsig reports the PGA below 6 dt
    print("\nlargest relative difference of PSA from springmass (periods >= 6 dt):")
    for name, (_, psa) in runs.items():
        if name == "springmass":
            continue
        rel = np.abs(psa - base)[:, long_enough] / base[:, long_enough]
        worst = np.unravel_index(np.argmax(rel), rel.shape)
        T = PERIODS[long_enough][worst[1]]
        print(
            f"{name:<15}{rel.max():.2e} (zeta {DAMPING_RATIOS[worst[0]]:g}, T {T:.4g} s); "
            f"median {np.median(rel):.2e}"
        )


if __name__ == "__main__":
    main()
