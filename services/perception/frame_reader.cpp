// ReadFrame: image pairs through OpenCV, organised clouds through PCL (kept out of the header).
#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "groundcell/error.hpp"
#include "perception_core.hpp"

namespace groundcell::perception {
namespace {

std::string Size(int w, int h) {
  return std::to_string(w) + " x " + std::to_string(h);
}

void RequireFile(const std::string& path, const char* what) {
  if (path.empty()) throw Error(std::string("frame has no ") + what + " file");
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": " + what + " file is missing");
}

void RequireSize(const std::string& path, int w, int h, const FramesManifest& m) {
  if (w != m.width || h != m.height) {
    throw Error(path + ": is " + Size(w, h) + " but the manifest's intrinsics (" + m.file + ") say " +
                Size(m.width, m.height));
  }
}

FrameImages ReadImages(const ManifestFrame& frame, const FramesManifest& m) {
  RequireFile(frame.depth, "depth");
  RequireFile(frame.rgb, "rgb");
  FrameImages out;
  out.depth_mm = cv::imread(frame.depth, cv::IMREAD_UNCHANGED);
  if (out.depth_mm.empty()) throw Error(frame.depth + ": unreadable (not an image OpenCV can decode)");
  if (out.depth_mm.type() != CV_16UC1) {
    throw Error(frame.depth + ": depth must be 16-bit single-channel millimetres, found " +
                std::to_string(out.depth_mm.elemSize1() * 8) + "-bit with " + std::to_string(out.depth_mm.channels()) +
                " channel(s)");
  }
  RequireSize(frame.depth, out.depth_mm.cols, out.depth_mm.rows, m);
  cv::Mat rgb = cv::imread(frame.rgb, cv::IMREAD_UNCHANGED);
  if (rgb.empty()) throw Error(frame.rgb + ": unreadable (not an image OpenCV can decode)");
  switch (rgb.type()) {
    case CV_8UC3:
      out.bgr = rgb;
      break;
    case CV_8UC4:
      cv::cvtColor(rgb, out.bgr, cv::COLOR_BGRA2BGR);
      break;
    case CV_8UC1:
      cv::cvtColor(rgb, out.bgr, cv::COLOR_GRAY2BGR);
      break;
    default:
      throw Error(frame.rgb + ": colour must be 8-bit (1, 3 or 4 channels), found " +
                  std::to_string(rgb.elemSize1() * 8) + "-bit with " + std::to_string(rgb.channels()) + " channel(s)");
  }
  RequireSize(frame.rgb, out.bgr.cols, out.bgr.rows, m);
  return out;
}

FrameImages ReadCloud(const ManifestFrame& frame, const FramesManifest& m) {
  RequireFile(frame.cloud, "cloud");
  // The header first, checked here: PCL 1.13 crashes reading the data of a header it only warned about.
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  if (reader.readHeader(frame.cloud, blob, origin, orientation, version, data_type, data_idx) < 0 ||
      blob.fields.empty() || blob.width == 0 || blob.height == 0) {
    throw Error(frame.cloud + ": unreadable (not a PCD file PCL can load)");
  }
  bool has_x = false, has_y = false, has_z = false, has_rgb = false;
  for (const auto& f : blob.fields) {
    has_x |= f.name == "x";
    has_y |= f.name == "y";
    has_z |= f.name == "z";
    has_rgb |= f.name == "rgb" || f.name == "rgba";
  }
  if (!(has_x && has_y && has_z && has_rgb)) throw Error(frame.cloud + ": a frame cloud needs the fields x y z rgba");
  if (blob.height <= 1)
    throw Error(frame.cloud + ": not an organised cloud (height " + std::to_string(blob.height) + ")");
  RequireSize(frame.cloud, static_cast<int>(blob.width), static_cast<int>(blob.height), m);
  if (reader.read(frame.cloud, blob) < 0 || blob.width * blob.height == 0) {
    throw Error(frame.cloud + ": unreadable (the point data does not match the header)");
  }
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  FrameImages out;
  out.depth_mm.create(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_16UC1);
  out.bgr.create(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_8UC3);
  for (int v = 0; v < out.depth_mm.rows; ++v) {
    auto* d = out.depth_mm.ptr<uint16_t>(v);
    auto* c = out.bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < out.depth_mm.cols; ++u) {
      const pcl::PointXYZRGBA& p = cloud.at(u, v);
      const double mm = std::isfinite(p.z) ? std::round(p.z * 1000.0) : 0.0;
      d[u] = mm >= 1.0 && mm <= 65535.0 ? static_cast<uint16_t>(mm) : 0;
      c[u] = cv::Vec3b(p.b, p.g, p.r);
    }
  }
  return out;
}

}  // namespace

FrameImages ReadFrame(const ManifestFrame& frame, const FramesManifest& manifest) {
  return frame.cloud.empty() ? ReadImages(frame, manifest) : ReadCloud(frame, manifest);
}

}  // namespace groundcell::perception
