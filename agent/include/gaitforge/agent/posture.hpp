// How the robot lies or stands, from the ground truth's torso pose: the definitions a get-up
// trial scores with (agent/README.md "Getting up").
#pragma once

#include <string_view>

#include <Eigen/Core>

namespace gaitforge::agent {

// Upright: the torso's up axis within 30 deg of vertical and its centre at least 0.30 m above the
// ground (standing straight it is 0.379 m; lying, about 0.1 m).
inline constexpr double kUprightTiltDeg = 30.0;
inline constexpr double kUprightHeightM = 0.30;
inline constexpr double kStandingHeightM = 0.379;
bool is_upright(const Eigen::Matrix3d& torso_rotation, double torso_height_m);

// Which side the robot lies on: its forward axis (body +y) pointing more than 30 deg below the
// horizon is the front, more than 30 deg above it the back; otherwise a side, unless the torso
// stands within 60 deg of vertical (kFallTiltDeg): not lying.
enum class LyingSide { front, back, side, not_lying };
LyingSide lying_side(const Eigen::Matrix3d& torso_rotation);
std::string_view to_string(LyingSide side);

// How far up the robot is, in [0, 1]: min(1, height / kStandingHeightM) times the up axis's
// vertical part (0 when it points down). 1 standing straight, about 0 lying.
double uprightness(const Eigen::Matrix3d& torso_rotation, double torso_height_m);

}  // namespace gaitforge::agent
