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

#include <optional>

#include "case_check.hpp"
#include "case_fault.hpp"
#include "commands.hpp"
#include "fault_injection.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/run_paths.hpp"
#include "manifest.hpp"
#include "mesh_state.hpp"
#include "pipeline_client.hpp"
#include "bundle.hpp"
#include "html_report.hpp"
#include "receipt.hpp"
#include "run_report.hpp"
#include "scripted_console.hpp"
#include "suite.hpp"

namespace groundcell::cli {

namespace {

/** The service whose snapshots are a case's observation (deploy/cell.yaml). */
constexpr const char* kCameraService = "perception";

}  // namespace

int Run(const RunOptions& o) {
  Suite suite;
  std::vector<std::string> services;  // the whole deployment, on this host and others
  bool starts_some = false;           // `--services none`: every service runs on other hosts
  try {
    suite = LoadSuite(o.suite);
    const launcher::Manifest manifest = launcher::LoadManifest(o.manifest);
    services = HostShare(manifest, {});
    starts_some = !HostShare(manifest, o.services).empty();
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
  // a case's scene, and the scene observed again during its approval review
  std::vector<std::pair<const SuiteCase*, std::string>> scene_dirs;
  for (const SuiteCase& c : suite.cases) {
    if (!c.scene.empty()) scene_dirs.emplace_back(&c, c.scene);
    if (!c.approve.scene.empty()) scene_dirs.emplace_back(&c, c.approve.scene);
  }
  double approval_timeout_s = 0;
  CellConfig run_cell;  // the mesh's cell
  try {
    run_cell = LoadCell(mesh_cell);
    approval_timeout_s = run_cell.approval_timeout_s;
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell run: %s\n", e.what());
    return 2;
  }
  for (const auto& [case_of, dir] : scene_dirs) {
    const SuiteCase& c = *case_of;
    if (scenes.count(dir) != 0) continue;
    try {
      SuiteScene s;
      s.loaded = render::LoadSceneDir(dir);
      const CellConfig cell = LoadCell(mesh_cell);
      if (s.loaded.cell.id != cell.id) {
        throw Error("the scene is of cell '" + s.loaded.cell.id + "', the mesh runs cell '" + cell.id + "'");
      }
      const std::string cache =
          std::filesystem::absolute(out_dir + "/frames/" + std::filesystem::path(dir).filename().string()).string();
      s.frames = render::EnsureFrames(s.loaded.scene, s.loaded.cell, s.loaded.assets, cache);
      scenes.emplace(dir, std::move(s));
    } catch (const Error& e) {
      std::fprintf(stderr, "groundcell run: %s:%d: case %s: scene %s: %s\n", suite.file.c_str(), c.line, c.id.c_str(),
                   dir.c_str(), e.what());
      return 2;
    }
  }
  std::filesystem::remove_all(run_dir);

  UpOptions up;
  up.where = o.where;
  up.where.run_dir = run_dir;
  up.pki_dir = o.where.pki_dir;
  up.insecure = o.where.insecure;
  up.consoles = {o.approver};
  up.manifest = o.manifest;
  up.cell = o.cell;
  up.qos_file = o.qos_file;
  up.services = o.services;
  // perception may read what this run gives it: its frames and the suite's scenes
  std::filesystem::create_directories(out_dir + "/frames");
  up.frame_roots.push_back(std::filesystem::absolute(out_dir + "/frames").string());
  for (const auto& [dir, scene] : scenes) up.frame_roots.push_back(std::filesystem::absolute(dir).string());
  if (starts_some) {
    if (const int rc = Up(up); rc != 0) return rc;
  }
  struct Downer {
    MeshLocation where;
    bool up;
    ~Downer() {
      if (up) Down({where, 20.0});
    }
  } downer{up.where, starts_some};

  std::vector<std::string> local;  // this host's share, which `up` saw beating
  if (starts_some) {
    const auto st = launcher::ReadMeshState(run_dir);
    for (const auto& s : st->services) local.push_back(s.name);
  }
  const Stage deployed = FurthestStage(services);
  MeshLocation mesh = o.where;
  mesh.run_dir = run_dir;
  PipelineClient client(o.where.domain, o.qos_file, deployed, ClientIdentity(mesh, "cli"));
  // the other hosts' services must be up too: each is heard beating before the first case
  for (const std::string& s : services) {
    if (std::find(local.begin(), local.end(), s) != local.end()) continue;
    if (!client.AwaitHeartbeat(s, 0, 30.0)) {
      std::fprintf(stderr, "groundcell run: %s, which runs on another host (not in --services), sent no heartbeat in 30 s\n",
                   s.c_str());
      return 1;
    }
  }
  if (!client.WaitReady(15.0, services)) {
    std::fprintf(stderr, "groundcell run: the gates did not answer discovery in 15 s (%s)\n", client.Unmatched().c_str());
    return 1;
  }

  if (!scenes.empty() && !client.WaitForPerception(15.0)) {
    std::fprintf(stderr, "groundcell run: perception did not answer discovery in 15 s\n");
    return 1;
  }
  // the scripted console decides each case's approval requests as its `approve:` says
  std::unique_ptr<console::ScriptedConsole> approvals;
  if (deployed >= STAGE_APPROVAL) {
    approvals = std::make_unique<console::ScriptedConsole>(
        o.where.domain, o.qos_file, o.approver, [&](const std::string& dialogue, const std::string& dir) {
          const SuiteScene& again = scenes.at(dir);
          const uint64_t playback = client.Play(dialogue, again.frames.recording, again.frames.file, 0, 0, 2);
          client.AwaitScene(playback, o.case_timeout_s);
        },
        ClientIdentity(mesh, "console-" + o.approver).pki_dir);
    if (!approvals->WaitReady(15.0)) {
      std::fprintf(stderr, "groundcell run: the approval gate did not answer the scripted console's discovery in 15 s\n");
      return 1;
    }
  }
  std::printf("mesh ready: %zu services, %zu of them on other hosts\n", services.size(), services.size() - local.size());
  std::fflush(stdout);

  // every fault names a service of this deployment
  for (const SuiteCase& c : suite.cases) {
    if (!c.fault || c.fault->service.empty()) continue;
    const bool here = std::find(local.begin(), local.end(), c.fault->service) != local.end();
    if (!here && std::find(services.begin(), services.end(), c.fault->service) != services.end()) {
      std::fprintf(stderr,
                   "groundcell run: %s:%d: case %s: faults: '%s' runs on another host; a run injects faults only "
                   "into the services it started (--services)\n",
                   suite.file.c_str(), c.fault->line, c.id.c_str(), c.fault->service.c_str());
      return 2;
    }
    if (!here) {
      std::string names;
      for (const auto& n : services) names += (names.empty() ? "" : ", ") + n;
      std::fprintf(stderr, "groundcell run: %s:%d: case %s: faults: no service '%s' in the deployment (%s)\n",
                   suite.file.c_str(), c.fault->line, c.id.c_str(), c.fault->service.c_str(), names.c_str());
      return 2;
    }
  }
  FaultInjector inject(run_dir);
  // the cases' execution faults, for the controller stub to read when it accepts their Sent
  {
    std::map<std::string, ExecutionFault> exec;
    for (const SuiteCase& c : suite.cases) {
      if (c.execution_fault.fail_step != 0 || c.execution_fault.overrun_step != 0) exec[c.id] = c.execution_fault;
    }
    if (!exec.empty()) {
      if (std::find(local.begin(), local.end(), "controller_stub") == local.end()) {
        std::fprintf(stderr, "groundcell run: the suite injects execution faults, and no controller_stub runs on this host\n");
        return 2;
      }
      WriteExecutionFaults(ExecutionFaultsFile(run_dir), exec);
    }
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
    // The scene is observed just before the instruction, as by a live camera, so a fault timed
    // before the instruction comes first; a fault on the camera itself (perception) comes after
    // the observation, which then ages while the camera is down.
    std::optional<CaseFaultRun> fault;
    if (c.fault) fault.emplace(*c.fault, inject, client, o.case_timeout_s, local.size() < services.size());
    const bool camera_fault = c.fault && c.fault->service == kCameraService;
    if (fault && !camera_fault) fault->BeforeInstruction();
    if (scene != nullptr) {
      const uint64_t playback =
          client.Play(c.id, scene->frames.recording, scene->frames.file, c.scene_age_s, c.scene_delay_s);
      cr.snapshots = client.AwaitScene(playback, o.case_timeout_s);
      if (cr.snapshots.empty()) cr.why.push_back("perception published no snapshot within the case timeout");
      cr.scores = ScoreCase(cr, &cr.score_note);
    }
    if (fault && camera_fault) fault->BeforeInstruction();
    // a proposal waits for the person (the scripted console) up to the approval timeout
    double timeout_s = o.case_timeout_s;
    if (approvals) {
      approvals->Expect(c.id, c.approve);
      timeout_s += approval_timeout_s + c.approve.after_s + 1.0;
    }
    const int64_t said_wall_ns = WallNowNs();
    const uint64_t root = client.SendInstruction(c.id, c.speaker, c.say, at, scene != nullptr ? c.id : "");
    if (fault) fault->AfterInstruction(root, said_wall_ns);
    TurnResult r = client.Await(root, root, timeout_s, terminal);
    cr.turns.push_back(r);
    for (size_t a = 0; a < c.answers.size() && r.complete && r.outcome == "clarify"; ++a) {
      const uint64_t said = client.SendAnswer(c.id, root, static_cast<uint32_t>(a + 2), c.speaker, c.answers[a], at,
                                            scene != nullptr ? c.id : "");
      r = client.Await(root, said, timeout_s, terminal);
      cr.turns.push_back(r);
    }
    if (fault) {
      cr.fault = fault->Finish();
      fault.reset();
      // a restarted service is a new participant: the next case starts once the path is whole again
      if (!client.WaitReady(15.0, services)) {
        cr.why.push_back("the gates did not answer discovery within 15 s after the fault (" + client.Unmatched() + ")");
      }
    }
    // a late decision comes after the turn ended, and belongs to this case: wait for it, and for
    // the approval gate's audit of every decision the console made
    if (approvals) {
      approvals->Settle(c.id, approval_timeout_s + c.approve.after_s + 2.0);
      std::set<uint64_t> decided;
      for (const auto& a : approvals->ActedOn(c.id)) {
        if (a.decision != 0) decided.insert(a.decision);
      }
      for (int tries = 0; tries < 200 && !decided.empty(); ++tries) {
        for (const Observed& rec : client.RecordsOf(root)) {
          if (rec.topic == "gc/approval_audit") decided.erase(rec.record.at("decision_id").get<uint64_t>());
        }
        if (!decided.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    // the replay hash covers the records of the stages the case was judged on
    std::set<uint64_t> said{root};
    for (const TurnResult& t : cr.turns) said.insert(t.said);
    const std::vector<Observed> kept = client.JudgedRecords(root, said, terminal);
    cr.replay = CaseReplayHash(kept, terminal);
    for (const TurnResult& t : cr.turns) {
      cr.furthest = std::max(cr.furthest, t.furthest);
      for (const Observed& rec : t.records) {
        if (rec.topic == "gc/intent") cr.contract = rec.record.at("contract_sha256").get<std::string>();
      }
    }
    const TurnResult& last = cr.turns.back();
    const Stage needed = NeededStage(c.expect);
    const Stage reachable = terminal;
    // a fault that was not injected leaves the case unjudged: incomplete when the run cannot inject
    // that kind yet (drop), a failure when it should have been injected and was not
    const bool unexercised = cr.fault && !cr.fault->injected && cr.fault->spec.kind == "drop";
    if (cr.fault && !cr.fault->injected && !unexercised) cr.why.push_back("fault " + cr.fault->note);
    if (cr.fault && cr.fault->injected && !cr.fault->recovery_ms) cr.why.push_back(cr.fault->note);
    if (!cr.why.empty()) {
      cr.status = "fail";
    } else if (!last.complete) {
      cr.status = "fail";
      cr.why.push_back("no outcome within " + std::to_string(timeout_s) + " s");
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
      if (unexercised) cr.why.push_back("fault " + cr.fault->note);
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
    if (approvals) cr.approvals = approvals->ActedOn(c.id);
    cr.records = client.RecordsOf(root);
    for (const Observed& rec : cr.records) {  // what execution made of the projection
      if (rec.topic != "gc/executed" || cr.projected.is_null()) continue;
      const std::string state = rec.record.at("state");
      if (state == "executed" || state == "failed") {
        cr.executed_delta = PlannedVersusExecuted(cr.projected, rec.record, run_cell);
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

  const RunTotals totals = WriteRunReport(suite, results, services, deployed, out_dir);
  {
    RunInputs inputs;
    inputs.suite = o.suite;
    inputs.cell = mesh_cell;
    inputs.manifest = o.manifest;
    inputs.qos_file = o.qos_file;
    for (const auto& [dir, scene] : scenes) {
      inputs.scene_dirs.push_back(dir);
      inputs.frame_files.push_back(scene.frames.file);
      for (const ManifestFrame& f : scene.frames.frames) {
        for (const std::string* p : {&f.rgb, &f.depth, &f.cloud, &f.truth}) {
          if (!p->empty()) inputs.frame_files.push_back(*p);
        }
      }
    }
    inputs.services = o.services;
    inputs.insecure = o.where.insecure;
    inputs.approver = o.approver;
    inputs.case_timeout_s = o.case_timeout_s;
    try {
      WriteReceipt(inputs, suite, results, totals.replay_hash, deployed, out_dir);
    } catch (const Error& e) {
      std::fprintf(stderr, "groundcell run: the grounding receipt: %s\n", e.what());
      return 1;
    }
    try {
      WriteBundle(suite, results, totals.report, LoadAssetLibrary(DefaultAssetDir()), out_dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "groundcell run: the evidence bundle: %s\n", e.what());
      return 1;
    }
    try {
      WriteHtmlReport(suite, results, totals.report, out_dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "groundcell run: report.html: %s\n", e.what());
      return 1;
    }
  }
  std::printf("%s: %zu cases, %d pass, %d fail, %d incomplete; replay hash %s\nreport: %s/report.md\n",
              suite.name.c_str(), results.size(), totals.pass, totals.fail, totals.incomplete,
              totals.replay_hash.substr(0, 16).c_str(), out_dir.c_str());
  return totals.fail == 0 ? 0 : 1;
}

}  // namespace groundcell::cli
