// The ball (WORLD.md §4): a solid sphere of radius 0.042 m and 0.026 kg with linear and angular drag.
#pragma once

#include <Eigen/Core>

#include "gaitforge/sim/world.hpp"

namespace gaitforge::sim {

struct BallState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  // The ball's orientation (x_world = rotation * x_ball + position_m): the monitor draws the
  // ball's texture with it. Identity in a new world.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
};

BallState ball(const World& world);

// Puts the ball at `position_m` with `velocity_m_s` and no spin, and wakes it (the trainer's
// ball command, the referee's placements). Its orientation stays as it was: the real server's
// trainer and referee set position and velocities only. A new world has the ball at rest at
// (0, 0, r).
// A non-finite value changes nothing and returns false.
bool set_ball(World& world, const Eigen::Vector3d& position_m,
              const Eigen::Vector3d& velocity_m_s = Eigen::Vector3d::Zero());

}  // namespace gaitforge::sim
