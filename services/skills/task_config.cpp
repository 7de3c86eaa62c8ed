#include "task_config.hpp"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/yaml_config.hpp"

namespace groundcell::skills {
namespace {

/** Which input types a source can fill. */
bool Fills(ArgSource s, const SkillInput& in) {
  switch (s) {
    case ArgSource::kSubject:
      return in.type == InputType::kEntity;
    case ArgSource::kSubjectPart:
      return in.type == InputType::kPart;
    case ArgSource::kTarget:
      return in.type == InputType::kEntity || in.type == InputType::kFixture;
    case ArgSource::kTargetPose:
      return in.type == InputType::kPose;
    case ArgSource::kOffset:
    case ArgSource::kParameter:
      return in.type == InputType::kQuantity;
  }
  return false;
}

ArgBinding ParseSource(YamlMap& args, const std::string& input, const std::string& text,
                       const std::map<std::string, TaskParameter>& params) {
  ArgBinding b;
  b.input = input;
  auto param = [&](const std::string& name) {
    if (params.count(name) == 0) args.Fail(input, "'" + name + "' is not a parameter of this task");
    return name;
  };
  static const std::map<std::string, ArgSource> named{{"subject", ArgSource::kSubject},
                                                      {"subject_part", ArgSource::kSubjectPart},
                                                      {"target", ArgSource::kTarget},
                                                      {"target_pose", ArgSource::kTargetPose},
                                                      {"offset", ArgSource::kOffset}};
  const size_t bar = text.find('|');
  const std::string head = text.substr(0, bar);
  if (bar != std::string::npos) {
    if (head != "offset") args.Fail(input, "only 'offset' takes a fallback parameter ('offset|name'), found '" + text + "'");
    b.source = ArgSource::kOffset;
    b.parameter = param(text.substr(bar + 1));
    return b;
  }
  if (auto it = named.find(head); it != named.end()) {
    b.source = it->second;
    return b;
  }
  b.source = ArgSource::kParameter;
  b.parameter = param(head);
  return b;
}

}  // namespace

TaskConfig LoadTask(const std::string& path, const SkillLibrary& library) {
  YamlMap root(LoadYamlFile(path), path, "");
  TaskConfig t;
  t.file = path;
  t.name = root.String("task");
  static const std::regex name_re("^[a-z][a-z0-9_]*$");
  if (!std::regex_match(t.name, name_re)) root.Fail("task", "a task name is a lower-case identifier");
  t.version = static_cast<int>(root.Int("version"));
  if (t.version < 1) root.Fail("version", "a version is a positive integer");
  if (auto p = root.OptMap("parameters")) {
    for (const std::string& k : p->Keys()) {
      const std::string text = p->String(k);
      const auto q = ParseQuantityText(text);
      if (!q || q->unit == UNIT_NONE) p->Fail(k, "a parameter is a number with its unit, found '" + text + "'");
      const Dimension dim = DimensionOf(q->unit);
      t.parameters[k] = {*ToSi(q->value, q->unit, dim), dim};
    }
    p->Finish();
  }
  YamlMap tol = root.Map("tolerances");
  for (const std::string& k : tol.Keys()) {
    GoalKind g{};
    if (!idl::FromString(k, g) || g == GOAL_KIND_NONE) tol.Fail(k, "unknown goal '" + k + "'");
    if (g == GOAL_KIND_INSERTED) tol.Fail(k, "inserted() takes its tolerance from the object's asset file");
    YamlMap one = tol.Map(k);
    t.position_tol_m[g] = one.PositiveQuantity("position_tol", Dimension::kLength);
    one.Finish();
  }
  tol.Finish();
  YamlMap goals = root.Map("goals");
  for (const std::string& k : goals.Keys()) {
    GoalKind g{};
    if (!idl::FromString(k, g) || g == GOAL_KIND_NONE) goals.Fail(k, "unknown goal '" + k + "'");
    if (g != GOAL_KIND_INSERTED && t.position_tol_m.count(g) == 0)
      goals.Fail(k, "goal '" + k + "' has a chain but no tolerance: it would not be observable");
    std::vector<ChainStep> chain;
    for (YamlMap& step : goals.MapList(k)) {
      ChainStep c;
      c.line = step.Line();
      c.skill = step.String("skill");
      const Skill* s = library.Find(c.skill);
      if (s == nullptr) step.Fail("skill", "'" + c.skill + "' is not an allowlisted skill name@version");
      YamlMap args = step.Map("args");
      std::set<std::string> bound;
      for (const std::string& input : args.Keys()) {
        const SkillInput* in = s->Input(input);
        if (in == nullptr) args.Fail(input, "'" + input + "' is not an input of " + c.skill);
        ArgBinding b = ParseSource(args, input, args.String(input), t.parameters);
        if (!Fills(b.source, *in))
          args.Fail(input, "this source cannot fill the " + InputTypeName(in->type) + " input '" + input + "'");
        if (!b.parameter.empty() && t.parameters.at(b.parameter).dimension != in->dimension)
          args.Fail(input, "parameter '" + b.parameter + "' has the wrong dimension for '" + input + "'");
        bound.insert(input);
        c.args.push_back(b);
      }
      args.Finish();
      for (const SkillInput& in : s->inputs) {
        if (!in.optional && bound.count(in.name) == 0) step.Fail("args", c.skill + " needs its input '" + in.name + "'");
      }
      step.Finish();
      chain.push_back(std::move(c));
    }
    if (chain.empty()) goals.Fail(k, "a goal's chain has at least one skill");
    t.chains[g] = std::move(chain);
  }
  goals.Finish();
  root.Finish();
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  t.sha256 = Sha256Hex(bytes.str());
  return t;
}

std::string DefaultTaskFile() {
  return SourceRoot() + "/skills/tasks/tabletop.yaml";
}

}  // namespace groundcell::skills
