"""What every command takes: a scenario (checked to be one) and an output folder."""

from __future__ import annotations

from pathlib import Path

from ..scenario import Scenario

DEFAULT_OUT = Path("outputs")


def require_scenario(scenario, alternative: str = "") -> None:
    """``ValueError`` naming the parameter unless ``scenario`` is a :class:`Scenario`."""
    if not isinstance(scenario, Scenario):
        raise ValueError(
            f"`scenario` must be a Scenario (from springmass.load_scenario){alternative}; "
            f"got {type(scenario).__name__}"
        )
