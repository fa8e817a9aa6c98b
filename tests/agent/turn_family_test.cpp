// The turning family: paper-19-sym plus each leg's own hip yaw-pitch, and the rule that makes a
// left turn's mirror image (a right turn) a gait of the same family.
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/agent/fourier_gait.hpp"
#include "gaitforge/agent/gait_family.hpp"

namespace gaitforge::agent {
namespace {

using nao::JointId;

const std::filesystem::path kFamilies = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "families";

double angle_at(const FourierGait& gait, JointId joint, double time_s) {
  const JointOscillator* oscillator = find_oscillator(gait, joint);
  return oscillator == nullptr ? 0.0 : angle_deg(*oscillator, gait.period_s, time_s);
}

// Genes of turn-25 in file order, yaw genes last before T; arbitrary but within the bounds.
std::vector<double> sample_genes() {
  return {20, 4, 10, 25, 15, 5, -3.0, 2.9, -0.7, -1.3, 1.2, -1.0, -50, 8, 50, -30, 12, -6,
          -7, 6, 0.4, -2, 1.5, -2.8, 0.5};
}

TEST(AgentTurnFamily, IsTheSymmetricPaperFamilyPlusBothHipYawPitchesOnTheirOwn) {
  const Expected<GaitFamily> symmetric = load_gait_family(kFamilies / "paper-19-sym.toml");
  const Expected<GaitFamily> turn = load_gait_family(kFamilies / "turn-25.toml");
  ASSERT_TRUE(symmetric.ok() && turn.ok()) << (turn.ok() ? "" : turn.error().message());
  ASSERT_EQ(turn->genes.size(), 25u);
  std::vector<double> genes = sample_genes();
  std::vector<double> paper(genes.begin(), genes.begin() + 18);
  paper.push_back(genes.back());
  const FourierGait a = *decode(*symmetric, paper);
  const FourierGait b = *decode(*turn, genes);
  for (double t = 0.0; t < 1.0; t += 0.05) {
    for (const nao::JointSpec& spec : nao::all_joints()) {
      if (spec.id == JointId::l_hip_yaw_pitch || spec.id == JointId::r_hip_yaw_pitch) continue;
      EXPECT_EQ(angle_at(a, spec.id, t), angle_at(b, spec.id, t)) << spec.effector << " at " << t;
    }
    const double w = 2.0 * std::numbers::pi / 0.5;
    EXPECT_NEAR(angle_at(b, JointId::l_hip_yaw_pitch, t), -7 + 6 * std::sin(w * t + 0.4), 1e-12);
    EXPECT_NEAR(angle_at(b, JointId::r_hip_yaw_pitch, t), -2 + 1.5 * std::sin(w * t - 2.8), 1e-12);
  }
}

TEST(AgentTurnFamily, SwappingTheYawGenesAndAddingPiIsTheMirrorImageHalfAPeriodLater) {
  const Expected<GaitFamily> turn = load_gait_family(kFamilies / "turn-25.toml");
  ASSERT_TRUE(turn.ok()) << turn.error().message();
  const std::vector<double> genes = sample_genes();
  std::vector<double> mirrored = genes;
  for (int i = 0; i < 3; ++i) std::swap(mirrored[18 + i], mirrored[21 + i]);
  mirrored[20] += std::numbers::pi;
  mirrored[23] += std::numbers::pi;
  const FourierGait g = *decode(*turn, genes);
  const FourierGait m = *decode(*turn, mirrored);
  // The reflection in the sagittal plane swaps the legs and arms; roll joints change sign, pitch
  // and hip yaw-pitch joints (whose axes are mirrored) keep it (NAO_MODEL.md).
  const std::array<std::pair<JointId, JointId>, 8> pairs{{{JointId::l_shoulder_pitch, JointId::r_shoulder_pitch},
                                                          {JointId::l_hip_yaw_pitch, JointId::r_hip_yaw_pitch},
                                                          {JointId::l_hip_roll, JointId::r_hip_roll},
                                                          {JointId::l_hip_pitch, JointId::r_hip_pitch},
                                                          {JointId::l_knee, JointId::r_knee},
                                                          {JointId::l_ankle_pitch, JointId::r_ankle_pitch},
                                                          {JointId::l_ankle_roll, JointId::r_ankle_roll},
                                                          {JointId::l_shoulder_roll, JointId::r_shoulder_roll}}};
  const double half_s = 0.5 * g.period_s;
  for (double t = 0.0; t < 1.0; t += 0.05) {
    for (const auto& [left, right] : pairs) {
      const double sign = left == JointId::l_hip_roll || left == JointId::l_ankle_roll || left == JointId::l_shoulder_roll ? -1.0 : 1.0;
      EXPECT_NEAR(angle_at(m, left, t), sign * angle_at(g, right, t + half_s), 1e-9) << "left joint " << static_cast<int>(left);
      EXPECT_NEAR(angle_at(m, right, t), sign * angle_at(g, left, t + half_s), 1e-9) << "right joint " << static_cast<int>(right);
    }
  }
}

}  // namespace
}  // namespace gaitforge::agent
