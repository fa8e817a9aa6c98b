#include "gaitforge/agent/joint_controller.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace gaitforge::agent {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// A joint as rcssserver3d moves it: the velocity sent in reply to percept k acts between
// percepts k+1 and k+2 (fixtures README), clamped, and a joint stops at its stops.
struct LaggedJoint {
  double angle_deg = 0.0;
  double acting_rad_s = 0.0;  // sent in reply to the previous percept: moves the joint until the next one
  // Called with the reply to percept k; leaves the angle of percept k+1.
  void step(double sent_rad_s, const nao::JointSpec& spec) {
    angle_deg = std::clamp(angle_deg + acting_rad_s * kDegPerRad * kCycleS, spec.low_deg, spec.high_deg);
    acting_rad_s = std::clamp(sent_rad_s, -nao::kMaxSpeedRadS, nao::kMaxSpeedRadS);
  }
};

double track(double gain, double amplitude_deg, double period_s, double* worst_late_error_deg) {
  const nao::JointId id = nao::JointId::l_hip_pitch;
  const int i = nao::index(id);
  JointController controller(0, ControlSettings{gain, 1.0});
  LaggedJoint joint;
  auto target = [&](double t) { return 20.0 + amplitude_deg * std::sin(2 * std::numbers::pi * t / period_s); };
  JointAngles measured{}, next{}, after{};
  JointVelocities velocity{};
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = k * kCycleS;
    measured[i] = joint.angle_deg;
    if (k > 100) worst = std::max(worst, std::abs(joint.angle_deg - target(t)));
    next[i] = target(t + kCycleS);
    after[i] = target(t + 2 * kCycleS);
    controller.command(measured, next, after, velocity);
    joint.step(velocity[i], nao::joint(id));
  }
  *worst_late_error_deg = worst;
  return worst;
}

TEST(AgentJointController, TracksAFollowableTrajectoryDespiteTheTwoCycleLatency) {
  double worst = 0.0;
  track(0.5, 30.0, 1.0, &worst);  // peak speed 188 deg/s, well inside the clamp
  EXPECT_LT(worst, 1e-6);
  track(1.0, 30.0, 1.0, &worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(AgentJointController, ClampsToTheJointsMaxSpeed) {
  JointController controller(0, ControlSettings{});
  JointAngles measured{}, next{}, after{};
  after[nao::index(nao::JointId::l_knee)] = -60.0;  // far away: wants much more than 6.14 rad/s
  next[nao::index(nao::JointId::l_knee)] = -30.0;
  JointVelocities velocity{};
  controller.command(measured, next, after, velocity);
  EXPECT_DOUBLE_EQ(velocity[nao::index(nao::JointId::l_knee)], -nao::kMaxSpeedRadS);
  JointController type2(2, ControlSettings{});
  after[nao::index(nao::JointId::l_ankle_pitch)] = 70.0;
  next[nao::index(nao::JointId::l_ankle_pitch)] = 35.0;
  type2.command(measured, next, after, velocity);
  EXPECT_DOUBLE_EQ(velocity[nao::index(nao::JointId::l_ankle_pitch)], nao::max_speed_rad_s(nao::JointId::l_ankle_pitch, 2));
  // Toes exist on type 4 only: no command otherwise.
  EXPECT_EQ(velocity[nao::index(nao::JointId::l_toe)], 0.0);
}

TEST(AgentJointController, KeepsJointsInsideTheirStops) {
  // Table 1's shoulder pitch asks for -145.7 deg; the stop is -120.
  const nao::JointId id = nao::JointId::l_shoulder_pitch;
  const int i = nao::index(id);
  JointController controller(0, ControlSettings{1.0, 1.0});
  EXPECT_DOUBLE_EQ(controller.limited_target_deg(id, -145.7), -119.0);
  LaggedJoint joint{-100.0};
  JointAngles measured{}, next{}, after{};
  JointVelocities velocity{};
  double lowest = 0.0;
  for (int k = 0; k < 100; ++k) {
    measured[i] = joint.angle_deg;
    next[i] = after[i] = -150.0;
    controller.command(measured, next, after, velocity);
    joint.step(velocity[i], nao::joint(id));
    lowest = std::min(lowest, joint.angle_deg);
  }
  EXPECT_GT(lowest, nao::joint(id).low_deg);
  EXPECT_NEAR(joint.angle_deg, -119.0, 1e-6);
}

}  // namespace
}  // namespace gaitforge::agent
