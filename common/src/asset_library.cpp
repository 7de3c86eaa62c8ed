#include "groundcell/asset_library.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "groundcell/hashing.hpp"
#include "groundcell/pose_yaml.hpp"
#include "groundcell/qos.hpp"

namespace groundcell {

const AssetPart* Asset::Part(const std::string& part) const {
  for (const auto& p : parts) {
    if (p.name == part) return &p;
  }
  return nullptr;
}

const AssetPart* Asset::FirstPart(AssetPart::Kind kind) const {
  for (const AssetPart& p : parts) {
    if (p.kind == kind) return &p;
  }
  return nullptr;
}

FixtureOpening OpeningOf(const FixtureConfig& fixture, const AssetLibrary& assets) {
  FixtureOpening o;
  const Eigen::Isometry3d pose = fixture.pose.Isometry();
  o.top = pose.translation();
  const Asset* a = assets.Find(fixture.asset);
  if (const AssetPart* opening = a != nullptr ? a->FirstPart(AssetPart::Kind::kOpening) : nullptr) {
    o.top = pose * opening->pose.xyz;
    o.axis = (pose.rotation() * opening->axis).normalized();
  }
  return o;
}

Eigen::AlignedBox3d Asset::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const Primitive& p : primitives) {
    const Eigen::Vector3d half = p.kind == Primitive::Kind::kBox ? Eigen::Vector3d(p.box_size / 2)
                                                                 : Eigen::Vector3d(p.radius, p.radius, p.length / 2);
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                   (i & 4) ? half.z() : -half.z());
      box.extend(p.pose.Isometry() * corner);
    }
  }
  return box;
}

const Asset* AssetLibrary::Find(const std::string& name) const {
  for (const auto& a : assets) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::string DefaultAssetDir() { return SourceRoot() + "/assets"; }

Asset LoadAsset(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  Asset a;
  a.file = path;
  a.name = root.String("asset");
  if (a.name.empty() || a.name.size() > 32 || a.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") !=
                                                   std::string::npos) {
    root.Fail("asset", "asset names are 1-32 characters of a-z, 0-9 and _");
  }
  if (a.name == kUnknownAsset) root.Fail("asset", "'unknown' is reserved: perception names an object of no known asset so");
  const std::string stem = std::filesystem::path(path).stem().string();
  if (stem != a.name) root.Fail("asset", "the file of asset '" + a.name + "' must be named " + a.name + ".yaml");
  a.version = static_cast<int>(root.Int("version"));
  a.category = root.String("category");
  if (a.category.empty()) root.Fail("category", "must name a category (bracket, cap, socket...)");
  a.fixture = root.OptBool("fixture").value_or(false);
  a.nouns = root.StringList("nouns");
  if (a.nouns.empty()) root.Fail("nouns", "at least one noun must refer to the asset");
  a.shape_words = root.Has("shape_words") ? root.StringList("shape_words") : std::vector<std::string>{};
  for (YamlMap& g : root.MapList("geometry")) {
    Primitive p;
    if (g.Has("box")) {
      p.kind = Primitive::Kind::kBox;
      const std::vector<double> s = g.NumberList("box");
      if (s.size() != 3 || !(s[0] > 0 && s[1] > 0 && s[2] > 0)) g.Fail("box", "expected three positive sizes in metres");
      p.box_size = {s[0], s[1], s[2]};
    } else if (g.Has("cylinder")) {
      p.kind = Primitive::Kind::kCylinder;
      YamlMap c = g.Map("cylinder");
      p.radius = c.PositiveQuantity("radius_m", Dimension::kLength);
      p.length = c.PositiveQuantity("length_m", Dimension::kLength);
      c.Finish();
    } else {
      g.Fail("", "a primitive is a box or a cylinder");
    }
    p.pose = ReadPose(g, false);
    g.Finish();
    a.primitives.push_back(p);
  }
  if (a.primitives.empty()) root.Fail("geometry", "an asset needs at least one primitive");
  std::set<std::string> names;
  for (YamlMap& m : root.MapList("parts")) {
    AssetPart p;
    p.name = m.String("name");
    if (!names.insert(p.name).second) m.Fail("name", "part '" + p.name + "' is listed twice");
    const std::string kind = m.String("kind");
    if (kind == "grasp") {
      p.kind = AssetPart::Kind::kGrasp;
    } else if (kind == "insertion_feature") {
      p.kind = AssetPart::Kind::kInsertionFeature;
    } else if (kind == "opening") {
      p.kind = AssetPart::Kind::kOpening;
    } else if (kind == "support") {
      p.kind = AssetPart::Kind::kSupport;
    } else {
      m.Fail("kind", "expected grasp, insertion_feature, opening or support, found '" + kind + "'");
    }
    p.pose = ReadPose(m, false);
    if (m.Has("axis")) {
      const std::vector<double> v = m.NumberList("axis");
      if (v.size() != 3 || Eigen::Vector3d(v[0], v[1], v[2]).norm() < 1e-9) m.Fail("axis", "expected a non-zero [x, y, z]");
      p.axis = Eigen::Vector3d(v[0], v[1], v[2]).normalized();
    }
    if (p.kind == AssetPart::Kind::kInsertionFeature || p.kind == AssetPart::Kind::kOpening) {
      p.diameter_m = m.PositiveQuantity("diameter_m", Dimension::kLength);
    }
    m.Finish();
    a.parts.push_back(p);
  }
  if (root.Has("insertable_into")) a.insertable_into = root.StringList("insertable_into");
  if (auto ins = root.OptMap("insertion")) {
    InsertionTolerance t;
    t.axis_error_max_deg = ins->Quantity("axis_error_max_deg", Dimension::kAngle) * 180.0 / kPi;
    t.depth_min_m = ins->Quantity("depth_min_m", Dimension::kLength);
    t.depth_max_m = ins->Quantity("depth_max_m", Dimension::kLength);
    if (!(t.axis_error_max_deg > 0) || !(t.depth_min_m > 0) || !(t.depth_max_m > t.depth_min_m)) {
      ins->Fail("", "need axis_error_max_deg > 0 and 0 < depth_min_m < depth_max_m");
    }
    ins->Finish();
    a.insertion = t;
  }
  const bool has_feature = std::any_of(a.parts.begin(), a.parts.end(), [](const AssetPart& p) {
    return p.kind == AssetPart::Kind::kInsertionFeature;
  });
  if (!a.insertable_into.empty() && (!a.insertion || !has_feature)) {
    root.Fail("insertable_into", "an insertable asset needs an insertion tolerance and an insertion_feature part");
  }
  root.Finish();
  return a;
}

AssetLibrary LoadAssetLibrary(const std::string& dir) {
  AssetLibrary lib;
  lib.dir = dir;
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  if (ec) throw Error(dir + ": cannot read the asset directory (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  std::string all;
  for (const std::string& f : files) {
    lib.assets.push_back(LoadAsset(f));
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    all += lib.assets.back().name + "\n" + ss.str();
  }
  if (lib.assets.empty()) throw Error(dir + ": no asset files (*.yaml)");
  for (const Asset& a : lib.assets) {
    for (const std::string& target : a.insertable_into) {
      if (lib.Find(target) == nullptr) {
        throw ConfigError(a.file, 0, "insertable_into", "names asset '" + target + "', which is not in " + dir);
      }
    }
  }
  lib.sha256 = Sha256Hex(all);
  return lib;
}

}  // namespace groundcell
