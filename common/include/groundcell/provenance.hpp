// Building the parts every record carries: provenance, gate lineage, bounded text.
#pragma once

#include <string>
#include <string_view>

#include "gcidl_fast/pipeline.h"

namespace groundcell {

/** Provenance of a record published now by `publisher`. */
groundcell::Provenance MakeProvenance(const std::string& publisher, uint64_t root_id, const std::string& dialogue,
                                      const groundcell::VersionTuple& versions, double use_time_s);

/**
 * The dialogue state a gate's verdict carries: a clarify opens `kind` about `ref` as question
 * `verdict_id` and counts as one more question; any other outcome leaves no question open.
 */
groundcell::DialogueState MakeDialogueState(const std::string& dialogue, Outcome outcome, QuestionKind kind,
                                            const std::string& ref, uint32_t asked_before, uint64_t verdict_id);

/** A gate-pass entry for a lineage. */
groundcell::GatePass MakePass(Stage stage, uint64_t record, const std::string& gate);

/**
 * An instruction (turn 1 of `dialogue`) as an operator interface says it: deterministic ID from
 * dialogue, speaker and text; text_bytes and text_sha256 of the whole text, the text itself cut
 * to the IDL bound (a longer text is then rejected by the proposer, never shortened silently).
 */
groundcell::Instruction MakeInstruction(const std::string& publisher, const std::string& dialogue,
                                        const std::string& speaker, const std::string& text, double said_at_s,
                                        const std::string& scene_ref = "");

/**
 * `text` cut to at most `max_bytes` without splitting a UTF-8 sequence, for bounded IDL strings
 * (which would otherwise cut silently at an arbitrary byte).
 */
std::string Bounded(std::string_view text, size_t max_bytes);

}  // namespace groundcell
