// Benchmark (not a test): perception of one 640 x 480 RGB-D frame, against baselines measured in
// the same run on the same frame.
//
//   frames     real-laptop-box (scenes/, a real Kinect pair, uncalibrated) and a synthetic frame
//              of the default cell rendered by tools/render (two blue brackets, a red cap, a peg
//              in socket A, an occluder; calibrated, so fixtures and base-frame relations run too)
//   perceive   Perceiver::Process: the whole snapshot (plane, clusters, instances, fixtures,
//              relations); one Perceiver per frame kind, so tracking is in the loop as in service
//   baselines  read: cv::imread of the rgb + depth pair (real frame only)
//              bare: back-projecting every depth pixel into a pcl::PointCloud and one plain
//              pcl::SACSegmentation plane fit on that full cloud (1 cm, as perception uses)
//
//   gc-bench-perception [--runs N] [--perceive-only]   (N >= 50, default 100)
//
// --perceive-only skips the baselines (for profiling perception alone, e.g. under perf record).
// Prints a Markdown table of p50 / p95 / max per frame and step, and perceive / bare ratios.
// Target: perceive p50 and p95 <= 50 ms per frame.
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/scene_config.hpp"
#include "perception_core.hpp"
#include "render.hpp"

namespace {

using groundcell::FramesManifest;
using groundcell::perception::FrameImages;
using groundcell::perception::Perceiver;

struct Stats {
  double p50 = 0, p95 = 0, max = 0;
};

Stats Summarize(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) {
    return ms[std::min(ms.size() - 1, static_cast<size_t>(q * static_cast<double>(ms.size())))];
  };
  return {at(0.50), at(0.95), ms.back()};
}

std::vector<double> Time(int runs, const std::function<void()>& fn) {
  fn();  // warm-up: page faults, first allocations
  std::vector<double> ms;
  ms.reserve(runs);
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return ms;
}

/** Back-project every depth pixel, then one plain RANSAC plane on the full cloud. */
size_t BarePlane(const FrameImages& f, const FramesManifest& m) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(static_cast<size_t>(f.depth_mm.total()));
  for (int v = 0; v < f.depth_mm.rows; ++v) {
    const auto* row = f.depth_mm.ptr<uint16_t>(v);
    for (int u = 0; u < f.depth_mm.cols; ++u) {
      if (row[u] == 0) continue;
      const float z = row[u] * 0.001f;
      cloud->push_back(
          pcl::PointXYZ(static_cast<float>((u - m.cx) / m.fx) * z, static_cast<float>((v - m.cy) / m.fy) * z, z));
    }
  }
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.01);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coef;
  seg.segment(inliers, coef);
  return inliers.indices.size();
}

/** The synthetic frame: a scene of the default cell rendered as the suites' frames are. */
FrameImages SyntheticFrame(const groundcell::CellConfig& cell, const groundcell::AssetLibrary& assets,
                           FramesManifest& m) {
  groundcell::SceneConfig s;
  s.name = "bench-synthetic";
  s.dir = groundcell::SourceRoot() + "/scenes";
  s.cell_file = cell.file;
  s.has_truth = true;
  auto object = [&](const std::string& id, const std::string& asset, const std::string& colour, double x, double y,
                    double yaw_deg) {
    groundcell::SceneObject o;
    o.id = id;
    o.asset = asset;
    o.color = colour;
    o.rgb = *groundcell::PaletteColor(colour);
    o.pose.xyz = {x, y, 0};
    o.pose.rotation = Eigen::AngleAxisd(yaw_deg * 3.14159265358979323846 / 180, Eigen::Vector3d::UnitZ());
    s.objects.push_back(o);
  };
  object("bracket-1", "bracket_slotted", "blue", 0.40, 0.15, 30);
  object("bracket-2", "bracket_slotted", "blue", 0.42, -0.12, -10);
  object("cap-1", "cap", "red", 0.50, -0.02, 0);
  object("peg-1", "peg_round", "green", 0.65, -0.20, 0);
  groundcell::FixtureState a;
  a.label = "A";
  a.occupancy = groundcell::FixtureState::Occupancy::kObject;
  a.occupied_by = "peg-1";
  s.fixtures.push_back(a);
  groundcell::Occluder occ;
  occ.box = {0.10, 0.10, 0.02};
  occ.pose.xyz = {0.55, -0.20, 0.30};
  s.occluders.push_back(occ);
  const groundcell::CameraConfig& cam = cell.cameras.front();
  m.recording = s.name;
  m.cell_file = cell.file;
  groundcell::UseCamera(m, cam);
  m.calibrated = true;
  m.frames.resize(1);
  const groundcell::render::RenderedFrame r = groundcell::render::RenderState(s, cell, assets, 0.0, 0);
  return {r.bgr, r.depth_mm};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 100;
  bool perceive_only = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--perceive-only") == 0) {
      perceive_only = true;
    } else {
      std::fprintf(stderr, "usage: gc-bench-perception [--runs N] [--perceive-only]\n");
      return 2;
    }
  }
  if (runs < 50) {
    std::fprintf(stderr, "gc-bench-perception: need --runs >= 50\n");
    return 2;
  }
  try {
    const groundcell::AssetLibrary assets = groundcell::LoadAssetLibrary(groundcell::DefaultAssetDir());
    const groundcell::CellConfig cell = groundcell::LoadCell(groundcell::DefaultCellFile());
    const groundcell::SceneConfig real_scene =
        groundcell::LoadScene(groundcell::SourceRoot() + "/scenes/real-laptop-box", assets);
    const FramesManifest real = groundcell::ManifestFromScene(real_scene, cell);
    const FrameImages real_frame = groundcell::perception::ReadFrame(real.frames[0], real);
    FramesManifest synth;
    const FrameImages synth_frame = SyntheticFrame(cell, assets, synth);

    struct Row {
      std::string frame, step;
      Stats s;
      std::string note;
    };
    std::vector<Row> rows;
    std::vector<std::string> ratios;
    auto bench = [&](const std::string& name, const FramesManifest& m, const FrameImages& f, bool read) {
      Perceiver p(m, cell, assets);
      size_t instances = 0;
      const Stats perceive =
          Summarize(Time(runs, [&] { instances = p.Process(m.frames[0], f).snapshot.instances().size(); }));
      rows.push_back({name, "perceive", perceive, std::to_string(instances) + " instances"});
      if (perceive_only) return perceive;
      size_t inliers = 0;
      const Stats bare = Summarize(Time(runs, [&] { inliers = BarePlane(f, m); }));
      rows.push_back({name, "bare", bare, std::to_string(inliers) + " plane inliers"});
      std::string vs_read = "-";
      if (read) {
        const Stats rd = Summarize(Time(runs, [&] {
          const FrameImages again = groundcell::perception::ReadFrame(m.frames[0], m);
          (void)again;
        }));
        rows.push_back({name, "read", rd, "cv::imread of rgb + depth"});
        char r[64];
        std::snprintf(r, sizeof r, "%.1f / %.1f", perceive.p50 / rd.p50, perceive.p95 / rd.p95);
        vs_read = r;
      }
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %s |", name.c_str(), perceive.p50 / bare.p50,
                    perceive.p95 / bare.p95, vs_read.c_str());
      ratios.emplace_back(line);
      return perceive;
    };
    const Stats sr = bench("real-laptop-box", real, real_frame, true);
    const Stats ss = bench("synthetic", synth, synth_frame, false);

    std::printf("perception of one 640 x 480 RGB-D frame, %d runs each (ms)\n\n", runs);
    std::printf("| frame | step | p50 ms | p95 ms | max ms | note |\n|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      std::printf("| %s | %s | %.2f | %.2f | %.2f | %s |\n", r.frame.c_str(), r.step.c_str(), r.s.p50, r.s.p95, r.s.max,
                  r.note.c_str());
    }
    if (!ratios.empty()) {
      std::printf(
          "\n| frame | perceive / bare, p50 | perceive / bare, p95 | perceive / read, p50 / p95 "
          "|\n|---|---|---|---|\n");
      for (const auto& l : ratios) std::printf("%s\n", l.c_str());
    }
    const bool met = sr.p50 <= 50 && sr.p95 <= 50 && ss.p50 <= 50 && ss.p95 <= 50;
    std::printf("\ntarget perceive p50 and p95 <= 50 ms: %s\n", met ? "met" : "NOT met");
    std::string json;
    for (const Row& r : rows) {
      char b[256];
      std::snprintf(b, sizeof b, "%s{\"frame\":\"%s\",\"step\":\"%s\",\"ms\":{\"p50\":%.3f,\"p95\":%.3f,\"max\":%.3f}}",
                    json.empty() ? "" : ",", r.frame.c_str(), r.step.c_str(), r.s.p50, r.s.p95, r.s.max);
      json += b;
    }
    std::printf("\n{\"bench\":\"perception\",\"runs\":%d,\"rows\":[%s],\"target_met\":%s}\n", runs, json.c_str(),
                met ? "true" : "false");
    return met ? 0 : 1;
  } catch (const groundcell::Error& e) {
    std::fprintf(stderr, "gc-bench-perception: %s\n", e.what());
    return 2;
  }
}
