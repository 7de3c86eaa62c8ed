#include "approval_picture.hpp"

#include <algorithm>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "groundcell/snapshot_lookup.hpp"

namespace groundcell::approval {

namespace {

const cv::Scalar kBound(60, 220, 60);      // bound objects: green
const cv::Scalar kSocket(240, 200, 40);    // bound sockets: cyan-blue
const cv::Scalar kPath(0, 140, 255);       // the TCP path: orange
const cv::Scalar kPrecontact(255, 0, 255); // the pre-contact pose: magenta
const cv::Scalar kText(255, 255, 255);

void Label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  constexpr double kScale = 0.45;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kScale, 1, &baseline);
  at.x = std::clamp(at.x, 0, std::max(0, img.cols - size.width));
  at.y = std::clamp(at.y, size.height + 1, std::max(size.height + 1, img.rows - baseline));
  cv::rectangle(img, cv::Rect(at.x, at.y - size.height - 1, size.width, size.height + baseline + 1),
                cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, kScale, colour, 1, cv::LINE_AA);
}

/** `p` (base frame) in pixels through `cam`; false when it is behind the camera. */
bool Project(const CameraConfig& cam, const Eigen::Vector3d& p, cv::Point* out) {
  const Eigen::Vector3d c = cam.pose.Isometry().inverse() * p;
  if (c.z() <= 1e-3) return false;
  *out = cv::Point(static_cast<int>(std::lround(cam.fx * c.x() / c.z() + cam.cx)),
                   static_cast<int>(std::lround(cam.fy * c.y() / c.z() + cam.cy)));
  return true;
}


}  // namespace

Picture DrawPicture(const PictureInputs& in) {
  Picture out;
  if (in.camera == nullptr || in.request == nullptr) {
    out.note = "no camera of the cell matches the recording: no picture";
    return out;
  }
  cv::Mat img;
  if (!in.rgb_file.empty()) img = cv::imread(in.rgb_file, cv::IMREAD_COLOR);
  if (img.empty()) {
    out.note = in.rgb_file.empty() ? "the recording has no RGB frame: drawn on a blank canvas"
                                   : "the frame " + in.rgb_file + " could not be read: drawn on a blank canvas";
    img = cv::Mat(std::max(1, in.camera->height), std::max(1, in.camera->width), CV_8UC3, cv::Scalar(48, 48, 48));
  }
  const groundcell::ApprovalRequest& r = *in.request;
  for (const auto& b : r.bindings()) {
    if (b.fixture_label().size() != 0) {
      // a socket: ringed where the cell's camera sees its top
      for (const auto& f : in.snapshot != nullptr ? in.snapshot->fixtures() : std::vector<groundcell::FixtureObservation>{}) {
        if (f.label() != b.fixture_label() || !f.pose().valid()) continue;
        cv::Point at;
        const Eigen::Vector3d top(f.pose().position()[0], f.pose().position()[1], f.pose().position()[2]);
        if (!Project(*in.camera, top, &at)) continue;
        cv::circle(img, at, 18, kSocket, 2, cv::LINE_AA);
        Label(img, b.ref().to_string() + ": socket " + b.fixture_label().to_string(), {at.x - 30, at.y + 34}, kSocket);
      }
      continue;
    }
    const groundcell::SceneInstance* inst = in.snapshot != nullptr ? FindInstance(*in.snapshot, b.instance_id()) : nullptr;
    if (inst == nullptr) continue;
    const cv::Rect box(inst->box().x0(), inst->box().y0(), inst->box().x1() - inst->box().x0(),
                       inst->box().y1() - inst->box().y0());
    cv::rectangle(img, box, kBound, 2);
    char text[96];
    std::snprintf(text, sizeof text, "%s: %s (#%u, %.2f)", b.ref().c_str(), b.instance_label().c_str(),
                  b.instance_id(), b.score());
    Label(img, text, {box.x, box.y - 3}, kBound);
  }
  std::vector<cv::Point> path;
  for (const Eigen::Vector3d& p : in.tcp_path) {
    cv::Point at;
    if (Project(*in.camera, p, &at)) path.push_back(at);
  }
  if (path.size() >= 2) cv::polylines(img, path, false, kPath, 2, cv::LINE_AA);
  if (!path.empty()) {
    cv::circle(img, path.front(), 5, kPath, cv::FILLED, cv::LINE_AA);
    cv::drawMarker(img, path.back(), kPath, cv::MARKER_TILTED_CROSS, 12, 2);
  }
  if (r.precontact_pose().valid()) {
    cv::Point at;
    const auto& q = r.precontact_pose().position();
    if (Project(*in.camera, Eigen::Vector3d(q[0], q[1], q[2]), &at)) {
      cv::drawMarker(img, at, kPrecontact, cv::MARKER_DIAMOND, 14, 2);
      Label(img, "pre-contact", {at.x + 10, at.y - 6}, kPrecontact);
    }
  }
  char head[200];
  std::snprintf(head, sizeof head, "hash %.8s  path %u waypoints, %.2f rad, clearance %.1f mm%s%s",
                r.content_sha256().c_str(), r.path_waypoints(), r.path_length_rad(), r.min_clearance_m() * 1000,
                r.contact_skill().size() == 0 ? "" : ", contact ", r.contact_skill().c_str());
  Label(img, head, {4, 16}, kText);
  if (in.tcp_path.size() > path.size()) {
    if (!out.note.empty()) out.note += "; ";
    out.note += std::to_string(in.tcp_path.size() - path.size()) + " path points behind the camera";
  }
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) {
    out.note = "the picture could not be encoded as PNG";
    return out;
  }
  out.png.assign(buf.begin(), buf.end());
  return out;
}

}  // namespace groundcell::approval
