// The controller stub without DDS: what it admits (controller_core.hpp) and how it executes
// (simulation.hpp): deterministic for a seed, an injected failure or overrun runs the fallback.
#include <gtest/gtest.h>

#include "controller_core.hpp"
#include "groundcell/provenance.hpp"
#include "simulation.hpp"

namespace groundcell::controller {
namespace {

const CellConfig& Cell() {
  static const CellConfig c = LoadCell(std::string(GC_SOURCE_DIR) + "/cells/default.yaml");
  return c;
}
const skills::SkillLibrary& Library() {
  static const skills::SkillLibrary l = skills::LoadSkillLibrary(std::string(GC_SOURCE_DIR) + "/skills");
  return l;
}

/** The TCP pointing straight down at `p` (base frame). */
Eigen::Isometry3d Down(const Eigen::Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  t.translation() = p;
  return t;
}

class ControllerCoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    arm_ = std::make_unique<geometry::ArmModel>(Cell().arm, Cell().gripper);
    // a bracket on the table and socket A of the default cell
    groundcell::SceneInstance bracket;
    bracket.instance_id(3);
    bracket.pose().valid(true);
    bracket.pose().position({0.40, 0.12, 0.015});
    bracket.pose().orientation({0, 0, 0, 1});
    bracket.size({0.03, 0.03, 0.03});
    scene_.instances().push_back(bracket);
    groundcell::SceneInstance cap;  // far from the path
    cap.instance_id(4);
    cap.pose().valid(true);
    cap.pose().position({0.70, 0.35, 0.01});
    cap.pose().orientation({0, 0, 0, 1});
    cap.size({0.02, 0.02, 0.02});
    scene_.instances().push_back(cap);
    const Eigen::Vector3d socket = Cell().Fixture("A")->pose.xyz;
    // grasp, transport, precontact, insert: one IK configuration per step, nearest to the last
    const std::vector<std::pair<std::string, Eigen::Vector3d>> steps{
        {"grasp@2.1", {0.40, 0.12, 0.015}},
        {"transport@3.0", socket + Eigen::Vector3d(0, 0, 0.15)},
        {"precontact@1.4", socket + Eigen::Vector3d(0, 0, 0.05)},
        {"insert@2.3", socket + Eigen::Vector3d(0, 0, 0.02)}};
    std::optional<geometry::Joints> last;
    uint32_t step = 1;
    for (const auto& [skill, at] : steps) {
      const auto ik = arm_->kinematics().Inverse(arm_->FlangeForTcp(Down(at)), last);
      ASSERT_FALSE(ik.empty()) << skill;
      if (!last) AddWaypoint(1, ik.front());  // the start
      AddWaypoint(step, ik.front());
      last = ik.front();
      groundcell::SkillCall c;
      c.step(step++);
      c.skill(skill.substr(0, skill.find('@')));
      c.version(skill.substr(skill.find('@') + 1));
      groundcell::SkillArg object;
      object.name("object");
      object.kind(ARG_KIND_ENTITY);
      object.entity(3);
      c.args().push_back(object);
      groundcell::SkillArg target;
      target.name("target");
      target.kind(ARG_KIND_FIXTURE);
      target.fixture_label("A");
      c.args().push_back(target);
      c.makes_contact(c.skill() == "insert");
      projected_.skills().push_back(c);
    }
    projected_.content_sha256(ProjectedContentHash(projected_));
    projected_.id(500);
    sent_ = MakeSent(projected_);
  }
  void AddWaypoint(uint32_t step, const geometry::Joints& q) {
    groundcell::JointWaypoint w;
    w.step(step);
    for (int k = 0; k < 6; ++k) w.joints_rad()[k] = q[k];
    projected_.path().push_back(w);
  }
  static groundcell::Sent MakeSent(const groundcell::Projected& p) {
    groundcell::Sent s;
    s.id(600);
    s.projected_id(p.id());
    s.skills(p.skills());
    s.path(p.path());
    s.content_sha256(p.content_sha256());
    s.prov().dialogue("case-1");
    const std::vector<std::pair<Stage, std::string>> gates{
        {STAGE_PROPOSER, "language_proposer"},    {STAGE_SCHEMA, "schema_gate"},   {STAGE_GROUNDING, "grounding_gate"},
        {STAGE_FRESHNESS, "freshness_gate"},      {STAGE_PRECONDITION, "precondition_gate"},
        {STAGE_GEOMETRY, "geometry_gate"},        {STAGE_APPROVAL, "approval_gate"}};
    uint64_t id = 100;
    for (const auto& [stage, gate] : gates) {
      const uint64_t record = stage == STAGE_GEOMETRY ? p.id() : stage == STAGE_APPROVAL ? s.id() : id++;
      s.lineage().push_back(MakePass(stage, record, gate));
    }
    return s;
  }
  SimResult Run(const groundcell::Sent& s, ExecutionFault fault = {}, const CellConfig* cell = nullptr) {
    SimInput in;
    in.sent = &s;
    in.scene = &scene_;
    in.cell = cell != nullptr ? cell : &Cell();
    in.library = &Library();
    in.arm = arm_.get();
    in.fault = fault;
    return Simulate(in);
  }

  std::unique_ptr<geometry::ArmModel> arm_;
  groundcell::SceneSnapshot scene_;
  groundcell::Projected projected_;
  groundcell::Sent sent_;
};

TEST_F(ControllerCoreTest, AdmitsOnlyTheApprovedProjectionOfAnAllowlistedChainWithEveryGate) {
  EXPECT_EQ(Refusal(sent_, &projected_, Library(), LineageAuthority()), "");
  EXPECT_NE(Refusal(sent_, nullptr, Library(), LineageAuthority()).find("never reached the stub"), std::string::npos);
  groundcell::Sent no_approval = sent_;
  no_approval.lineage().pop_back();
  EXPECT_NE(Refusal(no_approval, &projected_, Library(), LineageAuthority()).find("lineage does not show every gate"), std::string::npos);
  groundcell::Sent other_hash = sent_;
  other_hash.content_sha256(std::string(64, 'a'));
  EXPECT_NE(Refusal(other_hash, &projected_, Library(), LineageAuthority()).find("is not the approved projection's"), std::string::npos);
  groundcell::Sent other_path = sent_;
  other_path.path()[1].joints_rad()[0] += 0.1;
  EXPECT_EQ(Refusal(other_path, &projected_, Library(), LineageAuthority()), "its joint path is not the approved one");
  groundcell::Sent other_chain = sent_;
  other_chain.skills()[0].args()[0].entity(4);
  EXPECT_EQ(Refusal(other_chain, &projected_, Library(), LineageAuthority()), "its skill chain is not the approved one");
  // a forged projection and Sent, consistent with each other, naming a skill outside the library
  groundcell::Projected weld = projected_;
  weld.skills()[3].skill("weld");
  weld.skills()[3].version("1.0");
  weld.content_sha256(ProjectedContentHash(weld));
  EXPECT_EQ(Refusal(MakeSent(weld), &weld, Library(), LineageAuthority()), "skill weld@1.0 is not in the allowlisted library");
}

TEST_F(ControllerCoreTest, ExecutesTheChainDeterministicallyAndSeatsTheObjectInTheSocket) {
  const SimResult a = Run(sent_);
  ASSERT_TRUE(a.executed) << a.detail;
  EXPECT_EQ(a.steps_done, 4u);
  EXPECT_EQ(a.calls, (std::vector<std::string>{"grasp@2.1", "transport@3.0", "precontact@1.4", "insert@2.3"}));
  ASSERT_EQ(a.events.size(), 8u);  // started and completed per step
  EXPECT_EQ(a.events.back().skill_state, "seated");
  EXPECT_EQ(a.held_instance, 3u);
  const auto& bracket = a.end_state[0];
  EXPECT_EQ(bracket.inserted_in(), "A");
  const Eigen::Vector3d socket = Cell().Fixture("A")->pose.xyz;
  EXPECT_NEAR(bracket.pose().position()[0], socket.x(), 0.005);
  EXPECT_NEAR(bracket.pose().position()[1], socket.y(), 0.005);
  EXPECT_FALSE(a.end_state[1].touched());  // the cap, far from the path
  EXPECT_GT(a.tcp_path.size(), 10u);
  EXPECT_FALSE(a.held_path.empty());
  // the same Sent executes identically; another noise seed lands elsewhere
  const SimResult b = Run(sent_);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(b.end_state[0].pose().position()[k], bracket.pose().position()[k]);
  CellConfig other = Cell();
  other.execution_noise.seed = 12345;
  const SimResult c = Run(sent_, {}, &other);
  EXPECT_NE(c.end_state[0].pose().position()[0], bracket.pose().position()[0]);
}

// An approved retreat is its planned lift (the geometry gate plans it): the stub once lifted a
// second 5 cm on top, off the approved path.
TEST_F(ControllerCoreTest, AnApprovedRetreatFollowsItsPlannedLiftAndNoMore) {
  groundcell::Projected p = projected_;
  const auto end = arm_->Tcp([&] {
    geometry::Joints q;
    for (int k = 0; k < 6; ++k) q[k] = p.path().back().joints_rad()[k];
    return q;
  }());
  Eigen::Isometry3d up = end;
  up.translation().z() += 0.10;
  geometry::Joints last;
  for (int k = 0; k < 6; ++k) last[k] = p.path().back().joints_rad()[k];
  const auto ik = arm_->kinematics().Inverse(arm_->FlangeForTcp(up), last);
  ASSERT_FALSE(ik.empty());
  groundcell::JointWaypoint w;
  w.step(5);
  for (int k = 0; k < 6; ++k) w.joints_rad()[k] = ik.front()[k];
  p.path().push_back(w);
  groundcell::SkillCall retreat;
  retreat.step(5);
  retreat.skill("retreat");
  retreat.version("1.0");
  p.skills().push_back(retreat);
  p.content_sha256(ProjectedContentHash(p));
  const SimResult r = Run(MakeSent(p));
  ASSERT_TRUE(r.executed) << r.detail;
  ASSERT_FALSE(r.tcp_path.empty());
  EXPECT_NEAR(r.tcp_path.back().z(), up.translation().z(), 0.005) << "the lift is the planned one, not planned + 5 cm";
}

TEST_F(ControllerCoreTest, AFailedOrOverrunStepRunsItsFallbackAndEndsFailed) {
  const SimResult failed = Run(sent_, ExecutionFault{3, 0});
  EXPECT_FALSE(failed.executed);
  EXPECT_EQ(failed.steps_done, 2u);
  ASSERT_GE(failed.events.size(), 2u);
  const SimEvent& fail = failed.events[failed.events.size() - 2];
  EXPECT_EQ(fail.state, EXEC_STATE_STEP_FAILED);
  EXPECT_EQ(fail.skill, "precontact@1.4");
  EXPECT_EQ(fail.skill_state, "misaligned");  // the skill's own first failure state
  EXPECT_EQ(failed.events.back().state, EXEC_STATE_FALLBACK);
  EXPECT_EQ(failed.events.back().skill, "retreat@1.0");
  EXPECT_EQ(failed.calls.back(), "retreat@1.0");
  EXPECT_EQ(failed.end_state[0].inserted_in(), "");
  EXPECT_NE(failed.detail.find("fallback retreat@1.0 ran"), std::string::npos) << failed.detail;

  const SimResult overrun = Run(sent_, ExecutionFault{0, 2});
  EXPECT_FALSE(overrun.executed);
  const SimEvent& late = overrun.events[overrun.events.size() - 2];
  EXPECT_EQ(late.skill, "transport@3.0");
  EXPECT_EQ(late.skill_state, "timeout");
  EXPECT_DOUBLE_EQ(late.duration_s, 10.0);  // stopped at its deadline
}

}  // namespace
}  // namespace groundcell::controller
