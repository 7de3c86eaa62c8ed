#include "evidence_recheck.hpp"

#include <cmath>
#include <cstdio>

#include "gc_records_enums.hpp"
#include "groundcell/snapshot_lookup.hpp"

namespace groundcell::approval {

std::string StaleAtDecision(const groundcell::GroundedTask& task, const groundcell::SceneSnapshot* bound,
                            const groundcell::SceneSnapshot* newest, const CellConfig& cell, int64_t now_wall_ns) {
  if (newest == nullptr || bound == nullptr) return "no observation of the task's scene is at hand at decision time";
  const auto limit = cell.freshness_s.find(EVIDENCE_KIND_INSTANCE);
  char b[256];
  if (limit != cell.freshness_s.end() && newest->observed_wall_ns() > 0) {
    const double age_s = static_cast<double>(now_wall_ns - newest->observed_wall_ns()) / 1e9;
    if (age_s > limit->second) {
      // no measured wall-clock age in the text: it is hashed with the verdict, and a replay must give the same
      std::snprintf(b, sizeof b,
                    "the newest observation of scene '%s' was older at the decision than the instance limit of "
                    "%.3f s: nothing shows the bound objects are still where they were",
                    newest->scene().c_str(), limit->second);
      return b;
    }
  }
  if (newest->id() == bound->id()) return "";
  for (const auto& binding : task.bindings()) {
    const std::string fixture = binding.fixture_label().to_string();
    if (!fixture.empty()) {
      const auto* was = FindFixture(*bound, fixture);
      const auto* now = FindFixture(*newest, fixture);
      if (was == nullptr) continue;
      if (now == nullptr) return "socket " + fixture + " is not in the observation made during the review";
      if (was->occupancy() != now->occupancy()) {
        return "socket " + fixture + " changed from " + std::string(idl::ToString(was->occupancy())) + " to " +
               std::string(idl::ToString(now->occupancy())) + " during the review";
      }
      continue;
    }
    const auto* was = FindInstance(*bound, binding.instance_id());
    if (was == nullptr) continue;
    const auto* now = FindInstance(*newest, binding.instance_id());
    if (now == nullptr) {
      return binding.instance_label().to_string() + " (instance " + std::to_string(binding.instance_id()) +
             ") is not in the observation made during the review";
    }
    const bool base = was->pose().valid() && now->pose().valid();
    const double moved = base ? Distance(was->pose(), now->pose()) : Distance(was->pose_camera(), now->pose_camera());
    if (moved > kMovedAtDecision_m) {
      std::snprintf(b, sizeof b, "%s moved %.3f m during the review (observed again after it was bound)",
                    binding.instance_label().c_str(), moved);
      return b;
    }
  }
  return "";
}

}  // namespace groundcell::approval
