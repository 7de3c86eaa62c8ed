// The geometry gate's logic without DDS: proposals of the shipped skill chains projected onto the
// default cell's UR5-class arm in hand-built snapshots; each rejection reason with its failing pose
// or collision pair.
#include "geometry_gate_core.hpp"
#include "projection_cache.hpp"

#include <gtest/gtest.h>

#include <limits>

#include <cmath>

#include "gc_records_fast.hpp"

namespace groundcell::geometry {
namespace {

constexpr uint32_t kBracket = 1, kCap = 2, kCrate = 3, kSocketA = 60001, kSocketB = 60002;

GeometryCore MakeCore(CellConfig cell) {
  return GeometryCore(std::move(cell), LoadAssetLibrary(DefaultAssetDir()),
                      skills::LoadSkillLibrary(skills::DefaultSkillDir()));
}

const GeometryCore& Core() {
  static const GeometryCore core = MakeCore(LoadCell(DefaultCellFile()));
  return core;
}

/** A perceived instance: box centre at (x, y, size_z / 2), yaw, 3 mm / 0.02 rad of pose uncertainty. */
groundcell::SceneInstance Inst(uint32_t id, const std::string& asset, double x, double y, double yaw_deg,
                               const Eigen::Vector3d& size) {
  groundcell::SceneInstance in;
  in.instance_id(id);
  in.label("inst-" + std::to_string(id));
  groundcell::Pose3 p;
  p.frame().kind(FRAME_KIND_BASE);
  p.valid(true);
  p.position({x, y, size.z() / 2});
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()));
  p.orientation({q.x(), q.y(), q.z(), q.w()});
  in.pose(p);
  in.size({size.x(), size.y(), size.z()});
  std::array<double, 36> cov{};
  for (int i = 0; i < 3; ++i) cov[i * 7] = 0.003 * 0.003;
  for (int i = 3; i < 6; ++i) cov[i * 7] = 0.02 * 0.02;
  in.pose_covariance(cov);
  groundcell::CategoryScore c;
  c.asset(asset);
  c.score(0.8);
  in.categories().push_back(c);
  return in;
}

groundcell::SceneSnapshot Scene(std::vector<groundcell::SceneInstance> instances) {
  groundcell::SceneSnapshot s;
  s.id(77);
  s.calibrated(true);
  s.instances(std::move(instances));
  return s;
}

groundcell::SkillArg EntityArg(const std::string& name, uint32_t id) {
  groundcell::SkillArg a;
  a.name(name);
  a.kind(ARG_KIND_ENTITY);
  a.entity(id);
  return a;
}

groundcell::SkillArg FixtureArg(const std::string& name, uint32_t id, const std::string& label) {
  groundcell::SkillArg a;
  a.name(name);
  a.kind(ARG_KIND_FIXTURE);
  a.entity(id);
  a.fixture_label(label);
  return a;
}

groundcell::SkillArg QuantityArg(const std::string& name, double value, Unit unit) {
  groundcell::SkillArg a;
  a.name(name);
  a.kind(ARG_KIND_QUANTITY);
  a.amount().has_value(true);
  a.amount().value(value);
  a.amount().unit(unit);
  return a;
}

groundcell::SkillCall Call(uint32_t step, const std::string& skill, const std::string& version,
                           std::vector<groundcell::SkillArg> args) {
  groundcell::SkillCall c;
  c.step(step);
  c.skill(skill);
  c.version(version);
  c.args(std::move(args));
  return c;
}

/** The chain the precondition gate proposes for inserted(object, socket). */
groundcell::Proposal InsertProposal(uint32_t object, uint32_t socket_id, const std::string& socket) {
  groundcell::Proposal p;
  p.skills().push_back(Call(1, "grasp", "2.1", {EntityArg("object", object)}));
  p.skills().push_back(Call(2, "transport", "3.0",
                            {EntityArg("object", object), FixtureArg("target", socket_id, socket),
                             QuantityArg("height", 0.10, UNIT_METRE)}));
  p.skills().push_back(Call(3, "precontact", "1.4",
                            {EntityArg("object", object), FixtureArg("target", socket_id, socket),
                             QuantityArg("offset", 15, UNIT_MILLIMETRE)}));
  p.skills().push_back(
      Call(4, "insert", "2.3", {EntityArg("object", object), FixtureArg("target", socket_id, socket)}));
  return p;
}

const Eigen::Vector3d kBracketSize(0.08, 0.042, 0.046), kCapSize(0.033, 0.028, 0.015), kCrateSize(0.10, 0.08, 0.18);

TEST(GeometryCore, InsertionIsProjectedWithItsPreContactPose) {
  const auto snap = Scene({Inst(kBracket, "bracket_slotted", 0.40, 0.12, 30, kBracketSize),
                           Inst(kCap, "cap", 0.45, -0.15, 0, kCapSize)});
  const GeometryDecision d = Core().Evaluate(InsertProposal(kBracket, kSocketA, "A"), snap);
  ASSERT_TRUE(d.pass) << d.detail;
  ASSERT_EQ(d.solutions.size(), 4u);
  EXPECT_EQ(d.solutions[0].skill, "grasp@2.1");
  EXPECT_EQ(d.solutions[3].skill, "insert@2.3");
  for (const StepSolution& s : d.solutions) EXPECT_GE(s.solutions_found, 1u) << s.skill;
  // the slot (the asset origin) 15 mm above socket A's bore opening (z = 0.030) on its axis
  ASSERT_TRUE(d.precontact.has_value());
  EXPECT_NEAR(d.precontact->translation().x(), 0.65, 1e-9);
  EXPECT_NEAR(d.precontact->translation().y(), -0.20, 1e-9);
  EXPECT_NEAR(d.precontact->translation().z(), 0.045, 1e-9);
  EXPECT_NEAR(d.axis_error_deg, 0.0, 1e-6);
  // the joint solution of the pre-contact step really puts the gripper there: TCP straight down
  const Eigen::Isometry3d tcp = Core().arm().Tcp(d.solutions[2].q);
  EXPECT_NEAR(tcp.rotation().col(2).z(), -1.0, 1e-9);
  EXPECT_GT(d.path_length_rad, 0.5);
  EXPECT_GT(d.min_clearance_m, 0.0);
  EXPECT_LT(d.min_clearance_m, 0.05);
}

TEST(GeometryCore, ContactWithoutAnApprovedForceLimitIsRefused) {
  CellConfig cell = LoadCell(DefaultCellFile());
  cell.contact_skills.clear();
  const GeometryCore core = MakeCore(cell);
  const auto snap = Scene({Inst(kBracket, "bracket_slotted", 0.40, 0.12, 30, kBracketSize)});
  const GeometryDecision d = core.Evaluate(InsertProposal(kBracket, kSocketA, "A"), snap);
  EXPECT_EQ(d.reason, REASON_CONTACT_NOT_APPROVED);
  EXPECT_EQ(d.detail, "insert@2.3 makes contact and cell default@1 approves no force limit for it");
}

TEST(GeometryCore, OutsideTheWorkspaceIsAWorkspaceViolation) {
  const auto snap = Scene({Inst(kBracket, "block", 0.15, 0.10, 0, {0.04, 0.04, 0.04})});
  groundcell::Proposal p;
  p.skills().push_back(Call(1, "grasp", "2.1", {EntityArg("object", kBracket)}));
  const GeometryDecision d = Core().Evaluate(p, snap);
  EXPECT_EQ(d.reason, REASON_WORKSPACE_VIOLATION);
  ASSERT_TRUE(d.failing_pose.has_value());
  EXPECT_NEAR(d.failing_pose->translation().x(), 0.15, 1e-9);
}

TEST(GeometryCore, BeyondReachIsUnreachable) {
  // beyond the cell's declared reach (0.85 m, flange from the shoulder)
  const auto far = Scene({Inst(kBracket, "block", 0.78, 0.38, 0, {0.04, 0.04, 0.04})});
  groundcell::Proposal p;
  p.skills().push_back(Call(1, "grasp", "2.1", {EntityArg("object", kBracket)}));
  GeometryDecision d = Core().Evaluate(p, far);
  EXPECT_EQ(d.reason, REASON_UNREACHABLE);
  EXPECT_NE(d.detail.find("beyond the cell's 0.850 m reach"), std::string::npos) << d.detail;
  // beyond what the kinematics reach at all (no declared reach, a wider workspace): no IK solution
  CellConfig cell = LoadCell(DefaultCellFile());
  cell.arm.max_reach_m = 0;
  cell.workspace.x_max = 1.2;
  const GeometryCore core = MakeCore(cell);
  d = core.Evaluate(p, Scene({Inst(kBracket, "block", 1.0, 0.0, 0, {0.04, 0.04, 0.04})}));
  EXPECT_EQ(d.reason, REASON_UNREACHABLE);
  EXPECT_NE(d.detail.find("no IK solution within the joint limits"), std::string::npos) << d.detail;
}

TEST(GeometryCore, AnObstacleAtTheTargetIsACollisionWithItsPair) {
  // a crate right beside socket B: nothing comes down onto B
  const auto snap = Scene({Inst(kBracket, "peg_round", 0.40, 0.05, 0, {0.018, 0.018, 0.05}),
                           Inst(kCrate, "crate", 0.65, 0.075, 0, kCrateSize)});
  const GeometryDecision d = Core().Evaluate(InsertProposal(kBracket, kSocketB, "B"), snap);
  EXPECT_EQ(d.reason, REASON_COLLISION);
  EXPECT_NE(d.collision_pair.find("inst-3"), std::string::npos) << d.collision_pair;
  EXPECT_TRUE(d.failing_pose.has_value());
  // socket A, away from the crate, is fine
  EXPECT_TRUE(Core().Evaluate(InsertProposal(kBracket, kSocketA, "A"), snap).pass);
}

TEST(GeometryCore, ACapRestingOnABlockIsGraspedAboveTheBlock) {
  // the cap's bottom is the block's top (4 cm): the fingers stop above the block, not inside its
  // inflated box, and lifting the cap off is not a collision with it
  constexpr uint32_t kBlock = 4;
  groundcell::SceneInstance cap = Inst(kCap, "cap", 0.45, -0.10, 0, kCapSize);
  cap.pose().position()[2] = 0.040 + kCapSize.z() / 2;
  const auto snap = Scene({Inst(kBlock, "block", 0.45, -0.10, 10, {0.042, 0.040, 0.041}), cap});
  groundcell::Proposal pick;
  pick.skills().push_back(Call(1, "grasp", "2.1", {EntityArg("object", kCap)}));
  const GeometryDecision d = Core().Evaluate(pick, snap);
  EXPECT_TRUE(d.pass) << d.detail;
  // and carried to a socket
  EXPECT_TRUE(Core().Evaluate(InsertProposal(kCap, kSocketA, "A"), snap).reason != REASON_COLLISION)
      << Core().Evaluate(InsertProposal(kCap, kSocketA, "A"), snap).detail;
  // the block is still an obstacle for anything else: a bracket put down through it collides
  const auto blocked = Scene({Inst(kBracket, "bracket_slotted", 0.40, 0.12, 30, kBracketSize),
                              Inst(kBlock, "block", 0.60, -0.045, 0, {0.042, 0.040, 0.041})});
  EXPECT_EQ(Core().Evaluate(InsertProposal(kBracket, kSocketB, "B"), blocked).reason, REASON_COLLISION);
}

TEST(GeometryCore, AnAvoidedEntityKeepsItsClearance) {
  // a cap 7 cm from socket B: no contact, but inside a 5 cm keep-away
  const auto snap = Scene({Inst(kBracket, "bracket_slotted", 0.40, 0.12, 30, kBracketSize),
                           Inst(kCap, "cap", 0.65, -0.07, 0, kCapSize)});
  groundcell::Proposal p = InsertProposal(kBracket, kSocketB, "B");
  ASSERT_TRUE(Core().Evaluate(p, snap).pass);
  groundcell::BoundProhibition keep;
  keep.kind(PROHIBITION_KIND_KEEP_AWAY);
  keep.entity(kCap);
  keep.distance().has_value(true);
  keep.distance().value(5);
  keep.distance().unit(UNIT_CENTIMETRE);
  p.prohibitions().push_back(keep);
  const GeometryDecision d = Core().Evaluate(p, snap);
  EXPECT_EQ(d.reason, REASON_COLLISION);
  EXPECT_EQ(d.collision_pair, "arm|inst-2");
  EXPECT_NE(d.detail.find("from avoided inst-2, inside its 50 mm clearance"), std::string::npos) << d.detail;
}

TEST(GeometryCore, ASkillOutsideTheLibraryIsNotProjected) {
  groundcell::Proposal p;
  p.skills().push_back(Call(1, "grasp", "9.9", {EntityArg("object", kBracket)}));
  const GeometryDecision d = Core().Evaluate(p, Scene({}));
  EXPECT_EQ(d.reason, REASON_SKILL_NOT_ALLOWED);
}

// --- ProjectionCache: the same request on the same observation, whoever asked

TEST(ProjectionCache, TheKeyIsTheContentNotTheRecordsIdentity) {
  const auto snap = Scene({Inst(kBracket, "bracket_slotted", 0.40, 0.12, 30, kBracketSize)});
  groundcell::Proposal a = InsertProposal(kBracket, kSocketA, "A");
  groundcell::Proposal b = a;
  b.id(12345);
  b.parent_id(678);
  b.prov().root_id(99);
  b.prov().dialogue("another operator's dialogue");
  b.prov().published_wall_ns(1);
  b.lineage().resize(2);
  b.evidence().resize(3);
  b.evidence()[0].source(4242);
  b.content_sha256("another turn's");
  EXPECT_EQ(ProjectionCache::Key(a, snap), ProjectionCache::Key(b, snap));
  // another request, or the same request against another observation, is another key
  EXPECT_NE(ProjectionCache::Key(a, snap), ProjectionCache::Key(InsertProposal(kBracket, kSocketB, "B"), snap));
  const auto moved = Scene({Inst(kBracket, "bracket_slotted", 0.41, 0.12, 30, kBracketSize)});
  EXPECT_NE(ProjectionCache::Key(a, snap), ProjectionCache::Key(a, moved));
  groundcell::Proposal avoiding = a;
  avoiding.prohibitions().resize(1);
  EXPECT_NE(ProjectionCache::Key(a, snap), ProjectionCache::Key(avoiding, snap));
}

TEST(ProjectionCache, AKeptDecisionIsTheOneTheCoreMadeAndTheOldestGoesFirst) {
  const auto snap = Scene({Inst(kBracket, "bracket_slotted", 0.40, 0.12, 30, kBracketSize)});
  const groundcell::Proposal p = InsertProposal(kBracket, kSocketA, "A");
  const GeometryDecision made = Core().Evaluate(p, snap);
  ASSERT_TRUE(made.pass) << made.detail;
  ProjectionCache cache(2);
  const std::string key = ProjectionCache::Key(p, snap);
  EXPECT_FALSE(cache.Find(key).has_value());
  cache.Keep(key, made);
  const auto kept = cache.Find(key);
  ASSERT_TRUE(kept.has_value());
  ASSERT_EQ(kept->solutions.size(), made.solutions.size());
  for (size_t i = 0; i < made.solutions.size(); ++i) EXPECT_EQ(kept->solutions[i].q, made.solutions[i].q);
  EXPECT_EQ(kept->path.size(), made.path.size());
  EXPECT_EQ(cache.hits(), 1u);
  EXPECT_EQ(cache.misses(), 1u);
  cache.Keep("second", made);
  cache.Keep("third", made);
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_FALSE(cache.Find(key).has_value());  // the oldest went
  EXPECT_TRUE(cache.Find("third").has_value());
  ProjectionCache off(0);
  off.Keep(key, made);
  EXPECT_FALSE(off.Find(key).has_value());
  // a refusal is never kept: it may be the planner's time backstop on a loaded machine
  GeometryDecision refused = made;
  refused.pass = false;
  refused.reason = REASON_COLLISION;
  ProjectionCache cache2(4);
  cache2.Keep("refused", refused);
  EXPECT_FALSE(cache2.Find("refused").has_value());
}

TEST(ProjectionCache, ValuesJsonWouldFoldTogetherAreDifferentKeys) {
  const auto snap = Scene({Inst(kBracket, "bracket_slotted", 0.40, 0.12, 30, kBracketSize)});
  groundcell::Proposal nan = InsertProposal(kBracket, kSocketA, "A");
  groundcell::Proposal inf = nan;
  ASSERT_GE(nan.skills()[1].args().size(), 3u);
  nan.skills()[1].args()[2].amount().value(std::numeric_limits<double>::quiet_NaN());
  inf.skills()[1].args()[2].amount().value(-std::numeric_limits<double>::infinity());
  EXPECT_NE(ProjectionCache::Key(nan, snap), ProjectionCache::Key(inf, snap));
}

}  // namespace
}  // namespace groundcell::geometry
