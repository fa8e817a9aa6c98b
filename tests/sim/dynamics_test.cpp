// Whole-body behaviour: falling, the ball's bounce (WORLD.md §2, §4), robot-robot contacts.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "gaitforge/sim/sim.hpp"

namespace gaitforge::sim {
namespace {

using J = nao::JointId;

double tilt_deg(const RobotTruth& t) { return std::acos(std::clamp(t.torso.rotation(2, 2), -1.0, 1.0)) * 180 / 3.14159265358979; }

TEST(SimDynamics, RobotReleasedTiltedFalls) {
  World world;
  const RobotId id = *add_robot(world, 0, {{0, 0, 0.4}, 0});
  // Lean it backwards with the ankles (toes up) for 0.3 s, then hold.
  for (J j : {J::l_ankle_pitch, J::r_ankle_pitch}) set_joint_velocity(world, id, j, 1.5);
  for (int k = 0; k < 15; ++k) step(world);
  for (J j : {J::l_ankle_pitch, J::r_ankle_pitch}) set_joint_velocity(world, id, j, 0);
  double worst = 0;
  for (int k = 0; k < 150; ++k) {
    step(world);
    worst = std::max(worst, tilt_deg(robot_truth(world, id)));
  }
  EXPECT_GT(worst, 60);
  EXPECT_LT(robot_truth(world, id).torso.position_m.z(), 0.2);
}

TEST(SimDynamics, BallDroppedFromOneMetreBouncesAndSettles) {
  World world;
  set_ball(world, {0, 0, 1.0});
  double lowest_before_bounce = 1, apex_after = 0;
  bool hit = false;
  double last_vz = 0;
  for (int k = 0; k < 400; ++k) {
    step(world);
    const auto b = ball(world);
    if (!hit) lowest_before_bounce = std::min(lowest_before_bounce, b.position_m.z());
    if (!hit && last_vz < -1 && b.velocity_m_s.z() > 0) hit = true;
    if (hit && k < 100) apex_after = std::max(apex_after, b.position_m.z());
    last_vz = b.velocity_m_s.z();
  }
  EXPECT_TRUE(hit);
  // Restitution 0.8 above 0.8 m/s: the first bounce rises well above the radius but below
  // 0.8^2 of the drop (the soft contact loses some more).
  EXPECT_GT(apex_after, 0.2);
  EXPECT_LT(apex_after, 0.042 + 0.64 * (1 - 0.042) + 0.01);
  const auto b = ball(world);
  EXPECT_NEAR(b.position_m.z(), 0.042, 0.005);
  EXPECT_LT(b.velocity_m_s.norm(), 0.01);
  EXPECT_NEAR(b.position_m.x(), 0, 1e-6);
}

TEST(SimDynamics, BallRollsAndSlows) {
  World world;
  set_ball(world, {0, 0, 0.042}, {1.0, 0, 0});
  for (int k = 0; k < 50; ++k) step(world);
  const auto b = ball(world);
  EXPECT_GT(b.position_m.x(), 0.3);
  EXPECT_LT(b.velocity_m_s.x(), 1.0);
  EXPECT_GT(b.velocity_m_s.x(), 0);
}

TEST(SimDynamics, ARollingBallTurnsAboutTheAxisItRollsOnAndSetBallKeepsTheTurn) {
  World world;
  EXPECT_EQ(ball(world).rotation, Eigen::Matrix3d::Identity());
  set_ball(world, {0, 0, 0.042}, {0.5, 0, 0});
  for (int k = 0; k < 10; ++k) step(world);
  const auto b = ball(world);
  // Rolling along +x turns the ball about +y by the distance over the radius (what slips at
  // first is small).
  const Eigen::AngleAxisd turn(b.rotation);
  EXPECT_GT(turn.axis().y() * turn.angle(), 0.9 * b.position_m.x() / 0.042);
  EXPECT_LT(turn.axis().y() * turn.angle(), 1.01 * b.position_m.x() / 0.042);
  EXPECT_NEAR(std::abs(turn.axis().y()), 1, 1e-3);
  EXPECT_LT((b.rotation * b.rotation.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  ASSERT_TRUE(set_ball(world, {1, 1, 0.042}));
  EXPECT_EQ(ball(world).rotation, b.rotation);
  EXPECT_EQ(ball(world).angular_velocity_rad_s, Eigen::Vector3d::Zero());
}

TEST(SimDynamics, TwoRobotsCollide) {
  World world;
  // Facing each other with stretched arms (0.195 m reach each) 0.35 m apart: the arms overlap.
  const RobotId a = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  const RobotId b = *add_robot(world, 0, {{0, 0.35, 0.386}, 180});
  bool touched = false;
  for (int k = 0; k < 10; ++k) {
    step(world);
    for (const auto& c : last_contacts(world))
      if (!c.with_ball && ((c.robot == a && c.other_robot == b) || (c.robot == b && c.other_robot == a)))
        touched = true;
  }
  EXPECT_TRUE(touched);
  const double gap = (robot_truth(world, b).torso.position_m - robot_truth(world, a).torso.position_m).norm();
  EXPECT_GT(gap, 0.355);  // pushed apart
}

TEST(SimDynamics, RobotKicksTheBallByContact) {
  World world;
  const RobotId a = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  set_ball(world, {0.055, 0.14, 0.042});  // just in front of the right foot toe
  set_joint_velocity(world, a, J::r_hip_pitch, 4);
  bool touched = false;
  for (int k = 0; k < 20; ++k) {
    step(world);
    for (const auto& c : last_contacts(world)) touched = touched || (c.with_ball && c.robot == a);
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(ball(world).position_m.y(), 0.15);
}

TEST(SimDynamics, GoalsAndWallsStopTheBall) {
  World world;
  const auto furthest_x = [&](int steps) {
    double x = -100;
    for (int k = 0; k < steps; ++k) {
      step(world);
      x = std::max(x, ball(world).position_m.x());
    }
    return x;
  };
  // Into the right goal: the back wall's inner face is at x = 15.56.
  set_ball(world, {14.5, 0, 0.3}, {5, 0, 0});
  const double in_goal = furthest_x(100);
  EXPECT_GT(in_goal, 15.3);
  EXPECT_LT(in_goal, 15.56);  // the soft wall contact lets it in by up to a few centimetres
  EXPECT_LT(ball(world).position_m.x(), 15.3);  // and bounced back out
  // Over the goal: the roof (z 0.80-0.84) keeps a ball from dropping in from above.
  set_ball(world, {15.3, 0, 1.2});
  furthest_x(100);
  EXPECT_GT(ball(world).position_m.z(), 0.84);
  // The border wall's inner face is at x = 24.99 - 0.5.
  set_ball(world, {20, 0, 0.042}, {5, 0, 0});
  EXPECT_LT(furthest_x(200), 24.49 - 0.042 + 0.005);
}

TEST(SimDynamics, RobotsComeAndGo) {
  World world;
  std::vector<RobotId> ids;
  for (int k = 0; k < kMaxRobots; ++k) {
    auto id = add_robot(world, k % nao::kRobotTypeCount, {{-10.0 + k, 5, 0.4}, 0});
    ASSERT_TRUE(id.has_value());
    ids.push_back(*id);
  }
  EXPECT_FALSE(add_robot(world, 0).has_value());
  EXPECT_FALSE(add_robot(world, 7).has_value());  // an invalid type
  remove_robot(world, ids[3]);
  EXPECT_FALSE(has_robot(world, ids[3]));
  step(world);
  const auto again = add_robot(world, 1);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->slot, 3);
  EXPECT_EQ(robot_type(world, *again), 1);
  EXPECT_EQ(robots(world).size(), static_cast<std::size_t>(kMaxRobots));
  step(world);
}

}  // namespace
}  // namespace gaitforge::sim
