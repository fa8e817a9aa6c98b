// Get-up trials: the posture definitions, the perturbed lay-down, the sequence's timing, the
// fitness and its file keys, and [fitness] kind = "getup" in a params file.
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/getup_sequence.hpp"

namespace gaitforge::agent {
namespace {

using nao::JointId;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The torso pitched forward by `pitch_deg` (90: lying on the front) about its right axis.
Eigen::Matrix3d pitched_forward(double pitch_deg) {
  return Eigen::AngleAxisd(-pitch_deg * kRadPerDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

RobotPose pose_at(double height_m, double pitch_deg, double x_m = 0.0) {
  RobotPose pose;
  pose.torso_m = Eigen::Vector3d(x_m, 0.0, height_m);
  pose.torso_rotation = pitched_forward(pitch_deg);
  return pose;
}

TEST(AgentPosture, UprightIsWithinThirtyDegreesAndAboveThirtyCentimetres) {
  EXPECT_TRUE(is_upright(pitched_forward(0.0), 0.379));
  EXPECT_TRUE(is_upright(pitched_forward(29.0), 0.31));
  EXPECT_FALSE(is_upright(pitched_forward(31.0), 0.379));
  EXPECT_FALSE(is_upright(pitched_forward(0.0), 0.29));  // a deep crouch or kneeling
  EXPECT_EQ(lying_side(pitched_forward(85.0)), LyingSide::front);
  EXPECT_EQ(lying_side(pitched_forward(-89.0)), LyingSide::back);
  EXPECT_EQ(lying_side(pitched_forward(10.0)), LyingSide::not_lying);
  const Eigen::Matrix3d on_the_side = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_EQ(lying_side(on_the_side), LyingSide::side);
  EXPECT_DOUBLE_EQ(uprightness(pitched_forward(0.0), 0.379), 1.0);
  EXPECT_NEAR(uprightness(pitched_forward(60.0), 0.379 / 2), 0.25, 1e-12);
  EXPECT_EQ(uprightness(pitched_forward(120.0), 0.1), 0.0);
}

TEST(AgentGetup, APerturbedLayDownIsTheSameForTheSameSeedAndStaysWithinItsBoundAndTheStops) {
  const KeyframeMotion motion{{{0.4, {{JointId::l_hip_pitch, 60.0}, {JointId::l_knee, 0.0}}}, {0.8, {{JointId::l_ankle_pitch, 0.0}}}}};
  const KeyframeMotion a = perturbed(motion, 10.0, 7);
  const KeyframeMotion b = perturbed(motion, 10.0, 7);
  const KeyframeMotion c = perturbed(motion, 10.0, 8);
  double differs = 0.0;
  for (std::size_t k = 0; k < motion.keyframes.size(); ++k) {
    for (std::size_t j = 0; j < motion.keyframes[k].targets.size(); ++j) {
      const double given = motion.keyframes[k].targets[j].angle_deg;
      const double moved = a.keyframes[k].targets[j].angle_deg;
      EXPECT_EQ(moved, b.keyframes[k].targets[j].angle_deg);
      EXPECT_LE(std::abs(moved - given), 10.0);
      EXPECT_LE(moved, nao::joint(a.keyframes[k].targets[j].joint).high_deg);
      differs += std::abs(moved - c.keyframes[k].targets[j].angle_deg);
    }
  }
  EXPECT_GT(differs, 0.0);
  EXPECT_EQ(perturbed(motion, 0.0, 7).keyframes[0].targets[0].angle_deg, 60.0);
}

// Drives a sequence with a scripted robot: standing while it lies down, lying while it settles,
// then `getting_up(t)` seconds after the get-up began.
template <class Script>
GetupOutcome run(GetupSequence& sequence, Script getting_up, double until_s = 30.0) {
  const JointAngles pose{};
  sequence.start(0.0, pose);
  double getup_began_s = -1.0;
  for (double t = 0.0; t < until_s && !sequence.done(); t += 0.02) {
    RobotPose truth = pose_at(0.379, 0.0);
    if (sequence.stage() == GetupStage::settle) truth = pose_at(0.08, 85.0);
    if (sequence.stage() == GetupStage::getup) {
      if (getup_began_s < 0.0) getup_began_s = t;
      truth = getting_up(t - getup_began_s);
    }
    sequence.update(t, pose, truth);
  }
  return sequence.result();
}

const KeyframeMotion kLayDown{{{0.4, {{JointId::l_hip_pitch, 60.0}}}}};
const KeyframeMotion kGetup{{{1.0, {{JointId::l_hip_pitch, 0.0}}}}};

TEST(AgentGetup, TheTimeRunsFromTheGetupsStartToUprightFollowedByTwoStillSeconds) {
  GetupSequence sequence(kLayDown, kGetup, 10.0, 0);
  const GetupOutcome result = run(sequence, [](double t) { return t < 1.5 ? pose_at(0.1, 85.0) : pose_at(0.36, 5.0); });
  EXPECT_TRUE(result.got_up);
  EXPECT_NEAR(result.getup_time_s, 1.5, 0.021);
  EXPECT_EQ(result.lying, LyingSide::front);
  EXPECT_TRUE(result.lay_still);
  EXPECT_NEAR(result.getup_started_s, 0.4 + kLyingStillWindowS, 0.041);  // lay-down, then 0.5 s still
  EXPECT_NEAR(result.uprightness_end, 0.36 / kStandingHeightM * std::cos(5.0 * kRadPerDeg), 1e-9);
  EXPECT_DOUBLE_EQ(getup_fitness(result, 15.0), result.getup_time_s);
}

TEST(AgentGetup, StandingThatDriftsOrFallsAgainRestartsTheTwoSeconds) {
  GetupSequence sequence(kLayDown, kGetup, 10.0, 0);
  // Up at 1 s, drifting 4 cm/s (past 5 cm after 1.25 s: a restart), still from 3 s; down again at 4 s, up at 5 s.
  const GetupOutcome result = run(sequence, [](double t) {
    if (t < 1.0 || (t >= 4.0 && t < 5.0)) return pose_at(0.1, 85.0);
    return pose_at(0.36, 0.0, t < 3.0 ? 0.04 * (t - 1.0) : 0.08);
  });
  EXPECT_TRUE(result.got_up);
  EXPECT_NEAR(result.getup_time_s, 5.0, 0.041);
}

TEST(AgentGetup, ARobotThatStaysDownScoresTheLimitPlusItsDistanceFromUpright) {
  GetupSequence sequence(kLayDown, kGetup, 3.0, 0);
  const GetupOutcome result = run(sequence, [](double t) { return t < 1.0 ? pose_at(0.2, 40.0) : pose_at(0.08, 85.0); });
  EXPECT_FALSE(result.got_up);
  EXPECT_EQ(result.getup_time_s, -1.0);
  const double best = 0.2 / kStandingHeightM * std::cos(40.0 * kRadPerDeg);
  EXPECT_NEAR(result.uprightness_max, best, 1e-9);
  EXPECT_DOUBLE_EQ(getup_fitness(result, 10.0), 3.0 + 10.0 * (1.0 - 0.5 * (result.uprightness_max + result.uprightness_end)));
  EXPECT_GT(getup_fitness(result, 10.0), 3.0);  // any success beats it
}

TEST(AgentGetup, ARobotStillRockingStartsTheGetupAtTheSettleTimeout) {
  GetupSequence sequence(kLayDown, kGetup, 1.0, 0);
  const JointAngles pose{};
  sequence.start(0.0, pose);
  double t = 0.0;
  for (; sequence.stage() != GetupStage::getup && t < 10.0; t += 0.02) {
    sequence.update(t, pose, pose_at(0.08, 85.0 + 5.0 * std::sin(10.0 * t)));
  }
  EXPECT_FALSE(sequence.result().lay_still);
  EXPECT_NEAR(sequence.result().getup_started_s, 0.4 + kSettleTimeoutS, 0.041);
}

TEST(AgentGetup, TheFitnessFileGainsTheGetupKeys) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "gaitforge-getup-fitness.toml";
  TrialOutcome outcome;
  outcome.getup = GetupOutcome{true, 2.5, 8.0, LyingSide::back, true, 1.74, 1.0, 0.99};
  outcome.fitness = getup_fitness(*outcome.getup, 15.0);
  ASSERT_TRUE(write_fitness_file(path, outcome).ok());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  for (const char* line : {"\nfitness = 2.5\n", "\ngot_up = true\n", "\ngetup_time_s = 2.5\n", "\ngetup_limit_s = 8\n",
                           "\nlying_side = \"back\"\n", "\nlay_still = true\n", "\ngetup_started_at_s = 1.74\n",
                           "\nuprightness_max = 1\n", "\nuprightness_end = 0.98999999999999999\n"}) {
    EXPECT_NE(s.find(line), std::string::npos) << line << " in\n" << s;
  }
  std::filesystem::remove(path);
}

TEST(AgentGetup, AGetupParamsFileNamesItsLayDownMotionRelativeToItself) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitforge-getup-test";
  std::filesystem::create_directories(dir / "motions");
  std::ofstream(dir / "motions" / "lie.toml") << "[[keyframe]]\nduration_s = 0.5\njoints = { lle3 = 60 }\n";
  const std::string motion = "[[keyframe]]\nduration_s = 1\njoints = { lle3 = 0 }\n";
  std::ofstream(dir / "getup.toml") << motion << "[fitness]\nkind = \"getup\"\nlay_down = \"motions/lie.toml\"\nlay_down_perturb_deg = 4\n";
  const Expected<GaitFile> file = load_gait_file(dir / "getup.toml");
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->fitness.kind, FitnessKind::getup);
  ASSERT_TRUE(file->fitness.lay_down.has_value());
  EXPECT_EQ(file->fitness.lay_down->keyframes[0].targets[0].angle_deg, 60.0);
  EXPECT_EQ(file->fitness.lay_down_perturb_deg, 4.0);

  auto error_of = [&](const std::string& text) -> std::string {
    const Expected<GaitFile> bad = parse_gait_file(text, "bad.toml", dir);
    return bad.ok() ? std::string("accepted") : std::string(bad.error().message());
  };
  EXPECT_EQ(error_of(motion + "[fitness]\nkind = \"getup\"\n"), "bad.toml:4: fitness.lay_down: kind = \"getup\" needs the lay-down motion's file");
  EXPECT_NE(error_of(motion + "[fitness]\nkind = \"getup\"\nlay_down = \"motions/none.toml\"\n").find("bad.toml:6: fitness.lay_down: "),
            std::string::npos);
  EXPECT_EQ(error_of(motion + "[fitness]\nlay_down = \"motions/lie.toml\"\n"), "bad.toml:5: fitness.lay_down: applies to kind = \"getup\" only");
  EXPECT_EQ(error_of(motion + "[fitness]\nkind = \"getup\"\nlay_down = \"motions/lie.toml\"\nturn_direction = \"left\"\n"),
            "bad.toml:7: fitness.turn_direction: applies to kind = \"turn\" only");
  EXPECT_EQ(error_of("[gait]\nperiod_s = 1\n[fitness]\nkind = \"getup\"\nlay_down = \"motions/lie.toml\"\n"),
            "bad.toml:3: fitness.kind: kind = \"getup\" plays a finite motion: the file needs a keyframe family's [genes] or "
            "[[keyframe]] tables");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gaitforge::agent
