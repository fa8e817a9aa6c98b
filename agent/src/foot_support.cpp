#include "gaitforge/agent/foot_support.hpp"

#include "gaitforge/agent/support_polygon.hpp"
#include "gaitforge/nao/bodies.hpp"

namespace gaitforge::agent {
namespace {

Eigen::Vector3d vector_of(const protocol::Vec3& v) { return {v[0], v[1], v[2]}; }

const protocol::ForceResistance* find_pressure(std::span<const protocol::ForceResistance> pressures,
                                               std::string_view name) {
  for (const protocol::ForceResistance& pressure : pressures) {
    if (pressure.name == name) return &pressure;
  }
  return nullptr;
}

}  // namespace

FootSupport foot_support(int robot_type, const std::optional<RobotPose>& robot,
                         std::span<const protocol::ForceResistance> pressures) {
  FootSupport out;
  const std::span<const nao::BodySpec> specs = nao::bodies_of_type(robot_type);
  if (!robot || robot->bodies.size() != specs.size()) return out;
  out.l_foot_force_n = out.r_foot_force_n = 0.0;
  Eigen::Vector2d weighted_point = Eigen::Vector2d::Zero();
  double total_force_n = 0.0;
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const nao::BodySpec& spec = specs[i];
    const BodyPose& pose = robot->bodies[i];
    if (spec.id == nao::BodyId::l_foot) out.l_foot_yaw_deg = heading_deg(pose.rotation);
    if (spec.id == nao::BodyId::r_foot) out.r_foot_yaw_deg = heading_deg(pose.rotation);
    if (spec.frp_name.empty()) continue;
    const protocol::ForceResistance* pressure = find_pressure(pressures, spec.frp_name);
    if (pressure == nullptr) continue;
    const double vertical_n = (pose.rotation * vector_of(pressure->f_n)).z();
    (spec.side == nao::Side::left ? *out.l_foot_force_n : *out.r_foot_force_n) += vertical_n;
    if (vertical_n < kSupportForceN) continue;
    const Eigen::Vector3d point_m = pose.centre_m + pose.rotation * vector_of(pressure->c_m);
    weighted_point += vertical_n * point_m.head<2>();
    total_force_n += vertical_n;
    append_sole_corners(pose.centre_m, pose.rotation, {spec.size_m.x, spec.size_m.y, spec.size_m.z}, corners);
  }
  if (total_force_n >= kSupportForceN) out.centre_of_pressure_m = weighted_point / total_force_n;
  out.polygon_m = convex_hull(corners);
  return out;
}

}  // namespace gaitforge::agent
