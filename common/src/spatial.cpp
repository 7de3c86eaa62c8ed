#include "groundcell/spatial.hpp"

#include <algorithm>
#include <cmath>

namespace groundcell {

Eigen::Vector3d ViewerCoords(FrameKind frame, const Eigen::Vector3d& p) {
  switch (frame) {
    case FRAME_KIND_BASE:
      return {-p.y(), p.x(), p.z()};
    case FRAME_KIND_OPERATOR:
      return {p.y(), -p.x(), p.z()};
    case FRAME_KIND_CAMERA:
      return {p.x(), p.z(), -p.y()};
    default:
      return p;
  }
}

double DefaultMargin(RelationKind kind) {
  switch (kind) {
    case RELATION_KIND_NEAR:
    case RELATION_KIND_NEXT_TO:
      return 0.10;
    case RELATION_KIND_ON:
    case RELATION_KIND_ABOVE:
      return 0.01;
    case RELATION_KIND_INSIDE:
      return 0.0;
    default:
      return 0.02;
  }
}

bool ViewpointDependent(RelationKind kind) {
  return kind == RELATION_KIND_LEFT_OF || kind == RELATION_KIND_RIGHT_OF || kind == RELATION_KIND_IN_FRONT_OF ||
         kind == RELATION_KIND_BEHIND || kind == RELATION_KIND_BETWEEN;
}

std::optional<RelationResult> EvaluateRelation(RelationKind kind, FrameKind frame, const SpatialBody& a,
                                               const SpatialBody& b, double margin_m) {
  const Eigen::Vector3d va = ViewerCoords(frame, a.center);
  const Eigen::Vector3d vb = ViewerCoords(frame, b.center);
  const double horizontal = std::hypot(va.x() - vb.x(), va.y() - vb.y());
  RelationResult r;
  switch (kind) {
    case RELATION_KIND_LEFT_OF:
      r.value_m = (vb.x() - va.x()) - margin_m;
      break;
    case RELATION_KIND_RIGHT_OF:
      r.value_m = (va.x() - vb.x()) - margin_m;
      break;
    case RELATION_KIND_IN_FRONT_OF:
      r.value_m = (vb.y() - va.y()) - margin_m;
      break;
    case RELATION_KIND_BEHIND:
      r.value_m = (va.y() - vb.y()) - margin_m;
      break;
    case RELATION_KIND_NEAR:
    case RELATION_KIND_NEXT_TO:
      r.value_m = margin_m - (va - vb).norm();
      break;
    case RELATION_KIND_ABOVE:
      r.value_m = std::min(a.bottom - (b.top - margin_m), std::max(a.radius, b.radius) - horizontal);
      break;
    case RELATION_KIND_ON:
      r.value_m = std::min(margin_m - std::abs(a.bottom - b.top), std::max(b.radius, 1e-3) - horizontal);
      break;
    case RELATION_KIND_INSIDE:
      r.value_m = std::min(b.radius + margin_m - horizontal, b.top - a.bottom);
      break;
    default:
      return std::nullopt;
  }
  r.holds = r.value_m >= 0;
  return r;
}

RelationResult EvaluateBetween(FrameKind frame, const SpatialBody& a, const SpatialBody& b, const SpatialBody& c,
                               double margin_m) {
  const Eigen::Vector3d va = ViewerCoords(frame, a.center), vb = ViewerCoords(frame, b.center),
                        vc = ViewerCoords(frame, c.center);
  const Eigen::Vector2d p(va.x(), va.y()), s0(vb.x(), vb.y()), s1(vc.x(), vc.y());
  const Eigen::Vector2d d = s1 - s0;
  const double length = d.norm();
  RelationResult r;
  if (length <= b.radius + c.radius) {  // the anchors touch: nothing fits between them
    r.value_m = length - (b.radius + c.radius);
    return r;
  }
  const double along = (p - s0).dot(d) / length;      // from b's centre towards c's
  const double across = std::abs(d.x() * (p - s0).y() - d.y() * (p - s0).x()) / length;
  r.value_m = std::min({along - b.radius, length - c.radius - along, margin_m + a.radius - across});
  r.holds = r.value_m >= 0;
  return r;
}

}  // namespace groundcell
