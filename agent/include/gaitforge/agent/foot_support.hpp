// What the feet carry in one cycle, in the world frame: each foot's heading and vertical
// contact force, the centre of pressure, and the support polygon. The FRP percepts give each
// foot's (and type 4 toe's) contact point and force in that box's own frame; the box's world
// pose comes from the ground truth (the monitor stream).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "gaitforge/agent/ground_truth.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::agent {

// A box carrying less than this vertical force does not count as support.
inline constexpr double kSupportForceN = 1.0;

struct FootSupport {
  // Heading of each foot's forward axis, degrees from global +x (as torso_heading_deg).
  std::optional<double> l_foot_yaw_deg, r_foot_yaw_deg;
  // World-vertical contact force on each foot plus its toe (0 without an FRP this cycle).
  std::optional<double> l_foot_force_n, r_foot_force_n;
  // Force-weighted mean of the contact points on the ground plane; none below kSupportForceN in all.
  std::optional<Eigen::Vector2d> centre_of_pressure_m;
  // Convex hull of the soles of the boxes carrying at least kSupportForceN, counter-clockwise;
  // empty in the air or without ground truth.
  std::vector<Eigen::Vector2d> polygon_m;
};

// Nothing is known without every body's pose (`robot` without bodies, or none at all).
FootSupport foot_support(int robot_type, const std::optional<RobotPose>& robot,
                         std::span<const protocol::ForceResistance> pressures);

}  // namespace gaitforge::agent
