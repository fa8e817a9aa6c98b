// Gait families as the GA reads them: gene bounds and the coupled limits, repaired or rejected.
#include "gaitforge/ga/family.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/params_file.hpp"

namespace gaitforge::ga {
namespace {

constexpr std::string_view kFamily = R"([family]
name = "two-harmonics"
kind = "periodic"
repair = "scale"

[genes]
C = [-50.0, 10.0]
A1 = [0.0, 60.0]
A2 = [0.0, 30.0]
T = [0.25, 1.0]

[motion]
period_s = "T"

[[speed]]
joints = ["lle4"]
amplitudes_deg = ["A1", "A2"]
period_s = "T"
max_deg_s = 300.0

[[range]]
joints = ["lle4"]
offset_deg = "C"
amplitudes_deg = ["A1", "A2"]
low_deg = -60.0
high_deg = 1.0
)";

Family family(std::string_view text = kFamily) {
  auto parsed = parse_family(text, "f.toml");
  EXPECT_TRUE(parsed.ok()) << parsed.error().message();
  return *parsed;
}

double speed_deg_s(const Genome& g) { return (g[1] + 2 * g[2]) * 2 * std::numbers::pi / g[3]; }

TEST(ga_family, ReadsGenesInFileOrderAndTheLimits) {
  const Family f = family();
  EXPECT_EQ(f.name, "two-harmonics");
  ASSERT_EQ(f.genes.size(), 4u);
  EXPECT_EQ(f.genes[0].name, "C");
  EXPECT_EQ(f.genes[3].name, "T");
  ASSERT_EQ(f.speed_limits.size(), 1u);
  EXPECT_EQ(f.speed_limits[0].label, "lle4");
  EXPECT_EQ(f.speed_limits[0].amplitudes_deg[1].gene, 2u);
  ASSERT_EQ(f.range_limits.size(), 1u);
  EXPECT_EQ(f.range_limits[0].offset_deg.gene, 0u);
}

TEST(ga_family, AGenomeWithinTheLimitsIsKeptAsItIs) {
  const Genome genome{-30.0, 10.0, 5.0, 0.8};
  const Realised r = realise(family(), genome);
  EXPECT_EQ(r.verdict, Verdict::kept);
  EXPECT_EQ(r.genome, genome);
  EXPECT_TRUE(r.note.empty());
}

TEST(ga_family, ScaleShrinksTheAmplitudesToTheSpeedLimitAndTheStops) {
  // Short period, large amplitudes: (20 + 2 * 10) * 2 pi / 0.25 = 1005 deg/s > 300.
  const Realised fast = realise(family(), {-30.0, 20.0, 10.0, 0.25});
  EXPECT_EQ(fast.verdict, Verdict::repaired);
  EXPECT_NEAR(speed_deg_s(fast.genome), 300.0, 1e-9);
  EXPECT_NEAR(fast.genome[1] / fast.genome[2], 2.0, 1e-12) << "in proportion";
  EXPECT_EQ(fast.genome[0], -30.0);
  EXPECT_EQ(fast.genome[3], 0.25);
  EXPECT_NE(fast.note.find("speed lle4"), std::string::npos) << fast.note;
  // Near the stop: C + A1 + A2 = -5 + 20 > 1.
  const Realised stop = realise(family(), {-5.0, 15.0, 5.0, 1.0});
  EXPECT_EQ(stop.verdict, Verdict::repaired);
  EXPECT_NEAR(stop.genome[0] + stop.genome[1] + stop.genome[2], 1.0, 1e-12);
  EXPECT_NE(stop.note.find("range lle4"), std::string::npos) << stop.note;
}

TEST(ga_family, RejectLeavesTheGenomeAndSaysWhy) {
  std::string text(kFamily);
  text.replace(text.find("repair = \"scale\""), 16, "repair = \"reject\"");
  const Genome genome{-30.0, 20.0, 10.0, 0.25};
  const Realised r = realise(family(text), genome);
  EXPECT_EQ(r.verdict, Verdict::rejected);
  EXPECT_EQ(r.genome, genome);
  EXPECT_NE(r.note.find("deg/s over 300"), std::string::npos) << r.note;
}

TEST(ga_family, BadFamiliesNameFileLineAndKey) {
  auto error_of = [](std::string text) {
    auto parsed = parse_family(text, "f.toml");
    return parsed.ok() ? std::string("(no error)") : std::string(parsed.error().message());
  };
  std::string unknown(kFamily);
  unknown.replace(unknown.find("[\"A1\", \"A2\"]"), 12, "[\"A1\", \"A3\"]");
  EXPECT_EQ(error_of(unknown), "f.toml:17: speed.amplitudes_deg: 'A3' is not a gene of [genes]");
  std::string rule(kFamily);
  rule.replace(rule.find("\"scale\""), 7, "\"mend\"");
  EXPECT_EQ(error_of(rule), "f.toml:4: family.repair: must be \"scale\" or \"reject\"");
  EXPECT_EQ(error_of("[genes]\nA = [0, 1]\n"), "f.toml: missing table [family] (name, kind, repair)");
  std::string speed(kFamily);
  speed.replace(speed.find("max_deg_s = 300.0"), 17, "max_deg_s = -1.0");
  EXPECT_EQ(error_of(speed), "f.toml:15: speed.max_deg_s: must be > 0");
}

TEST(ga_family, AKeyframeFamilyGivesGenesAndNoLimits) {
  const auto family = parse_family(R"([family]
name = "kneel"
kind = "keyframes"
[genes]
knee = [-120.0, -10.0]
fold_s = [0.2, 1.0]
[[keyframe]]
duration_s = "fold_s"
joints = { lle4 = "knee", rle4 = "knee" }
)",
                                   "kneel.toml");
  ASSERT_TRUE(family.ok()) << family.error().message();
  ASSERT_EQ(family->genes.size(), 2u);
  EXPECT_EQ(family->genes[1].name, "fold_s");
  EXPECT_TRUE(family->speed_limits.empty());
  EXPECT_EQ(realise(*family, Genome{-50.0, 0.5}).verdict, Verdict::kept);
}

TEST(ga_family, BoundsViolationNamesTheGene) {
  const Family f = family();
  EXPECT_EQ(bounds_violation({-30.0, 10.0, 5.0, 0.8}, f.genes), "");
  EXPECT_EQ(bounds_violation({-30.0, 10.0, 5.0, 0.2}, f.genes), "gene T = 0.2 outside [0.25, 1]");
  EXPECT_EQ(bounds_violation({-30.0}, f.genes), "1 genes, the run has 4");
}

const std::string kFastWalk = std::string(GAITFORGE_SOURCE_DIR) + "/configs/ga/fast-walk.toml";

TEST(ga_family, TheFastWalkConfigTakesGenesAndBoundsFromItsFamily) {
  auto config = load_run_config(kFastWalk);
  ASSERT_TRUE(config.ok()) << config.error().message();
  ASSERT_TRUE(config->family.has_value());
  EXPECT_EQ(config->family->name, "paper-19");
  EXPECT_EQ(config->genes.size(), 19u);
  EXPECT_EQ(config->genes.back().name, "T");
  EXPECT_EQ(config->genes.back().low, 0.25);
  EXPECT_EQ(config->family->speed_limits.size(), 6u);
  EXPECT_TRUE(config->family_file.is_absolute());
  EXPECT_EQ(config->fitness["heading_drift_weight_per_rad"].value<double>(), 1.0);
  // Every params file names the family and carries the fitness table.
  const std::string params = params_text(*config, Genome(19, 0.5), "repaired: speed x");
  const toml::table parsed = toml::parse(params);
  EXPECT_EQ(parsed["family"].value<std::string>(), config->family_file.string());
  EXPECT_EQ(parsed["fitness"]["lateral_deviation_weight_per_m"].value<double>(), 0.5);
  EXPECT_EQ(params.rfind("# repaired: speed x\n", 0), 0u);
}

TEST(ga_family, AConfigGivesEitherAFamilyOrGenes) {
  const std::string text = "family = \"../families/paper-19.toml\"\n[genes]\nx = [0, 1]\n[trial]\nlength_s = 1.0\n";
  auto both = parse_run_config(text, "c.toml", std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "ga");
  ASSERT_FALSE(both.ok());
  EXPECT_EQ(both.error().message(),
            "c.toml:2:1: key 'genes': the family names the genes and their bounds; give one of family and [genes]");
  auto absent = parse_run_config("family = \"none.toml\"\n[trial]\nlength_s = 1.0\n", "c.toml", "/nonexistent");
  ASSERT_FALSE(absent.ok());
  EXPECT_EQ(absent.error().message(), "c.toml:1:10: key 'family': /nonexistent/none.toml: cannot read the gait family file");
  auto weight = parse_run_config("family = \"../families/paper-19.toml\"\n[trial]\nlength_s = 1.0\n[fitness]\nkind = \"dance\"\n",
                                 "c.toml", std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "ga");
  ASSERT_FALSE(weight.ok());
  EXPECT_EQ(weight.error().message(), "c.toml:5:8: key 'fitness.kind': must be one of: walk, turn, getup");
}

TEST(ga_family, ATurnFitnessNamesItsDirection) {
  const std::filesystem::path base = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "ga";
  const std::string head = "family = \"../families/turn-25.toml\"\n[trial]\nlength_s = 1.0\n[fitness]\nkind = \"turn\"\n";
  auto undirected = parse_run_config(head, "c.toml", base);
  ASSERT_FALSE(undirected.ok());
  EXPECT_EQ(undirected.error().message(), "c.toml:4:1: key 'fitness.turn_direction': kind = \"turn\" needs \"left\" or \"right\"");
  auto sideways = parse_run_config(head + "turn_direction = \"up\"\n", "c.toml", base);
  ASSERT_FALSE(sideways.ok());
  EXPECT_EQ(sideways.error().message(), "c.toml:6:18: key 'fitness.turn_direction': must be one of: left, right");
  auto turn = load_run_config(base / "turn.toml");
  ASSERT_TRUE(turn.ok()) << turn.error().message();
  EXPECT_EQ(turn->family->name, "turn-25");
  EXPECT_EQ(turn->genes.size(), 25u);
  EXPECT_EQ(turn->fitness["turn_direction"].value<std::string>(), "left");
}

TEST(ga_family, AGetupFitnessNamesItsLayDownMotionFromTheConfigsFolder) {
  const std::filesystem::path base = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "ga";
  const std::string head = "family = \"../families/turn-25.toml\"\n[trial]\nlength_s = 1.0\n[fitness]\nkind = \"getup\"\n";
  auto unnamed = parse_run_config(head, "c.toml", base);
  ASSERT_FALSE(unnamed.ok());
  EXPECT_EQ(unnamed.error().message(), "c.toml:4:1: key 'fitness.lay_down': kind = \"getup\" needs the lay-down motion's file (a string)");
  auto named = parse_run_config(head + "lay_down = \"../motions/lay-down-front.toml\"\nlay_down_perturb_deg = 5\n", "c.toml", base);
  ASSERT_TRUE(named.ok()) << named.error().message();
  const std::filesystem::path lay_down(*named->fitness["lay_down"].value<std::string>());
  EXPECT_TRUE(lay_down.is_absolute());
  EXPECT_EQ(lay_down, std::filesystem::absolute(base / "../motions/lay-down-front.toml").lexically_normal());
  auto too_much = parse_run_config(head + "lay_down = \"x.toml\"\nlay_down_perturb_deg = 50\n", "c.toml", base);
  ASSERT_FALSE(too_much.ok());
  EXPECT_NE(too_much.error().message().find("fitness.lay_down_perturb_deg"), std::string::npos) << too_much.error().message();
}

}  // namespace
}  // namespace gaitforge::ga
