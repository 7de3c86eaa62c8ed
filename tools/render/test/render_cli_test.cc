// `groundcell render` and `groundcell perceive` on bad input: a message naming what is wrong and
// where, exit code 2, and nothing half-written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/clouds.hpp"
#include "support/process.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class RenderCliTest : public ::testing::TestWithParam<std::string> {
 protected:
  testing::CommandResult Cli(std::vector<std::string> args) {
    args.insert(args.begin(), testing::Bin("groundcell"));
    return testing::Run(args, {}, 60s);
  }
  std::string Cmd() const { return GetParam(); }
  /** Entries of the scratch directory (hidden temporaries included). */
  std::vector<std::string> Entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  testing::ScratchDir scratch_{"gc-render-cli"};
  const std::string dir_ = scratch_.path();
};

TEST_P(RenderCliTest, NoSuchSceneDirectory) {
  const auto r = Cli({Cmd(), dir_ + "/nope"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("groundcell " + Cmd() + ": " + dir_ + "/nope: no such scene directory"), std::string::npos)
      << r.err;
  EXPECT_TRUE(Entries().empty());
}

TEST_P(RenderCliTest, NoSceneYaml) {
  fs::create_directories(dir_ + "/s");
  const auto r = Cli({Cmd(), dir_ + "/s"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir_ + "/s: no scene.yaml in the scene directory"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir_ + "/s"));
}

TEST_P(RenderCliTest, BadYamlNamesFileLineAndKey) {
  scratch_.Write("s/scene.yaml",
                 "scene: x\ncell: default\nobjects:\n  - {id: a, asset: cap, colour: red, pose: {xyz: [0.4, 0, 0]}}\n");
  auto r = Cli({Cmd(), dir_ + "/s"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir_ + "/s/scene.yaml:4: 'objects[0]"), std::string::npos) << r.err;
  scratch_.Write("t/scene.yaml", "scene: [unclosed\n");
  r = Cli({Cmd(), dir_ + "/t"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir_ + "/t/scene.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << r.err;
  EXPECT_EQ(Entries(), (std::vector<std::string>{"s", "t"}));
  EXPECT_FALSE(fs::exists(dir_ + "/s/render"));
  EXPECT_FALSE(fs::exists(dir_ + "/s/perceive"));
}

TEST_P(RenderCliTest, UnwritableOutput) {
  scratch_.Write("s/scene.yaml",
                 "scene: x\ncell: default\nobjects:\n  - {id: a, asset: cap, color: red, pose: {xyz: [0.4, 0, 0]}}\n");
  const std::string file = scratch_.Write("file", "x");
  const auto r = Cli({Cmd(), dir_ + "/s", "--out", file + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("groundcell " + Cmd() + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_EQ(Entries(), (std::vector<std::string>{"file", "s"}));
  EXPECT_EQ(fs::file_size(file), 1U);
}

INSTANTIATE_TEST_SUITE_P(Commands, RenderCliTest, ::testing::Values("render", "perceive"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(RenderCliRunTest, RendersAShippedScene) {
  testing::ScratchDir scratch("gc-render-cli");
  const auto r = testing::Run({testing::Bin("groundcell"), "render",
                               std::string(GC_SOURCE_DIR) + "/scenes/moved-bracket", "--out", scratch.path() + "/out"},
                              {}, 60s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rendered 2 frames of moved-bracket (640x480, camera cam-1)"), std::string::npos) << r.out;
  for (const char* f : {"frames.yaml", "rgb_0000.png", "depth_0001.png", "truth_0001.png"}) {
    EXPECT_TRUE(fs::is_regular_file(scratch.path() + "/out/" + f)) << f;
  }
}

TEST(RenderCliRunTest, PerceivesAShippedSceneAndScoresIt) {
  testing::ScratchDir scratch("gc-render-cli");
  const std::string out = scratch.path() + "/out";
  const auto r = testing::Run(
      {testing::Bin("groundcell"), "perceive", std::string(GC_SOURCE_DIR) + "/scenes/moved-bracket", "--out", out}, {},
      120s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frame 1 at 0.50 s: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 2 snapshots and overlays and scores.json to " + out), std::string::npos) << r.out;
  for (const char* f : {"frames/frames.yaml", "frames/truth_0001.png", "snapshot_0000.json", "snapshot_0001.json",
                        "overlay_0000.png", "overlay_0001.png", "scores.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << f;
  }
  const nlohmann::json snapshot = nlohmann::json::parse(std::ifstream(out + "/snapshot_0001.json"));
  EXPECT_EQ(snapshot["recording"], "moved-bracket");
  EXPECT_EQ(snapshot["frame_index"], 1);
  const nlohmann::json scores = nlohmann::json::parse(std::ifstream(out + "/scores.json"));
  EXPECT_EQ(scores["scene"], "moved-bracket");
  ASSERT_EQ(scores["frames"].size(), 2U);
  EXPECT_EQ(scores["frames"][1]["at_s"], 0.5);
  EXPECT_EQ(scores["overall"]["truth_objects"], 4);  // bracket and cap, two frames
  EXPECT_TRUE(scores["overall"].contains("instance_to_truth"));
  // a second run reuses the rendered frames and gives the same snapshots
  const auto again = testing::Run(
      {testing::Bin("groundcell"), "perceive", std::string(GC_SOURCE_DIR) + "/scenes/moved-bracket", "--out", out}, {},
      120s);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(out + "/snapshot_0001.json"))["instances"], snapshot["instances"]);
}

TEST(RenderCliRunTest, EvaluateCloudsOnBadInputNamesIt) {
  testing::ScratchDir scratch("gc-render-cli");
  auto run = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {testing::Bin("groundcell"), "evaluate-clouds"});
    return testing::Run(args, {}, 60s);
  };
  auto r = run({scratch.path() + "/nope"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(scratch.path() + "/nope: no such directory"), std::string::npos) << r.err;
  fs::create_directories(scratch.path() + "/empty");
  r = run({scratch.path() + "/empty"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no .pcd clouds"), std::string::npos) << r.err;
  // a cloud without labels, and a labels file naming a cloud that is not there
  const std::string mug = std::string(GC_SOURCE_DIR) + "/scenes/real-mug/table_scene_mug_stereo_textured.pcd";
  fs::create_directories(scratch.path() + "/one");
  fs::copy_file(mug, scratch.path() + "/one/mug.pcd");
  r = run({scratch.path() + "/one", "--out", scratch.path() + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(scratch.path() + "/one/mug.pcd: no label field"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.path() + "/out"));
  const std::string labels = scratch.Write("labels.yaml", "clouds:\n  other:\n    kind: boxes\n    objects: []\n");
  r = run({scratch.path() + "/one", "--labels", labels});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(labels + ": cloud other is not in"), std::string::npos) << r.err;
}

TEST(RenderCliRunTest, AnUnusableCloudIsBadInputAndWritesNothing) {
  testing::ScratchDir scratch("gc-render-cli");
  const std::string cloud = scratch.Write("s/nan.pcd", testing::AllNanCloud());
  scratch.Write("s/scene.yaml",
                "scene: s\ncell: default\ncalibration: missing\nintrinsics: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}\n"
                "frames:\n  - {at: 0.0, cloud: nan.pcd}\n");
  auto r = testing::Run({testing::Bin("groundcell"), "perceive", scratch.path() + "/s"}, {}, 60s);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("groundcell perceive: " + cloud + ": no usable depth"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("z = NaN"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.path() + "/s/perceive"));

  // the shipped mug cloud with intrinsics its own x/y contradict: the error gives the fitted ones
  const std::string mug = std::string(GC_SOURCE_DIR) + "/scenes/real-mug/table_scene_mug_stereo_textured.pcd";
  scratch.Write("m/scene.yaml",
                "scene: m\ncell: default\ncalibration: missing\nintrinsics: {fx: 1000, fy: 1000, cx: 319.8, cy: 223.4}\n"
                "frames:\n  - {at: 0.0, cloud: " + mug + "}\n");
  r = testing::Run({testing::Bin("groundcell"), "perceive", scratch.path() + "/m"}, {}, 60s);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(mug + ": its x/y give intrinsics {fx: 964.36, fy: 964.36"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("intrinsics: of " + scratch.path() + "/m/scene.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.path() + "/m/perceive"));
}

}  // namespace
}  // namespace groundcell
