"""The value types of model-file fields (numbers with units, names, points), the base of every table, the error a
model file raises and the dotted paths that locate a field. SI units."""

from __future__ import annotations

import re
from typing import Annotated, Any

from annotated_types import Ge
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    Strict,
)

from flexmbd.units import (
    Length,
    shown,
)

MAX_STEPS = 1e9  # time steps of a run: t_end / min(dt, output_interval)
Elements = Annotated[int, Strict(), Ge(1)]
Flag = Annotated[bool, Strict()]
Name = Annotated[str, Field(min_length=1)]


ItemName = Name  # the naming rule is the core's (docs/engine.md), checked when the item is declared
Point = tuple[Length, Length]


# the collections of named items, in the order they are built
COLLECTIONS = (
    "material",
    "section",
    "catenary",
    "pantograph",
    "beam",
    "rigid_body",
    "joint",
    "load",
    "spring",
    "contact",
    "point_contact",
    "sensor",
)


class Table(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def overlap(field: str, key: str) -> bool:
    """Whether one dotted path lies within the other (a schema error may sit above an override that created keys:
    ``beam.FB.typo.x=1`` fails at ``beam.FB.typo``)."""
    return field == key or field.startswith(key + ".") or key.startswith(field + ".")


def listed(items: Any) -> str:
    names = sorted(items)
    return ", ".join(map(shown, names)) if names else "none"


TOML_STRING = r"\"(?:[^\"\\]|\\.)*\"|'[^']*'"


def split_key(key: str) -> tuple[str, ...]:
    """The parts of a dotted TOML key (bare or quoted); an empty part stays empty."""
    parts = [""]
    for token in re.findall(rf"{TOML_STRING}|[^.\"']+|.", key):
        if token == ".":
            parts.append("")
        else:
            parts[-1] += token.strip()
    return tuple(p[1:-1] if len(p) > 1 and p[0] == p[-1] and p[0] in "\"'" else p for p in parts)


def override_field(override: str) -> str:
    """The dotted field that an applied override (as ``apply_override`` returns it) sets."""
    found = re.match(rf"(?:{TOML_STRING}|[^=\"'])*", override)
    return ".".join(split_key(found.group() if found else override))
