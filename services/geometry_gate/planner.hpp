// Collision-free joint-space paths between two arm configurations (OMPL RRTConnect on a CollisionScene).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "collision.hpp"
#include "kinematics.hpp"

namespace groundcell::geometry {

struct PlanRequest {
  Joints start = Joints::Zero();
  Joints goal = Joints::Zero();
  double time_limit_s = 0.05;    // backstop: attempts are bounded by iterations
  double opening_m = 0.085;      // gripper opening along the whole path
  double resolution_rad = 0.02;  // longest joint-space (Euclidean) step between two checked states
  uint64_t seed = 1;
};

struct PlanResult {
  bool solved = false;
  bool straight = false;       // solved by the straight segment start -> goal, without planning
  std::vector<Joints> path;    // waypoints, start first, goal last; the straight segments between them are free
  double length_rad = 0;       // sum of the Euclidean joint-space lengths of the segments
  double min_clearance_m = 0;  // smallest CollisionReport::min_distance_m over the waypoints
  double planning_time_s = 0;  // the whole call
  std::string failure;  // "start in collision: forearm|cap-1", "goal in collision: ...",
                        // "no path in 2000 + 5000 RRTConnect iterations or 0.05 s",
                        // "start outside the joint limits", "goal outside the joint limits",
                        // "goal beyond start +- 2pi on joint 1"
};

/** OMPL RRTConnect in joint space, validity = CollisionScene::Check without a collision, motions checked every
    resolution_rad. A straight joint-space segment that is already valid is returned as the path without planning.
    Otherwise two attempts: within start and goal widened by pi/2 per joint (short paths, found fast), then within
    the joint limits clamped to start +- 2pi; each stops after a fixed number of iterations (time_limit_s is only a
    backstop), then a fixed amount of simplification (reduce vertices, shortcut, reduce vertices), every segment
    re-checked.
    Determinism: OMPL 1.5 seeds each of its random generators from one process-wide seed generator, which can only be
    seeded (ompl::RNG::setSeed) before the first one exists without OMPL logging an error. PlanPath reseeds it with
    `seed` before each attempt (with OMPL's console muted), so unless the time backstop cuts an attempt short the
    result depends on the scene, the request and the seed only. The seed generator is global: do not plan
    concurrently. */
PlanResult PlanPath(const CollisionScene& scene, const PlanRequest& req);

}  // namespace groundcell::geometry
