#include "freshness_gate_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gc_records_enums.hpp"
#include "groundcell/snapshot_lookup.hpp"

namespace groundcell::freshness {
namespace {

std::string F(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}




/** Wall-clock age at use of the newest observation of the bound scene at hand (infinity: none). */
double NewestObservationAge(const FreshnessInput& in) {
  double best = std::numeric_limits<double>::infinity();
  if (in.bound == nullptr || in.use_wall_ns <= 0) return best;
  for (const groundcell::SceneSnapshot* s : in.observed) {
    if (s->observed_wall_ns() <= 0 || s->scene() != in.bound->scene()) continue;
    best = std::min(best, static_cast<double>(in.use_wall_ns - s->observed_wall_ns()) / 1e9);
  }
  return best;
}

}  // namespace

FreshnessCore::FreshnessCore(CellConfig cell) : cell_(std::move(cell)) {}

FreshnessDecision FreshnessCore::Evaluate(const FreshnessInput& in) const {
  FreshnessDecision d;
  const groundcell::GroundedTask& t = *in.task;
  uint32_t cell_generation = 0;
  if (in.bound != nullptr) {
    if (const CameraConfig* cam = cell_.Camera(in.bound->camera().to_string()))
      cell_generation = cam->calibration_generation;
  } else if (!cell_.cameras.empty()) {
    cell_generation = cell_.cameras.front().calibration_generation;
  }
  const double newest_age_s = NewestObservationAge(in);  // the camera's latest view at hand
  for (const auto& link : t.evidence()) {
    groundcell::EvidenceLink e = link;
    e.use_time_s(in.use_time_s);
    d.evidence.push_back(e);
    const std::string what = std::string(idl::ToString(e.kind())) +
                             (e.entity() != 0 ? " " + std::to_string(e.entity()) : std::string()) + " (" +
                             e.field().to_string() + ")";
    const double age = in.use_time_s - e.event_time_s();
    d.max_age_s = std::max(d.max_age_s, age);
    if (e.kind() == EVIDENCE_KIND_CALIBRATION) {
      if (e.calibration_generation() < cell_generation) {
        d.stale.push_back("calibration generation " + std::to_string(e.calibration_generation()) +
                          " is older than the cell's generation " + std::to_string(cell_generation));
      }
      continue;
    }
    const auto limit = cell_.freshness_s.find(e.kind());
    if (limit != cell_.freshness_s.end() && age > limit->second) {
      d.stale.push_back(what +
                        F(" observed at %.3f s, used at %.3f s: age %.3f s", e.event_time_s(), in.use_time_s, age) +
                        " exceeds the " + std::string(idl::ToString(e.kind())) + F(" limit of %.3f s", limit->second));
    }
    if (e.observed_wall_ns() > 0 && in.use_wall_ns > 0) {
      const int64_t wall_age = in.use_wall_ns - e.observed_wall_ns();
      d.evidence.back().wall_age_ns(wall_age);
      const double wall_age_s = static_cast<double>(wall_age) / 1e9;
      d.max_wall_age_s = std::max(d.max_wall_age_s, wall_age_s);
      if (limit != cell_.freshness_s.end() && wall_age_s > limit->second) {
        const std::string line = what + F(" was observed %.3f s ago on the wall clock", wall_age_s) + ", past the " +
                                 std::string(idl::ToString(e.kind())) + F(" limit of %.3f s", limit->second);
        const double said_age_s =
            in.said_wall_ns > 0 ? static_cast<double>(in.said_wall_ns - e.observed_wall_ns()) / 1e9 : wall_age_s;
        if (said_age_s <= limit->second) {
          d.aged_in_mesh.push_back(line + F("; it was %.3f s old when the turn began %.3f s before", said_age_s,
                                            static_cast<double>(in.use_wall_ns - in.said_wall_ns) / 1e9));
        } else if (newest_age_s <= limit->second) {
          d.aged_in_mesh.push_back(line + F("; a newer observation of the scene, %.3f s old, came too late to be bound",
                                            newest_age_s));
        } else {
          d.stale.push_back(line);
        }
      }
    }
    if (e.arrival_time_s() > in.use_time_s + 1e-9) {
      d.stale.push_back(what + F(" arrived at %.3f s, after its use at %.3f s", e.arrival_time_s(), in.use_time_s));
    }
  }
  if (in.bound == nullptr) {
    d.stale.push_back("the snapshot the task was grounded in is no longer known");
  } else {
    for (const groundcell::SceneSnapshot* newer : in.observed) {
      if (newer->event_time_s() <= in.bound->event_time_s() || newer->id() == in.bound->id()) continue;
      for (const auto& b : t.bindings()) {
        const std::string fixture = b.fixture_label().to_string();
        if (!fixture.empty()) {
          const auto* was = FindFixture(*in.bound, fixture);
          const auto* now = FindFixture(*newer, fixture);
          if (was != nullptr && now != nullptr && was->occupancy() != now->occupancy()) {
            d.stale.push_back("socket " + fixture + " changed from " + std::string(idl::ToString(was->occupancy())) +
                              " to " + std::string(idl::ToString(now->occupancy())) +
                              F(" in the observation at %.3f s", newer->event_time_s()));
          }
          continue;
        }
        const auto* was = FindInstance(*in.bound, b.instance_id());
        const auto* now = FindInstance(*newer, b.instance_id());
        if (was == nullptr) continue;
        if (now == nullptr) {
          d.stale.push_back(b.instance_label().to_string() +
                            F(" is no longer observed at %.3f s", newer->event_time_s()));
          continue;
        }
        const bool base = was->pose().valid() && now->pose().valid();
        const double moved =
            base ? Distance(was->pose(), now->pose()) : Distance(was->pose_camera(), now->pose_camera());
        if (moved > kMoveTolerance_m) {
          d.stale.push_back(b.instance_label().to_string() +
                            F(" moved %.3f m in the observation at %.3f s, after the one bound at %.3f s", moved,
                              newer->event_time_s(), in.bound->event_time_s()));
        }
      }
    }
  }
  if (!d.stale.empty()) {
    d.reason = REASON_STALE_OBSERVATION;
    d.detail = d.stale.front();
    if (d.stale.size() > 1) d.detail += " (+" + std::to_string(d.stale.size() - 1) + " more)";
    return d;
  }
  if (!d.aged_in_mesh.empty()) {
    d.reason = REASON_DEADLINE_MISSED;
    d.detail = d.aged_in_mesh.front();
    if (d.aged_in_mesh.size() > 1) d.detail += " (+" + std::to_string(d.aged_in_mesh.size() - 1) + " more)";
    return d;
  }
  d.pass = true;
  return d;
}

}  // namespace groundcell::freshness
