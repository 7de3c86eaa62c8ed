// Benchmark (not a test): the geometry work of one pick-to-socket projection on the default cell, against a
// baseline measured in the same run on the same configurations.
//
//   scene      the table (top at z = 0), sockets A, B, C as cylinders (r 0.03, h 0.04) at the cell's fixture
//              poses, six objects as boxes
//   iteration  i: object i % 6, socket i % 3
//              ik         ArmKinematics::Inverse of the top-down grasp TCP on the object (seeded by home) and of the
//                         pre-contact TCP 15 mm above the socket (seeded by the chosen grasp solution)
//              collision  CollisionScene::Check of the solutions in seed order until one is free, for both poses
//              plan       PlanPath between the two chosen solutions (RRTConnect, 0.05 s bound, seed i + 1); the
//                         grasped object is ignored (it is touched at grasp time), the gripper stays open
//              whole      ik + collision + plan
//   baseline   Check of the straight joint-space interpolation between the same two solutions at the plan's
//              resolution, no planning
//
//   gc-bench-geometry [--runs N]   (N >= 50, default 200)
//
// Prints a Markdown table of p50 / p95 / max per part, the ratios against the baseline and a JSON line.
// Target: whole p95 <= 100 ms.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "collision.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "planner.hpp"

namespace {

using groundcell::geometry::CollisionScene;
using groundcell::geometry::Joints;
using groundcell::geometry::Obstacle;

constexpr double kPi = std::numbers::pi;
constexpr double kTargetWholeP95Ms = 100;

struct Stats {
  double p50 = 0, p95 = 0, max = 0;
};

Stats Summarize(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) {
    return ms[std::min(ms.size() - 1, static_cast<size_t>(q * static_cast<double>(ms.size())))];
  };
  return {at(0.50), at(0.95), ms.back()};
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/** A box standing on the table top. */
Obstacle Box(const std::string& name, const Eigen::Vector3d& size, double x, double y, double yaw_deg) {
  Obstacle o{name, Obstacle::Shape::kBox, size, Eigen::Isometry3d::Identity()};
  o.pose.translate(Eigen::Vector3d(x, y, size.z() / 2));
  o.pose.rotate(Eigen::AngleAxisd(yaw_deg * kPi / 180, Eigen::Vector3d::UnitZ()));
  return o;
}

/** A TCP pointing down at p, its fingers closing along the direction yaw + 90 deg. */
Eigen::Isometry3d TopDown(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(p);
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  return t;
}

/** The first collision-free solution in seed order. */
std::optional<Joints> FirstFree(const CollisionScene& scene, const std::vector<Joints>& solutions, double opening) {
  for (const Joints& q : solutions) {
    if (!scene.Check(q, opening, false).collides) return q;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 200;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: gc-bench-geometry [--runs N]\n");
      return 2;
    }
  }
  if (runs < 50) {
    std::fprintf(stderr, "gc-bench-geometry: need --runs >= 50\n");
    return 2;
  }
  try {
    const groundcell::CellConfig cell = groundcell::LoadCell(groundcell::DefaultCellFile());
    const groundcell::geometry::ArmModel model(cell.arm, cell.gripper);
    const groundcell::geometry::ArmKinematics& kinematics = model.kinematics();
    CollisionScene scene(model);
    scene.Add(Obstacle{
        "table", Obstacle::Shape::kBox, {1.6, 1.6, 0.1}, Eigen::Isometry3d(Eigen::Translation3d(0.3, 0, -0.05))});
    for (const groundcell::FixtureConfig& f : cell.fixtures) {
      Obstacle socket{"socket-" + f.label, Obstacle::Shape::kCylinder, {0.03, 0.04, 0}, f.pose.Isometry()};
      socket.pose.translate(Eigen::Vector3d(0, 0, 0.02));
      scene.Add(socket);
    }
    const std::vector<Obstacle> objects = {
        Box("bracket-1", {0.08, 0.04, 0.03}, 0.40, 0.15, 30), Box("bracket-2", {0.08, 0.04, 0.03}, 0.42, -0.12, -10),
        Box("cap-1", {0.04, 0.04, 0.05}, 0.50, -0.02, 0),     Box("cap-2", {0.04, 0.04, 0.05}, 0.35, 0.30, 45),
        Box("peg-1", {0.025, 0.025, 0.06}, 0.55, 0.10, 0),    Box("peg-2", {0.025, 0.025, 0.06}, 0.30, -0.28, 0)};
    for (const Obstacle& o : objects) scene.Add(o);

    const Joints home = (Joints() << kPi, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0).finished();
    const double resolution = groundcell::geometry::PlanRequest().resolution_rad;
    const double opening = cell.gripper.max_opening_m;
    std::vector<double> ik_ms, collision_ms, plan_ms, whole_ms, baseline_ms;
    int straight = 0, planned = 0, failed = 0, no_ik = 0, straight_blocked = 0;
    std::string failures;
    for (int i = -1; i < runs; ++i) {  // i = -1: warm-up
      const int n = std::max(i, 0);
      const Obstacle& object = objects[n % objects.size()];
      const groundcell::FixtureConfig& socket = cell.fixtures[n % cell.fixtures.size()];
      const Eigen::Isometry3d grasp =
          TopDown(object.pose.translation(), std::atan2(object.pose.linear()(1, 0), object.pose.linear()(0, 0)));
      const Eigen::Isometry3d precontact =
          TopDown(socket.pose.xyz + Eigen::Vector3d(0, 0, 0.04 + 0.015 + object.size.z() / 2), 0);
      scene.SetIgnored({object.name});

      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<Joints> grasp_solutions = kinematics.Inverse(model.FlangeForTcp(grasp), home);
      double ik = MsSince(t0);
      auto t = std::chrono::steady_clock::now();
      const std::optional<Joints> start = FirstFree(scene, grasp_solutions, opening);
      double collision = MsSince(t);
      if (!start) {
        ++no_ik;
        continue;
      }
      t = std::chrono::steady_clock::now();
      const std::vector<Joints> precontact_solutions = kinematics.Inverse(model.FlangeForTcp(precontact), *start);
      ik += MsSince(t);
      t = std::chrono::steady_clock::now();
      const std::optional<Joints> goal = FirstFree(scene, precontact_solutions, opening);
      collision += MsSince(t);
      if (!goal) {
        ++no_ik;
        continue;
      }
      t = std::chrono::steady_clock::now();
      groundcell::geometry::PlanRequest req;
      req.start = *start;
      req.goal = *goal;
      req.opening_m = opening;
      req.seed = static_cast<uint64_t>(n) + 1;
      const groundcell::geometry::PlanResult plan = groundcell::geometry::PlanPath(scene, req);
      const double plan_time = MsSince(t);
      const double whole = MsSince(t0);

      t = std::chrono::steady_clock::now();
      const int steps = std::max(1, static_cast<int>(std::ceil((*goal - *start).norm() / resolution)));
      bool blocked = false;
      for (int s = 0; s <= steps; ++s) {
        blocked = scene.Check(*start + (*goal - *start) * (static_cast<double>(s) / steps), opening, false).collides ||
                  blocked;
      }
      const double baseline = MsSince(t);
      if (i < 0) continue;

      ik_ms.push_back(ik);
      collision_ms.push_back(collision);
      plan_ms.push_back(plan_time);
      whole_ms.push_back(whole);
      baseline_ms.push_back(baseline);
      straight_blocked += blocked;
      if (!plan.solved) {
        ++failed;
        if (failures.find(plan.failure) == std::string::npos) {
          failures += (failures.empty() ? "" : "; ") + plan.failure;
        }
      } else if (plan.straight) {
        ++straight;
      } else {
        ++planned;
      }
    }
    if (whole_ms.empty()) {
      std::fprintf(stderr, "gc-bench-geometry: no pose had a collision-free IK solution\n");
      return 2;
    }

    const Stats ik = Summarize(ik_ms), collision = Summarize(collision_ms), plan = Summarize(plan_ms),
                whole = Summarize(whole_ms), baseline = Summarize(baseline_ms);
    std::printf("geometry of a grasp -> pre-contact projection on the default cell, %zu runs (ms)\n\n",
                whole_ms.size());
    std::printf(
        "%d straight segments, %d planned, %d not solved%s%s; %d poses without a free IK solution; "
        "baseline: %d straight segments blocked\n\n",
        straight, planned, failed, failures.empty() ? "" : ": ", failures.c_str(), no_ik, straight_blocked);
    std::printf("| part | p50 ms | p95 ms | max ms |\n|---|---|---|---|\n");
    const std::pair<const char*, Stats> rows[] = {{"ik (2 poses)", ik},
                                                  {"collision (chosen solutions)", collision},
                                                  {"plan (OMPL)", plan},
                                                  {"whole", whole},
                                                  {"baseline: straight check", baseline}};
    for (const auto& [name, s] : rows) std::printf("| %s | %.3f | %.3f | %.3f |\n", name, s.p50, s.p95, s.max);
    std::printf("\n| ratio | p50 | p95 |\n|---|---|---|\n");
    std::printf("| whole / baseline | %.2f | %.2f |\n", whole.p50 / baseline.p50, whole.p95 / baseline.p95);
    std::printf("| plan / baseline | %.2f | %.2f |\n", plan.p50 / baseline.p50, plan.p95 / baseline.p95);
    const bool met = whole.p95 <= kTargetWholeP95Ms;
    std::printf("\ntarget whole p95 <= %.0f ms: %s\n", kTargetWholeP95Ms, met ? "met" : "NOT met");
    auto json = [](const Stats& s) {
      char b[96];
      std::snprintf(b, sizeof b, "{\"p50\":%.4f,\"p95\":%.4f,\"max\":%.4f}", s.p50, s.p95, s.max);
      return std::string(b);
    };
    std::printf(
        "{\"bench\":\"geometry\",\"runs\":%zu,\"straight\":%d,\"planned\":%d,\"failed\":%d,\"ik_ms\":%s,"
        "\"collision_ms\":%s,\"plan_ms\":%s,\"whole_ms\":%s,\"baseline_ms\":%s,\"whole_over_baseline_p50\":%.3f,"
        "\"whole_over_baseline_p95\":%.3f,\"target_met\":%s}\n",
        whole_ms.size(), straight, planned, failed, json(ik).c_str(), json(collision).c_str(), json(plan).c_str(),
        json(whole).c_str(), json(baseline).c_str(), whole.p50 / baseline.p50, whole.p95 / baseline.p95,
        met ? "true" : "false");
    return met ? 0 : 1;
  } catch (const groundcell::Error& e) {
    std::fprintf(stderr, "gc-bench-geometry: %s\n", e.what());
    return 2;
  }
}
