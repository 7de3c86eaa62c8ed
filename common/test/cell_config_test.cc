// The cell file: the shipped default cell's values, and strict loading errors.
#include "groundcell/cell_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/expect_error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

std::string DefaultText() {
  std::ifstream in(DefaultCellFile());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CellConfigTest, DefaultCell) {
  const CellConfig c = LoadCell(DefaultCellFile());
  EXPECT_EQ(c.VersionString(), "default@1");
  EXPECT_EQ(c.default_viewpoint, FRAME_KIND_NONE);
  EXPECT_TRUE(c.SpeakerAuthorized("operator"));
  EXPECT_FALSE(c.SpeakerAuthorized("visitor"));
  ASSERT_EQ(c.cameras.size(), 1U);
  const CameraConfig& cam = c.cameras[0];
  EXPECT_EQ(cam.width, 640);
  EXPECT_EQ(cam.height, 480);
  EXPECT_DOUBLE_EQ(cam.fx, 525);
  EXPECT_DOUBLE_EQ(cam.fy, 525);
  EXPECT_EQ(cam.calibration_generation, 1U);
  // look_at: the optical axis points from the camera to the table centre, image "down" is -z
  const Eigen::Matrix3d r = cam.pose.rotation.toRotationMatrix();
  const Eigen::Vector3d forward = (Eigen::Vector3d(0.50, 0, 0) - Eigen::Vector3d(1.30, 0, 0.75)).normalized();
  EXPECT_NEAR((r.col(2) - forward).norm(), 0.0, 1e-9);
  EXPECT_LT(r.col(1).z(), 0.0);
  EXPECT_NEAR(r.col(0).y(), 1.0, 1e-9);  // from across the table, image right is the robot's left
  EXPECT_NEAR(r.determinant(), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.workspace.x_min, 0.20);
  EXPECT_DOUBLE_EQ(c.workspace.x_max, 0.80);
  EXPECT_DOUBLE_EQ(c.workspace.y_min, -0.40);
  EXPECT_DOUBLE_EQ(c.workspace.y_max, 0.40);
  EXPECT_TRUE(c.workspace.Contains({0.5, 0.0, 0.1}));
  EXPECT_FALSE(c.workspace.Contains({0.9, 0.0, 0.1}));
  EXPECT_EQ(c.arm.model, "ur5");
  EXPECT_DOUBLE_EQ(c.arm.dh[1].a, -0.425);
  EXPECT_NEAR(c.arm.dh[0].alpha, M_PI / 2, 1e-12);
  EXPECT_NEAR(c.arm.joint_limits[2].second, M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(c.gripper.max_opening_m, 0.085);
  ASSERT_EQ(c.fixtures.size(), 3U);
  ASSERT_NE(c.Fixture("A"), nullptr);
  EXPECT_DOUBLE_EQ(c.Fixture("A")->pose.xyz.y(), -0.20);
  EXPECT_DOUBLE_EQ(c.Fixture("B")->bore_diameter_m, 0.022);
  EXPECT_EQ(c.Fixture("D"), nullptr);
  EXPECT_DOUBLE_EQ(c.freshness_s.at(EVIDENCE_KIND_SCENE_SNAPSHOT), 1.0);
  EXPECT_DOUBLE_EQ(c.freshness_s.at(EVIDENCE_KIND_GRIPPER), 0.5);
  ASSERT_TRUE(c.arm.home.has_value());
  EXPECT_DOUBLE_EQ((*c.arm.home)[0], M_PI);
  EXPECT_DOUBLE_EQ((*c.arm.home)[4], -M_PI / 2);
  ASSERT_EQ(c.contact_skills.size(), 1U);  // place@1.2 has no approved force limit
  EXPECT_EQ(c.contact_skills[0].skill, "insert@2.3");
  EXPECT_DOUBLE_EQ(c.contact_skills[0].max_force_n, 25.0);
  EXPECT_DOUBLE_EQ(c.approval_timeout_s, 30.0);
  EXPECT_EQ(c.approvers, (std::vector<std::string>{"shift_lead", "suite_runner"}));
  EXPECT_DOUBLE_EQ(c.budgets.end_to_end_s, 2.0);
  EXPECT_DOUBLE_EQ(c.budgets.Of(STAGE_PROPOSER), 0.25);
  EXPECT_DOUBLE_EQ(c.budgets.Of(STAGE_GROUNDING), 0.75);
  EXPECT_DOUBLE_EQ(c.budgets.Of(STAGE_GEOMETRY), 0.75);
  EXPECT_DOUBLE_EQ(c.budgets.Of(STAGE_APPROVAL), 0.25);
  EXPECT_DOUBLE_EQ(c.budgets.Of(STAGE_CONTROLLER), 2.0);  // no budget of its own: the end-to-end one
  EXPECT_EQ(c.budgets.in_flight, 64u);
}

class CellErrorTest : public ::testing::Test {
 protected:
  /** The default cell with `from` replaced by `to`; loading it must fail with `message` at `line`. */
  void ExpectError(const std::string& from, const std::string& to, int line, const std::string& message) {
    std::string text = DefaultText();
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = scratch_.Write("cell.yaml", text);
    const ConfigError e = testing::ExpectConfigError([&] { LoadCell(path); });
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
  testing::ScratchDir scratch_{"gc_cell_test_"};
};

TEST_F(CellErrorTest, FreshnessWithoutUnit) {
  ExpectError("scene_snapshot: 1.0 s", "scene_snapshot: 1.0", 0, "'freshness.scene_snapshot': missing unit");
}

TEST_F(CellErrorTest, BudgetsNeedUnitsEveryStageAndFitTheEndToEnd) {
  ExpectError("  grounding: 750 ms", "  grounding: 750", 0, "'budgets.grounding': missing unit");
  ExpectError("  grounding: 750 ms", "  grounding: 3 s", 0,
              "'budgets.grounding': a stage's budget cannot exceed the end-to-end budget");
  ExpectError("  geometry: 750 ms\n", "", 0, "'budgets.geometry'");
  ExpectError("  geometry: 750 ms", "  geometry: 750 ms\n  planning: 1 s", 0, "'budgets.planning': unknown key");
  ExpectError("  in_flight: 64", "  in_flight: 0", 0, "'budgets.in_flight': must be a count of turns between 1 and 100000");
  ExpectError("  in_flight: 64", "  in_flight: many", 0, "'budgets.in_flight'");
  // the approval gate's budget is optional (250 ms) but, given, is a time within the end-to-end one
  ExpectError("  approval: 250 ms", "  approval: 3 s", 0,
              "'budgets.approval': a stage's budget cannot exceed the end-to-end budget");
  ExpectError("  approval: 250 ms", "  approval: 250", 0, "'budgets.approval': missing unit");
}

TEST_F(CellErrorTest, ApproversAreNamesListedOnce) {
  ExpectError("approvers: [shift_lead, suite_runner]", "approvers: [shift_lead, shift_lead]", 0,
              "'approvers': approver 'shift_lead' is listed twice");
  ExpectError("approvers: [shift_lead, suite_runner]", "approvers: [shift_lead, '']", 0,
              "'approvers': approver names are 1 to 32 characters");
  ExpectError("approvers: [shift_lead, suite_runner]", "approvers: shift_lead", 0, "'approvers'");
}

TEST_F(CellErrorTest, SpeakerIdentitiesNameTheCellsSpeakers) {
  ExpectError("speakers: [operator, supervisor]",
              "speakers: [operator, supervisor]\nspeaker_identities:\n  cli: [operator, visitor]", 0,
              "'speaker_identities.cli': 'visitor' is not one of the cell's speakers");
  ExpectError("speakers: [operator, supervisor]", "speakers: [operator, supervisor]\nspeaker_identities: [cli]", 0,
              "'speaker_identities'");
}

TEST(CellConfigTest, SpeakerIdentitiesDefaultToTheCommandLineSpeakingForEveryone) {
  const CellConfig c = LoadCell(DefaultCellFile());
  EXPECT_TRUE(c.MaySpeakAs("cli", "operator"));
  EXPECT_TRUE(c.MaySpeakAs("cli", "supervisor"));
  EXPECT_FALSE(c.MaySpeakAs("cli", "visitor"));
  EXPECT_FALSE(c.MaySpeakAs("console-web", "operator")) << "no identity but the listed ones speaks";
}

TEST_F(CellErrorTest, UnknownEvidenceKind) {
  ExpectError("  tool: 0.5 s", "  hammer: 0.5 s", 0, "'freshness.hammer': unknown evidence kind");
}

TEST_F(CellErrorTest, ForceWithWrongUnit) {
  ExpectError("max_force: 25 N", "max_force: 25 mm", 0, "'contact_skills[0].max_force': '25 mm' is not a force");
}

TEST_F(CellErrorTest, HomeConfigurationNeedsSixAnglesWithinTheLimits) {
  ExpectError("home_deg: [180, -90, 90, -90, -90, 0]", "home_deg: [180, -90, 90, -90, -90]", 42,
              "'arm.home_deg': a 6-DOF arm's home configuration has 6 joint angles");
  ExpectError("home_deg: [180, -90, 90, -90, -90, 0]", "home_deg: [180, -90, 200, -90, -90, 0]", 42,
              "'arm.home_deg': joint 3 of the home configuration is outside its limits");
}

TEST_F(CellErrorTest, UnknownKeyInCamera) {
  ExpectError("    fx: 525\n", "    fx: 525\n    zoom: 2\n", 0, "'cameras[0].zoom': unknown key");
}

TEST_F(CellErrorTest, BadFixtureLabelAndDuplicate) {
  ExpectError("{label: C,", "{label: c,", 0, "fixture labels are one capital letter");
  ExpectError("{label: C,", "{label: A,", 0, "fixture 'A' is listed twice");
}

TEST_F(CellErrorTest, WrongDhRowCountAndWorkspace) {
  ExpectError("    - {a_m: 0.0, alpha_deg: 0, d_m: 0.0823}\n", "", 0, "a 6-DOF arm needs exactly 6 DH rows");
  ExpectError("x_m: [0.20, 0.80]", "x_m: [0.80, 0.20]", 0, "expected [min, max] in metres with min < max");
}

TEST_F(CellErrorTest, LookAtItselfAndSkillWithoutVersion) {
  ExpectError("look_at: [0.50, 0.0, 0.0]", "look_at: [1.30, 0.0, 0.75]", 0, "the target is the camera position");
  ExpectError("skill: insert@2.3", "skill: insert", 0, "name a skill with its version");
}

}  // namespace
}  // namespace groundcell
