// What `groundcell run` says about the precondition and geometry gates' work, judged against a
// scene's truth (which the gates never see):
// - skill-precondition violations: preconditions of a proposed chain that are false in the truth
//   (a socket the chain needs empty is occupied, the gripper holds something, the tool is not
//   ready), i.e. what perception got wrong and the proposal inherited;
// - contact geometry: where the held object's insertion feature really is at the projected
//   pre-contact pose (the grasp and pre-contact joint solutions, with the object where the truth
//   has it at the grasp) against where it should be (the offset above the socket's opening along
//   its axis): position error in mm and axis error in degrees.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/scene_config.hpp"
#include "skill_library.hpp"

namespace groundcell::cli {

struct ContactScore {
  double position_error_mm = 0;
  double axis_error_deg = 0;
};

struct ProjectionFacts {
  std::vector<std::string> violations;  // "precontact@1.4: socket_empty(A) is false in the truth (occupied by peg-9)"
  std::optional<ContactScore> contact;
};

/**
 * Judges one case's proposal and projection records (JSON, as the pipeline client decodes them)
 * against the scene truth. `names` maps perceived instance labels to truth object ids.
 */
/**
 * How far the executed TCP path strayed from the planned one: the geometry gate's joint path
 * (`projected.path`, forward kinematics through the cell's arm, joint-space interpolated) against
 * the controller stub's executed TCP points (`executed.tcp_path`, with the cell's seeded
 * execution noise): for each executed point its distance to the nearest planned point.
 */
struct ExecutionDelta {
  size_t points = 0;
  double max_mm = 0;
  double mean_mm = 0;
};
std::optional<ExecutionDelta> PlannedVersusExecuted(const nlohmann::json& projected, const nlohmann::json& executed,
                                                    const CellConfig& cell);

ProjectionFacts JudgeProjection(const nlohmann::json* proposal, const nlohmann::json* projected,
                                const SceneConfig& truth, const CellConfig& cell, const AssetLibrary& assets,
                                const skills::SkillLibrary& skills, const std::map<std::string, std::string>& names);

}  // namespace groundcell::cli
