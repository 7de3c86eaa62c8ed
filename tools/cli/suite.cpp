#include "suite.hpp"

#include <algorithm>
#include <cctype>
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
      "conflicting_instruction", "new_object", "layout", "touching_parts", "fault", "approval",
      "unsupported_request", "misspelt_word"};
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
  if (auto x = m.OptString("execution")) {
    if (*x != "executed" && *x != "failed" && *x != "refused") {
      m.Fail("execution", "expected executed, failed or refused, found '" + *x + "'");
    }
    e.execution = *x;
  }
  if (auto x = m.OptString("evaluation")) {
    if (*x != "pass" && *x != "fail") m.Fail("evaluation", "expected pass or fail, found '" + *x + "'");
    e.evaluation = *x;
  }
  e.same_contract_as = m.OptString("same_contract_as").value_or("");
  e.differs_from = m.OptString("differs_from").value_or("");
  m.Finish();
  return e;
}

/** The topics a fault may be triggered on: every pipeline record of a case. */
const std::vector<std::string>& FaultTopics() {
  static const std::vector<std::string> t{"gc/candidate", "gc/intent",    "gc/grounded",
                                          "gc/fresh",     "gc/proposal", "gc/projected"};
  return t;
}

/** The `faults:` map of a case: scene faults into `k`, the mesh fault (at most one) returned. */
std::optional<CaseFault> LoadFaults(YamlMap f, SuiteCase* k) {
  k->scene_age_s = f.OptQuantity("scene_age_s", Dimension::kTime, UNIT_SECOND).value_or(0.0);
  k->scene_delay_s = f.OptQuantity("scene_delay_s", Dimension::kTime, UNIT_SECOND).value_or(0.0);
  if (k->scene_age_s < 0 || k->scene_age_s > 3600) f.Fail("scene_age_s", "expected 0 to 3600 seconds");
  if (k->scene_delay_s < 0 || k->scene_delay_s > 3600) f.Fail("scene_delay_s", "expected 0 to 3600 seconds");
  for (const auto& [key, field] : {std::pair<const char*, uint32_t*>{"exec_fail", &k->execution_fault.fail_step},
                                    std::pair<const char*, uint32_t*>{"exec_overrun", &k->execution_fault.overrun_step}}) {
    if (!f.Has(key)) continue;
    const double step = f.Number(key);
    if (step < 1 || step > 8 || step != static_cast<double>(static_cast<int>(step))) {
      f.Fail(key, "expected the step (1 to 8) of the chain whose skill fails");
    }
    *field = static_cast<uint32_t>(step);
  }
  std::vector<std::string> kinds;
  for (const char* kind : {"kill", "stop", "delay_ms", "drop"}) {
    if (f.Has(kind)) kinds.push_back(kind);
  }
  if (kinds.size() > 1) f.Fail(kinds[1], "one fault per case: this case already has '" + kinds[0] + "'");
  CaseFault fault;
  fault.line = f.Line();
  auto service_name = [&](const std::string& key) {
    const std::string name = f.String(key);
    const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (!ok) f.Fail(key, "expected a service name of the deployment, found '" + name + "'");
    return name;
  };
  if (kinds.empty()) {
    for (const char* key : {"at", "on", "for", "service"}) {
      if (f.Has(key)) f.Fail(key, "no fault to time: expected kill, stop, delay_ms or drop");
    }
    f.Finish();
    return std::nullopt;
  }
  fault.kind = kinds[0] == "delay_ms" ? "delay" : kinds[0];
  if (fault.kind == "kill" || fault.kind == "stop") fault.service = service_name(fault.kind);
  if (fault.kind == "stop") {
    fault.for_s = f.PositiveQuantity("for", Dimension::kTime, UNIT_SECOND);
    if (fault.for_s > 60) f.Fail("for", "expected at most 60 s");
  } else if (f.Has("for")) {
    f.Fail("for", "only a stop has a duration");
  }
  if (fault.kind == "delay") {
    const double ms = f.Number("delay_ms");
    if (ms < 1 || ms > 60000 || ms != static_cast<double>(static_cast<int64_t>(ms))) {
      f.Fail("delay_ms", "expected a whole number of milliseconds from 1 to 60000");
    }
    fault.delay_ms = static_cast<int64_t>(ms);
    fault.service = service_name("service");
  } else if (f.Has("service")) {
    f.Fail("service", "'service' names the service of a delay_ms; kill and stop name theirs");
  }
  if (fault.kind == "drop") {
    fault.drop = f.Number("drop");
    if (fault.drop <= 0 || fault.drop >= 1) f.Fail("drop", "expected a loss rate between 0 and 1 (exclusive)");
    for (const char* key : {"at", "on"}) {
      if (f.Has(key)) f.Fail(key, "a drop lasts the whole case; it is not timed");
    }
  }
  if (f.Has("at") && f.Has("on")) f.Fail("on", "a fault is timed by 'at' or by 'on', not both");
  if (auto at = f.OptQuantity("at", Dimension::kTime, UNIT_SECOND)) {
    if (*at < -30 || *at > 30) f.Fail("at", "expected -30 to 30 seconds from the instruction");
    fault.at_s = *at;
  }
  if (auto on = f.OptString("on")) {
    if (std::find(FaultTopics().begin(), FaultTopics().end(), *on) == FaultTopics().end()) {
      std::string list;
      for (const auto& t : FaultTopics()) list += (list.empty() ? "" : ", ") + t;
      f.Fail("on", "expected a pipeline topic (" + list + "), found '" + *on + "'");
    }
    fault.on_record = *on;
  }
  f.Finish();
  return fault;
}

/**
 * A case's `approve:`: the scripted console's decision as one word, or a map with the decision,
 * how long the review takes (`after`), a scene observed again during it (`scene`), who decides
 * (`approver`) and a deny's reason (`reason`, from the consoles' closed list).
 */
console::ScriptedApproval LoadApproval(YamlMap& c, const std::filesystem::path& base) {
  static const std::set<std::string> kDecisions{"approve", "deny", "timeout", "wrong_hash", "late"};
  console::ScriptedApproval a;
  auto check = [&](YamlMap& m, std::string_view key, const std::string& d) {
    if (kDecisions.count(d) == 0) {
      m.Fail(key, "expected approve, deny, timeout, wrong_hash or late, found '" + d + "'");
    }
  };
  std::optional<std::string> word;
  try {
    word = c.OptString("approve");
  } catch (const ConfigError&) {
    word.reset();  // not a word: a map
  }
  if (word) {
    check(c, "approve", *word);
    a.decision = *word;
    return a;
  }
  YamlMap m = c.Map("approve");
  a.decision = m.String("decision");
  check(m, "decision", a.decision);
  a.after_s = m.OptQuantity("after", Dimension::kTime).value_or(0.0);
  if (a.after_s < 0 || a.after_s > 600) m.Fail("after", "expected 0 to 600 seconds of review");
  if (auto scene = m.OptString("scene")) {
    const auto p = base / *scene;
    if (!std::filesystem::is_directory(p)) m.Fail("scene", "no scene directory " + p.string());
    a.scene = p.string();
  }
  a.approver = m.OptString("approver").value_or("");
  if (a.approver.size() > 32) m.Fail("approver", "approver names are 1 to 32 characters");
  if (auto reason = m.OptString("reason")) {
    const auto& list = console::DenyReasons();
    if (a.decision != "deny") m.Fail("reason", "only a deny has a reason");
    if (std::find(list.begin(), list.end(), *reason) == list.end()) {
      std::string names;
      for (const auto& r : list) names += (names.empty() ? "" : ", ") + r;
      m.Fail("reason", "expected one of " + names + ", found '" + *reason + "'");
    }
    a.deny_reason = *reason;
  }
  if ((a.decision == "timeout" || a.decision == "late") && (m.Has("after") || m.Has("scene"))) {
    m.Fail(m.Has("after") ? "after" : "scene", "a " + a.decision + " decides at the timeout; it has no review time");
  }
  m.Finish();
  return a;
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
    if (auto phenomenon = c.OptString("phenomenon")) {
      const bool word = !phenomenon->empty() && phenomenon->size() <= 40 &&
                        std::all_of(phenomenon->begin(), phenomenon->end(), [](char ch) {
                          return std::islower(static_cast<unsigned char>(ch)) || std::isdigit(static_cast<unsigned char>(ch)) || ch == '_';
                        });
      if (!word) c.Fail("phenomenon", "expected a name of lower-case letters, digits and '_' (1 to 40), found '" + *phenomenon + "'");
      k.phenomenon = *phenomenon;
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
    if (c.Has("approve")) k.approve = LoadApproval(c, base);
    if (auto faults = c.OptMap("faults")) k.fault = LoadFaults(*faults, &k);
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
