// Recorded scenes: the truth, events and frames of scene.yaml, loaded strictly.
#include "groundcell/scene_config.hpp"

#include <gtest/gtest.h>

#include "support/expect_error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

const AssetLibrary& Assets() {
  static const AssetLibrary lib = LoadAssetLibrary(DefaultAssetDir());
  return lib;
}

const char* kScene = R"(scene: two-blue-brackets
cell: default
captured_at: 0.0
objects:
  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.15, 0.0], yaw_deg: 30}}
  - {id: bracket-2, asset: bracket_slotted, color: blue, pose: {xyz: [0.42, -0.12, 0.0], yaw_deg: -10}}
  - {id: cap-1, asset: cap, color: [200, 10, 10], pose: {xyz: [0.50, -0.02, 0.0]}}
  - {id: peg-9, asset: peg_round, color: green, pose: {xyz: [0.65, 0.0, 0.005]}}
fixtures:
  A: {occupied_by: null}
  B: {occupied_by: peg-9}
  C: {occupied_by: unknown_object}
occluders:
  - {box: [0.10, 0.10, 0.02], xyz: [0.55, -0.20, 0.30]}
gripper: {holding: null}
tool: {ready: true}
events:
  - {at: 2.0, move: {id: bracket-1, xyz: [0.30, 0.25, 0.0], yaw_deg: 0}}
)";

class SceneTest : public ::testing::Test {
 protected:
  std::string Scene(const std::string& text) {
    scratch_.Write("s/scene.yaml", text);
    return scratch_.path() + "/s";
  }
  void ExpectError(const std::string& from, const std::string& to, const std::string& message) {
    std::string text = kScene;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string dir = Scene(text);
    const ConfigError e = testing::ExpectConfigError([&] { LoadScene(dir, Assets()); });
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
  testing::ScratchDir scratch_{"gc_scene_test_"};
};

TEST_F(SceneTest, TheFormatsExample) {
  const SceneConfig s = LoadScene(Scene(kScene), Assets());
  EXPECT_EQ(s.name, "two-blue-brackets");
  EXPECT_TRUE(s.has_truth);
  EXPECT_TRUE(s.calibrated);
  ASSERT_EQ(s.objects.size(), 4U);
  const SceneObject* b1 = s.Object("bracket-1");
  ASSERT_NE(b1, nullptr);
  EXPECT_EQ(b1->color, "blue");
  EXPECT_EQ(b1->rgb, (std::array<int, 3>{30, 70, 200}));
  EXPECT_NEAR(b1->pose.rotation.toRotationMatrix().eulerAngles(0, 1, 2).z(), 30 * M_PI / 180, 1e-9);
  EXPECT_EQ(s.Object("cap-1")->rgb, (std::array<int, 3>{200, 10, 10}));
  EXPECT_EQ(s.Object("cap-1")->color, "");
  ASSERT_EQ(s.fixtures.size(), 3U);
  EXPECT_EQ(s.fixtures[0].occupancy, FixtureState::Occupancy::kEmpty);
  EXPECT_EQ(s.fixtures[1].occupancy, FixtureState::Occupancy::kObject);
  EXPECT_EQ(s.fixtures[1].occupied_by, "peg-9");
  EXPECT_EQ(s.fixtures[2].occupancy, FixtureState::Occupancy::kUnknownObject);
  ASSERT_EQ(s.occluders.size(), 1U);
  EXPECT_DOUBLE_EQ(s.occluders[0].pose.xyz.z(), 0.30);
  EXPECT_FALSE(s.gripper_holding.has_value());
  EXPECT_TRUE(s.tool_ready);
  ASSERT_EQ(s.events.size(), 1U);
  EXPECT_DOUBLE_EQ(s.events[0].at_s, 2.0);
  EXPECT_EQ(s.events[0].move_id, "bracket-1");
  EXPECT_DOUBLE_EQ(s.events[0].to.xyz.y(), 0.25);
  EXPECT_TRUE(s.frames.empty());
  EXPECT_NE(s.cell_file.find("cells/default.yaml"), std::string::npos);
}

TEST_F(SceneTest, RealRecordingWithoutCalibration) {
  scratch_.Write("r/cloud.pcd", "not parsed by the loader");
  scratch_.Write("r/scene.yaml", "scene: real\ncell: default\ncalibration: missing\n"
                                 "intrinsics: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}\n"
                                 "frames:\n  - {at: 0.0, cloud: cloud.pcd}\n");
  const SceneConfig s = LoadScene(scratch_.path() + "/r", Assets());
  EXPECT_FALSE(s.calibrated);
  EXPECT_FALSE(s.has_truth);
  ASSERT_TRUE(s.intrinsics.has_value());
  EXPECT_DOUBLE_EQ((*s.intrinsics)[2], 319.5);
  ASSERT_EQ(s.frames.size(), 1U);
  EXPECT_NE(s.frames[0].cloud.find("cloud.pcd"), std::string::npos);
}

TEST_F(SceneTest, StrictErrors) {
  ExpectError("asset: cap,", "asset: lid,", "no asset 'lid'");
  ExpectError("color: green", "color: teal", "unknown colour 'teal'");
  ExpectError("color: [200, 10, 10]", "color: [300, 10, 10]", "r, g, b are integers 0-255");
  ExpectError("id: bracket-2", "id: bracket-1", "object 'bracket-1' is listed twice");
  ExpectError("  C: {occupied_by: unknown_object}", "  D: {occupied_by: unknown_object}", "cell default has no fixture 'D'");
  ExpectError("occupied_by: peg-9", "occupied_by: peg-7", "no object 'peg-7' in this scene");
  ExpectError("{at: 2.0, move: {id: bracket-1", "{at: -1.0, move: {id: bracket-1", "events must be in time order");
  ExpectError("tool: {ready: true}", "tool: {ready: true, warm: yes}", "'tool.warm': unknown key");
  ExpectError("gripper: {holding: null}", "gripper: {holding: cap-7}", "no object 'cap-7'");
  ExpectError("xyz: [0.65, 0.0, 0.005]", "xyz: [0.65, 0.0, -0.05]", "below the table top");
  ExpectError("cell: default", "cell: nowhere", "no cell file");
  ExpectError("captured_at: 0.0\n", "captured_at: 0.0\nframes:\n  - {at: 0.0, rgb: a.png, depth: b.png}\n", "no file");
}

}  // namespace
}  // namespace groundcell
