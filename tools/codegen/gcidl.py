#!/usr/bin/env python3
"""Generates field-by-field JSON conversion, deterministic fillers and a type registry for the
groundcell IDL records, once for the Fast DDS C++ types (fastddsgen) and once for the Cyclone C
types (idlc). The IDL files stay the single source of truth; this script reads the subset of
IDL that groundcell uses and refuses anything else.

Usage: gcidl.py --out DIR IDL...
Writes DIR/gc_records_enums.hpp, DIR/gc_records_fast.hpp, DIR/gc_records_fast.cpp,
DIR/gc_records_cyclone.hpp, DIR/gc_records_cyclone.cpp.
"""

import argparse
import os
import re
import sys

PRIMS = {
    "boolean": ("bool", "bool"),
    "octet": ("uint8_t", "uint8_t"),
    "char": ("char", "char"),
    "int8": ("int8_t", "int8_t"),
    "uint8": ("uint8_t", "uint8_t"),
    "int16": ("int16_t", "int16_t"),
    "uint16": ("uint16_t", "uint16_t"),
    "int32": ("int32_t", "int32_t"),
    "uint32": ("uint32_t", "uint32_t"),
    "int64": ("int64_t", "int64_t"),
    "uint64": ("uint64_t", "uint64_t"),
    "float": ("float", "float"),
    "double": ("double", "double"),
}
# typedefs whose values are host wall-clock readings: left out of canonical (replay) JSON
WALL_CLOCK_TYPEDEFS = {"WallClockNs", "WallDurationNs"}
# fields left out of canonical JSON for another reason: a gate pass's full content hash holds
# wall-clock readings, signatures depend on the cell's keys (idl/types.idl GatePass, language.idl)
NON_CANONICAL_FIELDS = {("GatePass", "content_sha256"), ("GatePass", "signature"), ("Instruction", "signature"),
                        ("ClarificationAnswer", "signature"), ("GateVerdict", "signature"),
                        ("ApprovalDecision", "signature")}


class IdlError(Exception):
    pass


def tokenize(text, path):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    tokens = []
    for lineno, line in enumerate(text.split("\n"), 1):
        if line.strip().startswith("#"):
            continue
        for tok in re.findall(r"@?[A-Za-z_][A-Za-z0-9_]*|::|\d+|[{}<>;,=\[\]()]", line):
            tokens.append((tok, path, lineno))
    return tokens


class Parser:
    def __init__(self):
        self.structs = {}  # name -> dict(members=[...], key=[...], file=..)
        self.enums = {}  # name -> [enumerators]
        self.typedefs = {}  # name -> type
        self.consts = {}
        self.order = []  # declaration order of structs
        self.files = []

    def parse_file(self, path):
        with open(path, encoding="utf-8") as f:
            self.toks = tokenize(f.read(), path)
        self.pos = 0
        self.files.append(path)
        while self.pos < len(self.toks):
            self.expect("module")
            name = self.next()
            if name != "groundcell":
                self.fail(f"module must be groundcell, found {name}")
            self.expect("{")
            while self.peek() != "}":
                self.definition()
            self.expect("}")
            self.expect(";")

    def fail(self, msg):
        tok = self.toks[min(self.pos, len(self.toks) - 1)]
        raise IdlError(f"{tok[1]}:{tok[2]}: {msg}")

    def peek(self):
        return self.toks[self.pos][0] if self.pos < len(self.toks) else None

    def next(self):
        if self.pos >= len(self.toks):
            self.fail("unexpected end of file")
        tok = self.toks[self.pos][0]
        self.pos += 1
        return tok

    def expect(self, want):
        got = self.next()
        if got != want:
            self.pos -= 1
            self.fail(f"expected '{want}', found '{got}'")

    def number(self):
        tok = self.next()
        if tok.isdigit():
            return int(tok)
        if tok in self.consts:
            return self.consts[tok]
        self.pos -= 1
        self.fail(f"expected a number or constant, found '{tok}'")

    def type_spec(self):
        tok = self.next()
        if tok in ("unsigned", "long", "short"):
            self.fail("use int32/uint32/int64/uint64 instead of C-style integer names")
        if tok in PRIMS:
            return ("prim", tok)
        if tok == "string":
            if self.peek() == "<":
                self.next()
                bound = self.number()
                self.expect(">")
                return ("string", bound)
            return ("string", 0)
        if tok == "sequence":
            self.expect("<")
            elem = self.type_spec()
            bound = 0
            if self.peek() == ",":
                self.next()
                bound = self.number()
            self.expect(">")
            if bound == 0:
                self.fail("sequences must be bounded")
            return ("seq", elem, bound)
        if tok in self.typedefs:
            return ("typedef", tok)
        if tok in self.enums:
            return ("enum", tok)
        if tok in self.structs:
            return ("struct", tok)
        self.pos -= 1
        self.fail(f"unknown type '{tok}'")

    def definition(self):
        annotations = []
        while self.peek() and self.peek().startswith("@"):
            annotations.append(self.next())
        tok = self.next()
        if tok == "typedef":
            t = self.type_spec()
            name = self.next()
            self.expect(";")
            self.typedefs[name] = t
        elif tok == "const":
            self.type_spec()
            name = self.next()
            self.expect("=")
            self.consts[name] = self.number()
            self.expect(";")
        elif tok == "enum":
            name = self.next()
            self.expect("{")
            values = []
            while True:
                values.append(self.next())
                if self.peek() == ",":
                    self.next()
                    continue
                break
            self.expect("}")
            self.expect(";")
            prefix = upper_snake(name) + "_"
            for v in values:
                if not v.startswith(prefix) or v.upper() != v:
                    self.fail(f"enumerator {v} of {name} must be UPPER_SNAKE and start with {prefix}")
            self.enums[name] = values
        elif tok == "struct":
            if sorted(annotations) not in (["@final"], ["@final", "@topic"]):
                self.fail("a struct must be @final (and @topic if it is a top-level record), nothing else")
            name = self.next()
            self.expect("{")
            members = []
            while self.peek() != "}":
                is_key = False
                while self.peek().startswith("@"):
                    ann = self.next()
                    if ann != "@key":
                        self.fail(f"member annotation {ann} is not allowed (interop rule)")
                    is_key = True
                t = self.type_spec()
                mname = self.next()
                dims = []
                while self.peek() == "[":
                    self.next()
                    dims.append(self.number())
                    self.expect("]")
                self.expect(";")
                if is_key and resolve(self, t)[0] != "prim":
                    self.fail(f"key {name}.{mname} must be a fixed-size integer")
                members.append({"name": mname, "type": t, "dims": dims, "key": is_key})
            self.expect("}")
            self.expect(";")
            self.structs[name] = {"members": members, "topic": "@topic" in annotations}
            self.order.append(name)
        else:
            self.pos -= 1
            self.fail(f"unsupported definition '{tok}'")


def resolve(p, t):
    while t[0] == "typedef":
        t = p.typedefs[t[1]]
    return t


def typename(t):
    while t[0] == "seq":
        t = t[1]
    return t[1] if t[0] in ("typedef", "enum", "struct") else ""


def upper_snake(name):
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).upper()


def enum_names(p, ename):
    prefix = upper_snake(ename) + "_"
    return [v[len(prefix):].lower() for v in p.enums[ename]]


def is_wall(t):
    return t[0] == "typedef" and t[1] in WALL_CLOCK_TYPEDEFS


def record_types(p):
    return [s for s in p.order if p.structs[s]["topic"]]


# ---------------------------------------------------------------- shared enum header

def gen_enums(p):
    out = ["// Generated by tools/codegen/gcidl.py from idl/*.idl. Do not edit.", "#pragma once",
           "#include <array>", "#include <string_view>", "", "namespace groundcell::idl {", ""]
    for e in p.enums:
        names = enum_names(p, e)
        out.append(f"/** Names of the {e} enumerators, as used in files and reports. */")
        out.append(f"inline constexpr std::array<std::string_view, {len(names)}> k{e}Names = {{")
        out.append("    " + ", ".join(f'"{n}"' for n in names) + "};")
        out.append("")
    out.append("}  // namespace groundcell::idl")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------- code emitters

class Emitter:
    """Recursive code emission over the type tree for one vendor's language mapping."""

    def __init__(self, p, vendor):
        self.p = p
        self.vendor = vendor  # "fast" or "cyc"
        self.counter = 0

    def var(self, base):
        self.counter += 1
        return f"{base}{self.counter}"

    def ctype(self, t):
        t = resolve(self.p, t)
        if self.vendor == "fast":
            if t[0] == "prim":
                return PRIMS[t[1]][0]
            if t[0] == "string":
                return "std::string"
            if t[0] == "enum" or t[0] == "struct":
                return f"groundcell::{t[1]}"
            if t[0] == "seq":
                return f"std::vector<{self.ctype(t[1])}>"
        else:
            if t[0] == "prim":
                return PRIMS[t[1]][1]
            if t[0] in ("enum", "struct"):
                return f"groundcell_{t[1]}"
        raise IdlError(f"no C type for {t}")

    def member_expr(self, obj, m):
        return f"{obj}.{m['name']}()" if self.vendor == "fast" else f"{obj}.{m['name']}"

    # --- to json
    def to_json(self, t, dims, expr, lines, ind):
        """Emits code computing a json value for expr; returns the name of a variable holding it."""
        if dims:
            out = self.var("a")
            lines.append(f"{ind}nlohmann::json {out} = nlohmann::json::array();")
            i = self.var("i")
            lines.append(f"{ind}for (size_t {i} = 0; {i} < {dims[0]}; ++{i}) {{")
            sub = self.to_json(t, dims[1:], f"{expr}[{i}]", lines, ind + "  ")
            lines.append(f"{ind}  {out}.push_back(std::move({sub}));")
            lines.append(f"{ind}}}")
            return out
        r = resolve(self.p, t)
        out = self.var("j")
        if r[0] == "prim":
            lines.append(f"{ind}nlohmann::json {out} = {expr};")
        elif r[0] == "string":
            if self.vendor == "fast":
                lines.append(f"{ind}nlohmann::json {out} = {expr};")
            elif r[1] > 0:
                lines.append(f"{ind}nlohmann::json {out} = std::string({expr}, ::strnlen({expr}, {r[1] + 1}));")
            else:
                lines.append(f"{ind}nlohmann::json {out} = std::string({expr} ? {expr} : \"\");")
        elif r[0] == "enum":
            lines.append(f"{ind}nlohmann::json {out} = std::string(EnumName(k{r[1]}Names, static_cast<uint32_t>({expr})));")
        elif r[0] == "struct":
            lines.append(f"{ind}nlohmann::json {out} = ToJson({expr}, canonical);")
        elif r[0] == "seq":
            lines.append(f"{ind}nlohmann::json {out} = nlohmann::json::array();")
            if self.vendor == "fast":
                e = self.var("e")
                lines.append(f"{ind}for (const auto& {e} : {expr}) {{")
                sub = self.to_json(r[1], [], e, lines, ind + "  ")
            else:
                i = self.var("i")
                lines.append(f"{ind}for (uint32_t {i} = 0; {i} < {expr}._length; ++{i}) {{")
                sub = self.to_json(r[1], [], f"{expr}._buffer[{i}]", lines, ind + "  ")
            lines.append(f"{ind}  {out}.push_back(std::move({sub}));")
            lines.append(f"{ind}}}")
        return out

    # --- compact JSON written directly
    def append_json(self, t, dims, expr, lines, ind):
        """Emits code appending the compact JSON of expr to `out` (what dump() gives for to_json's value)."""
        if dims:
            i = self.var("i")
            lines.append(f"{ind}out += '[';")
            lines.append(f"{ind}for (size_t {i} = 0; {i} < {dims[0]}; ++{i}) {{")
            lines.append(f"{ind}  if ({i} != 0) out += ',';")
            self.append_json(t, dims[1:], f"{expr}[{i}]", lines, ind + "  ")
            lines.append(f"{ind}}}")
            lines.append(f"{ind}out += ']';")
            return
        r = resolve(self.p, t)
        if r[0] == "prim":
            lines.append(f"{ind}AppendJsonPrim(out, {expr});")
        elif r[0] == "string":
            lines.append(f"{ind}AppendJsonString(out, {expr});")
        elif r[0] == "enum":
            lines.append(f"{ind}AppendJsonString(out, EnumName(k{r[1]}Names, static_cast<uint32_t>({expr})));")
        elif r[0] == "struct":
            lines.append(f"{ind}AppendJson({expr}, canonical, out, false);")
        elif r[0] == "seq":
            e = self.var("e")
            first = self.var("first")
            lines.append(f"{ind}out += '[';")
            lines.append(f"{ind}bool {first} = true;")
            lines.append(f"{ind}for (const auto& {e} : {expr}) {{")
            lines.append(f"{ind}  if (!{first}) out += ',';")
            lines.append(f"{ind}  {first} = false;")
            self.append_json(r[1], [], e, lines, ind + "  ")
            lines.append(f"{ind}}}")
            lines.append(f"{ind}out += ']';")

    # --- fill
    def fill(self, t, dims, expr, path, lines, ind):
        """Emits code that fills expr deterministically from (path, seed)."""
        if dims:
            i = self.var("i")
            lines.append(f"{ind}for (size_t {i} = 0; {i} < {dims[0]}; ++{i}) {{")
            self.fill(t, dims[1:], f"{expr}[{i}]", f'{path} + "[" + std::to_string({i}) + "]"', lines, ind + "  ")
            lines.append(f"{ind}}}")
            return
        r = resolve(self.p, t)
        if r[0] == "prim":
            ct = PRIMS[r[1]][0]
            lines.append(f"{ind}{expr} = FillPrim<{ct}>({path}, seed);")
        elif r[0] == "string":
            bound = r[1] if r[1] > 0 else 64
            if self.vendor == "fast":
                lines.append(f"{ind}{expr} = FillString({path}, seed, {bound});")
            elif r[1] > 0:
                s = self.var("s")
                lines.append(f"{ind}{{ const std::string {s} = FillString({path}, seed, {bound}); ::memcpy({expr}, {s}.c_str(), {s}.size() + 1); }}")
            else:
                lines.append(f"{ind}{expr} = dds_string_dup(FillString({path}, seed, {bound}).c_str());")
        elif r[0] == "enum":
            n = len(self.p.enums[r[1]])
            lines.append(f"{ind}{expr} = static_cast<{self.ctype(r)}>(FillIndex({path}, seed, {n}));")
        elif r[0] == "struct":
            lines.append(f"{ind}Fill({expr}, seed, {path});")
        elif r[0] == "seq":
            n = self.var("n")
            lines.append(f"{ind}const uint32_t {n} = FillLength({path}, seed, {r[2]});")
            i = self.var("i")
            if self.vendor == "fast":
                lines.append(f"{ind}{expr}.resize({n});")
            else:
                lines.append(f"{ind}{expr}._buffer = static_cast<decltype({expr}._buffer)>(dds_alloc(sizeof(*{expr}._buffer) * ({n} ? {n} : 1)));")
                lines.append(f"{ind}::memset({expr}._buffer, 0, sizeof(*{expr}._buffer) * ({n} ? {n} : 1));")
                lines.append(f"{ind}{expr}._length = {n};")
                lines.append(f"{ind}{expr}._maximum = {n};")
                lines.append(f"{ind}{expr}._release = true;")
            lines.append(f"{ind}for (uint32_t {i} = 0; {i} < {n}; ++{i}) {{")
            self.fill(r[1], [], f"{expr}[{i}]" if self.vendor == "fast" else f"{expr}._buffer[{i}]",
                      f'{path} + "[" + std::to_string({i}) + "]"', lines, ind + "  ")
            lines.append(f"{ind}}}")

    # --- from json (Fast DDS types only)
    def from_json(self, t, dims, jexpr, expr, path, lines, ind):
        if dims:
            lines.append(f"{ind}RequireArray({jexpr}, {path}, {dims[0]}, true);")
            i = self.var("i")
            lines.append(f"{ind}for (size_t {i} = 0; {i} < {dims[0]}; ++{i}) {{")
            self.from_json(t, dims[1:], f"{jexpr}[{i}]", f"{expr}[{i}]",
                           f'{path} + "[" + std::to_string({i}) + "]"', lines, ind + "  ")
            lines.append(f"{ind}}}")
            return
        r = resolve(self.p, t)
        if r[0] == "prim":
            lines.append(f"{ind}{expr} = ReadPrim<{PRIMS[r[1]][0]}>({jexpr}, {path});")
        elif r[0] == "string":
            lines.append(f"{ind}{expr} = ReadString({jexpr}, {path}, {r[1]});")
        elif r[0] == "enum":
            lines.append(f"{ind}{expr} = static_cast<groundcell::{r[1]}>(ReadEnum({jexpr}, {path}, k{r[1]}Names));")
        elif r[0] == "struct":
            lines.append(f"{ind}FromJson({jexpr}, {expr}, {path});")
        elif r[0] == "seq":
            lines.append(f"{ind}RequireArray({jexpr}, {path}, {r[2]}, false);")
            lines.append(f"{ind}{expr}.resize({jexpr}.size());")
            i = self.var("i")
            lines.append(f"{ind}for (size_t {i} = 0; {i} < {jexpr}.size(); ++{i}) {{")
            self.from_json(r[1], [], f"{jexpr}[{i}]", f"{expr}[{i}]",
                           f'{path} + "[" + std::to_string({i}) + "]"', lines, ind + "  ")
            lines.append(f"{ind}}}")

    # --- key hash
    def key_hash(self, s, obj):
        parts = []
        for m in self.p.structs[s]["members"]:
            if m["key"]:
                parts.append(f"h = KeyMix(h, static_cast<uint64_t>({self.member_expr(obj, m)}));")
        return parts


def struct_functions(p, em, s, lines):
    ctype = em.ctype(("struct", s))
    members = p.structs[s]["members"]
    lines.append(f"nlohmann::json ToJson(const {ctype}& v, bool canonical) {{")
    lines.append("  (void)canonical;")
    lines.append("  nlohmann::json out = nlohmann::json::object();")
    for m in members:
        em.counter = 0
        body = []
        var = em.to_json(m["type"], m["dims"], em.member_expr("v", m), body, "    ")
        left_out = is_wall(m["type"]) or (s, m["name"]) in NON_CANONICAL_FIELDS
        guard = "if (!canonical) " if left_out else ""
        lines.append(f"  {guard}{{")
        lines.extend(body)
        lines.append(f'    out["{m["name"]}"] = std::move({var});')
        lines.append("  }")
    lines.append("  return out;")
    lines.append("}")
    lines.append("")
    if em.vendor == "fast":
        lines.append(f"void AppendJson(const {ctype}& v, bool canonical, std::string& out, bool content) {{")
        lines.append("  (void)canonical;")
        lines.append("  (void)content;")
        lines.append("  bool first = true;")
        lines.append("  out += '{';")
        for m in sorted(members, key=lambda m: m["name"]):
            em.counter = 0
            left_out = is_wall(m["type"]) or (s, m["name"]) in NON_CANONICAL_FIELDS
            conds = []
            if left_out:
                conds.append("!canonical")
            if m["name"] in ("id", "lineage"):
                conds.append("!content")
            guard = f"if ({' && '.join(conds)}) " if conds else ""
            lines.append(f"  {guard}{{")
            lines.append(f'    AppendJsonKey(out, first, "{m["name"]}");')
            em.append_json(m["type"], m["dims"], em.member_expr("v", m), lines, "    ")
            lines.append("  }")
        lines.append("  out += '}';")
        lines.append("}")
        lines.append("")
    lines.append(f"void Fill({ctype}& v, uint64_t seed, const std::string& path) {{")
    lines.append("  (void)seed;")
    for m in members:
        em.counter = 0
        lines.append("  {")
        em.fill(m["type"], m["dims"], em.member_expr("v", m), f'path + ".{m["name"]}"', lines, "    ")
        lines.append("  }")
    lines.append("}")
    lines.append("")
    if em.vendor == "fast":
        lines.append(f"void FromJson(const nlohmann::json& j, {ctype}& v, const std::string& path) {{")
        names = ", ".join(f'"{m["name"]}"' for m in members)
        lines.append(f"  static const std::vector<std::string_view> kFields = {{{names}}};")
        lines.append("  RequireObject(j, path, kFields);")
        for m in members:
            em.counter = 0
            lines.append("  {")
            em.from_json(m["type"], m["dims"], f'j.at("{m["name"]}")', em.member_expr("v", m),
                         f'path + ".{m["name"]}"', lines, "    ")
            lines.append("  }")
        lines.append("}")
        lines.append("")


def gen_fast(p, idl_names):
    recs = record_types(p)
    h = ["// Generated by tools/codegen/gcidl.py from idl/*.idl. Do not edit.", "#pragma once",
         "#include <cstdint>", "#include <string>", "#include <string_view>", "#include <vector>",
         "#include <nlohmann/json.hpp>", '#include "gc_records_enums.hpp"']
    for n in idl_names:
        h.append(f'#include "gcidl_fast/{n}.h"')
    h += ["", "namespace eprosima::fastdds::dds { class TopicDataType; }", "",
          "namespace groundcell::idl {", ""]
    for s in p.order:
        t = f"groundcell::{s}"
        h.append(f"/** Field-by-field JSON of a {s}; canonical drops wall-clock fields. */")
        h.append(f"nlohmann::json ToJson(const {t}& v, bool canonical = false);")
        h.append(f"/** Appends dump() of ToJson(v, canonical) to out, directly; content: without a top-level id and lineage. */")
        h.append(f"void AppendJson(const {t}& v, bool canonical, std::string& out, bool content = false);")
        h.append(f"/** Strict inverse of ToJson: unknown, missing or out-of-bound fields throw RecordJsonError naming the path. */")
        h.append(f"void FromJson(const nlohmann::json& j, {t}& v, const std::string& path = \"{s}\");")
        h.append(f"/** Deterministic test values in every field, identical to the Cyclone filler for the same seed. */")
        h.append(f"void Fill({t}& v, uint64_t seed, const std::string& path = \"{s}\");")
    for e in p.enums:
        h.append(f"std::string_view ToString(groundcell::{e} v);")
        h.append(f"bool FromString(std::string_view s, groundcell::{e}& out);")
    h += ["",
          "/** Everything the runtime needs to handle a record type without knowing it statically. */",
          "struct RecordTypeInfo {",
          "  const char* name;",
          "  const char* dds_type_name;",
          "  void* (*create)();",
          "  void (*destroy)(void*);",
          "  void (*copy)(const void* from, void* to);",
          "  nlohmann::json (*to_json)(const void*, bool canonical);",
          "  void (*append_json)(const void*, bool canonical, std::string& out);",
          "  void (*from_json)(const nlohmann::json&, void*);",
          "  void (*fill)(void*, uint64_t seed);",
          "  uint64_t (*key_hash)(const void*);",
          "  eprosima::fastdds::dds::TopicDataType* (*make_pubsub_type)();",
          "};",
          "",
          "/** Every top-level (@topic) record type, in IDL order. */",
          "const std::vector<const RecordTypeInfo*>& AllRecordTypes();",
          "/** By short name (\"Heartbeat\") or DDS name (\"groundcell::Heartbeat\"); nullptr if unknown. */",
          "const RecordTypeInfo* FindRecordType(std::string_view name);",
          "template <class T> const RecordTypeInfo& RecordTypeOf();"]
    for s in recs:
        h.append(f"template <> const RecordTypeInfo& RecordTypeOf<groundcell::{s}>();")
    h += ["", "}  // namespace groundcell::idl", ""]

    c = ["// Generated by tools/codegen/gcidl.py from idl/*.idl. Do not edit.",
         '#include "gc_records_fast.hpp"', "#include <cstring>", '#include "groundcell/record_json_runtime.hpp"']
    for n in idl_names:
        c.append(f'#include "gcidl_fast/{n}PubSubTypes.h"')
    c += ["", "namespace groundcell::idl {", ""]
    for e in p.enums:
        c.append(f"std::string_view ToString(groundcell::{e} v) {{ return EnumName(k{e}Names, static_cast<uint32_t>(v)); }}")
        c.append(f"bool FromString(std::string_view s, groundcell::{e}& out) {{")
        c.append(f"  for (size_t i = 0; i < k{e}Names.size(); ++i) {{")
        c.append(f"    if (k{e}Names[i] == s) {{ out = static_cast<groundcell::{e}>(i); return true; }}")
        c.append("  }")
        c.append("  return false;")
        c.append("}")
    c.append("")
    em = Emitter(p, "fast")
    for s in p.order:
        struct_functions(p, em, s, c)
    for s in recs:
        t = f"groundcell::{s}"
        c.append(f"template <> const RecordTypeInfo& RecordTypeOf<{t}>() {{")
        c.append("  static const RecordTypeInfo info{")
        c.append(f'      "{s}", "groundcell::{s}",')
        c.append(f"      []() -> void* {{ return new {t}(); }},")
        c.append(f"      [](void* p) {{ delete static_cast<{t}*>(p); }},")
        c.append(f"      [](const void* a, void* b) {{ *static_cast<{t}*>(b) = *static_cast<const {t}*>(a); }},")
        c.append(f"      [](const void* p, bool canonical) {{ return ToJson(*static_cast<const {t}*>(p), canonical); }},")
        c.append(f"      [](const void* p, bool canonical, std::string& out) {{ AppendJson(*static_cast<const {t}*>(p), canonical, out); }},")
        c.append(f"      [](const nlohmann::json& j, void* p) {{ FromJson(j, *static_cast<{t}*>(p)); }},")
        c.append(f"      [](void* p, uint64_t seed) {{ Fill(*static_cast<{t}*>(p), seed); }},")
        c.append(f"      [](const void* p) {{ const auto& v = *static_cast<const {t}*>(p); uint64_t h = kKeySeed; " +
                 " ".join(em.key_hash(s, "v")) + " return h; },")
        c.append(f"      []() -> eprosima::fastdds::dds::TopicDataType* {{ return new groundcell::{s}PubSubType(); }}}};")
        c.append("  return info;")
        c.append("}")
    c.append("")
    c.append("const std::vector<const RecordTypeInfo*>& AllRecordTypes() {")
    c.append("  static const std::vector<const RecordTypeInfo*> all{" +
             ", ".join(f"&RecordTypeOf<groundcell::{s}>()" for s in recs) + "};")
    c.append("  return all;")
    c.append("}")
    c.append("")
    c.append("const RecordTypeInfo* FindRecordType(std::string_view name) {")
    c.append("  for (const RecordTypeInfo* t : AllRecordTypes()) {")
    c.append("    if (name == t->name || name == t->dds_type_name) return t;")
    c.append("  }")
    c.append("  return nullptr;")
    c.append("}")
    c.append("")
    c.append("}  // namespace groundcell::idl")
    return "\n".join(h), "\n".join(c) + "\n"


def gen_cyclone(p, idl_names):
    recs = record_types(p)
    h = ["// Generated by tools/codegen/gcidl.py from idl/*.idl. Do not edit.", "#pragma once",
         "#include <cstdint>", "#include <string>", "#include <vector>", "#include <nlohmann/json.hpp>",
         '#include "gc_records_enums.hpp"', 'extern "C" {']
    for n in idl_names:
        h.append(f'#include "gcidl_cyclone/{n}.h"')
    h += ["}", "", "namespace groundcell::cyc {", ""]
    for s in p.order:
        h.append(f"nlohmann::json ToJson(const groundcell_{s}& v, bool canonical = false);")
        h.append(f"void Fill(groundcell_{s}& v, uint64_t seed, const std::string& path = \"{s}\");")
    h += ["",
          "/** A Cyclone C record type: descriptor, size, JSON and filler. */",
          "struct CycloneTypeInfo {",
          "  const char* name;",
          "  const dds_topic_descriptor_t* descriptor;",
          "  size_t size;",
          "  nlohmann::json (*to_json)(const void*, bool canonical);",
          "  void (*fill)(void*, uint64_t seed);",
          "};",
          "const std::vector<const CycloneTypeInfo*>& AllCycloneTypes();",
          "const CycloneTypeInfo* FindCycloneType(const std::string& name);",
          "", "}  // namespace groundcell::cyc", ""]
    c = ["// Generated by tools/codegen/gcidl.py from idl/*.idl. Do not edit.",
         '#include "gc_records_cyclone.hpp"', "#include <cstring>", '#include "groundcell/record_json_runtime.hpp"',
         "", "namespace groundcell::cyc {", "using namespace groundcell::idl;", ""]
    em = Emitter(p, "cyc")
    for s in p.order:
        struct_functions(p, em, s, c)
    for s in recs:
        c.append(f"static const CycloneTypeInfo k{s}Info{{\"{s}\", &groundcell_{s}_desc, sizeof(groundcell_{s}),")
        c.append(f"    [](const void* p, bool canonical) {{ return ToJson(*static_cast<const groundcell_{s}*>(p), canonical); }},")
        c.append(f"    [](void* p, uint64_t seed) {{ Fill(*static_cast<groundcell_{s}*>(p), seed); }}}};")
    c.append("const std::vector<const CycloneTypeInfo*>& AllCycloneTypes() {")
    c.append("  static const std::vector<const CycloneTypeInfo*> all{" + ", ".join(f"&k{s}Info" for s in recs) + "};")
    c.append("  return all;")
    c.append("}")
    c.append("const CycloneTypeInfo* FindCycloneType(const std::string& name) {")
    c.append("  for (const CycloneTypeInfo* t : AllCycloneTypes()) if (name == t->name) return t;")
    c.append("  return nullptr;")
    c.append("}")
    c.append("}  // namespace groundcell::cyc")
    return "\n".join(h), "\n".join(c) + "\n"


def write_if_changed(path, text):
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("idl", nargs="+")
    args = ap.parse_args()
    p = Parser()
    try:
        for f in args.idl:
            p.parse_file(f)
        # Name clashes that fastddsgen or idlc reject (IDL identifiers collide ignoring case):
        # a field named like a struct, or like a type that a later field of the struct refers to.
        struct_names = {n.lower() for n in p.structs}
        for s, d in p.structs.items():
            for i, m in enumerate(d["members"]):
                later = {typename(x["type"]).lower() for x in d["members"][i + 1:]}
                if m["name"].lower() in struct_names | later:
                    raise IdlError(f"{s}.{m['name']}: a field may not share a type's name (IDL scoping)")
    except IdlError as e:
        print(f"gcidl: {e}", file=sys.stderr)
        return 1
    names = [os.path.splitext(os.path.basename(f))[0] for f in args.idl]
    os.makedirs(args.out, exist_ok=True)
    write_if_changed(os.path.join(args.out, "gc_records_enums.hpp"), gen_enums(p))
    fh, fc = gen_fast(p, names)
    write_if_changed(os.path.join(args.out, "gc_records_fast.hpp"), fh)
    write_if_changed(os.path.join(args.out, "gc_records_fast.cpp"), fc)
    ch, cc = gen_cyclone(p, names)
    write_if_changed(os.path.join(args.out, "gc_records_cyclone.hpp"), ch)
    write_if_changed(os.path.join(args.out, "gc_records_cyclone.cpp"), cc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
