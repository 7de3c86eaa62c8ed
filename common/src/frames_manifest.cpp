#include "groundcell/frames_manifest.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/yaml_config.hpp"

namespace fs = std::filesystem;

namespace groundcell {
namespace {

std::string FrameFile(YamlMap& m, std::string_view key, const fs::path& dir) {
  const auto name = m.OptString(key);
  if (!name) return "";
  const fs::path p = fs::path(*name).is_absolute() ? fs::path(*name) : dir / *name;
  if (!fs::is_regular_file(p)) m.Fail(key, "no file " + p.string());
  return p.string();
}

}  // namespace

void UseCamera(FramesManifest& m, const CameraConfig& cam) {
  m.camera = cam.id;
  m.calibration_generation = cam.calibration_generation;
  m.width = cam.width;
  m.height = cam.height;
  m.fx = cam.fx;
  m.fy = cam.fy;
  m.cx = cam.cx;
  m.cy = cam.cy;
}

FramesManifest LoadFramesManifest(const std::string& file) {
  YamlMap root(LoadYamlFile(file), file, "");
  const fs::path dir = fs::path(file).parent_path();
  FramesManifest m;
  m.file = file;
  m.recording = root.String("recording");
  m.cell_file = root.String("cell");
  if (!fs::is_regular_file(m.cell_file)) root.Fail("cell", "no cell file " + m.cell_file);
  m.camera = root.String("camera");
  const std::string cal = root.String("calibration");
  if (cal != "present" && cal != "missing") root.Fail("calibration", "expected present or missing");
  m.calibrated = cal == "present";
  const int64_t gen = root.Int("calibration_generation");
  if (gen < 0 || gen > 1000000) root.Fail("calibration_generation", "expected a generation number 0..1000000");
  m.calibration_generation = static_cast<uint32_t>(gen);
  YamlMap in = root.Map("intrinsics");
  m.width = static_cast<int>(in.Int("width"));
  m.height = static_cast<int>(in.Int("height"));
  if (m.width <= 0 || m.height <= 0 || m.width > 8192 || m.height > 8192) in.Fail("width", "image size out of range");
  m.fx = in.Number("fx");
  m.fy = in.Number("fy");
  m.cx = in.Number("cx");
  m.cy = in.Number("cy");
  if (!(m.fx > 0) || !(m.fy > 0)) in.Fail("fx", "focal lengths must be positive");
  m.intrinsics_source = in.OptString("source").value_or("");
  in.Finish();
  YamlMap robot = root.Map("robot_state");
  m.gripper_holding = robot.Bool("gripper_holding");
  m.tool_ready = robot.Bool("tool_ready");
  robot.Finish();
  double last = -1e300;
  uint32_t index = 0;
  for (YamlMap& f : root.MapList("frames")) {
    ManifestFrame fr;
    fr.index = index++;
    fr.at_s = f.Number("at");
    if (fr.at_s < last) f.Fail("at", "frames must be in time order");
    last = fr.at_s;
    fr.rgb = FrameFile(f, "rgb", dir);
    fr.depth = FrameFile(f, "depth", dir);
    fr.cloud = FrameFile(f, "cloud", dir);
    fr.truth = FrameFile(f, "truth", dir);
    if (fr.cloud.empty() && (fr.rgb.empty() || fr.depth.empty())) f.Fail("", "a frame is rgb + depth, or cloud");
    f.Finish();
    m.frames.push_back(fr);
  }
  if (m.frames.empty()) root.Fail("frames", "a recording needs at least one frame");
  root.Finish();
  return m;
}

void WriteFramesManifest(const FramesManifest& m, const std::string& file) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "recording" << YAML::Value << m.recording;
  out << YAML::Key << "cell" << YAML::Value << m.cell_file;
  out << YAML::Key << "camera" << YAML::Value << m.camera;
  out << YAML::Key << "calibration" << YAML::Value << (m.calibrated ? "present" : "missing");
  out << YAML::Key << "calibration_generation" << YAML::Value << m.calibration_generation;
  out << YAML::Key << "intrinsics" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << m.width << YAML::Key << "height" << YAML::Value << m.height;
  out << YAML::Key << "fx" << YAML::Value << m.fx << YAML::Key << "fy" << YAML::Value << m.fy;
  out << YAML::Key << "cx" << YAML::Value << m.cx << YAML::Key << "cy" << YAML::Value << m.cy;
  if (!m.intrinsics_source.empty()) out << YAML::Key << "source" << YAML::Value << m.intrinsics_source;
  out << YAML::EndMap;
  out << YAML::Key << "robot_state" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "gripper_holding" << YAML::Value << m.gripper_holding;
  out << YAML::Key << "tool_ready" << YAML::Value << m.tool_ready;
  out << YAML::EndMap;
  out << YAML::Key << "frames" << YAML::Value << YAML::BeginSeq;
  for (const ManifestFrame& f : m.frames) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "at" << YAML::Value << f.at_s;
    if (!f.rgb.empty()) out << YAML::Key << "rgb" << YAML::Value << f.rgb;
    if (!f.depth.empty()) out << YAML::Key << "depth" << YAML::Value << f.depth;
    if (!f.cloud.empty()) out << YAML::Key << "cloud" << YAML::Value << f.cloud;
    if (!f.truth.empty()) out << YAML::Key << "truth" << YAML::Value << f.truth;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  WriteFileAtomic(file, std::string(out.c_str()) + "\n");
}

FramesManifest ManifestFromScene(const SceneConfig& scene, const CellConfig& cell) {
  if (scene.frames.empty()) throw Error(scene.file + ": the scene lists no frames (render it first)");
  FramesManifest m;
  m.recording = scene.name;
  m.cell_file = fs::absolute(scene.cell_file).lexically_normal().string();
  m.camera = scene.frames.front().camera;
  m.calibrated = scene.calibrated;
  if (const CameraConfig* cam = cell.Camera(m.camera)) {
    UseCamera(m, *cam);
    m.intrinsics_source = "camera " + cam->id + " of " + cell.file;
  }
  if (scene.calibration_generation) m.calibration_generation = *scene.calibration_generation;
  if (scene.intrinsics) {
    m.fx = (*scene.intrinsics)[0];
    m.fy = (*scene.intrinsics)[1];
    m.cx = (*scene.intrinsics)[2];
    m.cy = (*scene.intrinsics)[3];
    m.intrinsics_source = "intrinsics: of " + scene.file;
  }
  if (m.width == 0) {
    m.width = 640;  // a real recording with a camera the cell does not know: Kinect-size frames
    m.height = 480;
  }
  m.gripper_holding = scene.gripper_holding.has_value();
  m.tool_ready = scene.tool_ready;
  uint32_t index = 0;
  for (const SceneFrame& f : scene.frames) {
    ManifestFrame mf;
    mf.index = index++;
    mf.at_s = f.at_s;
    mf.rgb = f.rgb.empty() ? "" : fs::absolute(f.rgb).lexically_normal().string();
    mf.depth = f.depth.empty() ? "" : fs::absolute(f.depth).lexically_normal().string();
    mf.cloud = f.cloud.empty() ? "" : fs::absolute(f.cloud).lexically_normal().string();
    m.frames.push_back(mf);
  }
  return m;
}

}  // namespace groundcell
