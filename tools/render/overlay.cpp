#include "overlay.hpp"

#include <algorithm>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "gc_records_enums.hpp"
#include "groundcell/asset_library.hpp"

namespace groundcell::render {
namespace {

cv::Scalar InstanceColour(uint32_t id) {
  const uint32_t h = id * 2654435761u;
  return cv::Scalar(80 + (h & 127), 80 + ((h >> 8) & 127), 80 + ((h >> 16) & 127));
}

void Label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  constexpr double kScale = 0.35;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kScale, 1, &baseline);
  at.x = std::clamp(at.x, 0, std::max(0, img.cols - size.width));
  at.y = std::clamp(at.y, size.height + 1, img.rows - baseline);
  cv::rectangle(img, cv::Rect(at.x, at.y - size.height - 1, size.width, size.height + baseline + 1),
                cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, kScale, colour, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat PerceptionOverlay(const cv::Mat& bgr, const perception::Perceiver::Result& r, const CellConfig& cell,
                const FramesManifest& m) {
  cv::Mat out = bgr.clone();
  const SceneSnapshot& s = r.snapshot;
  for (const SceneInstance& in : s.instances()) {
    const cv::Mat mask = r.labels == in.instance_id();
    cv::Mat tint(out.size(), out.type(), InstanceColour(in.instance_id()));
    cv::Mat blended;
    cv::addWeighted(out, 0.55, tint, 0.45, 0.0, blended);
    blended.copyTo(out, mask);
  }
  for (const SceneInstance& in : s.instances()) {
    const cv::Scalar colour = InstanceColour(in.instance_id());
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(r.labels == in.instance_id(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(out, contours, -1, colour, 1);
    const cv::Rect box(in.box().x0(), in.box().y0(), in.box().x1() - in.box().x0(), in.box().y1() - in.box().y0());
    cv::rectangle(out, box, colour, 1);
    // the best category (perception sorts them): "unknown" when no asset fits, never a name at score 0
    const std::string category = in.categories().empty() ? kUnknownAsset : in.categories().front().asset().to_string();
    std::string name = in.color().name().to_string();
    if (in.color().ambiguous() && in.color().top().size() > 1) name += "/" + in.color().top()[1].name().to_string();
    Label(out, "#" + std::to_string(in.instance_id()) + " " + name + " " + category + (in.may_be_several() ? " several?" : ""),
          {box.x, box.y - 2}, colour);
  }
  // fixtures at their place in the cell, seen through the cell's camera
  const CameraConfig* cam = cell.Camera(m.camera);
  for (const FixtureObservation& f : s.fixtures()) {
    const FixtureConfig* fc = cell.Fixture(f.label().to_string());
    if (fc == nullptr || cam == nullptr) continue;
    const Eigen::Vector3d p = cam->pose.Isometry().inverse() * (fc->pose.xyz + Eigen::Vector3d(0, 0, 0.03));
    if (p.z() <= 0) continue;
    const cv::Point at(static_cast<int>(m.fx * p.x() / p.z() + m.cx), static_cast<int>(m.fy * p.y() / p.z() + m.cy));
    const cv::Scalar colour = f.occupancy() == OCCUPANCY_STATE_EMPTY      ? cv::Scalar(80, 220, 80)
                              : f.occupancy() == OCCUPANCY_STATE_OCCUPIED ? cv::Scalar(60, 60, 240)
                                                                          : cv::Scalar(40, 220, 240);
    cv::circle(out, at, 16, colour, 1, cv::LINE_AA);
    char text[64];
    std::snprintf(text, sizeof(text), "%s %s %.2f", f.label().to_string().c_str(),
                  std::string(idl::kOccupancyStateNames[static_cast<size_t>(f.occupancy())]).c_str(), f.score());
    Label(out, text, {at.x - 20, at.y + 30}, colour);
  }
  char head[160];
  std::snprintf(head, sizeof(head), "%s frame %u at %.2f s: %zu instances, %zu relations%s", m.recording.c_str(),
                s.frame_index(), s.event_time_s(), s.instances().size(), s.relations().size(),
                s.calibrated() ? "" : " (calibration missing)");
  Label(out, head, {4, 14}, cv::Scalar(255, 255, 255));
  return out;
}

}  // namespace groundcell::render
