#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/ids.hpp"
#include "mesh_state.hpp"
#include "pipeline_client.hpp"
#include "render.hpp"

namespace groundcell::cli {

namespace {

std::string DialogueFile(const std::string& run_dir, const std::string& dialogue) {
  std::string safe;
  for (char c : dialogue) safe.push_back(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_');
  return run_dir + "/dialogues/" + safe + ".json";
}

/** A live camera's observations of a scene get takes from here on (answers use take = turn + 1). */
constexpr uint32_t kLiveTakes = 100000;
/** How often a live camera observes the scene again, well inside any instance freshness limit. */
constexpr double kLivePeriodS = 0.3;

}  // namespace

int Say(const SayOptions& options) {
  SayOptions o = options;
  if (o.text == "-") {  // read the text from standard input: any bytes, any size
    std::string all;
    char buf[65536];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) all.append(buf, n);
    o.text = std::move(all);
  }
  std::optional<launcher::MeshState> st;
  try {
    st = launcher::ReadMeshState(o.where.run_dir);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell say: %s\n", e.what());
    return 1;
  }
  if (!st || !launcher::ProcessAlive(st->supervisor_pid)) {
    std::fprintf(stderr, "groundcell say: no mesh is up on domain %d; run groundcell up first\n", o.where.domain);
    return 1;
  }
  // an answer continues a dialogue said before: its state, and its scene, seen again now (as a
  // live camera would see it) so that the answer is judged on a current observation
  nlohmann::json said_before;
  if (o.answer) {
    const std::string file = DialogueFile(o.where.run_dir, o.dialogue);
    std::ifstream in(file);
    if (o.dialogue.empty() || !in) {
      std::fprintf(stderr, "groundcell say: no dialogue '%s' to answer in (say an instruction with --dialogue)\n",
                   o.dialogue.c_str());
      return 2;
    }
    said_before = nlohmann::json::parse(in, nullptr, false);
    if (said_before.is_discarded() || !said_before.is_object() || !said_before.contains("root") ||
        !said_before.contains("turn") || !said_before.at("root").is_number_unsigned() ||
        !said_before.at("turn").is_number_unsigned()) {
      std::fprintf(stderr, "groundcell say: %s: unreadable dialogue state\n", file.c_str());
      return 1;
    }
    if (o.scene.empty()) o.scene = said_before.value("scene", std::string());
  }
  if (!o.scene.empty() && !std::filesystem::is_directory(o.scene)) {
    std::fprintf(stderr, "groundcell say: %s: no such scene directory\n", o.scene.c_str());
    return 2;
  }
  // the scene is loaded (and rendered, if it has no frames) before anything is said
  std::optional<FramesManifest> frames;
  double said_at = 0.0;
  if (!o.scene.empty()) {
    try {
      const render::LoadedScene loaded = render::LoadSceneDir(o.scene);
      frames = render::EnsureFrames(loaded.scene, loaded.cell, loaded.assets,
                                    o.where.run_dir + "/frames/" + std::filesystem::path(o.scene).filename().string());
      said_at = loaded.scene.captured_at_s + 0.2;
    } catch (const Error& e) {
      std::fprintf(stderr, "groundcell say: scene %s: %s\n", o.scene.c_str(), e.what());
      return 2;
    }
  }
  std::vector<std::string> services;
  for (const auto& s : st->services) services.push_back(s.name);
  const Stage furthest = FurthestStage(services);
  if (furthest < STAGE_SCHEMA) {
    std::fprintf(stderr, "groundcell say: the mesh on domain %d has no schema gate\n", o.where.domain);
    return 1;
  }
  // a gate that is not up closes the path: say so at once rather than wait in discovery
  {
    const Stage needed = frames || o.answer ? furthest : std::min(furthest, STAGE_SCHEMA);
    const int64_t now = WallNowNs();
    for (const auto& s : st->services) {
      const Stage stage = StageOfService(s.name);
      const bool on_path = (stage != STAGE_NONE && stage <= needed) || (s.name == "perception" && frames);
      if (!on_path) continue;
      if (s.state != "running" || !launcher::HeartbeatCurrent(s, now)) {
        std::string why = s.state;
        if (s.state == "running") {
          char b[64];
          std::snprintf(b, sizeof b, "no heartbeat for %.1f s", static_cast<double>(now - s.last_heartbeat_wall_ns) / 1e9);
          why = b;
        } else if (!s.last_exit.empty()) {
          why += ", last " + s.last_exit;
        }
        std::fprintf(stderr, "groundcell say: %s is not up (%s); the path is closed\n", s.name.c_str(), why.c_str());
        return 1;
      }
    }
  }
  const std::string dialogue =
      o.dialogue.empty() ? "say-" + std::to_string(std::chrono::system_clock::now().time_since_epoch().count())
                         : o.dialogue;
  PipelineClient client(o.where.domain, o.qos_file, furthest, ClientIdentity(o.where, o.identity));
  if (!client.WaitReady(10.0, services)) {
    std::fprintf(stderr, "groundcell say: the language proposer and schema gate did not answer discovery in 10 s (%s)\n",
                 client.Unmatched().c_str());
    return 1;
  }
  if (frames) {
    if (!client.WaitForPerception(10.0)) {
      std::fprintf(stderr, "groundcell say: perception did not answer discovery in 10 s\n");
      return 1;
    }
    const uint32_t take = o.answer ? said_before.at("turn").get<uint32_t>() + 1 : 1;
    const uint64_t playback = client.Play(dialogue, frames->recording, frames->file, 0.0, 0.0, take);
    if (client.AwaitScene(playback, o.timeout_s).empty()) {
      std::fprintf(stderr, "groundcell say: perception published no snapshot of %s within %.0f s\n", o.scene.c_str(),
                   o.timeout_s);
      return 1;
    }
  }
  // an instruction without a scene has nothing to ground in: it ends at the schema gate
  const Stage terminal = frames || o.answer ? furthest : std::min(furthest, STAGE_SCHEMA);
  const std::string file = DialogueFile(o.where.run_dir, dialogue);
  Stage terminal_answer = furthest;
  uint64_t root = 0;
  uint64_t said = 0;
  uint32_t turn = 1;
  std::string scene_ref;  // the dialogue's scene session, kept for its answers
  if (o.answer) {
    const nlohmann::json& d = said_before;
    root = d.at("root").get<uint64_t>();
    turn = d.at("turn").get<uint32_t>() + 1;
    said_at = d.value("said_at", 0.0);
    terminal_answer = d.value("grounded", false) ? furthest : std::min(furthest, STAGE_SCHEMA);
    scene_ref = d.value("scene_ref", std::string());
    said = client.SendAnswer(dialogue, root, turn, o.speaker, o.text, said_at, scene_ref,
                             d.value("question", uint64_t{0}));
  } else {
    scene_ref = frames ? dialogue : "";
    root = client.SendInstruction(dialogue, o.speaker, o.text, said_at, scene_ref);
    said = root;
  }
  std::filesystem::create_directories(std::filesystem::path(file).parent_path());
  nlohmann::json state{{"root", root},
                       {"turn", turn},
                       {"said_at", said_at},
                       {"scene_ref", scene_ref},
                       {"scene", frames ? std::filesystem::absolute(o.scene).string() : ""},
                       {"grounded", frames.has_value() || (o.answer && terminal_answer == furthest)}};
  WriteFileAtomic(file, state.dump() + "\n");
  const Stage judged = o.answer ? terminal_answer : terminal;
  TurnResult r = client.Await(root, said, o.timeout_s, std::min(judged, STAGE_GEOMETRY));
  std::optional<Observed> request;  // the approval request of a projection
  if (judged >= STAGE_APPROVAL && r.complete && r.outcome == "proposal" && r.terminal) {
    // a projection waits for a person at an approval console, up to the cell's approval timeout
    double approval_timeout_s = 0;
    try {
      approval_timeout_s = LoadCell(st->cell.empty() ? DefaultCellFile() : st->cell).approval_timeout_s;
    } catch (const Error& e) {
      std::fprintf(stderr, "groundcell say: %s\n", e.what());
      return 1;
    }
    for (int tries = 0; tries < 200 && !request; ++tries) {
      for (const Observed& rec : client.RecordsOf(root)) {
        if (rec.topic == "gc/approval_request" && rec.parent_id == r.terminal->id) request = rec;
      }
      if (!request) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (request) {
      std::fprintf(stderr, "groundcell say: projected; approval request %s (content %s) is open for %.0f s at the console%s\n",
                   HexU64(request->id).c_str(), request->record.at("content_sha256").get<std::string>().substr(0, 12).c_str(),
                   approval_timeout_s, o.wait_approval ? "; waiting for its decision" : "");
    }
    if (o.wait_approval) {
      // with a live camera, the scene is observed again while the person decides, as a cell's
      // camera keeps observing, so that the evidence still holds when they decide
      const auto end = std::chrono::steady_clock::now() +
                       std::chrono::duration<double>(o.timeout_s + approval_timeout_s);
      uint32_t take = kLiveTakes;
      for (;;) {
        const double left = std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
        r = client.Await(root, said, std::max(0.0, o.live && frames ? std::min(left, kLivePeriodS) : left), judged);
        if (r.complete || left <= kLivePeriodS || !(o.live && frames)) break;
        client.Play(dialogue, frames->recording, frames->file, 0.0, 0.0, ++take);
      }
    }
  }
  if (const uint64_t forged = client.Forgeries(); forged > 0) {
    std::fprintf(stderr, "groundcell say: ignored %llu records that were not what their gate signed (docs/security.md)\n",
                 static_cast<unsigned long long>(forged));
  }
  if (r.complete && r.outcome == "clarify" && r.terminal) {
    // the question an answer replies to, even when no writer still has it (restarts)
    state["question"] = r.terminal->id;
    WriteFileAtomic(file, state.dump() + "\n");
  }
  if (!r.complete) {
    std::fprintf(stderr, "groundcell say: no outcome within %.0f s (furthest stage reached: %s)\n", o.timeout_s,
                 std::string(idl::ToString(r.furthest)).c_str());
    return 1;
  }
  nlohmann::ordered_json out;
  out["dialogue"] = dialogue;
  out["outcome"] = r.outcome;
  out["reason"] = r.reason;
  if (!r.refused.empty()) {
    // never entered the mesh: no record to show, and the command did not get its instruction judged
    out["stage"] = "entry";
    out["detail"] = r.refused;
    std::printf("%s\n", out.dump(2).c_str());
    std::fprintf(stderr, "groundcell say: refused at the entry: %s\n", r.refused.c_str());
    return 1;
  }
  out["stage"] = std::string(idl::ToString(r.terminal->stage));
  out["topic"] = r.terminal->topic;
  out["record"] = r.terminal->record;
  if (request && r.terminal->topic == "gc/projected") {
    out["approval_request"] = {{"id", request->id},
                               {"content_sha256", request->record.at("content_sha256")},
                               {"picture", request->record.at("picture")},
                               {"expires_wall_ns", request->record.at("expires_wall_ns")}};
  }
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

}  // namespace groundcell::cli
