#include "groundcell/deadlines.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "gc_records_enums.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/error.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/topics.hpp"

namespace groundcell {

namespace {

int64_t Ns(double s) { return static_cast<int64_t>(s * 1e9); }

const std::vector<std::pair<Stage, std::string>>& PathServices() {
  static const std::vector<std::pair<Stage, std::string>> s{
      {STAGE_PROPOSER, "language_proposer"},   {STAGE_SCHEMA, "schema_gate"},
      {STAGE_GROUNDING, "grounding_gate"},     {STAGE_FRESHNESS, "freshness_gate"},
      {STAGE_PRECONDITION, "precondition_gate"}, {STAGE_GEOMETRY, "geometry_gate"},
      {STAGE_APPROVAL, "approval_gate"},       {STAGE_CONTROLLER, "controller_stub"},
      {STAGE_EVALUATOR, "evaluator"}};
  return s;
}

}  // namespace

void StartTurn(groundcell::Provenance& prov, uint64_t turn_id, const Budgets& budgets, int64_t now_wall_ns) {
  prov.turn_id(turn_id);
  prov.deadline_wall_ns(now_wall_ns + Ns(budgets.end_to_end_s));
  prov.expires_wall_ns(std::min(prov.deadline_wall_ns(), now_wall_ns + Ns(budgets.Of(STAGE_PROPOSER))));
}

int64_t TurnDeadline(const groundcell::Provenance& said, const Budgets& budgets, int64_t now_wall_ns) {
  const int64_t from = said.published_wall_ns() > 0 ? said.published_wall_ns() : now_wall_ns;
  const int64_t own = from + Ns(budgets.end_to_end_s);
  return said.deadline_wall_ns() > 0 ? std::min(own, said.deadline_wall_ns()) : own;
}

groundcell::Provenance ChildProvenance(const std::string& publisher, const groundcell::Provenance& in,
                                       const groundcell::VersionTuple& versions, double use_time_s,
                                       double next_budget_s, int64_t now_wall_ns) {
  groundcell::Provenance p =
      MakeProvenance(publisher, in.root_id(), in.dialogue().to_string(), versions, use_time_s);
  p.published_wall_ns(now_wall_ns);
  p.turn_id(in.turn_id());
  p.deadline_wall_ns(in.deadline_wall_ns());
  if (next_budget_s > 0) {
    const int64_t own = now_wall_ns + Ns(next_budget_s);
    p.expires_wall_ns(in.deadline_wall_ns() > 0 ? std::min(own, in.deadline_wall_ns()) : own);
  }
  return p;
}

std::string ExpiredDetail(const groundcell::Provenance& p, int64_t now_wall_ns) {
  char b[160];
  const double late_ms = static_cast<double>(now_wall_ns - p.expires_wall_ns()) / 1e6;
  const double held_ms = static_cast<double>(p.expires_wall_ns() - p.published_wall_ns()) / 1e6;
  std::snprintf(b, sizeof b, "expired %.1f ms ago (%.0f ms after %s published it)", late_ms, held_ms,
                p.publisher().c_str());
  return b;
}

std::string EvidencePastWallLimit(const std::vector<groundcell::EvidenceLink>& evidence, const CellConfig& cell,
                                  int64_t now_wall_ns) {
  for (const groundcell::EvidenceLink& e : evidence) {
    if (e.observed_wall_ns() <= 0 || e.kind() == EVIDENCE_KIND_CALIBRATION) continue;
    const auto limit = cell.freshness_s.find(e.kind());
    if (limit == cell.freshness_s.end()) continue;
    const double age_s = static_cast<double>(now_wall_ns - e.observed_wall_ns()) / 1e9;
    if (age_s <= limit->second) continue;
    char b[200];
    std::snprintf(b, sizeof b, " was observed %.3f s ago on the wall clock, past the %s limit of %.3f s", age_s,
                  std::string(idl::ToString(e.kind())).c_str(), limit->second);
    return std::string(idl::ToString(e.kind())) + (e.entity() != 0 ? " " + std::to_string(e.entity()) : "") + " (" +
           e.field().to_string() + ")" + b;
  }
  return "";
}

groundcell::GateVerdict MakeDeadlineVerdict(const std::string& publisher, Stage stage, uint64_t parent_id,
                                            const groundcell::Provenance& in,
                                            const std::vector<groundcell::GatePass>& lineage, Reason reason,
                                            const std::string& detail, int64_t now_wall_ns) {
  GC_DEMAND(reason == REASON_DEADLINE_MISSED || reason == REASON_GATE_UNAVAILABLE);
  groundcell::GateVerdict v;
  v.parent_id(parent_id);
  v.prov(ChildProvenance(publisher, in, in.versions(), in.use_time_s(), 0, now_wall_ns));
  v.lineage(lineage);
  v.stage(stage);
  v.outcome(OUTCOME_REJECT);
  v.reason(reason);
  v.detail(Bounded(detail, 512));
  v.id(DeriveRecordId("turn-closed", in.turn_id() != 0 ? in.turn_id() : parent_id, "deadline"));
  v.dialogue_state(MakeDialogueState(in.dialogue().to_string(), OUTCOME_REJECT, QUESTION_KIND_NONE, "", 0, 0));
  return v;
}

Stage ConsumerOf(std::string_view topic) {
  if (topic == "gc/instruction" || topic == "gc/answer") return STAGE_PROPOSER;
  if (topic == "gc/candidate") return STAGE_SCHEMA;
  if (topic == "gc/intent") return STAGE_GROUNDING;
  if (topic == "gc/grounded") return STAGE_FRESHNESS;
  if (topic == "gc/fresh") return STAGE_PRECONDITION;
  if (topic == "gc/proposal") return STAGE_GEOMETRY;
  if (topic == "gc/projected" || topic == "gc/approval_request") return STAGE_APPROVAL;
  if (topic == "gc/sent") return STAGE_CONTROLLER;
  if (topic == "gc/executed") return STAGE_EVALUATOR;
  return STAGE_NONE;
}

int PathPosition(std::string_view topic) {
  static const std::vector<std::string_view> order{
      "gc/instruction", "gc/candidate", "gc/intent", "gc/grounded", "gc/fresh",      "gc/proposal",
      "gc/projected",   "gc/approval_request",      "gc/sent",     "gc/executed", "gc/evaluation"};
  if (topic == "gc/answer") return 0;
  for (size_t i = 0; i < order.size(); ++i) {
    if (order[i] == topic) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> BudgetQosMismatches(const Budgets& budgets, const QosLibrary& qos) {
  std::vector<std::string> out;
  for (const TopicSpec* t : AllTopics()) {
    const Stage reader = ConsumerOf(t->name);
    if (reader == STAGE_NONE || reader > STAGE_APPROVAL) continue;  // not a hop of today's path
    // a request is held for the person's window (approval_timeout), not for a stage's budget
    if (t->name == topics::kApprovalRequestSpec.name) continue;
    const auto budget = std::chrono::nanoseconds(Ns(budgets.Of(reader)));
    const auto turn = std::chrono::nanoseconds(Ns(budgets.end_to_end_s));
    const std::string stage_budget = "the " + std::string(idl::ToString(reader)) + " budget";
    const std::string profile(t->profile);
    for (const auto& [side, q] : {std::pair{"writer", qos.Writer(profile)}, std::pair{"reader", qos.Reader(profile)}}) {
      if (q == nullptr) continue;  // a missing profile is reported where the topic is created
      const bool writer = std::string_view(side) == "writer";
      struct Want {
        const char* policy;
        std::optional<std::chrono::nanoseconds> value;
        std::chrono::nanoseconds expected;
        std::string what;
      };
      // the writer keeps a record for the whole turn, so an observer that reads late or a
      // restarted watchdog still gets it; the reader's lifespan is the stage's budget
      for (const Want& w : {Want{"lifespan", q->lifespan, writer ? turn : budget,
                                 writer ? "the end-to-end budget" : stage_budget},
                            Want{"deadline", q->deadline, budget, stage_budget}}) {
        if (w.value != w.expected) {
          out.push_back(std::string(t->name) + ": " + side + " profile '" + profile + "' has " + w.policy + " " +
                        FormatDuration(w.value) + ", " + w.what + " is " + FormatDuration(w.expected));
        }
      }
    }
  }
  return out;
}

std::string ServiceOfStage(Stage stage) {
  for (const auto& [st, name] : PathServices()) {
    if (st == stage) return name;
  }
  return "";
}

Stage StageOfService(const std::string& service) {
  for (const auto& [st, name] : PathServices()) {
    if (name == service) return st;
  }
  return STAGE_NONE;
}

Stage FurthestStage(const std::vector<std::string>& services) {
  Stage best = STAGE_NONE;
  for (const std::string& s : services) best = std::max(best, StageOfService(s));
  return best;
}

}  // namespace groundcell
