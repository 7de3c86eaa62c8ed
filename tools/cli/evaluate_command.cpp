// groundcell evaluate-clouds DIR [--labels FILE] [--out DIR]: perception scored against labelled
// organised clouds (tools/render/labelled_eval.hpp); the table on stdout, files with --out.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "labelled_eval.hpp"

namespace fs = std::filesystem;

namespace groundcell::cli {

int EvaluateClouds(const EvaluateCloudsOptions& o) {
  std::vector<std::string> clouds;
  std::map<std::string, render::CloudLabels> labels;
  CellConfig cell;
  AssetLibrary assets;
  try {
    std::error_code ec;
    if (!fs::is_directory(o.dir, ec)) throw Error(o.dir + ": no such directory");
    for (const auto& e : fs::directory_iterator(o.dir)) {
      if (e.is_regular_file() && e.path().extension() == ".pcd") clouds.push_back(e.path().string());
    }
    if (clouds.empty()) throw Error(o.dir + ": no .pcd clouds in the directory");
    // learn2 before learn10: numbers in names compare as numbers
    std::sort(clouds.begin(), clouds.end(), [](const std::string& a, const std::string& b) {
      const std::string sa = fs::path(a).stem().string(), sb = fs::path(b).stem().string();
      const size_t da = sa.find_first_of("0123456789"), db = sb.find_first_of("0123456789");
      if (da != std::string::npos && db != std::string::npos && sa.substr(0, da) == sb.substr(0, db)) {
        const std::string na = sa.substr(da), nb = sb.substr(db);
        if (na.size() != nb.size()) return na.size() < nb.size();
      }
      return sa < sb;
    });
    if (!o.labels_file.empty()) {
      labels = render::LoadCloudLabels(o.labels_file);
      for (const auto& [name, unused] : labels) {
        const bool found = std::any_of(clouds.begin(), clouds.end(),
                                       [&](const std::string& c) { return fs::path(c).stem().string() == name; });
        if (!found) throw Error(o.labels_file + ": cloud " + name + " is not in " + o.dir);
      }
    }
    cell = LoadCell(DefaultCellFile());
    assets = LoadAssetLibrary(DefaultAssetDir());
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell evaluate-clouds: %s\n", e.what());
    return 2;
  }
  perception::PerceiverOptions options;
  options.segmentation =
      o.segmentation == "euclidean" ? perception::Segmentation::kEuclidean : perception::Segmentation::kLccp;
  // every cloud perceived and scored before anything is written: an unusable one leaves no output
  std::vector<render::CloudEval> results;
  try {
    for (const std::string& c : clouds) {
      const auto it = labels.find(fs::path(c).stem().string());
      results.push_back(render::EvaluateLabelledCloud(c, cell, assets, it == labels.end() ? nullptr : &it->second,
                                                      !o.out_dir.empty(), options));
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell evaluate-clouds: %s\n", e.what());
    return 2;
  }
  const std::string md = render::EvalMarkdown(results);
  std::fputs(md.c_str(), stdout);
  if (o.out_dir.empty()) return 0;
  try {
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (ec || !fs::is_directory(o.out_dir)) throw Error("cannot create the output directory " + o.out_dir);
    nlohmann::json j;
    j["clouds"] = nlohmann::json::array();
    for (const auto& r : results) {
      j["clouds"].push_back(render::ToJson(r));
      const std::string png = (fs::path(o.out_dir) / ("overlay_" + r.name + ".png")).string();
      std::vector<uchar> buf;
      if (!cv::imencode(".png", r.overlay, buf)) throw Error("cannot encode " + png + " as PNG");
      WriteFileAtomic(png, std::string(buf.begin(), buf.end()));
    }
    j["summary"] = render::ToJson(render::Summarise(results));
    WriteFileAtomic((fs::path(o.out_dir) / "scores.json").string(), j.dump(2) + "\n");
    WriteFileAtomic((fs::path(o.out_dir) / "evaluation.md").string(), md);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell evaluate-clouds: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace groundcell::cli
