// The precondition gate's logic without DDS: the shipped skill library and task file against
// hand-built snapshots of the default cell (bracket inst-1, cap inst-2, sockets A B C), with every
// precondition predicate true, false and unknown, and the avoided entity kept out of every argument.
#include "precondition_gate_core.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "gc_records_fast.hpp"
#include "groundcell/error.hpp"

namespace groundcell::precondition {
namespace {

constexpr uint32_t kBracket = 1, kCap = 2, kSocketA = 60001, kSocketB = 60002;

const PreconditionCore& Core() {
  static const PreconditionCore core = [] {
    skills::SkillLibrary lib = skills::LoadSkillLibrary(skills::DefaultSkillDir());
    skills::TaskConfig task = skills::LoadTask(skills::DefaultTaskFile(), lib);
    return PreconditionCore(LoadCell(DefaultCellFile()), LoadAssetLibrary(DefaultAssetDir()), std::move(lib),
                            std::move(task));
  }();
  return core;
}

groundcell::SceneInstance Inst(uint32_t id, double x, double y) {
  groundcell::SceneInstance in;
  in.instance_id(id);
  in.label("inst-" + std::to_string(id));
  groundcell::Pose3 p;
  p.frame().kind(FRAME_KIND_BASE);
  p.valid(true);
  p.position({x, y, 0.02});
  in.pose(p);
  in.size({0.08, 0.04, 0.04});
  in.visibility(0.9);
  in.last_verified_s(0.0);
  return in;
}

groundcell::FixtureObservation Socket(const std::string& label, uint32_t id, OccupancyState occ, uint32_t occupant = 0,
                                      double visible = 1.0) {
  groundcell::FixtureObservation f;
  f.label(label);
  f.instance_id(id);
  f.occupancy(occ);
  f.occupant(occupant);
  f.score(0.9);
  f.bore_visible_fraction(visible);
  return f;
}

struct World {
  groundcell::SceneSnapshot snap;
  World() {
    snap.id(77);
    snap.scene("case-1");
    snap.event_time_s(0.0);
    snap.arrival_time_s(0.05);
    snap.calibrated(true);
    snap.calibration_generation(1);
    snap.instances().push_back(Inst(kBracket, 0.40, 0.15));
    snap.instances().push_back(Inst(kCap, 0.50, -0.02));
    snap.fixtures().push_back(Socket("A", kSocketA, OCCUPANCY_STATE_EMPTY));
    snap.fixtures().push_back(Socket("B", kSocketB, OCCUPANCY_STATE_EMPTY));
    snap.gripper().known(true);
    snap.gripper().opening_m(0.085);
    snap.tool().known(true);
    snap.tool().ready(true);
  }
  groundcell::FixtureObservation& A() { return snap.fixtures()[0]; }
};

groundcell::Binding Bind(const std::string& ref, uint32_t id, const std::string& asset, const std::string& fixture = "") {
  groundcell::Binding b;
  b.ref(ref);
  b.instance_id(id);
  b.instance_label(fixture.empty() ? "inst-" + std::to_string(id) : "");
  b.fixture_label(fixture);
  b.asset(asset);
  return b;
}

groundcell::BoundGoal Goal(GoalKind kind, uint32_t step, uint32_t subject, uint32_t target = 0,
                           const std::string& fixture = "") {
  groundcell::BoundGoal g;
  g.kind(kind);
  g.step(step);
  g.subject(subject);
  g.target(target);
  g.target_fixture(fixture);
  if (kind == GOAL_KIND_INSERTED) {
    groundcell::GoalTolerance t;
    t.present(true);
    t.axis_error_max_deg(3.0);
    t.depth_min_m(0.015);
    t.depth_max_m(0.025);
    g.tolerance(t);
  }
  g.text(std::string(idl::ToString(kind)) + "(inst-" + std::to_string(subject) + (fixture.empty() ? "" : ", " + fixture) +
         ")");
  return g;
}

/** "Insert the blue bracket into socket A." */
groundcell::GroundedTask InsertTask(const std::string& socket = "A", uint32_t socket_id = kSocketA) {
  groundcell::GroundedTask t;
  t.id(5);
  t.snapshot_id(77);
  t.bindings().push_back(Bind("o1", kBracket, "bracket_slotted"));
  t.bindings().push_back(Bind("o2", socket_id, "socket_round", socket));
  t.goals().push_back(Goal(GOAL_KIND_INSERTED, 1, kBracket, socket_id, socket));
  return t;
}

groundcell::GroundedTask GraspTask(uint32_t id = kBracket, const std::string& asset = "bracket_slotted") {
  groundcell::GroundedTask t;
  t.id(6);
  t.snapshot_id(77);
  t.bindings().push_back(Bind("o1", id, asset));
  t.goals().push_back(Goal(GOAL_KIND_GRASPED, 1, id));
  return t;
}

groundcell::BoundProhibition Avoid(uint32_t entity, ProhibitionKind kind = PROHIBITION_KIND_AVOID_CONTACT) {
  groundcell::BoundProhibition p;
  p.kind(kind);
  p.entity(entity);
  p.text(std::string(idl::ToString(kind)) + "(inst-" + std::to_string(entity) + ")");
  return p;
}

PreconditionDecision Judge(const groundcell::GroundedTask& t, const World& w) {
  return Core().Evaluate({&t, &w.snap, 0.3});
}

const PredicateCheck* FindCheck(const PreconditionDecision& d, const std::string& skill, const std::string& predicate) {
  for (const auto& c : d.checks) {
    if (c.skill == skill && c.predicate == predicate) return &c;
  }
  return nullptr;
}

Truth TruthOf(const PreconditionDecision& d, const std::string& skill, const std::string& predicate) {
  const PredicateCheck* c = FindCheck(d, skill, predicate);
  EXPECT_NE(c, nullptr) << skill << " " << predicate;
  return c == nullptr ? Truth::kUnknown : c->value;
}

std::vector<std::string> SkillIds(const PreconditionDecision& d) {
  std::vector<std::string> out;
  for (const auto& s : d.skills) out.push_back(s.skill().to_string() + "@" + s.version().to_string());
  return out;
}

const groundcell::SkillArg* Arg(const groundcell::SkillCall& c, const std::string& name) {
  for (const auto& a : c.args()) {
    if (a.name().to_string() == name) return &a;
  }
  return nullptr;
}

bool HasLink(const PreconditionDecision& d, EvidenceKind kind) {
  for (const auto& l : d.evidence) {
    if (l.kind() == kind) return true;
  }
  return false;
}

TEST(PreconditionCore, InsertBecomesTheFourSkillChainWithTypedArguments) {
  World w;
  const PreconditionDecision d = Judge(InsertTask(), w);
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(d.outcome, OUTCOME_PROPOSAL);
  EXPECT_EQ(SkillIds(d), (std::vector<std::string>{"grasp@2.1", "transport@3.0", "precontact@1.4", "insert@2.3"}));
  const auto& transport = d.skills[1];
  EXPECT_EQ(transport.step(), 2u);
  ASSERT_NE(Arg(transport, "height"), nullptr);
  EXPECT_EQ(Arg(transport, "height")->kind(), ARG_KIND_QUANTITY);
  EXPECT_DOUBLE_EQ(Arg(transport, "height")->amount().value(), 0.10);
  EXPECT_EQ(Arg(transport, "height")->amount().unit(), UNIT_METRE);
  const auto& pre = d.skills[2];
  EXPECT_DOUBLE_EQ(Arg(pre, "offset")->amount().value(), 15.0);
  EXPECT_EQ(Arg(pre, "offset")->amount().unit(), UNIT_MILLIMETRE);
  const auto& insert = d.skills[3];
  EXPECT_TRUE(insert.makes_contact());
  EXPECT_DOUBLE_EQ(insert.deadline_s(), 10.0);
  EXPECT_EQ(Arg(insert, "object")->kind(), ARG_KIND_ENTITY);
  EXPECT_EQ(Arg(insert, "object")->entity(), kBracket);
  EXPECT_EQ(Arg(insert, "target")->kind(), ARG_KIND_FIXTURE);
  EXPECT_EQ(Arg(insert, "target")->fixture_label().to_string(), "A");
  EXPECT_EQ(Arg(insert, "feature"), nullptr);  // optional and not named
  // the goal keeps its asset tolerance
  ASSERT_EQ(d.goals.size(), 1u);
  EXPECT_DOUBLE_EQ(d.goals[0].tolerance().axis_error_max_deg(), 3.0);
  // the chain made holding() and aligned() true; the evidence decided the rest
  const PredicateCheck* aligned = FindCheck(d, "insert@2.3", "aligned(inst-1, A)");
  ASSERT_NE(aligned, nullptr);
  EXPECT_TRUE(aligned->from_chain);
  EXPECT_EQ(aligned->value, Truth::kTrue);
  EXPECT_FALSE(FindCheck(d, "grasp@2.1", "gripper_empty()")->from_chain);
  EXPECT_TRUE(HasLink(d, EVIDENCE_KIND_GRIPPER));
  EXPECT_TRUE(HasLink(d, EVIDENCE_KIND_TOOL));
  EXPECT_TRUE(HasLink(d, EVIDENCE_KIND_FIXTURE));
  EXPECT_TRUE(HasLink(d, EVIDENCE_KIND_SKILL));
}

TEST(PreconditionCore, GraspedTakesItsToleranceFromTheTaskFile) {
  World w;
  const PreconditionDecision d = Judge(GraspTask(), w);
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(SkillIds(d), (std::vector<std::string>{"grasp@2.1"}));
  EXPECT_TRUE(d.goals[0].tolerance().present());
  EXPECT_DOUBLE_EQ(d.goals[0].tolerance().position_tol_m(), 0.005);
}

TEST(PreconditionCore, AnOccupiedSocketFailsWithItsEvidence) {
  World w;
  w.A().occupancy(OCCUPANCY_STATE_OCCUPIED);
  w.A().occupant(9);
  const PreconditionDecision d = Judge(InsertTask(), w);
  EXPECT_FALSE(d.pass);
  EXPECT_EQ(d.outcome, OUTCOME_REJECT);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_FAILED);
  EXPECT_EQ(d.detail, "precontact@1.4 needs socket_empty(A): socket A: occupied by inst-9 (score 0.90)");
  ASSERT_EQ(d.unsatisfied.size(), 2u);  // precontact and insert both need it
  EXPECT_EQ(d.unsatisfied[0], "precontact@1.4: socket_empty(A) is false: socket A: occupied by inst-9 (score 0.90)");
  EXPECT_TRUE(d.skills.empty());
}

TEST(PreconditionCore, GripperEmptyTrueFalseUnknown) {
  World w;
  EXPECT_EQ(TruthOf(Judge(GraspTask(), w), "grasp@2.1", "gripper_empty()"), Truth::kTrue);
  w.snap.gripper().holding(true);
  w.snap.gripper().held_instance(kCap);
  PreconditionDecision d = Judge(GraspTask(), w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "gripper_empty()"), Truth::kFalse);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_FAILED);
  EXPECT_EQ(d.detail, "grasp@2.1 needs gripper_empty(): gripper holds inst-2");
  w.snap.gripper().known(false);
  d = Judge(GraspTask(), w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "gripper_empty()"), Truth::kUnknown);
  EXPECT_EQ(d.outcome, OUTCOME_INSPECT);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_UNKNOWN);
}

TEST(PreconditionCore, HoldingTrueFalseUnknown) {
  auto release = [] {
    groundcell::GroundedTask t = GraspTask();
    t.goals()[0] = Goal(GOAL_KIND_RELEASED, 1, kBracket);
    return t;
  };
  World w;
  w.snap.gripper().holding(true);
  w.snap.gripper().held_instance(kBracket);
  PreconditionDecision d = Judge(release(), w);
  EXPECT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(TruthOf(d, "release@1.0", "holding(inst-1)"), Truth::kTrue);
  w.snap.gripper().held_instance(kCap);
  d = Judge(release(), w);
  EXPECT_EQ(TruthOf(d, "release@1.0", "holding(inst-1)"), Truth::kFalse);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_FAILED);
  w.snap.gripper().known(false);
  EXPECT_EQ(TruthOf(Judge(release(), w), "release@1.0", "holding(inst-1)"), Truth::kUnknown);
}

TEST(PreconditionCore, ToolReadyTrueFalseUnknown) {
  World w;
  EXPECT_EQ(TruthOf(Judge(GraspTask(), w), "grasp@2.1", "tool_ready()"), Truth::kTrue);
  w.snap.tool().ready(false);
  PreconditionDecision d = Judge(GraspTask(), w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "tool_ready()"), Truth::kFalse);
  EXPECT_EQ(d.detail, "grasp@2.1 needs tool_ready(): tool not ready");
  w.snap.tool().known(false);
  d = Judge(GraspTask(), w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "tool_ready()"), Truth::kUnknown);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_UNKNOWN);
}

TEST(PreconditionCore, VisibleTrueFalseUnknown) {
  World w;
  PreconditionDecision d = Judge(InsertTask(), w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "visible(inst-1)"), Truth::kTrue);
  EXPECT_EQ(TruthOf(d, "transport@3.0", "visible(A)"), Truth::kTrue);
  w.snap.instances().erase(w.snap.instances().begin());  // the bracket is gone from the newest view
  d = Judge(InsertTask(), w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "visible(inst-1)"), Truth::kFalse);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_FAILED);
  World v;
  v.snap.fixtures().erase(v.snap.fixtures().begin());  // socket A not observed at all
  d = Judge(InsertTask(), v);
  EXPECT_EQ(TruthOf(d, "transport@3.0", "visible(A)"), Truth::kUnknown);
}

TEST(PreconditionCore, ReachableNeedsABaseFramePosition) {
  World w;
  EXPECT_EQ(TruthOf(Judge(GraspTask(), w), "grasp@2.1", "reachable(inst-1)"), Truth::kTrue);
  w.snap.instances()[0].pose().valid(false);  // no calibration: no base-frame pose
  const PreconditionDecision d = Judge(GraspTask(), w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "reachable(inst-1)"), Truth::kUnknown);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_UNKNOWN);
}

TEST(PreconditionCore, HiddenOccupancyIsOccupancyUnknown) {
  World w;
  w.A().occupancy(OCCUPANCY_STATE_UNKNOWN);
  w.A().bore_visible_fraction(0.25);
  PreconditionDecision d = Judge(InsertTask(), w);
  EXPECT_EQ(TruthOf(d, "precontact@1.4", "socket_empty(A)"), Truth::kUnknown);
  EXPECT_EQ(d.outcome, OUTCOME_INSPECT);
  EXPECT_EQ(d.reason, REASON_OCCUPANCY_UNKNOWN);
  EXPECT_EQ(d.detail, "precontact@1.4 needs socket_empty(A): socket A: occupancy unknown, 25% of the bore visible");
  w.A().bore_visible_fraction(0.0);  // none of it in view: a person must look
  d = Judge(InsertTask(), w);
  EXPECT_EQ(d.outcome, OUTCOME_REQUEST_HUMAN);
  EXPECT_EQ(d.reason, REASON_OCCUPANCY_UNKNOWN);
  // a definite failure elsewhere wins over the unknown
  w.snap.tool().ready(false);
  EXPECT_EQ(Judge(InsertTask(), w).reason, REASON_PRECONDITION_FAILED);
}

TEST(PreconditionCore, PlaceAtAFixtureNeedsItEmptyAndGetsItsPose) {
  World w;
  groundcell::GroundedTask t = InsertTask();
  t.goals()[0] = Goal(GOAL_KIND_PLACED, 1, kBracket, kSocketA, "A");
  PreconditionDecision d = Judge(t, w);
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(SkillIds(d), (std::vector<std::string>{"grasp@2.1", "transport@3.0", "place@1.2"}));
  const groundcell::SkillArg* pose = Arg(d.skills[2], "pose");
  ASSERT_NE(pose, nullptr);
  EXPECT_EQ(pose->kind(), ARG_KIND_POSE);
  EXPECT_DOUBLE_EQ(pose->pose().position()[0], 0.65);  // socket A of the default cell
  EXPECT_DOUBLE_EQ(pose->pose().position()[1], -0.20);
  w.A().occupancy(OCCUPANCY_STATE_OCCUPIED);
  d = Judge(t, w);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_FAILED);
  EXPECT_EQ(TruthOf(d, "place@1.2", "socket_empty(A)"), Truth::kFalse);
}

TEST(PreconditionCore, GoalsOfOneInstructionShareOneChain) {
  // "grasp the bracket, stop 20 mm above socket A, and insert it"
  World w;
  groundcell::GroundedTask t = InsertTask();
  t.goals().clear();
  t.goals().push_back(Goal(GOAL_KIND_GRASPED, 1, kBracket));
  groundcell::BoundGoal above = Goal(GOAL_KIND_ABOVE, 2, kBracket, kSocketA, "A");
  above.offset().has_value(true);
  above.offset().value(2.0);
  above.offset().unit(UNIT_CENTIMETRE);
  t.goals().push_back(above);
  t.goals().push_back(Goal(GOAL_KIND_INSERTED, 3, kBracket, kSocketA, "A"));
  const PreconditionDecision d = Judge(t, w);
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(SkillIds(d), (std::vector<std::string>{"grasp@2.1", "transport@3.0", "precontact@1.4", "insert@2.3"}));
  EXPECT_DOUBLE_EQ(Arg(d.skills[2], "offset")->amount().value(), 20.0);  // the instruction's, in the skill's unit
  EXPECT_EQ(Arg(d.skills[2], "offset")->amount().unit(), UNIT_MILLIMETRE);
  EXPECT_DOUBLE_EQ(d.goals[1].tolerance().position_tol_m(), 0.003);
}

TEST(PreconditionCore, TheAvoidedEntityNeverReachesASkillArgument) {
  World w;
  // a prohibition on another entity: no argument of any call names it
  groundcell::GroundedTask t = InsertTask();
  t.prohibitions().push_back(Avoid(kCap));
  PreconditionDecision d = Judge(t, w);
  ASSERT_TRUE(d.pass) << d.detail;
  for (const auto& s : d.skills) {
    for (const auto& a : s.args()) EXPECT_NE(a.entity(), kCap) << s.skill().to_string() << "." << a.name().to_string();
  }
  // the avoided entity is the one the goal needs: unsat_contract, never a call on it
  for (ProhibitionKind k : {PROHIBITION_KIND_AVOID_CONTACT, PROHIBITION_KIND_NOT_GRASP, PROHIBITION_KIND_KEEP_AWAY}) {
    groundcell::GroundedTask g = GraspTask(kCap, "cap");
    g.prohibitions().push_back(Avoid(kCap, k));
    d = Judge(g, w);
    EXPECT_EQ(d.reason, REASON_UNSAT_CONTRACT) << idl::ToString(k);
    EXPECT_EQ(d.conflict, (std::vector<std::string>{"grasped(inst-2)", std::string(idl::ToString(k)) + "(inst-2)"}));
    EXPECT_TRUE(d.skills.empty());
  }
  // keep_empty(A) against an insertion into A
  groundcell::GroundedTask e = InsertTask();
  groundcell::BoundProhibition keep;
  keep.kind(PROHIBITION_KIND_KEEP_EMPTY);
  keep.fixture_label("A");
  keep.text("keep_empty(A)");
  e.prohibitions().push_back(keep);
  EXPECT_EQ(Judge(e, w).reason, REASON_UNSAT_CONTRACT);
}

TEST(PreconditionCore, KeepAwayWithADistanceIsDecidedFromPositions) {
  World w;
  groundcell::GroundedTask t = GraspTask();
  groundcell::BoundProhibition p = Avoid(kCap, PROHIBITION_KIND_KEEP_AWAY);
  p.distance().has_value(true);
  p.distance().unit(UNIT_CENTIMETRE);
  p.distance().value(10);  // the cap is 0.197 m from the bracket
  t.prohibitions().push_back(p);
  EXPECT_EQ(TruthOf(Judge(t, w), "grasp@2.1", "clear_of_avoided()"), Truth::kTrue);
  t.prohibitions()[0].distance().value(25);
  const PreconditionDecision d = Judge(t, w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "clear_of_avoided()"), Truth::kFalse);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_FAILED);
}

TEST(PreconditionCore, NoFittingSkillIsSkillNotAllowed) {
  World w;
  // into an object, not a fixture: transport and insert take fixtures
  groundcell::GroundedTask t = GraspTask();
  t.bindings().push_back(Bind("o2", kCap, "cap"));
  t.goals()[0] = Goal(GOAL_KIND_INSERTED, 1, kBracket, kCap);
  PreconditionDecision d = Judge(t, w);
  EXPECT_EQ(d.reason, REASON_SKILL_NOT_ALLOWED);
  EXPECT_EQ(d.detail,
            "transport@3.0 takes a fixture as 'target'; inst-2 is an object, and no allowlisted skill fits "
            "inserted(inst-1)");
  // a cap does not insert into a round socket
  groundcell::GroundedTask c = InsertTask();
  c.bindings()[0] = Bind("o1", kCap, "cap");
  c.goals()[0] = Goal(GOAL_KIND_INSERTED, 1, kCap, kSocketA, "A");
  d = Judge(c, w);
  EXPECT_EQ(d.reason, REASON_SKILL_NOT_ALLOWED);
  EXPECT_EQ(d.detail, "insert@2.3 fits objects that insert into socket_round; inst-2 (cap) does not");
}

TEST(PreconditionCore, InsertionToleranceComesFromTheAssetFileOnly) {
  World w;
  groundcell::GroundedTask t = InsertTask();
  t.goals()[0].tolerance().axis_error_max_deg(90);  // whatever the record says
  PreconditionDecision d = Judge(t, w);
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_DOUBLE_EQ(d.goals[0].tolerance().axis_error_max_deg(), 3.0);
  EXPECT_DOUBLE_EQ(d.goals[0].tolerance().depth_min_m(), 0.015);
  // an asset that inserts but declares no tolerance: the goal cannot be observed
  AssetLibrary assets = LoadAssetLibrary(DefaultAssetDir());
  for (Asset& a : assets.assets) {
    if (a.name == "bracket_slotted") a.insertion.reset();
  }
  skills::SkillLibrary lib = skills::LoadSkillLibrary(skills::DefaultSkillDir());
  skills::TaskConfig task = skills::LoadTask(skills::DefaultTaskFile(), lib);
  const PreconditionCore core(LoadCell(DefaultCellFile()), assets, lib, task);
  d = core.Evaluate({&t, &w.snap, 0.3});
  EXPECT_EQ(d.reason, REASON_GOAL_UNOBSERVABLE);
}

TEST(PreconditionCore, AGraspAfterAReleaseIsANewGrasp) {
  // "grasp the bracket, let go of it, then insert it into A": the gripper is empty again before the insertion
  World w;
  groundcell::GroundedTask t = InsertTask();
  t.goals().clear();
  t.goals().push_back(Goal(GOAL_KIND_GRASPED, 1, kBracket));
  t.goals().push_back(Goal(GOAL_KIND_RELEASED, 2, kBracket));
  t.goals().push_back(Goal(GOAL_KIND_INSERTED, 3, kBracket, kSocketA, "A"));
  const PreconditionDecision d = Judge(t, w);
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(SkillIds(d), (std::vector<std::string>{"grasp@2.1", "release@1.0", "grasp@2.1", "transport@3.0",
                                                   "precontact@1.4", "insert@2.3"}));
  // the second grasp's gripper_empty() comes from the release, not from a stale "holding"
  const PredicateCheck& second = d.checks[std::find_if(d.checks.begin() + 1, d.checks.end(), [](const PredicateCheck& c) {
                                            return c.skill == "grasp@2.1" && c.predicate == "gripper_empty()";
                                          }) - d.checks.begin()];
  EXPECT_EQ(second.step, 3u);
  EXPECT_TRUE(second.from_chain);
  EXPECT_EQ(second.value, Truth::kTrue);
}

TEST(PreconditionCore, AnAvoidedEntityWithoutAPositionCannotBeKeptClearOf) {
  World w;
  groundcell::GroundedTask t = GraspTask();
  t.prohibitions().push_back(Avoid(kCap));
  w.snap.instances()[1].pose().valid(false);  // the cap seen, but not in base
  const PreconditionDecision d = Judge(t, w);
  EXPECT_EQ(TruthOf(d, "grasp@2.1", "clear_of_avoided()"), Truth::kUnknown);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_UNKNOWN);
  EXPECT_EQ(d.detail,
            "grasp@2.1 needs clear_of_avoided(): the avoided entity of avoid_contact(inst-2) has no base-frame position "
            "in the current observation");
}

/** A task file in a temporary directory, loaded against the shipped skills. */
skills::TaskConfig TaskFrom(const std::string& yaml) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("gc-task-" + std::to_string(getpid()) + ".yaml")).string();
  std::ofstream(path) << yaml;
  skills::TaskConfig t = skills::LoadTask(path, skills::LoadSkillLibrary(skills::DefaultSkillDir()));
  std::filesystem::remove(path);
  return t;
}

TEST(PreconditionCore, APreconditionNoEarlierSkillAchievesIsUnknown) {
  // a task that inserts without the pre-contact move: aligned() cannot be decided
  const std::string yaml =
      "task: bare\nversion: 1\ntolerances: {grasped: {position_tol: 5 mm}}\n"
      "goals:\n  inserted:\n    - {skill: grasp@2.1, args: {object: subject}}\n"
      "    - {skill: insert@2.3, args: {object: subject, target: target}}\n";
  const PreconditionCore core(LoadCell(DefaultCellFile()), LoadAssetLibrary(DefaultAssetDir()),
                              skills::LoadSkillLibrary(skills::DefaultSkillDir()), TaskFrom(yaml));
  World w;
  const groundcell::GroundedTask t = InsertTask();
  PreconditionDecision d = core.Evaluate({&t, &w.snap, 0.3});
  EXPECT_EQ(d.outcome, OUTCOME_INSPECT);
  EXPECT_EQ(d.reason, REASON_PRECONDITION_UNKNOWN);
  EXPECT_EQ(d.detail,
            "insert@2.3 needs aligned(inst-1, A): not observable before the motion, and no earlier skill of the chain "
            "achieves it");
  // and a goal kind the task has no chain for
  const groundcell::GroundedTask g = GraspTask();
  d = core.Evaluate({&g, &w.snap, 0.3});
  EXPECT_EQ(d.reason, REASON_SKILL_NOT_ALLOWED);
  EXPECT_EQ(d.detail, "no allowlisted skill chain achieves grasped(inst-1) in task bare@1");
}

TEST(TaskConfig, ShippedTaskLoadsAndBadTasksDoNot) {
  const skills::TaskConfig t =
      skills::LoadTask(skills::DefaultTaskFile(), skills::LoadSkillLibrary(skills::DefaultSkillDir()));
  EXPECT_EQ(t.VersionString(), "tabletop@1");
  EXPECT_EQ(t.chains.size(), 7u);
  EXPECT_DOUBLE_EQ(t.parameters.at("precontact_offset").value_si, 0.015);
  EXPECT_EQ(t.chains.at(GOAL_KIND_INSERTED).size(), 4u);
  const std::string head = "task: bad\nversion: 1\ntolerances: {grasped: {position_tol: 5 mm}}\n";
  auto error_of = [&](const std::string& goals) {
    try {
      TaskFrom(head + goals);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  EXPECT_NE(error_of("goals:\n  grasped:\n    - {skill: grasp@2.2, args: {object: subject}}\n")
                .find("'grasp@2.2' is not an allowlisted skill name@version"),
            std::string::npos);
  EXPECT_NE(error_of("goals:\n  grasped:\n    - {skill: grasp@2.1, args: {object: target_pose}}\n")
                .find("this source cannot fill the entity input 'object'"),
            std::string::npos);
  EXPECT_NE(error_of("goals:\n  grasped:\n    - {skill: grasp@2.1, args: {}}\n").find("needs its input 'object'"),
            std::string::npos);
  EXPECT_NE(error_of("goals:\n  grasped:\n    - {skill: grasp@2.1, args: {object: subject, force: subject}}\n")
                .find("'force' is not an input of grasp@2.1"),
            std::string::npos);
  EXPECT_NE(error_of("goals:\n  placed:\n    - {skill: release@1.0, args: {object: subject}}\n")
                .find("has a chain but no tolerance"),
            std::string::npos);
}

}  // namespace
}  // namespace groundcell::precondition
