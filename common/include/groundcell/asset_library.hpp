// The asset library (assets/<name>.yaml, docs/formats/asset.md): one file per object model with
// its geometry as primitives, named parts with frames, what it inserts into and with what
// tolerance. A new object is a new file, not new code. Colour is not part of an asset.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "groundcell/cell_config.hpp"

namespace groundcell {

struct Primitive {
  enum class Kind { kBox, kCylinder };
  Kind kind = Kind::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // box: full extents x, y, z
  double radius = 0;                                   // cylinder (axis along its local z)
  double length = 0;
  RigidPose pose;                                      // centre of the primitive in the asset frame
};

struct AssetPart {
  enum class Kind { kGrasp, kInsertionFeature, kOpening, kSupport };
  std::string name;
  Kind kind = Kind::kGrasp;
  RigidPose pose;                                   // part frame in the asset frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // approach / insertion direction, asset frame
  double diameter_m = 0;                            // insertion features and openings
};

struct InsertionTolerance {
  double axis_error_max_deg = 0;
  double depth_min_m = 0;
  double depth_max_m = 0;
};

struct Asset {
  std::string file;
  std::string name;
  int version = 1;
  std::string category;
  bool fixture = false;
  std::vector<std::string> nouns;
  std::vector<std::string> shape_words;
  std::vector<Primitive> primitives;
  std::vector<AssetPart> parts;
  std::vector<std::string> insertable_into;
  std::optional<InsertionTolerance> insertion;

  const AssetPart* Part(const std::string& name) const;
  /** The first part of a kind (the grasp region, the insertion feature, the opening); nullptr if none. */
  const AssetPart* FirstPart(AssetPart::Kind kind) const;
  /** Axis-aligned bounds of all primitives in the asset frame. */
  Eigen::AlignedBox3d Bounds() const;
};

struct AssetLibrary {
  std::string dir;
  std::string sha256;  // over every file, in name order: the asset_library of the version tuple
  std::vector<Asset> assets;
  const Asset* Find(const std::string& name) const;
};

/** Where a fixture's opening is in base (its asset's opening part, else its origin) and the axis into it
    (else straight down). */
struct FixtureOpening {
  Eigen::Vector3d top = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = -Eigen::Vector3d::UnitZ();
};
FixtureOpening OpeningOf(const FixtureConfig& fixture, const AssetLibrary& assets);

/**
 * Perception's category name for an object no asset of the library fits (no asset scores at
 * least kCategoryMinScore); reserved, no asset may be called so.
 */
inline constexpr const char* kUnknownAsset = "unknown";
/**
 * Perception reports an asset's category score only from this likelihood, and grounding binds
 * nothing below it: objects of no known model score about 0.
 */
inline constexpr double kCategoryMinScore = 0.02;

/** Loads one asset file strictly. */
Asset LoadAsset(const std::string& path);
/** Loads every *.yaml of `dir` and checks cross references (insertable_into names an asset). */
AssetLibrary LoadAssetLibrary(const std::string& dir);
/** assets/ of this source tree. */
std::string DefaultAssetDir();

}  // namespace groundcell
