// The task file (skills/tasks/<name>.yaml, docs/formats/task.md): for each goal kind of the task
// vocabulary, the chain of allowlisted skills (name@version) that achieves it and where each
// skill argument comes from; named parameters (quantities with units) and the tolerance that
// makes each goal observable. Loaded strictly against a skill library: a skill that is not
// allowlisted, an input a skill does not have or a source that cannot fill the input's type is a
// load error.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "skill_library.hpp"

namespace groundcell::skills {

/** Where a skill argument comes from. */
enum class ArgSource {
  kSubject,      // the goal's subject (an entity)
  kSubjectPart,  // the goal's subject part
  kTarget,       // the goal's target (a fixture or an entity)
  kTargetPose,   // the pose of the goal's target
  kOffset,       // the goal's quantity; `parameter` when the goal has none
  kParameter     // a named parameter of the task
};

struct ArgBinding {
  std::string input;      // the skill's input name
  ArgSource source = ArgSource::kSubject;
  std::string parameter;  // kParameter, or kOffset's fallback ("" = none: a goal without its quantity stays incomplete)
};

struct ChainStep {
  std::string skill;  // name@version, allowlisted
  std::vector<ArgBinding> args;
  int line = 0;
};

struct TaskParameter {
  double value_si = 0;  // metres, radians, seconds, newtons
  Dimension dimension = Dimension::kNone;
};

struct TaskConfig {
  std::string file;
  std::string name;
  int version = 1;
  std::string sha256;  // of the file: the task of the version tuple
  std::map<std::string, TaskParameter> parameters;
  std::map<GoalKind, double> position_tol_m;  // goal kinds without an asset tolerance
  std::map<GoalKind, std::vector<ChainStep>> chains;

  /** "tabletop@1". */
  std::string VersionString() const { return name + "@" + std::to_string(version); }
};

TaskConfig LoadTask(const std::string& path, const SkillLibrary& library);
/** skills/tasks/tabletop.yaml of this source tree. */
std::string DefaultTaskFile();

}  // namespace groundcell::skills
