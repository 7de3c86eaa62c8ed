#include "planner.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

namespace groundcell::geometry {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/** The first attempt plans within start and goal widened by this much per joint, ... */
constexpr double kNarrowMargin_rad = std::numbers::pi / 2;
/** ... for at most this many RRTConnect iterations; then the whole range for at most kFullIterations. */
constexpr unsigned kNarrowIterations = 2000;
constexpr unsigned kFullIterations = 5000;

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

  std::array<std::pair<double, double>, 6> full;
  for (int i = 0; i < 6; ++i) {
    full[i] = {std::max(kinematics.arm().joint_limits[i].first, req.start[i] - 2 * std::numbers::pi),
               std::min(kinematics.arm().joint_limits[i].second, req.start[i] + 2 * std::numbers::pi)};
    if (req.goal[i] < full[i].first || req.goal[i] > full[i].second) {
      return fail("goal beyond start +- 2pi on joint " + std::to_string(i + 1));
    }
  }
  // First the box around start and goal widened by kNarrowMargin_rad per joint (short paths, found fast), then the
  // whole joint range. Each attempt stops after a number of iterations (the time bound only as a backstop), so
  // whether it succeeds does not depend on how fast the machine is.
  std::array<std::pair<double, double>, 6> narrow;
  for (int i = 0; i < 6; ++i) {
    narrow[i] = {std::max(full[i].first, std::min(req.start[i], req.goal[i]) - kNarrowMargin_rad),
                 std::min(full[i].second, std::max(req.start[i], req.goal[i]) + kNarrowMargin_rad)};
  }
  const MuteOmpl mute;
  auto attempt = [&](const std::array<std::pair<double, double>, 6>& box, unsigned iterations,
                     std::vector<Joints>* out) -> bool {
    auto space = std::make_shared<ob::RealVectorStateSpace>(6);
    ob::RealVectorBounds bounds(6);
    for (int i = 0; i < 6; ++i) {
      bounds.setLow(i, box[i].first);
      bounds.setHigh(i, box[i].second);
    }
    space->setBounds(bounds);
    const uint64_t folded = req.seed ^ (req.seed >> 32);
    ompl::RNG::setSeed(std::max<std::uint_fast32_t>(1, static_cast<uint32_t>(folded)));  // OMPL rejects 0
    og::SimpleSetup setup(space);
    const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
    setup.setStateValidityChecker(
        [&](const ob::State* st) { return !scene.Check(ToJoints(st), req.opening_m, false).collides; });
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
      *out = {req.start, req.goal};
      return true;
    }
    const double left = req.time_limit_s - elapsed();
    if (left <= 0) return false;
    const ob::PlannerTerminationCondition stop = ob::plannerOrTerminationCondition(
        ob::IterationTerminationCondition(iterations), ob::timedPlannerTerminationCondition(left));
    if (setup.solve(stop) != ob::PlannerStatus::EXACT_SOLUTION) return false;
    // a fixed amount of simplification (not "until a time bound")
    og::PathGeometric& path = setup.getSolutionPath();
    const og::PathSimplifierPtr& simplifier = setup.getPathSimplifier();
    simplifier->reduceVertices(path);
    simplifier->shortcutPath(path);
    simplifier->reduceVertices(path);
    for (size_t k = 1; k < path.getStateCount(); ++k) {
      if (!si->checkMotion(path.getState(k - 1), path.getState(k))) return false;
    }
    for (const ob::State* st : path.getStates()) out->push_back(ToJoints(st));
    return true;
  };
  if (!attempt(narrow, kNarrowIterations, &result.path) && !attempt(full, kFullIterations, &result.path)) {
    char why[96];
    std::snprintf(why, sizeof why, "no path in %u + %u RRTConnect iterations or %g s", kNarrowIterations,
                  kFullIterations, req.time_limit_s);
    return fail(why);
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
