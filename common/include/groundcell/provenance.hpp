// Building the parts every record carries: provenance, gate lineage, bounded text.
#pragma once

#include <string>
#include <string_view>

#include "gcidl_fast/types.h"

namespace groundcell {

/** Provenance of a record published now by `publisher`. */
groundcell::Provenance MakeProvenance(const std::string& publisher, uint64_t root_id, const std::string& dialogue,
                                      const groundcell::VersionTuple& versions, double use_time_s);

/** A gate-pass entry for a lineage. */
groundcell::GatePass MakePass(Stage stage, uint64_t record, const std::string& gate);

/**
 * `text` cut to at most `max_bytes` without splitting a UTF-8 sequence, for bounded IDL strings
 * (which would otherwise cut silently at an arbitrary byte).
 */
std::string Bounded(std::string_view text, size_t max_bytes);

}  // namespace groundcell
