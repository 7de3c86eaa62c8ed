// Precondition gate logic without DDS. A fresh grounded task becomes a skill-call proposal:
// - each goal is mapped, through the task file, to a chain of allowlisted skills name@version
//   (no chain, or a bound entity of the wrong kind for a skill input -> skill_not_allowed);
// - arguments are typed IDs, poses and quantities with units, never text; an avoided entity
//   (or a fixture to keep empty) in any argument -> unsat_contract;
// - every precondition of every skill, in chain order, is true because an earlier skill makes it
//   so, or is decided against the current evidence: false -> precondition_failed naming the
//   predicate and its evidence; undecidable -> precondition_unknown (inspect), or for a socket
//   whose occupancy is hidden -> occupancy_unknown (inspect when part of the bore is seen,
//   request_human when none is);
// - the chain's postconditions must achieve every goal, and every goal carries its tolerance
//   (asset file for inserted(), task file for the rest) or the task is goal_unobservable.
#pragma once

#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "skill_library.hpp"
#include "task_config.hpp"

namespace groundcell::precondition {

/** A three-valued predicate value. Geometry-dependent predicates are true here, checked by the geometry gate. */
enum class Truth { kTrue, kFalse, kUnknown };

/** One precondition as decided, with the evidence that decided it. */
struct PredicateCheck {
  uint32_t step = 0;
  std::string skill;      // name@version
  std::string predicate;  // "socket_empty(A)"
  Truth value = Truth::kUnknown;
  bool from_chain = false;  // made true by an earlier skill of the chain
  bool occupancy = false;   // unknown because a socket's occupancy is hidden
  std::string evidence;     // "fixture A: occupied by inst-4 (score 0.93)"
};

struct PreconditionInput {
  const groundcell::GroundedTask* task = nullptr;
  const groundcell::SceneSnapshot* evidence = nullptr;  // the newest snapshot by the use time
  double use_time_s = 0;
};

struct PreconditionDecision {
  bool pass = false;
  Outcome outcome = OUTCOME_NONE;
  Reason reason = REASON_NONE;
  std::string detail;
  std::vector<std::string> unsatisfied;  // predicates that failed or could not be decided, with evidence
  std::vector<std::string> conflict;     // unsat_contract: the goal and the prohibition
  std::vector<PredicateCheck> checks;    // every precondition, in chain order
  std::vector<groundcell::SkillCall> skills;
  std::vector<groundcell::BoundGoal> goals;
  std::vector<groundcell::EvidenceLink> evidence;
};

class PreconditionCore {
 public:
  PreconditionCore(CellConfig cell, AssetLibrary assets, skills::SkillLibrary library, skills::TaskConfig task);
  PreconditionDecision Evaluate(const PreconditionInput& in) const;

  const CellConfig& cell() const { return cell_; }
  const skills::SkillLibrary& library() const { return library_; }
  const skills::TaskConfig& task() const { return task_; }

 private:
  CellConfig cell_;
  AssetLibrary assets_;
  skills::SkillLibrary library_;
  skills::TaskConfig task_;
};

std::string TruthName(Truth t);

}  // namespace groundcell::precondition
