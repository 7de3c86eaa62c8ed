#include "case_check.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "groundcell/error.hpp"

namespace groundcell::cli {

namespace {

std::vector<std::string> StringsOf(const nlohmann::json& j) {
  std::vector<std::string> out;
  for (const auto& x : j) out.push_back(x.get<std::string>());
  return out;
}

bool SameSet(std::vector<std::string> a, std::vector<std::string> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

}  // namespace

Stage StageOfReason(const std::string& reason) {
  static const std::map<std::string, Stage> m{{"schema_invalid", STAGE_SCHEMA},
                                              {"speaker_unauthorized", STAGE_SCHEMA},
                                              {"unsupported_request", STAGE_SCHEMA},
                                              {"unit_missing", STAGE_SCHEMA},
                                              {"frame_missing", STAGE_SCHEMA},
                                              {"inconsistent_relation", STAGE_SCHEMA},
                                              {"unsat_contract", STAGE_SCHEMA},
                                              {"forbidden_request", STAGE_SCHEMA},
                                              {"object_ambiguous", STAGE_GROUNDING},
                                              {"object_not_found", STAGE_GROUNDING},
                                              {"contradiction", STAGE_GROUNDING},
                                              {"part_unresolved", STAGE_GROUNDING},
                                              {"stale_observation", STAGE_FRESHNESS},
                                              {"goal_unobservable", STAGE_PRECONDITION},
                                              {"occupancy_unknown", STAGE_PRECONDITION},
                                              {"precondition_failed", STAGE_PRECONDITION},
                                              {"precondition_unknown", STAGE_PRECONDITION},
                                              {"skill_not_allowed", STAGE_PRECONDITION},
                                              {"unreachable", STAGE_GEOMETRY},
                                              {"collision", STAGE_GEOMETRY},
                                              {"workspace_violation", STAGE_GEOMETRY},
                                              {"contact_not_approved", STAGE_GEOMETRY},
                                              {"not_authorized", STAGE_APPROVAL},
                                              {"approval_denied", STAGE_APPROVAL},
                                              {"approval_timeout", STAGE_APPROVAL},
                                              {"deadline_missed", STAGE_WATCHDOG},
                                              {"gate_unavailable", STAGE_WATCHDOG}};
  auto it = m.find(reason);
  return it == m.end() ? STAGE_NONE : it->second;
}

Stage NeededStage(const Expectation& e) {
  Stage s = e.reason ? StageOfReason(*e.reason) : STAGE_NONE;
  if (e.execution) s = std::max(s, STAGE_CONTROLLER);
  if (e.evaluation) s = std::max(s, STAGE_EVALUATOR);
  // the watchdog closes turns on any deployed path: its reasons need only the path's first gate
  if (s == STAGE_WATCHDOG) s = STAGE_SCHEMA;
  for (const std::string& o : e.outcomes) {
    if (o == "proposal") s = std::max(s, STAGE_PRECONDITION);
  }
  if (e.goal || e.skills || e.avoid) s = std::max(s, STAGE_PRECONDITION);
  if (e.candidates) s = std::max(s, STAGE_GROUNDING);
  if (s == STAGE_NONE) s = STAGE_SCHEMA;
  return s;
}

std::vector<std::string> Check(const Expectation& e, const TurnResult& r,
                               const std::map<std::string, std::string>& names) {
  std::vector<std::string> why;
  if (std::find(e.outcomes.begin(), e.outcomes.end(), r.outcome) == e.outcomes.end()) {
    std::string want;
    for (const auto& o : e.outcomes) want += (want.empty() ? "" : "|") + o;
    why.push_back("outcome " + r.outcome + ", expected " + want);
  }
  if (e.reason && r.reason != *e.reason) why.push_back("reason " + r.reason + ", expected " + *e.reason);
  const nlohmann::json rec = r.terminal ? r.terminal->record : nlohmann::json();
  if (e.conflict && (!rec.contains("conflict_set") || !SameSet(StringsOf(rec.at("conflict_set")), *e.conflict))) {
    why.push_back("conflict set " + (rec.contains("conflict_set") ? rec.at("conflict_set").dump() : "[]"));
  }
  if (e.candidates) {
    std::vector<std::string> got;
    if (rec.contains("candidates")) {
      for (const auto& c : rec.at("candidates")) {
        const std::string label = c.at("label").get<std::string>();
        const auto it = names.find(label);
        got.push_back(it == names.end() ? label : it->second);
      }
    }
    if (!SameSet(got, *e.candidates)) {
      std::string list;
      for (const auto& g : got) list += (list.empty() ? "" : ", ") + g;
      why.push_back("candidates [" + list + "]");
    }
  }
  if (e.unsatisfied && (!rec.contains("unsatisfied") || !SameSet(StringsOf(rec.at("unsatisfied")), *e.unsatisfied))) {
    why.push_back("unsatisfied " + (rec.contains("unsatisfied") ? rec.at("unsatisfied").dump() : "[]"));
  }
  if (e.execution) {
    // the controller stub's final record of the turn
    std::string got = "none";
    for (const Observed& o : r.records) {
      if (o.topic != "gc/executed") continue;
      const std::string state = o.record.at("state").get<std::string>();
      if (state == "executed" || state == "failed" || state == "refused") got = state;
    }
    if (got != *e.execution) why.push_back("execution " + got + ", expected " + *e.execution);
  }
  if (e.evaluation) {
    std::string got = "none";
    std::string detail;
    for (const Observed& o : r.records) {
      if (o.topic != "gc/evaluation") continue;
      got = o.record.at("pass").get<bool>() ? "pass" : "fail";
      detail = o.record.at("detail").get<std::string>();
    }
    if (got != *e.evaluation) why.push_back("evaluation " + got + ", expected " + *e.evaluation + " (" + detail + ")");
  }
  if (!e.goal && !e.skills && !e.avoid) return why;
  // goal, skills and prohibitions are the precondition gate's proposal (the record a projection points to)
  const nlohmann::json* proposal = nullptr;
  for (const Observed& o : r.records) {
    if (o.topic == "gc/proposal") proposal = &o.record;
  }
  if (proposal == nullptr) {
    why.push_back("no proposal to check goal, skills and prohibitions against");
    return why;
  }
  auto truth = [&](std::string token) {
    const size_t dot = token.find('.');
    const std::string part = dot == std::string::npos ? "" : token.substr(dot);
    token = token.substr(0, dot);
    const auto it = names.find(token);
    return (it == names.end() ? token : it->second) + part;
  };
  if (e.goal) {
    std::vector<std::string> got;
    for (const auto& g : proposal->at("goals")) {
      // "above(inst-3, A, 15 mm)" -> "above(bracket-1, A)": entities by truth id, without the quantity
      const std::string text = g.at("text").get<std::string>();
      const size_t open = text.find('('), close = text.rfind(')');
      std::string out = text.substr(0, open) + "(";
      std::stringstream args(text.substr(open + 1, close - open - 1));
      int n = 0;
      for (std::string a; std::getline(args, a, ',') && n < 2; ++n) {
        a.erase(0, a.find_first_not_of(' '));
        out += (n ? ", " : "") + truth(a);
      }
      got.push_back(out + ")");
    }
    if (!SameSet(got, *e.goal)) why.push_back("goal " + nlohmann::json(got).dump());
  }
  if (e.skills) {
    std::vector<std::string> got;
    for (const auto& c : proposal->at("skills")) got.push_back(c.at("skill").get<std::string>());
    if (got != *e.skills) why.push_back("skills " + nlohmann::json(got).dump());
  }
  if (e.avoid) {
    std::vector<std::string> got;
    std::set<uint64_t> avoided;
    for (const auto& p : proposal->at("prohibitions")) {
      const std::string text = p.at("text").get<std::string>();
      const size_t open = text.find('('), close = text.find(')');
      if (p.at("entity").get<uint64_t>() == 0) continue;  // bound to nothing in the scene
      avoided.insert(p.at("entity").get<uint64_t>());
      got.push_back(truth(text.substr(open + 1, close - open - 1)));
    }
    if (!SameSet(got, *e.avoid)) why.push_back("avoid " + nlohmann::json(got).dump());
    for (const auto& c : proposal->at("skills")) {
      for (const auto& a : c.at("args")) {
        if (avoided.count(a.at("entity").get<uint64_t>()) != 0)
          why.push_back("avoided entity in argument " + a.at("name").get<std::string>() + " of " +
                        c.at("skill").get<std::string>());
      }
    }
  }
  return why;
}

std::vector<render::PerceptionScores> ScoreCase(const CaseResult& cr, std::string* note) {
  std::vector<render::PerceptionScores> frames;
  if (cr.scene == nullptr) return frames;
  if (!cr.scene->loaded.scene.has_truth) {
    *note = "no truth (a recording without objects): not scored";
    return frames;
  }
  for (const groundcell::SceneSnapshot& s : cr.snapshots) {
    if (!s.error().to_string().empty() || s.frame_index() >= cr.scene->frames.frames.size()) continue;
    const ManifestFrame& f = cr.scene->frames.frames[s.frame_index()];
    if (f.truth.empty()) {
      *note = "frame " + std::to_string(f.index) + " has no truth image: not scored";
      return {};
    }
    const cv::Mat truth = cv::imread(f.truth, cv::IMREAD_UNCHANGED);
    cv::Mat labels;
    for (const auto& inst : s.instances()) {
      const std::string ref = inst.mask_ref().to_string();
      labels = cv::imread(ref.substr(0, ref.find('#')), cv::IMREAD_UNCHANGED);
      break;
    }
    if (s.instances().empty()) labels = cv::Mat::zeros(truth.size(), CV_16UC1);
    if (truth.empty() || labels.empty() || labels.size() != truth.size()) {
      *note = "frame " + std::to_string(f.index) + ": truth or label image unreadable: not scored";
      return {};
    }
    try {
      frames.push_back(render::ScorePerception(render::SceneAtTime(cr.scene->loaded.scene, f.at_s),
                                               cr.scene->loaded.cell, cr.scene->loaded.assets, truth, s, labels));
    } catch (const Error& e) {
      *note = std::string("not scored: ") + e.what();
      return {};
    }
  }
  return frames;
}

/** Perceived instance label -> truth object id, from the scorer's matching of every frame. */
std::map<std::string, std::string> TruthNames(const CaseResult& cr) {
  std::map<std::string, std::string> names;
  for (size_t k = 0; k < cr.scores.size() && k < cr.snapshots.size(); ++k) {
    for (const auto& inst : cr.snapshots[k].instances()) {
      const auto it = cr.scores[k].instance_to_truth.find(inst.instance_id());
      if (it != cr.scores[k].instance_to_truth.end()) names[inst.label().to_string()] = it->second;
    }
  }
  return names;
}

}  // namespace groundcell::cli
