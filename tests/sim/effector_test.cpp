// The hinge effector's rules (PROTOCOL.md §5.3, NAO_MODEL.md §4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gaitforge/sim/sim.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

using J = nao::JointId;

constexpr auto kMax = static_cast<float>(nao::kMaxSpeedRadS);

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

double acc_z(const World& world, RobotId id) { return read_sensors(world, id).acc_m_s2.z(); }

TEST(SimEffector, ANewRobotsAccelerometerStartsAfterItsFirstStep) {
  World world;
  const RobotId id = *add_robot(world, 0);
  step(world);
  EXPECT_EQ(read_sensors(world, id).acc_m_s2, Eigen::Vector3d::Zero());  // no sample yet
  step(world);
  EXPECT_NEAR(acc_z(world, id), 0, 0.05);  // free fall from rest reads no acceleration
}

TEST(SimEffector, BeamSamplesBeforeItStopsTheRobotWhilePlacingSamplesAfter) {
  // Two robots falling side by side for 3 steps, then stopped in the air at the same height.
  World world;
  const RobotId beamed = *add_robot(world, 0, {{-2, 0, 1.5}, 0});
  const RobotId placed = *add_robot(world, 0, {{2, 0, 1.5}, 0});
  for (int k = 0; k < 3; ++k) step(world);
  ASSERT_TRUE(beam_robot(world, beamed, {{-2, 0, 1.0}, 0}));
  ASSERT_TRUE(place_robot(world, placed, {{2, 0, 1.0}, 0}));
  step(world);
  EXPECT_NEAR(acc_z(world, beamed), 0, 0.05);  // the fall before the beam
  EXPECT_NEAR(acc_z(world, placed), 3 * kGravityM_s2, 0.1);  // stopped from 2 steps' fall speed
  step(world);
  // One step's fall from rest against the 3 steps' fall speed sampled before the beam.
  EXPECT_NEAR(acc_z(world, beamed), 3 * kGravityM_s2, 0.1);
  EXPECT_NEAR(acc_z(world, placed), 0, 0.05);  // falling again
  // Beaming twice before a step samples once.
  ASSERT_TRUE(beam_robot(world, beamed, {{-2, 0, 1.0}, 0}));
  ASSERT_TRUE(beam_robot(world, beamed, {{-2, 0, 1.0}, 0}));
  step(world);
  EXPECT_NEAR(acc_z(world, beamed), 0, 0.05);
  EXPECT_FALSE(beam_robot(world, beamed, {{std::nan(""), 0, 1.0}, 0}));
}

// A robot fallen on the ground, still sliding: tilted, turned, its joints bent.
RobotId fallen_robot(World& world) {
  const RobotId id = *add_robot(world, 0, {{0.5, 0.2, 0.4}, 30});
  for (J j : {J::l_ankle_pitch, J::r_ankle_pitch}) set_joint_velocity(world, id, j, 1.5);
  set_joint_velocity(world, id, J::l_shoulder_pitch, -2);
  for (int k = 0; k < 150; ++k) step(world);
  return id;
}

TEST(SimEffector, MovingAFallenRobotKeepsEveryRotationAndRelativePose) {
  World world;
  const RobotId id = fallen_robot(world);
  std::vector<Transform> before, after;
  body_transforms(world, id, before);
  ASSERT_GT(std::acos(before.front().rotation(2, 2)), 0.5);  // really tilted
  const auto angles = read_sensors(world, id).angle_deg;
  const Eigen::Vector3d target(-4, 2.5, 1.2);
  ASSERT_TRUE(move_robot(world, id, target));
  body_transforms(world, id, after);
  EXPECT_EQ(after.front().position_m, target);
  for (std::size_t b = 0; b < before.size(); ++b) {
    EXPECT_EQ(after[b].rotation, before[b].rotation) << "body " << b;
    const Eigen::Vector3d was = before[b].position_m - before.front().position_m;
    const Eigen::Vector3d is = after[b].position_m - after.front().position_m;
    EXPECT_LT((is - was).norm(), 1e-12) << "body " << b;
  }
  const auto moved_angles = read_sensors(world, id).angle_deg;
  for (std::size_t j = 0; j < angles.size(); ++j) EXPECT_NEAR(moved_angles[j], angles[j], 1e-9);
  for (const auto& p : robot_ref(world.state(), id).parts) {
    EXPECT_EQ(to_eigen(dBodyGetLinearVel(p.body)), Eigen::Vector3d::Zero());
    EXPECT_EQ(to_eigen(dBodyGetAngularVel(p.body)), Eigen::Vector3d::Zero());
  }
  // Put in the air, it falls with the same rotation it had on the ground.
  for (int k = 0; k < 5; ++k) step(world);
  EXPECT_LT(robot_truth(world, id).torso.position_m.z(), target.z());
}

TEST(SimEffector, MovingLeavesOtherRobotsAndRefusesNonFinitePositions) {
  World world;
  const RobotId id = fallen_robot(world);
  const RobotId other = *add_robot(world, 0, {{3, 3, 0.4}, 0});
  std::vector<Transform> before, after, other_before, other_after;
  body_transforms(world, id, before);
  body_transforms(world, other, other_before);
  const double nan = std::nan("");
  EXPECT_FALSE(move_robot(world, id, {nan, 0, 0.4}));
  EXPECT_FALSE(move_robot(world, id, {0, std::numeric_limits<double>::infinity(), 0.4}));
  body_transforms(world, id, after);
  for (std::size_t b = 0; b < before.size(); ++b) EXPECT_EQ(after[b].position_m, before[b].position_m);
  ASSERT_TRUE(move_robot(world, id, {1, 1, 0.3}));
  body_transforms(world, other, other_after);
  for (std::size_t b = 0; b < other_before.size(); ++b) {
    EXPECT_EQ(other_after[b].position_m, other_before[b].position_m);
    EXPECT_EQ(other_after[b].rotation, other_before[b].rotation);
  }
}

TEST(SimEffector, MovingASleepingRobotLeavesItAsleep) {
  // SoccerBase::MoveAgent sets positions and velocities only, like beam.
  World world;
  const RobotId id = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  for (int k = 0; k < 100; ++k) step(world);
  ASSERT_TRUE(robot_truth(world, id).asleep);
  ASSERT_TRUE(move_robot(world, id, {1, 0, 0.5}));
  EXPECT_TRUE(robot_truth(world, id).asleep);
  for (int k = 0; k < 10; ++k) step(world);
  EXPECT_NEAR(robot_truth(world, id).torso.position_m.z(), 0.5, 1e-12);
}

}  // namespace
}  // namespace gaitforge::sim
