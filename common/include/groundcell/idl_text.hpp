// Each record type's contract as IDL text: the typedefs, enums and structs it uses, in dependency
// order, inside `module groundcell` (generated from idl/*.idl by tools/codegen/idl_schemas.py).
// An MCAP recording stores it as the schema of the type's channel (encoding "omgidl"), so that a
// reader decodes the CDR messages from the file alone.
#pragma once

#include <string_view>

namespace groundcell::idl {

/** The IDL text of a top-level record type ("groundcell::Intent..."); empty if there is none. */
std::string_view SchemaText(std::string_view dds_type_name);

/**
 * A JSON Schema (draft 2020-12) of the record type's JSON view (idl::ToJson, not canonical):
 * every field, enums by name. Empty if there is no such type.
 */
std::string_view JsonSchemaText(std::string_view dds_type_name);

}  // namespace groundcell::idl
