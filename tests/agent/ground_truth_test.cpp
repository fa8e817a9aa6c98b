// Ground truth from the monitor stream recorded from the real rcssserver3d 0.7.3.
#include "gaitforge/agent/ground_truth_tracker.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "gaitforge/nao/bodies.hpp"
#include "replay_server.hpp"

namespace gaitforge::agent {
namespace {

TEST(AgentGroundTruth, FindsTorsoFeetCentreOfMassAndBallInTheRecordedMonitorStream) {
  const std::vector<std::string> frames = testing::read_fixture_lines("monitor.txt");
  ASSERT_EQ(frames.size(), 200u);
  GroundTruthTracker tracker(0);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(tracker.apply(frames[i]).ok()) << tracker.apply(frames[i]).error().message();
  // Frame 3: after init and beam (-3, 0, 0), as the recording's SLT of the torso shows.
  GroundTruth truth = tracker.read(protocol::FieldSide::left, 1);
  ASSERT_TRUE(truth.robot);
  EXPECT_NEAR(truth.robot->torso_m.x(), -2.9935, 1e-6);
  EXPECT_NEAR(truth.robot->torso_m.y(), 0.0309913, 1e-6);
  EXPECT_NEAR(truth.robot->torso_m.z(), 0.388232, 1e-6);
  // beam rot 0 faces +x; the recording landed at -7.5 deg (beam noise).
  EXPECT_NEAR(heading_deg(truth.robot->torso_rotation), -7.5, 0.05);
  ASSERT_TRUE(truth.robot->l_foot_m && truth.robot->r_foot_m);
  EXPECT_NEAR(truth.robot->l_foot_m->z(), 0.0132322, 1e-6);
  EXPECT_NEAR(truth.robot->r_foot_m->x(), -2.97589, 1e-6);
  // The feet are 0.11 m apart.
  EXPECT_NEAR((*truth.robot->l_foot_m - *truth.robot->r_foot_m).norm(), 0.11, 1e-3);
  // Zero pose, arms forward: the CoM lies above the feet, a little in front of the torso centre.
  ASSERT_TRUE(truth.robot->centre_of_mass_m);
  const Eigen::Vector3d com = *truth.robot->centre_of_mass_m;
  const Eigen::Vector3d forward = truth.robot->torso_rotation.col(1);
  const double ahead = (com - truth.robot->torso_m).dot(forward);
  EXPECT_GT(ahead, 0.0);
  EXPECT_LT(ahead, 0.03);
  EXPECT_GT(com.z(), 0.2);
  EXPECT_LT(com.z(), truth.robot->torso_m.z());
  ASSERT_TRUE(truth.ball_m);
  EXPECT_NEAR(truth.ball_m->z(), 0.0417605, 1e-6);
  EXPECT_FALSE(tracker.read(protocol::FieldSide::right, 1).robot);
  EXPECT_FALSE(tracker.read(protocol::FieldSide::left, 2).robot);

  // Deltas keep it current to the last frame.
  for (std::size_t i = 3; i < frames.size(); ++i) ASSERT_TRUE(tracker.apply(frames[i]).ok()) << i;
  truth = tracker.read(protocol::FieldSide::left, 1);
  ASSERT_TRUE(truth.robot);
  EXPECT_NEAR(truth.robot->torso_m.x(), -2.99, 0.05);
  EXPECT_GT(truth.robot->torso_m.z(), 0.3);
}

TEST(AgentGroundTruth, BadMonitorFrameIsAnError) {
  GroundTruthTracker tracker(0);
  const Status result = tracker.apply("((time 1))(RDS 0 1)((nd");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().message().rfind("monitor frame 1: ", 0), 0u) << result.error().message();
}

}  // namespace
}  // namespace gaitforge::agent
