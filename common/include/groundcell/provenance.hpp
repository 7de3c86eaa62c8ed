// Building the parts every record carries: provenance, gate lineage, bounded text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gcidl_fast/ops.h"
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
 * Whether a lineage shows every gate upstream of `stage` passed, in path order: the proposer
 * (any publisher), then schema_gate, grounding_gate, freshness_gate, precondition_gate,
 * geometry_gate as far as `stage` needs, with the last entry the record `parent`. Returns "" when
 * it does, else what is missing ("no freshness_gate pass").
 */
std::string LineageGap(const std::vector<groundcell::GatePass>& lineage, Stage stage, uint64_t parent);

/** The security event a gate publishes when it refuses `input_id` because its lineage (or content) is not whole. */
groundcell::SecurityEvent MakeLineageViolation(const std::string& gate, Stage stage, uint64_t input_id,
                                               const groundcell::Provenance& input_prov, const std::string& why);

/**
 * A proposal's content hash: over its parent, skill calls, goals and prohibitions only, so it
 * names what an approver is shown; the precondition gate sets it, later gates check it.
 */
std::string ProposalContentHash(const groundcell::Proposal& p);

/**
 * A projection's content hash: over everything but its ID, provenance, lineage, planning time
 * and the hash itself (what an approver approves); the geometry gate sets it, the approval gate
 * and the controller stub check it.
 */
std::string ProjectedContentHash(const groundcell::Projected& p);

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
