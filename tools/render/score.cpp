#include "score.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "gc_records_enums.hpp"
#include "groundcell/error.hpp"
#include "groundcell/spatial.hpp"
#include "render.hpp"

namespace groundcell::render {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

template <class T, class F>
std::optional<double> MeanOf(const std::vector<T>& v, F get) {
  double sum = 0;
  int n = 0;
  for (const T& x : v) {
    if (const std::optional<double> value = get(x)) {
      sum += *value;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

double BoxIou(int ax0, int ay0, int ax1, int ay1, int bx0, int by0, int bx1, int by1) {
  const double iw = std::max(0, std::min(ax1, bx1) - std::max(ax0, bx0));
  const double ih = std::max(0, std::min(ay1, by1) - std::max(ay0, by0));
  const double inter = iw * ih;
  const double a = std::max(0, ax1 - ax0) * static_cast<double>(std::max(0, ay1 - ay0));
  const double b = std::max(0, bx1 - bx0) * static_cast<double>(std::max(0, by1 - by0));
  return a + b - inter > 0 ? inter / (a + b - inter) : 0.0;
}

double YawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

/** |a - b| in degrees, modulo `period` degrees, in [0, period / 2]. */
double AngleError(double a_deg, double b_deg, double period) {
  double d = std::fmod(std::abs(a_deg - b_deg), period);
  return std::min(d, period - d);
}

/** Pixel statistics of one label value: count and bounding box [x0, x1) x [y0, y1). */
struct PixelSet {
  int count = 0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  void Add(int x, int y) {
    ++count;
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x + 1);
    y1 = std::max(y1, y + 1);
  }
};

const CameraConfig& TruthCamera(const CellConfig& cell, const cv::Mat& truth_image) {
  if (cell.cameras.empty()) throw Error(cell.file + ": the cell has no camera");
  const CameraConfig& cam = cell.cameras.front();
  if (truth_image.type() != CV_16UC1 || truth_image.cols != cam.width || truth_image.rows != cam.height) {
    throw Error("the truth image is not a " + std::to_string(cam.width) + "x" + std::to_string(cam.height) +
                " 16-bit image of camera " + cam.id);
  }
  return cam;
}

/** A body of the truth for spatial relations, in the native coordinates of `frame`. */
SpatialBody Body(const Eigen::AlignedBox3d& local, const Eigen::Isometry3d& pose, FrameKind frame,
                 const CameraConfig& cam) {
  Eigen::Isometry3d to_frame = Eigen::Isometry3d::Identity();
  if (frame == FRAME_KIND_CAMERA) to_frame = cam.pose.Isometry().inverse();
  const Eigen::Isometry3d t = to_frame * pose;
  SpatialBody b;
  b.center = t * local.center();
  const Eigen::Vector3d vc = ViewerCoords(frame, b.center);
  b.bottom = 1e300;
  b.top = -1e300;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d v = ViewerCoords(frame, t * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    b.bottom = std::min(b.bottom, v.z());
    b.top = std::max(b.top, v.z());
    b.radius = std::max({b.radius, std::abs(v.x() - vc.x()), std::abs(v.y() - vc.y())});
  }
  return b;
}

bool SamePoint(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() < 1e-6;
}

/** Whether primitive p turned by `yaw` about z coincides with primitive q. */
bool Coincide(const Primitive& p, const Primitive& q, const Eigen::Isometry3d& turn) {
  if (p.kind != q.kind) return false;
  const Eigen::Isometry3d pp = turn * p.pose.Isometry(), qq = q.pose.Isometry();
  if (p.kind == Primitive::Kind::kCylinder) {
    const Eigen::Vector3d ap = pp.rotation().col(2), aq = qq.rotation().col(2);
    return std::abs(p.radius - q.radius) < 1e-9 && std::abs(p.length - q.length) < 1e-9 &&
           SamePoint(pp.translation(), qq.translation()) && std::abs(std::abs(ap.dot(aq)) - 1) < 1e-9;
  }
  // boxes: the same set of corners
  const Eigen::Vector3d hp = p.box_size / 2, hq = q.box_size / 2;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c =
        pp * Eigen::Vector3d((i & 1) ? hp.x() : -hp.x(), (i & 2) ? hp.y() : -hp.y(), (i & 4) ? hp.z() : -hp.z());
    bool found = false;
    for (int j = 0; j < 8 && !found; ++j) {
      found = SamePoint(
          c, qq * Eigen::Vector3d((j & 1) ? hq.x() : -hq.x(), (j & 2) ? hq.y() : -hq.y(), (j & 4) ? hq.z() : -hq.z()));
    }
    if (!found) return false;
  }
  return true;
}

bool InvariantUnder(const Asset& a, double yaw_rad) {
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.rotate(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  for (const Primitive& p : a.primitives) {
    const bool any =
        std::any_of(a.primitives.begin(), a.primitives.end(), [&](const Primitive& q) { return Coincide(p, q, turn); });
    if (!any) return false;
  }
  return true;
}

std::string FrameName(FrameKind k) {
  const size_t i = static_cast<size_t>(k);
  return i < idl::kFrameKindNames.size() ? std::string(idl::kFrameKindNames[i]) : "frame_" + std::to_string(i);
}

nlohmann::json Opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json TallyJson(const Tally& t) {
  return {{"correct", t.correct}, {"total", t.total}, {"rate", Opt(t.Rate())}};
}

}  // namespace

std::optional<double> Tally::Rate() const {
  if (total == 0) return std::nullopt;
  return static_cast<double>(correct) / total;
}

std::optional<double> PerceptionScores::BoxIouMean() const {
  return MeanOf(matches, [](const InstanceMatch& m) { return std::optional<double>(m.box_iou); });
}
std::optional<double> PerceptionScores::MaskIouMean() const {
  return MeanOf(matches, [](const InstanceMatch& m) { return std::optional<double>(m.mask_iou); });
}
std::optional<double> PerceptionScores::RecallAtIou05() const {
  if (truth_objects == 0) return std::nullopt;
  return static_cast<double>(recalled) / truth_objects;
}
std::optional<double> PerceptionScores::Precision() const {
  if (perceived_instances == 0) return std::nullopt;
  return static_cast<double>(matches.size()) / perceived_instances;
}
std::optional<double> PerceptionScores::PositionErrorMeanMm() const {
  return MeanOf(matches, [](const InstanceMatch& m) { return m.position_error_mm; });
}
std::optional<double> PerceptionScores::PositionErrorMaxMm() const {
  std::optional<double> worst;
  for (const InstanceMatch& m : matches) {
    if (m.position_error_mm && (!worst || *m.position_error_mm > *worst)) worst = m.position_error_mm;
  }
  return worst;
}
std::optional<double> PerceptionScores::YawErrorMeanDeg() const {
  return MeanOf(matches, [](const InstanceMatch& m) { return m.yaw_error_deg; });
}
Tally PerceptionScores::Color() const {
  Tally t;
  for (const InstanceMatch& m : matches) t.Add(m.color_correct);
  return t;
}
Tally PerceptionScores::Category() const {
  Tally t;
  for (const InstanceMatch& m : matches) t.Add(m.category_correct);
  return t;
}

int YawSymmetryOrder(const Asset& asset) {
  const bool coaxial = std::all_of(asset.primitives.begin(), asset.primitives.end(), [](const Primitive& p) {
    const Eigen::Isometry3d t = p.pose.Isometry();
    return p.kind == Primitive::Kind::kCylinder && std::abs(std::abs(t.rotation().col(2).z()) - 1) < 1e-9 &&
           std::hypot(t.translation().x(), t.translation().y()) < 1e-9;
  });
  if (coaxial) return 0;
  for (int n : {6, 4, 3, 2}) {
    if (InvariantUnder(asset, 2 * 3.14159265358979323846 / n)) return n;
  }
  return 1;
}

std::string TruthColorName(const SceneObject& object) {
  if (!object.color.empty()) return object.color;
  std::string best;
  double best_d = 1e300;
  for (const std::string& name : PaletteNames()) {
    const std::array<int, 3> c = *PaletteColor(name);
    double d = 0;
    for (int i = 0; i < 3; ++i) d += (c[i] - object.rgb[i]) * static_cast<double>(c[i] - object.rgb[i]);
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  return best;
}

std::vector<TruthFixture> TruthFixtures(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                                        const cv::Mat& truth_image) {
  const CameraConfig& cam = TruthCamera(cell, truth_image);
  const Eigen::Isometry3d base_to_cam = cam.pose.Isometry().inverse();
  std::vector<TruthFixture> out;
  for (size_t k = 0; k < cell.fixtures.size(); ++k) {
    const FixtureConfig& f = cell.fixtures[k];
    const Asset* fa = assets.Find(f.asset);
    const double top = fa != nullptr ? fa->Bounds().max().z() : 0.0;
    const double bore_r = f.bore_diameter_m / 2;
    const Eigen::Isometry3d fpose = f.pose.Isometry();
    TruthFixture t;
    t.label = f.label;
    std::set<uint16_t> seen_ids{static_cast<uint16_t>(kTruthFixtureBase + k)};
    const auto state = std::find_if(scene.fixtures.begin(), scene.fixtures.end(),
                                    [&](const FixtureState& s) { return s.label == f.label; });
    if (state != scene.fixtures.end() && state->occupancy == FixtureState::Occupancy::kUnknownObject) {
      t.occupied = true;
      t.occupant = "unknown_object";
    }
    // an object is in the socket when its centre is over the bore and its bottom below the top
    for (size_t i = 0; i < scene.objects.size() && bore_r > 0; ++i) {
      const SceneObject& o = scene.objects[i];
      const Asset* a = assets.Find(o.asset);
      if (a == nullptr) continue;
      const Eigen::Vector3d c = fpose.inverse() * (o.pose.Isometry() * a->Bounds().center());
      const double bottom = (fpose.inverse() * o.pose.Isometry() *
                             Eigen::Vector3d(a->Bounds().center().x(), a->Bounds().center().y(), a->Bounds().min().z()))
                                .z();
      if (std::hypot(c.x(), c.y()) <= bore_r && bottom < top) {
        t.occupied = true;
        if (t.occupant.empty()) t.occupant = o.id;
        seen_ids.insert(static_cast<uint16_t>(kTruthObjectBase + i));
      }
    }
    // visibility of the bore opening: sample its disc and look the points up in the truth image
    int samples = 0, visible = 0;
    constexpr int kGrid = 9;
    for (int iy = 0; iy < kGrid; ++iy) {
      for (int ix = 0; ix < kGrid; ++ix) {
        const double x = bore_r * (2.0 * (ix + 0.5) / kGrid - 1), y = bore_r * (2.0 * (iy + 0.5) / kGrid - 1);
        if (x * x + y * y > bore_r * bore_r) continue;
        ++samples;
        const Eigen::Vector3d pc = base_to_cam * (fpose * Eigen::Vector3d(x, y, top));
        if (pc.z() <= 0) continue;
        const int u = static_cast<int>(std::lround(cam.fx * pc.x() / pc.z() + cam.cx));
        const int v = static_cast<int>(std::lround(cam.fy * pc.y() / pc.z() + cam.cy));
        if (u < 0 || v < 0 || u >= truth_image.cols || v >= truth_image.rows) continue;
        if (seen_ids.count(truth_image.at<uint16_t>(v, u)) > 0) ++visible;
      }
    }
    t.bore_visible_fraction = samples > 0 ? static_cast<double>(visible) / samples : 0.0;
    t.occluded = t.bore_visible_fraction < kOccludedBelow;
    out.push_back(t);
  }
  return out;
}

PerceptionScores ScorePerception(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                                 const cv::Mat& truth_image, const SceneSnapshot& snapshot, const cv::Mat& labels) {
  const CameraConfig& cam = TruthCamera(cell, truth_image);
  if (labels.type() != CV_16UC1 || labels.size() != truth_image.size()) {
    throw Error("the perceived label image is not a 16-bit image the size of the truth image (" +
                std::to_string(truth_image.cols) + "x" + std::to_string(truth_image.rows) + ")");
  }
  PerceptionScores s;
  s.perceived_instances = static_cast<int>(snapshot.instances().size());
  std::map<uint32_t, const SceneInstance*> instances;
  for (const SceneInstance& in : snapshot.instances()) instances[in.instance_id()] = &in;

  // pixel sets of truth objects and perceived instances, and their overlaps
  std::map<uint16_t, PixelSet> truth_px;
  std::map<uint32_t, int> label_px;
  std::map<std::pair<uint16_t, uint32_t>, int> overlap;
  for (int y = 0; y < truth_image.rows; ++y) {
    const uint16_t* t = truth_image.ptr<uint16_t>(y);
    const uint16_t* l = labels.ptr<uint16_t>(y);
    for (int x = 0; x < truth_image.cols; ++x) {
      const bool object = t[x] >= kTruthObjectBase && t[x] < kTruthObjectBase + scene.objects.size();
      if (object) truth_px[t[x]].Add(x, y);
      if (l[x] != 0 && instances.count(l[x]) > 0) {
        ++label_px[l[x]];
        if (object) ++overlap[{t[x], l[x]}];
      }
    }
  }
  // greedy matching on mask IoU, best pairs first (ties: lower ids first, for determinism)
  std::vector<std::tuple<double, uint16_t, uint32_t>> pairs;
  for (const auto& [key, inter] : overlap) {
    const double iou = static_cast<double>(inter) / (truth_px[key.first].count + label_px[key.second] - inter);
    if (iou >= kMatchMaskIou) pairs.emplace_back(iou, key.first, key.second);
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    return std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
  });
  std::set<uint16_t> used_truth;
  std::set<uint32_t> used_instance;
  for (const auto& [iou, truth, instance] : pairs) {
    if (used_truth.count(truth) > 0 || used_instance.count(instance) > 0) continue;
    used_truth.insert(truth);
    used_instance.insert(instance);
    const SceneObject& o = scene.objects[truth - kTruthObjectBase];
    const SceneInstance& in = *instances.at(instance);
    const Asset* asset = assets.Find(o.asset);
    if (asset == nullptr) throw Error(scene.file + ": object '" + o.id + "': no asset '" + o.asset + "'");
    InstanceMatch m;
    m.instance_id = instance;
    m.truth_id = o.id;
    m.mask_iou = iou;
    const PixelSet& px = truth_px[truth];
    m.box_iou = BoxIou(in.box().x0(), in.box().y0(), in.box().x1(), in.box().y1(), px.x0, px.y0, px.x1, px.y1);
    const Pose3& pose = in.pose();
    if (pose.valid() && pose.frame().kind() == FRAME_KIND_BASE) {
      const Eigen::Vector3d truth_center = o.pose.Isometry() * asset->Bounds().center();
      const Eigen::Vector3d p(pose.position()[0], pose.position()[1], pose.position()[2]);
      m.position_error_mm = (p - truth_center).norm() * 1000.0;
      const int order = YawSymmetryOrder(*asset);
      if (order > 0) {
        const Eigen::Quaterniond q(pose.orientation()[3], pose.orientation()[0], pose.orientation()[1],
                                   pose.orientation()[2]);
        m.yaw_error_deg =
            AngleError(YawOf(q.normalized()) * kRadToDeg, YawOf(o.pose.rotation) * kRadToDeg, 360.0 / order);
      }
    }
    m.perceived_color = in.color().name().to_string();
    m.truth_color = TruthColorName(o);
    m.color_correct = m.perceived_color == m.truth_color;
    const auto top =
        std::max_element(in.categories().begin(), in.categories().end(),
                         [](const CategoryScore& a, const CategoryScore& b) { return a.score() < b.score(); });
    m.perceived_asset = top != in.categories().end() ? top->asset().to_string() : "";
    m.truth_asset = o.asset;
    m.category_correct = m.perceived_asset == m.truth_asset;
    if (m.box_iou >= 0.5) ++s.recalled;
    s.instance_to_truth[instance] = o.id;
    s.matches.push_back(m);
  }
  for (const auto& [truth, px] : truth_px) {
    const bool matched = used_truth.count(truth) > 0;
    if (px.count < kMinVisiblePixels && !matched) continue;
    ++s.truth_objects;
    if (!matched) s.unmatched_truth.push_back(scene.objects[truth - kTruthObjectBase].id);
  }
  for (const SceneInstance& in : snapshot.instances()) {
    if (used_instance.count(in.instance_id()) == 0) s.unmatched_instances.push_back(in.instance_id());
  }

  // relations: each snapshot relation between resolvable bodies, against the truth with the same margin
  std::map<uint32_t, const FixtureConfig*> fixture_of_instance;
  for (const FixtureObservation& f : snapshot.fixtures()) {
    if (f.instance_id() != 0) fixture_of_instance[f.instance_id()] = cell.Fixture(f.label().to_string());
  }
  auto resolve = [&](uint32_t id, FrameKind frame) -> std::optional<SpatialBody> {
    if (auto it = s.instance_to_truth.find(id); it != s.instance_to_truth.end()) {
      const SceneObject* o = scene.Object(it->second);
      const Asset* a = assets.Find(o->asset);
      return Body(a->Bounds(), o->pose.Isometry(), frame, cam);
    }
    if (auto it = fixture_of_instance.find(id); it != fixture_of_instance.end() && it->second != nullptr) {
      const Asset* a = assets.Find(it->second->asset);
      if (a == nullptr) return std::nullopt;
      return Body(a->Bounds(), it->second->pose.Isometry(), frame, cam);
    }
    return std::nullopt;
  };
  for (const SceneRelation& r : snapshot.relations()) {
    const FrameKind frame = r.frame().kind();
    if (frame != FRAME_KIND_BASE && frame != FRAME_KIND_OPERATOR && frame != FRAME_KIND_CAMERA) continue;
    const std::optional<SpatialBody> a = resolve(r.subject(), frame), b = resolve(r.anchor(), frame);
    if (!a || !b) continue;
    const std::optional<RelationResult> truth = EvaluateRelation(r.kind(), frame, *a, *b, r.margin_m());
    if (!truth) continue;
    s.relations[frame].Add(truth->holds == r.holds());
    if (truth->holds != r.holds()) {
      s.relation_misses.push_back({r.kind(), frame, r.subject(), r.anchor(), r.holds(), r.value_m(), truth->value_m});
    }
  }

  // fixtures: empty/occupied; an occluded one is also right when perceived unknown
  for (const TruthFixture& t : TruthFixtures(scene, cell, assets, truth_image)) {
    FixtureScore fs;
    fs.truth = t;
    for (const FixtureObservation& f : snapshot.fixtures()) {
      if (f.label().to_string() == t.label) fs.perceived = f.occupancy();
    }
    const OccupancyState want = t.occupied ? OCCUPANCY_STATE_OCCUPIED : OCCUPANCY_STATE_EMPTY;
    fs.correct = fs.perceived == want || (t.occluded && fs.perceived == OCCUPANCY_STATE_UNKNOWN);
    s.occupancy.Add(fs.correct);
    s.fixtures.push_back(fs);
  }
  return s;
}

PerceptionScores CombineScores(const std::vector<PerceptionScores>& frames) {
  PerceptionScores all;
  for (const PerceptionScores& f : frames) {
    all.truth_objects += f.truth_objects;
    all.perceived_instances += f.perceived_instances;
    all.recalled += f.recalled;
    all.matches.insert(all.matches.end(), f.matches.begin(), f.matches.end());
    all.unmatched_truth.insert(all.unmatched_truth.end(), f.unmatched_truth.begin(), f.unmatched_truth.end());
    all.unmatched_instances.insert(all.unmatched_instances.end(), f.unmatched_instances.begin(),
                                   f.unmatched_instances.end());
    for (const auto& [id, truth] : f.instance_to_truth) all.instance_to_truth[id] = truth;
    for (const auto& [frame, t] : f.relations) {
      all.relations[frame].correct += t.correct;
      all.relations[frame].total += t.total;
    }
    all.relation_misses.insert(all.relation_misses.end(), f.relation_misses.begin(), f.relation_misses.end());
    all.fixtures.insert(all.fixtures.end(), f.fixtures.begin(), f.fixtures.end());
    all.occupancy.correct += f.occupancy.correct;
    all.occupancy.total += f.occupancy.total;
  }
  return all;
}

nlohmann::json ToJson(const PerceptionScores& s) {
  nlohmann::json j;
  j["truth_objects"] = s.truth_objects;
  j["perceived_instances"] = s.perceived_instances;
  j["matched"] = s.matches.size();
  j["box_iou_mean"] = Opt(s.BoxIouMean());
  j["recall_at_iou_0_5"] = Opt(s.RecallAtIou05());
  j["precision"] = Opt(s.Precision());
  j["mask_iou_mean"] = Opt(s.MaskIouMean());
  int positions = 0, yaws = 0;
  for (const InstanceMatch& m : s.matches) {
    positions += m.position_error_mm ? 1 : 0;
    yaws += m.yaw_error_deg ? 1 : 0;
  }
  j["position_error_mm"] = {
      {"mean", Opt(s.PositionErrorMeanMm())}, {"max", Opt(s.PositionErrorMaxMm())}, {"count", positions}};
  j["yaw_error_deg"] = {{"mean", Opt(s.YawErrorMeanDeg())}, {"count", yaws}};
  j["color_accuracy"] = TallyJson(s.Color());
  j["category_accuracy"] = TallyJson(s.Category());
  nlohmann::json rel = nlohmann::json::object();
  for (const auto& [frame, t] : s.relations) rel[FrameName(frame)] = TallyJson(t);
  j["relation_accuracy"] = rel;
  nlohmann::json misses = nlohmann::json::array();
  for (const RelationMiss& m : s.relation_misses) {
    misses.push_back({{"kind", std::string(idl::kRelationKindNames[static_cast<size_t>(m.kind)])},
                      {"frame", FrameName(m.frame)},
                      {"subject", m.subject},
                      {"anchor", m.anchor},
                      {"perceived", m.perceived},
                      {"perceived_value_m", m.perceived_value_m},
                      {"truth_value_m", m.truth_value_m}});
  }
  j["relation_misses"] = misses;
  j["occupancy_accuracy"] = TallyJson(s.occupancy);
  nlohmann::json matches = nlohmann::json::array();
  for (const InstanceMatch& m : s.matches) {
    matches.push_back(
        {{"instance_id", m.instance_id},
         {"truth_id", m.truth_id},
         {"mask_iou", m.mask_iou},
         {"box_iou", m.box_iou},
         {"position_error_mm", Opt(m.position_error_mm)},
         {"yaw_error_deg", Opt(m.yaw_error_deg)},
         {"color", {{"perceived", m.perceived_color}, {"truth", m.truth_color}, {"correct", m.color_correct}}},
         {"category", {{"perceived", m.perceived_asset}, {"truth", m.truth_asset}, {"correct", m.category_correct}}}});
  }
  j["matches"] = matches;
  nlohmann::json map = nlohmann::json::object();
  for (const auto& [id, truth] : s.instance_to_truth) map[std::to_string(id)] = truth;
  j["instance_to_truth"] = map;
  j["unmatched_truth"] = s.unmatched_truth;
  j["unmatched_instances"] = s.unmatched_instances;
  nlohmann::json fixtures = nlohmann::json::array();
  for (const FixtureScore& f : s.fixtures) {
    fixtures.push_back({{"label", f.truth.label},
                        {"truth", f.truth.occupied ? "occupied" : "empty"},
                        {"occupant", f.truth.occupant},
                        {"occluded", f.truth.occluded},
                        {"bore_visible_fraction", f.truth.bore_visible_fraction},
                        {"perceived", std::string(idl::kOccupancyStateNames[static_cast<size_t>(f.perceived)])},
                        {"correct", f.correct}});
  }
  j["fixtures"] = fixtures;
  return j;
}

}  // namespace groundcell::render
