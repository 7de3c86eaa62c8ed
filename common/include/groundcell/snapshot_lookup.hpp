// Looking things up in one scene snapshot: an instance by ID, a fixture by label, and how far a
// pose moved between two observations. Shared by the gates that compare observations
// (freshness, approval).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "gc_records_fast.hpp"

namespace groundcell {

/** The instance `id` of snapshot `s`; nullptr when it has none. */
inline const groundcell::SceneInstance* FindInstance(const groundcell::SceneSnapshot& s, uint32_t id) {
  for (const auto& i : s.instances()) {
    if (i.instance_id() == id) return &i;
  }
  return nullptr;
}

/** The fixture labelled `label` (socket "A") of snapshot `s`; nullptr when it has none. */
inline const groundcell::FixtureObservation* FindFixture(const groundcell::SceneSnapshot& s, const std::string& label) {
  for (const auto& f : s.fixtures()) {
    if (f.label().to_string() == label) return &f;
  }
  return nullptr;
}

/** Straight-line distance between the positions of two poses (metres; frames assumed equal). */
inline double Distance(const groundcell::Pose3& a, const groundcell::Pose3& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d += (a.position()[i] - b.position()[i]) * (a.position()[i] - b.position()[i]);
  return std::sqrt(d);
}

}  // namespace groundcell
