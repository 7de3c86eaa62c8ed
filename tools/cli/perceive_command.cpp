// groundcell perceive SCENE_DIR [--out DIR]: perception on every frame of a scene (rendered from
// its truth when it lists no frames); snapshots, overlays and, with truth, scores.
#include <cstdio>
#include <filesystem>
#include <regex>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.hpp"
#include "gc_records_enums.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/ids.hpp"
#include "overlay.hpp"
#include "perception_core.hpp"
#include "render.hpp"
#include "score.hpp"

namespace fs = std::filesystem;

namespace groundcell::cli {
namespace {

std::string Numbered(const char* stem, uint32_t index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%04u.%s", stem, index, ext);
  return name;
}

std::string EncodePng(const cv::Mat& m, const std::string& path) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", m, buf)) throw Error("cannot encode " + path + " as PNG");
  return std::string(buf.begin(), buf.end());
}

/** Removes snapshot_/overlay_ files of an earlier run with more frames. */
void RemoveStale(const fs::path& out, size_t frames) {
  static const std::regex output_name(R"((snapshot|overlay)_(\d{4})\.(json|png))");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, m, output_name) && std::stoul(m[2].str()) >= frames) fs::remove(e.path(), ec);
  }
}

void PrintScores(const char* what, const render::PerceptionScores& s) {
  auto pct = [](const std::optional<double>& v) { return v ? *v * 100.0 : -1.0; };
  auto num = [](const std::optional<double>& v) { return v ? *v : -1.0; };
  std::printf(
      "  %s: matched %zu of %d objects (%d instances); box IoU %.2f, recall@0.5 %.0f%%, mask IoU %.2f; "
      "position %.1f mm, yaw %.1f deg; colour %.0f%%, category %.0f%%, occupancy %.0f%%",
      what, s.matches.size(), s.truth_objects, s.perceived_instances, num(s.BoxIouMean()), pct(s.RecallAtIou05()),
      num(s.MaskIouMean()), num(s.PositionErrorMeanMm()), num(s.YawErrorMeanDeg()), pct(s.Color().Rate()),
      pct(s.Category().Rate()), pct(s.occupancy.Rate()));
  for (const auto& [frame, t] : s.relations) {
    std::printf(", relations %s %d/%d", std::string(idl::kFrameKindNames[static_cast<size_t>(frame)]).c_str(),
                t.correct, t.total);
  }
  std::printf("\n");
}

}  // namespace

int Perceive(const PerceiveOptions& o) {
  render::LoadedScene in;
  fs::path out;
  bool out_is_new = false;
  try {
    in = render::LoadSceneDir(o.scene_dir);
    out = fs::absolute(o.out_dir.empty() ? fs::path(o.scene_dir) / "perceive" : fs::path(o.out_dir)).lexically_normal();
    std::error_code ec;
    out_is_new = !fs::exists(out, ec);
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) {
      throw Error("cannot create the output directory " + out.string() + ": " +
                  (ec ? ec.message() : std::string("not a directory")));
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell perceive: %s\n", e.what());
    return 2;
  }
  FramesManifest manifest;
  std::vector<perception::FrameImages> frames;
  try {
    // every frame read first: an unusable one is bad input, and leaves no output directory behind
    manifest = render::EnsureFrames(in.scene, in.cell, in.assets, (out / "frames").string());
    for (const ManifestFrame& f : manifest.frames) frames.push_back(perception::ReadFrame(f, manifest));
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell perceive: %s\n", e.what());
    std::error_code ec;
    if (out_is_new) fs::remove_all(out, ec);
    return 2;
  }
  try {
    // perceive every frame first: a failure writes nothing
    perception::Perceiver perceiver(manifest, in.cell, in.assets);
    std::vector<perception::Perceiver::Result> results;
    std::vector<cv::Mat> images;
    for (size_t i = 0; i < manifest.frames.size(); ++i) {
      const ManifestFrame& f = manifest.frames[i];
      const perception::FrameImages& frame = frames[i];
      results.push_back(perceiver.Process(f, frame));
      // the fields a mesh's perception node would set: no transport here, so arrival = event time
      SceneSnapshot& snap = results.back().snapshot;
      snap.id(DeriveRecordId("SceneSnapshot", 0, in.scene.name + "/" + std::to_string(f.index)));
      snap.scene(in.scene.name);
      snap.arrival_time_s(snap.event_time_s());
      images.push_back(frame.bgr);
      const SceneSnapshot& s = results.back().snapshot;
      std::printf("frame %u at %.2f s: %zu instances, %zu relations, %zu fixtures (%.0f ms)%s%s\n", f.index, f.at_s,
                  s.instances().size(), s.relations().size(), s.fixtures().size(), results.back().elapsed_ms,
                  s.error().size() == 0 ? "" : ": ", s.error().to_string().c_str());
    }
    const bool scored = in.scene.has_truth && std::all_of(manifest.frames.begin(), manifest.frames.end(),
                                                          [](const ManifestFrame& f) { return !f.truth.empty(); });
    std::vector<render::PerceptionScores> scores;
    if (scored) {
      for (size_t i = 0; i < manifest.frames.size(); ++i) {
        const ManifestFrame& f = manifest.frames[i];
        const cv::Mat truth = cv::imread(f.truth, cv::IMREAD_UNCHANGED);
        if (truth.empty()) throw Error(f.truth + ": cannot read the truth image");
        scores.push_back(render::ScorePerception(render::SceneAfterEvents(in.scene, f.index), in.cell, in.assets, truth,
                                                 results[i].snapshot, results[i].labels));
      }
    }
    for (size_t i = 0; i < results.size(); ++i) {
      const uint32_t index = manifest.frames[i].index;
      WriteFileAtomic((out / Numbered("snapshot", index, "json")).string(),
                      idl::ToJson(results[i].snapshot).dump(2) + "\n");
      const std::string overlay = (out / Numbered("overlay", index, "png")).string();
      WriteFileAtomic(overlay, EncodePng(render::PerceptionOverlay(images[i], results[i], in.cell, manifest), overlay));
    }
    RemoveStale(out, results.size());
    std::error_code ec;
    fs::remove(out / "scores.json", ec);
    if (scored) {
      nlohmann::json j;
      j["scene"] = in.scene.name;
      j["frames"] = nlohmann::json::array();
      for (size_t i = 0; i < scores.size(); ++i) {
        j["frames"].push_back(
            {{"index", manifest.frames[i].index}, {"at_s", manifest.frames[i].at_s}, {"scores", ToJson(scores[i])}});
        PrintScores(("frame " + std::to_string(manifest.frames[i].index)).c_str(), scores[i]);
      }
      const render::PerceptionScores all = render::CombineScores(scores);
      j["overall"] = ToJson(all);
      if (scores.size() > 1) PrintScores("overall", all);
      WriteFileAtomic((out / "scores.json").string(), j.dump(2) + "\n");
    } else {
      std::printf("  no truth images: not scored\n");
    }
    std::printf("wrote %zu snapshot%s and overlay%s%s to %s\n", results.size(), results.size() == 1 ? "" : "s",
                results.size() == 1 ? "" : "s", scored ? " and scores.json" : "", out.string().c_str());
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell perceive: %s\n", e.what());
    return 1;
  }
}

}  // namespace groundcell::cli
