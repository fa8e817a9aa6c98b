#include "gaitforge/agent/fitness.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

namespace gaitforge::agent {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TEST(AgentFitness, ThetaIsEquationNineInRadiansPerSecond) {
  // x alternates +-10 deg/s, y constant 5, z = 0, 0, 30, 30 deg/s.
  OscillationMeter meter;
  meter.add_deg_s({10, 5, 0});
  meter.add_deg_s({-10, 5, 0});
  meter.add_deg_s({10, 5, 30});
  meter.add_deg_s({-10, 5, 30});
  // sum (x - 0)^2 = 4 * 100; sum (y - 5)^2 = 0; sum (z - 15)^2 = 4 * 225 (deg/s)^2.
  const double expected = std::sqrt((400.0 + 900.0) * kRadPerDeg * kRadPerDeg) / 4.0;
  EXPECT_EQ(meter.cycles(), 4u);
  EXPECT_NEAR(meter.theta_rad_s(), expected, 1e-15);
}

TEST(AgentFitness, ThetaOfASteadyTorsoIsZeroAndOfNothingToo) {
  OscillationMeter empty;
  EXPECT_EQ(empty.theta_rad_s(), 0.0);
  OscillationMeter steady;
  for (int i = 0; i < 500; ++i) steady.add_deg_s({3.0, -2.0, 1.0});
  EXPECT_NEAR(steady.theta_rad_s(), 0.0, 1e-15);
}

TEST(AgentFitness, ThetaOfASineMatchesTheClosedForm) {
  // A whole number of periods of a sin x-rate: sum of squares = N A^2 / 2, theta = A / sqrt(2 N).
  OscillationMeter meter;
  const int n = 1000;
  const double amplitude_deg_s = 40.0;
  for (int i = 0; i < n; ++i) meter.add_deg_s({amplitude_deg_s * std::sin(2 * std::numbers::pi * i / 50.0), 0, 0});
  EXPECT_NEAR(meter.theta_rad_s(), amplitude_deg_s * kRadPerDeg / std::sqrt(2.0 * n), 1e-12);
}

TEST(AgentFitness, FallIsTiltOverSixtyDegreesOrTorsoBelowTwentyCentimetres) {
  EXPECT_FALSE(has_fallen({0, 0, 1}, 0.38));
  EXPECT_FALSE(has_fallen({std::sin(59.0 * kRadPerDeg), 0, std::cos(59.0 * kRadPerDeg)}, 0.38));
  EXPECT_TRUE(has_fallen({0, std::sin(61.0 * kRadPerDeg), std::cos(61.0 * kRadPerDeg)}, 0.38));
  EXPECT_TRUE(has_fallen({0, 0, 1}, 0.19));
  EXPECT_TRUE(has_fallen({0, 0, -1}, 0.38));
  EXPECT_TRUE(has_fallen({0, 0, 1}, std::nan("")));
  EXPECT_FALSE(is_tilted_over({0.1, 0.2, 9.81}));  // an accelerometer reading while upright
  EXPECT_TRUE(is_tilted_over({0, 9.81, 0.5}));     // lying on the back
}

TEST(AgentFitness, FitnessIsDistancePlusOscillationPlusPenaltyOnAFall) {
  EXPECT_DOUBLE_EQ(paper_fitness(14.5, 0.25, false, 10.0), 14.75);
  EXPECT_DOUBLE_EQ(paper_fitness(14.5, 0.25, true, 10.0), 24.75);
}

TEST(AgentFitness, FileIsWrittenWholeWithEveryField) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitforge-agent-fitness-test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "fitness.toml";
  TrialOutcome outcome;
  outcome.fitness = 24.75;
  outcome.d_ball_m = 14.5;
  outcome.theta_rad_s = 0.25;
  outcome.fell = true;
  outcome.fell_at_s = 3.2;
  outcome.distance_m = 0.5;
  outcome.speed_m_s = 0.25;
  outcome.sim_time_s = 3.2;
  ASSERT_TRUE(write_fitness_file(path, outcome).ok());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  for (const char* line : {"\nfitness = 24.75\n", "\nd_ball_m = 14.5\n", "\ntheta_rad_s = 0.25\n", "\nfell = true\n",
                           "\nfell_at_s = 3.2000000000000002\n", "\ndistance_m = 0.5\n", "\nspeed_m_s = 0.25\n",
                           "\nsim_time_s = 3.2000000000000002\n"}) {
    EXPECT_NE(s.find(line), std::string::npos) << line << " in\n" << s;
  }
  int leftovers = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) leftovers += entry.path() != path;
  EXPECT_EQ(leftovers, 0);
  EXPECT_FALSE(write_fitness_file(dir / "no-such-dir" / "f.toml", outcome).ok());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gaitforge::agent
