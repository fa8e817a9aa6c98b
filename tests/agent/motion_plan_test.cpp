#include "gaitforge/agent/motion_plan.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gaitforge::agent {
namespace {

FourierGait knee_gait() {
  return {0.5, {{nao::JointId::l_knee, -30.0, {{10.0, 1.0}}}}};
}

TEST(AgentMotionPlan, RampsFromTheStartPoseIntoTheGaitWithoutAJump) {
  JointAngles start{};
  start[nao::index(nao::JointId::l_knee)] = -2.0;
  start[nao::index(nao::JointId::l_shoulder_pitch)] = -85.0;
  const MotionPlan plan(knee_gait(), 1.0, start);
  const double gait_at_zero = -30.0 + 10.0 * std::sin(1.0);
  EXPECT_DOUBLE_EQ(plan.target_deg(nao::JointId::l_knee, 0.0), -2.0);
  EXPECT_NEAR(plan.target_deg(nao::JointId::l_knee, 0.5), (-2.0 + gait_at_zero) / 2, 1e-12);
  EXPECT_NEAR(plan.target_deg(nao::JointId::l_knee, 1.0), gait_at_zero, 1e-12);
  // Joints the gait leaves alone go to 0 deg.
  EXPECT_DOUBLE_EQ(plan.target_deg(nao::JointId::l_shoulder_pitch, 0.0), -85.0);
  EXPECT_DOUBLE_EQ(plan.target_deg(nao::JointId::l_shoulder_pitch, 1.5), 0.0);
  // Continuous everywhere: no step between neighbouring cycles bigger than the slope allows.
  double previous = plan.target_deg(nao::JointId::l_knee, 0.0);
  for (double t = 0.001; t < 3.0; t += 0.001) {
    const double now = plan.target_deg(nao::JointId::l_knee, t);
    EXPECT_LT(std::abs(now - previous), 0.2) << t;
    previous = now;
  }
  // After the ramp, the gait on its own clock.
  EXPECT_NEAR(plan.target_deg(nao::JointId::l_knee, 1.0 + 0.125), -30.0 + 10.0 * std::sin(M_PI / 2 + 1.0), 1e-12);
}

TEST(AgentMotionPlan, ZeroRampStartsInTheGait) {
  const MotionPlan plan(knee_gait(), 0.0, JointAngles{});
  EXPECT_NEAR(plan.target_deg(nao::JointId::l_knee, 0.0), -30.0 + 10.0 * std::sin(1.0), 1e-12);
}

}  // namespace
}  // namespace gaitforge::agent
