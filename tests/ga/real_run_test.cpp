// A short evolution on the in-repo server and agent through the default evaluation command.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

TEST(ga_real_run, ShortEvolutionOnTheInRepoServerLeavesTheRunFolderAndPlot) {
  const std::string bin = GAITFORGE_BIN_DIR;
  if (!std::filesystem::exists(bin + "/gaitforge-server") || !std::filesystem::exists(bin + "/gaitforge-agent")) {
    GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
  }
  TempDir dir;
  const auto run = dir.path() / "run";
  const ProgramRun evolve = run_program({evolve_program(), "--config", std::string(GAITFORGE_SOURCE_DIR) + "/configs/ga/paper.toml",
                                         "--out", run.string(), "--population", "6", "--generations", "2", "--trial", "2",
                                         "--workers", "2"},
                                        dir.path(), 120);
  ASSERT_TRUE(evolve.exit.success()) << evolve.output;
  const auto journal = read_lines(run / "evaluations.csv");
  ASSERT_GE(journal.size(), 7u);
  for (std::size_t i = 1; i < journal.size(); ++i) EXPECT_NE(journal[i].find(",ok,"), std::string::npos) << journal[i];

  const toml::table fitness = toml::parse_file((run / "gen-000" / "ind-000" / "fitness.toml").string());
  for (const char* key : {"fitness", "d_ball_m", "theta_rad_s", "fell", "speed_m_s", "sim_time_s"}) {
    EXPECT_TRUE(fitness.contains(key)) << key;
  }
  const toml::table best = toml::parse_file((run / "best.toml").string());
  EXPECT_EQ(best["genes"].as_table()->size(), 19u);
  EXPECT_EQ(best["trial"]["length_s"].value<double>(), 2.0);
  EXPECT_NE(read_text(run / "best.md").find("speed_m_s"), std::string::npos);

  if (run_program({"/usr/bin/python3", "-c", "import matplotlib"}, dir.path(), 30).exit.success()) {
    const ProgramRun plot =
        run_program({"/usr/bin/python3", std::string(GAITFORGE_SOURCE_DIR) + "/tools/plot_fitness.py", run.string()}, dir.path(), 60);
    EXPECT_TRUE(plot.exit.success()) << plot.output;
    EXPECT_TRUE(std::filesystem::exists(run / "fitness.png"));
  }
}

}  // namespace
}  // namespace gaitforge::ga
