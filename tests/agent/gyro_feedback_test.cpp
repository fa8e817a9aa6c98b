// Closed-loop gaits: the feedback family is walk-2h plus gyro terms and phase resetting, and all
// gains 0 commands exactly what the open-loop family commands.
#include "gaitforge/agent/gyro_feedback.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "gaitforge/agent/gait_family.hpp"
#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/phase_reset.hpp"
#include "synthetic_walk.hpp"

namespace gaitforge::agent {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs";
const std::filesystem::path kFamilies = kConfigs / "families";
const char* const kGains[] = {"K_ankle_pitch", "K_hip_pitch", "K_ankle_roll", "K_hip_roll", "K_phase_reset", "P_touchdown"};

TEST(AgentGyroFeedback, TheFeedbackFamilyIsWalk2hWithItsGainsBeforeThePeriod) {
  const Expected<GaitFamily> open = load_gait_family(kFamilies / "walk-2h.toml");
  const Expected<GaitFamily> closed = load_gait_family(kFamilies / "walk-2h-feedback.toml");
  ASSERT_TRUE(open.ok() && closed.ok()) << (closed.ok() ? "" : closed.error().message());
  std::vector<std::string> expected = open->genes;
  expected.insert(expected.end() - 1, std::begin(kGains), std::end(kGains));
  EXPECT_EQ(closed->genes, expected);
  std::vector<double> open_genes;
  for (std::size_t i = 0; i < open->genes.size(); ++i) open_genes.push_back(0.1 * static_cast<double>(i) - 2.0);
  open_genes.back() = 0.45;
  std::vector<double> closed_genes = open_genes;
  closed_genes.insert(closed_genes.end() - 1, {0.05, -0.02, 0.0, 0.08, 0.5, 0.25});
  const FourierGait a = *decode(*open, open_genes);
  const FourierGait b = *decode(*closed, closed_genes);
  EXPECT_EQ(a.period_s, b.period_s);
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(a.joints[j].joint, b.joints[j].joint);
    EXPECT_EQ(a.joints[j].offset_deg, b.joints[j].offset_deg);
    ASSERT_EQ(a.joints[j].harmonics.size(), b.joints[j].harmonics.size());
    for (std::size_t n = 0; n < a.joints[j].harmonics.size(); ++n) {
      EXPECT_EQ(a.joints[j].harmonics[n].amplitude_deg, b.joints[j].harmonics[n].amplitude_deg);
      EXPECT_EQ(a.joints[j].harmonics[n].phase_rad, b.joints[j].harmonics[n].phase_rad);
    }
  }
  // Both legs of each nonzero gain; the ankle roll gain is 0, so no term.
  const std::vector<GyroFeedback> terms = decode_feedback(*closed, closed_genes);
  ASSERT_EQ(terms.size(), 6u);
  EXPECT_EQ(terms[0].joint, nao::JointId::l_ankle_pitch);
  EXPECT_EQ(terms[1].joint, nao::JointId::r_ankle_pitch);
  EXPECT_EQ(terms[0].axis, GyroAxis::pitch);
  EXPECT_EQ(terms[0].gain_deg_per_deg_s, 0.05);
  EXPECT_EQ(terms[4].joint, nao::JointId::l_hip_roll);
  EXPECT_EQ(terms[4].axis, GyroAxis::roll);
  EXPECT_TRUE(decode_feedback(*open, open_genes).empty());
  const std::optional<PhaseReset> reset = decode_phase_reset(*closed, closed_genes);
  ASSERT_TRUE(reset);
  EXPECT_EQ(reset->gain, 0.5);
  EXPECT_EQ(reset->left_touchdown_periods, 0.25);
  EXPECT_EQ(reset->right_shift_periods, 0.5);
  closed_genes[closed_genes.size() - 3] = 0.0;  // K_phase_reset 0: off
  EXPECT_FALSE(decode_phase_reset(*closed, closed_genes));
  EXPECT_FALSE(decode_phase_reset(*open, open_genes));
}

TEST(AgentPhaseReset, ATouchDownMovesTheClockTowardsTheTemplatesPhase) {
  const PhaseReset reset{0.5, 0.25, 0.5};
  // T = 0.8 s; at gait time 2.56 s the phase is 0.2: the left touch-down belongs at 0.25.
  EXPECT_NEAR(phase_reset_shift_s(reset, nao::Side::left, 2.56, 0.8), 0.5 * 0.05 * 0.8, 1e-12);
  // The right one at 0.75: from 0.2 that is 0.55 ahead, the short way 0.45 back.
  EXPECT_NEAR(phase_reset_shift_s(reset, nao::Side::right, 2.56, 0.8), -0.5 * 0.45 * 0.8, 1e-12);
  // Wrapped the short way: from phase 0.9 the touch-down phase 0.25 is 0.35 ahead (not 0.65 back).
  EXPECT_NEAR(phase_reset_shift_s(reset, nao::Side::left, 0.72, 0.8), 0.5 * 0.35 * 0.8, 1e-12);
  EXPECT_NEAR(phase_reset_shift_s({1.0, 0.25, 0.5}, nao::Side::left, 0.4, 0.8), -0.25 * 0.8, 1e-12);
}

TEST(AgentGyroFeedback, ABadTermNamesFileLineAndKey) {
  const std::string head =
      "[family]\nname = \"x\"\nkind = \"periodic\"\n[genes]\nK = [-0.1, 0.1]\nT = [0.3, 1]\n[motion]\nperiod_s = \"T\"\n";
  auto error = [&](const std::string& term) {
    const Expected<GaitFamily> family = parse_gait_family(head + "[[gyro_feedback]]\n" + term, "f.toml");
    return family.ok() ? std::string("(no error)") : std::string(family.error().message());
  };
  EXPECT_EQ(error("joints = [\"lle5\"]\naxis = \"yaw\"\ngain_deg_per_deg_s = \"K\"\n"),
            "f.toml:11: gyro_feedback.axis: expected \"pitch\" (the gyro's x rate) or \"roll\" (its y rate)");
  EXPECT_EQ(error("joints = [\"lle5\"]\naxis = \"roll\"\ngain_deg_per_deg_s = \"G\"\n"),
            "f.toml:12: gyro_feedback.gain_deg_per_deg_s: 'G' is not a gene of [genes]");
  EXPECT_EQ(error("joints = [\"knee\"]\naxis = \"roll\"\ngain_deg_per_deg_s = 0.1\n").find("f.toml:10: gyro_feedback.joints: unknown joint"), 0u);
  EXPECT_EQ(error("joints = [\"lle5\"]\naxis = \"roll\"\ngain_deg_per_deg_s = 0.1\n"), "(no error)");
}

TEST(AgentGyroFeedback, RatesMoveTheTargetsByTheGain) {
  JointAngles targets{};
  targets[nao::index(nao::JointId::l_ankle_pitch)] = 10.0;
  const GyroFeedback terms[] = {{nao::JointId::l_ankle_pitch, GyroAxis::pitch, 0.1},
                                {nao::JointId::r_hip_roll, GyroAxis::roll, -0.5}};
  add_gyro_feedback(terms, Eigen::Vector3d(30.0, 4.0, 100.0), targets);
  EXPECT_DOUBLE_EQ(targets[nao::index(nao::JointId::l_ankle_pitch)], 13.0);
  EXPECT_DOUBLE_EQ(targets[nao::index(nao::JointId::r_hip_roll)], -2.0);
  EXPECT_EQ(targets[nao::index(nao::JointId::l_knee)], 0.0);
}

// walk-2h-best's genes in `family`, with `gains` (K_* = value) added when given.
GaitFile best_gait_in(const std::string& family, const std::vector<double>& gains) {
  return shipped_genes_in("walk-2h-best.toml", family, kGains, gains);
}

TEST(AgentGyroFeedback, AllGainsZeroCommandsTheOpenLoopGaitBitForBit) {
  const int cycles = 120;  // 20 of ramp, 100 of gait
  const std::vector<std::string> open = commanded_frames(best_gait_in("walk-2h.toml", {}), cycles);
  const std::vector<std::string> zero =
      commanded_frames(best_gait_in("walk-2h-feedback.toml", {0.0, 0.0, 0.0, 0.0, 0.0, 0.3}), cycles);
  ASSERT_EQ(open.size(), zero.size());
  for (int k = 0; k < cycles; ++k) EXPECT_EQ(open[k], zero[k]) << "cycle " << k;
  // A gain changes the gait's commands (and only the gait's).
  for (const std::vector<double>& gains : {std::vector<double>{0.05, 0.0, 0.0, 0.0, 0.0, 0.3},
                                           std::vector<double>{0.0, 0.0, 0.0, 0.0, 0.7, 0.3}}) {
    const std::vector<std::string> closed = commanded_frames(best_gait_in("walk-2h-feedback.toml", gains), cycles);
    int differing = 0;
    for (int k = 0; k < cycles; ++k) {
      if (k < 20) {
        EXPECT_EQ(open[k], closed[k]) << "cycle " << k;
      }
      differing += open[k] != closed[k] ? 1 : 0;
    }
    EXPECT_GT(differing, 90) << "gains " << fmt::format("{}", fmt::join(gains, " "));
  }
}

}  // namespace
}  // namespace gaitforge::agent
