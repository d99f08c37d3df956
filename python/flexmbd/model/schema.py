"""The JSON Schema (draft 2020-12) of the core's model description — the dict ``Model.to_spec()`` returns and
``flexmbd._core.System`` reads: every item kind, field, default and doc, and the SI unit of every number under
``"unit"``. The core derives it from its own types; ``schema/model-description.schema.json`` in the repository is
this schema, written by ``python -m flexmbd.model.schema schema/model-description.schema.json``."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from flexmbd import _core


def model_schema() -> dict[str, Any]:
    """The schema as a dict (SI units)."""
    return _core.model_schema()


def write(path: Path) -> None:
    """Writes the schema to ``path`` as indented JSON."""
    path.write_text(json.dumps(model_schema(), indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


if __name__ == "__main__":
    write(Path(sys.argv[1]))
