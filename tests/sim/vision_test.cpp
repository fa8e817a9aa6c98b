// The head camera (PROTOCOL.md §6.9): what is in the 120 x 120 deg view, and nothing else.
#include <gtest/gtest.h>

#include <cmath>

#include "fixture.hpp"

namespace gaitforge::sim {
namespace {

constexpr double kPi = 3.14159265358979;

struct Scene {
  World world;
  RobotId me;
  std::mt19937_64 noise{7};
  // Standing at the origin, facing +x (global yaw -90 deg).
  Scene() : me(*add_robot(world, 0, {{0, 0, 0.386}, -90})) {}
  VisionFrame look(std::span<const RobotId> players = {}, bool add_noise = false) {
    return see(world, me, {players, false, add_noise}, noise);
  }
};

const LandmarkSeen* find(const VisionFrame& f, Landmark l) {
  for (const auto& s : f.landmarks)
    if (s.landmark == l) return &s;
  return nullptr;
}

TEST(SimVision, SeesTheLandmarksAheadOnly) {
  Scene s;
  const VisionFrame f = s.look();
  for (Landmark l : {Landmark::F1R, Landmark::F2R, Landmark::G1R, Landmark::G2R})
    EXPECT_NE(find(f, l), nullptr) << static_cast<int>(l);
  for (Landmark l : {Landmark::F1L, Landmark::F2L, Landmark::G1L, Landmark::G2L})
    EXPECT_EQ(find(f, l), nullptr) << static_cast<int>(l);
  // F1R at (15, 10, 0): 33.7 deg to the left, slightly below; exact without noise.
  const auto* f1r = find(f, Landmark::F1R);
  const Eigen::Vector3d head = f.my_position_m;
  const Eigen::Vector3d rel = Eigen::Vector3d(15, 10, 0) - head;
  EXPECT_NEAR(f1r->polar.distance_m, rel.norm(), 1e-9);
  EXPECT_NEAR(f1r->polar.theta_deg, std::atan2(rel.y(), rel.x()) * 180 / kPi, 1e-9);
  EXPECT_NEAR(f1r->polar.phi_deg, std::atan2(rel.z(), rel.head<2>().norm()) * 180 / kPi, 1e-9);
  EXPECT_NEAR(head.z(), 0.54, 0.01);
  EXPECT_NEAR(f.my_orientation_deg, 0, 1e-9);
}

TEST(SimVision, BallInFrontOnlyAndNothingOutsideTheCone) {
  Scene s;
  set_ball(s.world, {2, 0, 0.042});
  ASSERT_TRUE(s.look().ball.has_value());
  EXPECT_NEAR(s.look().ball->theta_deg, 0, 1e-6);
  set_ball(s.world, {-2, 0, 0.042});
  EXPECT_FALSE(s.look().ball.has_value());
  set_ball(s.world, {0.2, 0, 0.042});  // 68 deg below the horizon
  EXPECT_FALSE(s.look().ball.has_value());
  set_ball(s.world, {1.0, 1.5, 0.042});  // 56 deg to the left
  EXPECT_TRUE(s.look().ball.has_value());
  set_ball(s.world, {1.0, 1.9, 0.042});  // 62 deg
  EXPECT_FALSE(s.look().ball.has_value());

  const VisionFrame noisy = s.look({}, true);
  for (const auto& l : noisy.lines)
    for (const Polar& p : {l.from, l.to}) {
      EXPECT_LE(std::abs(p.theta_deg), 61) << l.line;
      EXPECT_LE(std::abs(p.phi_deg), 61) << l.line;
      EXPECT_GT(p.distance_m, 0.09) << l.line;
    }
}

TEST(SimVision, LinesAreClippedToTheView) {
  Scene s;
  place_robot(s.world, s.me, {{-1, 0, 0.386}, -90});  // the halfway line 1 m ahead
  const VisionFrame f = s.look();
  bool right_goal_line = false, left_goal_line = false, halfway = false;
  for (const auto& l : f.lines) {
    right_goal_line |= l.line == 1;
    left_goal_line |= l.line == 2;
    if (l.line == 0) {
      halfway = true;
      // Its ends (84 deg to either side) are cut at the view's border.
      EXPECT_NEAR(std::abs(l.from.theta_deg), 60, 0.5);
      EXPECT_NEAR(std::abs(l.to.theta_deg), 60, 0.5);
      EXPECT_LT(l.from.theta_deg * l.to.theta_deg, 0);
    }
    for (const Polar& p : {l.from, l.to}) {
      EXPECT_LE(std::abs(p.theta_deg), 60 + 1e-6);
      EXPECT_LE(std::abs(p.phi_deg), 60 + 1e-6);
    }
  }
  EXPECT_TRUE(right_goal_line);
  EXPECT_FALSE(left_goal_line);
  EXPECT_TRUE(halfway);
}

TEST(SimVision, PlayersInViewAndOwnArms) {
  Scene s;
  const RobotId ahead = *add_robot(s.world, 0, {{3, 0.2, 0.386}, 90});
  const RobotId behind = *add_robot(s.world, 0, {{-3, 0, 0.386}, 90});
  const std::array<RobotId, 3> players{s.me, ahead, behind};
  const VisionFrame f = s.look(players);
  ASSERT_EQ(f.players.size(), 2u);
  // Own head never (closer than 0.1 m); own forearms stretched forward are in view.
  EXPECT_EQ(f.players[0].robot, s.me);
  EXPECT_FALSE(f.players[0].parts[static_cast<std::size_t>(PlayerPart::head)]);
  EXPECT_TRUE(f.players[0].parts[static_cast<std::size_t>(PlayerPart::r_lower_arm)]);
  EXPECT_FALSE(f.players[0].parts[static_cast<std::size_t>(PlayerPart::r_foot)]);
  EXPECT_EQ(f.players[1].robot, ahead);
  for (const auto& p : f.players[1].parts) EXPECT_TRUE(p.has_value());
  EXPECT_NEAR(f.players[1].parts[0]->distance_m, std::hypot(3.0, 0.2), 0.01);
}

TEST(SimVision, MatchesTheRecordedStandingView) {
  // rest.txt's last See. Its beam's noise is unknown: the robot stands near (-2.99, 0.03) and,
  // by the two goal posts' bearings, faces 5.6 deg left of +x. Tolerances cover the recorded noise
  // (sigma 0.15 deg), the unknown calibration offset (up to 5 mm per axis) and the fitted pose.
  World world;
  const RobotId me = *add_robot(world, 0, {{-2.99, 0.03, 0.386}, -84.4});
  for (int k = 0; k < 60; ++k) step(world);
  std::mt19937_64 noise{1};
  const VisionFrame f = see(world, me, {std::span<const RobotId>(&me, 1), false, false}, noise);
  struct Expected {
    Landmark l;
    double d, theta, phi;
  };
  for (const auto& e : {Expected{Landmark::G2R, 18.06, -9.04, 1.06}, Expected{Landmark::G1R, 18.06, -2.51, 0.82},
                        Expected{Landmark::F1R, 20.58, 23.27, -1.56}, Expected{Landmark::F2R, 20.61, -34.94, -1.33}}) {
    const auto* seen = find(f, e.l);
    ASSERT_NE(seen, nullptr);
    EXPECT_NEAR(seen->polar.distance_m, e.d, 0.1);
    EXPECT_NEAR(seen->polar.theta_deg, e.theta, 0.6);
    EXPECT_NEAR(seen->polar.phi_deg, e.phi, 0.6);
  }
  EXPECT_EQ(f.landmarks.size(), 4u);
  ASSERT_TRUE(f.ball.has_value());
  EXPECT_NEAR(f.ball->distance_m, 3.05, 0.03);
  EXPECT_NEAR(f.ball->theta_deg, -5.86, 0.6);
  EXPECT_NEAR(f.ball->phi_deg, -9.23, 0.6);
  ASSERT_EQ(f.players.size(), 1u);
  const auto& arm = f.players[0].parts[static_cast<std::size_t>(PlayerPart::r_lower_arm)];
  ASSERT_TRUE(arm.has_value());
  EXPECT_NEAR(arm->distance_m, 0.18, 0.01);
  EXPECT_NEAR(arm->theta_deg, -36.68, 2.5);
  EXPECT_NEAR(arm->phi_deg, -21.75, 2.5);
  // 17 lines, as recorded: 7 field lines and all 10 sides of the centre circle; the halfway
  // line clipped at both sides of the view, in the recorded direction.
  ASSERT_EQ(f.lines.size(), 17u);
  EXPECT_EQ(f.lines[0].line, 0);
  EXPECT_NEAR(f.lines[0].from.distance_m, 7.34, 0.15);
  EXPECT_NEAR(f.lines[0].from.theta_deg, 59.99, 0.2);
  EXPECT_NEAR(f.lines[0].to.distance_m, 5.18, 0.15);
  EXPECT_NEAR(f.lines[0].to.theta_deg, -59.90, 0.2);
  EXPECT_EQ(f.lines[7].line, 11);
  EXPECT_NEAR(f.lines[7].from.theta_deg, -5.64, 0.6);
  EXPECT_NEAR(f.lines[7].to.theta_deg, 8.52, 0.6);
}

TEST(SimVision, NoiseAndCalibrationAreSeeded) {
  Scene a, b;
  EXPECT_EQ(vision_calibration_offset_m(a.world, a.me), vision_calibration_offset_m(b.world, b.me));
  EXPECT_LE(vision_calibration_offset_m(a.world, a.me).cwiseAbs().maxCoeff(), 0.005);
  const VisionFrame fa = a.look({}, true);
  const VisionFrame fb = b.look({}, true);
  ASSERT_EQ(fa.landmarks.size(), fb.landmarks.size());
  for (std::size_t i = 0; i < fa.landmarks.size(); ++i)
    EXPECT_EQ(fa.landmarks[i].polar.theta_deg, fb.landmarks[i].polar.theta_deg);
  const VisionFrame exact = a.look();
  EXPECT_NE(fa.landmarks[0].polar.theta_deg, exact.landmarks[0].polar.theta_deg);
  EXPECT_NEAR(fa.landmarks[0].polar.theta_deg, exact.landmarks[0].polar.theta_deg, 1.0);
}

TEST(SimVision, RightTeamFrame) {
  Scene s;
  set_ball(s.world, {1, 2, 0.042});
  const VisionFrame f = see(s.world, s.me, {{}, true, false}, s.noise);
  EXPECT_NEAR(f.ball_position_m.x(), -1, 1e-9);
  EXPECT_NEAR(f.ball_position_m.y(), -2, 1e-9);
  EXPECT_NEAR(std::abs(f.my_orientation_deg), 180, 1e-9);
}

}  // namespace
}  // namespace gaitforge::sim
