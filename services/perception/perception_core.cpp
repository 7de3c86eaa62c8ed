// The perception pipeline of one frame:
//   table plane (RANSAC on a pixel grid) -> points 1.5-60 cm above it (the lower bound adapts to
//   the depth noise in a calibrated cell) minus the cell's fixtures -> Euclidean clustering on the
//   organised grid (exact at 2 cm on every 2nd pixel, then every pixel joins its nearest grid
//   point) -> per instance box, mask, footprint, pose, covariance, size, colour, visibility ->
//   [calibrated cell: thin parts grown below the cut, fragments merged when together they fit an
//   asset] -> socket occupancy -> categories, axes in the best asset's frame -> tracking ->
//   relations. Uncalibrated recordings keep the reference parameters (1.5 cm, 500 points) and
//   skip the bracketed steps, which rely on the cell's asset library.
#include <Eigen/Eigenvalues>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "color_naming.hpp"
#include "groundcell/error.hpp"
#include "groundcell/spatial.hpp"
#include "perception_core.hpp"
#include "segment_split.hpp"

namespace groundcell::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPlaneThresholdM = 0.01;       // RANSAC inlier distance
constexpr size_t kLccpMaxPoints = 32000;          // a larger cluster goes to LCCP thinned (SplitLccp)
constexpr double kTableSearchM = 0.15;          // a calibrated cell's table: within this of the workspace floor
constexpr double kMaxHeightM = 0.60;            // points up to 60 cm above the plane
constexpr double kClusterToleranceM = 0.02;     // Euclidean clustering distance
constexpr double kSameColourDeltaE = 10.0;      // LCCP pieces of one cluster closer in a*b* than this join,
constexpr double kCreaseDeg = 40.0;             // and so do pieces whose surfaces meet at less than this;
constexpr double kStrongCreaseDeg = 60.0;       // pieces meeting at this or more stay apart whatever their colour
constexpr double kCreaseReachM = 0.025;         // the surfaces compared: points within this of the border
constexpr double kRecordingMinHeightM = 0.015;  // uncalibrated recordings: the reference parameters
constexpr uint32_t kRecordingMinPoints = 500;
constexpr double kCellMinHeightFloorM = 0.003;  // calibrated cell: clamp(3 sigma, 3 mm, 15 mm)
constexpr int kPlaneStep = 4;                   // RANSAC on every 4th pixel of every 4th row
constexpr int kGridStep = 2;                    // clustering on every 2nd pixel of every 2nd row
constexpr size_t kMaxInstances = 32;            // IDL bounds of SceneSnapshot
constexpr size_t kMaxRelations = 256;
constexpr size_t kMaxCategories = 8;
constexpr double kStatsPoints = 4000;      // at least this many points of a cluster for its shape and colour
constexpr double kTrackGateM = 0.05;       // same object if its centre moved less than this
constexpr double kFixtureMarginM = 0.005;  // around a fixture's body when its points are removed
constexpr double kCalibrationSigmaM = 0.002;

/** Kinect-class axial depth noise (Nguyen, Izadi, Lovell 2012), metres at depth z. */
double DepthSigma(double z) {
  return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
}

double NormalCdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

/** The q-quantile (0..1) of v, reordering v. */
double Quantile(std::vector<float>& v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void SetPose(groundcell::Pose3& out, FrameKind kind, const std::string& name, const Eigen::Vector3d& p,
             const Eigen::Matrix3d& r) {
  out.frame().kind(kind);
  out.frame().name(name);
  out.valid(true);
  out.position({p.x(), p.y(), p.z()});
  Eigen::Quaterniond q(r);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;
  out.orientation({q.x(), q.y(), q.z(), q.w()});
}

void SetMissingPose(groundcell::Pose3& out) {
  out.frame().kind(FRAME_KIND_NONE);
  out.frame().name("");
  out.valid(false);
  out.position({0, 0, 0});
  out.orientation({0, 0, 0, 0});
}

/** Whether a point (asset frame) lies in a primitive. */
bool InPrimitive(const Primitive& prim, const Eigen::Vector3d& q) {
  const Eigen::Vector3d l = prim.pose.rotation.inverse() * (q - prim.pose.xyz);
  if (prim.kind == Primitive::Kind::kBox) {
    return std::abs(l.x()) <= 0.5 * prim.box_size.x() && std::abs(l.y()) <= 0.5 * prim.box_size.y() &&
           std::abs(l.z()) <= 0.5 * prim.box_size.z();
  }
  return l.head<2>().norm() <= prim.radius && std::abs(l.z()) <= 0.5 * prim.length;
}

/** The top of a primitive in the asset frame (its highest corner or rim point). */
double PrimitiveTop(const Primitive& prim) {
  double top = -1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d half = prim.kind == Primitive::Kind::kBox
                                     ? Eigen::Vector3d(0.5 * prim.box_size)
                                     : Eigen::Vector3d(prim.radius, prim.radius, 0.5 * prim.length);
    const Eigen::Vector3d corner((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(), (c & 4 ? 1 : -1) * half.z());
    top = std::max(top, (prim.pose.xyz + prim.pose.rotation * corner).z());
  }
  return top;
}

/** What perception compares of an asset: its footprint, height and how much of the footprint is solid. */
struct AssetShape {
  std::string name;
  double length = 0, width = 0, height = 0;
  bool x_long = true;             // the asset frame's x is along the length
  int bw = 0, bh = 0;             // top-down height map at 1 mm, bw along the length
  std::vector<uint8_t> level;     // row-major, bh rows: index into tops, 0 = nothing there
  std::vector<double> tops{0.0};  // distinct top heights

  /**
   * The fill a frame would show of this asset on an nx x ny grid over its footprint rectangle:
   * the mean over the inner cells the frame saw (`seen`, nx * ny, i-major; the outer ring is left
   * out where the grid is 3 or more cells wide) of the fraction of points higher than solid_h
   * under depth noise sigma, with the asset turned end for end (flip_x) or mirrored (flip_y).
   */
  double ExpectedFill(int nx, int ny, double solid_h, double sigma, const std::vector<uint8_t>& seen, bool flip_x,
                      bool flip_y) const {
    const double sg = std::max(sigma, 1e-4);
    std::vector<double> p_high(tops.size());
    for (size_t k = 0; k < tops.size(); ++k) p_high[k] = 0.5 * std::erfc((solid_h - tops[k]) / (sg * std::sqrt(2.0)));
    double covered = 0;
    int cells = 0;
    const int ri = nx >= 3 ? 1 : 0, rj = ny >= 3 ? 1 : 0;
    for (int i = ri; i < nx - ri; ++i) {
      for (int j = rj; j < ny - rj; ++j) {
        if (!seen[static_cast<size_t>(i) * ny + j]) continue;
        ++cells;
        const int ai = flip_x ? nx - 1 - i : i, aj = flip_y ? ny - 1 - j : j;
        const int x0 = ai * bw / nx, x1 = std::max(x0 + 1, (ai + 1) * bw / nx);
        const int y0 = aj * bh / ny, y1 = std::max(y0 + 1, (aj + 1) * bh / ny);
        double on = 0;
        for (int y = y0; y < y1; ++y) {
          for (int x = x0; x < x1; ++x) on += p_high[level[static_cast<size_t>(y) * bw + x]];
        }
        covered += on / ((x1 - x0) * (y1 - y0));
      }
    }
    return cells > 0 ? covered / cells : 1.0;
  }

  /** The highest top in cell (i, j) of an nx x ny grid over the footprint rectangle. */
  double CellTop(int nx, int ny, int i, int j) const {
    const int x0 = i * bw / nx, x1 = std::max(x0 + 1, (i + 1) * bw / nx);
    const int y0 = j * bh / ny, y1 = std::max(y0 + 1, (j + 1) * bh / ny);
    double top = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) top = std::max(top, tops[level[static_cast<size_t>(y) * bw + x]]);
    }
    return top;
  }
};

AssetShape ShapeOf(const Asset& a) {
  AssetShape s;
  s.name = a.name;
  const Eigen::AlignedBox3d b = a.Bounds();
  const Eigen::Vector3d size = b.sizes();
  const bool x_long = size.x() >= size.y();
  s.x_long = x_long;
  s.length = std::max(size.x(), size.y());
  s.width = std::min(size.x(), size.y());
  s.height = b.max().z();  // assets stand on their frame's z = 0
  constexpr double kCell = 0.001;
  s.bw = std::max(1, static_cast<int>(std::lround(s.length / kCell)));
  s.bh = std::max(1, static_cast<int>(std::lround(s.width / kCell)));
  s.level.assign(static_cast<size_t>(s.bw) * s.bh, 0);
  for (int i = 0; i < s.bw; ++i) {
    for (int j = 0; j < s.bh; ++j) {
      const double along = (i + 0.5) * s.length / s.bw, across = (j + 0.5) * s.width / s.bh;
      const double x = b.min().x() + (x_long ? along : across);
      const double y = b.min().y() + (x_long ? across : along);
      double top = 0;
      for (const Primitive& prim : a.primitives) {
        // each primitive at its own centre height and at levels through the whole asset
        bool hit = false;
        for (int iz = -1; iz < 16 && !hit; ++iz) {
          const double z = iz < 0 ? prim.pose.xyz.z() : b.min().z() + (iz + 0.5) * size.z() / 16;
          hit = InPrimitive(prim, {x, y, z});
        }
        if (hit) top = std::max(top, PrimitiveTop(prim));
      }
      if (top <= 0) continue;
      auto it = std::find_if(s.tops.begin(), s.tops.end(), [&](double t) { return std::abs(t - top) < 1e-6; });
      if (it == s.tops.end()) it = s.tops.insert(s.tops.end(), top);
      s.level[static_cast<size_t>(j) * s.bw + i] =
          static_cast<uint8_t>(std::min<std::ptrdiff_t>(255, it - s.tops.begin()));
    }
  }
  return s;
}

/** A cell fixture as perception measures it: in the fixture frame the axis is z and z = 0 the table. */
struct FixtureModel {
  std::string label;
  uint32_t id = 0;
  Eigen::Isometry3d base_T_fix = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d fix_T_cam = Eigen::Isometry3d::Identity();
  double outer_radius = 0;  // body
  double top = 0;           // socket top (bore opening) height
  double bore_radius = 0;
  double bore_depth = 0;
  Eigen::AlignedBox3d bounds;  // of the fixture's asset, in the fixture frame (relations)
};

struct Track {
  uint32_t id = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // camera frame
  std::string category;                              // best asset, "" when none scores
  std::string color;
};

struct Plane {
  bool valid = false;
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // up, towards the camera
  double d = 0;                                  // n.x = d
  double sigma = 0;                              // robust residual of the inliers
};

/** One perceived cluster while a frame is processed. */
struct Obs {
  std::vector<int> pixels;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // visible points, camera frame
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d a1 = Eigen::Vector3d::UnitX(), a2 = Eigen::Vector3d::UnitY();  // footprint axes (camera frame)
  double lo1 = 0, lo2 = 0, length = 0, width = 0, bottom = 0, top = 0, bottom_seen = 0;
  double var_yaw = 0, var_tilt = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // of the estimated box, camera frame
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();     // position, camera frame
  double fill = 1;
  int fill_nx = 1, fill_ny = 1;             // the grid the fill was measured on
  std::vector<uint8_t> fill_seen;           // its cells that had points
  double fill_solid_h = 0, fill_sigma = 0;  // and the height a point needed, under this noise
  std::vector<float> fill_top;              // the highest point of each cell
  ColorName color;
  double visibility = 0;
  std::vector<std::pair<std::string, double>> categories;
  bool fill_measured = false;   // Describe measures the fill only where an asset could fit (MayFitAnAsset)
  bool two_colours = false;     // SplitColours found two chroma modes it could not part
  bool may_be_several = false;  // MarkSeveral
  uint32_t id = 0;

  Eigen::Matrix3d Rotation(const Eigen::Vector3d& n) const {
    Eigen::Matrix3d r;
    r.col(0) = a1;
    r.col(1) = a2;
    r.col(2) = n;
    return r;
  }
  std::string BestCategory() const {
    return !categories.empty() && categories.front().second >= 0.3 && categories.front().first != kUnknownAsset
               ? categories.front().first
               : "";
  }
};

/** Whether instances a and b (labels a + 1, b + 1) come within 3 pixels of each other in the image. */
bool Touch(const std::vector<Obs>& obs, size_t a, size_t b, const cv::Mat& labels) {
  const Obs& A = obs[a];
  const Obs& B = obs[b];
  constexpr int kTouch = 3;  // pixels
  if (A.x1 + kTouch < B.x0 || B.x1 + kTouch < A.x0 || A.y1 + kTouch < B.y0 || B.y1 + kTouch < A.y0) return false;
  const int w = labels.cols, h = labels.rows;
  const Obs& small = A.pixels.size() <= B.pixels.size() ? A : B;
  const uint16_t other = static_cast<uint16_t>(&small == &A ? b + 1 : a + 1);
  for (int px : small.pixels) {
    const int u = px % w, v = px / w;
    for (int dv = -kTouch; dv <= kTouch; ++dv) {
      for (int du = -kTouch; du <= kTouch; ++du) {
        const int uu = u + du, vv = v + dv;
        if (uu >= 0 && vv >= 0 && uu < w && vv < h && labels.at<uint16_t>(vv, uu) == other) return true;
      }
    }
  }
  return false;
}

/** The score of an instance's best asset; 0 when it is unknown. */
double BestScore(const Obs& o) {
  return o.categories.empty() || o.categories.front().first == kUnknownAsset ? 0.0 : o.categories.front().second;
}

void Remap(cv::Mat& labels, const std::vector<uint16_t>& lut) {
  for (int v = 0; v < labels.rows; ++v) {
    auto* row = labels.ptr<uint16_t>(v);
    for (int u = 0; u < labels.cols; ++u) row[u] = lut[row[u]];
  }
}

struct RankedRelation {
  groundcell::SceneRelation rel;
  int tier = 0;
  double distance = 0;
};

}  // namespace

struct Perceiver::Impl {
  FramesManifest manifest;
  PerceiverOptions options;
  Eigen::Isometry3d base_T_cam = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d cam_T_base = Eigen::Isometry3d::Identity();
  std::vector<float> rx, ry;  // (u - cx) / fx, (v - cy) / fy
  WorkspaceBounds workspace;  // the cell's
  std::vector<FixtureModel> fixtures;
  std::vector<AssetShape> shapes;
  uint32_t min_points = kRecordingMinPoints;
  std::vector<Track> tracks;
  uint32_t next_id = 1;
  // per-frame scratch, kept to avoid reallocation
  std::vector<uint8_t> keep;
  std::vector<uint8_t> on_fixture;  // 1 + index of the fixture whose body a pixel shows, else 0
  std::vector<float> gx, gy, gz;
  std::vector<int32_t> glabel;
  std::vector<int> next_free;
  std::vector<int> queue;
  mutable std::vector<Eigen::Vector3d> scratch_pts;
  mutable std::vector<int> scratch_px;

  Impl(const FramesManifest& m, const CellConfig& cell, const AssetLibrary& assets);
  Result Run(const ManifestFrame& frame, const FrameImages& images, const cv::Mat* given = nullptr);

  Eigen::Vector3d Point(int u, int v, double z) const { return {z * rx[u], z * ry[v], z}; }
  /** Whether clusters below min_points are kept for MergeFragments (a calibrated cell with assets). */
  bool fragments() const { return manifest.calibrated && !shapes.empty(); }
  uint32_t FragmentPoints() const { return std::max<uint32_t>(10, min_points / 4); }
  Plane FitPlane(const cv::Mat& depth) const;
  void Cluster(const cv::Mat& depth, std::vector<Obs>& out, cv::Mat& labels);
  void SplitLccp(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const cv::Mat& bgr,
                 double bright) const;
  double CreaseDeg(const std::vector<int>& a, const std::vector<int>& b, const std::vector<int>& border,
                   const cv::Mat& depth) const;
  void TakeSegments(const cv::Mat& given, std::vector<Obs>& out, cv::Mat& labels) const;
  void Describe(Obs& o, const cv::Mat& depth, const cv::Mat& bgr, const Plane& pl, double h_min, double bright) const;
  void GrowLow(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const Plane& pl, double h_min) const;
  void Categorise(Obs& o) const;
  bool MayFitAnAsset(const Obs& o) const;
  void MeasureFill(Obs& o, const cv::Mat& depth, const Plane& pl, double z, double f) const;
  void AlignToAsset(Obs& o) const;
  void MarkSeveral(std::vector<Obs>& obs, const cv::Mat& labels) const;
  void JoinContainers(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const cv::Mat& bgr, const Plane& pl,
                      double bright) const;
  void SplitColours(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const cv::Mat& bgr, const Plane& pl,
                    double h_min, double bright) const;
  void MergeFragments(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const cv::Mat& bgr, const Plane& pl,
                      double h_min, double bright) const;
  void AssignIds(std::vector<Obs>& obs);
  groundcell::FixtureObservation ObserveFixture(const FixtureModel& f, const cv::Mat& depth, const cv::Mat& labels,
                                                double sigma, std::vector<Obs>& obs) const;
};

Perceiver::Impl::Impl(const FramesManifest& m, const CellConfig& cell, const AssetLibrary& assets) : manifest(m) {
  if (m.width <= 0 || m.height <= 0 || !(m.fx > 0) || !(m.fy > 0)) {
    throw Error(m.file + ": the manifest's intrinsics are incomplete (width, height, fx, fy)");
  }
  rx.resize(m.width);
  ry.resize(m.height);
  for (int u = 0; u < m.width; ++u) rx[u] = static_cast<float>((u - m.cx) / m.fx);
  for (int v = 0; v < m.height; ++v) ry[v] = static_cast<float>((v - m.cy) / m.fy);
  ToLab(cv::Vec3b(128, 128, 128));  // OpenCV builds its Lab tables on first use (~0.1 s): not in a frame's time
  for (const Asset& a : assets.assets) {
    if (!a.fixture && !a.primitives.empty()) shapes.push_back(ShapeOf(a));
  }
  workspace = cell.workspace;
  if (!m.calibrated) return;
  const CameraConfig* cam = cell.Camera(m.camera);
  if (cam == nullptr) {
    throw Error(m.file + ": calibrated recording names camera '" + m.camera + "', which cell " + cell.file +
                " does not have");
  }
  base_T_cam = cam->pose.Isometry();
  cam_T_base = base_T_cam.inverse();
  for (size_t k = 0; k < cell.fixtures.size(); ++k) {
    const FixtureConfig& fc = cell.fixtures[k];
    FixtureModel f;
    f.label = fc.label;
    f.id = kFixtureIdBase + 1 + static_cast<uint32_t>(k);
    f.base_T_fix = fc.pose.Isometry();
    f.fix_T_cam = f.base_T_fix.inverse() * base_T_cam;
    f.bore_radius = 0.5 * fc.bore_diameter_m;
    f.bore_depth = fc.bore_depth_m;
    const Asset* a = assets.Find(fc.asset);
    if (a != nullptr && !a->primitives.empty()) {
      f.bounds = a->Bounds();
      f.outer_radius = 0.5 * std::max(f.bounds.sizes().x(), f.bounds.sizes().y());
      f.top = f.bounds.max().z();
    } else {
      f.top = fc.bore_depth_m;
      f.outer_radius = f.bore_radius + 0.01;
      f.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-f.outer_radius, -f.outer_radius, 0),
                                     Eigen::Vector3d(f.outer_radius, f.outer_radius, f.top));
    }
    fixtures.push_back(f);
  }
  // The smallest asset seen from the camera at the far edge of the workspace sets the minimum
  // cluster size: about 0.3 of its projected area in pixels, never more than the 500 points of
  // an uncalibrated recording.
  const Eigen::Vector3d c = base_T_cam.translation();
  double far = 0;
  for (double x : {cell.workspace.x_min, cell.workspace.x_max}) {
    for (double y : {cell.workspace.y_min, cell.workspace.y_max})
      far = std::max(far, (Eigen::Vector3d(x, y, 0) - c).norm());
  }
  far = std::max(far, 0.1);
  const double sin_e = std::clamp(std::abs(c.z()) / far, 0.1, 1.0);
  const double cos_e = std::sqrt(1 - sin_e * sin_e);
  const double px_per_m2 = (m.fx / far) * (m.fy / far);
  double smallest = 1e9;
  for (const AssetShape& s : shapes) {
    smallest = std::min(
        smallest,
        (s.length * s.width * s.ExpectedFill(8, 8, 0.0, 1e-4, std::vector<uint8_t>(64, 1), false, false) * sin_e +
         s.length * s.height * cos_e) *
            px_per_m2);
  }
  if (smallest < 1e9) min_points = static_cast<uint32_t>(std::clamp(0.3 * smallest, 30.0, 500.0));
}

Plane Perceiver::Impl::FitPlane(const cv::Mat& depth) const {
  pcl::PointCloud<pcl::PointXYZ>::Ptr all(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZ>::Ptr near(new pcl::PointCloud<pcl::PointXYZ>);
  all->reserve(static_cast<size_t>(depth.rows / kPlaneStep + 1) * (depth.cols / kPlaneStep + 1));
  const WorkspaceBounds& ws = workspace;
  auto near_floor = [&](const Eigen::Vector3d& p) {  // within kTableSearchM of the workspace floor
    const Eigen::Vector3d b = base_T_cam * p;
    return b.x() >= ws.x_min - kTableSearchM && b.x() <= ws.x_max + kTableSearchM && b.y() >= ws.y_min - kTableSearchM &&
           b.y() <= ws.y_max + kTableSearchM && std::abs(b.z() - ws.z_min) <= kTableSearchM;
  };
  for (int v = kPlaneStep / 2; v < depth.rows; v += kPlaneStep) {
    const auto* row = depth.ptr<uint16_t>(v);
    for (int u = kPlaneStep / 2; u < depth.cols; u += kPlaneStep) {
      if (row[u] == 0) continue;
      const float z = row[u] * 0.001f;
      const pcl::PointXYZ p(z * rx[u], z * ry[v], z);
      all->push_back(p);
      if (manifest.calibrated && near_floor(Eigen::Vector3d(p.x, p.y, p.z))) near->push_back(p);
    }
  }
  Plane pl;
  if (all->size() < 100) return pl;
  pcl::ModelCoefficients coef;
  pcl::PointIndices inliers;
  // A calibrated cell knows where "up" is: the plane must face it within 15 degrees; and where the
  // table is: a plane whose inliers lie mostly away from the workspace floor (the room's floor,
  // when it fills more of the view than the table) is sought again among the points near it.
  // Without calibration, or when that fails too, any plane of the whole view.
  pcl::PointCloud<pcl::PointXYZ>::Ptr fitted;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const bool prior = manifest.calibrated && attempt < 2;
    const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = attempt == 1 ? near : all;
    if (cloud->size() < 100) continue;
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(prior ? pcl::SACMODEL_PERPENDICULAR_PLANE : pcl::SACMODEL_PLANE);
    if (prior) {
      seg.setAxis((cam_T_base.linear() * Eigen::Vector3d::UnitZ()).cast<float>());
      seg.setEpsAngle(15.0 * kPi / 180.0);
    }
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(kPlaneThresholdM);
    seg.setMaxIterations(500);
    seg.setInputCloud(cloud);
    seg.segment(inliers, coef);
    if (inliers.indices.size() < 50 || coef.values.size() != 4) {
      if (!manifest.calibrated) return pl;
      continue;
    }
    if (manifest.calibrated && attempt == 0) {
      size_t on_floor = 0;
      for (int i : inliers.indices) {
        const auto& p = (*cloud)[i];
        on_floor += near_floor(Eigen::Vector3d(p.x, p.y, p.z)) ? 1 : 0;
      }
      if (2 * on_floor < inliers.indices.size()) continue;
    }
    fitted = cloud;
    break;
  }
  if (fitted == nullptr) return pl;
  Eigen::Vector3d n(coef.values[0], coef.values[1], coef.values[2]);
  double e = coef.values[3];
  const double norm = n.norm();
  if (!(norm > 0)) return pl;
  n /= norm;
  e /= norm;
  if (e < 0) {  // the camera (origin) is on the side the normal points to
    n = -n;
    e = -e;
  }
  pl.valid = true;
  pl.n = n;
  pl.d = -e;
  std::vector<float> res;
  res.reserve(inliers.indices.size());
  for (int i : inliers.indices) {
    const auto& p = (*fitted)[i];
    res.push_back(static_cast<float>(n.dot(Eigen::Vector3d(p.x, p.y, p.z)) - pl.d));
  }
  const double med = Quantile(res, 0.5);
  for (float& r : res) r = static_cast<float>(std::abs(r - med));
  pl.sigma = 1.4826 * Quantile(res, 0.5);
  return pl;
}

void Perceiver::Impl::Cluster(const cv::Mat& depth, std::vector<Obs>& out, cv::Mat& labels) {
  const int w = depth.cols, h = depth.rows;
  constexpr int s = kGridStep;
  const int gw = (w + s - 1) / s, gh = (h + s - 1) / s;
  gx.assign(static_cast<size_t>(gw) * gh, 0.f);
  gy.assign(gx.size(), 0.f);
  gz.assign(gx.size(), 0.f);  // 0: no kept point
  glabel.assign(gx.size(), -1);
  for (int gi = 0; gi < gh; ++gi) {
    const int v = gi * s;
    const auto* row = depth.ptr<uint16_t>(v);
    for (int gj = 0; gj < gw; ++gj) {
      const int u = gj * s;
      if (!keep[static_cast<size_t>(v) * w + u]) continue;
      const float z = row[u] * 0.001f;
      const size_t g = static_cast<size_t>(gi) * gw + gj;
      gx[g] = z * rx[u];
      gy[g] = z * ry[v];
      gz[g] = z;
    }
  }
  // Exact Euclidean clustering of the grid points: every point within the tolerance of p projects
  // inside a window of 1.2 f tol / (z - tol) pixels around p, so the window search misses none.
  const float tol2 = static_cast<float>(kClusterToleranceM * kClusterToleranceM);
  const double f = std::max(manifest.fx, manifest.fy);
  // Unlabelled points are found through a "next unlabelled index" table with path halving, so a
  // window scan skips the points already taken instead of testing them again.
  const int total = static_cast<int>(gz.size());
  next_free.resize(gz.size() + 1);
  for (int g = 0; g < total; ++g) next_free[g] = gz[g] != 0.f ? g : g + 1;
  next_free[total] = total;
  auto find = [&](int i) {
    while (next_free[i] != i) {
      next_free[i] = next_free[next_free[i]];
      i = next_free[i];
    }
    return i;
  };
  std::vector<int> sizes;
  for (int seed = find(0); seed < total; seed = find(seed)) {
    const int label = static_cast<int>(sizes.size());
    glabel[seed] = label;
    next_free[seed] = seed + 1;
    queue.clear();
    queue.push_back(seed);
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const int g = queue[qi];
      const int gi = g / gw, gj = g % gw;
      const float px = gx[g], py = gy[g], pz = gz[g];
      const double zr = std::max(static_cast<double>(pz) - kClusterToleranceM, 0.05);
      const int r = std::clamp(static_cast<int>(std::ceil(1.2 * f * kClusterToleranceM / (zr * s))), 1, 24);
      const int i0 = std::max(0, gi - r), i1 = std::min(gh - 1, gi + r);
      const int j0 = std::max(0, gj - r), j1 = std::min(gw - 1, gj + r);
      for (int i = i0; i <= i1; ++i) {
        const int last = i * gw + j1;
        for (int q = find(i * gw + j0); q <= last; q = find(q + 1)) {
          const float dx = gx[q] - px, dy = gy[q] - py, dz = gz[q] - pz;
          if (dx * dx + dy * dy + dz * dz > tol2) continue;
          glabel[q] = label;
          next_free[q] = q + 1;
          queue.push_back(q);
        }
      }
    }
    sizes.push_back(static_cast<int>(queue.size()));
  }
  // Clusters far too small at grid resolution never reach min_points (or, where fragments may be
  // merged, the fragment size) at full resolution.
  const uint32_t smallest = fragments() ? FragmentPoints() : min_points;
  const int grid_min = std::max(1, static_cast<int>(smallest / (s * s) / 2));
  std::vector<int> index(sizes.size(), -1);
  int kept = 0;
  for (size_t c = 0; c < sizes.size(); ++c) {
    if (sizes[c] >= grid_min) index[c] = kept++;
  }
  // Every kept pixel joins the cluster of its nearest grid point within the tolerance.
  std::vector<std::vector<int>> pixels(kept);
  labels = cv::Mat::zeros(h, w, CV_16UC1);
  for (int v = 0; v < h; ++v) {
    const auto* row = depth.ptr<uint16_t>(v);
    auto* lab = labels.ptr<uint16_t>(v);
    const uint8_t* k = &keep[static_cast<size_t>(v) * w];
    const int gi0 = v / s;
    for (int u = 0; u < w; ++u) {
      if (!k[u]) continue;
      const int gj0 = u / s;
      int best = -1;
      if (v % s == 0 && u % s == 0) {
        const int l = glabel[static_cast<size_t>(gi0) * gw + gj0];
        best = l >= 0 ? index[l] : -1;
      } else {
        const float z = row[u] * 0.001f, x = z * rx[u], y = z * ry[v];
        float best_d = tol2;
        // the four grid points around the pixel, then the ring around those
        for (int ring = 0; ring < 2 && best < 0; ++ring) {
          for (int i = std::max(0, gi0 - ring); i <= std::min(gh - 1, gi0 + 1 + ring); ++i) {
            for (int j = std::max(0, gj0 - ring); j <= std::min(gw - 1, gj0 + 1 + ring); ++j) {
              const size_t q = static_cast<size_t>(i) * gw + j;
              if (glabel[q] < 0 || index[glabel[q]] < 0) continue;
              const float dx = gx[q] - x, dy = gy[q] - y, dz = gz[q] - z;
              const float d2 = dx * dx + dy * dy + dz * dz;
              if (d2 <= best_d) {
                best_d = d2;
                best = index[glabel[q]];
              }
            }
          }
        }
      }
      if (best < 0) continue;
      lab[u] = static_cast<uint16_t>(best + 1);
      pixels[best].push_back(v * w + u);
    }
  }
  // min_points counts full-resolution points; the 32 largest clusters become instances, smaller
  // ones are kept as fragments only where MergeFragments may join them to an object.
  std::vector<int> order, small;
  for (int c = 0; c < kept; ++c) {
    if (pixels[c].size() >= min_points) {
      order.push_back(c);
    } else if (fragments() && pixels[c].size() >= smallest) {
      small.push_back(c);
    }
  }
  auto larger = [&](int a, int b) { return pixels[a].size() > pixels[b].size(); };
  std::stable_sort(order.begin(), order.end(), larger);
  std::stable_sort(small.begin(), small.end(), larger);
  if (order.size() > kMaxInstances) order.resize(kMaxInstances);
  if (small.size() > kMaxInstances) small.resize(kMaxInstances);
  order.insert(order.end(), small.begin(), small.end());
  std::vector<uint16_t> remap(kept + 1, 0);
  out.clear();
  for (int c : order) {
    Obs o;
    o.pixels = std::move(pixels[c]);
    out.push_back(std::move(o));
    remap[c + 1] = static_cast<uint16_t>(out.size());
  }
  Remap(labels, remap);
}

/**
 * The angle between the planes that fit two pieces near where they touch (their points within
 * kCreaseReachM of a border point; the median over up to 8 border points): about 90 deg where a
 * box stands on another, a few degrees where noise or a smooth bend made LCCP cut one surface.
 */
double Perceiver::Impl::CreaseDeg(const std::vector<int>& a, const std::vector<int>& b, const std::vector<int>& border,
                                  const cv::Mat& depth) const {
  const int w = depth.cols;
  auto point = [&](int px) { return Point(px % w, px / w, depth.at<uint16_t>(px / w, px % w) * 0.001); };
  // the normal of the plane through a piece's points within reach of c (false: too few of them)
  auto normal = [&](const std::vector<int>& piece, const Eigen::Vector3d& c, Eigen::Vector3d& n) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
    int count = 0;
    for (size_t i = 0; i < piece.size(); ++i) {
      const Eigen::Vector3d p = point(piece[i]);
      if ((p - c).squaredNorm() > kCreaseReachM * kCreaseReachM) continue;
      sum += p;
      sq += p * p.transpose();
      ++count;
    }
    if (count < 10) return false;
    const Eigen::Vector3d m = sum / count;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sq / count - m * m.transpose());
    n = eig.eigenvectors().col(0);
    return true;
  };
  // at up to 8 places along the border; the median angle
  std::vector<double> angles;
  const size_t step = std::max<size_t>(1, border.size() / 8);
  for (size_t i = step / 2; i < border.size(); i += step) {
    const Eigen::Vector3d c = point(border[i]);
    Eigen::Vector3d na, nb;
    if (!normal(a, c, na) || !normal(b, c, nb)) continue;
    angles.push_back(std::acos(std::min(1.0, std::abs(na.dot(nb)))) * 180.0 / kPi);
  }
  if (angles.empty()) return 90;  // no plane to compare: not a reason to join what LCCP cut
  std::nth_element(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2), angles.end());
  return angles[angles.size() / 2];
}

/**
 * An open container seen from above and in front comes out of the Euclidean stage as its front
 * wall and its inside: the rim gives no depth, so they are more than the clustering tolerance
 * apart. The front wall's footprint on the table is a thin arc (90 % of its points within 0.12
 * radii of the circle fitted to them, the circle 3-60 cm across);
 * a segment whose footprint lies inside that circle (90 % of its points within 1.1 radii) and
 * whose chroma is close (a*b* within 1.5 x kSameColourDeltaE: the inside is lit differently)
 * and whose median height is below the wall's top (not an object standing on a can) is its inside. After LCCP, which would otherwise cut the two apart again. A can's
 * footprint fills its circle, not an arc, and what stands behind it lies outside the circle.
 */
void Perceiver::Impl::JoinContainers(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth,
                                     const cv::Mat& bgr, const Plane& pl, double bright) const {
  if (obs.size() < 2) return;
  const int w = depth.cols;
  const Eigen::Vector3d e1 = pl.n.unitOrthogonal(), e2 = pl.n.cross(e1);
  struct Piece {
    std::vector<Eigen::Vector2d> foot;
    std::vector<cv::Vec3b> sample;
    std::vector<float> height;  // above the plane
    cv::Rect box;
    std::optional<Lab> colour;  // when first needed
    double top = 0, middle = 0;  // 90th and 50th percentile of height
    bool arc = false;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0;
  };
  std::vector<Piece> pieces(obs.size());
  for (size_t k = 0; k < obs.size(); ++k) {
    Piece& pc = pieces[k];
    const std::vector<int>& px = obs[k].pixels;
    std::vector<cv::Point> image;
    const size_t step = std::max<size_t>(1, px.size() / 2000);
    for (size_t i = 0; i < px.size(); i += step) {
      const int u = px[i] % w, v = px[i] / w;
      const Eigen::Vector3d p = Point(u, v, depth.at<uint16_t>(v, u) * 0.001);
      pc.foot.emplace_back(p.dot(e1), p.dot(e2));
      pc.height.push_back(static_cast<float>(pl.n.dot(p) - pl.d));
      pc.sample.push_back(bgr.at<cv::Vec3b>(v, u));
      image.emplace_back(u, v);
    }
    pc.box = cv::boundingRect(image);
    if (pc.height.empty()) continue;
    std::vector<float> h = pc.height;
    pc.top = Quantile(h, 0.9);
    pc.middle = Quantile(h, 0.5);
    if (pc.foot.size() < 20) continue;
    // circle through the footprint (algebraic fit: x^2 + y^2 + D x + E y + F = 0)
    Eigen::MatrixXd a(pc.foot.size(), 3);
    Eigen::VectorXd b(pc.foot.size());
    for (size_t i = 0; i < pc.foot.size(); ++i) {
      a.row(static_cast<Eigen::Index>(i)) << pc.foot[i].x(), pc.foot[i].y(), 1.0;
      b(static_cast<Eigen::Index>(i)) = -pc.foot[i].squaredNorm();
    }
    const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
    pc.centre = Eigen::Vector2d(-def(0) / 2, -def(1) / 2);
    const double r2 = pc.centre.squaredNorm() - def(2);
    if (!(r2 > 0)) continue;
    pc.radius = std::sqrt(r2);
    std::vector<float> off;
    for (const Eigen::Vector2d& f : pc.foot) off.push_back(static_cast<float>(std::abs((f - pc.centre).norm() - pc.radius)));
    pc.arc = pc.radius >= 0.015 && pc.radius <= 0.30 && Quantile(off, 0.9) <= 0.12 * pc.radius;
  }
  auto colour = [&](Piece& pc) -> const Lab& {
    if (!pc.colour) pc.colour = NameColor(pc.sample, bright).lab;
    return *pc.colour;
  };
  std::vector<size_t> root(obs.size());
  for (size_t k = 0; k < root.size(); ++k) root[k] = k;
  const auto find = [&](size_t k) {
    while (root[k] != k) k = root[k] = root[root[k]];
    return k;
  };
  constexpr int kTouch = 3;  // pixels
  bool any = false;
  for (size_t a = 0; a < obs.size(); ++a) {
    Piece& wall = pieces[a];
    if (!wall.arc) continue;
    for (size_t b = 0; b < obs.size(); ++b) {
      if (b == a || find(a) == find(b)) continue;
      Piece& inside = pieces[b];
      const cv::Rect grown(wall.box.x - kTouch, wall.box.y - kTouch, wall.box.width + 2 * kTouch,
                           wall.box.height + 2 * kTouch);
      if ((grown & inside.box).area() == 0) continue;
      if (inside.middle >= wall.top) continue;  // a container's inside lies below its rim, not on top of it
      size_t in = 0;
      for (const Eigen::Vector2d& f : inside.foot) in += (f - wall.centre).norm() <= 1.1 * wall.radius ? 1 : 0;
      if (inside.foot.empty() || in < 0.9 * static_cast<double>(inside.foot.size())) continue;
      const Lab& cw = colour(wall);
      const Lab& ci = colour(inside);
      if (std::hypot(cw.a - ci.a, cw.b - ci.b) >= 1.5 * kSameColourDeltaE) continue;
      root[find(b)] = find(a);
      any = true;
    }
  }
  if (!any) return;
  std::vector<Obs> out;
  std::map<size_t, size_t> slot;
  for (size_t k = 0; k < obs.size(); ++k) {
    auto it = slot.find(find(k));
    if (it == slot.end()) {
      it = slot.emplace(find(k), out.size()).first;
      out.emplace_back();
    }
    auto& px = out[it->second].pixels;
    px.insert(px.end(), obs[k].pixels.begin(), obs[k].pixels.end());
  }
  labels.setTo(0);
  for (size_t k = 0; k < out.size(); ++k) {
    for (int px : out[k].pixels) labels.at<uint16_t>(px / w, px % w) = static_cast<uint16_t>(k + 1);
  }
  obs = std::move(out);
}

/** Each cluster split into LCCP's locally convex segments; pieces under min_points stay with the largest. */
void Perceiver::Impl::SplitLccp(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const cv::Mat& bgr,
                                double bright) const {
  const int w = depth.cols;
  std::vector<Obs> out;
  for (Obs& o : obs) {
    // a cluster over kLccpMaxPoints goes in every stride-th pixel (row-major: the pixels between take
    // the label of a sample next to them in their row, or none), which keeps a frame's time within
    // budget and changes nothing on smaller clusters
    const size_t stride = (o.pixels.size() + kLccpMaxPoints - 1) / kLccpMaxPoints;
    std::vector<Eigen::Vector3f> pts;
    std::vector<cv::Vec3b> col;
    pts.reserve(o.pixels.size() / stride + 1);
    col.reserve(pts.capacity());
    for (size_t i = 0; i < o.pixels.size(); i += stride) {
      const int u = o.pixels[i] % w, v = o.pixels[i] / w;
      pts.push_back(Point(u, v, depth.at<uint16_t>(v, u) * 0.001).cast<float>());
      col.push_back(bgr.at<cv::Vec3b>(v, u));
    }
    const std::vector<uint32_t> lab = LccpLabels(pts, col);
    std::map<uint32_t, std::vector<int>> parts;
    for (size_t i = 0; i < o.pixels.size(); ++i) {
      // the sample before it, else the one after it, in its row and within stride pixels; else none
      uint32_t l = 0;
      for (const size_t j : {i - i % stride, i - i % stride + stride}) {
        if (j < o.pixels.size() && o.pixels[j] / w == o.pixels[i] / w &&
            std::abs(o.pixels[j] - o.pixels[i]) <= static_cast<int>(stride)) {
          l = lab[j / stride];
          break;
        }
      }
      parts[l].push_back(o.pixels[i]);
    }
    auto largest = parts.end();
    for (auto it = parts.begin(); it != parts.end(); ++it) {
      if (it->first != 0 && (largest == parts.end() || it->second.size() > largest->second.size())) largest = it;
    }
    if (largest == parts.end()) {
      out.push_back(std::move(o));
      continue;
    }
    // the pieces big enough to be objects; LCCP also cuts the smooth inside of a bowl or an open
    // container from its wall, so touching pieces of one colour join again (differently coloured
    // objects stacked or leaning stay apart; same-coloured ones are left to the may-hold-several check)
    std::vector<std::vector<int>> pieces;
    std::vector<int> rest;
    for (auto& [label, px] : parts) {
      if (label == 0 || (px.size() < min_points && label != largest->first)) {
        rest.insert(rest.end(), px.begin(), px.end());
      } else {
        pieces.push_back(std::move(px));
      }
    }
    std::vector<Lab> colour(pieces.size());
    for (size_t k = 0; k < pieces.size(); ++k) {
      std::vector<cv::Vec3b> sample;
      const size_t step = std::max<size_t>(1, pieces[k].size() / 2000);
      for (size_t i = 0; i < pieces[k].size(); i += step) {
        sample.push_back(bgr.at<cv::Vec3b>(pieces[k][i] / w, pieces[k][i] % w));
      }
      colour[k] = NameColor(sample, bright).lab;
    }
    std::vector<size_t> root(pieces.size());
    for (size_t k = 0; k < root.size(); ++k) root[k] = k;
    const auto find = [&](size_t k) {
      while (root[k] != k) k = root[k] = root[root[k]];
      return k;
    };
    cv::Mat owner(depth.size(), CV_16UC1, cv::Scalar(0));
    for (size_t k = 0; k < pieces.size(); ++k) {
      for (int px : pieces[k]) owner.at<uint16_t>(px / w, px % w) = static_cast<uint16_t>(k + 1);
    }
    // the pixels where two pieces touch, per pair
    std::map<std::pair<size_t, size_t>, std::vector<int>> border;
    for (size_t k = 0; k < pieces.size(); ++k) {
      for (int px : pieces[k]) {
        const int u = px % w, v = px / w;
        for (const auto& [du, dv] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{2, 0}, std::pair{0, 2}}) {
          if (u + du >= w || v + dv >= depth.rows) continue;
          const uint16_t other = owner.at<uint16_t>(v + dv, u + du);
          if (other == 0 || other == k + 1) continue;
          border[{std::min<size_t>(k, other - 1), std::max<size_t>(k, other - 1)}].push_back(px);
        }
      }
    }
    // two touching pieces stay apart when they meet in a sharp crease (one object standing on or
    // against another), or in a real crease and differ in colour (a cap on a bottle)
    for (const auto& [pair, where] : border) {
      const auto [a, b] = pair;
      const Lab& ca = colour[a];
      const Lab& cb = colour[b];
      // chroma only: the inside of a mug is darker than its outside, not of another colour
      const double de = std::hypot(ca.a - cb.a, ca.b - cb.b);
      const double crease = CreaseDeg(pieces[a], pieces[b], where, depth);
      if (crease >= kStrongCreaseDeg || (de >= kSameColourDeltaE && crease >= kCreaseDeg)) continue;
      root[find(b)] = find(a);
    }
    std::map<size_t, Obs> joined;
    for (size_t k = 0; k < pieces.size(); ++k) {
      auto& px = joined[find(k)].pixels;
      px.insert(px.end(), pieces[k].begin(), pieces[k].end());
    }
    Obs* biggest = nullptr;
    for (auto& [k, o2] : joined) {
      if (biggest == nullptr || o2.pixels.size() > biggest->pixels.size()) biggest = &o2;
    }
    biggest->pixels.insert(biggest->pixels.end(), rest.begin(), rest.end());
    for (auto& [k, o2] : joined) out.push_back(std::move(o2));
  }
  if (out.size() > kMaxInstances) {
    std::stable_sort(out.begin(), out.end(), [](const Obs& a, const Obs& b) { return a.pixels.size() > b.pixels.size(); });
    out.resize(kMaxInstances);
  }
  labels.setTo(0);
  for (size_t k = 0; k < out.size(); ++k) {
    for (int px : out[k].pixels) labels.at<uint16_t>(px / w, px % w) = static_cast<uint16_t>(k + 1);
  }
  obs = std::move(out);
}

/** Instances from a given segmentation: each object number's pixels that pass the height cut. */
void Perceiver::Impl::TakeSegments(const cv::Mat& given, std::vector<Obs>& out, cv::Mat& labels) const {
  if (given.type() != CV_32SC1 || given.cols != manifest.width || given.rows != manifest.height) {
    throw Error(manifest.recording + ": a given segmentation must be CV_32SC1 " + std::to_string(manifest.width) +
                " x " + std::to_string(manifest.height));
  }
  constexpr size_t kMinPixels = 20;
  std::map<int32_t, std::vector<int>> pixels;
  const int w = given.cols;
  for (int v = 0; v < given.rows; ++v) {
    const auto* g = given.ptr<int32_t>(v);
    for (int u = 0; u < w; ++u) {
      const size_t idx = static_cast<size_t>(v) * w + u;
      if (g[u] > 0 && keep[idx]) pixels[g[u]].push_back(static_cast<int>(idx));
    }
  }
  labels = cv::Mat::zeros(given.size(), CV_16UC1);
  out.clear();
  for (auto& [object, px] : pixels) {
    if (px.size() < kMinPixels || out.size() >= kMaxInstances) continue;
    for (int idx : px) labels.at<uint16_t>(idx / w, idx % w) = static_cast<uint16_t>(out.size() + 1);
    Obs o;
    o.pixels = std::move(px);
    out.push_back(std::move(o));
  }
}

void Perceiver::Impl::Describe(Obs& o, const cv::Mat& depth, const cv::Mat& bgr, const Plane& pl, double h_min,
                               double bright) const {
  const int w = depth.cols;
  const Eigen::Vector3d& n = pl.n;
  // in-plane basis: e1 along the base x axis (calibrated) or the camera's x axis, e2 = n x e1
  const Eigen::Vector3d ref =
      manifest.calibrated ? Eigen::Vector3d(cam_T_base.linear() * Eigen::Vector3d::UnitX()) : Eigen::Vector3d::UnitX();
  Eigen::Vector3d e1 = ref - ref.dot(n) * n;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitZ() - n.z() * n;
  e1.normalize();
  const Eigen::Vector3d e2 = n.cross(e1);

  o.x0 = w;
  o.y0 = depth.rows;
  o.x1 = o.y1 = 0;
  const size_t count = o.pixels.size();
  // Shape, spread and colour of a large cluster come from a regular sub-grid of its pixels
  // (every k-th pixel of every k-th row, at least ~kStatsPoints of them); counts, box and centroid
  // from all of them.
  const int k = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(count) / kStatsPoints)));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d>& pts = scratch_pts;
  std::vector<int>& sample = scratch_px;
  pts.clear();
  sample.clear();
  for (size_t i = 0; i < count; ++i) {
    const int u = o.pixels[i] % w, v = o.pixels[i] / w;
    o.x0 = std::min(o.x0, u);
    o.x1 = std::max(o.x1, u + 1);
    o.y0 = std::min(o.y0, v);
    o.y1 = std::max(o.y1, v + 1);
    const Eigen::Vector3d p = Point(u, v, depth.at<uint16_t>(v, u) * 0.001);
    sum += p;
    if (u % k == 0 && v % k == 0) {
      pts.push_back(p);
      sample.push_back(o.pixels[i]);
    }
  }
  o.mean = sum / static_cast<double>(count);
  const size_t ns = pts.size();
  o.scatter.setZero();
  for (const auto& p : pts) {
    const Eigen::Vector3d q = p - o.mean;
    o.scatter += q * q.transpose();
  }
  o.scatter *= static_cast<double>(count) / static_cast<double>(ns);  // as if over every point
  const double z = o.mean.z();
  const double f = std::max(manifest.fx, manifest.fy);
  // The footprint: the points dropped onto the plane, rasterised (so dense side faces weigh no
  // more than the top), isolated cells removed; its axes are those of the minimum-area rectangle
  // around it, the principal axes of a box's footprint even when it is square.
  std::vector<float> fs(ns), ft(ns);
  float smin = 1e9f, smax = -1e9f, tmin = 1e9f, tmax = -1e9f;
  for (size_t i = 0; i < ns; ++i) {
    fs[i] = static_cast<float>(pts[i].dot(e1));
    ft[i] = static_cast<float>(pts[i].dot(e2));
    smin = std::min(smin, fs[i]);
    smax = std::max(smax, fs[i]);
    tmin = std::min(tmin, ft[i]);
    tmax = std::max(tmax, ft[i]);
  }
  const double fcell = std::max({0.002, 1.5 * k * z / f, (smax - smin) / 400.0, (tmax - tmin) / 400.0});
  const int fw = static_cast<int>((smax - smin) / fcell) + 1, fh = static_cast<int>((tmax - tmin) / fcell) + 1;
  std::vector<uint8_t> occ(static_cast<size_t>(fw) * fh, 0);
  for (size_t i = 0; i < ns; ++i) {
    occ[static_cast<size_t>((ft[i] - tmin) / fcell) * fw + static_cast<size_t>((fs[i] - smin) / fcell)] = 1;
  }
  std::vector<cv::Point2f> cells;
  for (int j = 0; j < fh; ++j) {
    for (int i = 0; i < fw; ++i) {
      if (!occ[static_cast<size_t>(j) * fw + i]) continue;
      bool neighbour = false;
      for (int dj = -1; dj <= 1 && !neighbour; ++dj) {
        for (int di = -1; di <= 1 && !neighbour; ++di) {
          const int ii = i + di, jj = j + dj;
          neighbour = (di != 0 || dj != 0) && ii >= 0 && jj >= 0 && ii < fw && jj < fh &&
                      occ[static_cast<size_t>(jj) * fw + ii];
        }
      }
      if (neighbour) cells.emplace_back(static_cast<float>(i), static_cast<float>(j));
    }
  }
  Eigen::Vector2d axis(1, 0);
  double rectangularity = 0;  // hull area / rectangle area: 1 for a box, pi/4 for a cylinder
  if (cells.size() >= 3) {
    const cv::RotatedRect rr = cv::minAreaRect(cells);
    cv::Point2f c4[4];
    rr.points(c4);
    const cv::Point2f ea = c4[1] - c4[0], eb = c4[2] - c4[1];
    const cv::Point2f el = ea.dot(ea) >= eb.dot(eb) ? ea : eb;
    if (el.dot(el) > 0) axis = Eigen::Vector2d(el.x, el.y).normalized();
    std::vector<cv::Point2f> hull;
    cv::convexHull(cells, hull);
    const double ra = static_cast<double>(rr.size.width) * rr.size.height;
    rectangularity = ra > 0 ? std::min(1.0, cv::contourArea(hull) / ra) : 0.0;
  }
  if (axis.x() < -1e-9 || (std::abs(axis.x()) <= 1e-9 && axis.y() < 0)) axis = -axis;
  o.a1 = axis.x() * e1 + axis.y() * e2;
  o.a2 = n.cross(o.a1);
  std::vector<float> p1(ns), p2(ns), hh(ns);
  for (size_t i = 0; i < ns; ++i) {
    p1[i] = static_cast<float>(pts[i].dot(o.a1));
    p2[i] = static_cast<float>(pts[i].dot(o.a2));
    hh[i] = static_cast<float>(n.dot(pts[i]) - pl.d);
  }
  // robust extents: 1st to 99th percentile along each axis
  double lo1 = Quantile(p1, 0.01), hi1 = Quantile(p1, 0.99);
  double lo2 = Quantile(p2, 0.01), hi2 = Quantile(p2, 0.99);
  o.top = Quantile(hh, 0.99);
  o.bottom_seen = Quantile(hh, 0.01);
  // resting on the plane unless its lowest visible point is clearly above the cut
  o.bottom = o.bottom_seen <= h_min + 0.01 ? 0.0 : o.bottom_seen;
  if (hi2 - lo2 > hi1 - lo1) {  // keep x along the longer side: rotate the axes by +90 degrees
    const Eigen::Vector3d a1 = o.a1;
    o.a1 = o.a2;
    o.a2 = -a1;
    const double l = lo1, h = hi1;
    lo1 = lo2;
    hi1 = hi2;
    lo2 = -h;
    hi2 = -l;
  }
  if (o.a1.dot(e1) < -1e-9 || (std::abs(o.a1.dot(e1)) <= 1e-9 && o.a1.dot(e2) < 0)) {  // yaw in (-90, 90]
    o.a1 = -o.a1;
    o.a2 = -o.a2;
    std::swap(lo1, hi1);
    std::swap(lo2, hi2);
    lo1 = -lo1;
    hi1 = -hi1;
    lo2 = -lo2;
    hi2 = -hi2;
  }
  o.lo1 = lo1;
  o.lo2 = lo2;
  o.length = std::max(hi1 - lo1, 1e-3);
  o.width = std::max(hi2 - lo2, 1e-3);
  o.centre = 0.5 * (lo1 + hi1) * o.a1 + 0.5 * (lo2 + hi2) * o.a2 + (pl.d + 0.5 * (o.bottom + o.top)) * n;

  // uncertainty: averaging noise, the depth noise at that range (a bias along the ray, not
  // averaged away), the extent quantisation and the unseen far side along the viewing direction
  const double sd = DepthSigma(z);
  const Eigen::Vector3d ray = o.centre.normalized();
  Eigen::Vector3d hv = ray - ray.dot(n) * n;
  hv = hv.norm() > 1e-6 ? hv.normalized() : e1;
  const double sext = 2.0 * z / f;
  const double shidden = 0.1 * std::max(o.length, o.width);
  o.cov = o.scatter / (static_cast<double>(count) * static_cast<double>(count)) + sd * sd * ray * ray.transpose() +
          0.5 * sext * sext * (o.a1 * o.a1.transpose() + o.a2 * o.a2.transpose()) +
          shidden * shidden * hv * hv.transpose();
  // yaw: an edge of the footprint fixes it to about a cell over its length; a round footprint
  // (rectangularity near pi/4) does not fix it at all (uniform over 180 degrees)
  const double edge = std::atan2(2.0 * fcell, std::max(o.length, 0.01));
  const double round = std::clamp((1.0 - rectangularity) / (1.0 - kPi / 4), 0.0, 1.0);
  o.var_yaw = (1 - round) * edge * edge + round * kPi * kPi / 12;
  const double tilt = sd / std::max(0.01, std::min(o.length, o.width));
  o.var_tilt = tilt * tilt;

  // the fill, where an asset could fit at all
  o.fill_measured = MayFitAnAsset(o);
  if (o.fill_measured) {
    MeasureFill(o, depth, pl, z, f);
  } else {  // no asset could score: the fill would change nothing (a laptop, a floor)
    o.fill = 1;
    o.fill_nx = o.fill_ny = 1;
    o.fill_seen.clear();
    o.fill_top.clear();
  }

  std::vector<cv::Vec3b> colours(ns);
  for (size_t i = 0; i < ns; ++i) colours[i] = bgr.at<cv::Vec3b>(sample[i] / w, sample[i] % w);
  o.color = NameColor(colours, bright);

  // visibility: mask pixels / pixels of the estimated box's silhouette (above the height cut)
  std::vector<cv::Point2f> corners;
  const double zlo = std::max(o.bottom, h_min), zhi = std::max(o.top, zlo + 1e-3);
  for (double a : {lo1, lo1 + o.length}) {
    for (double b : {lo2, lo2 + o.width}) {
      for (double c : {zlo, zhi}) {
        const Eigen::Vector3d p = a * o.a1 + b * o.a2 + (pl.d + c) * n;
        if (p.z() <= 0.01) continue;
        corners.emplace_back(static_cast<float>(manifest.fx * p.x() / p.z() + manifest.cx),
                             static_cast<float>(manifest.fy * p.y() / p.z() + manifest.cy));
      }
    }
  }
  double area = 0;
  if (corners.size() >= 3) {
    std::vector<cv::Point2f> hull;
    cv::convexHull(corners, hull);
    area = cv::contourArea(hull);
  }
  o.visibility = area > 0 ? std::min(1.0, static_cast<double>(count) / area) : 0.0;
}

/**
 * A thin part (a bracket's 5 mm plate) straddles the height cut: its points below the cut but
 * clear of the noise (2 sigma) join the cluster they touch in the image within 1 cm, so the
 * footprint and the fill see the whole part. Only in a calibrated cell (fragments()); a real
 * recording keeps the reference clustering.
 */
void Perceiver::Impl::GrowLow(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const Plane& pl,
                              double h_min) const {
  const int w = depth.cols, h = depth.rows;
  const double low = std::max(0.0025, 2.0 * pl.sigma);
  if (low >= h_min) return;
  std::vector<int> q;
  for (size_t k = 0; k < obs.size(); ++k) {
    const uint16_t label = static_cast<uint16_t>(k + 1);
    q = obs[k].pixels;
    for (size_t qi = 0; qi < q.size(); ++qi) {
      const int u = q[qi] % w, v = q[qi] / w;
      const Eigen::Vector3d p = Point(u, v, depth.at<uint16_t>(v, u) * 0.001);
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
          const size_t idx = static_cast<size_t>(vv) * w + uu;
          const uint16_t raw = depth.at<uint16_t>(vv, uu);
          if (raw == 0 || labels.at<uint16_t>(vv, uu) != 0 || (!on_fixture.empty() && on_fixture[idx] != 0)) continue;
          const Eigen::Vector3d pq = Point(uu, vv, raw * 0.001);
          const double ht = pl.n.dot(pq) - pl.d;
          if (ht < low || ht >= h_min || (pq - p).squaredNorm() > 1e-4) continue;
          labels.at<uint16_t>(vv, uu) = label;
          q.push_back(static_cast<int>(idx));
        }
      }
    }
    obs[k].pixels = std::move(q);
  }
}

/**
 * The fill of an instance's footprint rectangle, from every pixel around it (also those below the
 * height cut, so a thin plate and the table seen through its slot both count): the mean over the
 * cells of the fraction of their points that clear the noise. z: its mean depth; f: the focal length.
 */
void Perceiver::Impl::MeasureFill(Obs& o, const cv::Mat& depth, const Plane& pl, double z, double f) const {
  const int w = depth.cols;
  const Eigen::Vector3d& n = pl.n;
  const double cell = std::max(0.004, 2.5 * z / f);
  o.fill_nx = std::clamp(static_cast<int>(std::ceil(o.length / cell)), 1, 256);
  o.fill_ny = std::clamp(static_cast<int>(std::ceil(o.width / cell)), 1, 256);
  const int nx = o.fill_nx, ny = o.fill_ny;
  std::vector<int> high(static_cast<size_t>(nx) * ny, 0), all(high.size(), 0);
  o.fill_top.assign(high.size(), 0.f);
  const int margin = static_cast<int>(std::ceil(0.03 * f / std::max(z, 0.1)));
  const int u0 = std::max(0, o.x0 - margin), u1 = std::min(w, o.x1 + margin);
  const int v0 = std::max(0, o.y0 - margin), v1 = std::min(depth.rows, o.y1 + margin);
  const double lim = o.top + 0.02;
  const double solid_h = std::max(0.0025, 2.0 * pl.sigma);
  o.fill_solid_h = solid_h;
  o.fill_sigma = pl.sigma;
  for (int v = v0; v < v1; ++v) {
    const auto* row = depth.ptr<uint16_t>(v);
    for (int u = u0; u < u1; ++u) {
      if (row[u] == 0) continue;
      const Eigen::Vector3d p = Point(u, v, row[u] * 0.001);
      double ht = n.dot(p) - pl.d;
      // a fixture's surface is no part of the object: the column above it is empty
      if (!on_fixture.empty() && on_fixture[static_cast<size_t>(v) * w + u] != 0) ht = 0;
      if (ht < -0.01 || ht > lim) continue;
      const int i = static_cast<int>(std::floor((p.dot(o.a1) - o.lo1) / o.length * nx));
      const int j = static_cast<int>(std::floor((p.dot(o.a2) - o.lo2) / o.width * ny));
      if (i < 0 || i >= nx || j < 0 || j >= ny) continue;
      const size_t c = static_cast<size_t>(i) * ny + j;
      all[c] += 1;
      high[c] += ht >= solid_h ? 1 : 0;
      o.fill_top[c] = std::max(o.fill_top[c], static_cast<float>(ht));
    }
  }
  // inner cells only: the rim is where the view and the cell size blur any shape (ExpectedFill)
  int seen = 0;
  double solid = 0;
  o.fill_seen.assign(all.size(), 0);
  for (size_t c = 0; c < all.size(); ++c) o.fill_seen[c] = all[c] > 0 ? 1 : 0;
  const int ri = nx >= 3 ? 1 : 0, rj = ny >= 3 ? 1 : 0;
  for (int i = ri; i < nx - ri; ++i) {
    for (int j = rj; j < ny - rj; ++j) {
      const size_t c = static_cast<size_t>(i) * ny + j;
      if (all[c] == 0) continue;
      ++seen;
      solid += static_cast<double>(high[c]) / all[c];
    }
  }
  o.fill = seen > 0 ? solid / seen : 1.0;
}

/**
 * Whether any asset could reach kCategoryMinScore on height, length and width alone (the fill
 * factor of its score is at most 1): else its fill need not be measured.
 */
bool Perceiver::Impl::MayFitAnAsset(const Obs& o) const {
  const double limit = -2.0 * std::log(kCategoryMinScore);
  const double height = o.top - o.bottom;
  for (const AssetShape& s : shapes) {
    const double zh = (height - s.height) / std::max(0.005, 0.15 * s.height);
    const double zl = (o.length - s.length) / std::max(0.008, 0.2 * s.length);
    const double zw = (o.width - s.width) / std::max(0.008, 0.2 * s.width);
    if (zh * zh + zl * zl + zw * zw <= limit) return true;
  }
  return false;
}

void Perceiver::Impl::Categorise(Obs& o) const {
  // category candidates: height, footprint length and width, and fill against every asset
  o.categories.clear();
  const double height = o.top - o.bottom;
  for (const AssetShape& s : shapes) {
    if (!o.fill_measured) break;
    const double zh = (height - s.height) / std::max(0.005, 0.15 * s.height);
    const double zl = (o.length - s.length) / std::max(0.008, 0.2 * s.length);
    const double zw = (o.width - s.width) / std::max(0.008, 0.2 * s.width);
    // the cells seen, the asset either way round: which end is which is not known yet
    double zf = 1e9;
    for (int flip = 0; flip < 4; ++flip) {
      const double e =
          s.ExpectedFill(o.fill_nx, o.fill_ny, o.fill_solid_h, o.fill_sigma, o.fill_seen, flip & 1, flip & 2);
      zf = std::min(zf, std::abs(o.fill - e) / 0.08);
    }
    const double score = std::exp(-0.5 * (zh * zh + zl * zl + zw * zw + zf * zf));
    if (score >= kCategoryMinScore) o.categories.emplace_back(s.name, score);
  }
  std::stable_sort(o.categories.begin(), o.categories.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  if (o.categories.size() > kMaxCategories) o.categories.resize(kMaxCategories);
  // no asset fits: said so, never a name at score 0
  if (o.categories.empty()) o.categories.emplace_back(kUnknownAsset, 1.0);
}

/**
 * One view splits an object whose near part hides its middle (a bracket's flange hides the plate
 * behind it): two clusters that touch in the image, have the same colour and together fit an
 * asset of the library better than either alone become one, and so does a smaller piece that
 * fits nothing alone when the pair still fits the other's asset nearly as well. Only in a
 * calibrated cell, whose objects the library describes.
 */
void Perceiver::Impl::MergeFragments(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const cv::Mat& bgr,
                                     const Plane& pl, double h_min, double bright) const {
  if (shapes.empty()) return;
  const int w = labels.cols, h = labels.rows;
  const auto best = BestScore;
  for (Obs& o : obs) Categorise(o);
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t a = 0; a < obs.size() && !merged; ++a) {
      for (size_t b = a + 1; b < obs.size() && !merged; ++b) {
        const Obs& A = obs[a];
        const Obs& B = obs[b];
        if (A.color.name != B.color.name) continue;
        if (!Touch(obs, a, b, labels)) continue;
        Obs u;
        u.pixels = A.pixels;
        u.pixels.insert(u.pixels.end(), B.pixels.begin(), B.pixels.end());
        Describe(u, depth, bgr, pl, h_min, bright);
        Categorise(u);
        // better together than apart; or a piece that is nothing alone and hardly spoils the other
        const Obs& lesser = best(A) <= best(B) ? A : B;
        const Obs& greater = best(A) <= best(B) ? B : A;
        const bool better = best(u) > best(greater);
        const bool absorbed = best(lesser) < 0.3 && lesser.pixels.size() < greater.pixels.size() &&
                              best(u) >= 0.7 * best(greater) &&
                              u.categories.front().first == greater.categories.front().first;
        if (best(u) < 0.3 || !(better || absorbed)) continue;
        for (int px : B.pixels) labels.at<uint16_t>(px / w, px % w) = static_cast<uint16_t>(a + 1);
        obs[a] = std::move(u);
        obs.erase(obs.begin() + static_cast<std::ptrdiff_t>(b));
        for (int v = 0; v < h; ++v) {  // indices above b move down by one
          auto* row = labels.ptr<uint16_t>(v);
          for (int x = 0; x < w; ++x) {
            if (row[x] > b + 1) --row[x];
          }
        }
        merged = true;
      }
    }
  }
  // fragments that joined nothing are no instances; at most 32 instances (Cluster's order: the
  // largest first)
  std::vector<uint16_t> remap(obs.size() + 1, 0);
  std::vector<Obs> kept;
  for (size_t i = 0; i < obs.size(); ++i) {
    if (obs[i].pixels.size() < min_points || kept.size() >= kMaxInstances) continue;
    kept.push_back(std::move(obs[i]));
    remap[i + 1] = static_cast<uint16_t>(kept.size());
  }
  Remap(labels, remap);
  obs = std::move(kept);
}

/**
 * An instance that fits no asset well but shows two colours is parted by colour when both parts
 * fit an asset of the library (best score 0.3 or more): a cap resting on a block is too small for LCCP's supervoxels to cut from
 * the block's top. Two-means over the pixels' a*b* (seeded with the two pixels farthest apart, so
 * the same frame always gives the same parts); the modes must differ by 2 x kSameColourDeltaE,
 * have different colour names (a yellow peg's lit and shaded sides are far apart in a*b*) and
 * each hold min_points. Modes that do not part well mark the instance two_colours.
 */
void Perceiver::Impl::SplitColours(std::vector<Obs>& obs, cv::Mat& labels, const cv::Mat& depth, const cv::Mat& bgr,
                                   const Plane& pl, double h_min, double bright) const {
  const int w = labels.cols;
  const size_t n = obs.size();
  for (size_t i = 0; i < n; ++i) {
    if (BestScore(obs[i]) >= 0.3 || obs[i].pixels.size() < 2 * min_points) continue;
    const std::vector<int>& px = obs[i].pixels;
    cv::Mat ab(static_cast<int>(px.size()), 2, CV_32F);
    for (size_t k = 0; k < px.size(); ++k) {
      const Lab lab = ToLab(bgr.at<cv::Vec3b>(px[k] / w, px[k] % w), bright);
      ab.at<float>(static_cast<int>(k), 0) = static_cast<float>(lab.a);
      ab.at<float>(static_cast<int>(k), 1) = static_cast<float>(lab.b);
    }
    // seeds: the pixel farthest from the mean, then the one farthest from that
    cv::Mat mean;
    cv::reduce(ab, mean, 0, cv::REDUCE_AVG);
    auto farthest = [&](const cv::Mat& from) {
      int at = 0;
      double far = -1;
      for (int k = 0; k < ab.rows; ++k) {
        const double d = cv::norm(ab.row(k), from, cv::NORM_L2SQR);
        if (d > far) {
          far = d;
          at = k;
        }
      }
      return at;
    };
    const int s1 = farthest(mean);
    const int s2 = farthest(ab.row(s1));
    cv::Mat assign(ab.rows, 1, CV_32S);
    for (int k = 0; k < ab.rows; ++k) {
      assign.at<int>(k) = cv::norm(ab.row(k), ab.row(s1), cv::NORM_L2SQR) <= cv::norm(ab.row(k), ab.row(s2), cv::NORM_L2SQR) ? 0 : 1;
    }
    cv::Mat centres;
    cv::kmeans(ab, 2, assign, cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 20, 0.1), 1,
               cv::KMEANS_USE_INITIAL_LABELS, centres);
    if (cv::norm(centres.row(0), centres.row(1)) < 2 * kSameColourDeltaE) continue;
    Obs part[2];
    for (int k = 0; k < ab.rows; ++k) part[assign.at<int>(k)].pixels.push_back(px[static_cast<size_t>(k)]);
    if (part[0].pixels.size() < min_points || part[1].pixels.size() < min_points) continue;
    for (Obs& p : part) {
      Describe(p, depth, bgr, pl, h_min, bright);
      Categorise(p);
    }
    if (part[0].color.name == part[1].color.name) continue;  // one colour, lit and in shade
    // both parts must fit an asset (a part of scattered shaded pixels fits nothing), and there
    // must be room for another instance; else two colours stay in one instance, which says so
    const double parted = std::min(BestScore(part[0]), BestScore(part[1]));
    if (parted < 0.3 || obs.size() >= kMaxInstances) {
      obs[i].two_colours = true;
      continue;
    }
    const uint16_t label = static_cast<uint16_t>(obs.size() + 1);
    for (int p : part[1].pixels) labels.at<uint16_t>(p / w, p % w) = label;
    obs[i] = std::move(part[0]);
    obs.push_back(std::move(part[1]));
  }
}

/**
 * An instance that fits no asset well (its best score under 0.3) may be several objects that
 * segmentation could not part: one that touches another of the same colour name it could not be
 * joined with (two brackets side by side come out as their two flanges and their two plates), one
 * of two colours SplitColours could not part, or one larger than any asset of the library by 30 %. Grounding never binds such an instance as
 * one object. Only in a calibrated cell with an asset library, as MergeFragments.
 */
void Perceiver::Impl::MarkSeveral(std::vector<Obs>& obs, const cv::Mat& labels) const {
  if (shapes.empty()) return;
  double longest = 0, tallest = 0;
  for (const AssetShape& s : shapes) {
    longest = std::max({longest, s.length, s.width});
    tallest = std::max(tallest, s.height);
  }
  for (size_t a = 0; a < obs.size(); ++a) {
    Obs& o = obs[a];
    if (!o.BestCategory().empty()) continue;
    bool several = o.two_colours || std::max(o.length, o.width) > 1.3 * longest || o.top - o.bottom > 1.3 * tallest;
    for (size_t b = 0; b < obs.size() && !several; ++b) {
      several = b != a && obs[b].color.name == o.color.name && Touch(obs, a, b, labels);
    }
    o.may_be_several = several;
  }
}

/**
 * Turns an instance's axes into its best asset's frame: x along the asset's x (a quarter turn when
 * the asset is longer in y), and end for end when the seen heights of the footprint cells match
 * the asset better that way (a bracket's flange marks its +x end). A shape that looks the same
 * both ways keeps the axis with the smaller yaw.
 */
void Perceiver::Impl::AlignToAsset(Obs& o) const {
  const std::string best = o.BestCategory();
  auto it = std::find_if(shapes.begin(), shapes.end(), [&](const AssetShape& s) { return s.name == best; });
  if (it == shapes.end() || o.fill_seen.size() != static_cast<size_t>(o.fill_nx) * o.fill_ny) return;
  const AssetShape& s = *it;
  double sse[2] = {0, 0};
  for (int i = 0; i < o.fill_nx; ++i) {
    for (int j = 0; j < o.fill_ny; ++j) {
      const size_t c = static_cast<size_t>(i) * o.fill_ny + j;
      if (!o.fill_seen[c]) continue;
      for (int turn = 0; turn < 2; ++turn) {
        const double e = turn == 0 ? s.CellTop(o.fill_nx, o.fill_ny, i, j)
                                   : s.CellTop(o.fill_nx, o.fill_ny, o.fill_nx - 1 - i, o.fill_ny - 1 - j);
        sse[turn] += (o.fill_top[c] - e) * (o.fill_top[c] - e);
      }
    }
  }
  if (sse[1] < 0.7 * sse[0]) {
    o.a1 = -o.a1;
    o.a2 = -o.a2;
  }
  if (!s.x_long) {  // the asset's x is across: x' = -y, y' = x
    const Eigen::Vector3d a1 = o.a1;
    o.a1 = -o.a2;
    o.a2 = a1;
    std::swap(o.length, o.width);
  }
}

void Perceiver::Impl::AssignIds(std::vector<Obs>& obs) {
  std::vector<bool> track_used(tracks.size(), false);
  // 1. the nearest pairs within the gate, greedily
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < obs.size(); ++i) {
    for (size_t t = 0; t < tracks.size(); ++t) {
      const double dist = (obs[i].centre - tracks[t].centre).norm();
      if (dist <= kTrackGateM) pairs.emplace_back(dist, i, t);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [dist, i, t] : pairs) {
    if (obs[i].id != 0 || track_used[t]) continue;
    obs[i].id = tracks[t].id;
    track_used[t] = true;
  }
  // 2. an object that moved: same colour and category as an unmatched track
  pairs.clear();
  for (size_t i = 0; i < obs.size(); ++i) {
    if (obs[i].id != 0) continue;
    for (size_t t = 0; t < tracks.size(); ++t) {
      if (track_used[t] || tracks[t].color != obs[i].color.name || tracks[t].category != obs[i].BestCategory())
        continue;
      pairs.emplace_back((obs[i].centre - tracks[t].centre).norm(), i, t);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [dist, i, t] : pairs) {
    if (obs[i].id != 0 || track_used[t]) continue;
    obs[i].id = tracks[t].id;
    track_used[t] = true;
  }
  // 3. new objects, numbered left to right in the image
  std::vector<size_t> fresh;
  for (size_t i = 0; i < obs.size(); ++i) {
    if (obs[i].id == 0) fresh.push_back(i);
  }
  std::stable_sort(fresh.begin(), fresh.end(), [&](size_t a, size_t b) {
    return obs[a].x0 + obs[a].x1 != obs[b].x0 + obs[b].x1 ? obs[a].x0 + obs[a].x1 < obs[b].x0 + obs[b].x1
                                                          : obs[a].y0 < obs[b].y0;
  });
  for (size_t i : fresh) {
    if (next_id >= kFixtureIdBase) {
      throw Error(manifest.recording + ": more than " + std::to_string(kFixtureIdBase - 1) +
                  " instances in one recording");
    }
    obs[i].id = next_id++;
  }
}

groundcell::FixtureObservation Perceiver::Impl::ObserveFixture(const FixtureModel& f, const cv::Mat& depth,
                                                               const cv::Mat& labels, double sigma,
                                                               std::vector<Obs>& obs) const {
  groundcell::FixtureObservation fo;
  fo.label(f.label);
  fo.instance_id(f.id);
  SetPose(fo.pose(), FRAME_KIND_BASE, "", f.base_T_fix.translation(), f.base_T_fix.linear());
  fo.occupancy(OCCUPANCY_STATE_UNKNOWN);
  const Eigen::Isometry3d cam_T_fix = f.fix_T_cam.inverse();
  // the bore opening as an image polygon
  std::vector<cv::Point> poly;
  for (int k = 0; k < 32; ++k) {
    const double a = 2 * kPi * k / 32;
    const Eigen::Vector3d p =
        cam_T_fix * Eigen::Vector3d(f.bore_radius * std::cos(a), f.bore_radius * std::sin(a), f.top);
    if (p.z() <= 0.01) return fo;
    poly.emplace_back(static_cast<int>(std::lround(manifest.fx * p.x() / p.z() + manifest.cx)),
                      static_cast<int>(std::lround(manifest.fy * p.y() / p.z() + manifest.cy)));
  }
  const cv::Rect roi = cv::boundingRect(poly) & cv::Rect(0, 0, depth.cols, depth.rows);
  if (roi.area() == 0) return fo;
  cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8UC1);
  std::vector<cv::Point> shifted;
  for (const auto& p : poly) shifted.emplace_back(p.x - roi.x, p.y - roi.y);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{shifted}, cv::Scalar(255));
  const Eigen::Vector3d axis = cam_T_fix.linear() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d opening = cam_T_fix * Eigen::Vector3d(0, 0, f.top);
  const double tol = 0.005 + 3 * sigma;
  const double wall = std::max(0.0025, 1.5 * sigma);
  int bore = 0, visible = 0, occupied = 0;
  std::map<uint16_t, int> occupants;
  for (int y = 0; y < roi.height; ++y) {
    for (int x = 0; x < roi.width; ++x) {
      if (!mask.at<uint8_t>(y, x)) continue;
      const int u = roi.x + x, v = roi.y + y;
      ++bore;
      const uint16_t raw = depth.at<uint16_t>(v, u);
      if (raw == 0) continue;  // no return: not seen
      const Eigen::Vector3d ray(rx[u], ry[v], 1.0);
      const double denom = axis.dot(ray);
      if (std::abs(denom) < 1e-9) continue;
      const double z_open = axis.dot(opening) / denom;  // depth of the opening plane on this ray
      const Eigen::Vector3d q = f.fix_T_cam * Point(u, v, raw * 0.001);
      const double radial = q.head<2>().norm();
      const bool above = q.z() > f.top + 0.003 && q.z() < f.top + 0.15 && radial <= f.bore_radius + 0.003;
      const bool in_bore =
          q.z() > f.top - f.bore_depth + 0.005 && q.z() <= f.top + 0.003 && radial < f.bore_radius - wall;
      if (raw * 0.001 < z_open - tol && !above) continue;  // something nearer the camera hides the bore
      ++visible;
      if (above || in_bore) {
        ++occupied;
        const uint16_t id = labels.at<uint16_t>(v, u);
        if (id != 0) ++occupants[id];
      }
    }
  }
  const double vis = bore > 0 ? static_cast<double>(visible) / bore : 0.0;
  fo.bore_visible_fraction(vis);
  if (vis < 0.5) {
    fo.score(1.0 - vis);  // how sure that the bore cannot be seen
    return fo;
  }
  const double occ = static_cast<double>(occupied) / visible;
  constexpr double kOccupiedFraction = 0.25;
  if (occ >= kOccupiedFraction && occupied >= 3) {
    fo.occupancy(OCCUPANCY_STATE_OCCUPIED);
    fo.score(vis * (0.5 + 0.5 * std::min(1.0, (occ - kOccupiedFraction) / kOccupiedFraction)));
    uint16_t best = 0;
    int best_n = 0;
    for (const auto& [id, cnt] : occupants) {
      if (cnt > best_n) {
        best = id;
        best_n = cnt;
      }
    }
    fo.occupant(best);  // an index + 1 into obs until the IDs are known
    // the occupant's hidden part reaches down into the bore
    if (best != 0 && obs[best - 1].bottom > 0) {
      Obs& o = obs[best - 1];
      const double bore_bottom = f.top - f.bore_depth;
      if (o.bottom_seen < f.top + 0.03 && bore_bottom < o.bottom) {
        o.centre += 0.5 * (bore_bottom - o.bottom) * axis;
        o.bottom = bore_bottom;
      }
    }
  } else {
    fo.occupancy(OCCUPANCY_STATE_EMPTY);
    fo.score(vis * (0.5 + 0.5 * (kOccupiedFraction - occ) / kOccupiedFraction));
  }
  return fo;
}

Perceiver::Result Perceiver::Impl::Run(const ManifestFrame& frame, const FrameImages& images, const cv::Mat* given) {
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat& depth = images.depth_mm;
  const cv::Mat& bgr = images.bgr;
  if (depth.type() != CV_16UC1 || depth.cols != manifest.width || depth.rows != manifest.height) {
    throw Error("frame " + std::to_string(frame.index) + " of " + manifest.recording + ": depth must be CV_16UC1 " +
                std::to_string(manifest.width) + " x " + std::to_string(manifest.height));
  }
  if (bgr.type() != CV_8UC3 || bgr.size() != depth.size()) {
    throw Error("frame " + std::to_string(frame.index) + " of " + manifest.recording + ": colour must be CV_8UC3 " +
                std::to_string(manifest.width) + " x " + std::to_string(manifest.height));
  }
  Result res;
  groundcell::SceneSnapshot& snap = res.snapshot;
  snap.recording(manifest.recording);
  snap.frame_index(frame.index);
  snap.frame_count(static_cast<uint32_t>(manifest.frames.size()));
  snap.camera(manifest.camera);
  snap.event_time_s(frame.at_s);
  snap.calibrated(manifest.calibrated);
  snap.calibration_generation(manifest.calibration_generation);
  snap.gripper().known(true);
  snap.gripper().holding(manifest.gripper_holding);
  snap.gripper().held_instance(0);  // the robot's state says whether, not which
  snap.gripper().last_verified_s(frame.at_s);
  snap.tool().known(true);
  snap.tool().ready(manifest.tool_ready);
  snap.tool().last_verified_s(frame.at_s);

  const int w = depth.cols, h = depth.rows;
  const Plane pl = FitPlane(depth);
  if (!pl.valid) {  // no table: no objects on it, but the fixtures can still be looked at
    res.labels = cv::Mat::zeros(h, w, CV_16UC1);
    std::vector<Obs> none;
    for (const FixtureModel& f : fixtures) {
      snap.fixtures().push_back(ObserveFixture(f, depth, res.labels, DepthSigma(1.0), none));
    }
    res.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }
  const double h_min = manifest.calibrated ? std::clamp(3.0 * pl.sigma, kCellMinHeightFloorM, kRecordingMinHeightM)
                                           : kRecordingMinHeightM;

  // heights of every pixel: h = z (n . ray) - d, with n . ray split into a column and a row term
  keep.assign(static_cast<size_t>(w) * h, 0);
  on_fixture.assign(fixtures.empty() ? 0 : keep.size(), 0);
  std::vector<float> col(w);
  for (int u = 0; u < w; ++u) col[u] = static_cast<float>(pl.n.x() * rx[u]);
  uint32_t inliers = 0;
  const float lo = static_cast<float>(h_min), hi = static_cast<float>(kMaxHeightM);
  const float d = static_cast<float>(pl.d), band = static_cast<float>(kPlaneThresholdM);
  for (int v = 0; v < h; ++v) {
    const auto* row = depth.ptr<uint16_t>(v);
    uint8_t* k = &keep[static_cast<size_t>(v) * w];
    const float rowt = static_cast<float>(pl.n.y() * ry[v] + pl.n.z());
    for (int u = 0; u < w; ++u) {
      if (row[u] == 0) continue;
      const float ht = row[u] * 0.001f * (col[u] + rowt) - d;
      inliers += std::abs(ht) <= band ? 1 : 0;
      k[u] = ht >= lo && ht <= hi ? 1 : 0;
    }
  }
  snap.table().valid(true);
  snap.table().normal({pl.n.x(), pl.n.y(), pl.n.z()});
  snap.table().d(pl.d);
  snap.table().inliers(inliers);

  // the cell's fixtures are not objects: drop the points of their bodies
  for (const FixtureModel& f : fixtures) {
    const Eigen::Isometry3d cam_T_fix = f.fix_T_cam.inverse();
    std::vector<cv::Point> pts;
    const double r = f.outer_radius + kFixtureMarginM;
    for (int k = 0; k < 16; ++k) {
      for (double zz : {0.0, f.top + kFixtureMarginM}) {
        const double a = 2 * kPi * k / 16;
        const Eigen::Vector3d p = cam_T_fix * Eigen::Vector3d(1.1 * r * std::cos(a), 1.1 * r * std::sin(a), zz);
        if (p.z() <= 0.01) continue;
        pts.emplace_back(static_cast<int>(manifest.fx * p.x() / p.z() + manifest.cx),
                         static_cast<int>(manifest.fy * p.y() / p.z() + manifest.cy));
      }
    }
    if (pts.empty()) continue;
    const cv::Rect roi = (cv::boundingRect(pts) + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, w, h);
    for (int v = roi.y; v < roi.y + roi.height; ++v) {
      for (int u = roi.x; u < roi.x + roi.width; ++u) {
        const size_t idx = static_cast<size_t>(v) * w + u;
        const uint16_t raw = depth.at<uint16_t>(v, u);
        if (raw == 0) continue;
        const Eigen::Vector3d q = f.fix_T_cam * Point(u, v, raw * 0.001);
        if (q.head<2>().norm() <= r && q.z() <= f.top + kFixtureMarginM && q.z() >= -0.02) {
          keep[idx] = 0;
          on_fixture[idx] = static_cast<uint8_t>(1 + (&f - fixtures.data()));
        }
      }
    }
  }

  std::vector<Obs> obs;
  const bool segment = given == nullptr;
  if (segment) {
    Cluster(depth, obs, res.labels);
  } else {
    TakeSegments(*given, obs, res.labels);
  }
  const double bright = obs.empty() ? 1.0 : BrightLevel(bgr, depth);
  if (segment && options.segmentation == Segmentation::kLccp) SplitLccp(obs, res.labels, depth, bgr, bright);
  if (segment) JoinContainers(obs, res.labels, depth, bgr, pl, bright);
  if (segment && fragments()) GrowLow(obs, res.labels, depth, pl, h_min);
  for (Obs& o : obs) Describe(o, depth, bgr, pl, h_min, bright);
  if (segment && fragments()) MergeFragments(obs, res.labels, depth, bgr, pl, h_min, bright);
  if (segment && fragments()) SplitColours(obs, res.labels, depth, bgr, pl, h_min, bright);
  if (manifest.calibrated) {
    for (const FixtureModel& f : fixtures)
      snap.fixtures().push_back(ObserveFixture(f, depth, res.labels, pl.sigma, obs));
  }
  for (Obs& o : obs) {
    Categorise(o);
    AlignToAsset(o);
  }
  if (segment && fragments()) MarkSeveral(obs, res.labels);
  AssignIds(obs);
  {
    std::vector<uint16_t> remap(obs.size() + 1, 0);
    for (size_t i = 0; i < obs.size(); ++i) remap[i + 1] = static_cast<uint16_t>(obs[i].id);
    Remap(res.labels, remap);
    for (auto& fo : snap.fixtures()) fo.occupant(remap[fo.occupant()]);
  }
  std::sort(obs.begin(), obs.end(), [](const Obs& a, const Obs& b) { return a.id < b.id; });

  // tracks: every instance of this frame; ones not seen keep their last position (IDs never reused)
  for (const Obs& o : obs) {
    auto it = std::find_if(tracks.begin(), tracks.end(), [&](const Track& t) { return t.id == o.id; });
    if (it == tracks.end()) {
      it = tracks.insert(tracks.end(), Track());
      it->id = o.id;
    }
    it->centre = o.centre;
    it->category = o.BestCategory();
    it->color = o.color.name;
  }

  const Eigen::Matrix3d r_bc = base_T_cam.linear();
  for (const Obs& o : obs) {
    groundcell::SceneInstance si;
    si.instance_id(o.id);
    si.label("inst-" + std::to_string(o.id));
    si.box().x0(o.x0);
    si.box().y0(o.y0);
    si.box().x1(o.x1);
    si.box().y1(o.y1);
    si.mask_ref("frame" + std::to_string(frame.index) + "/inst-" + std::to_string(o.id));
    si.mask_pixels(static_cast<uint32_t>(o.pixels.size()));
    const Eigen::Matrix3d rc = o.Rotation(pl.n);
    SetPose(si.pose_camera(), FRAME_KIND_CAMERA, manifest.camera, o.centre, rc);
    Eigen::Matrix3d cov = o.cov;
    if (manifest.calibrated) {
      SetPose(si.pose(), FRAME_KIND_BASE, "", base_T_cam * o.centre, r_bc * rc);
      cov = r_bc * o.cov * r_bc.transpose();
    } else {
      SetMissingPose(si.pose());
    }
    std::array<double, 36> c6{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) c6[i * 6 + j] = cov(i, j);
    }
    c6[3 * 6 + 3] = o.var_tilt;
    c6[4 * 6 + 4] = o.var_tilt;
    c6[5 * 6 + 5] = o.var_yaw;
    si.pose_covariance(c6);
    si.size({o.length, o.width, o.top - o.bottom});
    si.shape_estimated(true);  // one view never shows the far side
    si.color().name(o.color.name);
    si.color().score(o.color.score);
    for (const NameScore& n : o.color.top) {
      groundcell::ColorScore cs;
      cs.name(n.name);
      cs.score(n.score);
      si.color().top().push_back(cs);
    }
    si.color().ambiguous(o.color.ambiguous);
    si.color().lab({o.color.lab.L, o.color.lab.a, o.color.lab.b});
    si.color().hue_deg(o.color.hue_deg);
    si.color().saturation(o.color.saturation);
    si.color().value(o.color.value);
    for (const auto& [asset, score] : o.categories) {
      groundcell::CategoryScore cs;
      cs.asset(asset);
      cs.score(score);
      si.categories().push_back(cs);
    }
    si.may_be_several(o.may_be_several);
    si.visibility(o.visibility);
    si.point_count(static_cast<uint32_t>(o.pixels.size()));
    si.source_sensor(manifest.camera);
    si.event_time_s(frame.at_s);
    si.last_verified_s(frame.at_s);
    snap.instances().push_back(si);
  }

  // relations: bodies as the grounding gate builds them from a snapshot (centre, half the larger
  // footprint side, centre height -/+ half the height along the viewer's up axis)
  std::vector<FrameKind> frames{FRAME_KIND_CAMERA};
  if (manifest.calibrated) frames = {FRAME_KIND_BASE, FRAME_KIND_OPERATOR, FRAME_KIND_CAMERA};
  auto body = [&](const Eigen::Vector3d& centre, double radius, double height, FrameKind fk) {
    SpatialBody b;
    b.center = centre;
    b.radius = radius;
    const double up = ViewerCoords(fk, centre).z();
    b.bottom = up - 0.5 * height;
    b.top = up + 0.5 * height;
    return b;
  };
  auto sigma_of = [](const Eigen::Matrix3d& cov) { return std::sqrt(std::max(0.0, cov.trace() / 3.0)); };
  std::vector<RankedRelation> ranked;
  auto add = [&](RelationKind kind, FrameKind fk, uint32_t a, uint32_t b, const SpatialBody& ba, const SpatialBody& bb,
                 double sigma, bool fixture) {
    const double margin = DefaultMargin(kind);
    const auto r = EvaluateRelation(kind, fk, ba, bb, margin);
    if (!r) return;
    RankedRelation rr;
    rr.rel.kind(kind);
    rr.rel.subject(a);
    rr.rel.anchor(b);
    rr.rel.frame().kind(fk);
    rr.rel.frame().name(fk == FRAME_KIND_CAMERA ? manifest.camera : "");
    rr.rel.margin_m(margin);
    rr.rel.value_m(r->value_m);
    rr.rel.holds(r->holds);
    rr.rel.confidence(NormalCdf(std::abs(r->value_m) / sigma));
    rr.rel.last_verified_s(frame.at_s);
    const int frame_rank = fk == FRAME_KIND_BASE ? 0 : (fk == FRAME_KIND_OPERATOR ? 1 : 2);
    rr.tier = (fixture && r->holds) ? -1 : frame_rank * 2 + (r->holds ? 0 : 1);
    rr.distance = (ba.center - bb.center).norm();
    ranked.push_back(rr);
  };
  static constexpr RelationKind kPairKinds[] = {
      RELATION_KIND_LEFT_OF, RELATION_KIND_RIGHT_OF, RELATION_KIND_IN_FRONT_OF, RELATION_KIND_BEHIND,
      RELATION_KIND_NEAR,    RELATION_KIND_ON,       RELATION_KIND_INSIDE};
  for (FrameKind fk : frames) {
    std::vector<SpatialBody> bodies;
    std::vector<double> sig;
    for (const Obs& o : obs) {
      const bool cam = fk == FRAME_KIND_CAMERA;
      const Eigen::Vector3d c = cam ? o.centre : Eigen::Vector3d(base_T_cam * o.centre);
      bodies.push_back(body(c, 0.5 * std::max(o.length, o.width), o.top - o.bottom, fk));
      sig.push_back(sigma_of(o.cov));
    }
    for (size_t i = 0; i < obs.size(); ++i) {
      for (size_t j = 0; j < obs.size(); ++j) {
        if (i == j) continue;
        const double s = std::sqrt(sig[i] * sig[i] + sig[j] * sig[j]);
        for (RelationKind kind : kPairKinds) add(kind, fk, obs[i].id, obs[j].id, bodies[i], bodies[j], s, false);
      }
      for (const FixtureModel& f : fixtures) {
        const Eigen::Vector3d cb = f.base_T_fix * f.bounds.center();
        const Eigen::Vector3d c = fk == FRAME_KIND_CAMERA ? Eigen::Vector3d(cam_T_base * cb) : cb;
        const SpatialBody fb =
            body(c, 0.5 * std::max(f.bounds.sizes().x(), f.bounds.sizes().y()), f.bounds.sizes().z(), fk);
        const double s = std::sqrt(sig[i] * sig[i] + kCalibrationSigmaM * kCalibrationSigmaM);
        for (RelationKind kind : {RELATION_KIND_INSIDE, RELATION_KIND_NEAR})
          add(kind, fk, obs[i].id, f.id, bodies[i], fb, s, true);
      }
    }
  }
  // Over the IDL bound of 256, keep the most informative: relations to fixtures that hold, then
  // base, operator and camera frame, each holding before failing, nearer pairs first.
  std::stable_sort(ranked.begin(), ranked.end(), [](const RankedRelation& a, const RankedRelation& b) {
    if (a.tier != b.tier) return a.tier < b.tier;
    return a.distance < b.distance;
  });
  if (ranked.size() > kMaxRelations) ranked.resize(kMaxRelations);
  for (const auto& rr : ranked) snap.relations().push_back(rr.rel);

  res.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

Perceiver::Perceiver(const FramesManifest& manifest, const CellConfig& cell, const AssetLibrary& assets,
                     PerceiverOptions options)
    : impl_(std::make_unique<Impl>(manifest, cell, assets)) {
  impl_->options = options;
}
Perceiver::~Perceiver() = default;
Perceiver::Perceiver(Perceiver&&) noexcept = default;
Perceiver& Perceiver::operator=(Perceiver&&) noexcept = default;

Perceiver::Result Perceiver::Process(const ManifestFrame& frame, const FrameImages& images) {
  return impl_->Run(frame, images);
}

Perceiver::Result Perceiver::ProcessSegmented(const ManifestFrame& frame, const FrameImages& images,
                                              const cv::Mat& objects) {
  return impl_->Run(frame, images, &objects);
}

}  // namespace groundcell::perception
