"""The JSON Schema of a scenario file, from the pydantic models, for editors (VS Code's YAML
extension and any yaml-language-server client complete and check a file that names it in a
first line ``# yaml-language-server: $schema=../schema/springmass.schema.json``).

The schema is honest in one direction: every file the loader accepts passes it (the shipped
configs are checked against it). It refuses what a schema can see (unknown keys, text for a
number, a number out of bounds, an unknown integrator or load type); rules across fields
(one frequency form, a square matrix, a step no longer than the duration) stay the
loader's. A union that the models choose a member of by a callable discriminator is
``anyOf`` here: its members' schemas may overlap (a number is a 1x1 matrix), and the loader
accepts the value whenever the member it picks does.
"""

from __future__ import annotations

import json

from pydantic.json_schema import GenerateJsonSchema

#: The JSON Schema dialect pydantic writes.
DIALECT = "https://json-schema.org/draft/2020-12/schema"

#: Where the repository ships the schema, relative to its root.
SHIPPED = "schema/springmass.schema.json"


class _Generator(GenerateJsonSchema):
    def tagged_union_schema(self, schema):
        generated = super().tagged_union_schema(schema)
        generated.pop("discriminator", None)  # OpenAPI's, and no callable discriminator has one
        return {"anyOf": generated.pop("oneOf"), **generated}


def scenario_schema() -> dict:
    """The JSON Schema (draft 2020-12) of a scenario file, as a dict."""
    from .model import Scenario

    schema = Scenario.model_json_schema(schema_generator=_Generator)
    schema["title"] = "springmass scenario"
    schema["description"] = (
        "A springmass scenario file (YAML): a system, its loads, and the analyses to run. "
        "Numbers are SI: kg, N/m, N s/m, N, s, rad/s (or Hz with a _hz key), degrees."
    )
    return {"$schema": DIALECT, **schema}


def schema_text() -> str:
    """:func:`scenario_schema` as the text ``springmass schema`` prints and the repository
    ships: 2-space indent, keys in the models' order, one newline at the end."""
    return json.dumps(scenario_schema(), indent=2, ensure_ascii=False) + "\n"
