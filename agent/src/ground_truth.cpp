#include "gaitforge/agent/ground_truth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitforge::agent {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double elevation_deg(const Eigen::Vector3d& axis) {
  return std::asin(std::clamp(axis.z() / axis.norm(), -1.0, 1.0)) * kDegPerRad;
}

}  // namespace

double heading_deg(const Eigen::Matrix3d& torso_rotation) {
  const Eigen::Vector3d forward = torso_rotation.col(1);
  return std::atan2(forward.y(), forward.x()) * kDegPerRad;
}

double roll_deg(const Eigen::Matrix3d& torso_rotation) { return elevation_deg(torso_rotation.col(0)); }

double pitch_deg(const Eigen::Matrix3d& torso_rotation) { return elevation_deg(torso_rotation.col(1)); }

}  // namespace gaitforge::agent
