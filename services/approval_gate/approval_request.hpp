// What the approval gate shows a person (issue "Approval, simulated execution and independent
// evaluation", item 1): one ApprovalRequest per projection, carrying everything needed to decide
// it without looking anything up. Plain logic, no DDS: the node gathers the records, this file
// turns them into the request and its one-paragraph summary.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::approval {

/** The records behind one projection, as the gate received them. */
struct RequestInputs {
  const groundcell::Projected* projected = nullptr;
  const groundcell::IntentRecord* intent = nullptr;   // the schema gate's pass in the lineage
  const groundcell::GroundedTask* fresh = nullptr;    // the freshness gate's pass: bindings and evidence
  std::vector<std::string> said;                      // the dialogue's words up to this turn: instruction, answers
  double timeout_s = 0;                               // the cell's approval timeout
  int64_t now_wall_ns = 0;
};

/**
 * The request's content (everything but id, prov, lineage and the picture): instruction and
 * speaker, contract, bindings with their evidence and ages now, goals, prohibitions, the skill
 * chain with every argument, pre-contact pose, path summary and clearance, the contact skill and
 * its approved force limit (from `cell`), the content hash of the projection and the summary.
 */
groundcell::ApprovalRequest ComposeRequest(const RequestInputs& in, const CellConfig& cell);

/** The projection's contact skill (name@version) and the cell's approved force limit for it; {"", 0} without contact. */
std::pair<std::string, double> ContactOf(const groundcell::Projected& p, const CellConfig& cell);

/** One line per skill call: "3 insert@2.3(object=inst-4, target=socket B, depth=0.012 m)". */
std::vector<std::string> DescribeChain(const groundcell::Projected& p);

}  // namespace groundcell::approval
