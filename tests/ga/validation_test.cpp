// [validation]: the perturbed starts, the config's keys, and the family a run takes from --family.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/validation.hpp"

namespace gaitforge::ga {
namespace {

const std::string kRun = "[genes]\nx1 = [0.0, 1.0]\n[trial]\nlength_s = 2.0\nstart = [-13.0, 0.5, 10.0]\n";

TEST(ga_validation, StartsArePerturbedWithinTheSettingsAndSeeded) {
  auto config = parse_run_config(kRun + "[validation]\ngaits = 3\nlengths_s = [20.0, 30.0]\nstarts = 4\n", "v.toml");
  ASSERT_TRUE(config.ok()) << config.error().message();
  auto trials = validation_trials(config->validation, config->trial, 7);
  ASSERT_TRUE(trials.ok()) << trials.error().message();
  ASSERT_EQ(trials->size(), 8u);
  std::set<double> yaws;
  for (std::size_t i = 0; i < trials->size(); ++i) {
    const ValidationTrial& t = (*trials)[i];
    EXPECT_EQ(t.length_s, i < 4 ? 20.0 : 30.0);
    EXPECT_LE(std::abs(t.start_x_m + 13.0), 0.1);
    EXPECT_LE(std::abs(t.start_y_m - 0.5), 0.1);
    EXPECT_LE(std::abs(t.start_yaw_deg - 10.0), 5.0);
    yaws.insert(t.start_yaw_deg);
  }
  EXPECT_EQ(yaws.size(), 8u) << "every start is its own";
  auto again = validation_trials(config->validation, config->trial, 7);
  auto other = validation_trials(config->validation, config->trial, 8);
  EXPECT_EQ((*again)[5].start_yaw_deg, (*trials)[5].start_yaw_deg) << "the seed decides the starts";
  EXPECT_NE((*other)[5].start_yaw_deg, (*trials)[5].start_yaw_deg);
}

TEST(ga_validation, DefaultsAreOffAndTheIssuesSettings) {
  auto config = parse_run_config(kRun, "v.toml");
  ASSERT_TRUE(config.ok()) << config.error().message();
  EXPECT_EQ(config->validation.gaits, 0u) << "absent: no validation";
  EXPECT_EQ(config->validation.lengths_s, (std::vector<double>{20.0, 30.0}));
  EXPECT_EQ(config->validation.position_m, 0.1);
  EXPECT_EQ(config->validation.yaw_deg, 5.0);
  EXPECT_EQ(config->validation.max_drift_deg, 15.0);
}

TEST(ga_validation, BadSettingsNameFileLineAndKey) {
  auto error_of = [](const std::string& text) {
    auto config = parse_run_config(text, "v.toml");
    return config.ok() ? std::string("no error") : std::string(config.error().message());
  };
  EXPECT_EQ(error_of(kRun + "[validation]\ngaits = 2\nlengths = [20.0]\n"), "v.toml:8:1: key 'validation.lengths': unknown key");
  EXPECT_EQ(error_of(kRun + "[validation]\nlengths_s = [20.0, -1.0]\n"),
            "v.toml:7:20: key 'validation.lengths_s': must hold positive numbers of seconds");
  EXPECT_EQ(error_of(kRun + "[validation]\nlengths_s = []\n"),
            "v.toml:7:13: key 'validation.lengths_s': must be a non-empty array of seconds");
  EXPECT_EQ(error_of("[genes]\nx1 = [0.0, 1.0]\n[trial]\nlength_s = 2.0\n[validation]\ngaits = 1\n"),
            "v.toml: [validation]: validation perturbs the trial's start: [trial] needs start = [x, y, yaw_deg]");
}

TEST(ga_validation, AFamilyFileReplacesTheConfigsGenes) {
  const std::filesystem::path family = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "families" / "walk-2h.toml";
  auto config = parse_run_config(kRun, "v.toml", ".", family);
  ASSERT_TRUE(config.ok()) << config.error().message();
  ASSERT_TRUE(config->family.has_value());
  EXPECT_EQ(config->family->name, "walk-2h");
  EXPECT_EQ(config->genes.size(), 46u);
  EXPECT_EQ(config->family_file, family.lexically_normal());
}

TEST(ga_validation, EveryShippedConfigReadsAndTheLongOnesValidate) {
  const std::filesystem::path configs = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs" / "ga";
  int validated = 0;
  for (const auto& entry : std::filesystem::directory_iterator(configs)) {
    SCOPED_TRACE(entry.path().string());
    auto config = load_run_config(entry.path());
    ASSERT_TRUE(config.ok()) << config.error().message();
    if (config->validation.gaits > 0) ++validated;
  }
  EXPECT_GE(validated, 3) << "fast-walk, straight-20s and demo validate their best gaits";
}

}  // namespace
}  // namespace gaitforge::ga
