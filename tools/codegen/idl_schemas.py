#!/usr/bin/env python3
"""Writes, for every top-level (@topic) record type of the groundcell IDL:
- the IDL text of that type alone: the typedefs, enums and structs it needs, in dependency order,
  inside `module groundcell`. An MCAP recording stores it as the schema of the type's channel
  (encoding "omgidl"), so that any reader (Foxglove, @foxglove/omgidl-serialization) decodes a
  message from the file alone, and a schema holds only what its type uses;
- a JSON Schema (draft 2020-12) of the record's JSON view (the field-by-field JSON gcidl.py
  generates: enums by name, lower case without their prefix; every field present), which the
  run's bundle holds as instruction_contract_schema for the typed contract (IntentRecord).

Usage: idl_schemas.py --out FILE.cpp IDL...   (reads the IDL with gcidl.py's parser)
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gcidl  # noqa: E402


def render_type(t):
    kind = t[0]
    if kind == "prim":
        return t[1]
    if kind == "string":
        return f"string<{t[1]}>" if t[1] else "string"
    if kind == "seq":
        return f"sequence<{render_type(t[1])}, {t[2]}>"
    return t[1]  # typedef, enum, struct: by name


def needed(p, root):
    """The typedef, enum and struct names `root` reaches, with root itself."""
    seen = set()
    stack = [("struct", root)]
    while stack:
        kind, name = stack.pop()
        if (kind, name) in seen:
            continue
        seen.add((kind, name))
        if kind == "typedef":
            t = p.typedefs[name]
            refs = [t]
        elif kind == "struct":
            refs = [m["type"] for m in p.structs[name]["members"]]
        else:
            refs = []
        for t in refs:
            while t[0] == "seq":
                t = t[1]
            if t[0] in ("typedef", "enum", "struct"):
                stack.append((t[0], t[1]))
    return seen


def schema_text(p, root):
    want = needed(p, root)
    lines = [f"// groundcell::{root} and the definitions it uses (generated from idl/*.idl)", "module groundcell {"]
    for name, t in p.typedefs.items():
        if ("typedef", name) in want:
            lines.append(f"  typedef {render_type(t)} {name};")
    for name, values in p.enums.items():
        if ("enum", name) in want:
            lines.append(f"  enum {name} {{ {', '.join(values)} }};")
    for name in p.order:  # declaration order: every struct after the ones it uses
        if ("struct", name) not in want:
            continue
        s = p.structs[name]
        lines.append(f"  @final{' @topic' if s['topic'] else ''} struct {name} {{")
        for m in s["members"]:
            dims = "".join(f"[{d}]" for d in m["dims"])
            lines.append(f"    {'@key ' if m['key'] else ''}{render_type(m['type'])} {m['name']}{dims};")
        lines.append("  };")
    lines.append("};")
    return "\n".join(lines) + "\n"


INT_RANGES = {"int8": (-2**7, 2**7 - 1), "uint8": (0, 2**8 - 1), "octet": (0, 2**8 - 1), "char": (-2**7, 2**7 - 1),
              "int16": (-2**15, 2**15 - 1), "uint16": (0, 2**16 - 1), "int32": (-2**31, 2**31 - 1),
              "uint32": (0, 2**32 - 1), "int64": (-2**63, 2**63 - 1), "uint64": (0, 2**64 - 1)}


def json_type(p, t, dims=()):
    if dims:
        return {"type": "array", "minItems": dims[0], "maxItems": dims[0], "items": json_type(p, t, dims[1:])}
    kind = t[0]
    if kind == "typedef":
        return json_type(p, p.typedefs[t[1]])
    if kind == "prim":
        if t[1] == "boolean":
            return {"type": "boolean"}
        if t[1] in ("float", "double"):
            return {"type": "number"}
        lo, hi = INT_RANGES[t[1]]
        return {"type": "integer", "minimum": lo, "maximum": hi}
    if kind == "string":
        return {"type": "string", "maxLength": t[1]} if t[1] else {"type": "string"}
    if kind == "seq":
        return {"type": "array", "maxItems": t[2], "items": json_type(p, t[1])}
    if kind == "enum":
        return {"$ref": f"#/$defs/{t[1]}"}
    return {"$ref": f"#/$defs/{t[1]}"}


def json_schema(p, root):
    import json
    want = needed(p, root)
    defs = {}
    for name in p.enums:
        if ("enum", name) in want:
            defs[name] = {"type": "string", "enum": gcidl.enum_names(p, name)}
    for name in p.order:
        if ("struct", name) in want and name != root:
            defs[name] = struct_schema(p, name)
    doc = {"$schema": "https://json-schema.org/draft/2020-12/schema",
           "$id": f"https://groundcell.invalid/schemas/{root}.json",
           "title": f"groundcell::{root}",
           "description": f"The JSON view of groundcell::{root} (generated from idl/*.idl): every field, "
                          "enums by name in lower case without their prefix, wall-clock fields included.",
           **struct_schema(p, root), "$defs": defs}
    return json.dumps(doc, indent=2) + "\n"


def struct_schema(p, name):
    members = p.structs[name]["members"]
    return {"type": "object",
            "properties": {m["name"]: json_type(p, m["type"], tuple(m["dims"])) for m in members},
            "required": [m["name"] for m in members],
            "additionalProperties": False}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("idl", nargs="+")
    args = ap.parse_args()
    p = gcidl.Parser()
    try:
        for f in args.idl:
            p.parse_file(f)
    except gcidl.IdlError as e:
        print(f"idl_schemas: {e}", file=sys.stderr)
        return 1
    out = ["// Generated by tools/codegen/idl_schemas.py from idl/*.idl; do not edit.",
           '#include "groundcell/idl_text.hpp"', "", "namespace groundcell::idl {", "",
           "std::string_view SchemaText(std::string_view dds_type_name) {"]
    for root in gcidl.record_types(p):
        text = schema_text(p, root)
        assert ')gcidl"' not in text
        out.append(f'  if (dds_type_name == "groundcell::{root}") return R"gcidl({text})gcidl";')
    out += ["  return {};", "}", "", "std::string_view JsonSchemaText(std::string_view dds_type_name) {"]
    for root in gcidl.record_types(p):
        text = json_schema(p, root)
        assert ')gcidl"' not in text
        out.append(f'  if (dds_type_name == "groundcell::{root}") return R"gcidl({text})gcidl";')
    out += ["  return {};", "}", "", "}  // namespace groundcell::idl", ""]
    gcidl.write_if_changed(args.out, "\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
