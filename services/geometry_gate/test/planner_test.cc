// Joint-space planning around a wall on the default cell's table, into an obstacle, and along a free
// straight segment.
#include "planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry_test_support.hpp"

namespace groundcell::geometry {
namespace {

using namespace geotest;

/** The first colliding state on the straight segment a -> b checked every `resolution` rad, or "". */
std::string FirstCollision(const CollisionScene& scene, const Joints& a, const Joints& b, double resolution) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution)));
  for (int i = 0; i <= n; ++i) {
    const CollisionReport r = scene.Check(a + (b - a) * (static_cast<double>(i) / n), 0.085, false);
    if (r.collides) return r.pair;
  }
  return "";
}

/** The table, top at z = 0. */
CollisionScene TableScene() {
  CollisionScene scene(Model());
  scene.Add(Box("table", {1.5, 1.5, 0.1}, {0.3, 0, -0.05}));
  return scene;
}

/** The table and a 40 cm high wall across it between y = +0.3 and y = -0.3. */
CollisionScene WallScene() {
  CollisionScene scene = TableScene();
  scene.Add(Box("wall", {0.4, 0.04, 0.4}, {0.55, 0, 0.2}));
  return scene;
}

TEST(PlanPath, GoesAroundAWallThatBlocksTheStraightPath) {
  const CollisionScene scene = WallScene();
  PlanRequest req;
  req.start = TopDown({0.45, 0.3, 0.15});
  req.goal = TopDown({0.45, -0.3, 0.15});
  req.time_limit_s = 1.0;
  ASSERT_NE(FirstCollision(scene, req.start, req.goal, req.resolution_rad), "");
  const PlanResult r = PlanPath(scene, req);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_FALSE(r.straight);
  EXPECT_EQ(r.failure, "");
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_EQ(r.path.front(), req.start);
  EXPECT_EQ(r.path.back(), req.goal);
  double length = 0;
  for (size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_EQ(FirstCollision(scene, r.path[i - 1], r.path[i], req.resolution_rad), "") << "segment " << i;
    length += (r.path[i] - r.path[i - 1]).norm();
  }
  EXPECT_NEAR(r.length_rad, length, 1e-9);
  EXPECT_GE(r.length_rad, (req.goal - req.start).norm());
  EXPECT_GT(r.min_clearance_m, 0);
  EXPECT_LT(r.min_clearance_m, 0.15);  // the start's fingers are 14 cm above the table
  EXPECT_LE(r.planning_time_s, req.time_limit_s + 0.05);
}

TEST(PlanPath, IsDeterministicForASeed) {
  const CollisionScene scene = WallScene();
  PlanRequest req;
  req.start = TopDown({0.45, 0.3, 0.15});
  req.goal = TopDown({0.45, -0.3, 0.15});
  req.time_limit_s = 2.0;
  req.seed = 7;
  const PlanResult a = PlanPath(scene, req);
  const PlanResult b = PlanPath(scene, req);
  ASSERT_TRUE(a.solved && b.solved);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << i;
}

TEST(PlanPath, GoalInAnObstacleIsNotPlanned) {
  CollisionScene scene(Model());
  // a box 1 cm into the top of the forearm at kHome (collision_test.cc)
  scene.Add(Box("box", {0.1, 0.1, 0.1}, {0.2, 0, 0.514159 + 0.045 - 0.01 + 0.05}));
  PlanRequest req;
  req.start = TopDown({0.45, 0.3, 0.15});
  req.goal = kHome;
  const PlanResult r = PlanPath(scene, req);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.failure, "goal in collision: forearm|box");
  EXPECT_TRUE(r.path.empty());
  std::swap(req.start, req.goal);
  EXPECT_EQ(PlanPath(scene, req).failure, "start in collision: forearm|box");
}

TEST(PlanPath, FreeStraightSegmentIsTwoWaypoints) {
  const CollisionScene scene = TableScene();
  PlanRequest req;
  req.start = kHome;
  req.goal = kHome;
  req.goal[0] += 0.3;
  req.goal[3] -= 0.4;  // a 0.5 rad joint-space segment
  const PlanResult r = PlanPath(scene, req);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_TRUE(r.straight);
  ASSERT_EQ(r.path.size(), 2u);
  EXPECT_EQ(r.path[0], req.start);
  EXPECT_EQ(r.path[1], req.goal);
  EXPECT_NEAR(r.length_rad, 0.5, 1e-12);
  // at home the lowest moving point is the upper arm's bottom end at d1 = 0.089 above the table
  EXPECT_NEAR(r.min_clearance_m, 0.089159, 0.002);
}

TEST(PlanPath, GoalMoreThanTwoPiAwayIsRejected) {
  const CollisionScene scene(Model());
  PlanRequest req;
  req.start = kHome;
  req.start[0] = -kPi;
  req.goal = req.start;
  req.goal[0] = 1.5 * kPi;
  EXPECT_EQ(PlanPath(scene, req).failure, "goal beyond start +- 2pi on joint 1");
  req.goal[0] = 2.5 * kPi;
  EXPECT_EQ(PlanPath(scene, req).failure, "goal outside the joint limits");
}

}  // namespace
}  // namespace groundcell::geometry
