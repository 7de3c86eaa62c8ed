#include "collision.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace groundcell::geometry {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

Geometry MakeGeometry(Body::Shape shape, const Eigen::Vector3d& size) {
  switch (shape) {
    case Body::Shape::kBox:
      return std::make_shared<fcl::Boxd>(size);
    case Body::Shape::kCylinder:
      return std::make_shared<fcl::Cylinderd>(size.x(), size.y());
    case Body::Shape::kSphere:
      return std::make_shared<fcl::Sphered>(size.x());
  }
  return nullptr;
}

Geometry MakeGeometry(const Obstacle& o) {
  return MakeGeometry(o.shape == Obstacle::Shape::kBox ? Body::Shape::kBox : Body::Shape::kCylinder, o.size);
}

int IndexOf(const fcl::CollisionObjectd* obstacle) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(obstacle->getUserData()));
}

/** The moving objects queried one by one (`moving`) against the obstacle tree. */
struct Query {
  fcl::CollisionObjectd* moving;
  const std::vector<bool>* ignored;
  int first_hit = std::numeric_limits<int>::max();        // collision: lowest obstacle index hit
  double best = std::numeric_limits<double>::infinity();  // distance: smallest so far, over all queries
  int nearest = -1;
};

bool CollideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* q = static_cast<Query*>(data);
  const int index = IndexOf(o1 == q->moving ? o2 : o1);
  if ((*q->ignored)[index] || index >= q->first_hit) return false;
  fcl::CollisionResultd result;
  if (fcl::collide(o1, o2, fcl::CollisionRequestd(), result) > 0) q->first_hit = index;
  return false;  // keep going: the lowest index wins, whatever order the tree visits in
}

bool DistanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data, double& dist) {
  auto* q = static_cast<Query*>(data);
  const int index = IndexOf(o1 == q->moving ? o2 : o1);
  if (!(*q->ignored)[index]) {
    fcl::DistanceResultd result;
    const double d = std::max(0.0, fcl::distance(o1, o2, fcl::DistanceRequestd(), result));
    if (d < q->best) {
      q->best = d;
      q->nearest = index;
    }
  }
  dist = q->best;  // the tree skips obstacles whose boxes are farther than this
  return false;
}

}  // namespace

Eigen::Vector3d InflatedSize(const Eigen::Vector3d& size, const std::array<double, 36>& covariance, double k,
                             const Eigen::Matrix3d& box_rotation) {
  auto sigma = [&](int i) { return std::sqrt(std::max(0.0, covariance[i * 7])); };
  const Eigen::Matrix3d to_box = box_rotation.cwiseAbs().transpose();
  const Eigen::Vector3d position = to_box * Eigen::Vector3d(sigma(0), sigma(1), sigma(2));
  const Eigen::Vector3d angle = to_box * Eigen::Vector3d(sigma(3), sigma(4), sigma(5));
  Eigen::Vector3d grown = size + 2 * k * position;
  for (int j = 0; j < 3; ++j) {
    // turned by up to theta about axis j, the face (a along i, b along m) spans a cos(phi) + b sin(phi) along i,
    // largest at phi = atan2(b, a) (the face's diagonal), so the growth is bounded however large sigma is
    const double theta = std::min(k * angle[j], M_PI / 2);
    for (int i = 0; i < 3; ++i) {
      if (i == j) continue;
      const int m = 3 - i - j;
      const double a = size[i], b = size[m];
      const double phi = std::min(theta, std::atan2(b, a));
      grown[i] += a * std::cos(phi) + b * std::sin(phi) - a;
    }
  }
  return grown;
}

/** FCL geometry of the moving side (arm bodies, then the held object) and the obstacles in a broad-phase tree. */
struct CollisionScene::Fcl {
  std::vector<Geometry> moving;                                   // per body, then the held object
  std::vector<size_t> against_obstacles;                          // moving indices checked against obstacles
  std::vector<std::pair<int, int>> self_pairs;                    // moving indices (i > j) checked against each other
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;  // user data: index in obstacles_
  std::vector<bool> ignored;                                      // per obstacle
  fcl::DynamicAABBTreeCollisionManagerd tree;

  /** The moving objects placed at q. */
  std::vector<fcl::CollisionObjectd> Place(const ArmModel& arm, const std::optional<Obstacle>& held, const Joints& q,
                                           double opening_m) const {
    const std::vector<Eigen::Isometry3d> poses = arm.BodyPoses(q, opening_m);
    std::vector<fcl::CollisionObjectd> placed;
    placed.reserve(moving.size());
    for (size_t i = 0; i < poses.size(); ++i) placed.emplace_back(moving[i], poses[i]);
    if (held) placed.emplace_back(moving.back(), arm.Tcp(q) * held->pose);
    return placed;
  }
};

CollisionScene::CollisionScene(const ArmModel& arm) : arm_(&arm), fcl_(std::make_unique<Fcl>()) {
  SetHeld(std::nullopt);  // builds the moving side
}
CollisionScene::~CollisionScene() = default;
CollisionScene::CollisionScene(CollisionScene&&) noexcept = default;
CollisionScene& CollisionScene::operator=(CollisionScene&&) noexcept = default;

void CollisionScene::Add(const Obstacle& o) {
  auto object = std::make_unique<fcl::CollisionObjectd>(MakeGeometry(o), o.pose);
  object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(obstacles_.size())));
  fcl_->tree.registerObject(object.get());
  fcl_->tree.setup();
  fcl_->obstacles.push_back(std::move(object));
  fcl_->ignored.push_back(std::find(ignored_.begin(), ignored_.end(), o.name) != ignored_.end());
  obstacles_.push_back(o);
}

void CollisionScene::Clear() {
  fcl_->tree.clear();
  fcl_->obstacles.clear();
  fcl_->ignored.clear();
  obstacles_.clear();
}

void CollisionScene::SetHeld(std::optional<Obstacle> held_in_tcp) {
  held_ = std::move(held_in_tcp);
  const std::vector<Body>& bodies = arm_->bodies();
  fcl_->moving.clear();
  fcl_->against_obstacles.clear();
  for (const Body& b : bodies) {
    if (!b.mounted) fcl_->against_obstacles.push_back(fcl_->moving.size());
    fcl_->moving.push_back(MakeGeometry(b.shape, b.size));
  }
  const auto& allowed = arm_->allowed_pairs();
  fcl_->self_pairs.clear();
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i) {
    for (int j = 0; j < i; ++j) {
      if (std::find(allowed.begin(), allowed.end(), std::pair{i, j}) == allowed.end()) {
        fcl_->self_pairs.emplace_back(i, j);
      }
    }
  }
  if (!held_) return;
  fcl_->against_obstacles.push_back(fcl_->moving.size());
  fcl_->moving.push_back(MakeGeometry(*held_));
  for (int j = 0; j < kLinkBodies; ++j) fcl_->self_pairs.emplace_back(static_cast<int>(bodies.size()), j);
}

void CollisionScene::SetIgnored(std::vector<std::string> names) {
  ignored_ = std::move(names);
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    fcl_->ignored[i] = std::find(ignored_.begin(), ignored_.end(), obstacles_[i].name) != ignored_.end();
  }
}

CollisionReport CollisionScene::Check(const Joints& q, double opening_m, bool want_distance) const {
  std::vector<fcl::CollisionObjectd> placed = fcl_->Place(*arm_, held_, q, opening_m);
  auto name = [&](size_t i) { return i < arm_->bodies().size() ? arm_->bodies()[i].name : held_->name; };
  CollisionReport report;
  auto collide = [&](const std::string& a, const std::string& b) {
    report.collides = true;
    report.pair = a + "|" + b;
    report.nearest = b;
    return report;
  };
  for (size_t i : fcl_->against_obstacles) {
    Query query{&placed[i], &fcl_->ignored};
    fcl_->tree.collide(&placed[i], &query, CollideCallback);
    if (query.first_hit < static_cast<int>(obstacles_.size())) {
      return collide(name(i), obstacles_[query.first_hit].name);
    }
  }
  for (const auto& [i, j] : fcl_->self_pairs) {
    if (!placed[i].getAABB().overlap(placed[j].getAABB())) continue;
    fcl::CollisionResultd result;
    if (fcl::collide(&placed[i], &placed[j], fcl::CollisionRequestd(), result) > 0) return collide(name(i), name(j));
  }
  if (want_distance) {
    Query query{nullptr, &fcl_->ignored};
    for (size_t i : fcl_->against_obstacles) {
      query.moving = &placed[i];
      fcl_->tree.distance(&placed[i], &query, DistanceCallback);
    }
    report.min_distance_m = query.best;
    if (query.nearest >= 0) report.nearest = obstacles_[query.nearest].name;
  }
  return report;
}

double CollisionScene::DistanceTo(const Joints& q, double opening_m, const std::string& obstacle) const {
  const auto it =
      std::find_if(obstacles_.begin(), obstacles_.end(), [&](const Obstacle& o) { return o.name == obstacle; });
  if (it == obstacles_.end()) throw std::invalid_argument("no obstacle '" + obstacle + "' in the scene");
  const fcl::CollisionObjectd& target = *fcl_->obstacles[it - obstacles_.begin()];
  const std::vector<fcl::CollisionObjectd> placed = fcl_->Place(*arm_, held_, q, opening_m);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i : fcl_->against_obstacles) {
    fcl::DistanceResultd result;
    best = std::min(best, std::max(0.0, fcl::distance(&placed[i], &target, fcl::DistanceRequestd(), result)));
  }
  return best;
}

}  // namespace groundcell::geometry
