// Scene snapshots written by hand for node tests over the in-memory bus: a calibrated frame of
// session "s1" with objects placed in the robot-base frame, and sockets A, B and C empty.
#pragma once

#include <cstdint>
#include <string>

#include "gc_records_fast.hpp"

namespace groundcell::testing {

/** Frame `index` of `count` of session "s1", record ID `id`, observed at `at` (arrives 50 ms later), sockets A-C empty. */
inline groundcell::SceneSnapshot EmptyFrame(uint64_t id, uint32_t index, uint32_t count, double at) {
  groundcell::SceneSnapshot s;
  s.id(id);
  s.scene("s1");
  s.camera("cam-1");
  s.frame_index(index);
  s.frame_count(count);
  s.event_time_s(at);
  s.arrival_time_s(at + 0.05);
  s.calibrated(true);
  s.calibration_generation(1);
  for (const char* label : {"A", "B", "C"}) {
    groundcell::FixtureObservation f;
    f.label(label);
    f.occupancy(OCCUPANCY_STATE_EMPTY);
    f.last_verified_s(at);
    s.fixtures().push_back(f);
  }
  return s;
}

/** Adds object `id` ("inst-<id>") of `asset` and `color` at (x, y) in the base frame, seen when the frame was. */
inline void AddObject(groundcell::SceneSnapshot& s, uint32_t id, const char* asset, const char* color, double x,
                      double y) {
  groundcell::SceneInstance in;
  in.instance_id(id);
  in.label("inst-" + std::to_string(id));
  groundcell::Pose3 p;
  p.valid(true);
  p.frame().kind(FRAME_KIND_BASE);
  p.position({x, y, 0.01});
  p.orientation({0, 0, 0, 1});
  in.pose(p);
  in.pose_camera(p);
  in.size({0.08, 0.04, 0.02});
  groundcell::ColorEstimate c;
  c.name(color);
  in.color(c);
  groundcell::CategoryScore cs;
  cs.asset(asset);
  cs.score(0.9);
  in.categories().push_back(cs);
  in.event_time_s(s.event_time_s());
  in.last_verified_s(s.event_time_s());
  s.instances().push_back(in);
}

}  // namespace groundcell::testing
