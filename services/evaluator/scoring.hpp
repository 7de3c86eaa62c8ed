// The evaluator's geometry (its own code, Eigen only): goal predicates on the simulated end state
// and the closest approach of the executed paths to an avoided entity.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "evaluator_core.hpp"

namespace groundcell::evaluator {

/** A QuantityValue JSON of a length in metres; 0 when it has no value. */
double LengthOf(const nlohmann::json& quantity);

/** A Pose3 JSON ({position, orientation (x y z w), valid}) as a rigid transform. */
Eigen::Isometry3d PoseOf(const nlohmann::json& pose);

/**
 * Scores BoundGoal `goal` (JSON) on the final execution record `executed` (its end_state,
 * held_instance), with `assets_of` the asset of each bound instance, the cell's fixtures and the
 * asset library.
 */
Score ScoreGoal(const nlohmann::json& goal, const nlohmann::json& executed,
                const std::map<uint32_t, std::string>& assets_of, const CellConfig& cell, const AssetLibrary& assets);

/**
 * The closest distance (m) of any point of `points` to the box of instance `box` (a SceneInstance
 * JSON: pose, size), counting `radius` around each point; negative inside.
 */
double ClosestApproach(const std::vector<Eigen::Vector3d>& points, double radius, const nlohmann::json& box);

}  // namespace groundcell::evaluator
