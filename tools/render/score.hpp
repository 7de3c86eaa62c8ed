// The perception scorer: compares what perception reported for one frame (a SceneSnapshot and
// its instance-label image) with the truth the frame was rendered from (the scene at that time
// and the renderer's truth-id image). Instances are matched to truth objects by mask IoU; then
// boxes, masks, 3D positions, yaw, colour, category, relations and fixture occupancy are scored.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/scene_config.hpp"

namespace groundcell::render {

/** A perceived instance and a truth object are matched when their masks overlap at least this much. */
constexpr double kMatchMaskIou = 0.3;
/** A truth object counts for recall when at least this many of its pixels are visible (or it is matched). */
constexpr int kMinVisiblePixels = 20;
/** A fixture whose bore opening is less visible than this is occluded in truth. */
constexpr double kOccludedBelow = 0.5;

/** correct of total; rate is empty when total is 0. */
struct Tally {
  int correct = 0;
  int total = 0;
  std::optional<double> Rate() const;
  void Add(bool ok) {
    ++total;
    correct += ok ? 1 : 0;
  }
};

/** One perceived instance matched to one truth object. */
struct InstanceMatch {
  uint32_t instance_id = 0;
  std::string truth_id;
  double mask_iou = 0;
  double box_iou = 0;
  std::optional<double> position_error_mm;  // empty: no valid base-frame pose perceived
  std::optional<double> yaw_error_deg;      // empty: rotationally symmetric asset, or no pose
  std::string perceived_color, truth_color;
  std::string perceived_asset, truth_asset;  // perceived: the top CategoryScore
  bool color_correct = false;
  bool category_correct = false;
};

/** The truth of one cell fixture in one frame. */
struct TruthFixture {
  std::string label;
  bool occupied = false;
  std::string occupant;              // object id, "unknown_object", or "" when empty
  double bore_visible_fraction = 0;  // of the bore opening, from the truth image
  bool occluded = false;             // bore_visible_fraction < kOccludedBelow
};

struct FixtureScore {
  TruthFixture truth;
  OccupancyState perceived = OCCUPANCY_STATE_UNKNOWN;  // unknown also when the snapshot lacks it
  bool correct = false;
};

/** A snapshot relation the truth disagrees with. */
struct RelationMiss {
  RelationKind kind = RELATION_KIND_NONE;
  FrameKind frame = FRAME_KIND_NONE;
  uint32_t subject = 0, anchor = 0;
  bool perceived = false;
  double perceived_value_m = 0;
  double truth_value_m = 0;
};

struct PerceptionScores {
  int truth_objects = 0;        // truth objects that count for recall
  int perceived_instances = 0;  // instances of the snapshot
  int recalled = 0;             // truth objects matched with box IoU >= 0.5
  std::vector<InstanceMatch> matches;
  std::vector<std::string> unmatched_truth;  // counted truth objects no instance matched
  std::vector<uint32_t> unmatched_instances;
  /** Perceived instance_id -> truth object id, for every matched instance. */
  std::map<uint32_t, std::string> instance_to_truth;
  std::map<FrameKind, Tally> relations;  // per frame kind: snapshot relations whose truth agrees
  std::vector<RelationMiss> relation_misses;
  std::vector<FixtureScore> fixtures;
  Tally occupancy;

  std::optional<double> BoxIouMean() const;
  std::optional<double> MaskIouMean() const;
  std::optional<double> RecallAtIou05() const;
  std::optional<double> Precision() const;
  std::optional<double> PositionErrorMeanMm() const;
  std::optional<double> PositionErrorMaxMm() const;
  std::optional<double> YawErrorMeanDeg() const;
  Tally Color() const;
  Tally Category() const;
};

/**
 * Scores one frame. `scene` is the truth at the frame's time (events applied, SceneAtTime);
 * `truth_image` the renderer's truth ids of that frame; `labels` the perceived instance labels
 * (CV_16UC1, value = instance_id, 0 = none), the size of the truth image. Throws Error when the
 * images do not fit the cell's first camera.
 */
PerceptionScores ScorePerception(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                                 const cv::Mat& truth_image, const SceneSnapshot& snapshot, const cv::Mat& labels);

/** Every fixture of the cell as the truth has it in this frame (occupancy, occlusion). */
std::vector<TruthFixture> TruthFixtures(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                                        const cv::Mat& truth_image);

/** Sums the scores of several frames (matches, counts and tallies; means recomputed). */
PerceptionScores CombineScores(const std::vector<PerceptionScores>& frames);

/**
 * Yaw symmetry of an asset about its z axis: 0 for rotationally symmetric (coaxial cylinders:
 * yaw is not scored), else n such that a turn by 360/n degrees maps its geometry onto itself.
 */
int YawSymmetryOrder(const Asset& asset);

/** The palette name of a truth object's colour: its own name, or the nearest palette colour. */
std::string TruthColorName(const SceneObject& object);

nlohmann::json ToJson(const PerceptionScores& scores);

}  // namespace groundcell::render
