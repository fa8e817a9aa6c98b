#include "gaitforge/agent/gait_family.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "gaitforge/agent/gait_file.hpp"

namespace gaitforge::agent {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs";
const std::filesystem::path kFamilies = kConfigs / "families";

std::vector<double> random_genes(std::size_t count, std::uint32_t seed) {
  std::mt19937 engine(seed);
  std::vector<double> genes;
  for (std::size_t i = 0; i < count; ++i) genes.push_back(std::ldexp(static_cast<double>(engine()), -32) * 60.0 - 30.0);
  genes.back() = 0.25 + std::ldexp(static_cast<double>(engine()), -32);  // the period, last in every family
  return genes;
}

// A keyframe family's limits are its genes' bounds: every target a gene gives (negated for
// "-name") lies inside the stops of the joint it drives, and every duration is > 0.
void expect_gene_bounds_inside_the_stops(const GaitFamily& family, const toml::table& genes) {
  auto bounds = [&](std::size_t gene) {
    const toml::array& pair = *genes[family.genes[gene]].as_array();
    return std::pair{*pair[0].value<double>(), *pair[1].value<double>()};
  };
  for (const FamilyKeyframe& keyframe : family.keyframes) {
    if (keyframe.duration_s.gene != FamilyValue::kConstant) {
      EXPECT_GT(bounds(keyframe.duration_s.gene).first, 0.0);
    }
    for (const auto& [joint, value] : keyframe.targets_deg) {
      if (value.gene == FamilyValue::kConstant) continue;
      const auto [low, high] = bounds(value.gene);
      const nao::JointSpec& spec = nao::joint(joint);
      EXPECT_GE(value.negated ? -high : low, spec.low_deg) << family.genes[value.gene] << " on " << spec.effector;
      EXPECT_LE(value.negated ? -low : high, spec.high_deg) << family.genes[value.gene] << " on " << spec.effector;
    }
  }
}

TEST(AgentGaitFamily, ThePaperFamilyFileIsTheBuiltInFamily) {
  const Expected<GaitFamily> file = load_gait_family(kFamilies / "paper-19.toml");
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->genes, paper_family().genes);
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const std::vector<double> genes = random_genes(file->genes.size(), seed);
    const FourierGait from_file = *decode(*file, genes);
    const FourierGait built_in = *decode(paper_family(), genes);
    ASSERT_EQ(from_file.period_s, built_in.period_s);
    ASSERT_EQ(from_file.joints.size(), 12u);
    for (const JointOscillator& joint : built_in.joints) {
      const JointOscillator* same = find_oscillator(from_file, joint.joint);
      ASSERT_NE(same, nullptr);
      for (double t = 0.0; t < 1.0; t += 0.07) {
        EXPECT_EQ(angle_deg(*same, from_file.period_s, t), angle_deg(joint, built_in.period_s, t));  // bit for bit
      }
    }
  }
}

TEST(AgentGaitFamily, EveryShippedFamilyLoadsAndItsLimitsMatchTheDatasheet) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kFamilies)) {
    SCOPED_TRACE(entry.path().string());
    const Expected<GaitFamily> family = load_gait_family(entry.path());
    ASSERT_TRUE(family.ok()) << family.error().message();
    ++count;
    const toml::table root = toml::parse_file(entry.path().string());
    if (family->kind == FamilyKind::keyframes) {
      expect_gene_bounds_inside_the_stops(*family, *root["genes"].as_table());
      continue;
    }
    // Every joint the family moves has a speed and a range limit that name it.
    std::set<std::string> speed_joints;
    std::set<std::string> range_joints;
    for (const toml::node& node : *root["speed"].as_array()) {
      const toml::table& limit = *node.as_table();
      for (const toml::node& name : *limit["joints"].as_array()) {
        const std::optional<nao::JointId> id = nao::joint_by_effector(*name.value<std::string>());
        ASSERT_TRUE(id.has_value());
        speed_joints.insert(*name.value<std::string>());
        const double datasheet_deg_s = nao::max_speed_rad_s(*id, 0) * 180.0 / std::numbers::pi;
        EXPECT_LE(*limit["max_deg_s"].value<double>(), datasheet_deg_s);
        EXPECT_GT(*limit["max_deg_s"].value<double>(), datasheet_deg_s - 0.02);
      }
    }
    for (const toml::node& node : *root["range"].as_array()) {
      const toml::table& limit = *node.as_table();
      for (const toml::node& name : *limit["joints"].as_array()) {
        const nao::JointId id = *nao::joint_by_effector(*name.value<std::string>());
        range_joints.insert(*name.value<std::string>());
        // A mirror that negates sees the right joint's stops negated.
        bool negated = false;
        for (const MirrorRule& rule : family->mirrors) negated = negated || (rule.joint == id && rule.negate_offset);
        const nao::JointSpec& spec = nao::joint(id);
        const double low = negated ? -spec.high_deg : spec.low_deg;
        const double high = negated ? -spec.low_deg : spec.high_deg;
        EXPECT_GE(*limit["low_deg"].value<double>(), low) << spec.effector;
        EXPECT_LE(*limit["high_deg"].value<double>(), high) << spec.effector;
      }
    }
    const FourierGait gait = *decode(*family, random_genes(family->genes.size(), 3));
    for (const JointOscillator& joint : gait.joints) {
      EXPECT_TRUE(speed_joints.contains(std::string(nao::joint(joint.joint).effector))) << nao::joint(joint.joint).effector;
      EXPECT_TRUE(range_joints.contains(std::string(nao::joint(joint.joint).effector))) << nao::joint(joint.joint).effector;
    }
  }
  EXPECT_GE(count, 3);
}

TEST(AgentGaitFamily, AMirrorThatNegatesRunsTheLeftJointHalfAPeriodLateUpsideDown) {
  const Expected<GaitFamily> family = load_gait_family(kFamilies / "walk-2h.toml");
  ASSERT_TRUE(family.ok()) << family.error().message();
  const FourierGait gait = *decode(*family, random_genes(family->genes.size(), 7));
  const double period = gait.period_s;
  const JointOscillator& left_roll = *find_oscillator(gait, nao::JointId::l_hip_roll);
  const JointOscillator& right_roll = *find_oscillator(gait, nao::JointId::r_hip_roll);
  const JointOscillator& left_knee = *find_oscillator(gait, nao::JointId::l_knee);
  const JointOscillator& right_knee = *find_oscillator(gait, nao::JointId::r_knee);
  ASSERT_EQ(left_roll.harmonics.size(), 2u);
  for (double t = 0.0; t < 2.0; t += 0.031) {
    EXPECT_NEAR(angle_deg(right_roll, period, t), -angle_deg(left_roll, period, t + period / 2), 1e-9);
    EXPECT_NEAR(angle_deg(right_knee, period, t), angle_deg(left_knee, period, t + period / 2), 1e-9);
  }
}

TEST(AgentGaitFamily, AParamsFileNamesItsFamilyRelativeToItsFolder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitforge-family-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "family.toml") << R"(
[family]
name = "knee-only"
kind = "periodic"
[genes]
K = [0, 30]
period = [0.3, 1.0]
[motion]
period_s = "period"
[motion.joints.lle4]
offset_deg = -40
amplitude_deg = ["K"]
phase_rad = [0.5]
[[mirror]]
joint = "rle4"
from = "lle4"
shift_periods = 0.5
)";
  std::ofstream(dir / "params.toml") << "family = \"family.toml\"\n[genes]\nperiod = 0.8\nK = 12.5\n[fitness]\nheading_drift_weight_per_rad = 2\n";
  const Expected<GaitFile> file = load_gait_file(dir / "params.toml");
  ASSERT_TRUE(file.ok()) << file.error().message();
  EXPECT_EQ(file->gait.period_s, 0.8);
  const JointOscillator& knee = *find_oscillator(file->gait, nao::JointId::r_knee);
  EXPECT_EQ(knee.offset_deg, -40.0);
  EXPECT_EQ(knee.harmonics[0].amplitude_deg, 12.5);
  EXPECT_EQ(knee.harmonics[0].phase_rad, 0.5 + std::numbers::pi);
  EXPECT_EQ(file->fitness.heading_drift_weight_per_rad, 2.0);
  EXPECT_EQ(file->fitness.lateral_deviation_weight_per_m, 0.0);

  std::ofstream(dir / "params.toml") << "family = \"family.toml\"\n[genes]\nK = 12.5\n";
  const Expected<GaitFile> missing = load_gait_file(dir / "params.toml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("genes.period: missing gene"), std::string::npos) << missing.error().message();
  std::ofstream(dir / "params.toml") << "family = \"nowhere.toml\"\n[genes]\nK = 12.5\n";
  const Expected<GaitFile> absent = load_gait_file(dir / "params.toml");
  ASSERT_FALSE(absent.ok());
  EXPECT_NE(absent.error().message().find("nowhere.toml: cannot open the gait family file"), std::string::npos);
  std::filesystem::remove_all(dir);
}

std::string family_error(std::string_view text) {
  const Expected<GaitFamily> family = parse_gait_family(text, "f.toml");
  return family.ok() ? std::string("(no error)") : std::string(family.error().message());
}

TEST(AgentGaitFamily, BadFamiliesNameFileLineAndKey) {
  const std::string head = "[family]\nname = \"x\"\nkind = \"periodic\"\n[genes]\nA = [0, 1]\nT = [0.3, 1]\n";
  EXPECT_EQ(family_error(head + "[motion]\nperiod_s = \"T\"\n[motion.joints.lle4]\noffset_deg = \"B\"\n"),
            "f.toml:10: motion.joints.lle4.offset_deg: 'B' is not a gene of [genes]");
  EXPECT_EQ(family_error(head + "[motion]\nperiod_s = \"T\"\n[[mirror]]\njoint = \"rle4\"\nfrom = \"lle4\"\n"),
            "f.toml:9: mirror.from: names no joint of [motion.joints]");
  EXPECT_EQ(family_error("[family]\nname = \"x\"\nkind = \"cyclic\"\n[genes]\nA = [0, 1]\n"),
            "f.toml:3: family.kind: expected \"periodic\" (a gait) or \"keyframes\" (a finite motion)");
  EXPECT_EQ(family_error("[family]\nname = \"x\"\nkind = \"keyframes\"\n[genes]\nA = [0, 1]\n"),
            "f.toml:1: keyframe: a keyframe family needs [[keyframe]] tables");
  EXPECT_EQ(family_error(head), "f.toml:1: motion: missing table [motion]");
}

}  // namespace
}  // namespace gaitforge::agent
