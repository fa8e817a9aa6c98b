// A short evolution on the in-repo server and agent through the default evaluation command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

bool in_repo_server_built() {
  const std::string bin = GAITFORGE_BIN_DIR;
  return std::filesystem::exists(bin + "/gaitforge-server") && std::filesystem::exists(bin + "/gaitforge-agent");
}

// A shipped config (path below configs/) with its family path made absolute, so that a copy
// outside the repo names the same family.
std::string shipped_config_with_absolute_family(const std::string& path_in_configs) {
  const std::string configs = std::string(GAITFORGE_SOURCE_DIR) + "/configs/";
  std::string text = read_text(configs + path_in_configs);
  text.replace(text.find("../families/"), 12, configs + "families/");
  return text;
}

// tools/multi_start_trial.py on dir/params.toml through the built gaitforge-trial.
ProgramRun run_multi_start_trial(const TempDir& dir, const std::vector<std::string>& options) {
  std::vector<std::string> command = {"/usr/bin/python3", std::string(GAITFORGE_SOURCE_DIR) + "/tools/multi_start_trial.py",
                                      "--params", (dir.path() / "params.toml").string(), "--fitness-out",
                                      (dir.path() / "fitness.toml").string(), "--trial-program",
                                      std::string(GAITFORGE_BIN_DIR) + "/gaitforge-trial"};
  command.insert(command.end(), options.begin(), options.end());
  return run_program(command, dir.path(), 120);
}

TEST(ga_real_run, ShortEvolutionOnTheInRepoServerLeavesTheRunFolderAndPlot) {
  if (!in_repo_server_built()) GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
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

TEST(ga_real_run, TheBestGaitsAreValidatedFromPerturbedStartsAndCached) {
  if (!in_repo_server_built()) GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
  TempDir dir;
  const std::string source = GAITFORGE_SOURCE_DIR;
  const auto config = dir.path() / "validated.toml";
  write_text(config, "family = \"" + source + "/configs/families/paper-19.toml\"\n" +
                         "[ga]\nalgorithm = \"cmaes\"\npopulation = 5\n[stop]\ngenerations = 1\n"
                         "[trial]\nlength_s = 1.0\nramp_s = 0.5\nstart = [-13.0, 0.0, 0.0]\nball = [2.0, 0.0]\nfall_penalty = 15.0\n"
                         "[validation]\ngaits = 2\nlengths_s = [1.0, 1.5]\nstarts = 2\n");
  const auto run = dir.path() / "run";
  // The paper's Table 1 gait as one of the five: a gait that walks among random ones.
  const ProgramRun evolve = run_program({evolve_program(), "--config", config.string(), "--out", run.string(), "--workers", "2",
                                         "--initial", source + "/configs/gaits/paper-table1.toml"},
                                        dir.path(), 120);
  ASSERT_TRUE(evolve.exit.success()) << evolve.output;
  EXPECT_NE(evolve.output.find("validation: 2 gait(s) x 4 trial(s), 8 to run, 0 cached"), std::string::npos) << evolve.output;

  const auto rows = read_lines(run / "validation" / "trials.csv");
  ASSERT_EQ(rows.size(), 9u) << "a header and a row per gait and trial";
  std::set<std::string> folders;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    folders.insert(rows[i].substr(0, rows[i].rfind(',')));
    EXPECT_EQ(rows[i].back(), ',') << "every trial ran: " << rows[i];
  }
  EXPECT_EQ(folders.size(), 8u);
  for (const auto& entry : std::filesystem::directory_iterator(run / "validation")) {
    if (!entry.is_directory()) continue;
    const toml::table params = toml::parse_file((entry.path() / "params.toml").string());
    const double length_s = params["trial"]["length_s"].value<double>().value();
    EXPECT_TRUE(length_s == 1.0 || length_s == 1.5) << entry.path();
    const double yaw_deg = params["trial"]["start"][2].value<double>().value();
    EXPECT_TRUE(yaw_deg != 0.0 && std::abs(yaw_deg) <= 5.0) << entry.path();
    EXPECT_TRUE(std::filesystem::exists(entry.path() / "fitness.toml")) << entry.path();
  }
  const std::string best = read_text(run / "best.md");
  EXPECT_NE(best.find("## Validation"), std::string::npos) << best;
  const bool any_passed = best.find("| yes |") != std::string::npos;
  EXPECT_EQ(std::filesystem::exists(run / "best-validated.toml"), any_passed) << best;

  // Nothing passes a drift limit of 0 degrees; the trials themselves are cached.
  std::string text = read_text(run / "config.toml");
  text.replace(text.find("starts = 2"), 10, "starts = 2\nmax_drift_deg = 0.0");
  write_text(run / "config.toml", text);
  const ProgramRun again = run_program({evolve_program(), "--resume", run.string(), "--workers", "2"}, dir.path(), 120);
  ASSERT_TRUE(again.exit.success()) << again.output;
  EXPECT_NE(again.output.find("8 cached"), std::string::npos) << again.output;
  EXPECT_FALSE(std::filesystem::exists(run / "best-validated.toml"));
  EXPECT_NE(read_text(run / "best.md").find("No gait passed every validation trial"), std::string::npos);
}

// [results] keep_best_logs: after each of two generations its best trial is run again with a
// monitor log and a trace, and scores what it scored in the run.
TEST(ga_real_run, KeepBestLogsRerunsEachGenerationsBestTrialWithItsMonitorLogAndTrace) {
  if (!in_repo_server_built()) GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
  TempDir dir;
  const std::string source = GAITFORGE_SOURCE_DIR;
  const auto config = dir.path() / "kept.toml";
  write_text(config, "family = \"" + source + "/configs/families/paper-19.toml\"\n" +
                         "[ga]\nalgorithm = \"cmaes\"\npopulation = 5\n[stop]\ngenerations = 2\n"
                         "[trial]\nlength_s = 1.0\nramp_s = 0.5\nstart = [-13.0, 0.0, 0.0]\nball = [2.0, 0.0]\n"
                         "[results]\nkeep_best_logs = true\n");
  const auto run = dir.path() / "run";
  const ProgramRun evolve = run_program({evolve_program(), "--config", config.string(), "--out", run.string(), "--workers", "2",
                                         "--initial", source + "/configs/gaits/paper-table1.toml"},
                                        dir.path(), 120);
  ASSERT_TRUE(evolve.exit.success()) << evolve.output;
  const auto generations = read_lines(run / "generations.csv");
  ASSERT_EQ(generations.size(), 3u);
  for (std::size_t g = 0; g < 2; ++g) {
    const auto gen = run / ("gen-00" + std::to_string(g));
    const auto log = read_lines(gen / "best.monitor.log");
    // A line every 0.2 s of the trial (which a fall ends early), a full frame first.
    const toml::table fitness = toml::parse_file((gen / "best.fitness.toml").string());
    const double sim_time_s = fitness["sim_time_s"].value<double>().value();
    EXPECT_GE(static_cast<double>(log.size()), sim_time_s / 0.2 - 1) << gen;
    EXPECT_TRUE(log[0].starts_with("((FieldLength 30)")) << log[0].substr(0, 40);
    const auto trace = read_lines(gen / "best.trace.csv");
    EXPECT_GE(static_cast<double>(trace.size()), sim_time_s / 0.02 - 1) << gen;  // a row per percept
    EXPECT_NE(trace[0].find(",gt_time_s,"), std::string::npos);
    const std::string& row = generations[g + 1];
    const double best = std::stod(row.substr(row.find(',') + 1));
    EXPECT_NEAR(fitness["fitness"].value<double>().value(), best, 1e-9 * std::max(1.0, std::abs(best))) << row;
  }
  EXPECT_EQ(evolve.output.find("not deterministic"), std::string::npos) << evolve.output;
  EXPECT_EQ(evolve.output.find("no log kept"), std::string::npos) << evolve.output;

  // Without the key, nothing is kept.
  write_text(config, read_text(config).substr(0, read_text(config).find("[results]")));
  const auto plain = dir.path() / "plain";
  ASSERT_TRUE(run_program({evolve_program(), "--config", config.string(), "--out", plain.string(), "--workers", "2",
                           "--generations", "1"},
                          dir.path(), 120)
                  .exit.success());
  EXPECT_FALSE(std::filesystem::exists(plain / "gen-000" / "best.monitor.log"));
}

TEST(ga_real_run, CompareGaitsRunsEveryGaitOnOneTrial) {
  const std::string bin = GAITFORGE_BIN_DIR;
  if (!in_repo_server_built()) GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
  TempDir dir;
  const std::string source = GAITFORGE_SOURCE_DIR;
  // A gait with a relative family path and one without a family, both moved to one trial.
  const ProgramRun compare = run_program({"/usr/bin/python3", source + "/tools/compare_gaits.py", source + "/configs/gaits/stand-still.toml",
                                          source + "/configs/gaits/walk-2h-best.toml", "--length", "1.5", "--trial-program",
                                          bin + "/gaitforge-trial"},
                                         dir.path(), 120);
  ASSERT_TRUE(compare.exit.success()) << compare.output;
  EXPECT_NE(compare.output.find("1.5 s from (-14, 0), yaw 0 deg, seed 1"), std::string::npos) << compare.output;
  EXPECT_NE(compare.output.find("stand-still.toml | 0.000 | 0.0 | 0.0 | 0.00 | no |"), std::string::npos) << compare.output;
  const std::size_t walk = compare.output.find("walk-2h-best.toml | ");
  ASSERT_NE(walk, std::string::npos) << compare.output;
  EXPECT_EQ(compare.output.find("trial failed", walk), std::string::npos) << compare.output;
}

TEST(ga_real_run, MultiStartTrialScoresTheMeanOverMovedStarts) {
  if (!in_repo_server_built()) GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
  TempDir dir;
  std::string gait = shipped_config_with_absolute_family("gaits/walk-2h-best.toml");
  gait.replace(gait.find("length_s = 10.0"), 15, "length_s = 1.0");
  write_text(dir.path() / "params.toml", gait);
  const auto fitness_file = dir.path() / "fitness.toml";
  const ProgramRun trial = run_multi_start_trial(dir, {"--start=0,0,0", "--start=-0.1,0.1,5"});
  ASSERT_TRUE(trial.exit.success()) << trial.output;
  const toml::table fitness = toml::parse_file(fitness_file.string());
  const toml::array& each = *fitness["trial_fitness"].as_array();
  ASSERT_EQ(each.size(), 2u);
  EXPECT_DOUBLE_EQ(fitness["fitness"].value<double>().value(),
                   (each[0].value<double>().value() + each[1].value<double>().value()) / 2);
  const toml::table moved = toml::parse_file((dir.path() / "start-1.params.toml").string());
  EXPECT_DOUBLE_EQ(moved["trial"]["start"][0].value<double>().value(), -13.1);
  EXPECT_DOUBLE_EQ(moved["trial"]["start"][2].value<double>().value(), 5.0);
  for (const char* key : {"fell", "forward_speed_m_s", "heading_drift_max_deg", "lateral_deviation_m"}) {
    EXPECT_TRUE(fitness.contains(key)) << key;
  }
  // --combine worst: the same trials (deterministic), the larger fitness.
  const ProgramRun worst = run_multi_start_trial(dir, {"--combine", "worst", "--start=0,0,0", "--start=-0.1,0.1,5"});
  ASSERT_TRUE(worst.exit.success()) << worst.output;
  const toml::table worst_fitness = toml::parse_file(fitness_file.string());
  EXPECT_DOUBLE_EQ(worst_fitness["fitness"].value<double>().value(),
                   std::max(each[0].value<double>().value(), each[1].value<double>().value()));
}

TEST(ga_real_run, MultiStartTrialRunsAGetupOncePerPoseSeed) {
  if (!in_repo_server_built()) GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
  TempDir dir;
  const std::string source = GAITFORGE_SOURCE_DIR;
  std::string motion = shipped_config_with_absolute_family("motions/getup-front.toml");
  motion.replace(motion.find("\"lay-down-front.toml\""), 21, "\"" + source + "/configs/motions/lay-down-front.toml\"");
  write_text(dir.path() / "params.toml", motion + "lay_down_perturb_deg = 10.0\n");
  const auto fitness_file = dir.path() / "fitness.toml";
  const ProgramRun trial = run_multi_start_trial(dir, {"--pose-seed", "3", "--pose-seed", "4"});
  ASSERT_TRUE(trial.exit.success()) << trial.output;
  const toml::table fitness = toml::parse_file(fitness_file.string());
  ASSERT_EQ(fitness["trial_fitness"].as_array()->size(), 2u);
  for (const char* seed : {"3", "4"}) {
    const toml::table each = toml::parse_file((dir.path() / ("start-0-seed-" + std::string(seed) + ".params.toml")).string());
    EXPECT_EQ(each["trial"]["seed"].value<std::int64_t>(), std::stoll(seed));
    const toml::table scored = toml::parse_file((dir.path() / ("start-0-seed-" + std::string(seed) + ".fitness.toml")).string());
    EXPECT_EQ(scored["got_up"].value<bool>(), true) << seed;  // the shipped front get-up, from both poses
  }
  EXPECT_EQ(fitness["got_up"].value<bool>(), true);
  const toml::array& each = *fitness["trial_fitness"].as_array();
  EXPECT_DOUBLE_EQ(fitness["getup_time_s"].value<double>().value(),
                   std::max(each[0].value<double>().value(), each[1].value<double>().value()));  // a success's fitness is its time
}

}  // namespace
}  // namespace gaitforge::ga
