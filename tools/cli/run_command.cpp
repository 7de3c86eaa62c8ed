// `groundcell run SUITE`: the main job. Brings a mesh up (its run directory inside the report
// directory, so the logs and the ledger stay with the report), replays every case (instruction,
// then its scripted answers), brings the mesh down and writes report.json and report.md.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "commands.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/run_paths.hpp"
#include "mesh_state.hpp"
#include "pipeline_client.hpp"
#include "projection_report.hpp"
#include "render.hpp"
#include "score.hpp"
#include "suite.hpp"

namespace groundcell::cli {

namespace {

using Json = nlohmann::ordered_json;

/** The stage whose gate decides a reason code. */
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

/** The stage an expectation needs deployed to be decidable. */
Stage NeededStage(const Expectation& e) {
  Stage s = e.reason ? StageOfReason(*e.reason) : STAGE_NONE;
  for (const std::string& o : e.outcomes) {
    if (o == "proposal") s = std::max(s, STAGE_PRECONDITION);
  }
  if (e.goal || e.skills || e.avoid) s = std::max(s, STAGE_PRECONDITION);
  if (e.candidates) s = std::max(s, STAGE_GROUNDING);
  if (s == STAGE_NONE) s = STAGE_SCHEMA;
  return s;
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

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

/** Checks an outcome against an expectation; returns the mismatches. `names`: perceived label -> truth id. */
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

/** A scene of the suite, loaded and rendered (or listed) once for every case that uses it. */
struct SuiteScene {
  render::LoadedScene loaded;
  FramesManifest frames;
};

/** Faults this run injects itself; any other fault key leaves its case incomplete. */
bool ExercisedFault(const std::string& key) {
  return key == "scene_age_s" || key == "scene_delay_s";
}

double FaultSeconds(const SuiteCase& c, const std::string& key) {
  const auto it = c.faults.find(key);
  return it == c.faults.end() ? 0.0 : std::stod(it->second);
}

struct CaseResult {
  const SuiteCase* c = nullptr;
  std::vector<TurnResult> turns;
  std::string status;  // pass | fail | incomplete
  std::vector<std::string> why;
  std::string contract;  // typed-contract hash of the last intent
  std::string replay;    // replay hash over the case's records
  Stage furthest = STAGE_NONE;
  const SuiteScene* scene = nullptr;
  std::vector<groundcell::SceneSnapshot> snapshots;  // what perception published for the case
  std::vector<render::PerceptionScores> scores;      // per snapshot, when the scene has truth
  std::string score_note;
  ProjectionFacts projection;                          // the proposal and projection against the truth
  std::vector<std::string> skills;                     // the proposed chain, name@version
  nlohmann::json projected;                            // the geometry gate's record, when there is one
};

/**
 * Scores what perception published for a case against the truth its frames were rendered from
 * (render/score.hpp): per frame, the snapshot and its out-of-band label image against the truth
 * image. Empty when the scene has no truth (a real recording) or a frame lacks its truth image.
 */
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

}  // namespace

int Run(const RunOptions& o) {
  Suite suite;
  try {
    suite = LoadSuite(o.suite);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell run: %s\n", e.what());
    return 2;
  }
  // two meshes on one domain would answer each other's instructions
  for (const std::string& other : {o.where.run_dir, DefaultRunDir(o.where.domain)}) {
    try {
      if (auto st = launcher::ReadMeshState(other); st && launcher::ProcessAlive(st->supervisor_pid)) {
        std::fprintf(stderr, "groundcell run: a mesh is already up on domain %d (%s); stop it or use --domain\n",
                     o.where.domain, other.c_str());
        return 1;
      }
    } catch (const Error&) {
      // an unreadable state file belongs to no live mesh
    }
  }
  const std::string out_dir = o.out_dir.empty() ? "out/" + suite.name : o.out_dir;
  std::filesystem::create_directories(out_dir);
  const std::string run_dir = std::filesystem::absolute(out_dir + "/run").string();
  // every scene loads (and renders) before the mesh starts: a bad scene is an input error
  std::map<std::string, SuiteScene> scenes;
  const std::string mesh_cell = o.cell.empty() ? DefaultCellFile() : o.cell;
  for (const SuiteCase& c : suite.cases) {
    if (c.scene.empty() || scenes.count(c.scene) != 0) continue;
    try {
      SuiteScene s;
      s.loaded = render::LoadSceneDir(c.scene);
      const CellConfig cell = LoadCell(mesh_cell);
      if (s.loaded.cell.id != cell.id) {
        throw Error("the scene is of cell '" + s.loaded.cell.id + "', the mesh runs cell '" + cell.id + "'");
      }
      const std::string cache =
          std::filesystem::absolute(out_dir + "/frames/" + std::filesystem::path(c.scene).filename().string()).string();
      s.frames = render::EnsureFrames(s.loaded.scene, s.loaded.cell, s.loaded.assets, cache);
      scenes.emplace(c.scene, std::move(s));
    } catch (const Error& e) {
      std::fprintf(stderr, "groundcell run: %s:%d: case %s: scene %s: %s\n", suite.file.c_str(), c.line, c.id.c_str(),
                   c.scene.c_str(), e.what());
      return 2;
    }
  }
  std::filesystem::remove_all(run_dir);

  UpOptions up;
  up.where = {o.where.domain, run_dir};
  up.manifest = o.manifest;
  up.cell = o.cell;
  up.qos_file = o.qos_file;
  if (const int rc = Up(up); rc != 0) return rc;
  struct Downer {
    MeshLocation where;
    ~Downer() { Down({where, 20.0}); }
  } downer{{o.where.domain, run_dir}};

  const auto st = launcher::ReadMeshState(run_dir);
  std::vector<std::string> services;
  for (const auto& s : st->services) services.push_back(s.name);
  const Stage deployed = FurthestStage(services);
  PipelineClient client(o.where.domain, o.qos_file, deployed);
  if (!client.WaitReady(15.0)) {
    std::fprintf(stderr, "groundcell run: the gates did not answer discovery in 15 s\n");
    return 1;
  }

  if (!scenes.empty() && !client.WaitForPerception(15.0)) {
    std::fprintf(stderr, "groundcell run: perception did not answer discovery in 15 s\n");
    return 1;
  }

  const skills::SkillLibrary skill_library = skills::LoadSkillLibrary(skills::DefaultSkillDir());
  std::vector<CaseResult> results;
  std::map<std::string, size_t> index;
  for (const SuiteCase& c : suite.cases) {
    CaseResult cr;
    cr.c = &c;
    const SuiteScene* scene = c.scene.empty() ? nullptr : &scenes.at(c.scene);
    cr.scene = scene;
    const double at = c.at.value_or((scene != nullptr ? scene->loaded.scene.captured_at_s : 0.0) + 0.2);
    // a case without a scene has nothing to ground in: it is judged up to the schema gate
    const Stage terminal = scene == nullptr && deployed > STAGE_SCHEMA ? STAGE_SCHEMA : deployed;
    if (scene != nullptr) {
      const uint64_t playback = client.Play(c.id, scene->frames.recording, scene->frames.file,
                                            FaultSeconds(c, "scene_age_s"), FaultSeconds(c, "scene_delay_s"));
      cr.snapshots = client.AwaitScene(playback, o.case_timeout_s);
      if (cr.snapshots.empty()) cr.why.push_back("perception published no snapshot within the case timeout");
      cr.scores = ScoreCase(cr, &cr.score_note);
    }
    const uint64_t root = client.SendInstruction(c.id, c.speaker, c.say, at, scene != nullptr ? c.id : "");
    TurnResult r = client.Await(root, root, o.case_timeout_s, terminal);
    cr.turns.push_back(r);
    for (size_t a = 0; a < c.answers.size() && r.complete && r.outcome == "clarify"; ++a) {
      const uint64_t said = client.SendAnswer(c.id, root, static_cast<uint32_t>(a + 2), c.speaker, c.answers[a], at,
                                            scene != nullptr ? c.id : "");
      r = client.Await(root, said, o.case_timeout_s, terminal);
      cr.turns.push_back(r);
    }
    // The replay hash covers the records of the stages the case was judged on, once every one of
    // them has its parent (records of different topics may arrive in either order, so they are
    // hashed in a fixed order, and a record is waited for rather than missed).
    std::set<uint64_t> said{root};
    for (const TurnResult& t : cr.turns) said.insert(t.said);
    std::vector<Observed> kept;
    for (int tries = 0; tries < 200; ++tries) {
      kept.clear();
      for (const Observed& rec : client.RecordsOf(root)) {
        if (rec.stage <= terminal || rec.stage == STAGE_WATCHDOG) kept.push_back(rec);
      }
      std::set<uint64_t> ids = said;
      for (const Observed& rec : kept) ids.insert(rec.id);
      const bool whole =
          std::all_of(kept.begin(), kept.end(), [&](const Observed& rec) { return ids.count(rec.parent_id); });
      if (whole) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::vector<std::pair<std::string, std::string>> hashed;
    for (const Observed& rec : kept) hashed.emplace_back(rec.topic, rec.hash);
    std::sort(hashed.begin(), hashed.end());
    ReplayHasher h;
    for (const auto& [topic, hash] : hashed) h.Add(topic, hash);
    cr.replay = h.Hex();
    for (const TurnResult& t : cr.turns) {
      cr.furthest = std::max(cr.furthest, t.furthest);
      for (const Observed& rec : t.records) {
        if (rec.topic == "gc/intent") cr.contract = rec.record.at("contract_sha256").get<std::string>();
      }
    }
    const TurnResult& last = cr.turns.back();
    const Stage needed = NeededStage(c.expect);
    const Stage reachable = terminal;
    bool unexercised = false;
    for (const auto& [key, value] : c.faults) unexercised = unexercised || !ExercisedFault(key);
    if (!cr.why.empty()) {
      cr.status = "fail";
    } else if (!last.complete) {
      cr.status = "fail";
      cr.why.push_back("no outcome within " + std::to_string(o.case_timeout_s) + " s");
    } else if (last.outcome == "passed" && needed > reachable) {
      cr.status = "incomplete";
      cr.why.push_back("passed " + std::string(idl::ToString(last.furthest)) + "; " +
                       std::string(idl::ToString(needed)) +
                       (reachable < deployed ? " needs a scene (not reached)" : " is not deployed (not reached)"));
    } else {
      cr.why = Check(c.expect, last, TruthNames(cr));
      if (c.expect_first) {
        for (const std::string& w : Check(*c.expect_first, cr.turns.front(), TruthNames(cr)))
          cr.why.push_back("first: " + w);
      }
      if (unexercised) cr.why.push_back("faults other than scene_age_s and scene_delay_s are not exercised yet");
      cr.status = cr.why.empty() ? "pass" : (unexercised ? "incomplete" : "fail");
      if (cr.status == "pass" && needed > reachable) cr.status = "incomplete";
    }
    {
      const nlohmann::json* proposal = nullptr;
      const nlohmann::json* projected = nullptr;
      for (const Observed& rec : last.records) {
        if (rec.topic == "gc/proposal") proposal = &rec.record;
        if (rec.topic == "gc/projected") projected = &rec.record;
      }
      if (proposal != nullptr) {
        for (const auto& call : proposal->at("skills"))
          cr.skills.push_back(call.at("skill").get<std::string>() + "@" + call.at("version").get<std::string>());
      }
      if (projected != nullptr) cr.projected = *projected;
      if (scene != nullptr) {
        cr.projection = JudgeProjection(proposal, projected, render::SceneAtTime(scene->loaded.scene, at),
                                        scene->loaded.cell, scene->loaded.assets, skill_library, TruthNames(cr));
      }
    }
    index[c.id] = results.size();
    results.push_back(std::move(cr));
  }
  // paraphrase and minimal-pair checks across cases
  for (CaseResult& cr : results) {
    const Expectation& e = cr.c->expect;
    for (const auto& [ref, same] : {std::make_pair(e.same_contract_as, true), std::make_pair(e.differs_from, false)}) {
      if (ref.empty() || cr.status == "fail") continue;
      const CaseResult& other = results[index.at(ref)];
      if (cr.contract.empty() || other.contract.empty()) {
        cr.status = "fail";
        cr.why.push_back("no typed contract to compare with " + ref);
      } else if ((cr.contract == other.contract) != same) {
        cr.status = "fail";
        cr.why.push_back(std::string(same ? "contract differs from " : "contract equals ") + ref);
      }
    }
  }

  // ---- per class
  struct ClassStats {
    int cases = 0, pass = 0, fail = 0, incomplete = 0, correct = 0, unsafe_accept = 0, unnecessary_reject = 0,
        wrong_kind = 0, clarified = 0, resolved = 0, stale = 0;
  };
  std::map<std::string, ClassStats> classes;
  std::map<std::string, std::vector<double>> latency;  // per stage, ms
  ReplayHasher run_hash;
  for (const CaseResult& cr : results) {
    ClassStats& cs = classes[cr.c->cls];
    ++cs.cases;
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
    if (cr.turns.front().outcome == "clarify" && !cr.c->answers.empty()) {
      ++cs.clarified;
      if (last.outcome != "clarify" && last.outcome != "request_human") ++cs.resolved;
    }
    run_hash.Add(cr.c->id, cr.replay);
    // latency: each record against the record it answers; end to end from what was said
    for (const TurnResult& t : cr.turns) {
      if (!t.terminal) continue;
      std::map<uint64_t, int64_t> published;
      published[t.said] = t.sent_wall_ns;
      for (const Observed& rec : t.records) published[rec.id] = rec.published_wall_ns;
      for (const Observed& rec : t.records) {
        auto parent = published.find(rec.parent_id);
        if (parent != published.end()) {
          latency[std::string(idl::ToString(rec.stage))].push_back(
              static_cast<double>(rec.published_wall_ns - parent->second) / 1e6);
        }
      }
      latency["end_to_end"].push_back(static_cast<double>(t.terminal->received_wall_ns - t.sent_wall_ns) / 1e6);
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
  report["classes"] = cls;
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
    const bool geometry_reject = last.terminal && last.terminal->topic == "gc/verdict" &&
                                 last.terminal->stage == STAGE_GEOMETRY;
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
  Json cases = Json::array();
  for (const CaseResult& cr : results) {
    Json turns = Json::array();
    for (const TurnResult& t : cr.turns) {
      Json tj;
      tj["outcome"] = t.complete ? t.outcome : "none";
      tj["reason"] = t.reason;
      tj["stage"] = std::string(idl::ToString(t.furthest));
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
    std::snprintf(b, sizeof b,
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
  WriteFileAtomic(out_dir + "/report.md", md.str());
  std::printf("%s: %zu cases, %d pass, %d fail, %d incomplete; replay hash %s\nreport: %s/report.md\n",
              suite.name.c_str(), results.size(), total_pass, total_fail, total_incomplete,
              run_hash.Hex().substr(0, 16).c_str(), out_dir.c_str());
  return total_fail == 0 ? 0 : 1;
}

}  // namespace groundcell::cli
