"""The JSON Schema of model files, for TOML editors (Taplo, Even Better TOML) to complete and check a file as it is
typed: every table and field with its doc, default and range, each quantity a number (SI) or a string with its unit
and the SI unit under ``"unit"``. It is derived from the tables that read the files; ``schema/model-file.schema.json``
in the repository is this schema, written by ``python -m flexmbd.io.model_file.schema schema/model-file.schema.json``.
A model file points to it with a first line ``#:schema <path or URL of model-file.schema.json>``."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from flexmbd.io.model_file.settings import ModelFile


def model_file_schema() -> dict[str, Any]:
    """The schema as a dict."""
    schema = ModelFile.model_json_schema(mode="validation")
    return {"$schema": "http://json-schema.org/draft-07/schema#", "title": "flexmbd model file", **schema}


def write(path: Path) -> None:
    """Writes the schema to ``path`` as indented JSON."""
    path.write_text(json.dumps(model_file_schema(), indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


if __name__ == "__main__":
    write(Path(sys.argv[1]))
