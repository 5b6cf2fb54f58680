"""``validate``, ``integrators`` and ``schema``: what springmass accepts, without running."""

from __future__ import annotations

from .boundary import echo, guarded
from .options import Configs, Quiet, Sets, command, overrides, voice
from .scenarios import load_all


@command()
@guarded
def validate(configs: Configs, sets: Sets = None, quiet: Quiet = False) -> None:
    """Check scenario files without running them."""

    say = voice(quiet, False)
    for scenario in load_all(configs, overrides(sets)):
        say.warn(scenario.name, scenario.run_warnings())  # as `run` warns
        say.say(f"ok {scenario.source} ({scenario.name})")


@command()
def integrators() -> None:
    """List the integrators and their properties."""
    from ..integrators import INTEGRATORS

    rows = [("name", "order", "kind", "symplectic", "stepping", "description")]
    rows += [
        (
            m.name,
            m.order_label,
            m.kind,
            "--" if m.stepping == "exact" else ("yes" if m.symplectic else "no"),
            m.stepping,
            m.description,
        )
        for m in INTEGRATORS.values()
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)]
    for row in rows:
        echo("  ".join(c.ljust(w) for c, w in zip(row, widths)) + "  " + row[-1])


@command()
@guarded
def schema() -> None:
    """Print the JSON Schema of a scenario file (for editors: the repository ships it as
    schema/springmass.schema.json)."""
    from ..scenario.json_schema import schema_text

    echo(schema_text(), nl=False)
