// The approval request's picture (issue "Approval, simulated execution and independent
// evaluation", item 1): the observed frame, with the bound objects boxed and named, the bound
// sockets ringed, and the planned TCP path (forward kinematics of every waypoint, through the
// cell's camera) drawn over it from start to end, with the pre-contact pose marked. OpenCV, no DDS.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::approval {

struct PictureInputs {
  std::string rgb_file;                            // the frame's colour image; "" when the recording has none
  const CameraConfig* camera = nullptr;            // the cell's camera of the recording
  const groundcell::SceneSnapshot* snapshot = nullptr;  // the observation the task was bound in
  const groundcell::ApprovalRequest* request = nullptr;  // bindings, skills, pre-contact pose
  std::vector<Eigen::Vector3d> tcp_path;           // TCP positions (base frame) along the planned path
};

struct Picture {
  std::string png;   // encoded PNG; empty when nothing could be drawn
  std::string note;  // what is missing from it ("the recording has no RGB frame: drawn on a blank canvas")
};

/** Draws the picture. Never throws for an unreadable frame: the note says what happened. */
Picture DrawPicture(const PictureInputs& in);

}  // namespace groundcell::approval
