// Grounding gate logic without DDS: binds a typed intent to the instances, parts and fixtures of
// one scene snapshot, or closes the path with object_ambiguous, contradiction, object_not_found,
// inconsistent_relation, part_unresolved or frame_missing. It never substitutes an object that
// does not fit, and it never guesses a base-frame quantity an uncalibrated recording lacks.
#pragma once

#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::grounding {

struct GroundingInput {
  const groundcell::IntentRecord* intent = nullptr;
  const groundcell::SceneSnapshot* snapshot = nullptr;  // nullptr: no observation for this instruction
  double use_time_s = 0;                                // when the evidence is used (recording clock)
  uint32_t questions_asked = 0;                         // clarify verdicts already in this dialogue
};

struct GroundingDecision {
  bool pass = false;
  // set when pass
  std::vector<groundcell::Binding> bindings;
  std::vector<groundcell::BoundGoal> goals;
  std::vector<groundcell::BoundProhibition> prohibitions;
  std::vector<groundcell::EvidenceLink> evidence;
  // set when not
  Outcome outcome = OUTCOME_NONE;
  Reason reason = REASON_NONE;
  std::string question;
  QuestionKind question_kind = QUESTION_KIND_NONE;
  std::string question_ref;
  std::vector<groundcell::VerdictCandidate> candidates;
  std::vector<std::string> unsatisfied;
  std::string detail;
};

/** At most this many questions in one dialogue; the next one becomes request_human. */
inline constexpr uint32_t kMaxQuestions = 2;

/**
 * An instance counts as of a category when its best asset of that category scores at least
 * kCategoryMinScore and at least kCategoryRelative times the instance's best score over every
 * asset. Perception's scores are likelihoods, not probabilities: the floor keeps objects of no
 * known model (they score about 0) out, the ratio keeps a weak second reading out.
 */
inline constexpr double kCategoryRelative = 0.5;

class GroundingCore {
 public:
  GroundingCore(CellConfig cell, AssetLibrary assets);
  GroundingDecision Ground(const GroundingInput& in) const;
  const CellConfig& cell() const { return cell_; }
  const AssetLibrary& assets() const { return assets_; }

 private:
  CellConfig cell_;
  AssetLibrary assets_;
};

/** The asset an instance most likely is, among those of `category` ("" = any); nullptr if none scores. */
const Asset* BestAsset(const groundcell::SceneInstance& inst, const AssetLibrary& assets, const std::string& category);

/** The perceived colour as a question says it: "blue", or "orange or brown" when ambiguous between them. */
std::string ColourText(const groundcell::SceneInstance& inst);

/** "inst-3 (blue bracket_slotted at x 0.41 y 0.15 in base)": how a candidate reads in a question. */
std::string DescribeInstance(const groundcell::SceneInstance& inst, const AssetLibrary& assets);

}  // namespace groundcell::grounding
