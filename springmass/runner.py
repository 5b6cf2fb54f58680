"""Scenario -> engines -> files: the one place where the numerical core meets I/O.

Everything a command writes is computed first and held as bytes; only then are the files
written, each atomically. A run that fails part-way therefore leaves the previous results
of that scenario untouched.
"""

from __future__ import annotations

from pathlib import Path

from . import __version__
from .config import Scenario
from .output.files import write_files

__all__ = ["run", "simulate", "simulation_files", "write_files"]
from .output.tables import json_bytes, timeseries_csv
from .results import TimeSeries
from .simulation import integrate

DEFAULT_OUT = Path("outputs")


def simulate(scenario: Scenario, integrator: str | None = None) -> TimeSeries:
    """Run the scenario's ``simulation:`` section (optionally with another integrator).

    Raises
    ------
    ValueError
        When the scenario has no ``simulation:`` section.
    springmass.simulation.SimulationDiverged, springmass.integrators.adaptive.AdaptiveFailure
        When the numerical method fails.
    """
    sim = scenario.simulation
    if sim is None:
        raise ValueError(f"{scenario.source}: has no `simulation:` section to run")
    system = scenario.system_model()
    x0, v0 = scenario.initial_arrays(system)
    return integrate(
        system, scenario.force_model(system), x0, v0, sim.duration, sim.step,
        integrator or sim.integrator, rtol=sim.rtol, atol=sim.atol,
    )


def scenario_header(scenario: Scenario) -> dict:
    """The fields every summary starts with."""
    return {
        "name": scenario.name,
        "title": scenario.title or scenario.name,
        "source": scenario.source,
        "springmass_version": __version__,
    }


def modal_summary(modes) -> dict:
    """Modal results as JSON-ready lists, ordered by mode from the lowest frequency up."""
    return {
        "natural_frequencies": modes.natural_frequencies,
        "damping_ratios": modes.damping_ratios,
        "damped_frequencies": modes.damped_frequencies,
        "regime": modes.regime,
        "regimes": list(modes.regimes),
        "proportional_damping": modes.proportional,
        "mode_shapes": modes.mode_shapes.T,  # one row per mode, mass-normalised
    }


def simulation_summary(scenario: Scenario, ts: TimeSeries) -> dict:
    """``summary.json`` of a time simulation."""
    sim = scenario.simulation
    force = ts.force
    return {
        **scenario_header(scenario),
        "n_dof": ts.n_dof,
        **modal_summary(ts.modes),
        "forcing": None if force is None else {
            "amplitude": force.amplitude, "omega": force.omega, "phase_rad": force.phase,
        },
        "integrator": ts.integrator,
        "step": ts.step,
        "steps": ts.steps,
        "duration": sim.duration,
        "end_time": float(ts.t[-1]),
        "initial_states": ts.n_initial,
        "max_error": ts.max_error,
        "max_error_per_initial_state": [0.0] * ts.n_initial if ts.integrator == "exact"
        else abs(ts.error).max(axis=(1, 2)),
        "evaluations": ts.evaluations,
        "warnings": list(ts.warnings),
    }


def png(figure) -> bytes:
    """A matplotlib figure as deterministic PNG bytes."""
    import io

    from .output.plots import save_figure

    buffer = io.BytesIO()
    save_figure(figure, buffer)
    return buffer.getvalue()


def simulation_files(scenario: Scenario, ts: TimeSeries) -> dict[str, bytes]:
    """Every file of ``springmass run``, rendered in memory."""
    from .output import plots

    title = scenario.title or scenario.name
    return {
        "timeseries.csv": timeseries_csv(ts),
        "summary.json": json_bytes(simulation_summary(scenario, ts)),
        "displacement.png": png(plots.displacement_figure(ts, title)),
        "phase_portrait.png": png(plots.phase_figure(ts, title)),
        "energy.png": png(plots.energy_figure(ts, title)),
    }


def run(scenario: Scenario, out: Path = DEFAULT_OUT, integrator: str | None = None):
    """Simulate ``scenario`` and write its files into ``out / name``; return the paths."""
    ts = simulate(scenario, integrator)
    return write_files(Path(out) / scenario.name, simulation_files(scenario, ts))
