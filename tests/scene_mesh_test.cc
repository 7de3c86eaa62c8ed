// The scene path across real processes: `groundcell run` on rendered and real scenes through
// perception, the grounding gate and the freshness gate, and `groundcell say --scene`.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>
#include <vector>
#include <string>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "support/clouds.hpp"
#include "support/mesh_bus.hpp"
#include "support/process.hpp"
#include "support/mesh_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 54;

class SceneMeshTest : public testing::MeshFixture {
 protected:
  SceneMeshTest() : MeshFixture(kDomain, "gc-scene-mesh-") {}
  static nlohmann::json Case(const nlohmann::json& report, const std::string& id) {
    for (const auto& c : report.at("cases")) {
      if (c.at("id") == id) return c;
    }
    ADD_FAILURE() << "no case " << id;
    return {};
  }

};

TEST_F(SceneMeshTest, RunGroundsAndJudgesFreshnessOverRenderedAndRealScenes) {
  const std::string out = dir_ + "/out";
  const auto r = Cli({"run", std::string(GC_SOURCE_DIR) + "/tests/data/scene_suite.yaml", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream in(out + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report.at("totals").at("cases"), 6);
  EXPECT_EQ(report.at("totals").at("fail"), 0);

  // two identical brackets: one question with both candidates (in truth ids), then the answer
  // binds the robot's left one, the precondition gate proposes the chain and the geometry gate
  // projects it onto the arm
  const auto amb = Case(report, "s-ambiguous");
  EXPECT_EQ(amb.at("status"), "pass");
  ASSERT_EQ(amb.at("turns").size(), 2u);
  EXPECT_EQ(amb.at("turns")[0].at("reason"), "object_ambiguous");
  std::set<std::string> truth;
  for (const auto& c : amb.at("turns")[0].at("candidates")) truth.insert(c.at("truth").get<std::string>());
  EXPECT_EQ(truth, (std::set<std::string>{"bracket-1", "bracket-2"}));
  EXPECT_EQ(amb.at("turns")[1].at("outcome"), "proposal");
  EXPECT_EQ(amb.at("turns")[1].at("stage"), "evaluator");  // approved by the scripted console, sent, executed, evaluated
  const auto& geometry = report.at("skills_and_geometry");
  ASSERT_EQ(geometry.at("cases").size(), 1u);
  EXPECT_EQ(geometry.at("cases")[0].at("case"), "s-ambiguous");
  EXPECT_EQ(geometry.at("cases")[0].at("skills"),
            (std::vector<std::string>{"grasp@2.1", "transport@3.0", "precontact@1.4", "insert@2.3"}));
  EXPECT_GT(geometry.at("cases")[0].at("path_length_rad").get<double>(), 0.0);
  EXPECT_EQ(geometry.at("precondition_violations"), 0);
  // an occupied socket: the precondition gate names the predicate and its evidence
  const auto occupied = Case(report, "s-occupied");
  EXPECT_EQ(occupied.at("status"), "pass");
  EXPECT_EQ(occupied.at("turns")[0].at("stage"), "precondition");
  EXPECT_NE(occupied.at("turns")[0].at("detail").get<std::string>().find("needs socket_empty(A): socket A: occupied"),
            std::string::npos)
      << occupied.dump();

  EXPECT_EQ(Case(report, "s-contradiction").at("status"), "pass");
  const auto moved = Case(report, "s-moved");
  EXPECT_EQ(moved.at("status"), "pass");
  EXPECT_EQ(moved.at("turns")[0].at("stage"), "freshness");
  EXPECT_NE(moved.at("turns")[0].at("detail").get<std::string>().find("moved"), std::string::npos);
  const auto late = Case(report, "s-late");
  EXPECT_EQ(late.at("status"), "pass");
  EXPECT_EQ(late.at("turns")[0].at("stage"), "grounding");  // nothing had arrived by the use time
  EXPECT_EQ(Case(report, "s-uncalibrated").at("status"), "pass");

  // perception is scored against the rendered truth; the real recording has none
  const auto& scenes = report.at("perception").at("scenes");
  EXPECT_EQ(scenes.at("two-blue-brackets").at("scores").at("recall_at_iou_0_5"), 1.0);
  EXPECT_EQ(scenes.at("moved-bracket").at("frames"), 2);
  EXPECT_TRUE(scenes.at("real-milk-carton").contains("note"));
  EXPECT_FALSE(scenes.at("real-milk-carton").contains("scores"));

  // the same suite from another output directory (frames cached elsewhere) replays to the same hash
  const std::string again = dir_ + "/again";
  ASSERT_EQ(Cli({"run", std::string(GC_SOURCE_DIR) + "/tests/data/scene_suite.yaml", "--out", again}).exit_code, 0);
  std::ifstream in2(again + "/report.json");
  EXPECT_EQ(nlohmann::json::parse(in2).at("replay_hash"), report.at("replay_hash"));
}

TEST_F(SceneMeshTest, SayWithASceneGroundsTheInstruction) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  const auto r = Cli({"say", "Insert the green bracket into socket B.", "--scene",
                      std::string(GC_SOURCE_DIR) + "/scenes/one-blue-bracket", "--dialogue", "say-scene-1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("outcome"), "reject");
  EXPECT_EQ(j.at("reason"), "contradiction");
  EXPECT_EQ(j.at("stage"), "grounding");
  const auto bad = Cli({"say", "Pick up the cap.", "--scene", dir_ + "/no-such-scene"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no such scene directory"), std::string::npos) << bad.err;
}

TEST_F(SceneMeshTest, PerceptionOpensNoFileOutsideItsFrameRootsAndSaysWhoAsked) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  // a manifest under the run directory (allowed) whose frame is a file outside every root
  const auto rendered = Cli({"render", std::string(GC_SOURCE_DIR) + "/scenes/one-blue-bracket", "--out", dir_ + "/run/r"});
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  FramesManifest evil = LoadFramesManifest(dir_ + "/run/r/frames.yaml");
  ASSERT_FALSE(evil.frames.empty());
  evil.frames[0].rgb = "/etc/passwd";
  std::filesystem::create_directories(dir_ + "/run/evil");
  WriteFramesManifest(evil, dir_ + "/run/evil/frames.yaml");

  FastDdsBus bus(testing::SecureBus(kDomain, "rogue", "cli"));
  std::mutex mu;
  std::vector<groundcell::SecurityEvent> events;
  std::map<uint64_t, std::string> errors;  // playback -> snapshot error
  auto security = bus.Subscribe(topics::kSecurity, [&](const groundcell::SecurityEvent& e, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu);
    events.push_back(e);
  });
  auto scenes = bus.Subscribe(topics::kScene, [&](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu);
    errors[s.playback_id()] = s.error().to_string();
  });
  auto playback = bus.Advertise(topics::kPlayback);
  const auto ready = std::chrono::steady_clock::now() + 10s;
  while ((playback.MatchedReaders() < 2 || security->MatchedWriters() == 0 || scenes->MatchedWriters() == 0) &&
         std::chrono::steady_clock::now() < ready) {
    std::this_thread::sleep_for(10ms);
  }
  auto play = [&](uint64_t id, const std::string& file) {
    groundcell::PlaybackRequest r;
    r.id(id);
    r.session("rogue-" + std::to_string(id));
    r.frames_file(file);
    playback.Write(r);
  };
  play(0x5001, "/etc/shadow");
  play(0x5002, dir_ + "/run/evil/frames.yaml");
  play(0x5003, dir_ + "/run/r/../../../../../../../../etc/shadow");
  const auto end = std::chrono::steady_clock::now() + 10s;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (errors.size() >= 3 && events.size() >= 3) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), end) << "perception did not refuse every playback";
    std::this_thread::sleep_for(10ms);
  }
  std::lock_guard<std::mutex> lock(mu);
  for (uint64_t id : {0x5001u, 0x5002u, 0x5003u}) {
    EXPECT_NE(errors[id].find("refused"), std::string::npos) << errors[id];
    EXPECT_NE(errors[id].find("outside the frame roots"), std::string::npos) << errors[id];
  }
  EXPECT_NE(errors[0x5002].find("/etc/passwd"), std::string::npos) << errors[0x5002];
  for (const auto& e : events) {
    EXPECT_EQ(e.kind(), SECURITY_KIND_PATH_OUTSIDE_ROOTS);
    EXPECT_EQ(e.stage(), STAGE_PERCEPTION);
  }
  // and the mesh still plays what it may: a recording under the cell's frame roots
  const auto r = Cli({"say", "Insert the blue bracket into socket A.", "--scene",
                      std::string(GC_SOURCE_DIR) + "/scenes/real-mug", "--timeout", "8"});
  EXPECT_EQ(r.out.find("outside the frame roots"), std::string::npos) << r.out << r.err;
}

TEST_F(SceneMeshTest, AnUnusableFrameIsASpecificRejectNotAnEmptyScene) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  // a real recording under the run directory whose one cloud has no usable depth (every z NaN)
  const std::string scene = dir_ + "/run/nan-scene";
  std::filesystem::create_directories(scene);
  std::ofstream(scene + "/nan.pcd", std::ios::binary) << testing::AllNanCloud();
  std::ofstream(scene + "/scene.yaml") << "scene: nan-scene\ncell: default\ncalibration: missing\n"
                                          "intrinsics: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}\n"
                                          "frames:\n  - {at: 0.0, cloud: nan.pcd}\n";
  const auto r = Cli({"say", "Pick up the cap.", "--scene", scene, "--timeout", "8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("outcome"), "reject") << r.out;
  EXPECT_EQ(j.at("reason"), "stale_observation") << r.out;
  EXPECT_EQ(j.at("stage"), "grounding") << r.out;
  const std::string detail = j.dump();
  EXPECT_NE(detail.find(scene + "/nan.pcd: no usable depth"), std::string::npos) << detail;
  EXPECT_NE(detail.find("z = NaN"), std::string::npos) << detail;
}

}  // namespace
}  // namespace groundcell
