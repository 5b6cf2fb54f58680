"""CSV and JSON renderings of results, as bytes (writing them is :mod:`.files`' job).

``timeseries.csv`` (tidy: one row per initial state and time)
    ``t,x1..xn,v1..vn,x1_exact..xn_exact,v1_exact..vn_exact,energy,energy_exact,initial``
    with ``t`` [s], ``x`` [m], ``v`` [m/s], energies [J] and ``initial`` the 1-based index
    of the initial state (the order of the scenario's ``initial:`` list). Numbers are
    written as shortest round-trip decimals, so they read back bit for bit. A base-excited
    run (``base:``) has ``x``, ``v`` relative to the ground and ends with ``a1_abs..an_abs``,
    the absolute acceleration ``-M^-1 (C v + K x)`` [m/s^2] of the numerical solution.

``fft.csv`` (one row per frequency bin, from 0 to the Nyquist frequency)
    ``omega,frequency_hz,x1_amplitude..xn_amplitude,f<j>_amplitude..`` with ``omega``
    [rad/s], ``frequency_hz`` [Hz], the one-sided amplitude spectrum (no window) of each
    DOF's numerical displacement of the FIRST initial state [m per bin] and of the force
    on each loaded DOF ``j`` [N per bin] (only the DOFs the load acts on, none for free
    vibration); see :mod:`springmass.run_fft`.

``frf_estimate.csv`` (an impact test only: one broadband load on one DOF ``k``)
    ``omega,frequency_hz,h1_k_real,h1_k_imag..hn_k_real,hn_k_imag,h1_k_exact_real,
    h1_k_exact_imag..``: the estimate ``H_jk = X_j / F_k`` [m/N] at the bins where the
    load's spectrum is not negligible, then the analytic receptance there.
"""

from __future__ import annotations

import json
import math
import textwrap
from typing import TYPE_CHECKING

import numpy as np

from ..comparison import LOOP_TIMING_STEPS, TIMING_BUDGET, relative_energy_error
from ..results import Comparison, TimeSeries

if TYPE_CHECKING:
    from ..run_fft import RunSpectra


def csv_bytes(header: list[str], columns: list[np.ndarray]) -> bytes:
    """A CSV file from equal-length 1-D columns, header first, ``\\n`` line ends.

    Floats are written as Python's shortest round-trip repr (``0.1``, not ``0.1000...``),
    integer columns as integers, non-finite values as ``nan``/``inf``.
    """
    lists = [np.asarray(c).tolist() for c in columns]
    lines = [",".join(header)]
    lines += [",".join(map(repr, row)) for row in zip(*lists)]
    return ("\n".join(lines) + "\n").encode("ascii")


def timeseries_header(n: int) -> list[str]:
    """Column names of ``timeseries.csv`` for ``n`` degrees of freedom."""
    names = [f"x{j}" for j in range(1, n + 1)] + [f"v{j}" for j in range(1, n + 1)]
    return ["t", *names, *(f"{c}_exact" for c in names), "energy", "energy_exact", "initial"]


def timeseries_csv(
    ts: TimeSeries, base_excited: bool = False, applied=None, nonlinear=None
) -> bytes:
    """``timeseries.csv`` for ``ts`` (see the module docstring for the layout);
    ``base_excited`` adds the absolute accelerations, last so that no column moves
    (``applied``: the load applied beside the ground's motion, if any; ``nonlinear``: the
    system's nonlinear forces, which push the masses too)."""
    m, k, n = ts.x.shape
    columns = [np.tile(ts.t, m)]
    for array in (ts.x, ts.v, ts.x_exact, ts.v_exact):
        columns += [array[:, :, j].ravel() for j in range(n)]
    columns += [ts.energy.ravel(), ts.energy_exact.ravel(), np.repeat(np.arange(1, m + 1), k)]
    header = timeseries_header(n)
    if base_excited:
        from ..base_excitation import absolute_acceleration

        f = None if applied is None else applied(ts.t)  # (k, n): the same at every state
        if nonlinear is not None:  # on the left side: f - f_nl(z, z')
            f = (0.0 if f is None else f) - nonlinear.force(ts.x, ts.v)
        a = absolute_acceleration(ts.system, ts.x, ts.v, f)
        columns += [a[:, :, j].ravel() for j in range(n)]
        header += [f"a{j}_abs" for j in range(1, n + 1)]
    return csv_bytes(header, columns)


def fft_csv(spectra: RunSpectra) -> bytes:
    """``fft.csv`` for ``spectra`` (see the module docstring for the layout)."""
    n = spectra.response.shape[1]
    header = [
        "omega",
        "frequency_hz",
        *(f"x{j}_amplitude" for j in range(1, n + 1)),
        *(f"f{j + 1}_amplitude" for j in spectra.loaded),
    ]
    columns = [spectra.omega, spectra.frequency, *spectra.response.T, *spectra.load.T]
    return csv_bytes(header, columns)


def frf_csv(spectra: RunSpectra) -> bytes:
    """``frf_estimate.csv`` for ``spectra`` with an FRF (see the module docstring)."""
    frf = spectra.frf
    n, k = frf.H.shape[1], frf.dof + 1
    header = ["omega", "frequency_hz"]
    columns = [spectra.omega[frf.keep], spectra.frequency[frf.keep]]
    for suffix, H in (("", frf.H), ("_exact", frf.H_exact[frf.keep])):
        for j in range(n):
            header += [f"h{j + 1}_{k}{suffix}_real", f"h{j + 1}_{k}{suffix}_imag"]
            columns += [H[:, j].real, H[:, j].imag]
    return csv_bytes(header, columns)


def clean(value):
    """Make ``value`` JSON-safe: numpy to Python, non-finite floats to the strings ``"inf"``,
    ``"-inf"`` and ``"nan"`` (strict JSON has no such numbers; ``null`` would hide them)."""
    if isinstance(value, dict):
        return {str(k): clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    if isinstance(value, np.ndarray):
        return clean(value.tolist())
    if isinstance(value, (np.floating, float)):
        value = float(value)
        return value if math.isfinite(value) else repr(value)  # "inf", "-inf", "nan"
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def json_bytes(document: dict) -> bytes:
    """Deterministic, readable JSON: 2-space indent, lists of numbers on one line."""
    return (_dumps(clean(document), "") + "\n").encode("utf-8")


def _dumps(value, indent: str) -> str:
    inner = indent + "  "
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [f"{inner}{json.dumps(k)}: {_dumps(v, inner)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (dict, list)) for v in value):
            return json.dumps(value, allow_nan=False)
        items = [inner + _dumps(v, inner) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + indent + "]"
    return json.dumps(value, allow_nan=False)


def modes_csv(modes, dofs=None) -> bytes:
    """``modes.csv``: one row per mode, lowest first, with its mass-normalised shape (at
    ``dofs``, numbers from 1, when given: a large model's output DOFs; default every DOF)."""
    k = modes.natural_frequencies.size
    dofs = range(1, modes.mode_shapes.shape[0] + 1) if dofs is None else dofs
    header = [
        "mode",
        "natural_frequency",
        "damping_ratio",
        "damped_frequency",
        *(f"phi_{j}" for j in dofs),
    ]
    columns = [
        np.arange(1, k + 1),
        modes.natural_frequencies,
        modes.damping_ratios,
        modes.damped_frequencies,
        *modes.mode_shapes[np.asarray(dofs, dtype=int) - 1],
    ]
    return csv_bytes(header, columns)


def sweep_csv(sw, influence: np.ndarray | None = None) -> bytes:
    """``sweep.csv``: ``omega,ratio,amplitude_1..n,phase_1..n,phase_unwrapped_1..n,real_1..n,
    imag_1..n``.

    omega [rad/s], ratio [-], amplitude [m], phase [deg] in [-180, 180) relative to the
    force's cosine (-180 for a negative real response), the same phase continuous over
    frequency [deg] (``nan`` at a pole and at an exact zero), and the complex response's
    real and imaginary parts [m]. A base-excited sweep (``influence``: its ``r``) is the
    response to a unit ground acceleration, and has ``transmissibility_1..n`` (``|x_abs/y|``)
    and ``relative_1..n`` (``|z/y|``) [-] after the phases. A forced sweep of one DOF or a
    chain has there ``transmitted_force`` [N], the force amplitude its walls carry, and
    ``force_transmissibility`` [-], that over the load's. Only the sweep's ``dofs`` (every
    DOF unless ``sweep.dofs:`` says otherwise) have columns, numbered as in the model.
    """
    dofs = sw.dofs
    cols = sw.dof_columns
    header = [
        "omega",
        "ratio",
        *(f"amplitude_{j}" for j in dofs),
        *(f"phase_{j}" for j in dofs),
        *(f"phase_unwrapped_{j}" for j in dofs),
    ]
    X = sw.response
    columns = [
        sw.omega,
        sw.ratio,
        *sw.amplitude[:, cols].T,
        *sw.phase[:, cols].T,
        *sw.phase_unwrapped[:, cols].T,
    ]
    if influence is not None:
        from ..base_excitation import transmissibility

        T, R = transmissibility(influence, sw.omega, X)
        header += [*(f"transmissibility_{j}" for j in dofs), *(f"relative_{j}" for j in dofs)]
        columns += [*T[:, cols].T, *R[:, cols].T]
    if sw.supports is not None:
        header += ["transmitted_force", "force_transmissibility"]
        columns += [sw.supports.force, sw.supports.transmissibility]
    X = X[:, cols]
    header += [*(f"real_{j}" for j in dofs), *(f"imag_{j}" for j in dofs)]
    columns += [*X.real.T, *X.imag.T]
    return csv_bytes(header, columns)


def _rows(c: Comparison):
    for m in c.methods:
        fixed = m.stepping == "fixed"
        for i, value in enumerate(m.settings):
            evaluations = int(m.evaluations[i])
            yield (
                m.name,
                float(value) if fixed else np.nan,
                np.nan if fixed else float(value),
                float(m.errors[i]),
                float(m.times[i]),
                evaluations if evaluations >= 0 else np.nan,
                float(m.loop_times[i]),
            )


def comparison_csv(c: Comparison) -> bytes:
    """``compare.csv`` (see the module docstring)."""
    header = [
        "method",
        "step",
        "rtol",
        "max_error",
        "wall_time_s",
        "evaluations",
        "loop_wall_time_s",
    ]
    rows = list(_rows(c))
    columns = [np.array([row[j] for row in rows], dtype=object) for j in range(len(header))]
    # csv_bytes writes repr(): drop the quotes of the method names (registry names hold none)
    return csv_bytes(header, columns).replace(b"'", b"")


def comparison_table(c: Comparison, name: str = "") -> str:
    """The terminal table: one line per method, at the scenario's step (or ``rtol``)."""
    header = (
        "method",
        "stepping",
        "order",
        "fitted",
        "max error [m]",
        "energy err",
        "time [ms]",
        "loop [ms]",
        "evaluations",
    )
    rows = []
    for m in c.methods:
        fitted = "--" if m.fitted_order is None else f"{m.fitted_order:.2f}"
        rows.append(
            (
                m.name,
                m.stepping,
                m.order_label,
                fitted,
                f"{m.run.max_error:.3e}",
                f"{max_energy_error(m):.2e}",
                f"{1e3 * m.run_time:.3f}",
                f"{1e3 * m.run_loop_time:.3f}",
                str(m.run.evaluations),
            )
        )
    widths = [max(len(r[j]) for r in (header, *rows)) for j in range(len(header))]

    def line(cells):
        return "  ".join(
            c.ljust(w) if j < 2 else c.rjust(w) for j, (c, w) in enumerate(zip(cells, widths))
        ).rstrip()

    states = c.methods[0].run.n_initial
    energy = "(E - E0)/E0" if c.undamped_free else "(E - E_exact)/max E_exact"
    lines = [
        f"compare{' ' + name if name else ''}: duration {c.duration:g} s, {states} initial "
        f"state{'s' if states > 1 else ''}, scenario step {c.step:g} s "
        f"(adaptive: rtol {c.rtol:g}, atol {c.atol:g})",
        f"convergence steps {c.steps[0]:g} ... {c.steps[-1]:g} s; adaptive tolerance sweep "
        f"rtol {c.rtols[0]:g} ... {c.rtols[-1]:g}",
        "",
        line(header),
        line(["-" * w for w in widths]),
        *(line(r) for r in rows),
        "",
        f"max error: max |x - x_exact| at the scenario's step; energy err: max |{energy}|",
        "fitted: log-log slope of max error against step over the convergence steps",
        *textwrap.wrap(
            f"time, loop: {timing_text(c.repeats)}",
            width=100,
            subsequent_indent="      ",
        ),
    ]  # the warnings go to stderr (the CLI's voice), like every command's
    return "\n".join(lines) + "\n"


#: How wall times are measured, as ``summary.json`` and the table say it.
TIMING = (
    "best of {repeats} runs (fewer once they took {budget:g} s) of the method alone "
    "(fixed step: one-step map and propagation; adaptive: solve_ivp); the exact "
    "reference is not timed; loop wall times: a fixed-step method stepping one step at a "
    "time as solve_ivp does, timed over at most {loop_steps} steps and scaled to the run"
)


def timing_text(repeats: int) -> str:
    """:data:`TIMING` for ``repeats`` timed runs."""
    return TIMING.format(repeats=repeats, budget=TIMING_BUDGET, loop_steps=LOOP_TIMING_STEPS)


def max_energy_error(m) -> float:
    return float(np.max(np.abs(relative_energy_error(m.run))))
