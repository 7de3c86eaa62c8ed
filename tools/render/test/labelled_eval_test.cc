// Perception scored against labelled clouds: the label file is loaded strictly, a cloud without
// labels is an error, and on the twelve labelled mOSD Kinect clouds (../shared/data/real/mosd,
// or GC_MOSD_DIR) the figures of docs/perception-eval.md hold.
#include "labelled_eval.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/qos.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::render {
namespace {

namespace fs = std::filesystem;

const CellConfig& Cell() {
  static const CellConfig c = LoadCell(DefaultCellFile());
  return c;
}
const AssetLibrary& Assets() {
  static const AssetLibrary a = LoadAssetLibrary(DefaultAssetDir());
  return a;
}

std::string MosdDir() {
  if (const char* d = std::getenv("GC_MOSD_DIR")) return d;
  return (fs::path(SourceRoot()) / ".." / "shared" / "data" / "real" / "mosd").lexically_normal().string();
}

TEST(LabelledEvalTest, TheLabelFileIsLoadedStrictly) {
  testing::ScratchDir dir("gc-labels-");
  const std::string ok = dir.Write("ok.yaml",
                                   "clouds:\n  a:\n    kind: boxes\n    objects:\n"
                                   "      - {object: 2, colour: brown, what: tin}\n      - {object: 3, colour: ambiguous}\n");
  const auto labels = LoadCloudLabels(ok);
  ASSERT_EQ(labels.count("a"), 1U);
  EXPECT_EQ(labels.at("a").colours.at(2), "brown");
  EXPECT_EQ(labels.at("a").colours.at(3), "ambiguous");
  for (const auto& [text, what] : std::vector<std::pair<std::string, std::string>>{
           {"clouds:\n  a:\n    kind: boxes\n    objects:\n      - {object: 2, colour: mauve}\n", "'mauve'"},
           {"clouds:\n  a:\n    kind: boxes\n    objects:\n      - {object: 1, colour: red}\n", "at least 2"},
           {"clouds:\n  a:\n    kind: boxes\n    objects:\n      - {object: 2, colour: red}\n      - {object: 2, colour: red}\n",
            "twice"},
           {"clouds:\n  a:\n    kind: boxes\n    objects: []\n    extra: 1\n", "extra"}}) {
    const std::string file = dir.Write("bad.yaml", text);
    try {
      LoadCloudLabels(file);
      ADD_FAILURE() << "no error for " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

TEST(LabelledEvalTest, ACloudWithoutLabelsIsAnError) {
  const std::string cloud = SourceRoot() + "/scenes/real-mug/table_scene_mug_stereo_textured.pcd";
  try {
    EvaluateLabelledCloud(cloud, Cell(), Assets(), nullptr);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(cloud + ": no label field"), std::string::npos) << e.what();
  }
}

TEST(LabelledEvalTest, TheTwelveMosdCloudsMeetTheMeasuredFigures) {
  const std::string dir = MosdDir();
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no mOSD clouds at " << dir << " (set GC_MOSD_DIR)";
  const auto labels = LoadCloudLabels(SourceRoot() + "/tests/data/mosd_labels.yaml");
  std::vector<CloudEval> clouds;
  for (const auto& [name, l] : labels) {
    clouds.push_back(EvaluateLabelledCloud(dir + "/" + name + ".pcd", Cell(), Assets(), &l));
  }
  ASSERT_EQ(clouds.size(), 12U);
  const EvalSummary s = Summarise(clouds);
  EXPECT_EQ(s.objects, 27);
  // docs/perception-eval.md: 26 of 27 objects, the 95 % (the open yellow container comes out in 3 pieces)
  EXPECT_GE(s.count_right, 26) << EvalMarkdown(clouds);
  EXPECT_EQ(s.merged, 0) << EvalMarkdown(clouds);
  EXPECT_EQ(s.centre_within_10mm, s.centres) << EvalMarkdown(clouds);
  EXPECT_EQ(s.planes_within_half_deg, 12);
  EXPECT_GE(s.colours_right * 10, s.colours_judged * 9) << EvalMarkdown(clouds);
  EXPECT_EQ(s.false_instances, 0);
  for (const CloudEval& c : clouds) {
    for (const ObjectEval& o : c.objects) {
      // no mOSD object is a library asset: unknown, or at most a faint likeness (a can of a crate's size)
      EXPECT_TRUE(o.asset == kUnknownAsset || o.asset_score < 0.05) << c.name << " object " << o.object << ": " << o.category;
    }
  }
}

}  // namespace
}  // namespace groundcell::render
