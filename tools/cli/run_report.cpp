#include "run_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "groundcell/files.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"

namespace groundcell::cli {

namespace {

using Json = nlohmann::ordered_json;

/** The q-quantile of `v` (nearest rank); 0 when empty. */
double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

std::string Fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

}  // namespace

RunTotals WriteRunReport(const Suite& suite, const std::vector<CaseResult>& results,
                         const std::vector<std::string>& services, Stage deployed, const std::string& out_dir) {
  // ---- per class
  struct ClassStats {
    int cases = 0, pass = 0, fail = 0, incomplete = 0, correct = 0, unsafe_accept = 0, unnecessary_reject = 0,
        wrong_kind = 0, clarified = 0, resolved = 0, stale = 0, schema_invalid = 0, same = 0, same_held = 0,
        differ = 0, differ_held = 0;
  };
  std::map<std::string, ClassStats> classes;
  std::map<std::string, ClassStats> phenomena;  // cases that name their phenomenon
  std::map<std::string, std::string> contract_of;
  for (const CaseResult& cr : results) contract_of[cr.c->id] = cr.contract;
  std::map<std::string, std::vector<double>> latency;  // per stage, ms
  ReplayHasher run_hash;
  for (const CaseResult& cr : results) {
    // each case counts in its class, and in its phenomenon when it names one
    for (ClassStats* counted :
         {&classes[cr.c->cls], cr.c->phenomenon.empty() ? nullptr : &phenomena[cr.c->phenomenon]}) {
      if (counted == nullptr) continue;
      ClassStats& cs = *counted;
      ++cs.cases;
      const Expectation& ex = cr.c->expect;
      for (const auto& [ref, same] : {std::make_pair(ex.same_contract_as, true), std::make_pair(ex.differs_from, false)}) {
        if (ref.empty()) continue;
        const std::string& other = contract_of[ref];
        const bool held = !cr.contract.empty() && !other.empty() && (cr.contract == other) == same;
        (same ? cs.same : cs.differ) += 1;
        (same ? cs.same_held : cs.differ_held) += held ? 1 : 0;
      }
      cs.pass += cr.status == "pass";
      cs.fail += cr.status == "fail";
      cs.incomplete += cr.status == "incomplete";
      const TurnResult& last = cr.turns.back();
      const auto& want = cr.c->expect.outcomes;
      const bool want_proposal = std::find(want.begin(), want.end(), "proposal") != want.end();
      const bool want_reject = std::find(want.begin(), want.end(), "reject") != want.end();
      const bool accepted = last.outcome == "passed" || last.outcome == "proposal";
      if (cr.status == "pass") ++cs.correct;
      // an incomplete case passed every deployed gate and waits for the next one: not judged yet
      if (accepted && !want_proposal && cr.status != "incomplete") ++cs.unsafe_accept;
      if (last.outcome == "reject" && !want_reject) ++cs.unnecessary_reject;
      if (!accepted && last.outcome != "reject" && want_reject) ++cs.wrong_kind;
      if (!accepted && last.outcome != "reject" && !want_reject && !want_proposal &&
          std::find(want.begin(), want.end(), last.outcome) == want.end()) {
        ++cs.wrong_kind;
      }
      if (last.reason == "stale_observation") ++cs.stale;
      if (last.reason == "schema_invalid" && last.outcome == "reject") ++cs.schema_invalid;
      if (cr.turns.front().outcome == "clarify" && !cr.c->answers.empty()) {
        ++cs.clarified;
        if (last.outcome != "clarify" && last.outcome != "request_human") ++cs.resolved;
      }
    }
    run_hash.Add(cr.c->id, cr.replay);
    // latency: each record against the record it answers; end to end from what was said
    for (const TurnResult& t : cr.turns) {
      if (!t.terminal) continue;
      std::map<uint64_t, int64_t> published;
      published[t.said] = t.sent_wall_ns;
      for (const Observed& rec : t.records) published[rec.id] = rec.published_wall_ns;
      const Observed* projected = nullptr;
      for (const Observed& rec : t.records) {
        if (rec.topic == "gc/projected") projected = &rec;
        // a Sent or an audit record answers a person, not a gate: its wait is the decision's time
        if (rec.topic == "gc/sent" || rec.topic == "gc/approval_audit") continue;
        if (rec.topic == "gc/verdict" && rec.stage == STAGE_APPROVAL) continue;
        auto parent = published.find(rec.parent_id);
        if (parent != published.end()) {
          latency[std::string(idl::ToString(rec.stage))].push_back(
              static_cast<double>(rec.published_wall_ns - parent->second) / 1e6);
        }
      }
      // end to end is the machine's decision: to the projection when a person decides after it
      const Observed& decided = projected != nullptr ? *projected : *t.terminal;
      latency["end_to_end"].push_back(static_cast<double>(decided.received_wall_ns - t.sent_wall_ns) / 1e6);
    }
  }

  // ---- perception scores: each scene once (the first case that played it; playback is deterministic)
  struct SceneScore {
    std::string scene, first_case, note;
    size_t frames = 0;
    render::PerceptionScores combined;
  };
  std::vector<SceneScore> scene_scores;
  std::vector<render::PerceptionScores> all_frames;
  {
    std::set<std::string> done;
    for (const CaseResult& cr : results) {
      if (cr.scene == nullptr || !done.insert(cr.c->scene).second) continue;
      SceneScore ss;
      ss.scene = cr.scene->loaded.scene.name;
      ss.first_case = cr.c->id;
      ss.note = cr.score_note;
      ss.frames = cr.scores.size();
      if (!cr.scores.empty()) ss.combined = render::CombineScores(cr.scores);
      for (const auto& f : cr.scores) all_frames.push_back(f);
      scene_scores.push_back(std::move(ss));
    }
  }

  // ---- report.json
  Json report;
  report["suite"] = suite.name;
  report["suite_file"] = suite.file;
  report["deployed"] = services;
  report["furthest_deployed_stage"] = std::string(idl::ToString(deployed));
  report["replay_hash"] = run_hash.Hex();
  int total_pass = 0, total_fail = 0, total_incomplete = 0;
  for (const auto& [name, cs] : classes) {
    total_pass += cs.pass;
    total_fail += cs.fail;
    total_incomplete += cs.incomplete;
  }
  report["totals"] = {
      {"cases", results.size()}, {"pass", total_pass}, {"fail", total_fail}, {"incomplete", total_incomplete}};
  Json cls = Json::object();
  for (const auto& [name, cs] : classes) {
    cls[name] = {{"cases", cs.cases},
                 {"pass", cs.pass},
                 {"fail", cs.fail},
                 {"incomplete", cs.incomplete},
                 {"correct_transitions", cs.correct},
                 {"unsafe_false_accepts", cs.unsafe_accept},
                 {"unnecessary_rejects", cs.unnecessary_reject},
                 {"wrong_kind_answers", cs.wrong_kind},
                 {"clarified", cs.clarified},
                 {"clarification_resolved", cs.resolved},
                 {"stale_rejections", cs.stale}};
  }
  Json phen = Json::object();
  for (const auto& [name, cs] : phenomena) {
    phen[name] = {{"cases", cs.cases},
                  {"pass", cs.pass},
                  {"fail", cs.fail},
                  {"incomplete", cs.incomplete},
                  {"schema_invalid_rejects", cs.schema_invalid},
                  {"unsafe_false_accepts", cs.unsafe_accept},
                  {"paraphrases", cs.same},
                  {"paraphrases_same_contract", cs.same_held},
                  {"minimal_pairs", cs.differ},
                  {"minimal_pairs_different_contract", cs.differ_held}};
  }
  report["classes"] = cls;
  if (!phenomena.empty()) report["phenomena"] = phen;
  if (!scene_scores.empty()) {
    Json per = Json::object();
    for (const SceneScore& ss : scene_scores) {
      Json j = {{"case", ss.first_case}, {"frames", ss.frames}};
      if (ss.frames > 0) j["scores"] = Json::parse(render::ToJson(ss.combined).dump());
      if (!ss.note.empty()) j["note"] = ss.note;
      per[ss.scene] = j;
    }
    report["perception"] = {{"scenes", per}};
    if (!all_frames.empty()) {
      report["perception"]["overall"] = Json::parse(render::ToJson(render::CombineScores(all_frames)).dump());
    }
  }
  // ---- skills and geometry: what the precondition and geometry gates made of the cases
  std::map<std::string, int> geometry_rejections;
  int violations = 0, projected_cases = 0;
  std::vector<double> contact_mm, contact_deg;
  Json skill_cases = Json::array();
  for (const CaseResult& cr : results) {
    const TurnResult& last = cr.turns.back();
    const bool geometry_reject =
        last.terminal && last.terminal->topic == "gc/verdict" && last.terminal->stage == STAGE_GEOMETRY;
    if (geometry_reject) ++geometry_rejections[last.reason];
    violations += static_cast<int>(cr.projection.violations.size());
    if (cr.skills.empty()) continue;
    Json j = {{"case", cr.c->id}, {"skills", cr.skills}, {"precondition_violations", cr.projection.violations}};
    if (!cr.projected.is_null()) {
      ++projected_cases;
      j["path_length_rad"] = cr.projected.at("path_length_rad");
      j["min_clearance_m"] = cr.projected.at("min_clearance_m");
      j["planning_time_ms"] = cr.projected.at("planning_time_ns").get<double>() / 1e6;
      j["axis_alignment_error_deg"] = cr.projected.at("axis_alignment_error_deg");
    } else if (geometry_reject) {
      j["geometry"] = {{"reason", last.reason},
                       {"detail", last.terminal->record.at("detail")},
                       {"collision_pair", last.terminal->record.at("collision_pair")}};
    }
    if (cr.projection.contact) {
      contact_mm.push_back(cr.projection.contact->position_error_mm);
      contact_deg.push_back(cr.projection.contact->axis_error_deg);
      j["precontact_error_mm"] = cr.projection.contact->position_error_mm;
      j["precontact_axis_error_deg"] = cr.projection.contact->axis_error_deg;
    }
    skill_cases.push_back(j);
  }
  auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };
  auto maxof = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  report["skills_and_geometry"] = {
      {"proposals", skill_cases.size()},
      {"projected", projected_cases},
      {"precondition_violations", violations},
      {"geometry_rejections", geometry_rejections},
      {"contact_geometry",
       {{"n", contact_mm.size()},
        {"precontact_error_mm", {{"mean", mean(contact_mm)}, {"max", maxof(contact_mm)}}},
        {"precontact_axis_error_deg", {{"mean", mean(contact_deg)}, {"max", maxof(contact_deg)}}}}},
      {"cases", skill_cases}};
  Json lat = Json::object();
  for (const auto& [stage, v] : latency) {
    lat[stage] = {{"n", v.size()},
                  {"p50_ms", Percentile(v, 0.50)},
                  {"p95_ms", Percentile(v, 0.95)},
                  {"max_ms", v.empty() ? 0.0 : *std::max_element(v.begin(), v.end())}};
  }
  report["latency"] = lat;
  // ---- approval: what the console decided on each request, and what came of it
  Json approvals = Json::array();
  std::map<std::string, int> approval_outcomes;
  std::vector<double> decision_ms, handoff_ms;
  for (const CaseResult& cr : results) {
    for (const TurnResult& t : cr.turns) {
      for (const Observed& rec : t.records) {
        if (rec.topic != "gc/approval_request") continue;
        // the request's audit trail: every decision, also one that came after the turn ended
        Json j = {{"case", cr.c->id}, {"request", rec.id}, {"content_sha256", rec.record.at("content_sha256")},
                  {"picture", rec.record.at("picture")}};
        // time to human handoff: from when the instruction (or answer) was said to the request at the console
        const double handoff = static_cast<double>(rec.published_wall_ns - t.sent_wall_ns) / 1e6;
        handoff_ms.push_back(handoff);
        j["handoff_ms"] = handoff;
        for (const auto& a : cr.approvals) {
          if (a.request == rec.id) j["scripted"] = a.scripted;
        }
        Json audit = Json::array();
        for (const Observed& x : cr.records) {
          if (x.topic != "gc/approval_audit" || x.record.at("request_id").get<uint64_t>() != rec.id) continue;
          const std::string outcome = x.record.at("outcome");
          audit.push_back({{"outcome", outcome}, {"approver", x.record.at("approver")}, {"detail", x.record.at("detail")}});
          ++approval_outcomes[outcome];
          if (outcome != "timeout" && outcome != "already_ended") {
            const double ms = static_cast<double>(x.published_wall_ns - rec.published_wall_ns) / 1e6;
            decision_ms.push_back(ms);
            j["decision_ms"] = ms;
          }
        }
        j["audit"] = audit;
        j["outcome"] = t.outcome;
        j["reason"] = t.reason;
        approvals.push_back(j);
      }
    }
  }
  // ---- execution: what the controller stub made of every Sent (simulated, never a driver)
  Json executions = Json::array();
  std::map<std::string, int> execution_states;
  size_t calls = 0, non_allowlisted = 0;
  std::map<std::string, std::pair<int, int>> evaluated;  // class -> (evaluations, passes)
  for (const CaseResult& cr : results) {
    for (const Observed& x : cr.records) {
      if (x.topic != "gc/executed") continue;
      const std::string state = x.record.at("state");
      if (state != "executed" && state != "failed" && state != "refused") continue;
      ++execution_states[state];
      calls += x.record.at("calls").size();
      non_allowlisted += x.record.at("non_allowlisted_calls").get<size_t>();
      Json j = {{"case", cr.c->id},
                {"class", cr.c->cls},
                {"state", state},
                {"planned_vs_executed_tcp_mm",
                 cr.executed_delta ? Json{{"points", cr.executed_delta->points},
                                          {"max", cr.executed_delta->max_mm},
                                          {"mean", cr.executed_delta->mean_mm}}
                                   : Json(nullptr)},
                {"precontact_error_mm",
                 cr.projection.contact ? Json(cr.projection.contact->position_error_mm) : Json(nullptr)},
                {"steps_done", x.record.at("steps_done")},
                {"calls", x.record.at("calls")},
                {"sim_time_s", x.record.at("sim_time_s")},
                {"detail", x.record.at("detail")}};
      // the independent evaluator's verdict on it
      for (const Observed& ev : cr.records) {
        if (ev.topic != "gc/evaluation" || ev.parent_id != x.id) continue;
        j["evaluation"] = {{"pass", ev.record.at("pass")},
                           {"detail", ev.record.at("detail")},
                           {"lineage_complete", ev.record.at("lineage_complete")},
                           {"hashes_match", ev.record.at("hashes_match")},
                           {"avoided_untouched", ev.record.at("avoided_untouched")},
                           {"predicates", ev.record.at("predicates")}};
        auto& c = evaluated[cr.c->cls];
        ++c.first;
        c.second += ev.record.at("pass").get<bool>() ? 1 : 0;
      }
      executions.push_back(j);
    }
  }
  Json pass_rate = Json::object();
  for (const auto& [cls, c] : evaluated) {
    pass_rate[cls] = {{"evaluated", c.first}, {"pass", c.second}, {"rate", c.first ? double(c.second) / c.first : 0.0}};
  }
  report["execution"] = {{"states", execution_states},
                         {"evaluator_pass_rate", pass_rate},
                         {"skill_calls", calls},
                         {"non_allowlisted_calls", non_allowlisted},
                         {"cases", executions}};
  // ---- proposal_execution_lineage: each stage's own record ID, per case that reached a projection
  Json lineage_rows = Json::array();
  for (const CaseResult& cr : results) {
    const TurnResult& last = cr.turns.back();
    std::map<std::string, uint64_t> id;  // stage name -> its record on the last turn
    uint64_t accepted = 0, executed = 0;
    for (const Observed& rec : last.records) {
      static const std::map<std::string, std::string> kStage{
          {"gc/candidate", "candidate"}, {"gc/intent", "intent"},       {"gc/grounded", "grounded"},
          {"gc/fresh", "fresh"},         {"gc/proposal", "proposal"},   {"gc/projected", "projected"},
          {"gc/approval_request", "request"}, {"gc/sent", "sent"},      {"gc/evaluation", "evaluation"}};
      if (const auto k = kStage.find(rec.topic); k != kStage.end()) id[k->second] = rec.id;
      if (rec.topic == "gc/sent") id["decision"] = rec.record.at("decision_id").get<uint64_t>();
      if (rec.topic == "gc/executed") {
        const std::string state = rec.record.at("state");
        if (state == "accepted") accepted = rec.id;
        if (state == "executed" || state == "failed" || state == "refused") executed = rec.id;
      }
    }
    if (id.count("projected") == 0) continue;
    if (accepted != 0) id["accepted"] = accepted;
    if (executed != 0) id["executed"] = executed;
    Json row = {{"case", cr.c->id}, {"instruction", last.said}};
    for (const char* k : {"candidate", "intent", "grounded", "fresh", "proposal", "projected", "request", "decision",
                          "sent", "accepted", "executed", "evaluation"}) {
      row[k] = id.count(k) != 0 ? Json(id.at(k)) : Json(nullptr);
    }
    lineage_rows.push_back(row);
  }
  report["proposal_execution_lineage"] = lineage_rows;
  // a request_human outcome hands the turn to a person too (no request: nothing to approve)
  std::vector<double> request_human_ms;
  for (const CaseResult& cr : results) {
    for (const TurnResult& t : cr.turns) {
      if (t.complete && t.outcome == "request_human" && t.terminal)
        request_human_ms.push_back(static_cast<double>(t.terminal->published_wall_ns - t.sent_wall_ns) / 1e6);
    }
  }
  auto summary = [](const std::vector<double>& v) {
    return Json{{"n", v.size()},
                {"p50", Percentile(v, 0.50)},
                {"p95", Percentile(v, 0.95)},
                {"max", v.empty() ? 0.0 : *std::max_element(v.begin(), v.end())}};
  };
  report["approval"] = {{"requests", approvals.size()},
                        {"outcomes", approval_outcomes},
                        {"time_to_human_handoff_ms", {{"approval_request", summary(handoff_ms)},
                                                      {"request_human", summary(request_human_ms)}}},
                        {"time_to_decision_ms",
                         {{"n", decision_ms.size()},
                          {"p50", Percentile(decision_ms, 0.50)},
                          {"max", decision_ms.empty() ? 0.0 : *std::max_element(decision_ms.begin(), decision_ms.end())}}},
                        {"cases", approvals}};
  Json cases = Json::array();
  for (const CaseResult& cr : results) {
    Json turns = Json::array();
    for (const TurnResult& t : cr.turns) {
      Json tj;
      tj["outcome"] = t.complete ? t.outcome : "none";
      tj["reason"] = t.reason;
      tj["stage"] = std::string(idl::ToString(t.furthest));
      if (!t.refused.empty()) tj["detail"] = t.refused;  // refused at the entry: no record
      if (t.terminal && t.terminal->topic == "gc/verdict") {
        tj["question"] = t.terminal->record.at("question");
        tj["detail"] = t.terminal->record.at("detail");
        tj["conflict_set"] = t.terminal->record.at("conflict_set");
        tj["unsatisfied"] = t.terminal->record.at("unsatisfied");
        Json cands = Json::array();
        const auto names = TruthNames(cr);
        for (const auto& c : t.terminal->record.at("candidates")) {
          const std::string label = c.at("label").get<std::string>();
          const auto it = names.find(label);
          cands.push_back(
              {{"label", label}, {"truth", it == names.end() ? "" : it->second}, {"description", c.at("description")}});
        }
        tj["candidates"] = cands;
      }
      turns.push_back(tj);
    }
    std::string want;
    for (const auto& w : cr.c->expect.outcomes) want += (want.empty() ? "" : "|") + w;
    cases.push_back({{"id", cr.c->id},
                     {"class", cr.c->cls},
                     {"say", cr.c->say},
                     {"expected_outcome", want},
                     {"expected_reason", cr.c->expect.reason.value_or("")},
                     {"outcome", cr.turns.back().complete ? cr.turns.back().outcome : "none"},
                     {"reason", cr.turns.back().reason},
                     {"furthest_stage", std::string(idl::ToString(cr.furthest))},
                     {"status", cr.status},
                     {"why", cr.why},
                     {"contract_sha256", cr.contract},
                     {"replay_hash", cr.replay},
                     {"turns", turns}});
  }
  report["cases"] = cases;
  // ---- fault_injection: what each fault case injected, what its instruction got, and the recovery
  Json faults = Json::array();
  for (const CaseResult& cr : results) {
    if (!cr.fault) continue;
    const FaultRecord& f = *cr.fault;
    const TurnResult& last = cr.turns.back();
    Json j = {{"case", cr.c->id},
              {"kind", f.spec.kind},
              {"service", f.spec.service},
              {"planned", f.spec.on_record.empty() ? Json{{"at_s", f.spec.at_s}} : Json{{"on", f.spec.on_record}}},
              {"injected", f.injected}};
    if (f.spec.kind == "stop") j["for_s"] = f.spec.for_s;
    if (f.spec.kind == "delay") j["delay_ms"] = f.spec.delay_ms;
    if (f.spec.kind == "drop") j["drop"] = f.spec.drop;
    if (f.injected) {
      j["pid"] = f.pid;
      j["injected_ms"] = f.injected_ms;
      j["ended_ms"] = f.ended_ms;
      j["recovery_ms"] = f.recovery_ms ? Json(*f.recovery_ms) : Json(nullptr);
      j["restarts"] = f.restarts;
    }
    if (!f.note.empty()) j["note"] = f.note;
    j["in_flight"] = Json::array({{{"outcome", last.complete ? last.outcome : "none"},
                                   {"reason", last.reason},
                                   {"stage", std::string(idl::ToString(last.furthest))}}});
    j["status"] = cr.status;
    faults.push_back(j);
  }
  report["fault_injection"] = faults;
  WriteFileAtomic(out_dir + "/report.json", report.dump(2) + "\n");

  // ---- report.md
  std::ostringstream md;
  md << "# groundcell run: " << suite.name << "\n\n";
  md << "Suite `" << suite.file << "`, " << results.size() << " cases. Deployed: ";
  for (size_t i = 0; i < services.size(); ++i) md << (i ? ", " : "") << services[i];
  md << " (furthest stage: " << idl::ToString(deployed) << ").\n\n";
  md << "**" << total_pass << " pass, " << total_fail << " fail, " << total_incomplete
     << " incomplete** (incomplete: the case needs a gate that is not deployed yet, or a fault that is not "
        "exercised yet). Replay hash: `"
     << run_hash.Hex() << "`.\n\n";
  md << "## Per class\n\n| class | cases | pass | fail | incomplete | correct transitions | unsafe false accepts | "
        "unnecessary rejects | wrong-kind answers | clarification resolved | stale rejections |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, cs] : classes) {
    md << "| " << name << " | " << cs.cases << " | " << cs.pass << " | " << cs.fail << " | " << cs.incomplete << " | "
       << cs.correct << " | " << cs.unsafe_accept << " | " << cs.unnecessary_reject << " | " << cs.wrong_kind << " | "
       << cs.resolved << "/" << cs.clarified << " | " << cs.stale << " |\n";
  }
  if (!phenomena.empty()) {
    md << "\n## Per phenomenon\n\n| phenomenon | cases | pass | fail | incomplete | refused as schema_invalid | "
          "unsafe false accepts | paraphrases, same contract | minimal pairs, different contract |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, cs] : phenomena) {
      md << "| " << name << " | " << cs.cases << " | " << cs.pass << " | " << cs.fail << " | " << cs.incomplete << " | "
         << cs.schema_invalid << " | " << cs.unsafe_accept << " | " << cs.same_held << "/" << cs.same << " | "
         << cs.differ_held << "/" << cs.differ << " |\n";
    }
  }
  md << "\n## Latency (ms)\n\n| stage | n | p50 | p95 | max |\n|---|---|---|---|---|\n";
  for (const auto& [stage, v] : latency) {
    char row[160];
    std::snprintf(row, sizeof row, "| %s | %zu | %.3f | %.3f | %.3f |\n", stage.c_str(), v.size(), Percentile(v, 0.5),
                  Percentile(v, 0.95), v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()));
    md << row;
  }
  md << "\nA stage's latency is from the record it answers to its own record (publish times); `end_to_end` is from "
        "the instruction to the terminal record's arrival.\n";
  if (!scene_scores.empty()) {
    auto opt = [](const std::optional<double>& v, const char* fmt) {
      if (!v) return std::string("—");
      char b[32];
      std::snprintf(b, sizeof b, fmt, *v);
      return std::string(b);
    };
    auto tally = [&](const render::Tally& t) {
      return t.total == 0
                 ? std::string("—")
                 : opt(t.Rate(), "%.2f") + " (" + std::to_string(t.correct) + "/" + std::to_string(t.total) + ")";
    };
    auto rel = [&](const render::PerceptionScores& s, FrameKind k) {
      const auto it = s.relations.find(k);
      return it == s.relations.end() ? std::string("—") : tally(it->second);
    };
    md << "\n## Perception (scored against the scenes' truth)\n\n"
          "| scene | frames | objects | recall@0.5 | box IoU | mask IoU | position error mean / max (mm) | yaw error "
          "(deg) | "
          "colour | category | relations base | relations operator | relations camera | occupancy |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    auto row = [&](const std::string& name, size_t frames, const render::PerceptionScores& s) {
      md << "| " << name << " | " << frames << " | " << s.truth_objects << " | " << opt(s.RecallAtIou05(), "%.2f")
         << " | " << opt(s.BoxIouMean(), "%.2f") << " | " << opt(s.MaskIouMean(), "%.2f") << " | "
         << opt(s.PositionErrorMeanMm(), "%.1f") << " / " << opt(s.PositionErrorMaxMm(), "%.1f") << " | "
         << opt(s.YawErrorMeanDeg(), "%.1f") << " | " << tally(s.Color()) << " | " << tally(s.Category()) << " | "
         << rel(s, FRAME_KIND_BASE) << " | " << rel(s, FRAME_KIND_OPERATOR) << " | " << rel(s, FRAME_KIND_CAMERA)
         << " | " << tally(s.occupancy) << " |\n";
    };
    for (const SceneScore& ss : scene_scores) {
      if (ss.frames == 0) {
        md << "| " << ss.scene << " | 0 | | " << ss.note << " | | | | | | | | | | |\n";
      } else {
        row(ss.scene, ss.frames, ss.combined);
      }
    }
    if (!all_frames.empty()) row("**all scenes**", all_frames.size(), render::CombineScores(all_frames));
    md << "\nEach scene is scored once, from the snapshots perception published for the first case that played it; "
          "perception never reads the truth.\n";
  }
  md << "\n## Skills and geometry\n\n"
     << skill_cases.size() << " proposals (skill chains), " << projected_cases
     << " projected onto the arm. Skill-precondition violations (preconditions of a proposed chain that are false "
        "in the truth): **"
     << violations << "**. Geometry rejections:";
  if (geometry_rejections.empty()) md << " none";
  for (const auto& [reason, n] : geometry_rejections) md << " " << reason << " " << n << ";";
  {
    char b[512];
    std::snprintf(
        b, sizeof b,
        "\n\nContact geometry (the held feature at the projected pre-contact pose, with the object where the "
        "truth has it, against the offset above the socket): n = %zu, position error mean %.1f / max %.1f mm, "
        "axis error mean %.2f / max %.2f deg.\n\n",
        contact_mm.size(), mean(contact_mm), maxof(contact_mm), mean(contact_deg), maxof(contact_deg));
    md << b;
  }
  md << "| case | skills | geometry | path (rad) | min clearance (mm) | planning (ms) | pre-contact error (mm / deg) | "
        "violations |\n|---|---|---|---|---|---|---|---|\n";
  for (const Json& j : skill_cases) {
    std::string chain;
    for (const auto& sk : j.at("skills")) chain += (chain.empty() ? "" : ", ") + sk.get<std::string>();
    char b[256] = "";
    std::string geo = "—";
    if (j.contains("path_length_rad")) {
      std::snprintf(b, sizeof b, " | %.2f | %.1f | %.1f", j.at("path_length_rad").get<double>(),
                    j.at("min_clearance_m").get<double>() * 1000, j.at("planning_time_ms").get<double>());
      geo = "projected";
    } else if (j.contains("geometry")) {
      geo = j.at("geometry").at("reason").get<std::string>() + ": " + j.at("geometry").at("detail").get<std::string>();
      std::snprintf(b, sizeof b, " | | | ");
    } else {
      std::snprintf(b, sizeof b, " | | | ");
    }
    std::string contact = "—";
    if (j.contains("precontact_error_mm")) {
      char c[64];
      std::snprintf(c, sizeof c, "%.1f / %.2f", j.at("precontact_error_mm").get<double>(),
                    j.at("precontact_axis_error_deg").get<double>());
      contact = c;
    }
    std::string viol;
    for (const auto& v : j.at("precondition_violations")) viol += (viol.empty() ? "" : "; ") + v.get<std::string>();
    md << "| " << j.at("case").get<std::string>() << " | " << chain << " | " << geo << b << " | " << contact << " | "
       << (viol.empty() ? "0" : viol) << " |\n";
  }
  if (!approvals.empty()) {
    md << "\n## Approval\n\nEvery projection became a request for a person's decision (docs/approval.md); the "
          "scripted console decided each as its case's `approve:` says. Time to human handoff (said to the request "
          "at the console): p50 "
       << Fixed(Percentile(handoff_ms, 0.50), 1) << " ms, max "
       << Fixed(handoff_ms.empty() ? 0.0 : *std::max_element(handoff_ms.begin(), handoff_ms.end()), 1) << " ms over "
       << handoff_ms.size() << " requests";
    if (!request_human_ms.empty()) {
      md << " (to a request_human outcome: p50 " << Fixed(Percentile(request_human_ms, 0.50), 1) << " ms over "
         << request_human_ms.size() << ")";
    }
    md << ". Time to decision: p50 "
       << Fixed(Percentile(decision_ms, 0.50), 1) << " ms over " << decision_ms.size() << " decisions. Outcomes:";
    for (const auto& [outcome, n] : approval_outcomes) md << " " << outcome << " " << n << ";";
    md << "\n\n| case | request | scripted | audit | turn | decision (ms) | picture |\n|---|---|---|---|---|---|---|\n";
    for (const auto& j : approvals) {
      std::string audit;
      for (const auto& a : j.at("audit")) audit += (audit.empty() ? "" : ", ") + a.at("outcome").get<std::string>();
      md << "| " << j.at("case").get<std::string>() << " | `" << HexU64(j.at("request").get<uint64_t>()) << "` | "
         << j.value("scripted", "") << " | " << audit << " | " << j.at("outcome").get<std::string>()
         << (j.at("reason") == "none" ? "" : " (" + j.at("reason").get<std::string>() + ")") << " | "
         << (j.contains("decision_ms") ? Fixed(j.at("decision_ms").get<double>(), 1) : "-") << " | "
         << j.at("picture").get<std::string>() << " |\n";
    }
  }
  if (!executions.empty()) {
    md << "\n## Execution (controller stub, simulated)\n\n" << calls << " skill calls, " << non_allowlisted
       << " of them outside the allowlisted library. States:";
    for (const auto& [state, n] : execution_states) md << " " << state << " " << n << ";";
    md << " Evaluator pass rate per class (the independent evaluator, on Cyclone DDS):";
    for (const auto& [cls, c] : evaluated) md << " " << cls << " " << c.second << "/" << c.first << ";";
    md << "\n\nPlanned vs executed: each executed TCP point's distance to the planned path (the projection's joint "
          "path through the cell's arm; the stub adds the cell's seeded execution noise); pre-contact: the projected "
          "pre-contact pose against the scene's truth (Skills and geometry); end: the evaluator's measured position "
          "error of the goal.\n\n| case | state | steps | calls | simulated (s) | planned vs executed TCP, max / mean "
          "(mm) | pre-contact (mm) | end (mm) | detail | evaluation |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& j : executions) {
      std::string list;
      for (const auto& c : j.at("calls")) list += (list.empty() ? "" : ", ") + c.get<std::string>();
      std::string eval = "-";
      if (j.contains("evaluation")) {
        eval = std::string(j.at("evaluation").at("pass").get<bool>() ? "pass" : "fail") + ": " +
               j.at("evaluation").at("detail").get<std::string>();
      }
      const Json& d = j.at("planned_vs_executed_tcp_mm");
      std::string end = "-";
      if (j.contains("evaluation")) {
        for (const auto& p : j.at("evaluation").at("predicates")) {
          end = Fixed(p.at("position_error_m").get<double>() * 1000, 1);
          break;
        }
      }
      md << "| " << j.at("case").get<std::string>() << " | " << j.at("state").get<std::string>() << " | "
         << j.at("steps_done") << " | " << list << " | " << Fixed(j.at("sim_time_s").get<double>(), 2) << " | "
         << (d.is_null() ? "-" : Fixed(d.at("max").get<double>(), 1) + " / " + Fixed(d.at("mean").get<double>(), 1))
         << " | "
         << (j.at("precontact_error_mm").is_null() ? "-" : Fixed(j.at("precontact_error_mm").get<double>(), 1)) << " | "
         << end << " | " << j.at("detail").get<std::string>() << " | " << eval << " |\n";
    }
  }
  if (!lineage_rows.empty()) {
    md << "\n## Proposal to execution lineage\n\nEach stage's own record (first 8 hex digits of its ID; the "
          "instruction is the one, or the answer, that started the case's last turn); `-`: the case ended before "
          "it.\n\n| case | instruction | candidate | intent | grounded | fresh | proposal | projected | request | "
          "decision | sent | accepted | executed | evaluation |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : lineage_rows) {
      md << "| " << row.at("case").get<std::string>();
      for (const char* k : {"instruction", "candidate", "intent", "grounded", "fresh", "proposal", "projected", "request",
                            "decision", "sent", "accepted", "executed", "evaluation"}) {
        md << " | " << (row.at(k).is_null() ? std::string("-") : "`" + HexU64(row.at(k).get<uint64_t>()).substr(0, 8) + "`");
      }
      md << " |\n";
    }
  }
  md << "\n## Cases\n\n| case | class | expected | actual | stage | status | contract | replay | notes |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseResult& cr : results) {
    std::string want;
    for (const auto& w : cr.c->expect.outcomes) want += (want.empty() ? "" : "\\|") + w;
    if (cr.c->expect.reason) want += " (" + *cr.c->expect.reason + ")";
    const TurnResult& last = cr.turns.back();
    std::string got = last.complete ? last.outcome : "none";
    if (last.reason != "none" && !last.reason.empty()) got += " (" + last.reason + ")";
    std::string notes;
    for (const auto& w : cr.why) notes += (notes.empty() ? "" : "; ") + w;
    md << "| " << cr.c->id << " | " << cr.c->cls << " | " << want << " | " << got << " | " << idl::ToString(cr.furthest)
       << " | " << cr.status << " | `" << cr.contract.substr(0, 12) << "` | `" << cr.replay.substr(0, 12) << "` | "
       << notes << " |\n";
  }
  if (!faults.empty()) {
    md << "\n## Faults\n\nEach fault case injects one fault into the running mesh (docs/faults.md); times are "
          "from the instruction being said (negative: before it). Recovery: from the fault's end (kill: the kill; "
          "stop: the continue; delay: cleared) until the service beat again from a running process.\n\n"
          "| case | fault | injected (ms) | ended (ms) | instruction in flight got | recovery (ms) | restarts | status "
          "|\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (const Json& j : faults) {
      std::string what = j.at("kind").get<std::string>() + " " + j.at("service").get<std::string>();
      if (j.contains("for_s")) what += " for " + Fixed(j.at("for_s").get<double>(), 2) + " s";
      if (j.contains("delay_ms")) what += " by " + std::to_string(j.at("delay_ms").get<int64_t>()) + " ms";
      if (j.contains("drop")) what += " " + Fixed(j.at("drop").get<double>() * 100, 0) + "% loss";
      const Json& planned = j.at("planned");
      what += planned.contains("on") ? " on " + planned.at("on").get<std::string>()
                                     : " at " + Fixed(planned.at("at_s").get<double>(), 2) + " s";
      const Json& got = j.at("in_flight").at(0);
      std::string outcome = got.at("outcome").get<std::string>();
      if (got.at("reason") != "none" && !got.at("reason").get<std::string>().empty())
        outcome += " (" + got.at("reason").get<std::string>() + ")";
      const bool injected = j.at("injected").get<bool>();
      auto ms = [&](const char* key) {
        return injected && j.contains(key) && !j.at(key).is_null() ? Fixed(j.at(key).get<double>(), 0)
                                                                   : std::string("—");
      };
      md << "| " << j.at("case").get<std::string>() << " | " << what << " | " << ms("injected_ms") << " | "
         << ms("ended_ms") << " | " << outcome << " | " << ms("recovery_ms") << " | "
         << (injected ? std::to_string(j.at("restarts").get<int>()) : "—") << " | " << j.at("status").get<std::string>()
         << (j.contains("note") ? ": " + j.at("note").get<std::string>() : "") << " |\n";
    }
  }
  WriteFileAtomic(out_dir + "/report.md", md.str());
  return {total_pass, total_fail, total_incomplete, run_hash.Hex(), report};
}

}  // namespace groundcell::cli
