#include "gaitforge/agent/gait_file.hpp"

#include <gtest/gtest.h>

#include "gaitforge/agent/gait_family.hpp"

namespace gaitforge::agent {
namespace {

const std::filesystem::path kGaits = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "gaits";

TEST(AgentGaitFile, Table1Loads) {
  const Expected<GaitFile> file = load_gait_file(kGaits / "paper-table1.toml");
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_DOUBLE_EQ(file->gait.period_s, 0.3711);
  ASSERT_EQ(file->gait.joints.size(), 12u);
  const JointOscillator& shoulder = *find_oscillator(file->gait, nao::JointId::l_shoulder_pitch);
  EXPECT_DOUBLE_EQ(shoulder.offset_deg, -88.4624);
  EXPECT_DOUBLE_EQ(shoulder.harmonics[0].amplitude_deg, 57.1842);
  EXPECT_DOUBLE_EQ(shoulder.harmonics[0].phase_rad, 2.9594);
  const JointOscillator& ankle_roll = *find_oscillator(file->gait, nao::JointId::r_ankle_roll);
  EXPECT_DOUBLE_EQ(ankle_roll.offset_deg, -2.9360);
  EXPECT_DOUBLE_EQ(ankle_roll.harmonics[0].amplitude_deg, 3.7947);
  EXPECT_DOUBLE_EQ(ankle_roll.harmonics[0].phase_rad, -1.2067);
  const JointOscillator& knee = *find_oscillator(file->gait, nao::JointId::r_knee);
  EXPECT_DOUBLE_EQ(knee.harmonics[0].phase_rad, -1.8292 + 3.14159265358979323846);
  EXPECT_DOUBLE_EQ(file->trial.length_s, 10.0);
  EXPECT_DOUBLE_EQ(file->trial.start_x_m, -13.0);
  EXPECT_DOUBLE_EQ(file->trial.ball_x_m, 2.0);
  EXPECT_EQ(file->trial.seed, 1u);
}

TEST(AgentGaitFile, EveryShippedGaitLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kGaits)) {
    if (entry.path().extension() != ".toml") continue;
    const Expected<GaitFile> file = load_gait_file(entry.path());
    EXPECT_TRUE(file.ok()) << file.error().message();
    ++count;
  }
  EXPECT_GE(count, 2);
}

TEST(AgentGaitFile, GeneralFormReadsJointsByEitherName) {
  const Expected<GaitFile> file = parse_gait_file(R"(
[gait]
period_s = 2
[gait.joints.lle3]
offset_deg = 20
amplitude_deg = [10, 2.5]
phase_rad = [0, 1]
[gait.joints.rlj4]
offset_deg = -40
[control]
gain_per_cycle = 0.3
)", "inline.toml");
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->gait.period_s, 2.0);
  const JointOscillator& hip = *find_oscillator(file->gait, nao::JointId::l_hip_pitch);
  ASSERT_EQ(hip.harmonics.size(), 2u);
  EXPECT_EQ(hip.harmonics[1].amplitude_deg, 2.5);
  EXPECT_EQ(find_oscillator(file->gait, nao::JointId::r_knee)->offset_deg, -40.0);
  EXPECT_EQ(file->control.gain_per_cycle, 0.3);
  EXPECT_EQ(file->trial.length_s, TrialSettings{}.length_s);  // defaults when [trial] is absent
}

std::string error_of(std::string_view text) {
  const Expected<GaitFile> file = parse_gait_file(text, "bad.toml");
  return file.ok() ? std::string("(no error)") : std::string(file.error().message());
}

constexpr std::string_view kGenes = R"([genes]
A1 = 1
A2 = 1
A3 = 1
A4 = 1
A5 = 1
A6 = 1
phi1 = 0
phi2 = 0
phi3 = 0
phi4 = 0
phi5 = 0
phi6 = 0
C1 = 0
C2 = 0
C3 = 0
C4 = 0
C5 = 0
C6 = 0
T = 0.5
)";

TEST(AgentGaitFile, BadFilesNameFileLineAndKey) {
  EXPECT_EQ(error_of(std::string(kGenes) + "[trial]\nlength_s = \"ten\"\n"), "bad.toml:22: trial.length_s: expected a number");
  EXPECT_EQ(error_of(std::string(kGenes) + "[trial]\nstart = [1, 2]\n"), "bad.toml:22: trial.start: expected 3 numbers, found 2");
  EXPECT_EQ(error_of(std::string(kGenes) + "[trial]\nlenght_s = 3\n"), "bad.toml:22: trial.lenght_s: unknown key");
  EXPECT_EQ(error_of(std::string(kGenes) + "[trial]\nramp_s = -1\n"), "bad.toml:22: trial.ramp_s: must be >= 0 s");
  EXPECT_EQ(error_of(std::string(kGenes) + "[trial]\nsettle_s = -0.5\n"), "bad.toml:22: trial.settle_s: must be >= 0 s");
  std::string missing(kGenes);
  missing.replace(missing.find("A4 = 1\n"), 7, "");
  EXPECT_EQ(error_of(missing), "bad.toml:1: genes.A4: missing gene");
  std::string unknown(kGenes);
  unknown += "A7 = 3\n";
  EXPECT_EQ(error_of(unknown), "bad.toml:21: genes.A7: unknown gene (family paper-19 has A1, A2, A3, A4, A5, A6, phi1, phi2, phi3, phi4, phi5, "
            "phi6, C1, C2, C3, C4, C5, C6, T)");
  std::string zero_period(kGenes);
  zero_period.replace(zero_period.find("T = 0.5"), 7, "T = 0.0");
  EXPECT_EQ(error_of(zero_period), "bad.toml:20: genes.T: the period must be > 0 s");
  EXPECT_EQ(error_of("[gait]\nperiod_s = 1\n[gait.joints.lle9]\noffset_deg = 1\n"),
            "bad.toml:3: gait.joints.lle9: unknown joint (use an effector name such as lle3 or a perceptor name such as llj3)");
  EXPECT_EQ(error_of("[gait]\nperiod_s = 1\n[gait.joints.lle3]\namplitude_deg = [1, 2]\nphase_rad = [0]\n"),
            "bad.toml:5: gait.joints.lle3.phase_rad: expected 2 numbers, found 1");
  EXPECT_EQ(error_of("[trial]\nlength_s = 3\n"),
            "bad.toml: genes/gait/keyframe: give exactly one of [genes] (the paper's 19-parameter walk, or the genes of "
            "`family`), [gait] (a general gait) or [[keyframe]] tables (a general finite motion)");
  EXPECT_EQ(error_of("[gait]\nperiod_s = 1\n[control]\ngain_per_cycle = 2\n"), "bad.toml:4: control.gain_per_cycle: must lie in (0, 1]");
  EXPECT_EQ(error_of("[gait\nperiod_s = 1\n").rfind("bad.toml:1: ", 0), 0u);
}

TEST(AgentGaitFile, MissingFileIsAnError) {
  const Expected<GaitFile> file = load_gait_file("/nonexistent/gait.toml");
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message(), "/nonexistent/gait.toml: cannot open the gait file");
}

}  // namespace
}  // namespace gaitforge::agent
