#include "render.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/hashing.hpp"
#include "noise.hpp"

namespace fs = std::filesystem;

namespace groundcell::render {
namespace {

// Bumped whenever the renderer's output changes for the same input (invalidates EnsureFrames caches).
constexpr const char* kRendererVersion = "gc-render/2";

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
constexpr double kMaxRange = 6.0;       // metres of camera depth beyond which there is no return
constexpr double kGrazingCos = 0.15;    // |n.v| below this: no return
constexpr double kDropoutRate = 0.003;  // random missing pixels
constexpr double kRgbSigma = 2.0;       // grey levels
constexpr double kAmbient = 0.35;
constexpr double kDiffuse = 0.65;
constexpr double kCavityShade = 0.40;  // inside a bore: darker (crude ambient occlusion)
constexpr double kPlugRadius = 0.009;  // an unknown occupant of a socket
constexpr double kPlugProtrusion = 0.020;

/** A colour, 0-255 per channel. */
struct Rgb {
  double r, g, b;
  Eigen::Vector3d Vec() const { return {r, g, b}; }
};
constexpr Rgb kTableRgb{222, 200, 160};  // light wood
constexpr Rgb kFloorRgb{95, 95, 100};
constexpr Rgb kSocketRgb{62, 62, 66};  // dark grey
constexpr Rgb kPlugRgb{140, 140, 140};
constexpr Rgb kOccluderRgb{128, 128, 128};  // mid grey

enum class Shape { kBox, kCylinder, kBoredCylinder, kFloor };

/** One solid in base coordinates. The cylinder axis is local z. */
struct Solid {
  Shape shape = Shape::kBox;
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();  // local -> base
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box half extents; cylinder (r, r, half length)
  double bore_radius = 0;                          // bored cylinder: open bore from the top face
  double bore_depth = 0;
  uint16_t truth = kTruthBackground;
  Eigen::Vector3d rgb = Eigen::Vector3d::Zero();
  cv::Rect screen;  // pixels the solid may cover
};

struct Hit {
  double t = kInf;  // camera depth (ray direction has unit optical z)
  Eigen::Vector3d normal_local = Eigen::Vector3d::UnitZ();
  bool cavity = false;
};

void Consider(Hit& best, double t, const Eigen::Vector3d& n, bool cavity = false) {
  if (t > kEps && t < best.t) {
    best.t = t;
    best.normal_local = n;
    best.cavity = cavity;
  }
}

void IntersectBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h, Hit& hit) {
  double t_near = -kInf, t_far = kInf;
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > h[i]) return;
      continue;
    }
    double t1 = (-h[i] - o[i]) / d[i];
    double t2 = (h[i] - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_near) {
      t_near = t1;
      axis = i;
    }
    t_far = std::min(t_far, t2);
  }
  if (axis < 0 || t_near > t_far || t_near <= kEps) return;  // a miss, or the camera is inside
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = d[axis] > 0 ? -1.0 : 1.0;
  Consider(hit, t_near, n);
}

/** The side of an infinite cylinder of radius r about local z: the entry (first) or exit root. */
bool CylinderSide(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, bool exit, double& t) {
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-18) return false;
  const double b = 2 * (o.x() * d.x() + o.y() * d.y());
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  t = exit ? (-b + s) / (2 * a) : (-b - s) / (2 * a);
  return true;
}

/** A cap of a cylinder at local height z, seen from outside (from above when up). */
void Cap(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double z, bool up, double r_min, double r_max, bool cavity,
         Hit& hit) {
  if (up ? d.z() >= 0 : d.z() <= 0) return;
  const double t = (z - o.z()) / d.z();
  const Eigen::Vector3d p = o + t * d;
  const double r2 = p.x() * p.x() + p.y() * p.y();
  if (r2 > r_max * r_max || r2 < r_min * r_min) return;
  Consider(hit, t, Eigen::Vector3d(0, 0, up ? 1 : -1), cavity);
}

void IntersectCylinder(const Solid& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit& hit) {
  const double r = s.half.x(), h = s.half.z();
  double t = 0;
  if (CylinderSide(o, d, r, false, t)) {
    const Eigen::Vector3d p = o + t * d;
    if (std::abs(p.z()) <= h) Consider(hit, t, Eigen::Vector3d(p.x(), p.y(), 0) / r);
  }
  const bool bored = s.shape == Shape::kBoredCylinder;
  Cap(o, d, h, true, bored ? s.bore_radius : 0.0, r, false, hit);
  Cap(o, d, -h, false, 0.0, r, false, hit);
  if (!bored) return;
  // the bore: seen through the opening, its wall is where the ray leaves the inner cylinder
  const double bottom = std::max(-h, h - s.bore_depth);
  if (CylinderSide(o, d, s.bore_radius, true, t)) {
    const Eigen::Vector3d p = o + t * d;
    if (p.z() >= bottom && p.z() <= h) Consider(hit, t, -Eigen::Vector3d(p.x(), p.y(), 0) / s.bore_radius, true);
  }
  Cap(o, d, bottom, true, 0.0, s.bore_radius, true, hit);
}

Solid MakeSolid(Shape shape, const Eigen::Isometry3d& pose, const Eigen::Vector3d& half, uint16_t truth,
                const Eigen::Vector3d& rgb) {
  Solid s;
  s.shape = shape;
  s.rot = pose.rotation();
  s.center = pose.translation();
  s.half = half;
  s.truth = truth;
  s.rgb = rgb;
  return s;
}

Solid FromPrimitive(const Primitive& p, const Eigen::Isometry3d& parent, uint16_t truth, const Eigen::Vector3d& rgb) {
  const Eigen::Isometry3d pose = parent * p.pose.Isometry();
  if (p.kind == Primitive::Kind::kBox) return MakeSolid(Shape::kBox, pose, p.box_size / 2, truth, rgb);
  return MakeSolid(Shape::kCylinder, pose, Eigen::Vector3d(p.radius, p.radius, p.length / 2), truth, rgb);
}

Eigen::Vector3d ObjectRgb(const SceneObject& o) {
  return Eigen::Vector3d(o.rgb[0], o.rgb[1], o.rgb[2]);
}

/** Every solid of one scene state: table, floor, objects, fixtures (with bores), occluders. */
std::vector<Solid> BuildSolids(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets) {
  std::vector<Solid> solids;
  const WorkspaceBounds& w = cell.workspace;
  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translation() = Eigen::Vector3d((w.x_min + w.x_max) / 2, (w.y_min + w.y_max) / 2, -kTableThickness / 2);
  solids.push_back(MakeSolid(Shape::kBox, table,
                             Eigen::Vector3d((w.x_max - w.x_min) / 2 + kTableMargin,
                                             (w.y_max - w.y_min) / 2 + kTableMargin, kTableThickness / 2),
                             kTruthBackground, kTableRgb.Vec()));
  Eigen::Isometry3d floor = Eigen::Isometry3d::Identity();
  floor.translation() = Eigen::Vector3d(0, 0, kFloorZ);
  solids.push_back(MakeSolid(Shape::kFloor, floor, Eigen::Vector3d::Zero(), kTruthBackground, kFloorRgb.Vec()));

  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const Asset* a = assets.Find(o.asset);
    if (a == nullptr) throw Error(scene.file + ": object '" + o.id + "': no asset '" + o.asset + "' in " + assets.dir);
    for (const Primitive& p : a->primitives) {
      solids.push_back(FromPrimitive(p, o.pose.Isometry(), static_cast<uint16_t>(kTruthObjectBase + i), ObjectRgb(o)));
    }
  }
  for (size_t k = 0; k < cell.fixtures.size(); ++k) {
    const FixtureConfig& f = cell.fixtures[k];
    const Asset* a = assets.Find(f.asset);
    if (a == nullptr) throw Error(cell.file + ": fixture " + f.label + ": no asset '" + f.asset + "' in " + assets.dir);
    const uint16_t truth = static_cast<uint16_t>(kTruthFixtureBase + k);
    bool bored = false;
    double top = 0;
    for (const Primitive& p : a->primitives) {
      Solid s = FromPrimitive(p, f.pose.Isometry(), truth, kSocketRgb.Vec());
      if (p.kind == Primitive::Kind::kCylinder && !bored && f.bore_diameter_m > 0) {
        // the first cylinder of a socket carries the fixture's bore, opening at its top face
        s.shape = Shape::kBoredCylinder;
        s.bore_radius = std::min(f.bore_diameter_m / 2, p.radius * 0.95);
        s.bore_depth = f.bore_depth_m;
        top = p.pose.xyz.z() + p.length / 2;
        bored = true;
      }
      solids.push_back(s);
    }
    const auto state = std::find_if(scene.fixtures.begin(), scene.fixtures.end(),
                                    [&](const FixtureState& st) { return st.label == f.label; });
    if (bored && state != scene.fixtures.end() && state->occupancy == FixtureState::Occupancy::kUnknownObject) {
      const double bottom = std::max(0.0, top - f.bore_depth_m);
      const double length = top + kPlugProtrusion - bottom;
      Eigen::Isometry3d plug = f.pose.Isometry();
      plug.translate(Eigen::Vector3d(0, 0, bottom + length / 2));
      solids.push_back(MakeSolid(Shape::kCylinder, plug, Eigen::Vector3d(kPlugRadius, kPlugRadius, length / 2), truth,
                                 kPlugRgb.Vec()));
    }
  }
  for (size_t j = 0; j < scene.occluders.size(); ++j) {
    const Occluder& oc = scene.occluders[j];
    solids.push_back(MakeSolid(Shape::kBox, oc.pose.Isometry(), oc.box / 2,
                               static_cast<uint16_t>(kTruthOccluderBase + j), kOccluderRgb.Vec()));
  }
  return solids;
}

struct Camera {
  const CameraConfig* config = nullptr;
  Eigen::Matrix3d rot;  // optical -> base
  Eigen::Vector3d pos;
};

/** The pixels a solid may cover: its local bounding box projected, or the whole image. */
cv::Rect ScreenRect(const Solid& s, const Camera& cam) {
  const CameraConfig& c = *cam.config;
  const cv::Rect all(0, 0, c.width, c.height);
  if (s.shape == Shape::kFloor) return all;
  double u0 = kInf, v0 = kInf, u1 = -kInf, v1 = -kInf;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? s.half.x() : -s.half.x(), (i & 2) ? s.half.y() : -s.half.y(),
                                 (i & 4) ? s.half.z() : -s.half.z());
    const Eigen::Vector3d pc = cam.rot.transpose() * (s.center + s.rot * corner - cam.pos);
    if (pc.z() < 0.01) return all;
    const double u = c.fx * pc.x() / pc.z() + c.cx, v = c.fy * pc.y() / pc.z() + c.cy;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  const int x0 = static_cast<int>(std::floor(u0)) - 1, y0 = static_cast<int>(std::floor(v0)) - 1;
  const int x1 = static_cast<int>(std::ceil(u1)) + 2, y1 = static_cast<int>(std::ceil(v1)) + 2;
  return cv::Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)) & all;
}

uint64_t Fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string EncodePng(const cv::Mat& m, const std::string& path) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", m, buf)) throw Error("cannot encode " + path + " as PNG");
  return std::string(buf.begin(), buf.end());
}

std::string FrameName(const char* stem, size_t index) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%04zu.png", stem, index);
  return name;
}

const CameraConfig& FirstCamera(const CellConfig& cell) {
  if (cell.cameras.empty()) throw Error(cell.file + ": the cell has no camera to render from");
  return cell.cameras.front();
}

/** The manifest of a rendered scene whose files are (or will be) in `dir`. */
FramesManifest RenderedManifest(const SceneConfig& scene, const CellConfig& cell,
                                const std::vector<RenderedFrame>& frames, const fs::path& dir) {
  const CameraConfig& cam = FirstCamera(cell);
  FramesManifest m;
  m.file = (dir / "frames.yaml").string();
  m.recording = scene.name;
  m.cell_file = fs::absolute(scene.cell_file).lexically_normal().string();
  UseCamera(m, cam);
  m.calibrated = scene.calibrated;
  if (scene.calibration_generation) m.calibration_generation = *scene.calibration_generation;
  m.gripper_holding = scene.gripper_holding.has_value();
  m.tool_ready = scene.tool_ready;
  for (size_t i = 0; i < frames.size(); ++i) {
    ManifestFrame f;
    f.index = static_cast<uint32_t>(i);
    f.at_s = frames[i].at_s;
    f.rgb = (dir / FrameName("rgb", i)).string();
    f.depth = (dir / FrameName("depth", i)).string();
    f.truth = (dir / FrameName("truth", i)).string();
    m.frames.push_back(f);
  }
  return m;
}

/**
 * Writes the frames, the manifest and `extra` files into a fresh sibling of `out` and then puts
 * that directory in place of `out`; on any failure the temporary directory is removed.
 */
FramesManifest WriteDirectory(const SceneConfig& scene, const CellConfig& cell,
                              const std::vector<RenderedFrame>& frames, const std::string& out_dir,
                              const std::vector<std::pair<std::string, std::string>>& extra) {
  fs::path out = fs::absolute(out_dir).lexically_normal();
  if (out.filename().empty() && out.has_parent_path()) out = out.parent_path();  // "dir/"
  if (out.filename().empty()) throw Error("cannot write frames to '" + out_dir + "': not a directory name");
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    throw Error("cannot write frames to " + out.string() + ": it exists and is not a directory");
  }
  // only a directory of earlier frames is replaced, never a scene or anything else
  if (fs::is_directory(out, ec) && !fs::is_empty(out, ec)) {
    if (fs::exists(out / "scene.yaml", ec)) {
      throw Error("refusing to write frames over " + out.string() + ": it holds a scene.yaml");
    }
    if (!fs::is_regular_file(out / "frames.yaml", ec)) {
      throw Error("refusing to write frames over " + out.string() + ": it is not empty and has no frames.yaml");
    }
  }
  const fs::path parent = out.parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) {
    throw Error("cannot create the directory " + parent.string() + ": " +
                (ec ? ec.message() : std::string("not a directory")));
  }
  static std::atomic<int> counter{0};
  const std::string suffix = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const fs::path tmp = parent / ("." + out.filename().string() + ".tmp-" + suffix);
  const fs::path old = parent / ("." + out.filename().string() + ".old-" + suffix);
  if (!fs::create_directory(tmp, ec) || ec) {
    throw Error("cannot create a directory in " + parent.string() + ": " +
                (ec ? ec.message() : std::string("it already exists")));
  }
  try {
    FramesManifest m = RenderedManifest(scene, cell, frames, out);
    for (size_t i = 0; i < frames.size(); ++i) {
      const std::pair<const char*, const cv::Mat*> images[] = {
          {"rgb", &frames[i].bgr}, {"depth", &frames[i].depth_mm}, {"truth", &frames[i].truth}};
      for (const auto& [stem, image] : images) {
        const std::string name = FrameName(stem, i);
        WriteFileAtomic((tmp / name).string(), EncodePng(*image, (out / name).string()));
      }
    }
    for (const auto& [name, content] : extra) WriteFileAtomic((tmp / name).string(), content);
    WriteFramesManifest(m, (tmp / "frames.yaml").string());
    const bool replace = fs::exists(out);
    if (replace) {
      fs::rename(out, old, ec);
      if (ec) throw Error("cannot replace " + out.string() + ": " + ec.message());
    }
    fs::rename(tmp, out, ec);
    if (ec) {
      std::error_code ignored;
      if (replace) fs::rename(old, out, ignored);
      throw Error("cannot write " + out.string() + ": " + ec.message());
    }
    if (replace) fs::remove_all(old, ec);
    return m;
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
}

}  // namespace

LoadedScene LoadSceneDir(const std::string& dir, const std::string& asset_dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": no such scene directory");
  if (!fs::is_regular_file(fs::path(dir) / "scene.yaml", ec))
    throw Error(dir + ": no scene.yaml in the scene directory");
  LoadedScene in;
  in.assets = LoadAssetLibrary(asset_dir);
  in.scene = LoadScene(dir, in.assets);
  in.cell = LoadCell(in.scene.cell_file);
  return in;
}

SceneConfig SceneAfterEvents(const SceneConfig& scene, size_t count) {
  SceneConfig s = scene;
  for (size_t i = 0; i < count && i < scene.events.size(); ++i) {
    const SceneEvent& e = scene.events[i];
    for (SceneObject& o : s.objects) {
      if (o.id == e.move_id) o.pose = e.to;
    }
  }
  return s;
}

SceneConfig SceneAtTime(const SceneConfig& scene, double t_s) {
  size_t n = 0;
  while (n < scene.events.size() && scene.events[n].at_s <= t_s + 1e-9) ++n;
  return SceneAfterEvents(scene, n);
}

RenderedFrame RenderState(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets, double at_s,
                          uint32_t frame_index) {
  const CameraConfig& cc = FirstCamera(cell);
  if (cc.width <= 0 || cc.height <= 0 || !(cc.fx > 0) || !(cc.fy > 0)) {
    throw Error(cell.file + ": camera " + cc.id + " has no usable intrinsics");
  }
  Camera cam;
  cam.config = &cc;
  cam.rot = cc.pose.rotation.normalized().toRotationMatrix();
  cam.pos = cc.pose.xyz;
  std::vector<Solid> solids = BuildSolids(scene, cell, assets);
  for (Solid& s : solids) s.screen = ScreenRect(s, cam);

  const Eigen::Vector3d light = Eigen::Vector3d(0.4, 0.2, 1.0).normalized();
  RenderedFrame f;
  f.at_s = at_s;
  f.bgr.create(cc.height, cc.width, CV_8UC3);
  f.depth_mm.create(cc.height, cc.width, CV_16UC1);
  f.truth.create(cc.height, cc.width, CV_16UC1);
  SplitMix64 rng(Fnv1a(scene.name) ^ (0x9E3779B97F4A7C15ull * (frame_index + 1)));

  std::vector<const Solid*> row;
  std::vector<Eigen::Vector3d> local_o(solids.size());
  std::vector<Eigen::Matrix3d> to_local(solids.size());
  for (size_t i = 0; i < solids.size(); ++i) {
    to_local[i] = solids[i].rot.transpose();
    local_o[i] = to_local[i] * (cam.pos - solids[i].center);
  }
  for (int v = 0; v < cc.height; ++v) {
    row.clear();
    for (const Solid& s : solids) {
      if (v >= s.screen.y && v < s.screen.y + s.screen.height) row.push_back(&s);
    }
    auto* bgr = f.bgr.ptr<cv::Vec3b>(v);
    auto* depth = f.depth_mm.ptr<uint16_t>(v);
    auto* truth = f.truth.ptr<uint16_t>(v);
    for (int u = 0; u < cc.width; ++u) {
      const Eigen::Vector3d d = cam.rot * Eigen::Vector3d((u - cc.cx) / cc.fx, (v - cc.cy) / cc.fy, 1.0);
      Hit best;
      const Solid* hit_solid = nullptr;
      for (const Solid* s : row) {
        if (u < s->screen.x || u >= s->screen.x + s->screen.width) continue;
        const size_t i = static_cast<size_t>(s - solids.data());
        Hit h;
        if (s->shape == Shape::kFloor) {
          if (d.z() < 0) Consider(h, (s->center.z() - cam.pos.z()) / d.z(), Eigen::Vector3d::UnitZ());
        } else {
          const Eigen::Vector3d dl = to_local[i] * d;
          if (s->shape == Shape::kBox) {
            IntersectBox(local_o[i], dl, s->half, h);
          } else {
            IntersectCylinder(*s, local_o[i], dl, h);
          }
        }
        if (h.t < best.t) {
          best = h;
          hit_solid = s;
        }
      }
      // the same draws for every pixel, hit or not, so the noise never depends on the content
      const auto [g0, g1] = rng.NormalPair();
      const auto [g2, g3] = rng.NormalPair();
      const double drop = rng.Uniform();
      if (hit_solid == nullptr) {
        bgr[u] = cv::Vec3b(0, 0, 0);
        depth[u] = 0;
        truth[u] = kTruthBackground;
        continue;
      }
      Eigen::Vector3d n = (hit_solid->rot * best.normal_local).normalized();
      const Eigen::Vector3d view = d.normalized();
      if (n.dot(view) > 0) n = -n;
      const double cos_view = std::abs(n.dot(view));
      const double shade = (kAmbient + kDiffuse * std::max(0.0, n.dot(light))) * (best.cavity ? kCavityShade : 1.0);
      const double noise[3] = {g1, g2, g3};
      for (int c = 0; c < 3; ++c) {
        // Mat channels are B, G, R; rgb is R, G, B
        const double value = hit_solid->rgb[2 - c] * shade + kRgbSigma * noise[c];
        bgr[u][c] = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
      }
      truth[u] = hit_solid->truth;
      const double z = best.t;
      if (z > kMaxRange || cos_view < kGrazingCos || drop < kDropoutRate) {
        depth[u] = 0;
        continue;
      }
      const double noisy = z + KinectSigma(z) * g0;
      depth[u] = static_cast<uint16_t>(std::clamp(std::lround(noisy * 1000.0), 1L, 65535L));
    }
  }
  return f;
}

std::vector<RenderedFrame> RenderScene(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets) {
  std::vector<RenderedFrame> frames;
  frames.push_back(RenderState(scene, cell, assets, scene.captured_at_s, 0));
  for (size_t i = 0; i < scene.events.size(); ++i) {
    frames.push_back(
        RenderState(SceneAfterEvents(scene, i + 1), cell, assets, scene.events[i].at_s, static_cast<uint32_t>(i + 1)));
  }
  return frames;
}

FramesManifest WriteRenderedScene(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                                  const std::string& out_dir) {
  return WriteDirectory(scene, cell, RenderScene(scene, cell, assets), out_dir, {});
}

FramesManifest EnsureFrames(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                            const std::string& cache_dir) {
  const fs::path dir = fs::absolute(cache_dir).lexically_normal();
  const std::string manifest_file = (dir / "frames.yaml").string();
  if (!scene.frames.empty()) {
    FramesManifest m = ManifestFromScene(scene, cell);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) {
      throw Error("cannot create the directory " + dir.string() + ": " +
                  (ec ? ec.message() : std::string("not a directory")));
    }
    WriteFramesManifest(m, manifest_file);
    m.file = manifest_file;
    return m;
  }
  const std::string key = Sha256Hex(std::string(kRendererVersion) + "\n" + ReadAll(scene.file) + "\n" +
                                    ReadAll(scene.cell_file) + "\n" + assets.sha256) +
                          "\n";
  const fs::path key_file = dir / "render.key";
  std::error_code ec;
  if (fs::is_regular_file(key_file, ec) && fs::is_regular_file(manifest_file, ec)) {
    try {
      if (ReadAll(key_file.string()) == key) return LoadFramesManifest(manifest_file);
    } catch (const Error&) {
      // a broken cache (a frame deleted, a file unreadable): render it again below
    }
  }
  return WriteDirectory(scene, cell, RenderScene(scene, cell, assets), cache_dir, {{"render.key", key}});
}

}  // namespace groundcell::render
