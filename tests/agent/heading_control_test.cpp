// Heading control: the estimate integrates the gyro's yaw rate, the commanded heading turns at
// the commanded yaw rate within the error limit, and a family's [heading_control] with all gains
// 0 commands exactly what the open-loop family commands.
#include "gaitforge/agent/heading_control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/agent/gait_family.hpp"
#include "gaitforge/agent/gait_file.hpp"
#include "synthetic_walk.hpp"

namespace gaitforge::agent {
namespace {

const std::filesystem::path kFamilies = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "families";
const char* const kGains[] = {"K_heading_hip_roll", "K_heading_rate_hip_roll", "K_heading_lhyp", "K_heading_rhyp",
                              "P_heading_average"};

constexpr double kHipRollGain = 0.1;

HeadingControl hip_roll_control(double average_window_s = 0.0) {
  HeadingControlSettings settings;
  settings.terms = {{nao::JointId::l_hip_roll, kHipRollGain, 0.0, 0.0}, {nao::JointId::r_hip_roll, kHipRollGain, 0.0, 0.5}};
  settings.error_limit_deg = 20.0;
  settings.average_window_s = average_window_s;
  return HeadingControl(settings);
}

TEST(AgentHeadingControl, TheEstimateIntegratesTheYawRateAndTheErrorSteers) {
  HeadingControl control = hip_roll_control();
  for (int k = 0; k < 50; ++k) control.update(-10.0, 0.02);  // 1 s turning right at 10 deg/s
  EXPECT_NEAR(control.heading_estimate_deg(), -10.0, 1e-9);
  EXPECT_NEAR(control.error_deg(), 10.0, 1e-9);  // commanded 0: steer back left
  JointAngles targets{};
  targets[nao::index(nao::JointId::l_hip_roll)] = 3.0;
  control.add_steering(targets);
  EXPECT_NEAR(targets[nao::index(nao::JointId::l_hip_roll)], 3.0 + kHipRollGain * 10.0, 1e-9);
  EXPECT_NEAR(targets[nao::index(nao::JointId::r_hip_roll)], kHipRollGain * 10.0, 1e-9);
  EXPECT_EQ(targets[nao::index(nao::JointId::l_knee)], 0.0);
  control.reset();
  EXPECT_EQ(control.heading_estimate_deg(), 0.0);
  EXPECT_EQ(control.error_deg(), 0.0);
}

TEST(AgentHeadingControl, ACommandedYawRateTurnsTheCommandWithinTheErrorLimit) {
  HeadingControl control = hip_roll_control();
  control.command_yaw_rate_deg_s(15.0);
  for (int k = 0; k < 50; ++k) control.update(0.0, 0.02);
  EXPECT_NEAR(control.commanded_heading_deg(), 15.0, 1e-9);
  // The robot does not turn: the command stops 20 deg ahead of the estimate (no wind-up).
  for (int k = 0; k < 100; ++k) control.update(0.0, 0.02);
  EXPECT_NEAR(control.error_deg(), 20.0, 1e-9);
  // The feed-forward term follows the commanded rate.
  JointAngles targets{};
  control.add_steering(targets);
  EXPECT_NEAR(targets[nao::index(nao::JointId::r_hip_roll)], kHipRollGain * 20.0 + 0.5 * 15.0, 1e-9);
  // A commanded heading is kept within the limit too.
  control.command_heading_deg(-90.0);
  EXPECT_NEAR(control.error_deg(), -20.0, 1e-9);
  control.command_heading_deg(-5.0);
  EXPECT_NEAR(control.error_deg(), -5.0, 1e-9);
}

TEST(AgentHeadingControl, TheRateGainDampsTheYawRateOverTheWindow) {
  HeadingControlSettings settings;
  settings.terms = {{nao::JointId::l_hip_roll, 0.0, 0.2, 0.0}};
  settings.average_window_s = 0.2;
  HeadingControl control(settings);
  control.command_yaw_rate_deg_s(2.0);
  for (int k = 0; k < 30; ++k) control.update(k < 20 ? 0.0 : 6.0, 0.02);  // turning at 6 deg/s for the last 0.2 s
  EXPECT_NEAR(control.averaged_yaw_rate_deg_s(), 6.0, 1e-9);  // the window holds only the turn
  JointAngles targets{};
  control.add_steering(targets);
  EXPECT_NEAR(targets[nao::index(nao::JointId::l_hip_roll)], 0.2 * (2.0 - 6.0), 1e-9);
}

TEST(AgentHeadingControl, TheAveragedEstimateRemovesASwingOfOnePeriod) {
  // The rates of a yaw swing of +-12 deg with a period of 0.3 s (15 cycles) around heading 0.
  HeadingControl control = hip_roll_control(0.3);
  auto swing_deg = [](int k) { return 12.0 * std::sin(2.0 * std::numbers::pi * k / 15.0); };
  double swing_max_deg = 0.0;
  for (int k = 1; k <= 150; ++k) {
    control.update((swing_deg(k) - swing_deg(k - 1)) / 0.02, 0.02);
    swing_max_deg = std::max(swing_max_deg, std::abs(control.heading_estimate_deg()));
    if (k >= 15) {
      EXPECT_NEAR(control.averaged_estimate_deg(), 0.0, 1e-9) << "cycle " << k;
      EXPECT_NEAR(control.error_deg(), 0.0, 1e-9) << "cycle " << k;
    }
  }
  EXPECT_GT(swing_max_deg, 11.0);
}

TEST(AgentHeadingControl, ABadTableNamesFileLineAndKey) {
  const std::string head =
      "[family]\nname = \"x\"\nkind = \"periodic\"\n[genes]\nK = [-0.1, 0.1]\nT = [0.3, 1]\n[motion]\nperiod_s = \"T\"\n";
  auto error = [&](const std::string& table) {
    const Expected<GaitFamily> family = parse_gait_family(head + table, "f.toml");
    return family.ok() ? std::string("(no error)") : std::string(family.error().message());
  };
  const std::string steer = "[[heading_control.steer]]\njoints = [\"lle2\"]\ngain_deg_per_deg = \"K\"\n";
  EXPECT_EQ(error("[heading_control]\nerror_limit_deg = 0.0\n" + steer),
            "f.toml:10: heading_control.error_limit_deg: must be > 0 deg");
  EXPECT_EQ(error("[heading_control]\naverage_periods = -1\n" + steer),
            "f.toml:10: heading_control.average_periods: must be >= 0 periods");
  EXPECT_EQ(error("[heading_control]\nerror_limit_deg = 10.0\n"),
            "f.toml:9: heading_control.steer: expected [[heading_control.steer]] tables");
  EXPECT_EQ(error("[[heading_control.steer]]\njoints = [\"lle2\"]\ngain_deg_per_deg = \"G\"\n"),
            "f.toml:11: heading_control.steer.gain_deg_per_deg: 'G' is not a gene of [genes]");
  EXPECT_EQ(error(steer), "(no error)");
}

// paper-19-sym-straight's genes in `family`, with `gains` (the heading family's K_*, P_*) added when given.
GaitFile straight_gait_in(const std::string& family, const std::vector<double>& gains) {
  return shipped_genes_in("paper-19-sym-straight.toml", family, kGains, gains);
}

// The closed family's genes are the open family's with `gains` inserted before the period T.
void expect_gains_before_the_period(const std::string& open_family, const std::string& closed_family,
                                    std::span<const char* const> gains) {
  const Expected<GaitFamily> open = load_gait_family(kFamilies / open_family);
  const Expected<GaitFamily> closed = load_gait_family(kFamilies / closed_family);
  ASSERT_TRUE(open.ok() && closed.ok()) << (closed.ok() ? "" : closed.error().message());
  std::vector<std::string> expected = open->genes;
  expected.insert(expected.end() - 1, gains.begin(), gains.end());
  EXPECT_EQ(closed->genes, expected);
}

TEST(AgentHeadingControl, TheHeadingFamilyIsPaper19SymWithItsGainsBeforeThePeriod) {
  expect_gains_before_the_period("paper-19-sym.toml", "paper-19-sym-heading.toml", kGains);
  const GaitFile a = straight_gait_in("paper-19-sym.toml", {});
  const GaitFile b = straight_gait_in("paper-19-sym-heading.toml", {0.1, 0.0, -0.2, 0.3, 1.0});
  ASSERT_EQ(a.gait.joints.size(), b.gait.joints.size());
  for (std::size_t j = 0; j < a.gait.joints.size(); ++j) {
    EXPECT_EQ(a.gait.joints[j].joint, b.gait.joints[j].joint);
    EXPECT_EQ(a.gait.joints[j].offset_deg, b.gait.joints[j].offset_deg);
    EXPECT_EQ(a.gait.joints[j].harmonics[0].amplitude_deg, b.gait.joints[j].harmonics[0].amplitude_deg);
    EXPECT_EQ(a.gait.joints[j].harmonics[0].phase_rad, b.gait.joints[j].harmonics[0].phase_rad);
  }
  // Both hip rolls, then each hip yaw-pitch; averaged over one period.
  ASSERT_EQ(b.heading.terms.size(), 4u);
  EXPECT_EQ(b.heading.terms[0].joint, nao::JointId::l_hip_roll);
  EXPECT_EQ(b.heading.terms[1].joint, nao::JointId::r_hip_roll);
  EXPECT_EQ(b.heading.terms[2].joint, nao::JointId::l_hip_yaw_pitch);
  EXPECT_EQ(b.heading.terms[2].gain_deg_per_deg, -0.2);
  EXPECT_EQ(b.heading.terms[3].joint, nao::JointId::r_hip_yaw_pitch);
  EXPECT_EQ(b.heading.average_window_s, b.gait.period_s);
  EXPECT_TRUE(a.heading.terms.empty());
  EXPECT_TRUE(straight_gait_in("paper-19-sym-heading.toml", {0.0, 0.0, 0.0, 0.0, 1.0}).heading.terms.empty());
}

TEST(AgentHeadingControl, AllGainsZeroCommandsTheOpenLoopGaitBitForBit) {
  const int cycles = 120;  // 20 of ramp, 100 of gait
  // The gyro reads a steady turn, so a non-zero gain would steer.
  const double yaw_rate_deg_s = 8.0;
  const std::vector<std::string> open = commanded_frames(straight_gait_in("paper-19-sym.toml", {}), cycles, yaw_rate_deg_s);
  GaitFile zero = straight_gait_in("paper-19-sym-heading.toml", {0.0, 0.0, 0.0, 0.0, 1.0});
  zero.trial.commanded_yaw_rate_deg_s = 10.0;  // a command without gains steers nothing
  EXPECT_EQ(open, commanded_frames(zero, cycles, yaw_rate_deg_s));
  const std::vector<std::string> closed =
      commanded_frames(straight_gait_in("paper-19-sym-heading.toml", {0.1, 0.0, 0.0, 0.0, 0.0}), cycles, yaw_rate_deg_s);
  int differing = 0;
  for (int k = 0; k < cycles; ++k) {
    if (k <= 20) {
      EXPECT_EQ(open[k], closed[k]) << "cycle " << k;  // the ramp and the gait's first cycle
    }
    differing += open[k] != closed[k] ? 1 : 0;
  }
  EXPECT_GT(differing, 90);
}

TEST(AgentHeadingControl, TheWalk2hHeadingFamilyIsWalk2hWithItsHipRollGainsBeforeThePeriod) {
  const char* const gains[] = {"K_heading_hip_roll", "K_heading_rate_hip_roll", "P_heading_average"};
  expect_gains_before_the_period("walk-2h.toml", "walk-2h-heading.toml", gains);
  const GaitFile steered = shipped_genes_in("walk-2h-best.toml", "walk-2h-heading.toml", gains, {0.15, 0.05, 1.0});
  ASSERT_EQ(steered.heading.terms.size(), 2u);
  EXPECT_EQ(steered.heading.terms[0].joint, nao::JointId::l_hip_roll);
  EXPECT_EQ(steered.heading.terms[1].joint, nao::JointId::r_hip_roll);
  EXPECT_EQ(steered.heading.terms[1].gain_deg_per_deg, 0.15);
  EXPECT_EQ(steered.heading.terms[1].rate_gain_deg_per_deg_s, 0.05);
  EXPECT_EQ(steered.heading.average_window_s, steered.gait.period_s);
  // All gains 0: walk-2h's hinge commands bit for bit, with the gyro reading a steady turn.
  GaitFile zero = shipped_genes_in("walk-2h-best.toml", "walk-2h-heading.toml", gains, {0.0, 0.0, 1.0});
  zero.trial.commanded_yaw_rate_deg_s = 5.0;
  const GaitFile walk = shipped_genes_in("walk-2h-best.toml", "walk-2h.toml", {}, {});
  EXPECT_EQ(commanded_frames(walk, 120, 8.0), commanded_frames(zero, 120, 8.0));
  EXPECT_NE(commanded_frames(walk, 120, 8.0), commanded_frames(steered, 120, 8.0));
}

}  // namespace
}  // namespace gaitforge::agent
