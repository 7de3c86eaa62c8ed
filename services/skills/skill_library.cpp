#include "skill_library.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/yaml_config.hpp"

namespace fs = std::filesystem;

namespace groundcell::skills {
namespace {

using Types = std::vector<InputType>;

struct PredicateSpec {
  Predicate p;
  const char* name;
  std::vector<Types> args;  // the input types each argument may have
};

const std::vector<PredicateSpec>& Specs() {
  using T = InputType;
  static const std::vector<PredicateSpec> s{
      {Predicate::kGripperEmpty, "gripper_empty", {}},
      {Predicate::kHolding, "holding", {{T::kEntity}}},
      {Predicate::kVisible, "visible", {{T::kEntity, T::kFixture}}},
      {Predicate::kReachable, "reachable", {{T::kEntity, T::kFixture, T::kPose}}},
      {Predicate::kSocketEmpty, "socket_empty", {{T::kFixture}}},
      {Predicate::kSocketOccupiedBy, "socket_occupied_by", {{T::kFixture}, {T::kEntity}}},
      {Predicate::kAbove, "above", {{T::kEntity}, {T::kFixture}, {T::kQuantity}}},
      {Predicate::kAligned, "aligned", {{T::kEntity}, {T::kFixture}}},
      {Predicate::kInserted, "inserted", {{T::kEntity}, {T::kFixture}}},
      {Predicate::kPlacedAt, "placed_at", {{T::kEntity}, {T::kPose}}},
      {Predicate::kReleased, "released", {{T::kEntity}}},
      {Predicate::kToolReady, "tool_ready", {}},
      {Predicate::kClearOfAvoided, "clear_of_avoided", {}},
      {Predicate::kAtRetreat, "at_retreat", {}},
  };
  return s;
}

const PredicateSpec& SpecOf(Predicate p) {
  for (const auto& s : Specs()) {
    if (s.p == p) return s;
  }
  throw Error("unknown predicate");
}

std::optional<InputType> ParseType(const std::string& w) {
  if (w == "entity") return InputType::kEntity;
  if (w == "part") return InputType::kPart;
  if (w == "fixture") return InputType::kFixture;
  if (w == "pose") return InputType::kPose;
  if (w == "quantity") return InputType::kQuantity;
  return std::nullopt;
}

/** "not holding(object)" -> predicate, args; names are checked against the skill's inputs. */
PredicateUse ParseUse(YamlMap& owner, std::string_view key, size_t index, const std::string& text,
                      const std::vector<SkillInput>& inputs) {
  static const std::regex re(R"(^\s*(not\s+)?([a-z_]+)\s*\(\s*([a-z_0-9,\s]*)\)\s*$)");
  std::smatch m;
  const std::string where = std::string(key) + "[" + std::to_string(index) + "]";
  if (!std::regex_match(text, m, re))
    owner.Fail(key, where + ": expected 'name(arg, ...)' or 'not name(...)', found '" + text + "'");
  PredicateUse u;
  u.negated = m[1].matched;
  const auto p = ParsePredicate(m[2]);
  if (!p) owner.Fail(key, where + ": unknown predicate '" + std::string(m[2]) + "'");
  u.predicate = *p;
  std::stringstream args(m[3]);
  for (std::string a; std::getline(args, a, ',');) {
    a.erase(std::remove_if(a.begin(), a.end(), ::isspace), a.end());
    if (!a.empty()) u.args.push_back(a);
  }
  const PredicateSpec& spec = SpecOf(u.predicate);
  if (u.args.size() != spec.args.size()) {
    owner.Fail(key, where + ": " + spec.name + " takes " + std::to_string(spec.args.size()) + " arguments, found " +
                        std::to_string(u.args.size()));
  }
  for (size_t i = 0; i < u.args.size(); ++i) {
    const auto in =
        std::find_if(inputs.begin(), inputs.end(), [&](const SkillInput& s) { return s.name == u.args[i]; });
    if (in == inputs.end()) owner.Fail(key, where + ": '" + u.args[i] + "' is not an input of this skill");
    const Types& ok = spec.args[i];
    if (std::find(ok.begin(), ok.end(), in->type) == ok.end()) {
      owner.Fail(key, where + ": argument " + std::to_string(i + 1) + " of " + spec.name + " cannot be a " +
                          InputTypeName(in->type) + " ('" + u.args[i] + "')");
    }
    if (u.predicate == Predicate::kAbove && i == 2 && in->dimension != Dimension::kLength) {
      owner.Fail(key, where + ": the offset of above() must be a length");
    }
  }
  return u;
}

std::vector<PredicateUse> ReadUses(YamlMap& root, std::string_view key, const std::vector<SkillInput>& inputs) {
  std::vector<PredicateUse> out;
  const std::vector<std::string> texts = root.StringList(key);
  for (size_t i = 0; i < texts.size(); ++i) {
    PredicateUse u = ParseUse(root, key, i, texts[i], inputs);
    u.line = root.LineOf(key);
    out.push_back(u);
  }
  return out;
}

std::vector<std::string> States(YamlMap& root, std::string_view key) {
  static const std::regex re("^[a-z][a-z0-9_]*$");
  std::vector<std::string> out = root.StringList(key);
  if (out.empty()) root.Fail(key, "at least one state");
  std::set<std::string> seen;
  for (const std::string& s : out) {
    if (!std::regex_match(s, re)) root.Fail(key, "a state is a lower-case identifier, found '" + s + "'");
    if (!seen.insert(s).second) root.Fail(key, "state '" + s + "' twice");
  }
  return out;
}

}  // namespace

std::optional<Predicate> ParsePredicate(const std::string& word) {
  for (const auto& s : Specs()) {
    if (word == s.name) return s.p;
  }
  return std::nullopt;
}

std::string PredicateName(Predicate p) {
  return SpecOf(p).name;
}

std::string InputTypeName(InputType t) {
  switch (t) {
    case InputType::kEntity:
      return "entity";
    case InputType::kPart:
      return "part";
    case InputType::kFixture:
      return "fixture";
    case InputType::kPose:
      return "pose";
    case InputType::kQuantity:
      return "quantity";
  }
  return "?";
}

const SkillInput* Skill::Input(const std::string& n) const {
  for (const SkillInput& i : inputs) {
    if (i.name == n) return &i;
  }
  return nullptr;
}

const Skill* SkillLibrary::Find(const std::string& id) const {
  for (const Skill& s : skills) {
    if (s.Id() == id) return &s;
  }
  return nullptr;
}

const Skill* SkillLibrary::FindByName(const std::string& name) const {
  for (const Skill& s : skills) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

Skill LoadSkill(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  Skill s;
  s.file = path;
  s.name = root.String("skill");
  static const std::regex name_re("^[a-z][a-z0-9_]*$"), version_re(R"(^[0-9]+\.[0-9]+$)");
  if (!std::regex_match(s.name, name_re)) root.Fail("skill", "a skill name is a lower-case identifier");
  s.version = root.String("version");
  if (!std::regex_match(s.version, version_re)) root.Fail("version", "expected MAJOR.MINOR, e.g. \"2.1\" (quoted)");
  s.summary = root.String("summary");
  std::set<std::string> names;
  for (YamlMap& in : root.MapList("inputs")) {
    SkillInput i;
    i.name = in.String("name");
    if (!std::regex_match(i.name, name_re)) in.Fail("name", "an input name is a lower-case identifier");
    if (!names.insert(i.name).second) in.Fail("name", "input '" + i.name + "' twice");
    const std::string type = in.String("type");
    const auto t = ParseType(type);
    if (!t)
      in.Fail("type", "unknown input type '" + type + "' (entity, part, fixture, pose, quantity; there is no text)");
    i.type = *t;
    if (i.type == InputType::kPart) {
      i.of = in.String("of");
      const SkillInput* whole = s.Input(i.of);
      if (whole == nullptr || whole->type != InputType::kEntity) {
        in.Fail("of", "a part is of an entity input listed before it, found '" + i.of + "'");
      }
    }
    if (i.type == InputType::kQuantity) {
      const std::string unit = in.String("unit");
      const auto u = ParseUnitWord(unit);
      if (!u || *u == UNIT_NONE) in.Fail("unit", "unknown unit '" + unit + "'");
      i.unit = *u;
      i.dimension = DimensionOf(*u);
    }
    i.optional = in.OptBool("optional").value_or(false);
    in.Finish();
    s.inputs.push_back(i);
  }
  s.preconditions = ReadUses(root, "preconditions", s.inputs);
  s.postconditions = ReadUses(root, "postconditions", s.inputs);
  if (s.postconditions.empty()) root.Fail("postconditions", "a skill must say what it achieves");
  s.completion = States(root, "completion");
  s.failure = States(root, "failure");
  for (const std::string& c : s.completion) {
    if (std::find(s.failure.begin(), s.failure.end(), c) != s.failure.end()) {
      root.Fail("failure", "state '" + c + "' is both a completion and a failure");
    }
  }
  s.deadline_s = root.PositiveQuantity("deadline", Dimension::kTime);
  if (!root.IsNull("fallback")) s.fallback = root.String("fallback");
  s.caller = root.String("caller");
  if (s.caller != "precondition_gate")
    root.Fail("caller", "only the precondition_gate may call skills, found '" + s.caller + "'");
  s.makes_contact = root.Bool("contact");
  root.Finish();
  return s;
}

SkillLibrary LoadSkillLibrary(const std::string& dir) {
  if (!fs::is_directory(dir)) throw Error(dir + ": no skill library directory");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(dir + ": no skill files (*.yaml)");
  SkillLibrary lib;
  lib.dir = dir;
  std::string all;
  for (const std::string& f : files) {
    Skill s = LoadSkill(f);
    if (lib.FindByName(s.name) != nullptr) {
      throw ConfigError(f, 1, "skill", "skill '" + s.name + "' is also defined in " + lib.FindByName(s.name)->file);
    }
    std::ifstream in(f, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    all += fs::path(f).filename().string() + "\n" + bytes.str() + "\n";
    lib.skills.push_back(std::move(s));
  }
  for (const Skill& s : lib.skills) {
    if (!s.fallback.empty() && lib.Find(s.fallback) == nullptr) {
      throw ConfigError(s.file, 1, "fallback", "fallback '" + s.fallback + "' is not an allowlisted name@version");
    }
  }
  lib.sha256 = Sha256Hex(all);
  return lib;
}

std::string DefaultSkillDir() {
  return SourceRoot() + "/skills";
}

}  // namespace groundcell::skills
