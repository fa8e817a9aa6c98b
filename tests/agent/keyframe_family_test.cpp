#include <fstream>

#include <gtest/gtest.h>

#include "gaitforge/agent/gait_family.hpp"
#include "gaitforge/agent/gait_file.hpp"

namespace gaitforge::agent {
namespace {

using nao::JointId;

constexpr std::string_view kSquat = R"(
[family]
name = "squat"
kind = "keyframes"
[genes]
knee = [-120, -10]
roll = [0, 20]
fold_s = [0.2, 1.0]
[[keyframe]]
duration_s = "fold_s"
joints = { lle4 = "knee", rle4 = "knee", lle2 = "roll", rle2 = "-roll" }
[[keyframe]]
duration_s = 0.5
joints = { llj4 = -5.0 }
)";

double target_of(const Keyframe& keyframe, JointId joint) {
  for (const KeyframeTarget& target : keyframe.targets) {
    if (target.joint == joint) return target.angle_deg;
  }
  ADD_FAILURE() << "no target for joint " << nao::index(joint);
  return 0.0;
}

TEST(AgentKeyframeFamily, GenesFillTheKeyframesAndMinusNameIsTheGenesNegative) {
  const Expected<GaitFamily> family = parse_gait_family(kSquat, "squat.toml");
  ASSERT_TRUE(family.ok()) << family.error().message();
  EXPECT_EQ(family->kind, FamilyKind::keyframes);
  EXPECT_EQ(family->genes, (std::vector<std::string>{"knee", "roll", "fold_s"}));
  const std::vector<double> genes{-90.0, 7.5, 0.4};
  const Expected<KeyframeMotion> motion = decode_keyframes(*family, genes);
  ASSERT_TRUE(motion.ok()) << motion.error().message();
  ASSERT_EQ(motion->keyframes.size(), 2u);
  EXPECT_EQ(motion->keyframes[0].duration_s, 0.4);
  EXPECT_EQ(target_of(motion->keyframes[0], JointId::l_knee), -90.0);
  EXPECT_EQ(target_of(motion->keyframes[0], JointId::r_knee), -90.0);
  EXPECT_EQ(target_of(motion->keyframes[0], JointId::l_hip_roll), 7.5);
  EXPECT_EQ(target_of(motion->keyframes[0], JointId::r_hip_roll), -7.5);
  EXPECT_EQ(motion->keyframes[1].duration_s, 0.5);
  EXPECT_EQ(target_of(motion->keyframes[1], JointId::l_knee), -5.0);
  EXPECT_FALSE(decode(*family, genes).ok());  // no gait
  EXPECT_FALSE(decode_keyframes(*family, std::vector<double>{-90.0, 7.5}).ok());
  const Expected<KeyframeMotion> instant = decode_keyframes(*family, std::vector<double>{-90.0, 7.5, 0.0});
  ASSERT_FALSE(instant.ok());
  EXPECT_NE(instant.error().message().find("keyframe 1 lasts 0 s"), std::string::npos) << instant.error().message();
}

void expect_error(std::string_view text, std::string_view wanted) {
  const Expected<GaitFamily> family = parse_gait_family(text, "bad.toml");
  ASSERT_FALSE(family.ok()) << "accepted: " << text;
  EXPECT_NE(family.error().message().find(wanted), std::string::npos) << family.error().message();
}

TEST(AgentKeyframeFamily, BadKeyframesNameFileLineAndKey) {
  const std::string squat(kSquat);
  auto replaced = [&](std::string_view from, std::string_view to) {
    std::string text = squat;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  expect_error(replaced("kind = \"keyframes\"", "kind = \"spline\""), "bad.toml:4: family.kind: expected \"periodic\"");
  expect_error(replaced("duration_s = 0.5", "duration_s = 0"), "keyframe[2].duration_s: must be > 0 s");
  expect_error(replaced("llj4 = -5.0", "llj4 = 5.0"), "keyframe[2].joints.llj4: outside the joint's stops [-130, 1] deg");
  expect_error(replaced("\"-roll\"", "\"-pitch\""), "keyframe[1].joints.rle2: '-pitch' is not a gene of [genes]");
  expect_error(replaced("joints = { llj4 = -5.0 }", "joints = { xx9 = 1 }"), "keyframe[2].joints.xx9: unknown joint");
  expect_error(replaced("duration_s = 0.5", "duration_s = 0.5\nperiod_s = 1"), "keyframe[2].period_s: unknown key");
  expect_error(replaced("[[keyframe]]\nduration_s = 0.5\njoints = { llj4 = -5.0 }\n", "[motion]\nperiod_s = 1\n"), "motion: unknown key");
}

TEST(AgentKeyframeFamily, AParamsFileOfAKeyframeFamilyAndAFileOfPlainKeyframesHoldAMotion) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitforge-keyframe-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "squat.toml") << kSquat;
  std::ofstream(dir / "params.toml") << "family = \"squat.toml\"\n[genes]\nfold_s = 0.3\nroll = 2\nknee = -50\n";
  const Expected<GaitFile> params = load_gait_file(dir / "params.toml");
  ASSERT_TRUE(params.ok()) << params.error().message();
  ASSERT_TRUE(params->motion.has_value());
  EXPECT_TRUE(params->gait.joints.empty());
  EXPECT_EQ(params->motion->keyframes[0].duration_s, 0.3);
  EXPECT_EQ(target_of(params->motion->keyframes[0], JointId::r_hip_roll), -2.0);

  const Expected<GaitFile> plain = parse_gait_file("[[keyframe]]\nduration_s = 1.5\njoints = { lae1 = -90, rae1 = -90 }\n", "lie.toml");
  ASSERT_TRUE(plain.ok()) << plain.error().message();
  ASSERT_EQ(plain->motion->keyframes.size(), 1u);
  EXPECT_EQ(target_of(plain->motion->keyframes[0], JointId::r_shoulder_pitch), -90.0);
  const Expected<GaitFile> gene_named = parse_gait_file("[[keyframe]]\nduration_s = \"t\"\njoints = { lae1 = -90 }\n", "lie.toml");
  ASSERT_FALSE(gene_named.ok());
  EXPECT_NE(gene_named.error().message().find("lie.toml:2: keyframe[1].duration_s: expected a number"), std::string::npos)
      << gene_named.error().message();
  const Expected<GaitFile> both = parse_gait_file("[gait]\nperiod_s = 1\n[[keyframe]]\nduration_s = 1\njoints = { lae1 = 0 }\n", "x.toml");
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message().find("give exactly one of"), std::string::npos) << both.error().message();
}

}  // namespace
}  // namespace gaitforge::agent
