// What the agent knows of its own body and the ball from the monitor stream (ARCHITECTURE.md
// "Ground truth comes from the monitor stream"), in global field coordinates.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace gaitforge::agent {

struct BodyPose {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: the body's axes in the world
};

struct RobotPose {
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d torso_rotation = Eigen::Matrix3d::Identity();  // columns: body x (right), y (forward), z (up)
  std::optional<Eigen::Vector3d> centre_of_mass_m;  // when every body of the robot was found
  std::optional<Eigen::Vector3d> l_foot_m;
  std::optional<Eigen::Vector3d> r_foot_m;
  // Every body in nao::bodies_of_type() order, when every body was found (else empty).
  std::vector<BodyPose> bodies;
};

struct GroundTruth {
  double game_time_s = 0.0;  // the monitor frame's (time ...)
  std::optional<RobotPose> robot;
  std::optional<Eigen::Vector3d> ball_m;
};

// Heading of the body's forward axis (+y) in the XY plane, degrees from global +x,
// counter-clockwise: 0 faces +x (the trial's start yaw convention).
double heading_deg(const Eigen::Matrix3d& torso_rotation);
// Elevation of the body's right axis (roll: positive when the right side is up) and of its
// forward axis (pitch: positive when leaning back), degrees.
double roll_deg(const Eigen::Matrix3d& torso_rotation);
double pitch_deg(const Eigen::Matrix3d& torso_rotation);

}  // namespace gaitforge::agent
