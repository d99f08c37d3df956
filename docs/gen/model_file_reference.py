"""Generates reference/model-file.md, the reference of every model-file table, at build time from the JSON Schema of
model files (``flexmbd.io.model_file.schema``: the core's items in the file's short forms, and the run's settings):
each table's description, and each field with its type (SI unit, allowed range), its default and its description."""

import json

import mkdocs_gen_files
from flexmbd.io import model_file
from flexmbd.io.model_file.schema import model_file_schema
from flexmbd.units import BY_UNIT

SCHEMA = model_file_schema()
DEFS = SCHEMA["$defs"]
DIMENSIONS = {**{d.si_unit: d for d in BY_UNIT.values()}, **BY_UNIT}  # by the core's unit and by pint's spelling
documented: dict[str, str] = {}  # the definitions with a section of their own: its id
TAGS = ("type", "kind", "shape", "of")
used: dict[str, list[str]] = {}  # every definition a field refers to: the fields


def anchor(name: str) -> str:
    return name.lower()


def value(v: object) -> str:
    """A value as TOML writes it."""
    return "not set" if v is None else json.dumps(v, ensure_ascii=False)


def one_line(text: str) -> str:
    return " ".join((text or "").split()).replace("|", "&#124;")


def describe(node: dict, where: str) -> str:
    """The type of the field ``where`` in words: quantity and SI unit, allowed values, range, tables linked."""
    unit = node.get("unit")
    kind = node.get("type")
    if kind == "array" or (isinstance(kind, list) and "array" in kind):
        items = node.get("items", {})
        if isinstance(items, list):
            return "[" + ", ".join(describe(i, where) for i in items) + "]"
        size = node.get("minItems") if node.get("minItems") == node.get("maxItems") else None
        inner = describe({**items, **({"unit": unit} if unit and "unit" not in items else {})}, where)
        return f"[{', '.join([inner] * size)}]" if size and size <= 4 else f"list of {inner}"
    if "$ref" in node:
        name = node["$ref"].rsplit("/", 1)[-1]
        used.setdefault(name, []).append(where)
        target = DEFS[name]
        if "oneOf" in target and all("const" in v for v in target["oneOf"]):
            return " or ".join(value(v["const"]) for v in target["oneOf"])
        if not variants(target):  # no table: a value described where it is used
            return describe(target, where)
        return f"[{name}](#{documented.get(name, anchor(name))})"
    if isinstance(unit, str) and unit in DIMENSIONS:
        dimension = DIMENSIONS[unit]
        text = "number" if dimension.si_unit == "dimensionless" else f"{dimension.name} [{unit}]"
        inner = [describe(v, where) for v in node.get("anyOf", []) if v.get("type") not in ("string", "number")]
        inner = [i for i in inner if i not in ("number", "not set")]
        return " or ".join([text, *inner]) + bounds(node.get("anyOf", [{}])[0])
    for key in ("anyOf", "oneOf"):
        if key in node:
            arms = [describe(v, where) for v in node[key] if v.get("type") != "null"]
            return " or ".join(dict.fromkeys(arms))
    if "const" in node:
        return value(node["const"])
    if "enum" in node:
        return " or ".join(map(value, node["enum"]))
    if isinstance(kind, list):
        kind = next(k for k in kind if k != "null")
    if kind == "object" and "properties" not in node:
        return "table"
    words = {"integer": "integer", "number": "number", "string": "text", "boolean": "true or false"}
    return words.get(kind, "value") + bounds(node)


def bounds(node: dict) -> str:
    marks = [(k, s) for k, s in (("minimum", "≥"), ("exclusiveMinimum", ">"), ("maximum", "≤")) if k in node]
    return "".join(f", {s} {node[k]}" for k, s in marks)


def table(heading: str, node: dict, path: str, level: int = 3, note: str = "", ident: str = "") -> list[str]:
    """The heading, description, ``note`` and fields of the table ``node`` at ``path`` (dotted)."""
    required = set(node.get("required", []))
    rows = ["| field | type | default | description |", "|---|---|---|---|"]
    for name, field in node.get("properties", {}).items():
        default = (
            "required" if name in required else f"`{value(field['default'])}`" if "default" in field else "not set"
        )
        kind = describe(field, f"{path}.{name}".strip(".")).replace("|", "&#124;")
        rows.append(f"| `{name}` | {kind} | {default} | {one_line(field.get('description', ''))} |")
    tag = next(
        (
            f" `{k} = {value(node['properties'][k]['const'])}`"
            for k in TAGS
            if "const" in node.get("properties", {}).get(k, {})
        ),
        "",
    )
    head = f"{'#' * level} {heading}{tag}" + (f" {{#{ident}}}" if ident else "")
    return [head, "", node.get("description", "").strip(), "", note, "", *rows, ""]


def variants(node: dict) -> list[dict]:
    if "$ref" in node:
        node = DEFS[node["$ref"].rsplit("/", 1)[-1]]
    for key in ("oneOf", "anyOf"):
        if key in node:
            return [v for arm in node[key] if arm.get("type") != "null" for v in variants(arm)]
    return [node] if "properties" in node else []


def page() -> list[str]:
    """The page; the inline tables are those met so far, each with the fields met so far that hold it."""
    lines = ["# Model-file reference", "", (model_file.__doc__ or "").strip(), ""]
    lines += ["Generated from the JSON Schema of model files (schema/model-file.schema.json); every unit is SI.", ""]
    lines += table("Top level", SCHEMA, "", level=2)
    for name, field in SCHEMA["properties"].items():
        ident = name.replace("_", "-")
        if "additionalProperties" in field:  # tables by name
            found = variants(field["additionalProperties"])
            heading = f"`[{name}.NAME]`"
            if len(found) == 1:
                lines += table(heading, found[0], f"{name}.NAME", level=2, ident=ident)
            else:
                lines += [f"## {heading} {{#{ident}}}", "", field.get("description", ""), ""]
                lines += [line for v in found for line in table(heading, v, f"{name}.NAME")]
        elif found := variants(field):
            lines += table(f"`[{name}]`", found[0], name, level=2, ident=ident)
            refs = [r["$ref"].rsplit("/", 1)[-1] for r in [field, *field.get("anyOf", [])] if "$ref" in r]
            documented.update(dict.fromkeys(refs, ident))
    lines += ["## Inline tables", "", "Tables that are the value of a field, written inline or as a sub-table.", ""]
    for name, fields in list(used.items()):
        found = variants({"$ref": f"#/$defs/{name}"})
        if not found or name in documented:
            continue
        note = "Used in " + ", ".join(f"`{f}`" for f in dict.fromkeys(fields)) + "."
        lines += [f"### {name} {{#{anchor(name)}}}", "", DEFS[name].get("description", ""), "", note, ""]
        for v in found:
            tagged = any("const" in v["properties"].get(k, {}) for k in TAGS)
            title = name if tagged or len(found) == 1 else f"{name} with {', '.join(v.get('required', []))}"
            lines += table(title, v, fields[0], level=4)
    return lines


page()  # meets every inline table and every field that holds one
with mkdocs_gen_files.open("reference/model-file.md", "w") as out:
    out.write("\n".join(page()))
