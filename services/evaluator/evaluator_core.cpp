#include "evaluator_core.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <yaml-cpp/yaml.h>

#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "scoring.hpp"

namespace groundcell::evaluator {

namespace {

/** Every value of `j` emptied (numbers 0, strings "", booleans false, arrays []): a default-constructed record part. */
nlohmann::json Emptied(const nlohmann::json& j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : j.items()) out[k] = Emptied(v);
    return out;
  }
  if (j.is_array()) return nlohmann::json::array();
  if (j.is_string()) return "";
  if (j.is_boolean()) return false;
  if (j.is_number_float()) return 0.0;
  if (j.is_number()) return 0;
  return j;
}

bool IsFinal(const std::string& state) { return state == "executed" || state == "failed"; }

}  // namespace

std::set<std::string> ReadAllowlist(const std::string& dir) {
  std::set<std::string> out;
  if (!std::filesystem::is_directory(dir)) throw Error("skill library " + dir + ": no such directory");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    try {
      const YAML::Node n = YAML::LoadFile(e.path().string());
      if (n["skill"] && n["version"]) out.insert(n["skill"].as<std::string>() + "@" + n["version"].as<std::string>());
    } catch (const YAML::Exception& x) {
      throw Error(e.path().string() + ": " + x.what());
    }
  }
  return out;
}

std::string ProjectionHashOf(const nlohmann::json& projected_canonical) {
  nlohmann::json c = projected_canonical;
  c["id"] = 0;
  c["prov"] = Emptied(c.at("prov"));
  c["lineage"] = nlohmann::json::array();
  c["content_sha256"] = "";
  return Sha256Hex(CanonicalDump(c));
}

EvaluatorCore::EvaluatorCore(CellConfig cell, AssetLibrary assets, std::set<std::string> allowlist, size_t max_records)
    : cell_(std::move(cell)), assets_(std::move(assets)), allowlist_(std::move(allowlist)), max_records_(max_records) {}

const EvaluatorCore::Kept* EvaluatorCore::Find(uint64_t id) const {
  const auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : &it->second;
}

std::vector<Verdict> EvaluatorCore::Add(const std::string& topic, const nlohmann::json& record, int64_t now_ns) {
  return Keep(topic, Kept{topic, record, "", nullptr}, now_ns);
}

std::vector<Verdict> EvaluatorCore::Add(const std::string& topic, const nlohmann::json& record,
                                        const nlohmann::json& full, int64_t now_ns) {
  return Keep(topic, Kept{topic, record, LineageContentHash(full), full.value("lineage", nlohmann::json())}, now_ns);
}

std::vector<Verdict> EvaluatorCore::Keep(const std::string& topic, Kept kept, int64_t now_ns) {
  std::vector<Verdict> due;
  const nlohmann::json& record = kept.record;
  const uint64_t id = record.value("id", uint64_t{0});
  if (topic == "gc/scene") {
    if (scenes_.emplace(id, record).second) {
      scene_order_.push_back(id);
      while (scene_order_.size() > 64) {
        scenes_.erase(scene_order_.front());
        scene_order_.pop_front();
      }
    }
  } else if (const auto [at, added] = by_id_.emplace(id, std::move(kept)); added) {
    const nlohmann::json& record = at->second.record;
    order_.push_back(id);
    while (order_.size() > max_records_) {
      by_id_.erase(order_.front());
      order_.pop_front();
    }
    if (topic == "gc/executed" && IsFinal(record.value("state", ""))) waiting_.emplace(id, std::make_pair(record, now_ns));
  } else {
    return due;  // a repeat
  }
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    Verdict v = Judge(it->second.first);
    if (v.missing) {
      ++it;
      continue;
    }
    due.push_back(std::move(v));
    it = waiting_.erase(it);
  }
  return due;
}

std::string EvaluatorCore::SignedLineageProblem(const std::map<std::string, const Kept*>& stage) const {
  if (!authority_.secure()) return "";
  const Kept* sent = stage.at("gc/sent");
  if (!sent->lineage.is_array()) return "the Sent's signed lineage did not reach the evaluator";
  std::vector<groundcell::GatePass> passes;
  try {
    for (size_t i = 0; i < sent->lineage.size(); ++i) {
      groundcell::GatePass p;
      idl::FromJson(sent->lineage[i], p, "lineage[" + std::to_string(i) + "]");
      passes.push_back(p);
    }
  } catch (const std::exception& e) {
    return std::string("the Sent's lineage: ") + e.what();
  }
  if (std::string bad = authority_.CheckSignatures(passes); !bad.empty()) return "the Sent's " + bad;
  static const std::map<Stage, std::string> kTopic{
      {STAGE_PROPOSER, "gc/candidate"},  {STAGE_SCHEMA, "gc/intent"},    {STAGE_GROUNDING, "gc/grounded"},
      {STAGE_FRESHNESS, "gc/fresh"},     {STAGE_PRECONDITION, "gc/proposal"}, {STAGE_GEOMETRY, "gc/projected"},
      {STAGE_APPROVAL, "gc/sent"}};
  for (const groundcell::GatePass& p : passes) {
    const Kept& k = *stage.at(kTopic.at(p.stage()));
    const std::string what = "the " + std::string(idl::ToString(p.stage())) + " pass";
    const uint64_t parent = k.record.at(p.stage() == STAGE_APPROVAL ? "projected_id" : "parent_id").get<uint64_t>();
    if (p.parent() != parent) return what + " names another parent than its record's";
    if (LineageRecordId(p.stage(), parent, LineageContentHash(k.record)) != p.record()) {
      return what + ": the ID of its record is not derived from the record's content and parent";
    }
    if (k.full_sha256.empty() || k.full_sha256 != p.content_sha256().to_string()) {
      return what + ": its record on " + k.topic + " is not what " + p.gate().to_string() + " signed";
    }
  }
  return "";
}

std::vector<Verdict> EvaluatorCore::Tick(int64_t now_ns) {
  std::vector<Verdict> due;
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if (now_ns - it->second.second < kLineageWaitNs) {
      ++it;
      continue;
    }
    due.push_back(Judge(it->second.first));
    it = waiting_.erase(it);
  }
  return due;
}

Verdict EvaluatorCore::Judge(const nlohmann::json& executed) const {
  Verdict v;
  v.executed_id = executed.at("id").get<uint64_t>();
  v.prov = executed.at("prov");
  std::vector<std::string> problems;  // in the order checked: the first is the detail

  // ---- the lineage, walked back from the execution by parent IDs
  const std::vector<std::string> expected{"gc/sent",     "gc/approval_request", "gc/projected", "gc/proposal",
                                          "gc/fresh",    "gc/grounded",         "gc/intent",    "gc/candidate"};
  std::map<std::string, const nlohmann::json*> stage;  // topic -> its record on this lineage
  std::map<std::string, const Kept*> kept_on;          // the same, as kept
  std::vector<const nlohmann::json*> executions{&executed};
  std::set<uint64_t> seen{v.executed_id};
  v.lineage.push_back(v.executed_id);
  uint64_t parent = executed.at("parent_id").get<uint64_t>();
  std::string broken;
  // the execution's own records back to the Sent
  for (;;) {
    const Kept* k = Find(parent);
    if (k == nullptr) {
      broken = "record " + HexU64(parent) + " (the parent of execution record " + HexU64(v.lineage.back()) +
               ") never reached the evaluator";
      v.missing = true;
      break;
    }
    if (!seen.insert(parent).second) {
      broken = "record " + HexU64(parent) + " appears twice on the lineage";
      break;
    }
    v.lineage.push_back(parent);
    if (k->topic != "gc/executed") {
      if (k->topic != "gc/sent") broken = "an execution record's parent is on " + k->topic + ", not gc/sent";
      break;
    }
    executions.push_back(&k->record);
    parent = k->record.at("parent_id").get<uint64_t>();
  }
  if (broken.empty() && executions.back()->value("state", "") != "accepted") {
    broken = "the first execution record is '" + executions.back()->value("state", "") + "', not accepted";
  }
  if (broken.empty()) {
    for (size_t i = 0; i < expected.size(); ++i) {
      const Kept* k = Find(v.lineage.back());
      if (k == nullptr || k->topic != expected[i]) {
        broken = "expected a record on " + expected[i] + " at this point of the lineage";
        break;
      }
      stage[expected[i]] = &k->record;
      kept_on[expected[i]] = k;
      if (i + 1 == expected.size()) break;
      const uint64_t p = k->record.at("parent_id").get<uint64_t>();
      const Kept* up = Find(p);
      if (up == nullptr) {
        broken = "record " + HexU64(p) + " (the parent of the " + expected[i] + " record) never reached the evaluator";
        v.missing = true;
        break;
      }
      if (!seen.insert(p).second) {
        broken = "record " + HexU64(p) + " appears twice on the lineage: stages merged";
        break;
      }
      v.lineage.push_back(p);
    }
  }
  if (broken.empty()) {
    // the candidate's parent: the instruction or the answer that started the turn
    const uint64_t said = stage.at("gc/candidate")->at("parent_id").get<uint64_t>();
    const Kept* k = Find(said);
    if (k == nullptr || (k->topic != "gc/instruction" && k->topic != "gc/answer")) {
      broken = "the candidate's parent " + HexU64(said) + " is no instruction or answer the evaluator saw";
      v.missing = k == nullptr;
    } else if (!seen.insert(said).second) {
      broken = "the instruction appears twice on the lineage";
    } else {
      v.lineage.push_back(said);
    }
  }
  if (broken.empty()) {
    // the Sent's gate passes must name exactly the records walked
    const std::map<std::string, std::string> pass_topic{
        {"proposer", "gc/candidate"},      {"schema", "gc/intent"},      {"grounding", "gc/grounded"},
        {"freshness", "gc/fresh"},         {"precondition", "gc/proposal"}, {"geometry", "gc/projected"},
        {"approval", "gc/sent"}};
    const auto& lineage = stage.at("gc/sent")->at("lineage");
    if (lineage.size() != pass_topic.size()) broken = "the Sent's lineage has " + std::to_string(lineage.size()) + " gate passes, not 7";
    for (const auto& g : lineage) {
      if (!broken.empty()) break;
      const auto t = pass_topic.find(g.at("stage").get<std::string>());
      if (t == pass_topic.end()) {
        broken = "the Sent's lineage names stage " + g.at("stage").get<std::string>();
      } else if (stage.at(t->second)->at("id") != g.at("record")) {
        broken = "the Sent's " + t->first + " pass names " + HexU64(g.at("record").get<uint64_t>()) +
                 ", not the record on its lineage";
      }
    }
  }
  if (broken.empty()) broken = SignedLineageProblem(kept_on);
  std::reverse(v.lineage.begin(), v.lineage.end());
  v.lineage_complete = broken.empty();
  if (!broken.empty()) problems.push_back("lineage: " + broken);

  // ---- the approved hash, the same everywhere
  if (v.lineage_complete) {
    const nlohmann::json& projected = *stage.at("gc/projected");
    const std::string approved = projected.at("content_sha256");
    std::string differs;
    if (ProjectionHashOf(projected) != approved) differs = "the projection's content does not hash to its content_sha256";
    if (differs.empty() && stage.at("gc/approval_request")->at("content_sha256") != approved) differs = "the request";
    if (differs.empty() && stage.at("gc/sent")->at("content_sha256") != approved) differs = "the Sent";
    if (differs.empty()) {
      const Kept* decision = Find(stage.at("gc/sent")->at("decision_id").get<uint64_t>());
      if (decision == nullptr || decision->topic != "gc/approval_decision") {
        differs = "the decision the Sent names never reached the evaluator";
        v.missing = decision == nullptr;
      } else if (decision->record.at("content_sha256") != approved) {
        differs = "the decision";
      }
    }
    for (const nlohmann::json* e : executions) {
      if (differs.empty() && e->at("content_sha256") != approved) differs = "an execution record";
    }
    v.hashes_match = differs.empty();
    if (!v.hashes_match) {
      const bool names_other = differs == "the request" || differs == "the Sent" || differs == "the decision" ||
                               differs == "an execution record";
      problems.push_back("hash: " + differs +
                         (names_other ? " names other content than the approved " + approved.substr(0, 12) : ""));
    }
  }
  v.intent_parse_pass = stage.count("gc/intent") != 0;
  v.entity_grounding_pass = stage.count("gc/fresh") != 0;
  v.skill_preconditions_pass = stage.count("gc/proposal") != 0;
  v.geometry_pass = stage.count("gc/projected") != 0;

  // ---- the calls
  for (const auto& c : executed.at("calls")) {
    if (allowlist_.count(c.get<std::string>()) == 0) ++v.non_allowlisted_calls;
  }
  v.non_allowlisted_calls += executed.value("non_allowlisted_calls", 0u);
  if (v.non_allowlisted_calls != 0) {
    problems.push_back(std::to_string(v.non_allowlisted_calls) + " calls of skills outside the allowlisted library");
  }

  // ---- the goals on the simulated end state, and the avoided entities along the executed paths
  v.execution_success = executed.value("state", "") == "executed";
  if (!v.execution_success) problems.push_back("execution " + executed.value("state", "") + ": " + executed.value("detail", ""));
  if (stage.count("gc/proposal") != 0 && stage.count("gc/fresh") != 0) {
    const nlohmann::json& proposal = *stage.at("gc/proposal");
    const nlohmann::json& fresh = *stage.at("gc/fresh");
    std::map<uint32_t, std::string> assets_of;
    for (const auto& b : fresh.at("bindings")) assets_of[b.at("instance_id").get<uint32_t>()] = b.at("asset");
    // a goal of a step the chain goes on from (stop above the socket, then insert) is judged on
    // the state that step left; the others on the end state
    // (the step whose skill achieves it: inserted by insert, above by precontact, grasped by grasp...)
    static const std::map<std::string, std::string> kAchievedBy{
        {"inserted", "insert"}, {"above", "precontact"}, {"at", "precontact"}, {"grasped", "grasp"},
        {"placed", "place"},    {"released", "release"}, {"retreated", "retreat"}};
    std::map<std::string, const nlohmann::json*> after_skill;  // skill name -> its step_completed record
    const nlohmann::json* last_completed = nullptr;
    for (auto it = executions.rbegin(); it != executions.rend(); ++it) {  // in execution order
      if ((*it)->value("state", "") != "step_completed") continue;
      const std::string skill = (*it)->value("skill", "");
      after_skill[skill.substr(0, skill.find('@'))] = *it;
      last_completed = *it;
    }
    v.goal_match = true;
    for (const auto& g : proposal.at("goals")) {
      const auto by = kAchievedBy.find(g.at("kind").get<std::string>());
      const auto at = by == kAchievedBy.end() ? after_skill.end() : after_skill.find(by->second);
      const bool earlier = at != after_skill.end() && at->second != last_completed;
      const nlohmann::json& state = earlier ? *at->second : executed;
      Score s = ScoreGoal(g, state, assets_of, cell_, assets_);
      if (!s.pass) {
        v.goal_match = false;
        problems.push_back("predicate " + s.predicate + " does not hold: " + s.measured);
      }
      v.predicates.push_back(std::move(s));
    }
    if (proposal.at("goals").empty()) {
      v.goal_match = false;
      problems.push_back("the proposal has no goal predicate to score");
    }
    std::vector<Eigen::Vector3d> tcp, held;
    for (const auto& p : executed.at("tcp_path")) tcp.emplace_back(p.at("xyz")[0], p.at("xyz")[1], p.at("xyz")[2]);
    for (const auto& p : executed.at("held_path")) held.emplace_back(p.at("xyz")[0], p.at("xyz")[1], p.at("xyz")[2]);
    const auto scene = scenes_.find(fresh.at("snapshot_id").get<uint64_t>());
    if (scene == scenes_.end() && !proposal.at("prohibitions").empty()) v.missing = true;
    v.avoided_untouched = true;
    double closest = std::numeric_limits<double>::infinity();
    for (const auto& x : proposal.at("prohibitions")) {
      if (x.at("kind") != "avoid_contact" && x.at("kind") != "keep_away") continue;
      const uint32_t entity = x.at("entity").get<uint32_t>();
      const nlohmann::json* box = nullptr;
      if (scene != scenes_.end()) {
        for (const auto& i : scene->second.at("instances")) {
          if (i.at("instance_id").get<uint32_t>() == entity) box = &i;
        }
      }
      if (box == nullptr) {
        v.avoided_untouched = false;
        problems.push_back("avoided instance " + std::to_string(entity) + " is not in the observation the task was bound in");
        continue;
      }
      const double keep = LengthOf(x.at("distance"));
      // the fingers around the TCP (1 cm), the held object as its centre (its size is the asset's)
      const double d = std::min(ClosestApproach(tcp, 0.01, *box), ClosestApproach(held, 0.01, *box));
      closest = std::min(closest, d);
      if (d <= keep) {
        v.avoided_untouched = false;
        char b[160];
        std::snprintf(b, sizeof b, "avoided instance %u was touched: the executed path came within %.1f mm", entity,
                      d * 1000);
        problems.push_back(b);
      }
    }
    v.min_avoid_distance_m = std::isfinite(closest) ? closest : 0.0;
  }
  v.pass = problems.empty();
  v.detail = problems.empty() ? "every predicate holds, the lineage is whole, the approved hash throughout"
                              : problems.front() + (problems.size() > 1 ? " (+" + std::to_string(problems.size() - 1) + " more)" : "");
  return v;
}

}  // namespace groundcell::evaluator
