#include "bundle.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/idl_text.hpp"
#include "receipt.hpp"

namespace groundcell::cli {

namespace {

using Json = nlohmann::ordered_json;

const char* kDoc = "docs/formats/bundle.md";

std::string Dump(const Json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

/** A YAML node as JSON, every scalar as the text it was written with. */
Json FromYaml(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Sequence: {
      Json a = Json::array();
      for (const auto& e : n) a.push_back(FromYaml(e));
      return a;
    }
    case YAML::NodeType::Map: {
      Json o = Json::object();
      for (const auto& kv : n) o[kv.first.as<std::string>()] = FromYaml(kv.second);
      return o;
    }
    case YAML::NodeType::Scalar:
      return n.Scalar();
    default:
      return nullptr;
  }
}

/** The records of `cr` on `topic`, in the order they arrived. */
std::vector<const Observed*> On(const CaseResult& cr, const std::string& topic) {
  std::vector<const Observed*> out;
  for (const Observed& r : cr.records) {
    if (r.topic == topic) out.push_back(&r);
  }
  return out;
}

std::string Id(uint64_t id) { return std::to_string(id); }

Json PartJson(const AssetPart& p) {
  static const char* kKinds[] = {"grasp", "insertion_feature", "opening", "support"};
  Json j;
  j["part"] = p.name;
  j["kind"] = kKinds[static_cast<int>(p.kind)];
  j["xyz_m"] = {p.pose.xyz.x(), p.pose.xyz.y(), p.pose.xyz.z()};
  j["axis"] = {p.axis.x(), p.axis.y(), p.axis.z()};
  if (p.diameter_m > 0) j["diameter_m"] = p.diameter_m;
  return j;
}

/**
 * Per case, per bound object of its last grounded task: the asset's grasp and insertion-feature
 * candidates (a fixture's openings), each scored with the binding's score (how surely the object
 * is that instance), marked chosen when the proposal's skill arguments use it, and with what the
 * geometry gate found for it (its IK solutions) when it evaluated it.
 */
std::vector<Json> Affordances(const CaseResult& cr, const AssetLibrary& assets) {
  std::vector<Json> out;
  const auto grounded = On(cr, "gc/fresh").empty() ? On(cr, "gc/grounded") : On(cr, "gc/fresh");
  if (grounded.empty()) return out;
  const Json& task = grounded.back()->record;
  const auto proposals = On(cr, "gc/proposal");
  const auto projected = On(cr, "gc/projected");
  for (const auto& b : task.at("bindings")) {
    const std::string asset_name = b.at("asset");
    const Asset* asset = assets.Find(asset_name);
    Json obj;
    obj["case"] = cr.c->id;
    obj["ref"] = b.at("ref");
    obj["instance_id"] = b.at("instance_id");
    obj["instance_label"] = b.at("instance_label");
    obj["fixture_label"] = b.at("fixture_label");
    obj["asset"] = asset_name;
    obj["binding_score"] = b.at("score");
    Json candidates = Json::array();
    if (asset != nullptr) {
      for (const AssetPart& p : asset->parts) {
        if (p.kind == AssetPart::Kind::kSupport) continue;
        Json c = PartJson(p);
        c["score"] = b.at("score");
        // chosen: the part a skill of the proposal used, as the geometry gate reads it (the part
        // its argument names, else the asset's first part of the kind the skill needs): a grasp
        // part by `grasp` of this object, its insertion feature by `insert` of it, an opening by
        // `insert` into this fixture
        bool chosen = false;
        uint32_t step = 0;
        std::string skill;
        const AssetPart* first_of_kind = nullptr;
        for (const AssetPart& q : asset->parts) {
          if (q.kind == p.kind && first_of_kind == nullptr) first_of_kind = &q;
        }
        if (!proposals.empty()) {
          for (const auto& call : proposals.back()->record.at("skills")) {
            const std::string name = call.at("skill");
            const bool needs = (p.kind == AssetPart::Kind::kGrasp && name == "grasp") ||
                               (p.kind != AssetPart::Kind::kGrasp && name == "insert");
            if (!needs) continue;
            for (const auto& arg : call.at("args")) {
              const bool object = p.kind != AssetPart::Kind::kOpening && arg.at("name") == "object" &&
                                  arg.at("entity") == b.at("instance_id");
              const bool target = p.kind == AssetPart::Kind::kOpening && arg.at("name") == "target" &&
                                  !b.at("fixture_label").get<std::string>().empty() &&
                                  arg.at("fixture_label") == b.at("fixture_label");
              const std::string part = arg.at("part");
              const bool this_part = part.empty() ? first_of_kind == &p : part == p.name;
              if ((object || target) && this_part && !chosen) {
                chosen = true;
                step = call.at("step");
                skill = name;
              }
            }
          }
        }
        c["chosen"] = chosen;
        Json geometry;
        geometry["evaluated"] = false;
        if (chosen && !projected.empty()) {
          for (const auto& s : projected.back()->record.at("solutions")) {
            if (s.at("step") == step) {
              geometry["evaluated"] = true;
              geometry["skill"] = skill;
              geometry["ik_solutions"] = s.at("solutions_found");
            }
          }
        }
        c["geometry"] = geometry;
        candidates.push_back(c);
      }
    }
    obj["candidates"] = candidates;
    obj["note"] = asset == nullptr ? "asset not in the library" : "";
    out.push_back(obj);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& BundleArtifacts() {
  static const std::vector<std::string> kNames = {
      "instruction_contract_schema", "instruction_suite",      "entity_grounding_ledger",  "scene_graph_snapshot",
      "affordance_hypotheses",       "grounded_task_contract", "skill_selection_trace",    "ambiguity_rejection_report",
      "proposal_execution_lineage",  "synchronized_trace",     "fault_injection",          "grounding_receipt"};
  return kNames;
}

std::string BundleFile(const std::string& artifact) {
  static const std::set<std::string> kWhole = {"instruction_contract_schema", "instruction_suite",
                                               "proposal_execution_lineage", "fault_injection"};
  if (artifact == "grounding_receipt") return kReceiptFile;
  return artifact + (kWhole.count(artifact) != 0 ? ".json" : ".jsonl");
}

void WriteBundle(const Suite& suite, const std::vector<CaseResult>& results, const Json& report,
                 const AssetLibrary& assets, const std::string& out_dir) {
  struct Artifact {
    std::string name, file, what;
    size_t records = 0;
  };
  std::vector<Artifact> written;
  auto put = [&](const std::string& name, const std::string& text, size_t records, const std::string& what) {
    const std::string file = BundleFile(name);
    WriteFileAtomic(out_dir + "/" + file, text);
    written.push_back({name, file, what, records});
  };
  auto lines = [](const std::vector<Json>& rows) {
    std::string s;
    for (const Json& r : rows) s += Dump(r) + "\n";
    return s;
  };

  // 1. the typed contract's schema, generated from the IDL
  put("instruction_contract_schema",
      std::string(idl::JsonSchemaText("groundcell::IntentRecord")), 1,
      "JSON Schema (2020-12) of the typed contract record (IntentRecord), generated from idl/*.idl");

  // 2. the suite as run
  {
    std::ifstream in(suite.file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    Json j;
    j["file"] = suite.file;
    j["sha256"] = Sha256Hex(text.str());
    j["suite"] = FromYaml(YAML::Load(text.str()));
    put("instruction_suite", j.dump(2) + "\n", suite.cases.size(),
        "the suite file as JSON (every scalar as written), with its SHA-256");
  }

  std::vector<Json> grounding, scenes, affordances, contracts, skills, ambiguity, trace;
  for (const CaseResult& cr : results) {
    const std::string id = cr.c->id;
    // 3. every binding grounding made, per grounded task
    for (const std::string topic : {"gc/grounded", "gc/fresh"}) {
      for (const Observed* r : On(cr, topic)) {
        Json j;
        j["case"] = id;
        j["topic"] = topic;
        j["record_id"] = Id(r->id);
        j["snapshot_id"] = r->record.at("snapshot_id");
        j["bindings"] = r->record.at("bindings");
        j["goals"] = r->record.at("goals");
        j["prohibitions"] = r->record.at("prohibitions");
        j["evidence"] = r->record.at("evidence");
        grounding.push_back(j);
      }
    }
    // 4. the scene graph each case was grounded in
    for (const groundcell::SceneSnapshot& snap : cr.snapshots) {
      Json j;
      j["case"] = id;
      j["record_id"] = Id(snap.id());
      j["snapshot"] = idl::ToJson(snap);
      scenes.push_back(j);
    }
    // 5. affordances
    for (Json& a : Affordances(cr, assets)) affordances.push_back(std::move(a));
    // 6. the typed contract and the task bound to the scene
    for (const Observed* r : On(cr, "gc/intent")) {
      Json j;
      j["case"] = id;
      j["record_id"] = Id(r->id);
      j["contract_sha256"] = r->record.at("contract_sha256");
      j["intent"] = r->record.at("intent");
      const auto fresh = On(cr, "gc/fresh");
      for (const Observed* f : fresh) {
        if (f->record.at("contract_sha256") == r->record.at("contract_sha256")) {
          j["grounded"] = {{"record_id", Id(f->id)}, {"goals", f->record.at("goals")},
                           {"prohibitions", f->record.at("prohibitions")}, {"bindings", f->record.at("bindings")}};
        }
      }
      contracts.push_back(j);
    }
    // 7. the skill chain chosen, and what geometry made of it
    for (const Observed* r : On(cr, "gc/proposal")) {
      Json j;
      j["case"] = id;
      j["proposal_id"] = Id(r->id);
      j["skills"] = r->record.at("skills");
      j["proposal_sha256"] = r->record.at("content_sha256");
      for (const Observed* p : On(cr, "gc/projected")) {
        if (p->record.at("proposal_sha256") == r->record.at("content_sha256")) {
          j["projected"] = {{"record_id", Id(p->id)},
                            {"solutions", p->record.at("solutions")},
                            {"axis_alignment_error_deg", p->record.at("axis_alignment_error_deg")},
                            {"path_length_rad", p->record.at("path_length_rad")},
                            {"min_clearance_m", p->record.at("min_clearance_m")},
                            {"planning_time_ns", p->record.at("planning_time_ns")}};
        }
      }
      skills.push_back(j);
    }
    // 8. every gate that closed the path: the question, the candidates, the conflict
    for (const Observed* r : On(cr, "gc/verdict")) {
      Json j;
      j["case"] = id;
      j["record_id"] = Id(r->id);
      for (const char* k : {"stage", "outcome", "reason", "question", "candidates", "conflict_set", "unsatisfied", "detail",
                            "collision_pair"}) {
        j[k] = r->record.at(k);
      }
      j["expected"] = {{"outcomes", cr.c->expect.outcomes},
                       {"reason", cr.c->expect.reason ? Json(*cr.c->expect.reason) : Json(nullptr)}};
      ambiguity.push_back(j);
    }
    // 10. one time line
    for (const Observed& r : cr.records) {
      Json j;
      j["case"] = id;
      j["topic"] = r.topic;
      j["stage"] = std::string(idl::ToString(r.stage));
      j["record_id"] = Id(r.id);
      j["parent_id"] = Id(r.parent_id);
      j["event_wall_ns"] = r.published_wall_ns;
      j["arrival_wall_ns"] = r.received_wall_ns;
      j["transit_us"] = (r.received_wall_ns - r.published_wall_ns) / 1000;
      const nlohmann::json* prov = r.record.contains("prov") ? &r.record.at("prov") : nullptr;
      if (prov != nullptr) {
        j["use_time_s"] = prov->at("use_time_s");
      } else {
        j["use_time_s"] = nullptr;
      }
      if (r.topic == "gc/scene") {
        j["observed_event_time_s"] = r.record.at("event_time_s");
        j["observed_wall_ns"] = r.record.at("observed_wall_ns");
      }
      trace.push_back(j);
    }
  }
  std::stable_sort(trace.begin(), trace.end(), [](const Json& a, const Json& b) {
    return a.at("event_wall_ns").get<int64_t>() < b.at("event_wall_ns").get<int64_t>();
  });
  put("entity_grounding_ledger", lines(grounding), grounding.size(),
      "per grounded task (gc/grounded, gc/fresh): its bindings (reference -> instance, part, score, evidence), goals and prohibitions");
  put("scene_graph_snapshot", lines(scenes), scenes.size(),
      "per case, every scene snapshot perception published for it: instances, relations, fixtures, table, gripper");
  put("affordance_hypotheses", lines(affordances), affordances.size(),
      "per bound object: its asset's grasp and insertion-feature candidates (a fixture's openings), scored, the chosen one and its IK solutions");
  put("grounded_task_contract", lines(contracts), contracts.size(),
      "per typed contract (gc/intent): its hash, the intent, and the task bound to the scene with that contract");
  put("skill_selection_trace", lines(skills), skills.size(),
      "per proposal: the allowlisted skill chain with typed arguments, and its projection (IK solutions per step, clearance, planning time)");
  put("ambiguity_rejection_report", lines(ambiguity), ambiguity.size(),
      "per verdict (gc/verdict): stage, outcome, reason, the question, the candidates with scores, conflicts; the case's expectation");
  put("proposal_execution_lineage",
      report.at("proposal_execution_lineage").dump(2) + "\n", report.at("proposal_execution_lineage").size(),
      "per case that reached a projection: the ID of each stage's own record, instruction to evaluation (as in report.json)");
  put("synchronized_trace", lines(trace), trace.size(),
      "every record of every case on one time line: event (publication), arrival and use times, lineage IDs");
  put("fault_injection", report.at("fault_injection").dump(2) + "\n",
      report.at("fault_injection").size(),
      "per case with a fault: what was injected into which process, when, what the instruction in flight got, recovery");

  // the index: every artifact with its hash (the receipt was written before the bundle)
  Json index;
  index["format"] = "groundcell.bundle/1";
  index["suite"] = suite.name;
  index["doc"] = kDoc;
  Json artifacts = Json::array();
  written.push_back({"grounding_receipt", BundleFile("grounding_receipt"), "the version tuple, stage of evidence and replay hashes (docs/formats/receipt.md)", 1});
  std::sort(written.begin(), written.end(), [](const Artifact& a, const Artifact& b) {
    const auto& n = BundleArtifacts();
    return std::find(n.begin(), n.end(), a.name) < std::find(n.begin(), n.end(), b.name);
  });
  for (const Artifact& a : written) {
    std::ifstream in(out_dir + "/" + a.file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    Json e;
    e["artifact"] = a.name;
    e["file"] = a.file;
    e["sha256"] = Sha256Hex(s.str());
    e["bytes"] = s.str().size();
    e["records"] = a.records;
    e["what"] = a.what;
    artifacts.push_back(e);
  }
  index["artifacts"] = artifacts;
  WriteFileAtomic(out_dir + "/" + kBundleIndex, index.dump(2) + "\n");
}

}  // namespace groundcell::cli
