// The asset library: the shipped assets, their geometry and parts, and strict loading.
#include "groundcell/asset_library.hpp"

#include <gtest/gtest.h>

#include "support/expect_error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

TEST(AssetLibraryTest, ShippedAssets) {
  const AssetLibrary lib = LoadAssetLibrary(DefaultAssetDir());
  EXPECT_EQ(lib.sha256.size(), 64U);
  for (const char* name : {"bracket_slotted", "bracket_plain", "cap", "peg_round", "block", "socket_round"}) {
    EXPECT_NE(lib.Find(name), nullptr) << name;
  }
  const Asset* b = lib.Find("bracket_slotted");
  EXPECT_EQ(b->category, "bracket");
  EXPECT_EQ(b->shape_words, std::vector<std::string>{"slotted"});
  ASSERT_NE(b->Part("flange"), nullptr);
  EXPECT_EQ(b->Part("flange")->kind, AssetPart::Kind::kGrasp);
  ASSERT_NE(b->Part("slot"), nullptr);
  EXPECT_EQ(b->Part("slot")->kind, AssetPart::Kind::kInsertionFeature);
  EXPECT_DOUBLE_EQ(b->Part("slot")->diameter_m, 0.020);
  EXPECT_EQ(b->Part("slot")->axis, Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(b->Part("handle"), nullptr);
  ASSERT_TRUE(b->insertion.has_value());
  EXPECT_NEAR(b->insertion->axis_error_max_deg, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(b->insertion->depth_min_m, 0.015);
  EXPECT_EQ(b->insertable_into, std::vector<std::string>{"socket_round"});
  // an L-bracket: base plate 80 x 40 x 5 mm plus a 40 mm upright flange at its end
  const Eigen::AlignedBox3d box = b->Bounds();
  EXPECT_NEAR(box.min().x(), -0.040, 1e-12);
  EXPECT_NEAR(box.max().x(), 0.040, 1e-12);
  EXPECT_NEAR(box.max().z(), 0.045, 1e-12);
  const Asset* peg = lib.Find("peg_round");
  EXPECT_NEAR(peg->Bounds().max().z(), 0.050, 1e-12);
  EXPECT_NEAR(peg->Bounds().max().x(), 0.009, 1e-12);
  EXPECT_TRUE(lib.Find("socket_round")->fixture);
  EXPECT_FALSE(lib.Find("cap")->insertion.has_value());
  EXPECT_TRUE(lib.Find("cap")->insertable_into.empty());
}

class AssetErrorTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) { return scratch_.Write(name, text); }
  testing::ScratchDir scratch_{"gc_asset_test_"};
};

TEST_F(AssetErrorTest, StrictFields) {
  const std::string base = "asset: thing\nversion: 1\ncategory: block\nnouns: [thing]\n";
  auto expect = [&](const std::string& body, const std::string& message) {
    const std::string path = Write("thing.yaml", base + body);
    const ConfigError e = testing::ExpectConfigError([&] { LoadAsset(path); });
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  };
  expect("geometry:\n  - {sphere: 0.1, xyz: [0, 0, 0]}\n", "a primitive is a box or a cylinder");
  expect("geometry:\n  - {box: [0.1, 0, 0.1], xyz: [0, 0, 0]}\n", "three positive sizes");
  expect("geometry:\n  - {cylinder: {radius_m: 0.01, length: 0.02}, xyz: [0, 0, 0]}\n", "'geometry[0].cylinder.length_m': required key is missing");
  expect("geometry:\n  - {box: [0.1, 0.1, 0.1], xyz: [0, 0]}\n", "expected three numbers");
  expect("geometry:\n  - {box: [0.1, 0.1, 0.1], xyz: [0, 0, 0]}\nparts:\n  - {name: p, kind: handle, xyz: [0, 0, 0]}\n",
         "expected grasp, insertion_feature, opening or support");
  expect("geometry:\n  - {box: [0.1, 0.1, 0.1], xyz: [0, 0, 0]}\nparts:\n  - {name: t, kind: insertion_feature, xyz: [0, 0, 0]}\n",
         "'parts[0].diameter_m': required key is missing");
  const std::string part = "parts:\n  - {name: p, kind: grasp, xyz: [0, 0, 0]}\n";
  expect("geometry:\n  - {box: [0.1, 0.1, 0.1], xyz: [0, 0, 0]}\n", "'parts': required key is missing");
  expect("geometry:\n  - {box: [0.1, 0.1, 0.1], xyz: [0, 0, 0]}\n" + part + "insertable_into: [socket_round]\n",
         "an insertable asset needs an insertion tolerance");
  expect("geometry:\n  - {box: [0.1, 0.1, 0.1], xyz: [0, 0, 0]}\n" + part + "color: red\n", "'color': unknown key");
}

TEST_F(AssetErrorTest, FileNameMustMatchAndReferencesMustResolve) {
  const std::string body = "version: 1\ncategory: peg\nnouns: [peg]\ngeometry:\n  - {box: [0.1, 0.1, 0.1], xyz: [0, 0, 0]}\n";
  const std::string wrong = Write("lib1/other.yaml", "asset: thing\n" + body);
  EXPECT_NE(std::string(testing::ExpectConfigError([&] { LoadAsset(wrong); }).what()).find("must be named thing.yaml"),
            std::string::npos);
  Write("lib2/peg.yaml", "asset: peg\n" + body +
                             "parts:\n  - {name: tip, kind: insertion_feature, xyz: [0, 0, 0], diameter_m: 0.01}\n"
                             "insertable_into: [nothing_here]\n"
                             "insertion: {axis_error_max_deg: 2, depth_min_m: 0.01, depth_max_m: 0.02}\n");
  const ConfigError e = testing::ExpectConfigError([&] { LoadAssetLibrary(scratch_.path() + "/lib2"); });
  EXPECT_NE(std::string(e.what()).find("names asset 'nothing_here'"), std::string::npos) << e.what();
  EXPECT_THROW(LoadAssetLibrary(scratch_.path() + "/nonexistent"), Error);
}

}  // namespace
}  // namespace groundcell
