// The hinge effector's rules (PROTOCOL.md §5.3, NAO_MODEL.md §4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gaitforge/sim/sim.hpp"

namespace gaitforge::sim {
namespace {

using J = nao::JointId;

constexpr float kMax = 6.1395f;

struct Robot0 {
  World world;
  RobotId id;
  explicit Robot0(int type = 0) : id(*add_robot(world, type, {{0, 0, 0.4}, 0})) {}
  double angle(J j) { return read_sensors(world, id).angle_deg[static_cast<std::size_t>(nao::index(j))]; }
};

TEST(SimEffector, ClampsAsSimSparkDoes) {
  Robot0 r;
  set_joint_velocity(r.world, r.id, J::neck_yaw, 8);
  EXPECT_FLOAT_EQ(static_cast<float>(motor_velocity_rad_s(r.world, r.id, J::neck_yaw)), kMax);
  set_joint_velocity(r.world, r.id, J::neck_yaw, -100);
  EXPECT_FLOAT_EQ(static_cast<float>(motor_velocity_rad_s(r.world, r.id, J::neck_yaw)), -kMax);
  set_joint_velocity(r.world, r.id, J::neck_yaw, std::numeric_limits<double>::infinity());
  EXPECT_FLOAT_EQ(static_cast<float>(motor_velocity_rad_s(r.world, r.id, J::neck_yaw)), kMax);
  set_joint_velocity(r.world, r.id, J::neck_yaw, std::nan(""));
  EXPECT_FLOAT_EQ(static_cast<float>(motor_velocity_rad_s(r.world, r.id, J::neck_yaw)), -kMax);
  set_joint_velocity(r.world, r.id, J::neck_yaw, 1.25);
  EXPECT_DOUBLE_EQ(motor_velocity_rad_s(r.world, r.id, J::neck_yaw), 1.25);
}

TEST(SimEffector, TypeSpeedsAndMissingToes) {
  Robot0 r(2);
  set_joint_velocity(r.world, r.id, J::l_ankle_roll, 5);
  EXPECT_FLOAT_EQ(static_cast<float>(motor_velocity_rad_s(r.world, r.id, J::l_ankle_roll)), 3.47234f);
  set_joint_velocity(r.world, r.id, J::r_ankle_pitch, 9);
  EXPECT_FLOAT_EQ(static_cast<float>(motor_velocity_rad_s(r.world, r.id, J::r_ankle_pitch)), 8.80667f);
  set_joint_velocity(r.world, r.id, J::l_toe, 1);  // type 2 has no toes: ignored
  EXPECT_EQ(motor_velocity_rad_s(r.world, r.id, J::l_toe), 0);
}

TEST(SimEffector, VelocityPersistsAndFrozenJointsGetZero) {
  Robot0 r;
  set_joint_velocity(r.world, r.id, J::l_elbow_yaw, 1);
  for (int k = 0; k < 5; ++k) step(r.world);
  EXPECT_DOUBLE_EQ(motor_velocity_rad_s(r.world, r.id, J::l_elbow_yaw), 1);
  set_joint_frozen(r.world, r.id, J::l_elbow_yaw, true);
  EXPECT_TRUE(joint_frozen(r.world, r.id, J::l_elbow_yaw));
  EXPECT_DOUBLE_EQ(motor_velocity_rad_s(r.world, r.id, J::l_elbow_yaw), 1);  // only commands change
  set_joint_velocity(r.world, r.id, J::l_elbow_yaw, 2);
  EXPECT_DOUBLE_EQ(motor_velocity_rad_s(r.world, r.id, J::l_elbow_yaw), 0);
  set_joint_frozen(r.world, r.id, J::l_elbow_yaw, false);
  set_joint_velocity(r.world, r.id, J::l_elbow_yaw, 2);
  EXPECT_DOUBLE_EQ(motor_velocity_rad_s(r.world, r.id, J::l_elbow_yaw), 2);
}

TEST(SimEffector, LimitsStopTheJointAndTheRangeRuleKeepsTheOldVelocity) {
  Robot0 r;
  // The neck yaw runs into its +120 deg stop at 6.14 rad/s within a second.
  set_joint_velocity(r.world, r.id, J::neck_yaw, 6);
  double highest = 0;
  for (int k = 0; k < 100; ++k) {
    step(r.world);
    highest = std::max(highest, r.angle(J::neck_yaw));
  }
  // At most one cycle's motion past the stop, then the stop (bounce 1) throws it back.
  EXPECT_LT(highest, 120 + 6 * kStepS * 180 / 3.14159265 + 0.1);
  EXPECT_GT(r.angle(J::neck_yaw), 110);
  for (int k = 0; k < 10 && r.angle(J::neck_yaw) <= 120; ++k) step(r.world);
  ASSERT_GT(r.angle(J::neck_yaw), 120);
  // Beyond the stop a new command is dropped: the previous velocity stays.
  set_joint_velocity(r.world, r.id, J::neck_yaw, 0);
  EXPECT_DOUBLE_EQ(motor_velocity_rad_s(r.world, r.id, J::neck_yaw), 6);
  // Strictly inside the range it is written.
  Robot0 fresh;
  set_joint_velocity(fresh.world, fresh.id, J::neck_yaw, -0.5);
  EXPECT_DOUBLE_EQ(motor_velocity_rad_s(fresh.world, fresh.id, J::neck_yaw), -0.5);
}

TEST(SimEffector, PinnedInTheStopUntilMovedBack) {
  // Drive the knee hard into +1 and find a cycle where it sits at or past the stop.
  Robot0 r;
  set_joint_velocity(r.world, r.id, J::r_knee, 6);
  bool dropped = false;
  for (int k = 0; k < 50 && !dropped; ++k) {
    step(r.world);
    if (r.angle(J::r_knee) >= 1.0) {
      set_joint_velocity(r.world, r.id, J::r_knee, -3);
      dropped = motor_velocity_rad_s(r.world, r.id, J::r_knee) == static_cast<double>(6.0f);
    }
  }
  EXPECT_TRUE(dropped);
}

TEST(SimEffector, NonZeroCommandWakesASleepingRobot) {
  World world;
  const RobotId id = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  for (int k = 0; k < 100; ++k) step(world);
  ASSERT_TRUE(robot_truth(world, id).asleep);
  set_joint_velocity(world, id, J::l_hip_roll, 0);
  step(world);
  EXPECT_TRUE(robot_truth(world, id).asleep);
  // A command that the range rule or a freeze drops still wakes the body.
  set_joint_frozen(world, id, J::l_hip_roll, true);
  set_joint_velocity(world, id, J::l_hip_roll, 0.5);
  step(world);
  EXPECT_FALSE(robot_truth(world, id).asleep);
}

TEST(SimEffector, PlacingASleepingRobotLeavesItAsleepWhereItIsPut) {
  // As on the real server: beam sets positions and velocities only.
  World world;
  const RobotId id = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  for (int k = 0; k < 100; ++k) step(world);
  ASSERT_TRUE(robot_truth(world, id).asleep);
  place_robot(world, id, {{1, 0, 0.5}, 0});
  for (int k = 0; k < 10; ++k) step(world);
  EXPECT_NEAR(robot_truth(world, id).torso.position_m.z(), 0.5, 1e-12);
  set_joint_velocity(world, id, J::neck_yaw, 0.1);  // wakes the robot: it drops
  for (int k = 0; k < 10; ++k) step(world);
  EXPECT_LT(robot_truth(world, id).torso.position_m.z(), 0.45);
}

TEST(SimEffector, NonFinitePlacementsAreRefused) {
  World world;
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(add_robot(world, 0, {{nan, 0, 0.4}, 0}).has_value());
  const RobotId id = *add_robot(world, 0);
  EXPECT_FALSE(place_robot(world, id, {{0, 0, 0.4}, inf}));
  EXPECT_FALSE(set_ball(world, {0, inf, 0}));
  EXPECT_FALSE(set_ball(world, {0, 0, 1}, {nan, 0, 0}));
  EXPECT_TRUE(set_ball(world, {0, 0, 1}));
  step(world);
  EXPECT_LT((robot_truth(world, id).torso.position_m - Eigen::Vector3d(0, -1, 1.5)).norm(), 0.01);
}

TEST(SimEffector, PlacementKeepsThePoseAndStopsTheRobot) {
  World world;
  const RobotId id = *add_robot(world, 0);
  set_joint_velocity(world, id, J::l_shoulder_pitch, -3);
  for (int k = 0; k < 10; ++k) step(world);
  const double shoulder = read_sensors(world, id).angle_deg[static_cast<std::size_t>(nao::index(J::l_shoulder_pitch))];
  place_robot(world, id, {{2, 3, 0.4}, 45});
  const auto t = robot_truth(world, id);
  EXPECT_LT((t.torso.position_m - Eigen::Vector3d(2, 3, 0.4)).norm(), 1e-12);
  EXPECT_TRUE(t.torso.rotation.isApprox(
      Eigen::AngleAxisd(3.14159265358979 / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_LT(t.torso_velocity_m_s.norm(), 1e-12);
  EXPECT_NEAR(read_sensors(world, id).angle_deg[static_cast<std::size_t>(nao::index(J::l_shoulder_pitch))],
              shoulder, 1e-9);
}

}  // namespace
}  // namespace gaitforge::sim
