// The shipped scenes of touching parts, rendered and perceived: objects that stand against or
// rest on each other come out apart, and what cannot be parted is marked, never one object.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "frame_reader.hpp"
#include "perception_core.hpp"
#include "render.hpp"
#include "score.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::render {
namespace {

struct Perceived {
  LoadedScene in;
  perception::Perceiver::Result result;
  cv::Mat truth;
  PerceptionScores scores;
};

Perceived PerceiveShipped(const std::string& name, const testing::ScratchDir& dir) {
  Perceived p{LoadSceneDir(std::string(GC_SOURCE_DIR) + "/scenes/" + name), {}, {}, {}};
  const FramesManifest m = EnsureFrames(p.in.scene, p.in.cell, p.in.assets, dir.path() + "/" + name);
  perception::Perceiver perceiver(m, p.in.cell, p.in.assets);
  p.result = perceiver.Process(m.frames[0], perception::ReadFrame(m.frames[0], m));
  p.truth = cv::imread(m.frames[0].truth, cv::IMREAD_UNCHANGED);
  p.scores = ScorePerception(p.in.scene, p.in.cell, p.in.assets, p.truth, p.result.snapshot, p.result.labels);
  return p;
}

/** Every truth object matched by an instance of its own asset and colour. */
void ExpectEveryObjectApart(const Perceived& p) {
  EXPECT_EQ(p.scores.truth_objects, static_cast<int>(p.in.scene.objects.size()));
  EXPECT_EQ(p.scores.recalled, p.scores.truth_objects);
  EXPECT_EQ(p.scores.perceived_instances, p.scores.truth_objects);
  const Tally category = p.scores.Category();
  const Tally colour = p.scores.Color();
  EXPECT_EQ(category.correct, category.total);
  EXPECT_EQ(colour.correct, colour.total);
  EXPECT_EQ(category.total, p.scores.truth_objects);
  for (const auto& inst : p.result.snapshot.instances()) EXPECT_FALSE(inst.may_be_several()) << inst.label();
}

TEST(TouchingPartsTest, APegStandingAgainstTheCrateIsItsOwnObject) {
  const testing::ScratchDir dir("gc-touch-");
  ExpectEveryObjectApart(PerceiveShipped("peg-against-crate", dir));
}

TEST(TouchingPartsTest, ACapRestingOnABlockIsItsOwnObject) {
  const testing::ScratchDir dir("gc-touch-");
  const Perceived p = PerceiveShipped("cap-on-block", dir);
  ExpectEveryObjectApart(p);
  // and it is on the block: its box starts at the block's top (4 cm), not at the table
  for (const auto& [id, truth] : p.scores.instance_to_truth) {
    if (truth != "cap-1") continue;
    for (const auto& inst : p.result.snapshot.instances()) {
      if (inst.instance_id() == id) {
        EXPECT_NEAR(inst.pose().position()[2] - 0.5 * inst.size()[2], 0.040, 0.006);
      }
    }
  }
}

TEST(TouchingPartsTest, TwoBracketsSideBySideAreNeverOneBracket) {
  const testing::ScratchDir dir("gc-touch-");
  const Perceived p = PerceiveShipped("brackets-side-by-side", dir);
  // which truth brackets each instance covers
  std::map<uint32_t, std::set<uint16_t>> covers;
  for (int v = 0; v < p.truth.rows; ++v) {
    for (int u = 0; u < p.truth.cols; ++u) {
      const uint16_t t = p.truth.at<uint16_t>(v, u);
      const uint16_t id = p.result.labels.at<uint16_t>(v, u);
      if (id != 0 && (t == kTruthObjectBase || t == kTruthObjectBase + 1)) covers[id].insert(t);
    }
  }
  int marked = 0, single = 0;
  for (const auto& inst : p.result.snapshot.instances()) {
    const auto& c = covers[inst.instance_id()];
    if (c.empty()) continue;
    SCOPED_TRACE(inst.label());
    const bool bracket = !inst.categories().empty() && inst.categories()[0].score() >= 0.02 &&
                         inst.categories()[0].asset().to_string().rfind("bracket", 0) == 0;
    // an instance over both brackets, or over one without being a bracket, is marked
    if (c.size() == 2 || !bracket) {
      EXPECT_TRUE(inst.may_be_several());
      marked += inst.may_be_several() ? 1 : 0;
    } else {
      ++single;
    }
  }
  // two brackets told apart, or what covers them marked (today: their two flanges and their two
  // plates, each marked)
  EXPECT_TRUE(single == 2 || marked > 0) << single << " single brackets, " << marked << " marked";
  // the red cap apart is one cap, not marked
  const auto* cap = [&]() -> const SceneInstance* {
    for (const auto& inst : p.result.snapshot.instances()) {
      if (inst.color().name().to_string() == "red") return &inst;
    }
    return nullptr;
  }();
  ASSERT_NE(cap, nullptr);
  EXPECT_FALSE(cap->may_be_several());
  EXPECT_EQ(cap->categories()[0].asset().to_string(), "cap");
}

}  // namespace
}  // namespace groundcell::render
