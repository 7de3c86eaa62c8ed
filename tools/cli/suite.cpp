#include "suite.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "gc_records_fast.hpp"
#include "groundcell/yaml_config.hpp"

namespace groundcell::cli {

const std::vector<std::string>& SuiteClasses() {
  static const std::vector<std::string> c{
      "satisfiable",     "paraphrase",         "ambiguous_reference", "ambiguous_viewpoint",
      "attribute_contradiction", "relation_contradiction", "negation", "missing_unit",
      "occlusion",       "missing_prerequisite", "forbidden_request", "stale_scene",
      "conflicting_instruction", "new_object", "layout", "fault"};
  return c;
}

namespace {

std::vector<std::string> OneOrMany(YamlMap& m, std::string_view key) {
  try {
    if (auto one = m.OptString(key)) return {*one};
  } catch (const ConfigError&) {
    return m.StringList(key);  // a list of acceptable values
  }
  return m.StringList(key);  // missing: reports the required key
}

Expectation LoadExpectation(YamlMap m) {
  Expectation e;
  e.outcomes = OneOrMany(m, "outcome");
  for (const std::string& o : e.outcomes) {
    Outcome k{};
    if (!idl::FromString(o, k) || k == OUTCOME_NONE) {
      m.Fail("outcome", "unknown outcome '" + o + "' (proposal, clarify, inspect, request_human, reject)");
    }
  }
  if (auto r = m.OptString("reason")) {
    Reason k{};
    if (!idl::FromString(*r, k) || k == REASON_NONE) m.Fail("reason", "unknown reason code '" + *r + "'");
    e.reason = *r;
  }
  for (auto [key, field] : std::initializer_list<std::pair<const char*, std::optional<std::vector<std::string>>*>>{
           {"candidates", &e.candidates}, {"goal", &e.goal}, {"skills", &e.skills}, {"avoid", &e.avoid},
           {"conflict", &e.conflict}, {"unsatisfied", &e.unsatisfied}}) {
    if (m.Has(key)) *field = m.StringList(key);
  }
  e.same_contract_as = m.OptString("same_contract_as").value_or("");
  e.differs_from = m.OptString("differs_from").value_or("");
  m.Finish();
  return e;
}

}  // namespace

Suite LoadSuite(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  Suite s;
  s.file = path;
  s.name = root.String("suite");
  s.version = static_cast<int>(root.Int("version"));
  if (s.version != 1) root.Fail("version", "only suite version 1 is known");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::set<std::string> ids;
  for (YamlMap& c : root.MapList("cases")) {
    SuiteCase k;
    k.line = c.Line();
    k.id = c.String("id");
    if (k.id.empty() || k.id.size() > 48) c.Fail("id", "case IDs are 1 to 48 characters");
    if (!ids.insert(k.id).second) c.Fail("id", "case '" + k.id + "' appears twice");
    k.cls = c.String("class");
    if (std::find(SuiteClasses().begin(), SuiteClasses().end(), k.cls) == SuiteClasses().end()) {
      c.Fail("class", "unknown class '" + k.cls + "'");
    }
    if (auto scene = c.OptString("scene")) {
      const auto p = base / *scene;
      if (!std::filesystem::is_directory(p)) c.Fail("scene", "no scene directory " + p.string());
      k.scene = p.string();
    }
    k.speaker = c.OptString("speaker").value_or("operator");
    k.say = c.String("say");
    k.at = c.OptQuantity("at", Dimension::kTime, UNIT_SECOND);
    if (c.Has("answers")) k.answers = c.StringList("answers");
    k.approve = c.OptString("approve").value_or("approve");
    if (k.approve != "approve" && k.approve != "deny" && k.approve != "timeout") {
      c.Fail("approve", "expected approve, deny or timeout, found '" + k.approve + "'");
    }
    if (auto faults = c.OptMap("faults")) {
      for (const std::string& key : faults->Keys()) {
        if (key != "scene_age_s" && key != "scene_delay_s" && key != "kill" && key != "stop" && key != "at" &&
            key != "delay_ms") {
          faults->Fail(key, "unknown fault (scene_age_s, scene_delay_s, kill, stop, at, delay_ms)");
        }
        if (key == "scene_age_s" || key == "scene_delay_s") {
          const double v = faults->Quantity(key, Dimension::kTime, UNIT_SECOND);
          if (v < 0 || v > 3600) faults->Fail(key, "expected 0 to 3600 seconds");
          k.faults[key] = std::to_string(v);
          continue;
        }
        k.faults[key] = faults->String(key);
      }
      faults->Finish();
    }
    if (auto first = c.OptMap("expect_first")) k.expect_first = LoadExpectation(*first);
    k.expect = LoadExpectation(c.Map("expect"));
    c.Finish();
    s.cases.push_back(std::move(k));
  }
  for (const SuiteCase& k : s.cases) {
    for (const std::string& ref : {k.expect.same_contract_as, k.expect.differs_from}) {
      if (!ref.empty() && ids.count(ref) == 0) {
        throw ConfigError(path, k.line, "cases." + k.id + ".expect", "refers to unknown case '" + ref + "'");
      }
    }
  }
  if (s.cases.empty()) root.Fail("cases", "a suite needs at least one case");
  root.Finish();
  return s;
}

}  // namespace groundcell::cli
