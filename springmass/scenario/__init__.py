"""Scenario files: the YAML contract as pydantic models, and :func:`load_scenario`.

This is the only package that knows about YAML and pydantic. A :class:`Scenario` is plain
validated data; :meth:`Scenario.system_model` and friends turn it into the numerical core's
objects, re-raising the core's ``ValueError`` as a :class:`~springmass.errors.ConfigError`
that names the field.
"""

from .loading import load_scenario, name_clash, scenario_from_data
from .model import Scenario
from .study import member_label
from .values import (
    MAX_DOF,
    MAX_MAGNITUDE,
    MAX_STUDY_MEMBERS,
    MAX_SWEEP_POINTS,
    MAX_TITLE_LENGTH,
    MAX_VALUES,
)
from .yaml_limits import MAX_DEPTH, MAX_EXPANDED_NODES, MAX_FILE_BYTES

__all__ = [
    "MAX_DEPTH",
    "MAX_DOF",
    "MAX_EXPANDED_NODES",
    "MAX_FILE_BYTES",
    "MAX_MAGNITUDE",
    "MAX_STUDY_MEMBERS",
    "MAX_SWEEP_POINTS",
    "MAX_TITLE_LENGTH",
    "MAX_VALUES",
    "Scenario",
    "load_scenario",
    "member_label",
    "name_clash",
    "scenario_from_data",
]
