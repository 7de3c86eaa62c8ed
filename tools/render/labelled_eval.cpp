#include "labelled_eval.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include "groundcell/error.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/scene_config.hpp"
#include "groundcell/yaml_config.hpp"
#include "overlay.hpp"
#include "perception_core.hpp"

namespace fs = std::filesystem;

namespace groundcell::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kTable = 1;  // object number of the table's labels (1..9)

/** Object number of a label: 0 none, 1 table, k >= 2 object k. */
int ObjectOf(int32_t label) {
  if (label <= 0) return 0;
  return label < 10 ? kTable : label / 10;
}

Eigen::Vector3d Centre(const SceneInstance& in) {
  const auto& p = in.pose_camera().position();
  return {p[0], p[1], p[2]};
}

/** "crate 0.41", or "unknown" when perception gave no asset. */
std::string BestCategory(const SceneInstance& in) {
  if (in.categories().empty()) return "unknown";
  const CategoryScore& c = in.categories().front();
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%s %.2f", c.asset().to_string().c_str(), c.score());
  return buf;
}

std::string Num(const std::optional<double>& v, const char* fmt = "%.1f") {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), fmt, *v);
  return buf;
}

std::string Pct(int n, int d) {
  if (d == 0) return "-";
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%d/%d (%.0f %%)", n, d, 100.0 * n / d);
  return buf;
}

}  // namespace

std::map<std::string, CloudLabels> LoadCloudLabels(const std::string& file) {
  YamlMap root(LoadYamlFile(file), file, "");
  YamlMap clouds = root.Map("clouds");
  std::map<std::string, CloudLabels> out;
  for (const std::string& name : clouds.Keys()) {
    YamlMap c = clouds.Map(name);
    CloudLabels l;
    l.kind = c.String("kind");
    for (YamlMap& o : c.MapList("objects")) {
      const int64_t k = o.Int("object");
      if (k < 2 || k > 100000) o.Fail("object", "an object number is label / 10, at least 2");
      if (l.colours.count(static_cast<int>(k)) != 0) o.Fail("object", "object " + std::to_string(k) + " twice");
      const std::string colour = o.String("colour");
      if (colour != "ambiguous" && !PaletteColor(colour)) {
        o.Fail("colour", "'" + colour + "' is neither a palette colour nor ambiguous");
      }
      l.colours[static_cast<int>(k)] = colour;
      l.notes[static_cast<int>(k)] = o.OptString("what").value_or("");
      o.Finish();
    }
    c.Finish();
    out.emplace(name, std::move(l));
  }
  root.Finish();
  return out;
}

CloudEval EvaluateLabelledCloud(const std::string& pcd, const CellConfig& cell, const AssetLibrary& assets,
                                const CloudLabels* labels, bool overlay,
                                perception::PerceiverOptions options) {
  CloudEval out;
  out.file = pcd;
  out.name = fs::path(pcd).stem().string();
  if (labels != nullptr) out.kind = labels->kind;
  const auto t0 = std::chrono::steady_clock::now();
  const perception::CloudFrame cloud = perception::ReadCloudFile(pcd);
  out.read_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (cloud.labels.empty()) throw Error(pcd + ": no label field: not a labelled cloud");

  FramesManifest m;
  m.file = pcd;
  m.recording = out.name;
  m.cell_file = cell.file;
  m.calibrated = false;
  m.width = cloud.images.depth_mm.cols;
  m.height = cloud.images.depth_mm.rows;
  m.fx = cloud.intrinsics.fx;
  m.fy = cloud.intrinsics.fy;
  m.cx = cloud.intrinsics.cx;
  m.cy = cloud.intrinsics.cy;
  ManifestFrame frame;
  frame.cloud = pcd;
  m.frames.push_back(frame);

  perception::Perceiver perceiver(m, cell, assets, options);
  const perception::Perceiver::Result res = perceiver.Process(frame, cloud.images);
  out.perceive_ms = res.elapsed_ms;
  // the same rules on the labelled objects' points
  cv::Mat objects(cloud.labels.size(), CV_32SC1);
  for (int v = 0; v < objects.rows; ++v) {
    for (int u = 0; u < objects.cols; ++u) {
      const int o = ObjectOf(cloud.labels.at<int32_t>(v, u));
      objects.at<int32_t>(v, u) = o >= 2 ? o : 0;
    }
  }
  perception::Perceiver oracle(m, cell, assets);
  const perception::Perceiver::Result truth = oracle.ProcessSegmented(frame, cloud.images, objects);
  // and on each visible segment alone: the reference of an object seen as several disjoint parts
  cv::Mat parts(cloud.labels.size(), CV_32SC1);
  for (int v = 0; v < parts.rows; ++v) {
    for (int u = 0; u < parts.cols; ++u) {
      const int32_t label = cloud.labels.at<int32_t>(v, u);
      parts.at<int32_t>(v, u) = ObjectOf(label) >= 2 ? label : 0;
    }
  }
  perception::Perceiver part_oracle(m, cell, assets);
  const perception::Perceiver::Result part_truth = part_oracle.ProcessSegmented(frame, cloud.images, parts);

  // overlaps: instance id x object number, over the pixels with depth
  std::map<uint32_t, std::map<int, int>> overlap;
  std::map<uint32_t, int> instance_px;
  std::map<int, int> object_px;
  std::map<int, std::set<int32_t>> segments;
  std::map<int, std::map<uint32_t, int>> oracle_votes;  // object -> oracle instance id -> pixels
  std::map<uint32_t, std::map<uint32_t, int>> part_votes;  // instance id -> segment oracle's instance id -> pixels
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
  int table_n = 0;
  for (int v = 0; v < objects.rows; ++v) {
    for (int u = 0; u < objects.cols; ++u) {
      const uint16_t raw = cloud.images.depth_mm.at<uint16_t>(v, u);
      if (raw == 0) continue;
      const int32_t label = cloud.labels.at<int32_t>(v, u);
      const int o = ObjectOf(label);
      const uint32_t id = res.labels.at<uint16_t>(v, u);
      if (id != 0) {
        ++overlap[id][o];
        ++instance_px[id];
        if (const uint32_t t = part_truth.labels.at<uint16_t>(v, u); t != 0) ++part_votes[id][t];
      }
      if (o >= 2) {
        ++object_px[o];
        segments[o].insert(label);
        if (const uint32_t t = truth.labels.at<uint16_t>(v, u); t != 0) ++oracle_votes[o][t];
      } else if (o == kTable) {
        const double z = raw * 0.001;
        const Eigen::Vector3d p(z * (u - m.cx) / m.fx, z * (v - m.cy) / m.fy, z);
        sum += p;
        sq += p * p.transpose();
        ++table_n;
      }
    }
  }

  // plane: the perceived one against the least-squares plane through the table's points
  const auto& table = res.snapshot.table();
  if (table.valid() && table_n >= 3) {
    const Eigen::Vector3d c = sum / table_n;
    const Eigen::Matrix3d cov = sq / table_n - c * c.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d n_truth = eig.eigenvectors().col(0);
    const Eigen::Vector3d n(table.normal()[0], table.normal()[1], table.normal()[2]);
    out.plane_angle_deg = std::acos(std::min(1.0, std::abs(n.dot(n_truth)) / n.norm())) * 180.0 / kPi;
    out.plane_offset_mm = std::abs(n.dot(c) / n.norm() - table.d()) * 1000.0;
  }

  out.instances = static_cast<int>(res.snapshot.instances().size());
  for (const auto& [id, by_object] : overlap) {
    int off = 0;
    for (const auto& [o, n] : by_object) off += o < 2 ? n : 0;
    if (2 * off >= instance_px[id]) ++out.false_instances;
  }
  const auto find_instance = [](const SceneSnapshot& s, uint32_t id) -> const SceneInstance* {
    for (const SceneInstance& in : s.instances()) {
      if (in.instance_id() == id) return &in;
    }
    return nullptr;
  };
  // holds(i, o): the instance has at least 20 % of the object, or is mostly the object
  const auto holds = [&](uint32_t id, int o) {
    const auto it = overlap[id].find(o);
    const int n = it == overlap[id].end() ? 0 : it->second;
    return n > 0 && (5 * n >= object_px[o] || 2 * n >= instance_px[id]);
  };
  for (const auto& [o, px] : object_px) {
    ObjectEval e;
    e.object = o;
    e.points = px;
    e.segments = static_cast<int>(segments[o].size());
    uint32_t best = 0;
    int best_n = 0;
    for (const auto& [id, by_object] : overlap) {
      const auto it = by_object.find(o);
      const int n = it == by_object.end() ? 0 : it->second;
      if (2 * n >= instance_px[id]) ++e.instances;
      if (!holds(id, o)) continue;
      e.covered = true;
      for (const auto& [other, unused] : object_px) e.merged |= other != o && holds(id, other);
      if (n > best_n) best_n = n, best = id;
    }
    e.count_right = e.covered && !e.merged && (e.instances == 1 || e.instances == e.segments);
    uint32_t oracle_id = 0;
    int votes = 0;
    for (const auto& [t, n] : oracle_votes[o]) {
      if (n > votes) votes = n, oracle_id = t;
    }
    const SceneInstance* mine = find_instance(res.snapshot, best);
    const SceneInstance* ref = find_instance(truth.snapshot, oracle_id);
    if (e.instances > 1 && e.segments > 1) {  // one instance per segment: the matched one against its segment
      uint32_t part = 0;
      int part_n = 0;
      for (const auto& [t, n] : part_votes[best]) {
        if (n > part_n) part_n = n, part = t;
      }
      ref = find_instance(part_truth.snapshot, part);
    }
    const SceneInstance* whole = find_instance(truth.snapshot, oracle_id);
    if (whole != nullptr) e.colour_of_labels = whole->color().name().to_string();
    if (mine != nullptr) {
      e.colour = mine->color().name().to_string();
      for (const auto& t : mine->color().top()) {
        char buf[48];
        std::snprintf(buf, sizeof(buf), "%s%s %.2f", e.colour_scores.empty() ? "" : ", ", t.name().to_string().c_str(),
                      t.score());
        e.colour_scores += buf;
      }
      e.colour_ambiguous = mine->color().ambiguous();
      e.category = BestCategory(*mine);
      e.asset = mine->categories().empty() ? std::string(kUnknownAsset) : mine->categories().front().asset().to_string();
      e.asset_score = mine->categories().empty() ? 1.0 : mine->categories().front().score();
      if (ref != nullptr) {
        e.centre_error_mm = (Centre(*mine) - Centre(*ref)).norm() * 1000.0;
        double worst = 0;
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(mine->size()[k] - ref->size()[k]));
        e.size_error_mm = worst * 1000.0;
      }
    }
    if (labels != nullptr) {
      const auto it = labels->colours.find(o);
      if (it != labels->colours.end()) {
        e.expected_colour = it->second;
        if (it->second != "ambiguous") e.colour_right = mine != nullptr && e.colour == it->second;
      }
    }
    out.objects.push_back(e);
  }
  if (overlay) {
    // the overlay, and beside it the plain colour image with each labelled object's number, to
    // write down what colour a person sees
    cv::Mat plain = cloud.images.bgr.clone();
    for (const auto& [o, votes] : oracle_votes) {
      const SceneInstance* ref = nullptr;
      uint32_t id = 0;
      int most = 0;
      for (const auto& [t, n] : votes) {
        if (n > most) most = n, id = t;
      }
      ref = find_instance(truth.snapshot, id);
      if (ref == nullptr) continue;
      const cv::Point at((ref->box().x0() + ref->box().x1()) / 2, ref->box().y0() - 4);
      cv::putText(plain, std::to_string(o), at, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3);
      cv::putText(plain, std::to_string(o), at, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1);
    }
    cv::hconcat(PerceptionOverlay(cloud.images.bgr, res, cell, m), plain, out.overlay);
  }
  return out;
}

EvalSummary Summarise(const std::vector<CloudEval>& clouds) {
  EvalSummary s;
  std::vector<double> times;
  for (const CloudEval& c : clouds) {
    ++s.clouds;
    s.false_instances += c.false_instances;
    times.push_back(c.perceive_ms);
    if (c.plane_angle_deg) {
      ++s.planes;
      s.planes_within_half_deg += *c.plane_angle_deg <= 0.5 ? 1 : 0;
      s.worst_plane_deg = std::max(s.worst_plane_deg, *c.plane_angle_deg);
    }
    for (const ObjectEval& o : c.objects) {
      ++s.objects;
      s.count_right += o.count_right ? 1 : 0;
      s.merged += o.merged ? 1 : 0;
      if (o.centre_error_mm) {
        ++s.centres;
        s.centre_within_10mm += *o.centre_error_mm <= 10.0 ? 1 : 0;
        s.worst_centre_mm = std::max(s.worst_centre_mm, *o.centre_error_mm);
      }
      if (o.colour_right) {
        ++s.colours_judged;
        s.colours_right += *o.colour_right ? 1 : 0;
      }
    }
  }
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    s.perceive_ms_p50 = times[times.size() / 2];
    s.perceive_ms_max = times.back();
  }
  return s;
}

nlohmann::json ToJson(const CloudEval& c) {
  nlohmann::json j = {{"file", c.file},           {"name", c.name},
                      {"kind", c.kind},           {"instances", c.instances},
                      {"false_instances", c.false_instances}, {"read_ms", c.read_ms},
                      {"perceive_ms", c.perceive_ms}};
  j["plane_angle_deg"] = c.plane_angle_deg ? nlohmann::json(*c.plane_angle_deg) : nlohmann::json(nullptr);
  j["plane_offset_mm"] = c.plane_offset_mm ? nlohmann::json(*c.plane_offset_mm) : nlohmann::json(nullptr);
  j["objects"] = nlohmann::json::array();
  for (const ObjectEval& o : c.objects) {
    nlohmann::json e = {{"object", o.object},
                        {"segments", o.segments},
                        {"points", o.points},
                        {"instances", o.instances},
                        {"merged", o.merged},
                        {"covered", o.covered},
                        {"count_right", o.count_right},
                        {"colour", o.colour},
                        {"colour_scores", o.colour_scores},
                        {"colour_ambiguous", o.colour_ambiguous},
                        {"colour_of_labels", o.colour_of_labels},
                        {"expected_colour", o.expected_colour},
                        {"category", o.category}};
    e["centre_error_mm"] = o.centre_error_mm ? nlohmann::json(*o.centre_error_mm) : nlohmann::json(nullptr);
    e["size_error_mm"] = o.size_error_mm ? nlohmann::json(*o.size_error_mm) : nlohmann::json(nullptr);
    e["colour_right"] = o.colour_right ? nlohmann::json(*o.colour_right) : nlohmann::json(nullptr);
    j["objects"].push_back(e);
  }
  return j;
}

nlohmann::json ToJson(const EvalSummary& s) {
  return {{"clouds", s.clouds},
          {"objects", s.objects},
          {"count_right", s.count_right},
          {"merged", s.merged},
          {"centres", s.centres},
          {"centre_within_10mm", s.centre_within_10mm},
          {"worst_centre_mm", s.worst_centre_mm},
          {"planes", s.planes},
          {"planes_within_half_deg", s.planes_within_half_deg},
          {"worst_plane_deg", s.worst_plane_deg},
          {"colours_judged", s.colours_judged},
          {"colours_right", s.colours_right},
          {"false_instances", s.false_instances},
          {"perceive_ms_p50", s.perceive_ms_p50},
          {"perceive_ms_max", s.perceive_ms_max}};
}

std::string EvalMarkdown(const std::vector<CloudEval>& clouds) {
  std::string md;
  md += "| cloud | kind | plane deg | plane mm | instances | false | ms |\n|---|---|---|---|---|---|---|\n";
  for (const CloudEval& c : clouds) {
    char row[256];
    std::snprintf(row, sizeof(row), "| %s | %s | %s | %s | %d | %d | %.1f |\n", c.name.c_str(), c.kind.c_str(),
                  Num(c.plane_angle_deg, "%.2f").c_str(), Num(c.plane_offset_mm).c_str(), c.instances,
                  c.false_instances, c.perceive_ms);
    md += row;
  }
  md += "\n| cloud | object | segments | points | instances | merged | count | centre mm | size mm | colour | "
        "of labels | expected | category |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CloudEval& c : clouds) {
    for (const ObjectEval& o : c.objects) {
      char row[512];
      std::snprintf(row, sizeof(row), "| %s | %d | %d | %d | %d | %s | %s | %s | %s | %s%s | %s | %s | %s |\n",
                    c.name.c_str(), o.object, o.segments, o.points, o.instances, o.merged ? "yes" : "no",
                    o.count_right ? "right" : "**wrong**", Num(o.centre_error_mm).c_str(), Num(o.size_error_mm).c_str(),
                    o.colour.empty() ? "-" : (o.colour + (o.colour_ambiguous ? " (ambiguous: " : " (") + o.colour_scores + ")").c_str(),
                    o.colour_right && !*o.colour_right ? " **wrong**" : "", o.colour_of_labels.c_str(),
                    o.expected_colour.empty() ? "-" : o.expected_colour.c_str(),
                    o.category.empty() ? "-" : o.category.c_str());
      md += row;
    }
  }
  // per kind
  std::map<std::string, std::vector<CloudEval>> by_kind;
  for (const CloudEval& c : clouds) by_kind[c.kind.empty() ? "-" : c.kind].push_back(c);
  md += "\n| kind | clouds | objects | count right | merged | centre <= 10 mm | colour right |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const auto& [kind, cs] : by_kind) {
    const EvalSummary s = Summarise(cs);
    md += "| " + kind + " | " + std::to_string(s.clouds) + " | " + std::to_string(s.objects) + " | " +
          Pct(s.count_right, s.objects) + " | " + std::to_string(s.merged) + " | " + Pct(s.centre_within_10mm, s.centres) +
          " | " + Pct(s.colours_right, s.colours_judged) + " |\n";
  }
  const EvalSummary s = Summarise(clouds);
  char tail[1024];
  std::snprintf(tail, sizeof(tail),
                "\n| measure | result | target |\n|---|---|---|\n"
                "| right instance count | %s | 95 %% of objects |\n"
                "| box centre within 10 mm | %s (worst %.1f mm) | every object |\n"
                "| plane within 0.5 deg | %s (worst %.2f deg) | every cloud |\n"
                "| colour right (unambiguous) | %s | 90 %% |\n"
                "| perception per frame | p50 %.1f ms, max %.1f ms | under 50 ms |\n"
                "| instances on no object | %d | - |\n",
                Pct(s.count_right, s.objects).c_str(), Pct(s.centre_within_10mm, s.centres).c_str(), s.worst_centre_mm,
                Pct(s.planes_within_half_deg, s.planes).c_str(), s.worst_plane_deg,
                Pct(s.colours_right, s.colours_judged).c_str(), s.perceive_ms_p50, s.perceive_ms_max,
                s.false_instances);
  md += tail;
  return md;
}

}  // namespace groundcell::render
