#include "groundcell/scene_config.hpp"

#include <filesystem>
#include <map>
#include <set>

#include "groundcell/pose_yaml.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/yaml_config.hpp"

namespace groundcell {

namespace fs = std::filesystem;

const SceneObject* SceneConfig::Object(const std::string& id) const {
  for (const auto& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

std::optional<std::array<int, 3>> PaletteColor(const std::string& name) {
  static const std::map<std::string, std::array<int, 3>> palette{
      {"red", {200, 30, 30}},    {"orange", {235, 130, 20}}, {"yellow", {230, 210, 40}},
      {"green", {40, 160, 60}},  {"blue", {30, 70, 200}},    {"purple", {130, 50, 170}},
      {"pink", {235, 130, 170}}, {"brown", {120, 70, 45}},   {"black", {25, 25, 25}},
      {"white", {235, 235, 235}}, {"gray", {128, 128, 128}}};
  auto it = palette.find(name);
  if (it == palette.end()) return std::nullopt;
  return it->second;
}

const std::vector<std::string>& PaletteNames() {
  static const std::vector<std::string> names{"red",  "orange", "yellow", "green", "blue", "purple",
                                              "pink", "brown",  "black",  "white", "gray"};
  return names;
}

namespace {

std::string ExistingFile(YamlMap& m, std::string_view key, const fs::path& dir) {
  const auto name = m.OptString(key);
  if (!name) return "";
  const fs::path p = dir / *name;
  if (!fs::is_regular_file(p)) m.Fail(key, "no file " + p.string());
  return p.string();
}

/** A palette name (kept in `name`) or [r, g, b] integers 0-255. */
std::array<int, 3> ReadColor(YamlMap& o, std::string& name) {
  std::optional<std::string> word;
  try {
    word = o.OptString("color");
  } catch (const ConfigError&) {
    // not a single word: [r, g, b] below
  }
  if (word) {
    auto rgb = PaletteColor(*word);
    if (!rgb) o.Fail("color", "unknown colour '" + *word + "' (palette: red orange yellow green blue purple pink brown black white gray)");
    name = *word;
    return *rgb;
  }
  const std::vector<double> v = o.NumberList("color");
  if (v.size() != 3) o.Fail("color", "a colour is a palette name or [r, g, b] 0-255");
  std::array<int, 3> rgb{};
  for (int i = 0; i < 3; ++i) {
    if (v[i] < 0 || v[i] > 255 || v[i] != static_cast<int>(v[i])) o.Fail("color", "r, g, b are integers 0-255");
    rgb[i] = static_cast<int>(v[i]);
  }
  return rgb;
}

}  // namespace

SceneConfig LoadScene(const std::string& dir, const AssetLibrary& assets) {
  const std::string file = (fs::path(dir) / "scene.yaml").string();
  YamlMap root(LoadYamlFile(file), file, "");
  SceneConfig s;
  s.dir = dir;
  s.file = file;
  s.name = root.String("scene");
  const std::string cell = root.String("cell");
  s.cell_file = cell.find('/') == std::string::npos && cell.find(".yaml") == std::string::npos
                    ? SourceRoot() + "/cells/" + cell + ".yaml"
                    : (fs::path(dir) / cell).string();
  if (!fs::is_regular_file(s.cell_file)) root.Fail("cell", "no cell file " + s.cell_file);
  const CellConfig c = LoadCell(s.cell_file);
  s.captured_at_s = root.OptQuantity("captured_at", Dimension::kTime, UNIT_SECOND).value_or(0.0);
  std::set<std::string> ids;
  if (root.Has("objects")) {
    s.has_truth = true;
    for (YamlMap& o : root.MapList("objects")) {
      SceneObject obj;
      obj.id = o.String("id");
      if (obj.id.empty() || obj.id.size() > 32) o.Fail("id", "object ids are 1 to 32 characters");
      if (obj.id == "unknown_object") o.Fail("id", "'unknown_object' is reserved");
      if (!ids.insert(obj.id).second) o.Fail("id", "object '" + obj.id + "' is listed twice");
      obj.asset = o.String("asset");
      const Asset* a = assets.Find(obj.asset);
      if (a == nullptr) o.Fail("asset", "no asset '" + obj.asset + "' in " + assets.dir);
      if (a->fixture) o.Fail("asset", "'" + obj.asset + "' is a fixture model; fixtures belong to the cell");
      obj.rgb = ReadColor(o, obj.color);
      YamlMap pose = o.Map("pose");
      obj.pose = ReadPose(pose, false);
      pose.Finish();
      // an object may lie outside the workspace (a geometry case); under the table it cannot
      if (obj.pose.xyz.z() < -1e-9) pose.Fail("xyz", "below the table top (z < 0)");
      o.Finish();
      s.objects.push_back(obj);
    }
  }
  if (auto fixtures = root.OptMap("fixtures")) {
    for (const std::string& label : fixtures->Keys()) {
      if (c.Fixture(label) == nullptr) fixtures->Fail(label, "cell " + c.id + " has no fixture '" + label + "'");
      YamlMap f = fixtures->Map(label);
      FixtureState st;
      st.label = label;
      if (!f.IsNull("occupied_by")) {
        const std::string by = f.String("occupied_by");
        if (by == "unknown_object") {
          st.occupancy = FixtureState::Occupancy::kUnknownObject;
        } else {
          if (ids.count(by) == 0) f.Fail("occupied_by", "no object '" + by + "' in this scene");
          st.occupancy = FixtureState::Occupancy::kObject;
          st.occupied_by = by;
        }
      }
      f.Finish();
      s.fixtures.push_back(st);
    }
    fixtures->Finish();
  }
  for (YamlMap& o : root.Has("occluders") ? root.MapList("occluders") : std::vector<YamlMap>{}) {
    Occluder oc;
    const std::vector<double> b = o.NumberList("box");
    if (b.size() != 3 || !(b[0] > 0 && b[1] > 0 && b[2] > 0)) o.Fail("box", "expected three positive sizes in metres");
    oc.box = {b[0], b[1], b[2]};
    oc.pose = ReadPose(o, false);
    o.Finish();
    s.occluders.push_back(oc);
  }
  if (auto g = root.OptMap("gripper")) {
    if (!g->IsNull("holding")) {
      const std::string h = g->String("holding");
      if (ids.count(h) == 0) g->Fail("holding", "no object '" + h + "' in this scene");
      s.gripper_holding = h;
    }
    g->Finish();
  }
  if (auto t = root.OptMap("tool")) {
    s.tool_ready = t->Bool("ready");
    t->Finish();
  }
  double last = s.captured_at_s;
  for (YamlMap& e : root.Has("events") ? root.MapList("events") : std::vector<YamlMap>{}) {
    SceneEvent ev;
    ev.at_s = e.Quantity("at", Dimension::kTime, UNIT_SECOND);
    if (ev.at_s < last) e.Fail("at", "events must be in time order, after captured_at");
    last = ev.at_s;
    YamlMap mv = e.Map("move");
    ev.move_id = mv.String("id");
    if (ids.count(ev.move_id) == 0) mv.Fail("id", "no object '" + ev.move_id + "' in this scene");
    ev.to = ReadPose(mv, false);
    mv.Finish();
    e.Finish();
    s.events.push_back(ev);
  }
  const std::string calibration = root.OptString("calibration").value_or("present");
  if (calibration != "present" && calibration != "missing") root.Fail("calibration", "expected present or missing");
  s.calibrated = calibration == "present";
  if (auto gen = root.OptInt("calibration_generation")) {
    if (*gen < 0 || *gen > 1000000) root.Fail("calibration_generation", "expected a generation number 0..1000000");
    s.calibration_generation = static_cast<uint32_t>(*gen);
  }
  if (auto in = root.OptMap("intrinsics")) {
    s.intrinsics = std::array<double, 4>{in->Number("fx"), in->Number("fy"), in->Number("cx"), in->Number("cy")};
    in->Finish();
  }
  for (YamlMap& f : root.Has("frames") ? root.MapList("frames") : std::vector<YamlMap>{}) {
    SceneFrame fr;
    fr.at_s = f.Quantity("at", Dimension::kTime, UNIT_SECOND);
    fr.camera = f.OptString("camera").value_or(c.cameras.front().id);
    if (c.Camera(fr.camera) == nullptr && s.calibrated) f.Fail("camera", "cell " + c.id + " has no camera '" + fr.camera + "'");
    fr.rgb = ExistingFile(f, "rgb", dir);
    fr.depth = ExistingFile(f, "depth", dir);
    fr.cloud = ExistingFile(f, "cloud", dir);
    if (fr.cloud.empty() && (fr.rgb.empty() || fr.depth.empty())) {
      f.Fail("", "a frame is rgb + depth, or cloud");
    }
    f.Finish();
    s.frames.push_back(fr);
  }
  root.Finish();
  return s;
}

}  // namespace groundcell
