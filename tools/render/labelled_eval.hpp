// Scoring perception against labelled organised clouds (a `label` field per point: 0 = no depth,
// 1..9 = the supporting table, 10 k .. 10 k + 9 = the visible segments of object k, k >= 2; the
// mOSD convention, docs/perception-eval.md). Per object: how many instances it became and whether
// it was merged with another, the box centre and size against the same box rule applied to its
// labelled points, the colour name; per cloud: the plane against a least-squares fit through the
// table's points, instances on no object, and the time of a frame.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "perception_core.hpp"

namespace groundcell::render {

/** What a person sees in a cloud's colour image, written down per cloud (docs/formats/cloud-labels.md). */
struct CloudLabels {
  std::string kind;                       // e.g. "boxes", "stacked boxes"
  std::map<int, std::string> colours;     // object number -> palette name, or "ambiguous"
  std::map<int, std::string> notes;       // object number -> what it is
};

/** cloud stem -> labels; loaded strictly (ConfigError naming file, line and key). */
std::map<std::string, CloudLabels> LoadCloudLabels(const std::string& file);

struct ObjectEval {
  int object = 0;                 // label / 10
  int segments = 0;               // distinct labels of the object (disjoint visible parts)
  int points = 0;                 // labelled points with depth
  int instances = 0;              // perceived instances mostly (>= 50 %) on this object
  bool merged = false;            // an instance holding it also holds another object
  bool covered = false;           // some instance holds it (>= 20 % of its points, or mostly it)
  bool count_right = false;       // covered, not merged, and 1 instance (or one per segment)
  std::optional<double> centre_error_mm;  // matched instance's box centre against the labelled points' box
  std::optional<double> size_error_mm;    // largest of its length, width, height differences
  std::string colour;             // of the matched instance
  std::string colour_scores;      // its top three names with their scores
  bool colour_ambiguous = false;
  std::string colour_of_labels;   // the colour rule applied to the labelled points
  std::string expected_colour;    // CloudLabels ("" = not written down, "ambiguous" = not judged)
  std::optional<bool> colour_right;  // only when an unambiguous colour is written down
  std::string category;           // best category of the matched instance with its score ("unknown 1.00" when none fits)
  std::string asset;              // that category's asset name, or "unknown"
  double asset_score = 0;
};

struct CloudEval {
  std::string file, name, kind;
  std::optional<double> plane_angle_deg;  // perceived normal against the table points' fit
  std::optional<double> plane_offset_mm;  // perceived height of the table points' centroid
  int instances = 0;
  int false_instances = 0;  // instances mostly on the table or on no labelled point
  std::vector<ObjectEval> objects;
  double read_ms = 0, perceive_ms = 0;
  cv::Mat overlay;  // BGR, when asked for
};

/**
 * Reads and perceives one labelled cloud (uncalibrated: camera-frame results, intrinsics fitted
 * from the cloud) and scores it. Throws Error naming the file when it cannot be read or has no
 * labels. With `overlay`, CloudEval::overlay gets the frame with the instances drawn beside the
 * plain image with each labelled object's number. Writes nothing.
 */
CloudEval EvaluateLabelledCloud(const std::string& pcd, const CellConfig& cell, const AssetLibrary& assets,
                                const CloudLabels* labels, bool overlay = false,
                                perception::PerceiverOptions options = {});

/** Totals over clouds: the targets as rates (docs/perception-eval.md). */
struct EvalSummary {
  int clouds = 0, objects = 0, count_right = 0, merged = 0, centre_within_10mm = 0, centres = 0;
  int planes = 0, planes_within_half_deg = 0, colours_judged = 0, colours_right = 0, false_instances = 0;
  double worst_centre_mm = 0, worst_plane_deg = 0, perceive_ms_p50 = 0, perceive_ms_max = 0;
};
EvalSummary Summarise(const std::vector<CloudEval>& clouds);

nlohmann::json ToJson(const CloudEval& c);
nlohmann::json ToJson(const EvalSummary& s);

/** The per-object table, a per-kind table and the summary against the targets, as Markdown. */
std::string EvalMarkdown(const std::vector<CloudEval>& clouds);

}  // namespace groundcell::render
