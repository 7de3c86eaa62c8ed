#include "cell_scene.hpp"

#include <Eigen/Geometry>

#include "groundcell/provenance.hpp"

namespace groundcell::bench {

groundcell::SceneSnapshot CellSnapshot(const groundcell::CellConfig& cell, const std::string& session,
                                       uint64_t snapshot_id) {
  groundcell::SceneSnapshot s;
  s.id(snapshot_id);
  s.prov(groundcell::MakeProvenance("bench", s.id(), "", {}, 0.0));
  s.scene(session);
  s.camera(cell.cameras.front().id);
  s.frame_index(0);
  s.frame_count(1);
  s.event_time_s(0.0);
  s.arrival_time_s(0.05);
  s.calibrated(true);
  s.calibration_generation(cell.cameras.front().calibration_generation);
  const Eigen::Isometry3d cam_T_base = cell.cameras.front().pose.Isometry().inverse();
  auto add = [&](uint32_t id, const char* asset, const char* color, double x, double y, double height) {
    groundcell::SceneInstance in;
    in.instance_id(id);
    in.label("inst-" + std::to_string(id));
    const Eigen::Vector3d base(x, y, height / 2);
    const Eigen::Vector3d cam = cam_T_base * base;
    groundcell::Pose3 p;
    p.valid(true);
    p.frame().kind(groundcell::FRAME_KIND_BASE);
    p.position({base.x(), base.y(), base.z()});
    p.orientation({0, 0, 0, 1});
    in.pose(p);
    groundcell::Pose3 pc;
    pc.valid(true);
    pc.frame().kind(groundcell::FRAME_KIND_CAMERA);
    pc.frame().name(cell.cameras.front().id);
    pc.position({cam.x(), cam.y(), cam.z()});
    pc.orientation({0, 0, 0, 1});
    in.pose_camera(pc);
    in.size({0.08, 0.04, height});
    groundcell::ColorEstimate c;
    c.name(color);
    c.score(0.9);
    in.color(c);
    groundcell::CategoryScore cs;
    cs.asset(asset);
    cs.score(0.9);
    in.categories().push_back(cs);
    in.visibility(1.0);
    in.event_time_s(0.0);
    in.last_verified_s(0.0);
    s.instances().push_back(in);
  };
  add(1, "bracket_slotted", "blue", 0.40, 0.15, 0.04);
  add(2, "bracket_slotted", "blue", 0.42, -0.15, 0.04);
  add(3, "cap", "red", 0.55, 0.02, 0.012);
  for (const groundcell::FixtureConfig& f : cell.fixtures) {
    groundcell::FixtureObservation fo;
    fo.label(f.label);
    fo.instance_id(100 + static_cast<uint32_t>(f.label[0]));
    const bool occupied = f.label == "C";  // for the precondition gate's reject (case occupied)
    fo.occupancy(occupied ? groundcell::OCCUPANCY_STATE_OCCUPIED : groundcell::OCCUPANCY_STATE_EMPTY);
    fo.score(0.9);
    fo.bore_visible_fraction(1.0);
    fo.last_verified_s(0.0);
    s.fixtures().push_back(fo);
  }
  s.gripper().known(true);
  s.gripper().opening_m(cell.gripper.max_opening_m);
  s.tool().known(true);
  s.tool().ready(true);
  return s;
}

}  // namespace groundcell::bench
