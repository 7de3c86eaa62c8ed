#include "groundcell/frame_roots.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace groundcell {
namespace {

namespace fs = std::filesystem;

class FrameRootsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("gc-roots-" + std::to_string(::getpid()));
    fs::create_directories(base_ / "scenes/one");
    fs::create_directories(base_ / "scenes-other");
    fs::create_directories(base_ / "outside");
    std::ofstream(base_ / "scenes/one/frames.yaml") << "x";
    std::ofstream(base_ / "outside/secret") << "x";
    fs::create_symlink(base_ / "outside/secret", base_ / "scenes/one/link");
    fs::create_symlink(base_ / "outside", base_ / "scenes/dirlink");
  }
  void TearDown() override { fs::remove_all(base_); }
  fs::path base_;
};

TEST_F(FrameRootsTest, OnlyPathsThatResolveUnderARootMayBeOpened) {
  const FrameRoots roots({(base_ / "scenes").string()});
  EXPECT_FALSE(roots.Refusal((base_ / "scenes/one/frames.yaml").string()));
  EXPECT_FALSE(roots.Refusal((base_ / "scenes/one/not_yet_written.png").string())) << "a file that does not exist yet";
  EXPECT_TRUE(roots.Refusal("/etc/shadow"));
  EXPECT_TRUE(roots.Refusal((base_ / "outside/secret").string()));
  EXPECT_TRUE(roots.Refusal((base_ / "scenes/one/../../outside/secret").string())) << "a .. escape";
  EXPECT_TRUE(roots.Refusal((base_ / "scenes/one/link").string())) << "a symbolic link out of the root";
  EXPECT_TRUE(roots.Refusal((base_ / "scenes/dirlink/secret").string())) << "a linked directory out of the root";
  EXPECT_TRUE(roots.Refusal((base_ / "scenes-other/x").string())) << "a sibling that shares the root's prefix";
  EXPECT_TRUE(roots.Refusal(""));
  const auto why = roots.Refusal("/etc/shadow");
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("/etc/shadow"), std::string::npos) << *why;
  EXPECT_NE(why->find("outside the frame roots"), std::string::npos) << *why;
}

TEST_F(FrameRootsTest, NoRootsAllowNothingAndListsSplitOnColons) {
  EXPECT_TRUE(FrameRoots({}).Refusal((base_ / "scenes/one/frames.yaml").string()));
  EXPECT_EQ(FrameRoots::Split("/a:/b::/c"), (std::vector<std::string>{"/a", "/b", "/c"}));
  EXPECT_TRUE(FrameRoots::Split("").empty());
  const FrameRoots two({(base_ / "outside").string(), "", (base_ / "scenes").string()});
  EXPECT_EQ(two.roots().size(), 2u);
  EXPECT_FALSE(two.Refusal((base_ / "outside/secret").string()));
}

}  // namespace
}  // namespace groundcell
