// Exact state for the monitor stream, the fitness and plots.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gaitforge/nao/bodies.hpp"
#include "gaitforge/sim/robot.hpp"

namespace gaitforge::sim {

// A body's pose: x_world = rotation * x_body + position_m.
struct Transform {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

struct RobotTruth {
  Transform torso;
  Eigen::Vector3d torso_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre_of_mass_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d r_foot_m = Eigen::Vector3d::Zero();  // foot box centres
  Eigen::Vector3d l_foot_m = Eigen::Vector3d::Zero();
  // True if the robot's torso body is auto-disabled (asleep) at the moment.
  bool asleep = false;
};

RobotTruth robot_truth(const World& world, RobotId robot);

// Every body's world transform, in the order of nao::bodies_of_type(robot_type(world, robot)).
// `out` is resized; reuse it across calls to avoid allocation.
void body_transforms(const World& world, RobotId robot, std::vector<Transform>& out);

// Contacts of the last step between a robot and another robot or the ball (for the referee's
// touch, charging and last-toucher rules): one record per touching geom pair.
struct ContactRecord {
  RobotId robot;
  nao::BodyId body;
  bool with_ball;        // true: the other side is the ball; false: another robot
  RobotId other_robot;   // when !with_ball
  nao::BodyId other_body;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // mean contact position, global frame
  int point_count = 1;                                // contact points behind that mean
};
std::span<const ContactRecord> last_contacts(const World& world);

}  // namespace gaitforge::sim
