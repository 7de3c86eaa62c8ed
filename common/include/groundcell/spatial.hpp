// Spatial relations as 3D predicates in an explicit frame with a margin. Perception evaluates
// them for a snapshot, the grounding gate uses them to resolve "the bracket on the left", and the
// scorer uses them on the truth: one definition for all three.
//
// Each frame is a viewer: `base` is the robot at the base origin looking along +x, `operator` a
// person across the table looking back along -x (so the operator's left is the robot's right),
// `camera:<id>` the camera's optical frame. In viewer coordinates (right, away, up):
//   left_of(a, b)     a.right < b.right - margin       right_of: a.right > b.right + margin
//   in_front_of(a, b) a.away  < b.away  - margin       behind:   a.away  > b.away  + margin
//   near / next_to    centre distance <= margin
//   above(a, b)       a.bottom >= b.top - margin and horizontally over b
//   on(a, b)          |a.bottom - b.top| <= margin and horizontally over b
//   inside(a, b)      a's centre horizontally within b's radius and a.bottom below b.top
//   between(a, b, c)  in the horizontal plane, a's centre projects onto the segment from b's
//                     centre to c's beyond both of their radii, and lies within margin + a's
//                     radius of it (a viewer's frame changes nothing: it is decided in base, or
//                     in the camera frame without a calibration)
// value_m is the signed amount by which the predicate holds (positive) or fails (negative).
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "gc_records_fast.hpp"

namespace groundcell {

/** What a relation needs to know of a body: its centre and its extent. */
struct SpatialBody {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // in the frame's native coordinates
  double radius = 0;                                 // horizontal half-extent (metres)
  double bottom = 0;                                 // lowest and highest point along the viewer's up axis
  double top = 0;
};

/** (right, away, up) of a point given in the frame's native coordinates (base/operator: base; camera: optical). */
Eigen::Vector3d ViewerCoords(FrameKind frame, const Eigen::Vector3d& p);

struct RelationResult {
  bool holds = false;
  double value_m = 0;
};

/** The margin a relation uses when the instruction gives none. */
double DefaultMargin(RelationKind kind);

/** Whether the relation depends on a viewpoint (left/right/front/behind do, near/on/inside do not). */
bool ViewpointDependent(RelationKind kind);

/**
 * Evaluates kind(a, b) in `frame`; nullopt for relations this function cannot decide
 * (RELATION_KIND_BETWEEN needs two anchors, RELATION_KIND_NONE).
 */
std::optional<RelationResult> EvaluateRelation(RelationKind kind, FrameKind frame, const SpatialBody& a,
                                               const SpatialBody& b, double margin_m);

/** between(a, b, c) in `frame` (above): the subject `a` between the anchors `b` and `c`. */
RelationResult EvaluateBetween(FrameKind frame, const SpatialBody& a, const SpatialBody& b, const SpatialBody& c,
                               double margin_m);

}  // namespace groundcell
