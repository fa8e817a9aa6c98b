// configs/ga/paper.toml as shipped, and config errors that name file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaitforge/ga/algorithm_factory.hpp"
#include "gaitforge/ga/config.hpp"
#include "gaitforge/nao/joints.hpp"
#include "gaitforge/nao/paper_walk.hpp"

namespace gaitforge::ga {
namespace {

const std::string kPaperConfig = std::string(GAITFORGE_SOURCE_DIR) + "/configs/ga/paper.toml";

const GeneSpec& gene(const RunConfig& config, const std::string& name) {
  for (const GeneSpec& g : config.genes) {
    if (g.name == name) return g;
  }
  throw std::runtime_error("no gene " + name);
}

TEST(ga_config, PaperConfigHoldsThePapersSettings) {
  auto config = load_run_config(kPaperConfig);
  ASSERT_TRUE(config.ok()) << config.error().message();
  EXPECT_EQ(config->ga.population, 100u);
  EXPECT_EQ(config->ga.elite_count, 10u);
  EXPECT_DOUBLE_EQ(config->ga.crossover_fraction, 0.8);
  EXPECT_DOUBLE_EQ(config->ga.mutation_rate, 0.5);
  EXPECT_EQ(config->ga.scaling, Scaling::rank);
  EXPECT_EQ(config->evaluation.retries, 1);
  EXPECT_EQ(config->trial["length_s"].value<double>(), 10.0);
  ASSERT_EQ(config->genes.size(), 19u);
  const char* order[] = {"A1", "A2", "A3", "A4", "A5", "A6", "phi1", "phi2", "phi3", "phi4",
                         "phi5", "phi6", "C1", "C2", "C3", "C4", "C5", "C6", "T"};
  for (std::size_t i = 0; i < 19; ++i) EXPECT_EQ(config->genes[i].name, order[i]) << "genes keep the file's order";
}

TEST(ga_config, PaperBoundsAreGaitsTheRobotCanFollow) {
  // Checked against the datasheet here, since ga itself knows no joints.
  auto config = load_run_config(kPaperConfig);
  ASSERT_TRUE(config.ok()) << config.error().message();
  const double period_min_s = gene(*config, "T").low;
  for (int i = 1; i <= nao::kPaperJointCount; ++i) {
    const nao::PaperJoint& joint = nao::kPaperJoints[i - 1];
    const GeneSpec& amplitude = gene(*config, "A" + std::to_string(i));
    const GeneSpec& offset = gene(*config, "C" + std::to_string(i));
    const double peak_speed_deg_s = amplitude.high * 2 * std::numbers::pi / period_min_s;
    EXPECT_LT(peak_speed_deg_s * std::numbers::pi / 180, nao::kMaxSpeedRadS) << joint.paper_name;
    EXPECT_GE(amplitude.low, 0.0);
    for (nao::JointId side : {joint.left, joint.right}) {
      const nao::JointSpec& spec = nao::joint(side);
      EXPECT_GE(offset.low - amplitude.high, spec.low_deg) << joint.paper_name << " " << spec.perceptor;
      EXPECT_LE(offset.high + amplitude.high, spec.high_deg) << joint.paper_name << " " << spec.perceptor;
    }
    const GeneSpec& phase = gene(*config, "phi" + std::to_string(i));
    EXPECT_NEAR(phase.high - phase.low, 2 * std::numbers::pi, 1e-12);
  }
}

std::string error_of(const std::string& text) {
  auto config = parse_run_config(text, "bad.toml");
  return config.ok() ? std::string("no error") : std::string(config.error().message());
}

const std::string kMinimal = "[genes]\nx1 = [0.0, 1.0]\n[trial]\nlength_s = 2.0\n";

TEST(ga_config, MinimalConfigTakesThePaperDefaults) {
  auto config = parse_run_config(kMinimal, "minimal.toml");
  ASSERT_TRUE(config.ok()) << config.error().message();
  EXPECT_EQ(config->ga.population, 100u);
  EXPECT_EQ(config->evaluation.command, default_evaluation_command());
}

TEST(ga_config, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("[ga]\npopulation = 10\nmutation_rat = 0.5\n" + kMinimal), "bad.toml:3:1: key 'ga.mutation_rat': unknown key");
  EXPECT_EQ(error_of("[ga]\n\npopulation = \"ten\"\n" + kMinimal), "bad.toml:3:14: key 'ga.population': must be an integer");
  EXPECT_EQ(error_of("[ga]\ncrossover_fraction = 1.5\n" + kMinimal),
            "bad.toml:2:22: key 'ga.crossover_fraction': must be within [0, 1], is 1.5");
  EXPECT_EQ(error_of("[ga]\nscaling = \"sigma\"\n" + kMinimal), "bad.toml:2:11: key 'ga.scaling': must be one of: rank, linear");
  EXPECT_EQ(error_of("[genes]\nx1 = [2.0, 1.0]\n[trial]\nlength_s = 1.0\n"),
            "bad.toml:2:6: key 'genes.x1': needs finite bounds with low <= high");
  EXPECT_EQ(error_of("[genes]\nx1 = 3.0\n[trial]\nlength_s = 1.0\n"), "bad.toml:2:6: key 'genes.x1': must be [low, high]");
  EXPECT_EQ(error_of("[trial]\nlength_s = 1.0\n"), "bad.toml: table [genes] missing");
  EXPECT_EQ(error_of("[genes]\nx1 = [0.0, 1.0]\n[trial]\nlength_s = 1.0\nseed = 4\n"),
            "bad.toml:5:8: key 'trial.seed': set the seed as ga.seed: it is the trial seed of every evaluation");
  EXPECT_EQ(error_of(kMinimal + "[evaluation]\ncommand = [\"run\", \"{param}\"]\n"),
            "bad.toml:6:11: key 'evaluation.command': unknown placeholder {param} (known: {params} {fitness} {trace} "
            "{seed} {workdir} {bindir})");
  EXPECT_EQ(error_of("[ga\n"), "bad.toml:1:4: Error while parsing table header: expected ']', saw '\\n'");
  EXPECT_EQ(error_of(kMinimal + "[results]\nkeep_best_logs = 1\n"),
            "bad.toml:6:18: key 'results.keep_best_logs': must be true or false");
}

TEST(ga_config, KeepBestLogsIsOffUnlessAsked) {
  EXPECT_FALSE(parse_run_config(kMinimal, "a.toml")->keep_best_logs);
  EXPECT_TRUE(parse_run_config(kMinimal + "[results]\nkeep_best_logs = true\n", "a.toml")->keep_best_logs);
}

TEST(ga_config, AlgorithmNamesAreTheFactorysTable) {
  EXPECT_EQ(error_of("[ga]\nalgorithm = \"annealing\"\n" + kMinimal),
            "bad.toml:2:13: key 'ga.algorithm': must be one of: paper-ga, cmaes, xnes, pso, de");
  EXPECT_EQ(algorithm_name_list(), "paper-ga, cmaes, xnes, pso, de");
  for (std::string_view name : algorithm_names()) {
    auto config = parse_run_config("[ga]\npopulation = 6\nalgorithm = \"" + std::string(name) + "\"\n" + kMinimal, "named.toml");
    ASSERT_TRUE(config.ok()) << name << ": " << config.error().message();
    auto algorithm = make_algorithm(*config);
    EXPECT_TRUE(algorithm.ok()) << name << ": " << (algorithm.ok() ? "" : algorithm.error().message());
  }
  RunConfig unknown = *parse_run_config(kMinimal, "minimal.toml");
  unknown.algorithm = "annealing";
  auto algorithm = make_algorithm(unknown);
  ASSERT_FALSE(algorithm.ok());
  EXPECT_EQ(algorithm.error().message(), "unknown algorithm 'annealing' (known: paper-ga, cmaes, xnes, pso, de)");
}

TEST(ga_config, OverridesApplyAndRoundTrip) {
  auto config = parse_run_config(kMinimal, "minimal.toml");
  ASSERT_TRUE(config.ok());
  RunOverrides overrides;
  overrides.population = 12;
  overrides.generations = 3;
  overrides.trial_length_s = 4.5;
  overrides.seed = 77;
  ASSERT_TRUE(apply_overrides(*config, overrides).ok());
  EXPECT_EQ(config->ga.population, 12u);
  EXPECT_EQ(config->stop.generations, 3u);
  EXPECT_EQ(config->trial["length_s"].value<double>(), 4.5);
  EXPECT_EQ(config->seed, 77u);
  RunOverrides bad;
  bad.population = 1;
  EXPECT_EQ(apply_overrides(*config, bad).error().message(), "--population must be at least 2");
}

}  // namespace
}  // namespace gaitforge::ga
