// `groundcell replay FILE.mcap`: plays the instructions, answers and playback requests a run's
// recording holds into a fresh mesh, with the approval decisions it holds made again by the
// scripted console, and compares every dialogue's replay hash with the one the recording gives;
// for a dialogue that differs it names the first record that differs and why (a changed version,
// a changed input, or a changed result from the same inputs and versions). docs/recording.md.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "commands.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/error.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/recording.hpp"
#include "groundcell/run_paths.hpp"
#include "manifest.hpp"
#include "mesh_state.hpp"
#include "pipeline_client.hpp"
#include "scripted_console.hpp"

namespace groundcell::cli {

namespace fs = std::filesystem;

namespace {

struct Playback {
  std::string frames_file, recording;
  double age_s = 0, delay_s = 0;
  int64_t at_ns = 0;
};

struct Turn {
  bool answer = false;
  std::string speaker, text, scene_ref;
  double said_at_s = 0;
  uint32_t number = 1;
};

/** One dialogue of the recording: what was said in it, what was played for it, what it produced. */
struct Dialogue {
  std::string id;
  uint64_t root = 0;
  int64_t first_ns = 0;
  std::vector<Turn> turns;
  std::vector<Playback> playbacks;
  std::vector<Observed> records;  // the watched records of its root, as recorded
  console::ScriptedApproval approval;
  bool has_request = false;
};

/** The leaves of `a` and `b` that differ, as dotted paths (at most `limit`). */
void Differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& at, std::vector<std::string>& out,
                 size_t limit = 8) {
  if (out.size() >= limit) return;
  if (a.type() != b.type()) {
    out.push_back(at);
    return;
  }
  if (a.is_object()) {
    std::set<std::string> keys;
    for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
    for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
    for (const std::string& k : keys) {
      if (!a.contains(k) || !b.contains(k)) {
        out.push_back(at + "." + k);
      } else {
        Differences(a.at(k), b.at(k), at.empty() ? k : at + "." + k, out, limit);
      }
    }
  } else if (a.is_array()) {
    if (a.size() != b.size()) {
      out.push_back(at + " (" + std::to_string(a.size()) + " -> " + std::to_string(b.size()) + " entries)");
      return;
    }
    for (size_t i = 0; i < a.size(); ++i) Differences(a[i], b[i], at + "[" + std::to_string(i) + "]", out, limit);
  } else if (a != b) {
    out.push_back(at);
  }
}

std::string Short(const nlohmann::json& v) {
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  return s.size() > 24 ? s.substr(0, 24) + "…" : s;
}

/**
 * The first record that differs between the recorded and the replayed records of a dialogue, and
 * why: a changed version (the fields of its provenance's version tuple, with both values), a
 * changed input (`scene_change`: the scene perception observed for it is not the recorded one),
 * else a changed result from the same inputs and versions (the fields that differ).
 */
std::string FirstDifference(const std::vector<Observed>& then, const std::vector<Observed>& now,
                            const std::string& scene_change) {
  // pair them by topic, in the order each topic's records were published, stage by stage
  auto ordered = [](std::vector<Observed> v) {
    std::stable_sort(v.begin(), v.end(), [](const Observed& a, const Observed& b) {
      return a.stage != b.stage ? a.stage < b.stage : a.published_wall_ns < b.published_wall_ns;
    });
    return v;
  };
  const std::vector<Observed> a = ordered(then), b = ordered(now);
  const std::string input = scene_change.empty() ? "" : ": a changed input: " + scene_change;
  std::map<std::string, std::vector<const Observed*>> by_topic_b;
  for (const Observed& r : b) by_topic_b[r.topic].push_back(&r);
  std::map<std::string, size_t> taken;
  for (const Observed& r : a) {
    auto& list = by_topic_b[r.topic];
    const size_t k = taken[r.topic]++;
    if (k >= list.size()) return r.topic + " (record " + std::to_string(r.id) + "): in the recording, not in the replay" + input;
    const Observed& o = *list[k];
    if (o.hash == r.hash) continue;
    std::string why;
    const nlohmann::json& v_then = r.record.at("prov").at("versions");
    const nlohmann::json& v_now = o.record.at("prov").at("versions");
    for (auto it = v_then.begin(); it != v_then.end(); ++it) {
      if (v_now.contains(it.key()) && v_now.at(it.key()) != it.value()) {
        why += " " + it.key() + " " + Short(it.value()) + " -> " + Short(v_now.at(it.key()));
      }
    }
    if (!why.empty()) {
      why = "a changed version:" + why;
    } else if (!scene_change.empty()) {
      why = "a changed input: " + scene_change;
    } else {
      // wall-clock fields never count: canonical hashes leave them out
      std::vector<std::string> paths;
      Differences(r.record, o.record, "", paths);
      why = "a changed result (same inputs and versions): ";
      for (size_t i = 0; i < paths.size(); ++i) why += (i ? ", " : "") + paths[i];
    }
    return r.topic + " (stage " + std::string(idl::ToString(r.stage)) + ", record " + std::to_string(r.id) + "): " + why;
  }
  for (const auto& [topic, list] : by_topic_b) {
    if (list.size() > taken[topic]) return topic + ": in the replay, not in the recording" + input;
  }
  return "the same records, in another set (a record moved between topics)";
}

}  // namespace

int Replay(const ReplayOptions& o) {
  // ---- what the recording holds
  Recording rec;
  try {
    rec = ReadRecording(o.file);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell replay: %s\n", e.what());
    return 2;
  }
  std::map<std::string, Dialogue> dialogues;
  std::map<uint64_t, std::string> dialogue_of_root;
  std::map<std::string, std::vector<const RecordedMessage*>> requests, decisions;
  std::map<std::pair<uint64_t, uint32_t>, nlohmann::json> recorded_scenes;  // (playback, frame) -> canonical JSON
  for (const RecordedMessage& m : rec.messages) {
    if (m.topic == "gc/instruction" || m.topic == "gc/answer") {
      const nlohmann::json j = RecordJson(m);
      const std::string d = j.at("prov").at("dialogue");
      Dialogue& dl = dialogues[d];
      dl.id = d;
      Turn t;
      t.answer = m.topic == "gc/answer";
      t.speaker = j.at("speaker");
      t.text = j.at("text");
      t.scene_ref = j.at("scene_ref");
      t.said_at_s = j.at("said_at_s");
      t.number = j.at("turn");
      dl.turns.push_back(t);
      if (!t.answer) {
        dl.root = j.at("id");
        dl.first_ns = m.log_wall_ns;
        dialogue_of_root[dl.root] = d;
      }
    } else if (m.topic == "gc/playback") {
      const nlohmann::json j = RecordJson(m);
      const std::string session = j.at("session");
      Playback p;
      p.frames_file = j.at("frames_file");
      p.age_s = j.at("age_s");
      p.delay_s = j.at("delay_s");
      p.at_ns = m.log_wall_ns;
      try {
        p.recording = LoadFramesManifest(p.frames_file).recording;
      } catch (const Error& e) {
        std::fprintf(stderr, "groundcell replay: %s: the recording plays %s, which cannot be read here: %s\n",
                     o.file.c_str(), p.frames_file.c_str(), e.what());
        return 2;
      }
      dialogues[session].id = session;
      dialogues[session].playbacks.push_back(p);
    } else if (m.topic == "gc/scene") {
      const nlohmann::json j = RecordJson(m, /*canonical=*/true);
      recorded_scenes[{j.at("playback_id").get<uint64_t>(), j.at("frame_index").get<uint32_t>()}] = j;
    } else if (m.topic == "gc/approval_request") {
      requests[RecordJson(m).at("prov").at("dialogue")].push_back(&m);
    } else if (m.topic == "gc/approval_decision") {
      decisions[RecordJson(m).at("prov").at("dialogue")].push_back(&m);
    }
  }
  for (const RecordedMessage& m : rec.messages) {
    const std::optional<Stage> stage = WatchedStage(m.topic);
    if (!stage) continue;
    void* sample = m.type->create();
    DecodeRecord(m, sample);
    Observed ob = ObserveRecord(m.topic, *stage, *m.type, sample, m.log_wall_ns);
    m.type->destroy(sample);
    const auto it = dialogue_of_root.find(ob.record.at("prov").at("root_id").get<uint64_t>());
    if (it != dialogue_of_root.end()) dialogues[it->second].records.push_back(std::move(ob));
  }
  // the approval each dialogue's request got, as the scripted console would make it again
  for (auto& [d, dl] : dialogues) {
    const auto rq = requests.find(d);
    if (rq == requests.end()) continue;
    dl.has_request = true;
    const nlohmann::json request = RecordJson(*rq->second.front());
    const auto dc = decisions.find(d);
    if (dc == decisions.end()) {
      dl.approval.decision = "timeout";
    } else {
      const RecordedMessage& dm = *dc->second.front();
      const nlohmann::json decision = RecordJson(dm);
      const int64_t expires = request.at("prov").at("expires_wall_ns");
      dl.approval.approver = decision.at("approver");
      dl.approval.after_s = std::floor(static_cast<double>(dm.publish_wall_ns - rq->second.front()->publish_wall_ns) / 1e8) / 10.0;
      if (decision.at("content_sha256") != request.at("content_sha256")) {
        dl.approval.decision = "wrong_hash";
      } else if (dm.publish_wall_ns > expires) {
        dl.approval.decision = "late";
      } else {
        dl.approval.decision = decision.at("decision");
        if (dl.approval.decision == "deny") dl.approval.deny_reason = decision.at("comment");
      }
    }
    // a scene observed again during the review: a later playback of the dialogue's session
    for (const Playback& p : dl.playbacks) {
      if (p.at_ns > rq->second.front()->log_wall_ns) dl.approval.scene = p.frames_file;
    }
  }
  std::vector<Dialogue*> order;
  for (auto& [d, dl] : dialogues) {
    if (dl.root != 0) order.push_back(&dl);
  }
  std::sort(order.begin(), order.end(), [](const Dialogue* a, const Dialogue* b) { return a->first_ns < b->first_ns; });
  if (order.empty()) {
    std::fprintf(stderr, "groundcell replay: %s holds no instruction to replay\n", o.file.c_str());
    return 2;
  }

  // ---- a fresh mesh
  std::vector<std::string> services;
  try {
    services = HostShare(launcher::LoadManifest(o.manifest), {});
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell replay: %s\n", e.what());
    return 2;
  }
  const Stage deployed = FurthestStage(services);
  std::set<std::string> frame_roots;
  for (const Dialogue* dl : order) {
    for (const Playback& p : dl->playbacks) frame_roots.insert(fs::path(p.frames_file).parent_path().string());
  }
  UpOptions up;
  up.where = o.where;
  up.manifest = o.manifest;
  up.cell = o.cell;
  up.qos_file = o.qos_file;
  up.insecure = o.where.insecure;
  up.consoles = {o.approver};
  up.frame_roots.assign(frame_roots.begin(), frame_roots.end());
  // two meshes on one domain would answer each other's instructions
  try {
    if (auto st = launcher::ReadMeshState(DefaultRunDir(o.where.domain)); st && launcher::ProcessAlive(st->supervisor_pid)) {
      std::fprintf(stderr, "groundcell replay: a mesh is already up on domain %d; stop it or use --domain\n", o.where.domain);
      return 1;
    }
  } catch (const Error&) {
    // an unreadable state file belongs to no live mesh
  }
  if (const int rc = Up(up); rc != 0) return rc;
  struct Downer {
    MeshLocation where;
    ~Downer() { Down({where, 20.0}); }
  } downer{o.where};
  PipelineClient client(o.where.domain, o.qos_file, deployed, ClientIdentity(o.where, "cli"));
  if (!client.WaitReady(15.0, services) || !client.WaitForPerception(15.0)) {
    std::fprintf(stderr, "groundcell replay: the mesh did not answer discovery in 15 s (%s)\n", client.Unmatched().c_str());
    return 1;
  }
  std::map<std::string, std::string> recording_of;  // frames file -> recording name
  for (const Dialogue* dl : order) {
    for (const Playback& p : dl->playbacks) recording_of[p.frames_file] = p.recording;
  }
  std::unique_ptr<console::ScriptedConsole> approvals;
  if (deployed >= STAGE_APPROVAL) {
    approvals = std::make_unique<console::ScriptedConsole>(
        o.where.domain, o.qos_file, o.approver,
        [&](const std::string& dialogue, const std::string& frames_file) {
          const uint64_t playback = client.Play(dialogue, recording_of.at(frames_file), frames_file, 0, 0, 2);
          client.AwaitScene(playback, o.case_timeout_s);
        },
        ClientIdentity(o.where, "console-" + o.approver).pki_dir);
    if (!approvals->WaitReady(15.0)) {
      std::fprintf(stderr, "groundcell replay: the approval gate did not answer the scripted console in 15 s\n");
      return 1;
    }
  }

  // ---- every dialogue again
  int same = 0, differ = 0;
  for (Dialogue* dl : order) {
    const Stage terminal = dl->playbacks.empty() && deployed > STAGE_SCHEMA ? STAGE_SCHEMA : deployed;
    const std::string then = CaseReplayHash(dl->records, terminal);
    // the playbacks said before the instruction, as the run played them; a scene perception
    // observes otherwise than it did is a changed input
    std::string scene_change;
    for (const Playback& p : dl->playbacks) {
      if (p.at_ns > dl->first_ns) continue;
      for (const SceneSnapshot& snap :
           client.AwaitScene(client.Play(dl->id, p.recording, p.frames_file, p.age_s, p.delay_s), o.case_timeout_s)) {
        const auto it = recorded_scenes.find({snap.playback_id(), snap.frame_index()});
        const nlohmann::json now = idl::ToJson(snap, /*canonical=*/true);
        if (it == recorded_scenes.end() || it->second == now || !scene_change.empty()) continue;
        std::vector<std::string> paths;
        Differences(it->second, now, "", paths, 4);
        scene_change = "the scene perception observed (" + p.recording + ", frame " + std::to_string(snap.frame_index()) +
                       ": " + [&] {
                         std::string j;
                         for (size_t i = 0; i < paths.size(); ++i) j += (i ? ", " : "") + paths[i];
                         return j;
                       }() + ")";
      }
    }
    double timeout_s = o.case_timeout_s;
    if (approvals && dl->has_request) {
      approvals->Expect(dl->id, dl->approval);
      timeout_s += 30.0 + dl->approval.after_s + 1.0;
    }
    uint64_t root = 0;
    std::set<uint64_t> said;
    TurnResult r;
    for (const Turn& t : dl->turns) {
      if (!t.answer) {
        root = client.SendInstruction(dl->id, t.speaker, t.text, t.said_at_s, t.scene_ref);
        said.insert(root);
        r = client.Await(root, root, timeout_s, terminal);
      } else if (r.complete && r.outcome == "clarify") {
        const uint64_t answer = client.SendAnswer(dl->id, root, t.number, t.speaker, t.text, t.said_at_s, t.scene_ref);
        said.insert(answer);
        r = client.Await(root, answer, timeout_s, terminal);
      }
    }
    if (approvals && dl->has_request) approvals->Settle(dl->id, 30.0 + dl->approval.after_s + 2.0);
    const std::vector<Observed> now = client.JudgedRecords(root, said, terminal);
    const std::string hash = CaseReplayHash(now, terminal);
    if (hash == then) {
      ++same;
      std::printf("same    %-24s %s\n", dl->id.c_str(), hash.substr(0, 16).c_str());
    } else {
      ++differ;
      std::vector<Observed> then_kept;
      for (const Observed& x : dl->records) {
        if (x.stage <= terminal || x.stage == STAGE_WATCHDOG) then_kept.push_back(x);
      }
      std::printf("differs %-24s %s recorded, %s replayed: first difference: %s\n", dl->id.c_str(), then.substr(0, 16).c_str(),
                  hash.substr(0, 16).c_str(), FirstDifference(then_kept, now, scene_change).c_str());
    }
    std::fflush(stdout);
  }
  std::printf("groundcell replay: %d of %zu dialogues give their recorded replay hash again%s\n", same, order.size(),
              differ == 0 ? "" : (", " + std::to_string(differ) + " differ").c_str());
  return differ == 0 ? 0 : 1;
}

}  // namespace groundcell::cli
