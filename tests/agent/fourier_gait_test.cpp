#include "gaitforge/agent/fourier_gait.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitforge/agent/gait_family.hpp"
#include "gaitforge/nao/paper_walk.hpp"

namespace gaitforge::agent {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(AgentFourierGait, MatchesHandComputedValues) {
  // f(t) = 10 + 20 sin(2 pi t / 2 + 0) + 5 sin(2 pi 2 t / 2 + pi/2)
  const JointOscillator oscillator{nao::JointId::l_knee, 10.0, {{20.0, 0.0}, {5.0, kPi / 2}}};
  EXPECT_NEAR(angle_deg(oscillator, 2.0, 0.0), 15.0, 1e-12);   // 10 + 0 + 5
  EXPECT_NEAR(angle_deg(oscillator, 2.0, 0.5), 30.0 - 5.0, 1e-12);  // sin(pi/2)=1, sin(pi+pi/2)=-1
  EXPECT_NEAR(angle_deg(oscillator, 2.0, 1.0), 10.0 + 5.0, 1e-12);  // sin(pi)=0, sin(2pi+pi/2)=1
  // f'(t) = 20 pi cos(pi t) + 10 pi cos(2 pi t + pi/2)
  EXPECT_NEAR(velocity_deg_s(oscillator, 2.0, 0.0), 20.0 * kPi, 1e-9);
  EXPECT_NEAR(velocity_deg_s(oscillator, 2.0, 0.25), 20.0 * kPi * std::cos(kPi / 4) - 10.0 * kPi, 1e-9);
}

TEST(AgentFourierGait, NoHarmonicsIsTheOffset) {
  const JointOscillator hold{nao::JointId::l_shoulder_pitch, -90.0, {}};
  EXPECT_EQ(angle_deg(hold, 0.37, 1.234), -90.0);
  EXPECT_EQ(velocity_deg_s(hold, 0.37, 1.234), 0.0);
}

TEST(AgentFourierGait, VelocityIsTheDerivative) {
  const JointOscillator oscillator{nao::JointId::l_hip_pitch, 3.0, {{7.0, 0.3}, {2.0, -1.0}, {1.0, 2.0}}};
  for (double t = 0.0; t < 1.0; t += 0.0731) {
    const double h = 1e-6;
    const double numeric = (angle_deg(oscillator, 0.8, t + h) - angle_deg(oscillator, 0.8, t - h)) / (2 * h);
    EXPECT_NEAR(velocity_deg_s(oscillator, 0.8, t), numeric, 1e-5);
  }
}

// The paper's 19 genes in its family's order: A1..A6, phi1..phi6, C1..C6, T.
struct PaperGenes {
  std::vector<double> values = std::vector<double>(nao::kPaperGeneCount, 0.0);
  double amplitude_deg(int i) const { return values[i]; }
  double phase_rad(int i) const { return values[nao::kPaperJointCount + i]; }
  double offset_deg(int i) const { return values[2 * nao::kPaperJointCount + i]; }
};

PaperGenes some_genes() {
  PaperGenes genes;
  for (int i = 0; i < nao::kPaperJointCount; ++i) {
    genes.values[i] = 10.0 + i;
    genes.values[nao::kPaperJointCount + i] = 0.1 * (i + 1);
    genes.values[2 * nao::kPaperJointCount + i] = -5.0 * i;
  }
  genes.values.back() = 0.5;
  return genes;
}

FourierGait paper_walk(const PaperGenes& genes) { return *decode(paper_family(), genes.values); }

TEST(AgentPaperWalk, TheFamilyNamesTheNineteenGenesInTheirOrder) {
  const GaitFamily& family = paper_family();
  ASSERT_EQ(family.genes.size(), static_cast<std::size_t>(nao::kPaperGeneCount));
  EXPECT_EQ(family.genes.front(), "A1");
  EXPECT_EQ(family.genes[6], "phi1");
  EXPECT_EQ(family.genes[17], "C6");
  EXPECT_EQ(family.genes.back(), "T");
  EXPECT_FALSE(decode(family, std::vector<double>(18, 0.0)).ok());
  std::vector<double> no_period(19, 0.0);
  EXPECT_FALSE(decode(family, no_period).ok());
}

TEST(AgentPaperWalk, MapsNineteenGenesOntoTwelveJoints) {
  const PaperGenes genes = some_genes();
  const FourierGait gait = paper_walk(genes);
  EXPECT_EQ(gait.period_s, 0.5);
  ASSERT_EQ(gait.joints.size(), 12u);
  for (int i = 0; i < nao::kPaperJointCount; ++i) {
    const nao::PaperJoint& paper = nao::kPaperJoints[i];
    const JointOscillator* left = find_oscillator(gait, paper.left);
    const JointOscillator* right = find_oscillator(gait, paper.right);
    ASSERT_NE(left, nullptr) << paper.paper_name;
    ASSERT_NE(right, nullptr) << paper.paper_name;
    ASSERT_EQ(left->harmonics.size(), 1u);
    EXPECT_EQ(left->offset_deg, genes.offset_deg(i));
    EXPECT_EQ(left->harmonics[0].amplitude_deg, genes.amplitude_deg(i));
    EXPECT_EQ(left->harmonics[0].phase_rad, genes.phase_rad(i));
    EXPECT_EQ(right->offset_deg, genes.offset_deg(i));
  }
  // Gene index 1 = shoulder pitch, 2 hip roll, 3 hip pitch, 4 knee, 5 ankle pitch, 6 ankle roll.
  EXPECT_EQ(find_oscillator(gait, nao::JointId::l_shoulder_pitch)->offset_deg, genes.offset_deg(0));
  EXPECT_EQ(find_oscillator(gait, nao::JointId::r_hip_roll)->offset_deg, genes.offset_deg(1));
  EXPECT_EQ(find_oscillator(gait, nao::JointId::r_knee)->offset_deg, genes.offset_deg(3));
  EXPECT_EQ(find_oscillator(gait, nao::JointId::l_ankle_roll)->offset_deg, genes.offset_deg(5));
  EXPECT_EQ(find_oscillator(gait, nao::JointId::l_hip_yaw_pitch), nullptr);
}

TEST(AgentPaperWalk, RollJointsCopyPitchJointsRunHalfAPeriodLate) {
  const PaperGenes genes = some_genes();
  const FourierGait gait = paper_walk(genes);
  const double half = gait.period_s / 2;
  for (const nao::PaperJoint& paper : nao::kPaperJoints) {
    const JointOscillator& left = *find_oscillator(gait, paper.left);
    const JointOscillator& right = *find_oscillator(gait, paper.right);
    for (double t = 0.0; t < 2.0; t += 0.037) {
      const double r = angle_deg(right, gait.period_s, t);
      if (paper.right_adds_pi) {
        EXPECT_NEAR(r, angle_deg(left, gait.period_s, t + half), 1e-9) << paper.paper_name;
        // Mirror about the offset: C + A sin(x + pi) = 2C - (C + A sin x).
        EXPECT_NEAR(r, 2 * left.offset_deg - angle_deg(left, gait.period_s, t), 1e-9) << paper.paper_name;
      } else {
        EXPECT_NEAR(r, angle_deg(left, gait.period_s, t), 1e-12) << paper.paper_name;
      }
    }
  }
  EXPECT_TRUE(nao::kPaperJoints[0].right_adds_pi);   // shoulder pitch
  EXPECT_FALSE(nao::kPaperJoints[1].right_adds_pi);  // hip roll
  EXPECT_FALSE(nao::kPaperJoints[5].right_adds_pi);  // ankle roll
}

TEST(AgentPaperWalk, EveryJointRepeatsWithThePeriod) {
  const FourierGait gait = paper_walk(some_genes());
  for (const JointOscillator& oscillator : gait.joints) {
    for (double t = 0.0; t < 1.0; t += 0.05) {
      EXPECT_NEAR(angle_deg(oscillator, gait.period_s, t), angle_deg(oscillator, gait.period_s, t + gait.period_s), 1e-9);
    }
    // ... and with no shorter period: half a period later the value has moved.
    EXPECT_GT(std::abs(angle_deg(oscillator, gait.period_s, 0.0) - angle_deg(oscillator, gait.period_s, gait.period_s / 2)), 1.0);
  }
}

}  // namespace
}  // namespace gaitforge::agent
