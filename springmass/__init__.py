"""springmass: spring-mass-damper oscillators from YAML scenario files.

The public API is imported lazily, so that ``springmass --help`` does not pay for numpy,
scipy and matplotlib:

>>> import springmass
>>> scenario = springmass.load_scenario("configs/beats.yaml")    # doctest: +SKIP
>>> result = springmass.simulate(scenario)                       # doctest: +SKIP
>>> result.max_error                                             # doctest: +SKIP
"""

from __future__ import annotations

__version__ = "0.1.0"

_API = {
    "load_scenario": ("springmass.scenario", "load_scenario"),
    "Scenario": ("springmass.scenario", "Scenario"),
    "ConfigError": ("springmass.errors", "ConfigError"),
    "simulate": ("springmass.app.simulate", "simulate"),
    "sweep": ("springmass.app.sweep", "sweep"),
    "modal_analysis": ("springmass.app.simulate", "modal_analysis"),
    "FrequencySweep": ("springmass.frequency", "FrequencySweep"),
    "ModalResult": ("springmass.modal", "ModalResult"),
    "LinearSystem": ("springmass.system", "LinearSystem"),
    "HarmonicForce": ("springmass.system", "HarmonicForce"),
    "TimeSeries": ("springmass.results", "TimeSeries"),
    "INTEGRATORS": ("springmass.integrators", "INTEGRATORS"),
}

__all__ = ["__version__", *_API]


def __getattr__(name: str):
    if name in _API:
        import importlib

        module, attribute = _API[name]
        value = getattr(importlib.import_module(module), attribute)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'springmass' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
