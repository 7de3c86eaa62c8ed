// The versioned skill library (skills/<name>.yaml, docs/formats/skill.md): allowlisted skills
// with typed inputs (entity, part, fixture, pose, quantity with a unit; never free text),
// preconditions and postconditions as predicates from a closed vocabulary, completion and
// failure states, a deadline, a fallback skill, the authorized caller and whether the skill
// makes contact. Loaded strictly: an unknown predicate, input type or unit is a load error.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/units.hpp"

namespace groundcell::skills {

/** The types a skill input may have. There is no text type. */
enum class InputType { kEntity, kPart, kFixture, kPose, kQuantity };

struct SkillInput {
  std::string name;
  InputType type = InputType::kEntity;
  std::string of;                          // part: the entity input it is a part of
  Dimension dimension = Dimension::kNone;  // quantity: what it measures
  Unit unit = UNIT_NONE;                   // quantity: the unit its value is given in
  bool optional = false;
};

/** The closed predicate vocabulary of preconditions and postconditions. */
enum class Predicate {
  kGripperEmpty,      // gripper_empty()
  kHolding,           // holding(entity)
  kVisible,           // visible(entity | fixture)
  kReachable,         // reachable(entity | fixture | pose)
  kSocketEmpty,       // socket_empty(fixture)
  kSocketOccupiedBy,  // socket_occupied_by(fixture, entity)
  kAbove,             // above(entity, fixture, quantity)
  kAligned,           // aligned(entity, fixture)
  kInserted,          // inserted(entity, fixture)
  kPlacedAt,          // placed_at(entity, pose)
  kReleased,          // released(entity)
  kToolReady,         // tool_ready()
  kClearOfAvoided,    // clear_of_avoided(): no avoided entity within the clearance
  kAtRetreat          // at_retreat(): the arm is at its retreat pose
};

/** One predicate applied to inputs of the skill, by input name; `negated` for not(...). */
struct PredicateUse {
  Predicate predicate = Predicate::kGripperEmpty;
  std::vector<std::string> args;
  bool negated = false;
  int line = 0;
};

struct Skill {
  std::string file;
  std::string name;
  std::string version;  // "2.1"
  std::string summary;
  std::vector<SkillInput> inputs;
  std::vector<PredicateUse> preconditions;
  std::vector<PredicateUse> postconditions;
  std::vector<std::string> completion;  // states that end the skill successfully
  std::vector<std::string> failure;     // states that end it in failure
  double deadline_s = 0;
  std::string fallback;  // name@version of the skill run on failure ("" = none)
  std::string caller;    // the only service that may put it in a proposal
  bool makes_contact = false;

  std::string Id() const { return name + "@" + version; }
  const SkillInput* Input(const std::string& name) const;
};

struct SkillLibrary {
  std::string dir;
  std::string sha256;  // over every file, in name order: the skill_library of the version tuple
  std::vector<Skill> skills;

  /** name@version, exactly; nullptr if not allowlisted. Never a nearest version. */
  const Skill* Find(const std::string& id) const;
  const Skill* FindByName(const std::string& name) const;
};

/** Predicate names as written in files ("gripper_empty"); nullopt for an unknown word. */
std::optional<Predicate> ParsePredicate(const std::string& word);
std::string PredicateName(Predicate p);
std::string InputTypeName(InputType t);

Skill LoadSkill(const std::string& path);
/** Loads every *.yaml of `dir`; checks unique names and that fallbacks name allowlisted skills. */
SkillLibrary LoadSkillLibrary(const std::string& dir);
/** skills/ of this source tree. */
std::string DefaultSkillDir();

}  // namespace groundcell::skills
