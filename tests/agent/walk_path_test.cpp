#include "gaitforge/agent/walk_path.hpp"

#include <gtest/gtest.h>

#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/agent/gait_file.hpp"

namespace gaitforge::agent {
namespace {

TEST(AgentWalkPath, ProgressAndDeviationAreMeasuredAlongTheStartHeading) {
  // Facing +y (90 deg) from (1, 2): 3 m ahead and 0.5 m to the right (+x), then back on the line.
  WalkPath path(Eigen::Vector3d(1, 2, 0.3), 90.0);
  path.add(Eigen::Vector3d(1.5, 5, 0.3), 80.0);
  EXPECT_NEAR(path.forward_m(), 3.0, 1e-12);
  EXPECT_NEAR(path.lateral_deviation_m(), 0.5, 1e-12);
  path.add(Eigen::Vector3d(1, 6, 0.3), 95.0);
  EXPECT_NEAR(path.forward_m(), 4.0, 1e-12);
  EXPECT_NEAR(path.lateral_deviation_m(), 0.5, 1e-12);  // the largest so far
  EXPECT_NEAR(path.heading_drift_deg(), 5.0, 1e-12);
  EXPECT_NEAR(path.heading_drift_max_deg(), 10.0, 1e-12);
}

TEST(AgentWalkPath, HeadingDriftIsUnwrappedPastHalfATurn) {
  WalkPath path(Eigen::Vector3d::Zero(), 170.0);
  path.add(Eigen::Vector3d::Zero(), -170.0);  // 20 deg counter-clockwise, across the +-180 seam
  EXPECT_NEAR(path.heading_drift_deg(), 20.0, 1e-12);
  for (double heading = -150.0; heading <= 170.0; heading += 20.0) path.add(Eigen::Vector3d::Zero(), heading);
  EXPECT_NEAR(path.heading_drift_deg(), 360.0, 1e-9);  // right round
  EXPECT_NEAR(path.heading_drift_max_deg(), 360.0, 1e-9);
}

TEST(AgentWalkFitness, OptionalTermsAddTheirWeightedMeasures) {
  TrialOutcome outcome;
  outcome.d_ball_m = 10.0;
  outcome.theta_rad_s = 0.1;
  outcome.heading_drift_max_deg = 180.0;
  outcome.lateral_deviation_m = 0.5;
  EXPECT_EQ(walk_fitness(outcome, FitnessSettings{}, 15.0), 10.1);  // the paper's, by default
  const FitnessSettings weighted{FitnessKind::walk, 2.0, 4.0};
  EXPECT_NEAR(walk_fitness(outcome, weighted, 15.0), 10.1 + 2.0 * 3.141592653589793 + 2.0, 1e-12);
  outcome.fell = true;
  EXPECT_NEAR(walk_fitness(outcome, weighted, 15.0), 25.1 + 2.0 * 3.141592653589793 + 2.0, 1e-12);
}

TEST(AgentWalkFitness, TheFitnessTableNamesAKnownKindAndNonNegativeWeights) {
  const std::string genes = "[genes]\nA1 = 1\nA2 = 1\nA3 = 1\nA4 = 1\nA5 = 1\nA6 = 1\nphi1 = 0\nphi2 = 0\nphi3 = 0\n"
                            "phi4 = 0\nphi5 = 0\nphi6 = 0\nC1 = 0\nC2 = 0\nC3 = 0\nC4 = 0\nC5 = 0\nC6 = 0\nT = 0.5\n";
  const Expected<GaitFile> ok = parse_gait_file(genes + "[fitness]\nkind = \"walk\"\nlateral_deviation_weight_per_m = 1.5\n", "p.toml");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_EQ(ok->fitness.lateral_deviation_weight_per_m, 1.5);
  const Expected<GaitFile> dance = parse_gait_file(genes + "[fitness]\nkind = \"dance\"\n", "p.toml");
  ASSERT_FALSE(dance.ok());
  EXPECT_EQ(dance.error().message(), "p.toml:22: fitness.kind: unknown kind (known: walk)");
  const Expected<GaitFile> negative = parse_gait_file(genes + "[fitness]\nheading_drift_weight_per_rad = -1\n", "p.toml");
  ASSERT_FALSE(negative.ok());
  EXPECT_EQ(negative.error().message(), "p.toml:22: fitness.heading_drift_weight_per_rad: must be >= 0");
}

}  // namespace
}  // namespace gaitforge::agent
