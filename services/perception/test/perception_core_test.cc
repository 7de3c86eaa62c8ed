// Perception against the reference results of real recordings (scenes/real-*, copies of PCL's
// test data; the expected values are the reference results in scenes/real-*/README.md) and
// against a synthetic calibrated frame built here by ray casting, whose truth the test knows.
#include "perception_core.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "groundcell/error.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/scene_config.hpp"

namespace groundcell::perception {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

const AssetLibrary& Assets() {
  static const AssetLibrary lib = LoadAssetLibrary(DefaultAssetDir());
  return lib;
}

const CellConfig& Cell() {
  static const CellConfig cell = LoadCell(DefaultCellFile());
  return cell;
}

FramesManifest RepoManifest(const std::string& scene) {
  const SceneConfig s = LoadScene(SourceRoot() + "/scenes/" + scene, Assets());
  return ManifestFromScene(s, Cell());
}

/** One real recording perceived once (shared by the tests of that recording). */
struct Perceived {
  FramesManifest manifest;
  FrameImages images;
  Perceiver::Result result;
};

Eigen::Vector3d MaskCentroid(const Perceived& p, uint32_t id, int* count = nullptr);

/** Everything perceived, for tuning (GC_PERCEPTION_DUMP=1). */
void Dump(const std::string& scene, const Perceived& p);

const Perceived& Real(const std::string& scene) {
  static std::map<std::string, Perceived> cache;
  auto it = cache.find(scene);
  if (it == cache.end()) {
    Perceived p;
    p.manifest = RepoManifest(scene);
    p.images = ReadFrame(p.manifest.frames.at(0), p.manifest);
    Perceiver perceiver(p.manifest, Cell(), Assets());
    p.result = perceiver.Process(p.manifest.frames.at(0), p.images);
    if (std::getenv("GC_PERCEPTION_DUMP") != nullptr) Dump(scene, p);
    it = cache.emplace(scene, std::move(p)).first;
  }
  return it->second;
}

/** The mean of the visible points of an instance, recomputed here from its mask and the depth. */
Eigen::Vector3d MaskCentroid(const Perceived& p, uint32_t id, int* count) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int v = 0; v < p.result.labels.rows; ++v) {
    for (int u = 0; u < p.result.labels.cols; ++u) {
      if (p.result.labels.at<uint16_t>(v, u) != id) continue;
      const double z = p.images.depth_mm.at<uint16_t>(v, u) * 0.001;
      sum += Eigen::Vector3d((u - p.manifest.cx) / p.manifest.fx * z, (v - p.manifest.cy) / p.manifest.fy * z, z);
      ++n;
    }
  }
  if (count != nullptr) *count = n;
  return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
}

void Dump(const std::string& scene, const Perceived& p) {
  const auto& s = p.result.snapshot;
  std::printf("%s: %.1f ms plane n (%.4f %.4f %.4f) d %.4f inliers %u, %zu instances, %zu relations\n", scene.c_str(),
              p.result.elapsed_ms, s.table().normal()[0], s.table().normal()[1], s.table().normal()[2], s.table().d(),
              s.table().inliers(), s.instances().size(), s.relations().size());
  for (const auto& i : s.instances()) {
    const Eigen::Vector3d c = MaskCentroid(p, i.instance_id(), nullptr);
    std::printf(
        "  #%u n %u mean (%.3f %.3f %.3f) box (%.3f %.3f %.3f) size %.3f %.3f %.3f vis %.2f %s %.2f h %.0f s %.2f v "
        "%.2f",
        i.instance_id(), i.point_count(), c.x(), c.y(), c.z(), i.pose_camera().position()[0],
        i.pose_camera().position()[1], i.pose_camera().position()[2], i.size()[0], i.size()[1], i.size()[2],
        i.visibility(), i.color().name().c_str(), i.color().score(), i.color().hue_deg(), i.color().saturation(),
        i.color().value());
    for (size_t k = 0; k < std::min<size_t>(2, i.categories().size()); ++k) {
      std::printf(" %s %.2f", i.categories()[k].asset().c_str(), i.categories()[k].score());
    }
    if (i.pose().valid()) {
      std::printf(" base (%.3f %.3f %.3f)", i.pose().position()[0], i.pose().position()[1], i.pose().position()[2]);
    }
    std::printf("\n");
  }
  for (const auto& f : s.fixtures()) {
    std::printf("  fixture %s occ %d score %.2f vis %.2f occupant %u\n", f.label().c_str(),
                static_cast<int>(f.occupancy()), f.score(), f.bore_visible_fraction(), f.occupant());
  }
}

/** The instance whose visible points are centred nearest `at` (camera frame), within 3 cm. */
const groundcell::SceneInstance* InstanceAt(const Perceived& p, const Eigen::Vector3d& at) {
  const groundcell::SceneInstance* best = nullptr;
  double best_d = 0.03;
  for (const auto& inst : p.result.snapshot.instances()) {
    const double d = (MaskCentroid(p, inst.instance_id()) - at).norm();
    if (d < best_d) {
      best_d = d;
      best = &inst;
    }
  }
  return best;
}

Eigen::Vector3d Position(const groundcell::Pose3& p) {
  return {p.position()[0], p.position()[1], p.position()[2]};
}

void ExpectPlane(const groundcell::PlaneEstimate& t, const Eigen::Vector3d& n_ref, double pcl_d_ref) {
  ASSERT_TRUE(t.valid());
  // the README gives PCL's form n.x + d = 0; the snapshot's is n.x = d with the same normal
  EXPECT_NEAR(t.normal()[0], n_ref.x(), 0.02);
  EXPECT_NEAR(t.normal()[1], n_ref.y(), 0.02);
  EXPECT_NEAR(t.normal()[2], n_ref.z(), 0.02);
  EXPECT_NEAR(t.d(), -pcl_d_ref, 0.02);
  EXPECT_NEAR(Eigen::Vector3d(t.normal()[0], t.normal()[1], t.normal()[2]).norm(), 1.0, 1e-9);
  EXPECT_GT(t.inliers(), 50000U);
}

/** A reference cluster: centroid (camera frame), point count, top above the plane. */
struct RefCluster {
  const char* what;
  Eigen::Vector3d centroid;
  double points;
  double top;
};

void ExpectCluster(const Perceived& p, const RefCluster& ref) {
  SCOPED_TRACE(ref.what);
  const groundcell::SceneInstance* inst = InstanceAt(p, ref.centroid);
  ASSERT_NE(inst, nullptr) << "no instance within 3 cm of the reference centroid";
  EXPECT_NEAR(inst->point_count(), ref.points, 0.15 * ref.points);
  int in_mask = 0;
  MaskCentroid(p, inst->instance_id(), &in_mask);
  EXPECT_EQ(static_cast<uint32_t>(in_mask), inst->mask_pixels());
  EXPECT_EQ(inst->point_count(), inst->mask_pixels());
  // resting on the plane: the height is the top above it
  EXPECT_NEAR(inst->size()[2], ref.top, 0.02);
  // the estimated box centre lies behind the visible surface, within half the object
  EXPECT_LT((Position(inst->pose_camera()) - ref.centroid).norm(), 0.06);
  EXPECT_EQ(inst->label().to_string(), "inst-" + std::to_string(inst->instance_id()));
  EXPECT_EQ(inst->mask_ref().to_string(), "frame0/inst-" + std::to_string(inst->instance_id()));
  const int cu = static_cast<int>(p.manifest.fx * ref.centroid.x() / ref.centroid.z() + p.manifest.cx);
  const int cv = static_cast<int>(p.manifest.fy * ref.centroid.y() / ref.centroid.z() + p.manifest.cy);
  EXPECT_TRUE(cu >= inst->box().x0() && cu < inst->box().x1() && cv >= inst->box().y0() && cv < inst->box().y1());
}

/** Uncalibrated: every base-frame quantity missing, never guessed. */
void ExpectUncalibrated(const Perceived& p) {
  const auto& snap = p.result.snapshot;
  EXPECT_FALSE(snap.calibrated());
  EXPECT_TRUE(snap.fixtures().empty());
  ASSERT_FALSE(snap.instances().empty());
  for (const auto& inst : snap.instances()) {
    EXPECT_FALSE(inst.pose().valid());
    EXPECT_EQ(inst.pose().frame().kind(), FRAME_KIND_NONE);
    EXPECT_TRUE(inst.pose_camera().valid());
    EXPECT_EQ(inst.pose_camera().frame().kind(), FRAME_KIND_CAMERA);
    EXPECT_EQ(inst.pose_camera().frame().name().to_string(), "cam-1");
    EXPECT_TRUE(inst.shape_estimated());
    EXPECT_GT(inst.visibility(), 0.0);
    EXPECT_LE(inst.visibility(), 1.0);
    EXPECT_EQ(inst.event_time_s(), 0.0);
    for (int i = 0; i < 6; ++i) EXPECT_GT(inst.pose_covariance()[i * 7], 0.0);
  }
  if (snap.instances().size() > 1) {
    EXPECT_FALSE(snap.relations().empty());
  }
  EXPECT_LE(snap.relations().size(), 256U);
  for (const auto& r : snap.relations()) {
    EXPECT_EQ(r.frame().kind(), FRAME_KIND_CAMERA);
    EXPECT_LT(r.anchor(), kFixtureIdBase);
    EXPECT_GE(r.confidence(), 0.5);
    EXPECT_LE(r.confidence(), 1.0);
  }
  EXPECT_TRUE(snap.gripper().known());
  EXPECT_TRUE(snap.tool().known());
  EXPECT_EQ(snap.frame_count(), 1U);
}

const groundcell::SceneRelation* FindRelation(const groundcell::SceneSnapshot& snap, RelationKind kind, FrameKind frame,
                                              uint32_t subject, uint32_t anchor) {
  for (const auto& r : snap.relations()) {
    if (r.kind() == kind && r.frame().kind() == frame && r.subject() == subject && r.anchor() == anchor) return &r;
  }
  return nullptr;
}

// ---------------------------------------------------------------- milk_cartoon (Kinect PCD)

const RefCluster kCarton{"carton", {-0.056, -0.140, 0.772}, 13300, 0.255};
const RefCluster kBleach{"bleach bottle", {0.167, -0.080, 0.693}, 12400, 0.264};
const RefCluster kBlueBottle{"blue bottle", {-0.221, -0.018, 0.648}, 10400, 0.211};

TEST(PerceptionMilkCartonTest, PlaneMatchesReference) {
  ExpectPlane(Real("real-milk-carton").result.snapshot.table(), {0.0053, -0.8212, -0.5706}, 0.4645);
}

TEST(PerceptionMilkCartonTest, ThreeObjectsAtReferenceCentroids) {
  const Perceived& p = Real("real-milk-carton");
  ExpectCluster(p, kCarton);
  ExpectCluster(p, kBleach);
  ExpectCluster(p, kBlueBottle);
  // the bleach bottle's handle separates at 2 cm (~1k points)
  const auto* handle = InstanceAt(p, {0.214, -0.158, 0.699});
  ASSERT_NE(handle, nullptr);
  EXPECT_NEAR(handle->point_count(), 1000, 300);
  // nothing else nearer than 1.2 m; the rest is clutter beyond 1.5 m
  int near = 0;
  for (const auto& inst : p.result.snapshot.instances()) {
    const double z = MaskCentroid(p, inst.instance_id()).z();
    if (z < 1.2) ++near;
    if (z >= 1.2) {
      EXPECT_GT(z, 1.5);
    }
  }
  EXPECT_EQ(near, 4);
}

TEST(PerceptionMilkCartonTest, BlueBottleIsBlueAndBleachBottleIsNot) {
  const Perceived& p = Real("real-milk-carton");
  const auto* blue = InstanceAt(p, kBlueBottle.centroid);
  ASSERT_NE(blue, nullptr);
  EXPECT_EQ(blue->color().name().to_string(), "blue");
  EXPECT_NEAR(blue->color().hue_deg(), 228, 8);
  EXPECT_NEAR(blue->color().saturation(), 0.92, 0.06);
  EXPECT_GT(blue->color().score(), 0.6);  // the yellow cap and dark shading disagree
  const auto* bleach = InstanceAt(p, kBleach.centroid);
  ASSERT_NE(bleach, nullptr);
  // white with a blue label, bluish under Kinect white balance: low saturation decides
  EXPECT_LT(bleach->color().saturation(), 0.25);
  EXPECT_EQ(bleach->color().name().to_string(), "white");
}

TEST(PerceptionMilkCartonTest, UncalibratedMeansCameraFrameOnly) {
  const Perceived& p = Real("real-milk-carton");
  ExpectUncalibrated(p);
  // in the camera's view the blue bottle (left) is left of the carton (centre)
  const auto* blue = InstanceAt(p, kBlueBottle.centroid);
  const auto* carton = InstanceAt(p, kCarton.centroid);
  ASSERT_TRUE(blue != nullptr && carton != nullptr);
  const auto* left = FindRelation(p.result.snapshot, RELATION_KIND_LEFT_OF, FRAME_KIND_CAMERA, blue->instance_id(),
                                  carton->instance_id());
  ASSERT_NE(left, nullptr);
  EXPECT_TRUE(left->holds());
  EXPECT_NEAR(left->value_m(), (carton->pose_camera().position()[0] - blue->pose_camera().position()[0]) - 0.02, 1e-9);
  EXPECT_DOUBLE_EQ(left->margin_m(), 0.02);
  EXPECT_GT(left->confidence(), 0.99);
  EXPECT_EQ(left->frame().name().to_string(), "cam-1");
}

TEST(PerceptionMilkCartonTest, RelationsOverTheBoundKeepTheHoldingOnes) {
  // 7 instances: 42 ordered pairs x 7 kinds = 294 relations in the camera frame, over the IDL's 256
  const auto& snap = Real("real-milk-carton").result.snapshot;
  ASSERT_EQ(snap.instances().size(), 7U);
  ASSERT_EQ(snap.relations().size(), 256U);
  bool failing_seen = false;
  int holding = 0;
  for (const auto& r : snap.relations()) {
    if (!r.holds()) failing_seen = true;
    if (r.holds()) {
      EXPECT_FALSE(failing_seen) << "a holding relation ranked after a failing one";
      ++holding;
    }
  }
  // every ordered pair is left_of or right_of one way round, unless within the 2 cm margin
  EXPECT_GE(holding, 42);
}

// ---------------------------------------------------------------- table_scene_mug (stereo PCD)

TEST(PerceptionMugTest, OneMugOnTheTable) {
  const Perceived& p = Real("real-mug");
  ExpectPlane(p.result.snapshot.table(), {0.0162, -0.8378, -0.5457}, 0.5286);
  ASSERT_EQ(p.result.snapshot.instances().size(), 1U);
  ExpectCluster(p, {"mug", {0.064, 0.063, 0.755}, 15200, 0.111});
  ExpectUncalibrated(p);
  EXPECT_TRUE(p.result.snapshot.relations().empty()) << "one instance: no pairs, and no fixtures without calibration";
}

// ---------------------------------------------------------------- grabber frame (RGB-D TIFF pair)

TEST(PerceptionLaptopBoxTest, FloorLaptopAndBox) {
  const Perceived& p = Real("real-laptop-box");
  ExpectPlane(p.result.snapshot.table(), {0.0723, -0.6922, -0.7181}, 0.7146);
  ExpectCluster(p, {"laptop", {-0.099, -0.021, 0.822}, 36800, 0.238});
  ExpectCluster(p, {"box", {0.194, 0.012, 0.898}, 13000, 0.091});
  int near = 0;
  for (const auto& inst : p.result.snapshot.instances()) {
    const double z = MaskCentroid(p, inst.instance_id()).z();
    if (z < 1.1) ++near;
  }
  EXPECT_EQ(near, 2) << "only the laptop and the box are nearer than 1.1 m";
  ExpectUncalibrated(p);
}

TEST(PerceptionLaptopBoxTest, SameFrameTwiceKeepsIdsAndLabels) {
  const Perceived& p = Real("real-laptop-box");
  Perceiver perceiver(p.manifest, Cell(), Assets());
  const auto a = perceiver.Process(p.manifest.frames[0], p.images);
  const auto b = perceiver.Process(p.manifest.frames[0], p.images);
  ASSERT_EQ(a.snapshot.instances().size(), b.snapshot.instances().size());
  for (size_t i = 0; i < a.snapshot.instances().size(); ++i) {
    EXPECT_EQ(a.snapshot.instances()[i].instance_id(), b.snapshot.instances()[i].instance_id());
    EXPECT_EQ(a.snapshot.instances()[i].point_count(), b.snapshot.instances()[i].point_count());
  }
  EXPECT_EQ(cv::countNonZero(a.labels != b.labels), 0);
  EXPECT_EQ(cv::countNonZero(a.labels != p.result.labels), 0) << "deterministic across Perceivers";
  EXPECT_GT(a.elapsed_ms, 0.0);
}

const FramesManifest& SyntheticFramesManifest();

// ---------------------------------------------------------------- ReadFrame errors

class ScratchDir {
 public:
  ScratchDir() : dir_(fs::temp_directory_path() / ("gc-perception-test-" + std::to_string(getpid()))) {
    fs::create_directories(dir_);
  }
  ~ScratchDir() { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

void ExpectReadError(const ManifestFrame& f, const FramesManifest& m, const std::string& file,
                     const std::string& what) {
  try {
    ReadFrame(f, m);
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ReadFrameTest, NamesTheFileAndTheProblem) {
  ScratchDir tmp;
  FramesManifest m = RepoManifest("real-laptop-box");
  ManifestFrame f = m.frames[0];
  const FrameImages ok = ReadFrame(f, m);
  EXPECT_EQ(ok.depth_mm.type(), CV_16UC1);
  EXPECT_EQ(ok.bgr.type(), CV_8UC3);
  EXPECT_EQ(ok.depth_mm.size(), cv::Size(640, 480));

  ManifestFrame missing = f;
  missing.depth = tmp.Path("nope.png");
  ExpectReadError(missing, m, missing.depth, "missing");

  cv::Mat eight(480, 640, CV_8UC1, cv::Scalar(7));
  ManifestFrame eight_bit = f;
  eight_bit.depth = tmp.Path("depth8.png");
  cv::imwrite(eight_bit.depth, eight);
  ExpectReadError(eight_bit, m, eight_bit.depth, "16-bit");

  ManifestFrame garbage = f;
  garbage.depth = tmp.Path("garbage.png");
  std::ofstream(garbage.depth) << "not an image";
  ExpectReadError(garbage, m, garbage.depth, "unreadable");

  FramesManifest small = m;
  small.width = 320;
  small.height = 240;
  ExpectReadError(f, small, f.depth, "640 x 480");

  FramesManifest pcd = RepoManifest("real-mug");
  const FrameImages cloud = ReadFrame(pcd.frames[0], pcd);
  EXPECT_EQ(cloud.depth_mm.type(), CV_16UC1);
  EXPECT_GT(cv::countNonZero(cloud.depth_mm), 100000);
  FramesManifest pcd_small = pcd;
  pcd_small.width = 320;
  ExpectReadError(pcd.frames[0], pcd_small, pcd.frames[0].cloud, "320 x 480");

  ManifestFrame flat = pcd.frames[0];
  flat.cloud = tmp.Path("flat.pcd");
  std::ofstream(flat.cloud)
      << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
         "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0 0 1 0\n0 0 1 0\n";
  ExpectReadError(flat, pcd, flat.cloud, "not an organised cloud");

  ManifestFrame bad_pcd = pcd.frames[0];
  bad_pcd.cloud = tmp.Path("bad.pcd");
  std::ofstream(bad_pcd.cloud) << "garbage\n";
  ExpectReadError(bad_pcd, pcd, bad_pcd.cloud, "unreadable");
}

TEST(PerceiverTest, WrongImagesAreAnError) {
  const FramesManifest m = RepoManifest("real-laptop-box");
  Perceiver p(m, Cell(), Assets());
  FrameImages small{cv::Mat::zeros(240, 320, CV_8UC3), cv::Mat::zeros(240, 320, CV_16UC1)};
  EXPECT_THROW(p.Process(m.frames[0], small), Error);
  FrameImages float_depth{cv::Mat::zeros(480, 640, CV_8UC3), cv::Mat::zeros(480, 640, CV_32FC1)};
  EXPECT_THROW(p.Process(m.frames[0], float_depth), Error);
}

TEST(PerceiverTest, NoDepthMeansNoTableAndUnknownSockets) {
  const FramesManifest& m = SyntheticFramesManifest();
  Perceiver p(m, Cell(), Assets());
  const FrameImages blank{cv::Mat::zeros(480, 640, CV_8UC3), cv::Mat::zeros(480, 640, CV_16UC1)};
  const auto r = p.Process(m.frames[0], blank);
  EXPECT_FALSE(r.snapshot.table().valid());
  EXPECT_TRUE(r.snapshot.instances().empty());
  EXPECT_TRUE(r.snapshot.relations().empty());
  ASSERT_EQ(r.snapshot.fixtures().size(), 3U);
  for (const auto& f : r.snapshot.fixtures()) {
    EXPECT_EQ(f.occupancy(), OCCUPANCY_STATE_UNKNOWN) << f.label().to_string();
    EXPECT_EQ(f.bore_visible_fraction(), 0.0);
  }
  EXPECT_EQ(cv::countNonZero(r.labels), 0);
  EXPECT_TRUE(r.snapshot.gripper().known());
  EXPECT_TRUE(r.snapshot.tool().ready());
}

TEST(PerceiverTest, CalibratedManifestNeedsTheCellCamera) {
  FramesManifest m = RepoManifest("real-mug");
  m.calibrated = true;
  m.camera = "cam-9";
  EXPECT_THROW(Perceiver(m, Cell(), Assets()), Error);
}

// ---------------------------------------------------------------- synthetic calibrated frame

/** A tiny ray caster over the default cell: table plane, boxes, cylinders and hollow sockets. */
struct Body {
  enum Kind { kBox, kCylinder, kSocket } kind = kBox;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // box: centre; cylinder/socket: bottom centre
  double yaw = 0;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box
  double radius = 0, height = 0;                   // cylinder, socket (outer)
  double bore_radius = 0, bore_depth = 0;          // socket
  cv::Vec3b bgr;
};

/** [t0, t1] of a ray inside a vertical cylinder of radius r between heights z0 and z1. */
bool CylinderSpan(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector2d& c, double r, double z0,
                  double z1, double& t0, double& t1) {
  const double ox = o.x() - c.x(), oy = o.y() - c.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = 2 * (ox * d.x() + oy * d.y());
  const double cc = ox * ox + oy * oy - r * r;
  double lo = -1e9, hi = 1e9;
  if (a > 1e-12) {
    const double disc = b * b - 4 * a * cc;
    if (disc < 0) return false;
    lo = (-b - std::sqrt(disc)) / (2 * a);
    hi = (-b + std::sqrt(disc)) / (2 * a);
  } else if (cc > 0) {
    return false;
  }
  double za = (z0 - o.z()) / d.z(), zb = (z1 - o.z()) / d.z();
  if (za > zb) std::swap(za, zb);
  t0 = std::max(lo, za);
  t1 = std::min(hi, zb);
  return t0 <= t1 && t1 > 0;
}

double Intersect(const Body& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  constexpr double kNone = 1e9;
  if (b.kind == Body::kBox) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose();
    const Eigen::Vector3d lo = r * (o - b.centre), ld = r * d;
    double t0 = -kNone, t1 = kNone;
    for (int i = 0; i < 3; ++i) {
      double a = (-b.half[i] - lo[i]) / ld[i], c = (b.half[i] - lo[i]) / ld[i];
      if (a > c) std::swap(a, c);
      t0 = std::max(t0, a);
      t1 = std::min(t1, c);
    }
    return t0 <= t1 && t0 > 0 ? t0 : kNone;
  }
  const Eigen::Vector2d c = b.centre.head<2>();
  double a0, a1;
  if (!CylinderSpan(o, d, c, b.radius, b.centre.z(), b.centre.z() + b.height, a0, a1)) return kNone;
  if (b.kind == Body::kCylinder) return a0;
  // socket: the outer cylinder minus the bore (open at the top)
  double s0, s1;
  const double top = b.centre.z() + b.height;
  if (!CylinderSpan(o, d, c, b.bore_radius, top - b.bore_depth, top + 1.0, s0, s1)) return a0;
  if (a0 < s0 || a0 > s1) return a0;
  return s1 < a1 ? s1 : kNone;
}

struct Synthetic {
  FramesManifest manifest;
  std::vector<FrameImages> frames;
  Eigen::Isometry3d base_T_cam;
};

/** Camera z of the first hit of each pixel's ray, with Kinect-like noise, and flat colours. */
FrameImages Render(const CameraConfig& cam, const std::vector<Body>& bodies, uint32_t seed) {
  FrameImages f;
  f.depth_mm = cv::Mat::zeros(cam.height, cam.width, CV_16UC1);
  f.bgr = cv::Mat::zeros(cam.height, cam.width, CV_8UC3);
  const Eigen::Matrix3d r = cam.pose.rotation.toRotationMatrix();
  const Eigen::Vector3d o = cam.pose.xyz;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d d = r * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      double t = d.z() < 0 ? -o.z() / d.z() : 1e9;  // the table top z = 0
      cv::Vec3b colour(160, 200, 222);
      for (const Body& b : bodies) {
        const double tb = Intersect(b, o, d);
        if (tb < t) {
          t = tb;
          colour = b.bgr;
        }
      }
      const double g = noise(rng);
      if (t > 5) continue;
      const double z = t + (0.0012 + 0.0019 * (t - 0.4) * (t - 0.4)) * g;  // t is the camera depth: d.z_cam = 1
      f.depth_mm.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(z * 1000));
      f.bgr.at<cv::Vec3b>(v, u) = colour;
    }
  }
  return f;
}

Body BoxBody(double x, double y, double yaw_deg, double sx, double sy, double sz, cv::Vec3b bgr, double z0 = 0) {
  Body b;
  b.kind = Body::kBox;
  b.centre = {x, y, z0 + 0.5 * sz};
  b.yaw = yaw_deg * kPi / 180;
  b.half = {0.5 * sx, 0.5 * sy, 0.5 * sz};
  b.bgr = bgr;
  return b;
}

const cv::Vec3b kBlue(200, 70, 30), kRed(30, 30, 200), kGray(140, 140, 140), kSocket(66, 62, 62);

/** The scene at frame k: a blue box, a red block, sockets A B C, a peg in B, a plate over C. */
std::vector<Body> SyntheticScene(int k) {
  std::vector<Body> bodies;
  bodies.push_back(BoxBody(0.45 + 0.01 * k, 0.10, 30, 0.06, 0.04, 0.03, kBlue));
  bodies.push_back(BoxBody(0.40, k == 0 ? -0.15 : -0.32, 0, 0.04, 0.04, 0.04, kRed));
  for (const FixtureConfig& f : Cell().fixtures) {
    Body s;
    s.kind = Body::kSocket;
    s.centre = f.pose.xyz;
    s.radius = 0.025;
    s.height = 0.030;
    s.bore_radius = 0.5 * f.bore_diameter_m;
    s.bore_depth = f.bore_depth_m;
    s.bgr = kSocket;
    bodies.push_back(s);
  }
  Body peg;
  peg.kind = Body::kCylinder;
  peg.centre = Cell().Fixture("B")->pose.xyz + Eigen::Vector3d(0, 0, 0.005);
  peg.radius = 0.009;
  peg.height = 0.050;
  peg.bgr = kGray;
  bodies.push_back(peg);
  // a plate on the line of sight from socket C to the camera hides C's bore
  bodies.push_back(BoxBody(0.758, 0.167, 0, 0.08, 0.08, 0.01, kGray, 0.145));
  return bodies;
}

const Synthetic& SyntheticFrames() {
  static const Synthetic s = [] {
    Synthetic out;
    const CameraConfig& cam = *Cell().Camera("cam-1");
    FramesManifest& m = out.manifest;
    m.file = "synthetic";
    m.recording = "synthetic";
    m.cell_file = Cell().file;
    UseCamera(m, cam);
    m.calibrated = true;
    for (uint32_t k = 0; k < 2; ++k) {
      ManifestFrame f;
      f.index = k;
      f.at_s = 0.5 * k;
      m.frames.push_back(f);
      out.frames.push_back(Render(cam, SyntheticScene(static_cast<int>(k)), 7 + k));
    }
    out.base_T_cam = cam.pose.Isometry();
    return out;
  }();
  return s;
}

const FramesManifest& SyntheticFramesManifest() {
  return SyntheticFrames().manifest;
}

const groundcell::SceneInstance* InstanceNearBase(const groundcell::SceneSnapshot& snap, const Eigen::Vector3d& at,
                                                  double within) {
  const groundcell::SceneInstance* best = nullptr;
  for (const auto& inst : snap.instances()) {
    const double d = (Position(inst.pose()) - at).head<2>().norm();
    if (inst.pose().valid() && d < within) {
      within = d;
      best = &inst;
    }
  }
  return best;
}

double YawDeg(const groundcell::Pose3& p) {
  const Eigen::Quaterniond q(p.orientation()[3], p.orientation()[0], p.orientation()[1], p.orientation()[2]);
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x()) * 180 / kPi;
}

/** a - b in degrees, modulo 180 (a box's axis has no sign), in (-90, 90]. */
double AxisDiffDeg(double a, double b) {
  return std::remainder(a - b, 180.0);
}

class PerceptionSyntheticTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Synthetic& s = SyntheticFrames();
    Perceiver p(s.manifest, Cell(), Assets());
    results_ = new std::vector<Perceiver::Result>();
    for (size_t k = 0; k < s.frames.size(); ++k) {
      results_->push_back(p.Process(s.manifest.frames[k], s.frames[k]));
      if (std::getenv("GC_PERCEPTION_DUMP") != nullptr) {
        Dump("synthetic frame " + std::to_string(k), {s.manifest, s.frames[k], results_->back()});
      }
    }
  }
  static void TearDownTestSuite() { delete results_; }
  static const groundcell::SceneSnapshot& Snap(size_t k) { return (*results_)[k].snapshot; }
  static std::vector<Perceiver::Result>* results_;
};
std::vector<Perceiver::Result>* PerceptionSyntheticTest::results_ = nullptr;

TEST_F(PerceptionSyntheticTest, TableIsTheBasePlane) {
  const auto& t = Snap(0).table();
  ASSERT_TRUE(t.valid());
  const Eigen::Isometry3d& b = SyntheticFrames().base_T_cam;
  const Eigen::Vector3d n_base = b.linear() * Eigen::Vector3d(t.normal()[0], t.normal()[1], t.normal()[2]);
  EXPECT_GT(n_base.z(), 0.9995);  // within 1.8 degrees
  // the base origin lies on the table: n . (cam_T_base * 0) = d
  const Eigen::Vector3d origin_cam = b.inverse().translation();
  EXPECT_NEAR(Eigen::Vector3d(t.normal()[0], t.normal()[1], t.normal()[2]).dot(origin_cam), t.d(), 0.003);
  EXPECT_TRUE(Snap(0).calibrated());
  EXPECT_EQ(Snap(0).calibration_generation(), 1U);
  EXPECT_EQ(Snap(0).frame_count(), 2U);
  EXPECT_EQ(Snap(1).frame_index(), 1U);
  EXPECT_DOUBLE_EQ(Snap(1).event_time_s(), 0.5);
}

TEST_F(PerceptionSyntheticTest, BoxPoseSizeAndColourInBase) {
  const auto* box = InstanceNearBase(Snap(0), {0.45, 0.10, 0}, 0.03);
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->pose().frame().kind(), FRAME_KIND_BASE);
  const Eigen::Vector3d p = Position(box->pose());
  EXPECT_NEAR(p.x(), 0.45, 0.01);
  EXPECT_NEAR(p.y(), 0.10, 0.01);
  EXPECT_NEAR(p.z(), 0.015, 0.01);
  EXPECT_LT((p - Eigen::Vector3d(0.45, 0.10, 0.015)).norm(), 0.01);
  EXPECT_NEAR(box->size()[0], 0.06, 0.008);
  EXPECT_NEAR(box->size()[1], 0.04, 0.008);
  EXPECT_NEAR(box->size()[2], 0.03, 0.005);
  EXPECT_NEAR(AxisDiffDeg(YawDeg(box->pose()), 30.0), 0.0, 5.0);
  EXPECT_EQ(box->color().name().to_string(), "blue");
  EXPECT_NEAR(box->color().hue_deg(), 225.9, 2.0);
  EXPECT_GT(box->color().score(), 0.7);
  EXPECT_FALSE(box->color().ambiguous());
  ASSERT_EQ(box->color().top().size(), 3U);
  EXPECT_EQ(box->color().top()[0].name().to_string(), "blue");
  EXPECT_TRUE(box->shape_estimated());
  // the camera-frame pose is the same point
  const Eigen::Vector3d pc = Position(box->pose_camera());
  EXPECT_LT((SyntheticFrames().base_T_cam * pc - p).norm(), 1e-9);
  EXPECT_EQ(box->pose_camera().frame().name().to_string(), "cam-1");
  // covariance: symmetric, positive, a few millimetres
  const auto& c = box->pose_covariance();
  for (int i = 0; i < 6; ++i) {
    EXPECT_GT(c[i * 7], 0.0);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(c[i * 6 + j], c[j * 6 + i], 1e-15);
  }
  EXPECT_LT(std::sqrt(c[0] + c[7] + c[14]), 0.02);
  EXPECT_GT(box->visibility(), 0.5);
  EXPECT_LE(box->visibility(), 1.0);
  EXPECT_EQ(box->point_count(), box->mask_pixels());
  EXPECT_EQ(static_cast<uint32_t>(cv::countNonZero((*results_)[0].labels == box->instance_id())), box->mask_pixels());
}

TEST_F(PerceptionSyntheticTest, RedBlockIsABlock) {
  const auto* block = InstanceNearBase(Snap(0), {0.40, -0.15, 0}, 0.03);
  ASSERT_NE(block, nullptr);
  EXPECT_LT((Position(block->pose()) - Eigen::Vector3d(0.40, -0.15, 0.02)).norm(), 0.01);
  EXPECT_EQ(block->color().name().to_string(), "red");
  ASSERT_FALSE(block->categories().empty());
  EXPECT_EQ(block->categories()[0].asset().to_string(), "block");
  EXPECT_GT(block->categories()[0].score(), 0.3);
  EXPECT_NEAR(block->size()[2], 0.04, 0.005);
}

TEST_F(PerceptionSyntheticTest, RelationsInEveryFrame) {
  const auto& snap = Snap(0);
  const auto* box = InstanceNearBase(snap, {0.45, 0.10, 0}, 0.03);
  const auto* block = InstanceNearBase(snap, {0.40, -0.15, 0}, 0.03);
  ASSERT_TRUE(box != nullptr && block != nullptr);
  const uint32_t a = box->instance_id(), b = block->instance_id();
  // base: the robot's left is +y; the operator faces the robot; the camera is across the table
  const auto* l = FindRelation(snap, RELATION_KIND_LEFT_OF, FRAME_KIND_BASE, a, b);
  ASSERT_NE(l, nullptr);
  EXPECT_TRUE(l->holds());
  EXPECT_NEAR(l->value_m(), 0.25 - 0.02, 0.015);
  EXPECT_GT(l->confidence(), 0.99);
  const auto* r = FindRelation(snap, RELATION_KIND_RIGHT_OF, FRAME_KIND_OPERATOR, a, b);
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->holds());
  const auto* rc = FindRelation(snap, RELATION_KIND_RIGHT_OF, FRAME_KIND_CAMERA, a, b);
  ASSERT_NE(rc, nullptr);
  EXPECT_TRUE(rc->holds());
  const auto* near = FindRelation(snap, RELATION_KIND_NEAR, FRAME_KIND_BASE, a, b);
  ASSERT_NE(near, nullptr);
  EXPECT_FALSE(near->holds());  // 25 cm apart, margin 10 cm
  EXPECT_LE(snap.relations().size(), 256U);
  for (const auto& rel : snap.relations()) EXPECT_DOUBLE_EQ(rel.last_verified_s(), 0.0);
}

TEST_F(PerceptionSyntheticTest, SocketsEmptyOccupiedAndOccluded) {
  const auto& snap = Snap(0);
  ASSERT_EQ(snap.fixtures().size(), 3U);
  std::map<std::string, const groundcell::FixtureObservation*> by;
  for (const auto& f : snap.fixtures()) by[f.label().to_string()] = &f;
  ASSERT_EQ(by.size(), 3U);
  EXPECT_EQ(by["A"]->occupancy(), OCCUPANCY_STATE_EMPTY);
  EXPECT_GT(by["A"]->bore_visible_fraction(), 0.8);
  EXPECT_GT(by["A"]->score(), 0.5);
  EXPECT_EQ(by["A"]->instance_id(), kFixtureIdBase + 1);
  EXPECT_EQ(by["B"]->occupancy(), OCCUPANCY_STATE_OCCUPIED);
  EXPECT_GT(by["B"]->bore_visible_fraction(), 0.5);
  EXPECT_EQ(by["C"]->occupancy(), OCCUPANCY_STATE_UNKNOWN);
  EXPECT_LT(by["C"]->bore_visible_fraction(), 0.5);
  // the peg sticking out of B is an instance, and B's occupant
  const auto* peg = InstanceNearBase(snap, {0.65, 0.0, 0}, 0.02);
  ASSERT_NE(peg, nullptr);
  EXPECT_EQ(by["B"]->occupant(), peg->instance_id());
  EXPECT_EQ(peg->color().name().to_string(), "gray");
  const auto* inside =
      FindRelation(snap, RELATION_KIND_INSIDE, FRAME_KIND_BASE, peg->instance_id(), by["B"]->instance_id());
  ASSERT_NE(inside, nullptr);
  EXPECT_TRUE(inside->holds());
  // the sockets themselves are no instances
  for (const char* label : {"A", "C"}) {
    const Eigen::Vector3d at = Cell().Fixture(label)->pose.xyz;
    EXPECT_EQ(InstanceNearBase(snap, at, 0.04), nullptr) << "socket " << label << " reported as an object";
  }
  EXPECT_TRUE(by["A"]->pose().valid());
  EXPECT_NEAR(by["A"]->pose().position()[1], -0.20, 1e-9);
}

TEST_F(PerceptionSyntheticTest, IdsFollowTheObjectsAcrossFrames) {
  const auto* box0 = InstanceNearBase(Snap(0), {0.45, 0.10, 0}, 0.03);
  const auto* box1 = InstanceNearBase(Snap(1), {0.46, 0.10, 0}, 0.03);
  const auto* block0 = InstanceNearBase(Snap(0), {0.40, -0.15, 0}, 0.03);
  const auto* block1 = InstanceNearBase(Snap(1), {0.40, -0.32, 0}, 0.03);  // moved 17 cm
  const auto* peg0 = InstanceNearBase(Snap(0), {0.65, 0.0, 0}, 0.02);
  const auto* peg1 = InstanceNearBase(Snap(1), {0.65, 0.0, 0}, 0.02);
  ASSERT_TRUE(box0 && box1 && block0 && block1 && peg0 && peg1);
  EXPECT_EQ(box0->instance_id(), box1->instance_id());
  EXPECT_EQ(block0->instance_id(), block1->instance_id());
  EXPECT_EQ(peg0->instance_id(), peg1->instance_id());
  EXPECT_DOUBLE_EQ(box1->last_verified_s(), 0.5);
  EXPECT_EQ(box1->mask_ref().to_string(), "frame1/inst-" + std::to_string(box1->instance_id()));
  EXPECT_EQ(Snap(0).instances().size(), Snap(1).instances().size());
}

// ---------------------------------------------------------------- asset shapes from the library

/** The bodies of an asset placed at (x, y) with a yaw, from its primitives (upright ones). */
std::vector<Body> AssetBodies(const std::string& name, double x, double y, double yaw_deg, cv::Vec3b bgr) {
  const Asset* a = Assets().Find(name);
  EXPECT_NE(a, nullptr) << name;
  std::vector<Body> out;
  if (a == nullptr) return out;
  const double yaw = yaw_deg * kPi / 180;
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (const Primitive& prim : a->primitives) {
    const Eigen::Vector3d c = Eigen::Vector3d(x, y, 0) + rz * prim.pose.xyz;
    const Eigen::Vector3d ax = prim.pose.rotation * Eigen::Vector3d::UnitX();
    const double prim_yaw = std::atan2(ax.y(), ax.x());
    Body b;
    b.bgr = bgr;
    if (prim.kind == Primitive::Kind::kBox) {
      b = BoxBody(c.x(), c.y(), (yaw + prim_yaw) * 180 / kPi, prim.box_size.x(), prim.box_size.y(), prim.box_size.z(),
                  bgr, c.z() - 0.5 * prim.box_size.z());
    } else {
      b.kind = Body::kCylinder;
      b.centre = c - Eigen::Vector3d(0, 0, 0.5 * prim.length);
      b.radius = prim.radius;
      b.height = prim.length;
    }
    out.push_back(b);
  }
  return out;
}

TEST(PerceptionAssetsTest, SlottedAndPlainBracketsCapAndPeg) {
  const CameraConfig& cam = *Cell().Camera("cam-1");
  std::vector<Body> bodies;
  for (const auto& [name, x, y, yaw, bgr] : std::vector<std::tuple<std::string, double, double, double, cv::Vec3b>>{
           {"bracket_slotted", 0.45, 0.15, 30, kBlue},
           {"bracket_plain", 0.42, -0.12, -10, kBlue},
           {"cap", 0.55, -0.30, 0, kRed},
           {"peg_round", 0.30, 0.30, 0, cv::Vec3b(60, 160, 40)}}) {
    for (const Body& b : AssetBodies(name, x, y, yaw, bgr)) bodies.push_back(b);
  }
  FramesManifest m = SyntheticFrames().manifest;
  m.frames.resize(1);
  const FrameImages img = Render(cam, bodies, 11);
  Perceiver p(m, Cell(), Assets());
  const auto r = p.Process(m.frames[0], img);
  if (std::getenv("GC_PERCEPTION_DUMP") != nullptr) Dump("assets", {m, img, r});
  const struct {
    const char* asset;
    Eigen::Vector3d at;
    const char* colour;
  } expected[] = {{"bracket_slotted", {0.45, 0.15, 0}, "blue"},
                  {"bracket_plain", {0.42, -0.12, 0}, "blue"},
                  {"cap", {0.55, -0.30, 0}, "red"},
                  {"peg_round", {0.30, 0.30, 0}, "green"}};
  for (const auto& e : expected) {
    SCOPED_TRACE(e.asset);
    const auto* inst = InstanceNearBase(r.snapshot, e.at, 0.04);
    ASSERT_NE(inst, nullptr);
    ASSERT_FALSE(inst->categories().empty());
    EXPECT_EQ(inst->categories()[0].asset().to_string(), e.asset);
    EXPECT_GT(inst->categories()[0].score(), 0.3);
    EXPECT_EQ(inst->color().name().to_string(), e.colour);
    const Asset* a = Assets().Find(e.asset);
    EXPECT_NEAR(inst->size()[2], a->Bounds().max().z(), 0.006);
  }
  // what tells the brackets apart is the slot: the plain one must not pass as slotted
  const auto* plain = InstanceNearBase(r.snapshot, {0.42, -0.12, 0}, 0.04);
  const auto* slotted = InstanceNearBase(r.snapshot, {0.45, 0.15, 0}, 0.04);
  ASSERT_TRUE(plain != nullptr && slotted != nullptr);
  auto score = [](const groundcell::SceneInstance& i, const std::string& asset) {
    for (const auto& c : i.categories()) {
      if (c.asset().to_string() == asset) return c.score();
    }
    return 0.0;
  };
  EXPECT_LT(score(*plain, "bracket_slotted"), 0.5 * score(*plain, "bracket_plain"));
  EXPECT_LT(score(*slotted, "bracket_plain"), 0.5 * score(*slotted, "bracket_slotted"));
}

TEST(PerceptionAssetsTest, BracketsAreToldApartAtEveryYaw) {
  // the slot is the only difference; from this camera it shows at every yaw, near and far, and
  // the flange tells which end is +x
  const CameraConfig& cam = *Cell().Camera("cam-1");
  FramesManifest m = SyntheticFrames().manifest;
  m.frames.resize(1);
  for (const std::string name : {"bracket_slotted", "bracket_plain"}) {
    for (double x : {0.35, 0.50}) {
      for (int yaw = -90; yaw < 90; yaw += 30) {
        SCOPED_TRACE(name + " at x " + std::to_string(x) + " yaw " + std::to_string(yaw));
        const FrameImages img = Render(cam, AssetBodies(name, x, 0.1, yaw, kBlue), static_cast<uint32_t>(100 + yaw));
        Perceiver p(m, Cell(), Assets());
        const auto r = p.Process(m.frames[0], img);
        ASSERT_EQ(r.snapshot.instances().size(), 1U);
        const auto& inst = r.snapshot.instances()[0];
        EXPECT_LT((Position(inst.pose()) - Eigen::Vector3d(x, 0.1, 0.0225)).norm(), 0.015);
        ASSERT_FALSE(inst.categories().empty());
        EXPECT_EQ(inst.categories()[0].asset().to_string(), name);
        EXPECT_GE(inst.categories()[0].score(), 0.3);
        // x towards the flange, as in the asset frame: the yaw has a direction
        EXPECT_NEAR(std::remainder(YawDeg(inst.pose()) - yaw, 360.0), 0.0, 6.0);
      }
    }
  }
}

}  // namespace
}  // namespace groundcell::perception
