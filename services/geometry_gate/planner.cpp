#include "planner.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

namespace groundcell::geometry {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/** OMPL's console muted for a scope: it logs every plan at info level and an error on every reseed. */
class MuteOmpl {
 public:
  MuteOmpl() : level_(ompl::msg::getLogLevel()) { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
  ~MuteOmpl() { ompl::msg::setLogLevel(level_); }
  MuteOmpl(const MuteOmpl&) = delete;
  MuteOmpl& operator=(const MuteOmpl&) = delete;

 private:
  ompl::msg::LogLevel level_;
};

Joints ToJoints(const ob::State* s) {
  return Eigen::Map<const Joints>(s->as<ob::RealVectorStateSpace::StateType>()->values);
}

}  // namespace

PlanResult PlanPath(const CollisionScene& scene, const PlanRequest& req) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  PlanResult result;
  auto fail = [&](std::string why) {
    result.failure = std::move(why);
    result.planning_time_s = elapsed();
    return result;
  };
  const ArmKinematics& kinematics = scene.arm().kinematics();
  if (!kinematics.WithinLimits(req.start)) return fail("start outside the joint limits");
  if (!kinematics.WithinLimits(req.goal)) return fail("goal outside the joint limits");
  if (const CollisionReport c = scene.Check(req.start, req.opening_m, false); c.collides) {
    return fail("start in collision: " + c.pair);
  }
  if (const CollisionReport c = scene.Check(req.goal, req.opening_m, false); c.collides) {
    return fail("goal in collision: " + c.pair);
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(6);
  ob::RealVectorBounds bounds(6);
  for (int i = 0; i < 6; ++i) {
    bounds.setLow(i, std::max(kinematics.arm().joint_limits[i].first, req.start[i] - 2 * std::numbers::pi));
    bounds.setHigh(i, std::min(kinematics.arm().joint_limits[i].second, req.start[i] + 2 * std::numbers::pi));
    if (req.goal[i] < bounds.low[i] || req.goal[i] > bounds.high[i]) {
      return fail("goal beyond start +- 2pi on joint " + std::to_string(i + 1));
    }
  }
  space->setBounds(bounds);

  const MuteOmpl mute;
  const uint64_t folded = req.seed ^ (req.seed >> 32);
  ompl::RNG::setSeed(std::max<std::uint_fast32_t>(1, static_cast<uint32_t>(folded)));  // OMPL rejects 0
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  setup.setStateValidityChecker(
      [&](const ob::State* s) { return !scene.Check(ToJoints(s), req.opening_m, false).collides; });
  si->setStateValidityCheckingResolution(req.resolution_rad / space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < 6; ++i) {
    start[i] = req.start[i];
    goal[i] = req.goal[i];
  }
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<og::RRTConnect>(si));
  si->setup();

  if (si->checkMotion(start.get(), goal.get())) {
    result.straight = true;
    result.path = {req.start, req.goal};
  } else {
    if (setup.solve(ob::timedPlannerTerminationCondition(req.time_limit_s - elapsed())) !=
        ob::PlannerStatus::EXACT_SOLUTION) {
      char why[64];
      std::snprintf(why, sizeof why, "no path within %g s", req.time_limit_s);
      return fail(why);
    }
    og::PathGeometric& path = setup.getSolutionPath();
    // a fixed amount of simplification (not "until the time bound"), so the result does not depend on how fast
    // the machine is: drop vertices, shortcut, drop again
    const og::PathSimplifierPtr& simplifier = setup.getPathSimplifier();
    simplifier->reduceVertices(path);
    simplifier->shortcutPath(path);
    simplifier->reduceVertices(path);
    if (!path.check()) return fail("path simplification left an invalid path");
    for (const ob::State* s : path.getStates()) result.path.push_back(ToJoints(s));
  }

  result.solved = true;
  result.min_clearance_m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < result.path.size(); ++i) {
    if (i > 0) result.length_rad += (result.path[i] - result.path[i - 1]).norm();
    result.min_clearance_m =
        std::min(result.min_clearance_m, scene.Check(result.path[i], req.opening_m, true).min_distance_m);
  }
  result.planning_time_s = elapsed();
  return result;
}

}  // namespace groundcell::geometry
