#include "gaitforge/agent/motion_player.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace gaitforge::agent {
namespace {

using nao::JointId;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

KeyframeMotion two_keyframes() {
  return {{{0.5, {{JointId::l_knee, -60.0}, {JointId::r_knee, -60.0}}},
           {1.0, {{JointId::l_knee, -20.0}, {JointId::l_shoulder_pitch, 30.0}}}}};
}

TEST(AgentMotionPlayer, StartsFromTheMeasuredPoseAndReachesEachKeyframeAtItsTime) {
  JointAngles start{};
  start[nao::index(JointId::l_knee)] = -10.0;
  start[nao::index(JointId::head_pitch)] = 12.0;
  MotionPlayer player;
  player.start(two_keyframes(), 100.0, start);
  EXPECT_EQ(player.step(100.0)[nao::index(JointId::l_knee)], -10.0);
  EXPECT_NEAR(player.step(100.25)[nao::index(JointId::l_knee)], -35.0, 1e-9);  // half way on the ease
  const JointAngles& first = player.step(100.5);
  EXPECT_NEAR(first[nao::index(JointId::l_knee)], -60.0, 1e-9);
  EXPECT_NEAR(first[nao::index(JointId::r_knee)], -60.0, 1e-9);
  EXPECT_EQ(first[nao::index(JointId::l_shoulder_pitch)], 0.0);  // not named yet: its start value
  EXPECT_FALSE(player.finished());
  const JointAngles& last = player.step(101.5);
  EXPECT_NEAR(last[nao::index(JointId::l_knee)], -20.0, 1e-9);
  EXPECT_NEAR(last[nao::index(JointId::r_knee)], -60.0, 1e-9);  // kept from the first keyframe
  EXPECT_NEAR(last[nao::index(JointId::l_shoulder_pitch)], 30.0, 1e-9);
  EXPECT_EQ(last[nao::index(JointId::head_pitch)], 12.0);  // never named: held where it was
  EXPECT_TRUE(player.finished());
  EXPECT_EQ(player.duration_s(), 1.5);
}

TEST(AgentMotionPlayer, EveryJointComesToRestAtAKeyframe) {
  MotionPlayer player;
  player.start(two_keyframes(), 0.0, JointAngles{});
  JointAngles before{};
  JointAngles after{};
  for (const double at : {0.5, 1.5}) {
    player.targets_deg(at - 1e-4, before);
    player.targets_deg(at + 1e-4, after);
    for (int i = 0; i < nao::kJointCount; ++i) EXPECT_NEAR((after[i] - before[i]) / 2e-4, 0.0, 0.05) << i << " at " << at;
  }
}

TEST(AgentMotionPlayer, ASegmentTooFastForTheMotorsIsStretchedToTheirSpeed) {
  // 200 deg of shoulder in 0.1 s: the datasheet's 351.8 deg/s needs pi/2 * 200 / 351.8 = 0.893 s.
  const KeyframeMotion motion{{{0.1, {{JointId::l_shoulder_pitch, 100.0}}}, {0.2, {{JointId::l_knee, -5.0}}}}};
  JointAngles start{};
  start[nao::index(JointId::l_shoulder_pitch)] = -100.0;
  MotionPlayer player;
  player.start(motion, 0.0, start);
  const double max_deg_s = nao::max_speed_rad_s(JointId::l_shoulder_pitch, 0) * kDegPerRad;
  EXPECT_NEAR(player.duration_s(), std::numbers::pi / 2 * 200.0 / max_deg_s + 0.2, 1e-12);
  double fastest_deg_s = 0.0;
  JointAngles previous = player.step(0.0);
  for (int cycle = 1; cycle <= 60; ++cycle) {
    const JointAngles now = player.step(cycle * 0.02);
    for (int i = 0; i < nao::kJointCount; ++i) fastest_deg_s = std::max(fastest_deg_s, std::abs(now[i] - previous[i]) / 0.02);
    previous = now;
  }
  EXPECT_LE(fastest_deg_s, max_deg_s + 1e-9);
  EXPECT_GT(fastest_deg_s, 0.99 * max_deg_s);  // stretched just enough, not more
  EXPECT_NEAR(previous[nao::index(JointId::l_shoulder_pitch)], 100.0, 1e-9);
}

TEST(AgentMotionPlayer, BeforeAnyStartItIsNotFinishedAndARestartBeginsAgain) {
  MotionPlayer player;
  EXPECT_FALSE(player.finished());
  EXPECT_FALSE(player.started());
  player.start(two_keyframes(), 0.0, JointAngles{});
  player.step(2.0);
  EXPECT_TRUE(player.finished());
  JointAngles pose{};
  pose[nao::index(JointId::l_knee)] = -20.0;
  player.start(two_keyframes(), 5.0, pose);
  EXPECT_FALSE(player.finished());
  EXPECT_EQ(player.step(5.0)[nao::index(JointId::l_knee)], -20.0);
}

}  // namespace
}  // namespace gaitforge::agent
