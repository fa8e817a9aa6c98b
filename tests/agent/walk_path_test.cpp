#include "gaitforge/agent/walk_path.hpp"

#include <cmath>
#include <numbers>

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
  EXPECT_EQ(dance.error().message(), "p.toml:22: fitness.kind: unknown kind (known: walk, turn, getup)");
  const Expected<GaitFile> negative = parse_gait_file(genes + "[fitness]\nheading_drift_weight_per_rad = -1\n", "p.toml");
  ASSERT_FALSE(negative.ok());
  EXPECT_EQ(negative.error().message(), "p.toml:22: fitness.heading_drift_weight_per_rad: must be >= 0");
}

TEST(AgentTurnFitness, RewardsTheHeadingChangeTowardTheCommandedSidePerSecond) {
  // 9 s of gait from heading 170 deg: 10 deg counter-clockwise a second, across the +-180 seam,
  // the torso wandering 0.5 m from its start at most and coming back.
  WalkPath path(Eigen::Vector3d(1, 2, 0.3), 170.0);
  for (int second = 1; second <= 9; ++second) {
    const Eigen::Vector3d torso = second == 4 ? Eigen::Vector3d(1.3, 2.4, 0.3) : Eigen::Vector3d(1.1, 2, 0.3);
    path.add(torso, std::remainder(170.0 + 10.0 * second, 360.0));
  }
  EXPECT_NEAR(path.heading_drift_deg(), 90.0, 1e-9);
  EXPECT_NEAR(path.displacement_max_m(), 0.5, 1e-12);
  TrialOutcome outcome;
  outcome.d_ball_m = 10.0;  // the walk's terms play no part
  outcome.theta_rad_s = 0.1;
  outcome.turn_rate_deg_s = path.heading_drift_deg() / 9.0;
  outcome.position_drift_max_m = path.displacement_max_m();
  FitnessSettings left;
  left.kind = FitnessKind::turn;
  EXPECT_NEAR(turn_fitness(outcome, left, 15.0), -10.0 * std::numbers::pi / 180.0 + 0.5, 1e-12);  // weight 1 per m
  EXPECT_EQ(trial_fitness(outcome, left, 15.0), turn_fitness(outcome, left, 15.0));
  FitnessSettings right = left;
  right.turn_direction = TurnDirection::right;
  right.position_drift_weight_per_m = 2.0;
  EXPECT_NEAR(turn_fitness(outcome, right, 15.0), 10.0 * std::numbers::pi / 180.0 + 1.0, 1e-12);  // the wrong way
  outcome.fell = true;
  EXPECT_NEAR(turn_fitness(outcome, left, 15.0), -10.0 * std::numbers::pi / 180.0 + 0.5 + 15.0, 1e-12);
  EXPECT_EQ(trial_fitness(outcome, FitnessSettings{}, 15.0), walk_fitness(outcome, FitnessSettings{}, 15.0));
}

TEST(AgentTurnFitness, TheFitnessTableOfATurnNamesItsDirectionAndOnlyItsWeights) {
  const std::string genes = "[genes]\nA1 = 1\nA2 = 1\nA3 = 1\nA4 = 1\nA5 = 1\nA6 = 1\nphi1 = 0\nphi2 = 0\nphi3 = 0\n"
                            "phi4 = 0\nphi5 = 0\nphi6 = 0\nC1 = 0\nC2 = 0\nC3 = 0\nC4 = 0\nC5 = 0\nC6 = 0\nT = 0.5\n"
                            "[fitness]\nkind = \"turn\"\n";
  const Expected<GaitFile> ok = parse_gait_file(genes + "turn_direction = \"right\"\nposition_drift_weight_per_m = 3\n", "p.toml");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_EQ(ok->fitness.kind, FitnessKind::turn);
  EXPECT_EQ(ok->fitness.turn_direction, TurnDirection::right);
  EXPECT_EQ(ok->fitness.position_drift_weight_per_m, 3.0);
  const auto error_of = [&](const std::string& text) -> std::string {
    const Expected<GaitFile> file = parse_gait_file(text, "p.toml");
    return file.ok() ? std::string("no error") : std::string(file.error().message());
  };
  EXPECT_EQ(error_of(genes), "p.toml:21: fitness.turn_direction: kind = \"turn\" needs \"left\" or \"right\"");
  EXPECT_EQ(error_of(genes + "turn_direction = \"up\"\n"), "p.toml:23: fitness.turn_direction: must be \"left\" or \"right\"");
  EXPECT_EQ(error_of(genes + "turn_direction = \"left\"\nlateral_deviation_weight_per_m = 1\n"),
            "p.toml:24: fitness.lateral_deviation_weight_per_m: applies to kind = \"walk\" only");
  EXPECT_EQ(error_of(genes + "turn_direction = \"left\"\nposition_drift_weight_per_m = -1\n"),
            "p.toml:24: fitness.position_drift_weight_per_m: must be >= 0");
  const std::string walk = genes.substr(0, genes.find("kind")) + "turn_direction = \"left\"\n";
  EXPECT_EQ(error_of(walk), "p.toml:22: fitness.turn_direction: applies to kind = \"turn\" only");
}

}  // namespace
}  // namespace gaitforge::agent
