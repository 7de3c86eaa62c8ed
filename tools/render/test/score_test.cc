// The perception scorer on hand-made snapshots over rendered truth: matching, boxes, masks,
// position and yaw errors, colour, category, relations per frame and fixture occupancy.
#include "score.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "groundcell/error.hpp"
#include "groundcell/spatial.hpp"
#include "groundcell/units.hpp"
#include "render.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::render {
namespace {

struct Box {
  int x0, y0, x1, y1;
};

Box TruthBox(const cv::Mat& truth, uint16_t id) {
  Box b{1 << 30, 1 << 30, -1, -1};
  for (int y = 0; y < truth.rows; ++y) {
    for (int x = 0; x < truth.cols; ++x) {
      if (truth.at<uint16_t>(y, x) != id) continue;
      b.x0 = std::min(b.x0, x);
      b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x + 1);
      b.y1 = std::max(b.y1, y + 1);
    }
  }
  return b;
}

SceneInstance Instance(uint32_t id, const Box& box, const std::string& color,
                       const std::vector<std::pair<std::string, double>>& categories) {
  SceneInstance in;
  in.instance_id(id);
  in.box().x0(box.x0);
  in.box().y0(box.y0);
  in.box().x1(box.x1);
  in.box().y1(box.y1);
  in.color().name(color);
  for (const auto& [asset, score] : categories) {
    CategoryScore c;
    c.asset(asset);
    c.score(score);
    in.categories().push_back(c);
  }
  return in;
}

void SetPose(SceneInstance& in, double x, double y, double z, double yaw_deg) {
  in.pose().frame().kind(FRAME_KIND_BASE);
  in.pose().valid(true);
  in.pose().position({x, y, z});
  const double h = yaw_deg * kPi / 360.0;
  in.pose().orientation({0.0, 0.0, std::sin(h), std::cos(h)});
}

SceneRelation Relation(RelationKind kind, uint32_t subject, uint32_t anchor, FrameKind frame, bool holds) {
  SceneRelation r;
  r.kind(kind);
  r.subject(subject);
  r.anchor(anchor);
  r.frame().kind(frame);
  r.margin_m(DefaultMargin(kind));
  r.holds(holds);
  return r;
}

FixtureObservation Fixture(const std::string& label, uint32_t instance, OccupancyState state) {
  FixtureObservation f;
  f.label(label);
  f.instance_id(instance);
  f.occupancy(state);
  return f;
}

class ScoreTest : public ::testing::Test {
 protected:
  LoadedScene Scene(const std::string& name, const std::string& body) {
    scratch_.Write(name + "/scene.yaml", "scene: " + name + "\ncell: default\n" + body);
    return LoadSceneDir(scratch_.path() + "/" + name);
  }
  void SetUp() override {
    in_ =
        Scene("score",
              "objects:\n"
              "  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.12, 0.0], yaw_deg: 30}}\n"
              "  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.45, -0.15, 0.0]}}\n");
    truth_ = RenderState(in_.scene, in_.cell, in_.assets, 0.0, 0).truth;
    labels_ = cv::Mat::zeros(truth_.size(), CV_16UC1);
    labels_.setTo(7, truth_ == kTruthObjectBase);
    labels_.setTo(9, truth_ == kTruthObjectBase + 1);
    labels_(cv::Rect(50, 400, 10, 10)).setTo(11);  // a perceived thing on the table: no truth
  }
  /** The reference snapshot: everything exact except what each expectation below names. */
  SceneSnapshot Snapshot() const {
    SceneSnapshot s;
    SceneInstance bracket =
        Instance(7, TruthBox(truth_, 1), "blue", {{"bracket_plain", 0.6}, {"bracket_slotted", 0.4}});
    SetPose(bracket, 0.403, 0.124, 0.0225, 40.0);  // 5 mm and 10 degrees off
    Box cap_box = TruthBox(truth_, 2);
    cap_box.x1 = cap_box.x0 + 2 * (cap_box.x1 - cap_box.x0);  // twice as wide: box IoU 0.5
    SceneInstance cap = Instance(9, cap_box, "orange", {{"peg_round", 0.2}, {"cap", 0.7}});
    SetPose(cap, 0.45, -0.15, 0.006, 123.0);  // exact centre; yaw of a cylinder is not scored
    SceneInstance ghost = Instance(11, {50, 400, 60, 410}, "gray", {{"block", 0.9}});
    s.instances({bracket, cap, ghost});
    s.relations({Relation(RELATION_KIND_LEFT_OF, 7, 9, FRAME_KIND_BASE, true),       // truth holds: right
                 Relation(RELATION_KIND_RIGHT_OF, 7, 9, FRAME_KIND_BASE, true),      // truth fails: wrong
                 Relation(RELATION_KIND_INSIDE, 9, 21, FRAME_KIND_BASE, false),      // cap not in B: right
                 Relation(RELATION_KIND_LEFT_OF, 7, 9, FRAME_KIND_OPERATOR, false),  // right
                 Relation(RELATION_KIND_LEFT_OF, 7, 9, FRAME_KIND_CAMERA, true),     // wrong
                 Relation(RELATION_KIND_NEAR, 7, 99, FRAME_KIND_BASE, true),         // 99 unknown: skipped
                 Relation(RELATION_KIND_NEAR, 11, 9, FRAME_KIND_BASE, true)});       // 11 unmatched: skipped
    s.fixtures({Fixture("A", 20, OCCUPANCY_STATE_EMPTY), Fixture("B", 21, OCCUPANCY_STATE_OCCUPIED),
                Fixture("C", 22, OCCUPANCY_STATE_UNKNOWN)});
    return s;
  }

  testing::ScratchDir scratch_{"gc-score-test"};
  LoadedScene in_;
  cv::Mat truth_, labels_;
};

TEST_F(ScoreTest, HandMadeSnapshot) {
  const PerceptionScores s = ScorePerception(in_.scene, in_.cell, in_.assets, truth_, Snapshot(), labels_);
  EXPECT_EQ(s.truth_objects, 2);
  EXPECT_EQ(s.perceived_instances, 3);
  ASSERT_EQ(s.matches.size(), 2U);
  EXPECT_EQ(s.instance_to_truth, (std::map<uint32_t, std::string>{{7, "bracket-1"}, {9, "cap-1"}}));
  EXPECT_EQ(s.unmatched_instances, std::vector<uint32_t>{11});
  EXPECT_TRUE(s.unmatched_truth.empty());
  EXPECT_DOUBLE_EQ(*s.Precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(*s.MaskIouMean(), 1.0);
  EXPECT_DOUBLE_EQ(s.matches[0].box_iou, 1.0);
  EXPECT_DOUBLE_EQ(s.matches[1].box_iou, 0.5);
  EXPECT_DOUBLE_EQ(*s.BoxIouMean(), 0.75);
  EXPECT_DOUBLE_EQ(*s.RecallAtIou05(), 1.0);  // 0.5 counts
  // truth centre of the bracket: its bounds centre (0, 0, 0.0225) at (0.40, 0.12)
  EXPECT_NEAR(*s.matches[0].position_error_mm, 5.0, 1e-9);
  EXPECT_NEAR(*s.matches[1].position_error_mm, 0.0, 1e-9);
  EXPECT_NEAR(*s.PositionErrorMeanMm(), 2.5, 1e-9);
  EXPECT_NEAR(*s.PositionErrorMaxMm(), 5.0, 1e-9);
  EXPECT_NEAR(*s.matches[0].yaw_error_deg, 10.0, 1e-9);
  EXPECT_FALSE(s.matches[1].yaw_error_deg.has_value());
  EXPECT_NEAR(*s.YawErrorMeanDeg(), 10.0, 1e-9);
  EXPECT_EQ(s.matches[1].perceived_color, "orange");
  EXPECT_EQ(s.matches[1].truth_color, "red");
  EXPECT_EQ(s.Color().correct, 1);
  EXPECT_EQ(s.Color().total, 2);
  EXPECT_EQ(s.matches[0].perceived_asset, "bracket_plain");
  EXPECT_FALSE(s.matches[0].category_correct);
  EXPECT_TRUE(s.matches[1].category_correct);
  EXPECT_DOUBLE_EQ(*s.Category().Rate(), 0.5);
  ASSERT_EQ(s.relations.size(), 3U);
  EXPECT_EQ(s.relations.at(FRAME_KIND_BASE).correct, 2);
  EXPECT_EQ(s.relations.at(FRAME_KIND_BASE).total, 3);
  EXPECT_EQ(s.relations.at(FRAME_KIND_OPERATOR).correct, 1);
  EXPECT_EQ(s.relations.at(FRAME_KIND_OPERATOR).total, 1);
  EXPECT_EQ(s.relations.at(FRAME_KIND_CAMERA).correct, 0);
  EXPECT_EQ(s.relations.at(FRAME_KIND_CAMERA).total, 1);
  ASSERT_EQ(s.relation_misses.size(), 2U);
  EXPECT_EQ(s.relation_misses[0].kind, RELATION_KIND_RIGHT_OF);
  EXPECT_EQ(s.relation_misses[0].frame, FRAME_KIND_BASE);
  // right_of(bracket, cap) in base: right = -y, so -0.12 - 0.15 - 0.02 = -0.29 m
  EXPECT_NEAR(s.relation_misses[0].truth_value_m, -0.29, 1e-9);
  EXPECT_EQ(s.relation_misses[1].frame, FRAME_KIND_CAMERA);
  EXPECT_EQ(s.occupancy.correct, 1);  // A empty: right; B occupied, C unknown: wrong
  EXPECT_EQ(s.occupancy.total, 3);
  ASSERT_EQ(s.fixtures.size(), 3U);
  EXPECT_EQ(s.fixtures[2].perceived, OCCUPANCY_STATE_UNKNOWN);
  EXPECT_FALSE(s.fixtures[2].truth.occluded);

  const nlohmann::json j = ToJson(s);
  EXPECT_EQ(j["matched"], 2);
  EXPECT_DOUBLE_EQ(j["box_iou_mean"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["recall_at_iou_0_5"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["color_accuracy"]["rate"].get<double>(), 0.5);
  EXPECT_EQ(j["relation_accuracy"]["base"]["correct"], 2);
  EXPECT_EQ(j["relation_accuracy"]["camera"]["total"], 1);
  EXPECT_EQ(j["occupancy_accuracy"]["correct"], 1);
  EXPECT_EQ(j["instance_to_truth"]["7"], "bracket-1");
  EXPECT_EQ(j["matches"][1]["yaw_error_deg"], nullptr);
  EXPECT_EQ(j["fixtures"][1]["perceived"], "occupied");
  EXPECT_EQ(j["fixtures"][1]["truth"], "empty");
  EXPECT_EQ(j["unmatched_instances"][0], 11);
  EXPECT_EQ(j["relation_misses"][0]["kind"], "right_of");
  EXPECT_EQ(j["relation_misses"][1]["frame"], "camera");
}

TEST_F(ScoreTest, GreedyMatchingOnMaskIou) {
  // the bracket's pixels split between two instances: 70 % to 5, 30 % to 6; the cap gets a
  // quarter of its pixels labelled (IoU 0.25 < 0.3: no match)
  cv::Mat labels = cv::Mat::zeros(truth_.size(), CV_16UC1);
  int bracket = 0, cap = 0;
  for (int y = 0; y < truth_.rows; ++y) {
    for (int x = 0; x < truth_.cols; ++x) {
      bracket += truth_.at<uint16_t>(y, x) == 1 ? 1 : 0;
      cap += truth_.at<uint16_t>(y, x) == 2 ? 1 : 0;
    }
  }
  const int to5 = bracket * 7 / 10, cap_labelled = cap / 4;
  int seen_b = 0, seen_c = 0;
  for (int y = 0; y < truth_.rows; ++y) {
    for (int x = 0; x < truth_.cols; ++x) {
      const uint16_t t = truth_.at<uint16_t>(y, x);
      if (t == 1) labels.at<uint16_t>(y, x) = seen_b++ < to5 ? 5 : 6;
      if (t == 2 && seen_c++ < cap_labelled) labels.at<uint16_t>(y, x) = 8;
    }
  }
  SceneSnapshot snap;
  snap.instances({Instance(5, TruthBox(truth_, 1), "blue", {{"bracket_slotted", 1.0}}),
                  Instance(6, TruthBox(truth_, 1), "blue", {{"bracket_slotted", 1.0}}),
                  Instance(8, TruthBox(truth_, 2), "red", {{"cap", 1.0}})});
  const PerceptionScores s = ScorePerception(in_.scene, in_.cell, in_.assets, truth_, snap, labels);
  ASSERT_EQ(s.matches.size(), 1U);
  EXPECT_EQ(s.matches[0].instance_id, 5U);
  EXPECT_DOUBLE_EQ(s.matches[0].mask_iou, static_cast<double>(to5) / bracket);
  EXPECT_FALSE(s.matches[0].position_error_mm.has_value());  // no pose perceived
  EXPECT_EQ(s.unmatched_truth, std::vector<std::string>{"cap-1"});
  EXPECT_EQ(s.unmatched_instances, (std::vector<uint32_t>{6, 8}));
  EXPECT_DOUBLE_EQ(*s.RecallAtIou05(), 0.5);
  EXPECT_DOUBLE_EQ(*s.Color().Rate(), 1.0);
  EXPECT_TRUE(s.relations.empty());
  EXPECT_EQ(s.occupancy.correct, 0);  // no fixture observations: unknown, and nothing is occluded
  EXPECT_EQ(s.occupancy.total, 3);
}

TEST_F(ScoreTest, OccludedFixtureIsRightWhenUnknown) {
  const LoadedScene occ =
      Scene("occ",
            "objects:\n"
            "  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.15, 0.0]}}\n"
            "occluders:\n  - {box: [0.10, 0.10, 0.02], xyz: [0.86, -0.135, 0.24]}\n");
  const cv::Mat truth = RenderState(occ.scene, occ.cell, occ.assets, 0.0, 0).truth;
  const cv::Mat none = cv::Mat::zeros(truth.size(), CV_16UC1);
  SceneSnapshot snap;
  snap.fixtures({Fixture("A", 0, OCCUPANCY_STATE_UNKNOWN), Fixture("B", 0, OCCUPANCY_STATE_EMPTY),
                 Fixture("C", 0, OCCUPANCY_STATE_OCCUPIED)});
  PerceptionScores s = ScorePerception(occ.scene, occ.cell, occ.assets, truth, snap, none);
  EXPECT_EQ(s.occupancy.correct, 2);
  EXPECT_EQ(s.occupancy.total, 3);
  EXPECT_TRUE(s.fixtures[0].truth.occluded);
  EXPECT_TRUE(s.fixtures[0].correct);
  EXPECT_EQ(s.truth_objects, 1);
  EXPECT_EQ(s.unmatched_truth, std::vector<std::string>{"bracket-1"});
  EXPECT_FALSE(s.Precision().has_value());
  EXPECT_EQ(ToJson(s)["precision"], nullptr);
  // occluded and perceived "occupied" is wrong: the truth is empty
  snap.fixtures()[0].occupancy(OCCUPANCY_STATE_OCCUPIED);
  s = ScorePerception(occ.scene, occ.cell, occ.assets, truth, snap, none);
  EXPECT_FALSE(s.fixtures[0].correct);
  EXPECT_EQ(s.occupancy.correct, 1);
}

TEST_F(ScoreTest, OccupiedSocketTruth) {
  const LoadedScene occ =
      Scene("peg",
            "objects:\n  - {id: peg-1, asset: peg_round, color: yellow, pose: {xyz: [0.65, -0.20, 0.0]}}\n"
            "fixtures:\n  A: {occupied_by: peg-1}\n");
  const cv::Mat truth = RenderState(occ.scene, occ.cell, occ.assets, 0.0, 0).truth;
  SceneSnapshot snap;
  snap.fixtures({Fixture("A", 0, OCCUPANCY_STATE_OCCUPIED), Fixture("B", 0, OCCUPANCY_STATE_EMPTY),
                 Fixture("C", 0, OCCUPANCY_STATE_EMPTY)});
  const PerceptionScores s =
      ScorePerception(occ.scene, occ.cell, occ.assets, truth, snap, cv::Mat::zeros(truth.size(), CV_16UC1));
  EXPECT_EQ(s.occupancy.correct, 3);
  EXPECT_EQ(s.fixtures[0].truth.occupant, "peg-1");
  EXPECT_GT(s.fixtures[0].truth.bore_visible_fraction, 0.5);
}

TEST_F(ScoreTest, CombineSumsFrames) {
  const PerceptionScores one = ScorePerception(in_.scene, in_.cell, in_.assets, truth_, Snapshot(), labels_);
  const PerceptionScores two = CombineScores({one, one});
  EXPECT_EQ(two.truth_objects, 4);
  EXPECT_EQ(two.perceived_instances, 6);
  EXPECT_EQ(two.matches.size(), 4U);
  EXPECT_DOUBLE_EQ(*two.BoxIouMean(), 0.75);
  EXPECT_DOUBLE_EQ(*two.RecallAtIou05(), 1.0);
  EXPECT_EQ(two.relations.at(FRAME_KIND_BASE).correct, 4);
  EXPECT_EQ(two.relations.at(FRAME_KIND_BASE).total, 6);
  EXPECT_EQ(two.occupancy.correct, 2);
  EXPECT_EQ(two.occupancy.total, 6);
  EXPECT_EQ(two.instance_to_truth.size(), 2U);
}

TEST_F(ScoreTest, ImagesMustFitTheCamera) {
  EXPECT_THROW(ScorePerception(in_.scene, in_.cell, in_.assets, truth_, Snapshot(), cv::Mat::zeros(10, 10, CV_16UC1)),
               Error);
  EXPECT_THROW(ScorePerception(in_.scene, in_.cell, in_.assets, cv::Mat::zeros(480, 640, CV_8UC1), Snapshot(), labels_),
               Error);
}

TEST(ScoreHelpersTest, YawSymmetry) {
  const AssetLibrary lib = LoadAssetLibrary(DefaultAssetDir());
  EXPECT_EQ(YawSymmetryOrder(*lib.Find("block")), 4);
  EXPECT_EQ(YawSymmetryOrder(*lib.Find("bracket_slotted")), 1);
  EXPECT_EQ(YawSymmetryOrder(*lib.Find("bracket_plain")), 1);
  EXPECT_EQ(YawSymmetryOrder(*lib.Find("cap")), 0);
  EXPECT_EQ(YawSymmetryOrder(*lib.Find("peg_round")), 0);
  Asset plate;
  Primitive p;
  p.box_size = {0.08, 0.04, 0.005};
  plate.primitives = {p};
  EXPECT_EQ(YawSymmetryOrder(plate), 2);
}

TEST(ScoreHelpersTest, TruthColourNames) {
  SceneObject o;
  o.color = "purple";
  EXPECT_EQ(TruthColorName(o), "purple");
  o.color = "";
  o.rgb = {20, 60, 190};
  EXPECT_EQ(TruthColorName(o), "blue");
  o.rgb = {240, 240, 230};
  EXPECT_EQ(TruthColorName(o), "white");
}

}  // namespace
}  // namespace groundcell::render
