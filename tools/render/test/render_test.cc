// The renderer: deterministic bytes, depth against the analytic table distance, truth ids,
// occluders, events, the frames manifest it writes, the EnsureFrames cache, and bad input.
#include "render.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "groundcell/error.hpp"
#include "score.hpp"
#include "support/expect_error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::render {
namespace {

namespace fs = std::filesystem;

class RenderTest : public ::testing::Test {
 protected:
  /** Writes <scratch>/<name>/scene.yaml and loads it. */
  LoadedScene Scene(const std::string& name, const std::string& body) {
    scratch_.Write(name + "/scene.yaml", "scene: " + name + "\ncell: default\n" + body);
    return LoadSceneDir(dir_ + "/" + name);
  }
  static cv::Point2d Project(const CameraConfig& c, const Eigen::Vector3d& base) {
    const Eigen::Vector3d p = c.pose.Isometry().inverse() * base;
    return {c.fx * p.x() / p.z() + c.cx, c.fy * p.y() / p.z() + c.cy};
  }
  static int Count(const cv::Mat& truth, uint16_t id) {
    cv::Mat m = truth == id;
    return cv::countNonZero(m);
  }
  static cv::Point2d Centroid(const cv::Mat& truth, uint16_t id) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < truth.rows; ++y) {
      for (int x = 0; x < truth.cols; ++x) {
        if (truth.at<uint16_t>(y, x) == id) {
          sx += x;
          sy += y;
          ++n;
        }
      }
    }
    return n > 0 ? cv::Point2d(sx / n, sy / n) : cv::Point2d(-1, -1);
  }
  static std::string Png(const cv::Mat& m) {
    std::vector<uchar> buf;
    cv::imencode(".png", m, buf);
    return std::string(buf.begin(), buf.end());
  }
  static std::string Slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  static constexpr const char* kBracketAndCap =
      "objects:\n"
      "  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.12, 0.0], yaw_deg: 30}}\n"
      "  - {id: cap-1, asset: cap, color: red, pose: {xyz: [0.45, -0.15, 0.0]}}\n";

  testing::ScratchDir scratch_{"gc-render-test"};
  const std::string dir_ = scratch_.path();
};

TEST_F(RenderTest, SameInputSameBytes) {
  const LoadedScene in = Scene("det", kBracketAndCap);
  const std::vector<RenderedFrame> a = RenderScene(in.scene, in.cell, in.assets);
  const std::vector<RenderedFrame> b = RenderScene(in.scene, in.cell, in.assets);
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(b.size(), 1U);
  EXPECT_EQ(a[0].bgr.type(), CV_8UC3);
  EXPECT_EQ(a[0].depth_mm.type(), CV_16UC1);
  EXPECT_EQ(a[0].truth.type(), CV_16UC1);
  EXPECT_EQ(a[0].bgr.size(), cv::Size(640, 480));
  EXPECT_EQ(Png(a[0].bgr), Png(b[0].bgr));
  EXPECT_EQ(Png(a[0].depth_mm), Png(b[0].depth_mm));
  EXPECT_EQ(Png(a[0].truth), Png(b[0].truth));
  // the noise is seeded by the scene name: another name, other noise, same truth
  LoadedScene other = in;
  other.scene.name = "det-2";
  const std::vector<RenderedFrame> c = RenderScene(other.scene, other.cell, other.assets);
  EXPECT_NE(Png(a[0].depth_mm), Png(c[0].depth_mm));
  EXPECT_EQ(Png(a[0].truth), Png(c[0].truth));

  // and the files written for it are the same bytes twice
  WriteRenderedScene(in.scene, in.cell, in.assets, dir_ + "/out1");
  WriteRenderedScene(in.scene, in.cell, in.assets, dir_ + "/out2");
  for (const char* f : {"rgb_0000.png", "depth_0000.png", "truth_0000.png"}) {
    EXPECT_EQ(Slurp(dir_ + "/out1/" + f), Slurp(dir_ + "/out2/" + f)) << f;
  }
}

TEST_F(RenderTest, CentreDepthOfAnEmptyTableIsTheRayPlaneDistance) {
  const LoadedScene in = Scene("empty", "");
  const RenderedFrame f = RenderScene(in.scene, in.cell, in.assets).at(0);
  const CameraConfig& c = in.cell.cameras.front();
  // camera (1.30, 0, 0.75) looking at (0.50, 0, 0): the optical axis meets the table top at
  // 1.0966 m; a ray with unit optical z reaches the plane z = 0 at camera depth t
  auto analytic_mm = [&](double u, double v) {
    const Eigen::Vector3d d = c.pose.rotation * Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
    return 1000.0 * (-c.pose.xyz.z() / d.z());
  };
  EXPECT_NEAR(analytic_mm(c.cx, c.cy), 1096.6, 0.1);
  EXPECT_NEAR(analytic_mm(320, 240), 1095.5, 0.1);  // half a pixel below the axis
  const uint16_t centre = f.depth_mm.at<uint16_t>(240, 320);
  ASSERT_NE(centre, 0);
  // sigma(1.097 m) = 0.0012 + 0.0019 * 0.697^2 = 2.1 mm
  EXPECT_NEAR(centre, analytic_mm(320, 240), 4 * 2.2);
  EXPECT_EQ(f.truth.at<uint16_t>(240, 320), kTruthBackground);
  // over a patch the noise averages out
  double err = 0;
  int n = 0;
  for (int v = 230; v <= 250; ++v) {
    for (int u = 310; u <= 330; ++u) {
      const uint16_t d = f.depth_mm.at<uint16_t>(v, u);
      if (d == 0) continue;
      err += d - analytic_mm(u, v);
      ++n;
    }
  }
  EXPECT_GT(n, 430);  // 441 pixels, 0.3 % random dropout
  EXPECT_NEAR(err / n, 0.0, 0.5);
}

TEST_F(RenderTest, ObjectPixelsCarryTheirTruthIds) {
  const LoadedScene in = Scene("ids", kBracketAndCap);
  const RenderedFrame f = RenderScene(in.scene, in.cell, in.assets).at(0);
  const CameraConfig& c = in.cell.cameras.front();
  // the cap's top centre and the bracket's flange face
  const cv::Point2d cap = Project(c, {0.45, -0.15, 0.011});
  EXPECT_EQ(f.truth.at<uint16_t>(static_cast<int>(cap.y), static_cast<int>(cap.x)), kTruthObjectBase + 1);
  EXPECT_GT(Count(f.truth, kTruthObjectBase), 100);
  EXPECT_GT(Count(f.truth, kTruthObjectBase + 1), 60);
  for (uint16_t k = 0; k < 3; ++k) EXPECT_GT(Count(f.truth, kTruthFixtureBase + k), 300) << k;
  EXPECT_EQ(Count(f.truth, kTruthObjectBase + 2), 0);
  // the red cap is red where it is: R high, B low
  const cv::Vec3b px = f.bgr.at<cv::Vec3b>(static_cast<int>(cap.y), static_cast<int>(cap.x));
  EXPECT_GT(px[2], 150);
  EXPECT_LT(px[0], 60);
  // its pixels have depth near its distance from the camera
  const Eigen::Vector3d pc = c.pose.Isometry().inverse() * Eigen::Vector3d(0.45, -0.15, 0.012);
  const uint16_t d = f.depth_mm.at<uint16_t>(static_cast<int>(cap.y), static_cast<int>(cap.x));
  if (d != 0) {
    EXPECT_NEAR(d, pc.z() * 1000.0, 12.0);
  }
}

TEST_F(RenderTest, SlotOfTheSlottedBracketShowsTheTable) {
  // both brackets turned so the camera looks along the slot; at the slot centre the slotted one
  // shows the table through its slot, the plain one its plate
  const LoadedScene in =
      Scene("slots",
            "objects:\n"
            "  - {id: plain, asset: bracket_plain, color: blue, pose: {xyz: [0.40, 0.15, 0.0], yaw_deg: 180}}\n"
            "  - {id: slotted, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, -0.15, 0.0], yaw_deg: 180}}\n");
  const RenderedFrame f = RenderScene(in.scene, in.cell, in.assets).at(0);
  const CameraConfig& c = in.cell.cameras.front();
  // yaw 180: the slot (asset x -0.040..0.010) lies at base x 0.39..0.44; its centre x = 0.415
  const cv::Point2d plain = Project(c, {0.415, 0.15, 0.005});
  const cv::Point2d slotted = Project(c, {0.415, -0.15, 0.005});
  EXPECT_EQ(f.truth.at<uint16_t>(static_cast<int>(std::lround(plain.y)), static_cast<int>(std::lround(plain.x))),
            kTruthObjectBase);
  EXPECT_EQ(f.truth.at<uint16_t>(static_cast<int>(std::lround(slotted.y)), static_cast<int>(std::lround(slotted.x))),
            kTruthBackground);
  EXPECT_GT(Count(f.truth, kTruthObjectBase), Count(f.truth, kTruthObjectBase + 1));
}

TEST_F(RenderTest, OccluderHidesTheSocket) {
  const LoadedScene in =
      Scene("occ",
            "objects:\n"
            "  - {id: bracket-1, asset: bracket_slotted, color: blue, pose: {xyz: [0.40, 0.15, 0.0]}}\n"
            "occluders:\n  - {box: [0.10, 0.10, 0.02], xyz: [0.86, -0.135, 0.24]}\n");
  const RenderedFrame f = RenderScene(in.scene, in.cell, in.assets).at(0);
  const CameraConfig& c = in.cell.cameras.front();
  const cv::Point2d a = Project(c, in.cell.Fixture("A")->pose.xyz + Eigen::Vector3d(0, 0, 0.03));
  EXPECT_EQ(f.truth.at<uint16_t>(static_cast<int>(a.y), static_cast<int>(a.x)), kTruthOccluderBase);
  EXPECT_EQ(Count(f.truth, kTruthFixtureBase + 0), 0);  // socket A: nothing of it visible
  EXPECT_GT(Count(f.truth, kTruthFixtureBase + 1), 300);
  EXPECT_GT(Count(f.truth, kTruthOccluderBase), 2000);
  const std::vector<TruthFixture> t = TruthFixtures(in.scene, in.cell, in.assets, f.truth);
  ASSERT_EQ(t.size(), 3U);
  EXPECT_TRUE(t[0].occluded);
  EXPECT_DOUBLE_EQ(t[0].bore_visible_fraction, 0.0);
  EXPECT_FALSE(t[1].occluded);
  EXPECT_DOUBLE_EQ(t[1].bore_visible_fraction, 1.0);
  EXPECT_FALSE(t[1].occupied);
}

TEST_F(RenderTest, SocketBoreShowsItsOccupant) {
  const LoadedScene in =
      Scene("occupied",
            "objects:\n  - {id: peg-1, asset: peg_round, color: yellow, pose: {xyz: [0.65, -0.20, 0.0]}}\n"
            "fixtures:\n  A: {occupied_by: peg-1}\n  B: {occupied_by: unknown_object}\n");
  const RenderedFrame f = RenderScene(in.scene, in.cell, in.assets).at(0);
  const CameraConfig& c = in.cell.cameras.front();
  // the peg's top (0.05 m) and the unknown plug's top (0.03 + 0.02 m) stand above the sockets
  const cv::Point2d peg = Project(c, {0.65, -0.20, 0.05});
  EXPECT_EQ(f.truth.at<uint16_t>(static_cast<int>(peg.y), static_cast<int>(peg.x)), kTruthObjectBase);
  const cv::Point2d plug = Project(c, {0.65, 0.0, 0.05});
  EXPECT_EQ(f.truth.at<uint16_t>(static_cast<int>(plug.y), static_cast<int>(plug.x)), kTruthFixtureBase + 1);
  const cv::Vec3b gray = f.bgr.at<cv::Vec3b>(static_cast<int>(plug.y), static_cast<int>(plug.x));
  EXPECT_GT(gray[1], 100);  // the plug is lighter than the socket
  // an empty bore is darker than the socket's top face: look straight down the bore of C
  const cv::Point2d bore = Project(c, {0.65, 0.20, 0.0});
  const cv::Point2d rim = Project(c, {0.65 + 0.018, 0.20, 0.03});
  EXPECT_LT(f.bgr.at<cv::Vec3b>(static_cast<int>(bore.y), static_cast<int>(bore.x))[1] + 10,
            f.bgr.at<cv::Vec3b>(static_cast<int>(rim.y), static_cast<int>(rim.x))[1]);
  const std::vector<TruthFixture> t = TruthFixtures(in.scene, in.cell, in.assets, f.truth);
  EXPECT_TRUE(t[0].occupied);
  EXPECT_EQ(t[0].occupant, "peg-1");
  EXPECT_FALSE(t[0].occluded);
  EXPECT_TRUE(t[1].occupied);
  EXPECT_EQ(t[1].occupant, "unknown_object");
  EXPECT_FALSE(t[2].occupied);
  EXPECT_EQ(t[2].occupant, "");
}

TEST_F(RenderTest, AnEventGivesASecondFrameWithTheObjectMoved) {
  const LoadedScene in =
      Scene("moved", std::string(kBracketAndCap) + "captured_at: 0.5\n" +
                         "events:\n  - {at: 1.0, move: {id: bracket-1, xyz: [0.32, -0.15, 0.0], yaw_deg: -30}}\n");
  const std::vector<RenderedFrame> f = RenderScene(in.scene, in.cell, in.assets);
  ASSERT_EQ(f.size(), 2U);
  EXPECT_DOUBLE_EQ(f[0].at_s, 0.5);
  EXPECT_DOUBLE_EQ(f[1].at_s, 1.0);
  const CameraConfig& c = in.cell.cameras.front();
  const cv::Point2d before = Project(c, {0.40, 0.12, 0.0225});
  const cv::Point2d after = Project(c, {0.32, -0.15, 0.0225});
  // the visible pixels' centroid leans towards the flange the camera sees
  EXPECT_LT(cv::norm(Centroid(f[0].truth, kTruthObjectBase) - before), 12.0);
  EXPECT_LT(cv::norm(Centroid(f[1].truth, kTruthObjectBase) - after), 12.0);
  EXPECT_GT(cv::norm(before - after), 60.0);
  // the cap did not move
  EXPECT_LT(cv::norm(Centroid(f[0].truth, kTruthObjectBase + 1) - Centroid(f[1].truth, kTruthObjectBase + 1)), 1e-9);
  // the scene at a time: before the event, at it
  EXPECT_NEAR(SceneAtTime(in.scene, 0.9).objects[0].pose.xyz.y(), 0.12, 1e-12);
  EXPECT_NEAR(SceneAtTime(in.scene, 1.0).objects[0].pose.xyz.y(), -0.15, 1e-12);
}

TEST_F(RenderTest, ManifestRoundTrip) {
  const LoadedScene in = Scene(
      "trip", std::string(kBracketAndCap) + "gripper: {holding: cap-1}\ntool: {ready: false}\n" +
                  "calibration_generation: 0\n" + "events:\n  - {at: 2.0, move: {id: cap-1, xyz: [0.5, 0.0, 0.0]}}\n");
  const FramesManifest m = WriteRenderedScene(in.scene, in.cell, in.assets, dir_ + "/out");
  const FramesManifest back = LoadFramesManifest(dir_ + "/out/frames.yaml");
  EXPECT_EQ(m.file, fs::path(dir_ + "/out/frames.yaml").lexically_normal().string());
  EXPECT_EQ(back.recording, "trip");
  EXPECT_EQ(back.cell_file, fs::absolute(in.scene.cell_file).lexically_normal().string());
  EXPECT_TRUE(fs::path(back.cell_file).is_absolute());
  EXPECT_EQ(back.camera, "cam-1");
  EXPECT_TRUE(back.calibrated);
  EXPECT_EQ(back.calibration_generation, 0U);  // the scene's, not the camera's 1
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.height, 480);
  EXPECT_DOUBLE_EQ(back.fx, 525);
  EXPECT_DOUBLE_EQ(back.cy, 239.5);
  EXPECT_TRUE(back.gripper_holding);
  EXPECT_FALSE(back.tool_ready);
  ASSERT_EQ(back.frames.size(), 2U);
  EXPECT_EQ(back.frames[1].index, 1U);
  EXPECT_DOUBLE_EQ(back.frames[1].at_s, 2.0);
  EXPECT_EQ(back.frames[1].rgb, m.frames[1].rgb);
  EXPECT_EQ(fs::path(back.frames[1].depth).filename(), "depth_0001.png");
  EXPECT_EQ(fs::path(back.frames[0].truth).filename(), "truth_0000.png");
  // the files hold the rendered images exactly
  const std::vector<RenderedFrame> frames = RenderScene(in.scene, in.cell, in.assets);
  const cv::Mat depth = cv::imread(back.frames[1].depth, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  EXPECT_EQ(cv::countNonZero(depth != frames[1].depth_mm), 0);
  const cv::Mat rgb = cv::imread(back.frames[0].rgb, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(rgb.type(), CV_8UC3);
  cv::Mat diff;
  cv::absdiff(rgb, frames[0].bgr, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
  // nothing but the frames and the manifest; no temporary directory left beside it
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_ + "/out")) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 7);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().rfind(".out", 0), std::string::npos);
  // a calibration-missing scene says so
  const LoadedScene missing = Scene("uncal", std::string(kBracketAndCap) + "calibration: missing\n");
  EXPECT_FALSE(WriteRenderedScene(missing.scene, missing.cell, missing.assets, dir_ + "/uncal-out").calibrated);
  EXPECT_FALSE(LoadFramesManifest(dir_ + "/uncal-out/frames.yaml").calibrated);
  EXPECT_EQ(LoadFramesManifest(dir_ + "/uncal-out/frames.yaml").calibration_generation, 1U);
}

TEST_F(RenderTest, RewritingReplacesTheWholeDirectory) {
  const LoadedScene moved =
      Scene("two", std::string(kBracketAndCap) + "events:\n  - {at: 1.0, move: {id: cap-1, xyz: [0.5, 0.0, 0.0]}}\n");
  WriteRenderedScene(moved.scene, moved.cell, moved.assets, dir_ + "/out");
  ASSERT_TRUE(fs::exists(dir_ + "/out/rgb_0001.png"));
  const LoadedScene one = Scene("one", kBracketAndCap);
  const FramesManifest m = WriteRenderedScene(one.scene, one.cell, one.assets, dir_ + "/out");
  EXPECT_EQ(m.frames.size(), 1U);
  EXPECT_FALSE(fs::exists(dir_ + "/out/rgb_0001.png"));  // no stale frame of the earlier render
  EXPECT_EQ(LoadFramesManifest(dir_ + "/out/frames.yaml").recording, "one");
  // a trailing slash names the same directory
  EXPECT_EQ(WriteRenderedScene(one.scene, one.cell, one.assets, dir_ + "/out/").file,
            fs::path(dir_ + "/out/frames.yaml").lexically_normal().string());
}

TEST_F(RenderTest, EnsureFramesRendersOnceAndReusesTheCache) {
  const LoadedScene in = Scene("cache", kBracketAndCap);
  const std::string cache = dir_ + "/frames-cache";
  const FramesManifest first = EnsureFrames(in.scene, in.cell, in.assets, cache);
  ASSERT_EQ(first.frames.size(), 1U);
  ASSERT_TRUE(fs::exists(cache + "/render.key"));
  const auto stamp = fs::last_write_time(first.frames[0].rgb);
  // a marker inside the cache survives a second call: nothing was rendered again
  scratch_.Write("frames-cache/marker", "x");
  const FramesManifest second = EnsureFrames(in.scene, in.cell, in.assets, cache);
  EXPECT_EQ(second.frames[0].rgb, first.frames[0].rgb);
  EXPECT_EQ(fs::last_write_time(second.frames[0].rgb), stamp);
  EXPECT_TRUE(fs::exists(cache + "/marker"));
  // a missing frame is rendered again
  fs::remove(first.frames[0].depth);
  const FramesManifest third = EnsureFrames(in.scene, in.cell, in.assets, cache);
  EXPECT_TRUE(fs::exists(third.frames[0].depth));
  EXPECT_FALSE(fs::exists(cache + "/marker"));
  // a changed scene is rendered again
  scratch_.Write("frames-cache/marker", "x");
  const LoadedScene changed = Scene("cache", std::string(kBracketAndCap) + "captured_at: 3.0\n");
  const FramesManifest fourth = EnsureFrames(changed.scene, changed.cell, changed.assets, cache);
  EXPECT_DOUBLE_EQ(fourth.frames[0].at_s, 3.0);
  EXPECT_FALSE(fs::exists(cache + "/marker"));
}

TEST_F(RenderTest, EnsureFramesOfARecordingUsesItsFrames) {
  const LoadedScene in = Scene("synthetic", kBracketAndCap);
  const FramesManifest rendered = WriteRenderedScene(in.scene, in.cell, in.assets, dir_ + "/rec");
  // a "recording": the rendered files listed as frames in scene.yaml, no truth
  const LoadedScene rec = Scene(
      "rec", "captured_at: 0.0\nframes:\n  - {at: 0.0, rgb: ../rec/rgb_0000.png, depth: ../rec/depth_0000.png}\n");
  const FramesManifest m = EnsureFrames(rec.scene, rec.cell, rec.assets, dir_ + "/rec-cache");
  EXPECT_EQ(m.file, fs::path(dir_ + "/rec-cache/frames.yaml").lexically_normal().string());
  ASSERT_EQ(m.frames.size(), 1U);
  EXPECT_EQ(fs::path(m.frames[0].rgb), fs::path(rendered.frames[0].rgb));
  EXPECT_EQ(m.frames[0].truth, "");
  const FramesManifest back = LoadFramesManifest(m.file);
  EXPECT_EQ(back.recording, "rec");
  EXPECT_EQ(back.frames[0].depth, m.frames[0].depth);
  EXPECT_FALSE(fs::exists(dir_ + "/rec-cache/rgb_0000.png"));  // nothing rendered
}

TEST_F(RenderTest, BadSceneDirectories) {
  try {
    LoadSceneDir(dir_ + "/nope");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir_ + "/nope: no such scene directory");
  }
  fs::create_directories(dir_ + "/empty");
  try {
    LoadSceneDir(dir_ + "/empty");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir_ + "/empty: no scene.yaml in the scene directory");
  }
  scratch_.Write("syntax/scene.yaml", "scene: x\ncell: default\nobjects: [unclosed\n");
  const ConfigError syntax = testing::ExpectConfigError([&] { LoadSceneDir(dir_ + "/syntax"); });
  EXPECT_EQ(syntax.file(), dir_ + "/syntax/scene.yaml");
  EXPECT_NE(std::string(syntax.what()).find("YAML syntax error"), std::string::npos) << syntax.what();
  scratch_.Write("key/scene.yaml",
                 "scene: x\ncell: default\nobjects:\n  - {id: a, asset: cap, color: teal, pose: {xyz: [0.4, 0, 0]}}\n");
  const ConfigError key = testing::ExpectConfigError([&] { LoadSceneDir(dir_ + "/key"); });
  EXPECT_EQ(key.line(), 4);
  EXPECT_EQ(key.key(), "objects[0].color");
}

TEST_F(RenderTest, UnwritableOutputLeavesNothing) {
  const LoadedScene in = Scene("w", kBracketAndCap);
  const std::string file = scratch_.Write("plain-file", "x");
  try {
    WriteRenderedScene(in.scene, in.cell, in.assets, file + "/out");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  try {
    WriteRenderedScene(in.scene, in.cell, in.assets, file);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a directory"), std::string::npos) << e.what();
  }
  // never over a scene or a directory that is not earlier frames
  EXPECT_THROW(WriteRenderedScene(in.scene, in.cell, in.assets, dir_ + "/w"), Error);
  EXPECT_TRUE(fs::exists(dir_ + "/w/scene.yaml"));
  scratch_.Write("other/notes.txt", "x");
  try {
    WriteRenderedScene(in.scene, in.cell, in.assets, dir_ + "/other");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "refusing to write frames over " + dir_ + "/other: it is not empty and has no frames.yaml");
  }
  EXPECT_TRUE(fs::exists(dir_ + "/other/notes.txt"));
  fs::create_directories(dir_ + "/ro");
  fs::permissions(dir_ + "/ro", fs::perms::owner_read | fs::perms::owner_exec);
  if (::access((dir_ + "/ro").c_str(), W_OK) != 0) {  // root may write anyway
    EXPECT_THROW(WriteRenderedScene(in.scene, in.cell, in.assets, dir_ + "/ro/out"), Error);
    EXPECT_TRUE(fs::is_empty(dir_ + "/ro"));
  }
  fs::permissions(dir_ + "/ro", fs::perms::owner_all);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) entries += e.path().filename().string()[0] == '.' ? 1 : 0;
  EXPECT_EQ(entries, 0);
}

TEST_F(RenderTest, A640x480FrameTakesWellUnderASecond) {
  const LoadedScene in =
      Scene("time",
            "objects:\n"
            "  - {id: b1, asset: bracket_slotted, color: blue, pose: {xyz: [0.30, 0.22, 0.0], yaw_deg: 40}}\n"
            "  - {id: b2, asset: bracket_plain, color: orange, pose: {xyz: [0.50, 0.30, 0.0]}}\n"
            "  - {id: c1, asset: cap, color: red, pose: {xyz: [0.28, -0.02, 0.0]}}\n"
            "  - {id: p1, asset: peg_round, color: green, pose: {xyz: [0.36, -0.26, 0.0]}}\n"
            "  - {id: k1, asset: block, color: white, pose: {xyz: [0.50, -0.30, 0.0]}}\n"
            "occluders:\n  - {box: [0.10, 0.10, 0.02], xyz: [0.86, -0.135, 0.24]}\n");
  RenderState(in.scene, in.cell, in.assets, 0.0, 0);  // warm up
  const auto start = std::chrono::steady_clock::now();
  const RenderedFrame f = RenderState(in.scene, in.cell, in.assets, 0.0, 0);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(f.bgr.cols, 640);
  EXPECT_LT(ms, 500.0);
  std::printf("640x480 frame: %.1f ms\n", ms);
}

TEST_F(RenderTest, TheShippedScenesLoadAndRender) {
  for (const char* name :
       {"one-blue-bracket", "two-blue-brackets", "red-only-parts", "occluded-socket", "occupied-socket",
        "crowded-table", "crowded-pegs", "new-object-placement-1", "new-object-placement-2", "moved-bracket",
        "gripper-holding", "old-calibration", "low-saturation-colours", "plain-and-slotted"}) {
    const LoadedScene in = LoadSceneDir(std::string(GC_SOURCE_DIR) + "/scenes/" + name);
    const std::vector<RenderedFrame> frames = RenderScene(in.scene, in.cell, in.assets);
    ASSERT_EQ(frames.size(), in.scene.events.size() + 1) << name;
    const std::vector<TruthFixture> fixtures = TruthFixtures(in.scene, in.cell, in.assets, frames[0].truth);
    for (size_t i = 0; i < in.scene.objects.size(); ++i) {
      // every object shows (the gripper's cap too), and none sits in a socket unless it is the peg in A
      EXPECT_GT(Count(frames[0].truth, static_cast<uint16_t>(kTruthObjectBase + i)), 20) << name << " " << i;
    }
    for (const TruthFixture& f : fixtures) {
      const bool hidden = std::string(name) == "occluded-socket" && f.label == "A";
      EXPECT_EQ(f.occluded, hidden) << name << " " << f.label;
      const bool occupied = std::string(name) == "occupied-socket" && f.label == "A";
      EXPECT_EQ(f.occupied, occupied) << name << " " << f.label;
    }
  }
}

}  // namespace
}  // namespace groundcell::render
