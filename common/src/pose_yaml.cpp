#include "groundcell/pose_yaml.hpp"

namespace groundcell {

namespace {

Eigen::Vector3d Vec3(YamlMap& m, std::string_view key) {
  const std::vector<double> v = m.NumberList(key);
  if (v.size() != 3) m.Fail(key, "expected three numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

}  // namespace

RigidPose ReadPose(YamlMap& m, bool allow_look_at) {
  RigidPose p;
  p.xyz = Vec3(m, "xyz");
  const int given = (m.Has("rpy_deg") ? 1 : 0) + (m.Has("yaw_deg") ? 1 : 0) + (m.Has("look_at") ? 1 : 0);
  if (given > 1) m.Fail("", "give one of rpy_deg, yaw_deg or look_at");
  if (m.Has("rpy_deg")) {
    const Eigen::Vector3d rpy = Vec3(m, "rpy_deg") * (kPi / 180.0);
    p.rotation = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
  } else if (m.Has("yaw_deg")) {
    p.rotation = Eigen::AngleAxisd(m.Quantity("yaw_deg", Dimension::kAngle), Eigen::Vector3d::UnitZ());
  } else if (m.Has("look_at")) {
    if (!allow_look_at) m.Fail("look_at", "look_at is for cameras; give rpy_deg or yaw_deg");
    const Eigen::Vector3d target = Vec3(m, "look_at");
    const Eigen::Vector3d f = target - p.xyz;
    if (f.norm() < 1e-6) m.Fail("look_at", "the target is the camera position");
    const Eigen::Vector3d z = f.normalized();
    const Eigen::Vector3d right = z.cross(Eigen::Vector3d::UnitZ());
    if (right.norm() < 1e-6) m.Fail("look_at", "a camera looking straight up or down needs rpy_deg");
    const Eigen::Vector3d x = right.normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d r;
    r.col(0) = x;
    r.col(1) = y;
    r.col(2) = z;
    p.rotation = Eigen::Quaterniond(r);
  }
  return p;
}

}  // namespace groundcell
