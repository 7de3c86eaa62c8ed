// ReadFrame: image pairs through OpenCV, organised clouds through PCL (kept out of the header).
#include "frame_reader.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "groundcell/error.hpp"

namespace groundcell::perception {
namespace {

std::string Size(int w, int h) {
  return std::to_string(w) + " x " + std::to_string(h);
}

std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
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

/** Why depth points are unusable, counted while converting, so the error can say which it is. */
struct DepthCount {
  size_t ok = 0, nan = 0, zero = 0, negative = 0, too_far = 0;

  void Add(float z_m) {
    if (!std::isfinite(z_m)) {
      ++nan;
    } else if (z_m == 0.0F) {
      ++zero;
    } else if (z_m < 0.0F) {
      ++negative;
    } else if (z_m * 1000.0F > 65535.0F) {
      ++too_far;
    } else {
      ++ok;
    }
  }

  /** Throws when fewer than MinUsableDepthPoints are usable, naming the commonest reason. */
  void Require(const std::string& path, int w, int h) const {
    const size_t need = MinUsableDepthPoints(w, h);
    if (ok >= need) return;
    const size_t total = static_cast<size_t>(w) * static_cast<size_t>(h);
    std::string why = "z = NaN";
    size_t most = nan;
    if (zero > most) most = zero, why = "z = 0";
    if (negative > most) most = negative, why = "z < 0 (behind the camera)";
    if (too_far > most) most = too_far, why = "z beyond 65.5 m (millimetres stored as metres?)";
    throw Error(path + ": no usable depth: " + std::to_string(ok) + " of " + std::to_string(total) +
                " points usable, at least " + std::to_string(need) + " needed; " + std::to_string(most) + " have " +
                why);
  }
};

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
  const size_t usable = static_cast<size_t>(cv::countNonZero(out.depth_mm));
  if (usable < MinUsableDepthPoints(m.width, m.height)) {
    throw Error(frame.depth + ": no usable depth: " + std::to_string(usable) + " of " +
                std::to_string(out.depth_mm.total()) + " pixels non-zero, at least " +
                std::to_string(MinUsableDepthPoints(m.width, m.height)) + " needed");
  }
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

const char* TypeLetter(uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::INT64:
      return "I";
    case pcl::PCLPointField::UINT8:
    case pcl::PCLPointField::UINT16:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::UINT64:
      return "U";
    case pcl::PCLPointField::FLOAT32:
    case pcl::PCLPointField::FLOAT64:
      return "F";
    default:
      return "?";
  }
}

std::string Describe(const pcl::PCLPointField& f) {
  return "TYPE " + std::string(TypeLetter(f.datatype)) + " SIZE " + std::to_string(pcl::getFieldSize(f.datatype)) +
         " COUNT " + std::to_string(f.count);
}

/**
 * The header's fields, each checked for what PCL's conversion maps: a field of another type or
 * count is silently left unmapped by pcl::fromPCLPointCloud2 (zeros, black), so it is an error here.
 */
bool CheckFields(const std::string& path, const pcl::PCLPointCloud2& blob) {
  bool has_x = false, has_y = false, has_z = false, has_colour = false, has_label = false;
  for (const auto& f : blob.fields) {
    const bool one_float = f.datatype == pcl::PCLPointField::FLOAT32 && f.count == 1;
    const bool one_uint = f.datatype == pcl::PCLPointField::UINT32 && f.count == 1;
    if (f.name == "x" || f.name == "y" || f.name == "z") {
      if (!one_float) {
        throw Error(path + ": field " + f.name + " is " + Describe(f) +
                    "; a frame cloud needs float32 x y z (TYPE F SIZE 4 COUNT 1)");
      }
      has_x |= f.name == "x";
      has_y |= f.name == "y";
      has_z |= f.name == "z";
    } else if (f.name == "rgba" || f.name == "rgb") {
      if (!(one_uint || (f.name == "rgb" && one_float))) {
        throw Error(path + ": field " + f.name + " is " + Describe(f) +
                    "; colour must be one packed 4-byte value (rgba U 4 COUNT 1, or rgb F 4 COUNT 1)");
      }
      has_colour = true;
    } else if (f.name == "label") {
      if (!one_uint) throw Error(path + ": field label is " + Describe(f) + "; labels must be U 4 COUNT 1");
      has_label = true;
    }
  }
  if (!(has_x && has_y && has_z && has_colour)) throw Error(path + ": a frame cloud needs the fields x y z rgba");
  return has_label;
}

/**
 * PCL reads ASCII values with atof when a stream read fails, so "abc" would become 0: every token
 * is checked here first (a number, or nan), and every line has the header's number of values.
 */
void CheckAsciiData(const std::string& path, const pcl::PCLPointCloud2& blob, unsigned int data_idx) {
  // the field of every value of a line (a field of COUNT n gives n values)
  std::vector<const pcl::PCLPointField*> value_field;
  for (const auto& f : blob.fields) {
    for (uint32_t k = 0; k < std::max<uint32_t>(f.count, 1); ++k) value_field.push_back(&f);
  }
  const size_t values_per_point = value_field.size();
  std::ifstream in(path, std::ios::binary);
  std::string line;
  size_t line_no = 0;
  while (static_cast<std::streamoff>(in.tellg()) < static_cast<std::streamoff>(data_idx) && std::getline(in, line)) {
    ++line_no;
  }
  if (!in) throw Error(path + ": unreadable (the header's data offset is past the end)");
  size_t points = 0;
  const size_t expected = static_cast<size_t>(blob.width) * blob.height;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;  // PCL skips only empty lines: a line of spaces would be a point of zeros
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      throw Error(path + ": line " + std::to_string(line_no) + " holds only white space, not a point");
    }
    std::istringstream tokens(line);
    std::string token;
    size_t n = 0;
    while (tokens >> token) {
      const pcl::PCLPointField* f = n < value_field.size() ? value_field[n] : nullptr;
      const bool unsigned_field = f != nullptr && TypeLetter(f->datatype)[0] == 'U';
      bool ok = false;
      if (unsigned_field) {
        // PCL reads U values as integers: a sign, an exponent or a fraction would change them
        ok = token.find_first_not_of("0123456789") == std::string::npos && token.size() <= 10;
      } else {
        char* end = nullptr;
        std::strtod(token.c_str(), &end);
        ok = end != token.c_str() && *end == '\0';
      }
      if (!ok) {
        const std::string field = f != nullptr ? " (" + f->name + ")" : "";
        throw Error(path + ": line " + std::to_string(line_no) + ": '" + token.substr(0, 32) + "' in value " +
                    std::to_string(n + 1) + field + (unsigned_field ? " is not an unsigned integer" : " is not a number"));
      }
      ++n;
    }
    if (n != values_per_point) {
      throw Error(path + ": line " + std::to_string(line_no) + ": " + std::to_string(n) + " values, the header's fields make " +
                  std::to_string(values_per_point));
    }
    ++points;
  }
  if (points != expected) {
    throw Error(path + ": " + std::to_string(points) + " points of data, the header says " + std::to_string(expected));
  }
}

/**
 * WIDTH, HEIGHT and POINTS read from the header text before PCL sees the file: PCL multiplies
 * them in 32 bits and reserves POINTS x point size before checking anything, so a header of
 * 65536 x 65537 or POINTS 200000000 in a short file would overflow or exhaust memory.
 */
void PreflightHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::map<std::string, uint64_t> sizes;
  for (int i = 0; i < 64 && std::getline(in, line); ++i) {
    std::istringstream words(line);
    std::string key, value;
    words >> key >> value;
    if (key == "DATA") break;
    if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (value.empty() || value.size() > 12 || value.find_first_not_of("0123456789") != std::string::npos) {
        throw Error(path + ": header: " + key + " '" + value.substr(0, 16) + "' is not a count");
      }
      sizes[key] = std::stoull(value);
    }
  }
  if (sizes.count("WIDTH") == 0 || sizes.count("HEIGHT") == 0) return;  // PCL's own message then
  const uint64_t w = sizes["WIDTH"], h = sizes["HEIGHT"];
  if (w > kMaxCloudSide || h > kMaxCloudSide) {
    throw Error(path + ": header: WIDTH " + std::to_string(w) + " HEIGHT " + std::to_string(h) +
                ": a frame cloud is at most " + std::to_string(kMaxCloudSide) + " points a side");
  }
  if (sizes.count("POINTS") != 0 && sizes["POINTS"] != w * h) {
    throw Error(path + ": header: POINTS " + std::to_string(sizes["POINTS"]) + " is not WIDTH x HEIGHT = " +
                std::to_string(w * h));
  }
}

/** The fields must lie one after another inside a point, as COUNT and SIZE place them. */
void CheckLayout(const std::string& path, const pcl::PCLPointCloud2& blob) {
  std::vector<std::pair<uint32_t, uint32_t>> spans;
  for (const auto& f : blob.fields) {
    const uint32_t size = static_cast<uint32_t>(pcl::getFieldSize(f.datatype)) * std::max<uint32_t>(f.count, 1);
    if (size == 0 || f.offset + size > blob.point_step) {
      throw Error(path + ": field " + f.name + " does not fit in a point of " + std::to_string(blob.point_step) +
                  " bytes (" + Describe(f) + ")");
    }
    spans.emplace_back(f.offset, f.offset + size);
  }
  std::sort(spans.begin(), spans.end());
  for (size_t i = 1; i < spans.size(); ++i) {
    if (spans[i].first < spans[i - 1].second) throw Error(path + ": the header's fields overlap (a COUNT of 0 or less?)");
  }
}

/** Two 1-D least-squares fits, u against x/z and v against y/z, over the points with z > 0. */
class PinholeFit {
 public:
  void Add(double x, double y, double z, int u, int v) {
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) || z <= 0) return;
    u_.Add(x / z, u);
    v_.Add(y / z, v);
  }
  CloudIntrinsics Result() const {
    CloudIntrinsics out;
    out.points = u_.n;
    if (u_.n < 3) return out;
    u_.Solve(out.fx, out.cx);
    v_.Solve(out.fy, out.cy);
    out.rms_px = std::sqrt((u_.Residual(out.fx, out.cx) + v_.Residual(out.fy, out.cy)) / (2.0 * u_.n));
    return out;
  }

 private:
  struct Axis {
    size_t n = 0;
    double sa = 0, saa = 0, sp = 0, sap = 0, spp = 0;
    void Add(double a, double p) {
      ++n;
      sa += a, saa += a * a, sp += p, sap += a * p, spp += p * p;
    }
    void Solve(double& f, double& c) const {
      const double den = static_cast<double>(n) * saa - sa * sa;
      f = den > 0 ? (static_cast<double>(n) * sap - sa * sp) / den : 0;
      c = (sp - f * sa) / static_cast<double>(n);
    }
    double Residual(double f, double c) const {  // sum of (p - f a - c)^2, expanded
      const double nn = static_cast<double>(n);
      return std::max(0.0, spp + f * f * saa + nn * c * c - 2 * f * sap - 2 * c * sp + 2 * f * c * sa);
    }
  };
  Axis u_, v_;
};

/** The cloud's own x/y must agree with the intrinsics perception will project its depth with. */
void CheckIntrinsics(const std::string& path, const CloudIntrinsics& fit, const FramesManifest& m) {
  const bool focal_ok = std::abs(fit.fx - m.fx) <= kIntrinsicsFocalTolerance * m.fx &&
                        std::abs(fit.fy - m.fy) <= kIntrinsicsFocalTolerance * m.fy;
  const bool centre_ok = std::abs(fit.cx - m.cx) <= kIntrinsicsCentreTolerancePx &&
                         std::abs(fit.cy - m.cy) <= kIntrinsicsCentreTolerancePx;
  if (focal_ok && centre_ok) return;
  const std::string where = m.intrinsics_source.empty() ? m.file : m.intrinsics_source;
  throw Error(path + ": its x/y give intrinsics {fx: " + Fixed(fit.fx, 2) + ", fy: " + Fixed(fit.fy, 2) +
              ", cx: " + Fixed(fit.cx, 2) + ", cy: " + Fixed(fit.cy, 2) + "} but those in use (" + where +
              ") are fx " + Fixed(m.fx, 2) + " fy " + Fixed(m.fy, 2) + " cx " + Fixed(m.cx, 2) + " cy " +
              Fixed(m.cy, 2));
}

FrameImages ReadCloud(const ManifestFrame& frame, const FramesManifest& m) {
  RequireFile(frame.cloud, "cloud");
  CloudFrame cloud = ReadCloudFile(frame.cloud);
  RequireSize(frame.cloud, cloud.images.depth_mm.cols, cloud.images.depth_mm.rows, m);
  CheckIntrinsics(frame.cloud, cloud.intrinsics, m);
  return std::move(cloud.images);
}

}  // namespace

size_t MinUsableDepthPoints(int width, int height) {
  const size_t total = static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0));
  return std::max<size_t>(100, total / 100);
}

CloudFrame ReadCloudFile(const std::string& path) {
  RequireFile(path, "cloud");
  // The header first, checked here: PCL 1.13 crashes reading the data of a header it only warned about.
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  PreflightHeader(path);
  if (reader.readHeader(path, blob, origin, orientation, version, data_type, data_idx) < 0 ||
      blob.fields.empty() || blob.width == 0 || blob.height == 0) {
    throw Error(path + ": unreadable (not a PCD file PCL can load)");
  }
  const bool has_label = CheckFields(path, blob);
  if (blob.height <= 1) throw Error(path + ": not an organised cloud (height " + std::to_string(blob.height) + ")");
  CheckLayout(path, blob);
  if (data_type == 0) CheckAsciiData(path, blob, data_idx);
  if (reader.read(path, blob) < 0 || blob.width * blob.height == 0 ||
      blob.data.size() != static_cast<uint64_t>(blob.width) * blob.height * blob.point_step) {
    throw Error(path + ": unreadable (the point data does not match the header)");
  }
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  CloudFrame out;
  out.images.depth_mm.create(h, w, CV_16UC1);
  out.images.bgr.create(h, w, CV_8UC3);
  DepthCount depth;
  PinholeFit fit;
  bool any_colour = false;
  for (int v = 0; v < h; ++v) {
    auto* d = out.images.depth_mm.ptr<uint16_t>(v);
    auto* c = out.images.bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < w; ++u) {
      const pcl::PointXYZRGBA& p = cloud.at(u, v);
      depth.Add(p.z);
      fit.Add(p.x, p.y, p.z, u, v);
      const double mm = std::isfinite(p.z) ? std::round(p.z * 1000.0) : 0.0;
      d[u] = mm >= 1.0 && mm <= 65535.0 ? static_cast<uint16_t>(mm) : 0;
      c[u] = cv::Vec3b(p.b, p.g, p.r);
      any_colour |= d[u] != 0 && (p.r | p.g | p.b) != 0;
    }
  }
  depth.Require(path, w, h);
  if (!any_colour) throw Error(path + ": no colour: every point with depth has rgba 0");
  out.intrinsics = fit.Result();
  if (out.intrinsics.rms_px > kPinholeMaxRmsPx || !(out.intrinsics.fx > 0) || !(out.intrinsics.fy > 0)) {
    throw Error(path + ": its x/y are not a pinhole projection in the camera optical frame (fit residual " +
                Fixed(out.intrinsics.rms_px, 2) + " px, fx " + Fixed(out.intrinsics.fx, 2) + ")");
  }
  if (has_label) {
    pcl::PointCloud<pcl::PointXYZL> labelled;
    pcl::fromPCLPointCloud2(blob, labelled);
    out.labels.create(h, w, CV_32SC1);
    for (int v = 0; v < h; ++v) {
      auto* l = out.labels.ptr<int32_t>(v);
      for (int u = 0; u < w; ++u) l[u] = static_cast<int32_t>(labelled.at(u, v).label);
    }
  }
  return out;
}

FrameImages ReadFrame(const ManifestFrame& frame, const FramesManifest& manifest) {
  return frame.cloud.empty() ? ReadImages(frame, manifest) : ReadCloud(frame, manifest);
}

}  // namespace groundcell::perception
