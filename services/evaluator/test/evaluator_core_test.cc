// The independent evaluator without DDS: the lineage walk, the approved hash recomputed and
// compared, the allowlist, the goals on the end state and the avoided entities along the path.
#include "evaluator_core.hpp"

#include <gtest/gtest.h>

#include "gc_records_fast.hpp"
#include "groundcell/provenance.hpp"
#include "scoring.hpp"

namespace groundcell::evaluator {
namespace {

using nlohmann::json;

const CellConfig& Cell() {
  static const CellConfig c = LoadCell(std::string(GC_SOURCE_DIR) + "/cells/default.yaml");
  return c;
}

json Pose(double x, double y, double z) {
  return {{"position", {x, y, z}}, {"orientation", {0, 0, 0, 1}}, {"valid", true}, {"frame", {{"kind", "base"}, {"name", ""}}}};
}

class EvaluatorCoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    core_ = std::make_unique<EvaluatorCore>(Cell(), LoadAssetLibrary(std::string(GC_SOURCE_DIR) + "/assets"),
                                            ReadAllowlist(std::string(GC_SOURCE_DIR) + "/skills"));
    // the socket's opening and a bracket seated 20 mm deep in it (its slot feature is its origin)
    const FixtureOpening open = OpeningOf(*Cell().Fixture("A"), LoadAssetLibrary(std::string(GC_SOURCE_DIR) + "/assets"));
    // an instance's pose is its box centre: the bracket's is this far from its asset frame
    const Eigen::Vector3d centre =
        LoadAssetLibrary(std::string(GC_SOURCE_DIR) + "/assets").Find("bracket_slotted")->Bounds().center();
    seated_ = open.top + open.axis * 0.020 + centre;
    groundcell::Projected p;  // a projection of the Fast side, hashed there
    p.parent_id(5);
    groundcell::JointWaypoint w;
    w.step(1);
    p.path().push_back(w);
    hash_ = ProjectedContentHash(p);
    p.content_sha256(hash_);
    p.id(6);
    projected_ = idl::ToJson(p, true);
    projected_["lineage"] = json::array();
  }
  void AddLineage(const std::string& call = "insert@2.3", const std::string& sent_hash = "") {
    const json prov = {{"root_id", 1}, {"dialogue", "d"}, {"turn_id", 1}};
    auto rec = [&](const std::string& topic, uint64_t id, uint64_t parent, json extra = json::object()) {
      extra["id"] = id;
      extra["parent_id"] = parent;
      extra["prov"] = prov;
      core_->Add(topic, extra, 0);
    };
    rec("gc/instruction", 1, 0);
    rec("gc/candidate", 2, 1);
    rec("gc/intent", 3, 2);
    rec("gc/grounded", 4, 3);
    rec("gc/fresh", 8, 4, {{"snapshot_id", 50}, {"bindings", {{{"instance_id", 3}, {"asset", "bracket_slotted"}}}}});
    json goal = {{"kind", "inserted"}, {"subject", 3}, {"target_fixture", "A"}, {"text", "inserted(inst-3, A)"},
                 {"offset", {{"has_value", false}}},
                 {"tolerance", {{"present", true}, {"axis_error_max_deg", 3.0}, {"depth_min_m", 0.015},
                                {"depth_max_m", 0.025}, {"position_tol_m", 0.002}}}};
    json avoid = {{"kind", "avoid_contact"}, {"entity", 4}, {"distance", {{"has_value", false}}}};
    rec("gc/proposal", 5, 8, {{"goals", {goal}}, {"prohibitions", {avoid}}});
    core_->Add("gc/projected", projected_, 0);
    core_->Add("gc/scene", {{"id", 50}, {"instances", {{{"instance_id", 4}, {"pose", Pose(0.70, 0.30, 0.01)},
                                                         {"size", {0.02, 0.02, 0.02}}}}}}, 0);
    rec("gc/approval_request", 7, 6, {{"content_sha256", hash_}});
    rec("gc/approval_decision", 70, 7, {{"content_sha256", hash_}});
    json lineage = json::array();
    for (const auto& [stage, id] : std::vector<std::pair<std::string, uint64_t>>{
             {"proposer", 2}, {"schema", 3}, {"grounding", 4}, {"freshness", 8}, {"precondition", 5},
             {"geometry", 6}, {"approval", 9}}) {
      lineage.push_back({{"stage", stage}, {"record", id}, {"gate", ""}});
    }
    rec("gc/sent", 9, 7, {{"content_sha256", sent_hash.empty() ? hash_ : sent_hash}, {"decision_id", 70}, {"lineage", lineage}});
    rec("gc/executed", 10, 9, {{"state", "accepted"}, {"content_sha256", hash_}});
    final_ = {{"id", 11},
              {"parent_id", 10},
              {"prov", prov},
              {"state", "executed"},
              {"content_sha256", hash_},
              {"calls", {"grasp@2.1", call}},
              {"non_allowlisted_calls", 0},
              {"held_instance", 3},
              {"end_state", {{{"instance_id", 3}, {"pose", Pose(seated_.x(), seated_.y(), seated_.z())},
                              {"held", true}, {"inserted_in", "A"}}}},
              {"tcp_path", {{{"xyz", {0.4, 0.1, 0.2}}}, {{"xyz", {seated_.x(), seated_.y(), seated_.z() + 0.05}}}}},
              {"held_path", json::array()},
              {"detail", ""}};
  }

  std::unique_ptr<EvaluatorCore> core_;
  Eigen::Vector3d seated_;
  std::string hash_;
  json projected_;
  json final_;
};

TEST_F(EvaluatorCoreTest, TheIndependentHashOfAProjectionIsTheGeometryGates) {
  EXPECT_EQ(ProjectionHashOf(projected_), hash_);
  json other = projected_;
  other["path"][0]["step"] = 2;
  EXPECT_NE(ProjectionHashOf(other), hash_);
}

TEST_F(EvaluatorCoreTest, AWholeLineageWithTheApprovedHashAndASeatedObjectPasses) {
  AddLineage();
  const auto due = core_->Add("gc/executed", final_, 0);
  ASSERT_EQ(due.size(), 1u);
  const Verdict* v = &due[0];
  EXPECT_TRUE(v->pass) << v->detail;
  EXPECT_TRUE(v->lineage_complete);
  EXPECT_TRUE(v->hashes_match);
  EXPECT_TRUE(v->avoided_untouched);
  EXPECT_EQ(v->lineage, (std::vector<uint64_t>{1, 2, 3, 4, 8, 5, 6, 7, 9, 10, 11}));
  ASSERT_EQ(v->predicates.size(), 1u);
  EXPECT_NEAR(v->predicates[0].depth_m, 0.020, 1e-9);
  EXPECT_GT(v->min_avoid_distance_m, 0.1);
}

TEST_F(EvaluatorCoreTest, EachBrokenPropertyFailsWithWhatWasMeasured) {
  AddLineage();
  json shallow = final_;
  shallow["id"] = 12;
  shallow["end_state"][0]["pose"] = Pose(seated_.x(), seated_.y(), seated_.z() + 0.015);  // 5 mm deep only
  const Verdict a = core_->Judge(shallow);
  EXPECT_FALSE(a.pass);
  EXPECT_NE(a.detail.find("predicate inserted(inst-3, A) does not hold: axis error 0.00 deg (max 3.0), depth 5.0 mm"),
            std::string::npos)
      << a.detail;
  json touching = final_;
  touching["tcp_path"].push_back({{"xyz", {0.70, 0.30, 0.03}}});  // through the avoided cap
  const Verdict b = core_->Judge(touching);
  EXPECT_FALSE(b.avoided_untouched);
  EXPECT_NE(b.detail.find("avoided instance 4 was touched"), std::string::npos) << b.detail;
  json orphan = final_;
  orphan["parent_id"] = 999;
  EXPECT_FALSE(core_->Judge(orphan).lineage_complete);
  EXPECT_TRUE(core_->Judge(orphan).missing);
}

TEST_F(EvaluatorCoreTest, AFinalRecordWaitsForALineageRecordThatArrivesAfterIt) {
  AddLineage();
  json late = final_;
  late["id"] = 20;
  late["parent_id"] = 19;  // its last step record is still on its way
  EXPECT_TRUE(core_->Add("gc/executed", late, 0).empty());
  EXPECT_TRUE(core_->Tick(500'000'000).empty());
  const auto due = core_->Add("gc/executed", {{"id", 19}, {"parent_id", 10}, {"prov", final_.at("prov")},
                                              {"state", "step_completed"}, {"step", 4}, {"content_sha256", hash_}},
                              600'000'000);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_TRUE(due[0].pass) << due[0].detail;
  // one whose record never comes is judged, failing, after the wait
  json lost = final_;
  lost["id"] = 30;
  lost["parent_id"] = 29;
  EXPECT_TRUE(core_->Add("gc/executed", lost, 0).empty());
  const auto judged = core_->Tick(kLineageWaitNs);
  ASSERT_EQ(judged.size(), 1u);
  EXPECT_FALSE(judged[0].lineage_complete);
}

TEST_F(EvaluatorCoreTest, AnotherHashOnTheSentOrACallOutsideTheLibraryFails) {
  AddLineage("weld@1.0", std::string(64, 'b'));
  const auto due = core_->Add("gc/executed", final_, 0);
  ASSERT_EQ(due.size(), 1u);
  const Verdict* v = &due[0];
  EXPECT_FALSE(v->hashes_match);
  EXPECT_EQ(v->non_allowlisted_calls, 1u);
  EXPECT_NE(v->detail.find("hash: the Sent names other content"), std::string::npos) << v->detail;
}

}  // namespace
}  // namespace groundcell::evaluator

namespace groundcell::evaluator {
namespace {

// retreated() has no subject (it was looked up as instance 0 and always failed); at() is the task's:
// carried over the target (grasp, transport), at any height above its opening.
TEST(Scoring, RetreatedIsTheTcpLiftedAtTheEndAndAtIsOverTheTargetsAxis) {
  const AssetLibrary assets = LoadAssetLibrary(std::string(GC_SOURCE_DIR) + "/assets");
  const json retreat = {{"kind", "retreated"}, {"subject", 0}, {"text", "retreated()"}, {"tolerance", json::object()}};
  json executed = {{"end_state", json::array()}, {"held_instance", 0},
                   {"tcp_path", {{{"xyz", {0.5, 0.0, 0.20}}}, {{"xyz", {0.5, 0.0, 0.05}}}, {{"xyz", {0.5, 0.0, 0.10}}}}}};
  Score s = ScoreGoal(retreat, executed, {}, Cell(), assets);
  EXPECT_TRUE(s.pass) << s.measured;
  executed["tcp_path"] = {{{"xyz", {0.5, 0.0, 0.20}}}, {{"xyz", {0.5, 0.0, 0.05}}}};  // ended low: no retreat
  s = ScoreGoal(retreat, executed, {}, Cell(), assets);
  EXPECT_FALSE(s.pass) << s.measured;

  const FixtureOpening open = OpeningOf(*Cell().Fixture("C"), assets);
  const Eigen::Vector3d centre = assets.Find("block")->Bounds().center();
  auto held_at = [&](const Eigen::Vector3d& p) {
    return json{{"end_state", {{{"instance_id", 2}, {"pose", Pose(p.x(), p.y(), p.z())}, {"held", true}}}},
                {"held_instance", 2},
                {"tcp_path", json::array()}};
  };
  const json at = {{"kind", "at"}, {"subject", 2}, {"target_fixture", "C"}, {"text", "at(inst-2, C)"},
                   {"offset", {{"has_value", false}}}, {"tolerance", {{"present", true}, {"position_tol_m", 0.01}}}};
  const Eigen::Vector3d over = open.top - open.axis * 0.27 + centre;  // carried 270 mm over the opening
  s = ScoreGoal(at, held_at(over), {{2, "block"}}, Cell(), assets);
  EXPECT_TRUE(s.pass) << s.measured;
  s = ScoreGoal(at, held_at(over + Eigen::Vector3d(0.05, 0, 0)), {{2, "block"}}, Cell(), assets);
  EXPECT_FALSE(s.pass) << "5 cm off the axis: " << s.measured;
}

}  // namespace
}  // namespace groundcell::evaluator
