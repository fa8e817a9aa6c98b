#include "gaitforge/agent/posture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaitforge/agent/fitness.hpp"

namespace gaitforge::agent {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// Forward axis this far below or above the horizon: lying on the front or back.
constexpr double kLyingPitchDeg = 30.0;

}  // namespace

bool is_upright(const Eigen::Matrix3d& torso_rotation, double torso_height_m) {
  return torso_rotation.col(2).z() >= std::cos(kUprightTiltDeg * kRadPerDeg) && torso_height_m >= kUprightHeightM;
}

LyingSide lying_side(const Eigen::Matrix3d& torso_rotation) {
  if (!is_tilted_over(torso_rotation.col(2))) return LyingSide::not_lying;
  const double forward_z = torso_rotation.col(1).z();
  const double threshold = std::sin(kLyingPitchDeg * kRadPerDeg);
  if (forward_z < -threshold) return LyingSide::front;
  if (forward_z > threshold) return LyingSide::back;
  return LyingSide::side;
}

std::string_view to_string(LyingSide side) {
  switch (side) {
    case LyingSide::front: return "front";
    case LyingSide::back: return "back";
    case LyingSide::side: return "side";
    case LyingSide::not_lying: return "not-lying";
  }
  return "?";
}

double uprightness(const Eigen::Matrix3d& torso_rotation, double torso_height_m) {
  return std::clamp(torso_height_m / kStandingHeightM, 0.0, 1.0) * std::max(0.0, torso_rotation.col(2).z());
}

}  // namespace gaitforge::agent
