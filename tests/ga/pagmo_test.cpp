// The pagmo2 optimisers through the real file loop on the shifted-sphere evaluator: each improves
// on its initial population, replays exactly with its seed whatever the worker count, runs every
// generation as one batch, and resumes after kill -9.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include <toml++/toml.h>

#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

std::vector<std::string> with_algorithm(std::vector<std::string> command, const std::string& algorithm) {
  command.insert(command.end(), {"--algorithm", algorithm});
  return command;
}

toml::table checkpoint_of(const std::filesystem::path& run) { return toml::parse_file((run / "checkpoint.toml").string()); }

std::vector<double> generation_bests(const std::filesystem::path& run) {
  std::vector<double> bests;
  const std::vector<std::string> lines = read_lines(run / "generations.csv");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t comma = lines[i].find(',');
    bests.push_back(std::stod(lines[i].substr(comma + 1, lines[i].find(',', comma + 1) - comma - 1)));
  }
  return bests;
}

// The checkpoint's algorithm state without pagmo's archive, which for CMA-ES also holds a scratch
// vector pagmo never initialises (see pagmo_algorithm.cpp); what the archive restores shows in
// the runs' files instead.
toml::table search_state(const std::filesystem::path& run) {
  toml::table state = *checkpoint_of(run)["algorithm"].as_table();
  state.erase("pagmo_algorithm");
  return state;
}

class ga_pagmo : public ::testing::TestWithParam<std::string> {};

TEST_P(ga_pagmo, ImprovesOnTheInitialPopulationAndReplaysWithItsSeedWhateverTheWorkers) {
  TempDir dir;
  SphereRun setup;
  setup.generations = 8;
  const auto config = write_sphere_config(dir.path(), setup);
  for (std::size_t workers : {1, 2}) {
    const auto run = dir.path() / std::to_string(workers);
    const ProgramRun result = run_program(with_algorithm(evolve_command(config, run, workers), GetParam()), dir.path(), 60);
    ASSERT_TRUE(result.exit.success()) << result.output;
  }
  const auto run = dir.path() / "2";
  const std::vector<double> bests = generation_bests(run);
  ASSERT_EQ(bests.size(), setup.generations);
  EXPECT_LT(*std::min_element(bests.begin() + 1, bests.end()), bests.front()) << "better than the initial population";
  const toml::table checkpoint = checkpoint_of(run);
  EXPECT_EQ(checkpoint["algorithm"]["name"].value_or(std::string{}), GetParam());
  EXPECT_LT(checkpoint["run"]["best_fitness"].value_or(1e9), bests.front());
  // Every pagmo generation was asked for as one batch, so the coordinator ran it with all workers.
  EXPECT_EQ(checkpoint["algorithm"]["pagmo_generations"].value_or(0), static_cast<std::int64_t>(setup.generations - 1));
  EXPECT_EQ(checkpoint["algorithm"]["batches"].value_or(0), static_cast<std::int64_t>(setup.generations));

  EXPECT_EQ(generations_without_wall_time(dir.path() / "1"), generations_without_wall_time(run));
  EXPECT_EQ(sorted_journal(dir.path() / "1"), sorted_journal(run));
  EXPECT_EQ(search_state(dir.path() / "1"), search_state(run));
}

TEST(ga_pagmo_restarts, AStalledSearchStartsAgainAndTheRunKeepsItsBestAndReplays) {
  TempDir dir;
  SphereRun setup;
  setup.generations = 12;
  setup.ga_lines = "restart_stall_generations = 1";
  const auto config = write_sphere_config(dir.path(), setup);
  for (const char* name : {"a", "b"}) {
    const ProgramRun result = run_program(with_algorithm(evolve_command(config, dir.path() / name, 2), "cmaes"), dir.path(), 60);
    ASSERT_TRUE(result.exit.success()) << result.output;
  }
  const toml::table checkpoint = checkpoint_of(dir.path() / "a");
  EXPECT_GT(checkpoint["algorithm"]["restarts"].value_or(0), 0) << "a one-generation stall restarts";
  const std::vector<double> bests = generation_bests(dir.path() / "a");
  EXPECT_LE(checkpoint["run"]["best_fitness"].value_or(1e9), *std::min_element(bests.begin(), bests.end()));
  EXPECT_EQ(sorted_journal(dir.path() / "a"), sorted_journal(dir.path() / "b"));
}

// Every evaluation failing scores every genome alike, and pagmo's CMA-ES then stops on its own
// tolerances, asking for nothing: the run ends there and says why (it used to record an empty
// generation and crash); with restarts on, each such generation starts the search afresh.
TEST(ga_pagmo_flat, APopulationScoredAlikeEndsTheRunOrRestartsTheSearch) {
  TempDir dir;
  SphereRun setup;
  setup.population = 6;
  setup.generations = 4;
  setup.fault = "nonzero";
  setup.fault_on = "";  // every evaluation
  const ProgramRun ended = run_program(with_algorithm(evolve_command(write_sphere_config(dir.path(), setup), dir.path() / "a", 2), "cmaes"),
                                       dir.path(), 60);
  ASSERT_TRUE(ended.exit.success()) << ended.output;
  EXPECT_NE(ended.output.find("stopped: the optimiser asks for no more genomes"), std::string::npos) << ended.output;
  EXPECT_EQ(read_lines(dir.path() / "a" / "generations.csv").size(), 2u) << "the header and generation 0";

  setup.ga_lines = "restart_stall_generations = 5";
  const ProgramRun restarted = run_program(
      with_algorithm(evolve_command(write_sphere_config(dir.path(), setup), dir.path() / "b", 2), "cmaes"), dir.path(), 60);
  ASSERT_TRUE(restarted.exit.success()) << restarted.output;
  EXPECT_EQ(read_lines(dir.path() / "b" / "generations.csv").size(), setup.generations + 1);
  EXPECT_EQ(checkpoint_of(dir.path() / "b")["algorithm"]["restarts"].value_or(0), static_cast<std::int64_t>(setup.generations - 1));
}

// pagmo 2.18's archive of pso_gen leaves out the velocities and particle memories, so a resumed
// PSO run continues from the restored population with fresh ones: the same up to the checkpoint,
// its own way after it. The others resume exactly.
bool resumes_exactly(const std::string& algorithm) { return algorithm != "pso"; }

TEST_P(ga_pagmo, ResumesAfterKill9) {
  TempDir dir;
  SphereRun setup;
  setup.population = 8;
  setup.generations = 6;
  setup.sleep_ms = 20;
  const auto config = write_sphere_config(dir.path(), setup);
  const ProgramRun whole = run_program(with_algorithm(evolve_command(config, dir.path() / "whole", 2), GetParam()), dir.path(), 60);
  ASSERT_TRUE(whole.exit.success()) << whole.output;

  // Killed once generation 3 is under way, so the checkpoint holds pagmo's adapted state.
  const auto run = dir.path() / "killed";
  auto child = ChildProcess::spawn({with_algorithm(evolve_command(config, run, 2), GetParam()), {}, dir.path() / "killed.log", false, false});
  ASSERT_TRUE(child.ok());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline &&
         !(std::filesystem::exists(run / "checkpoint.toml") && checkpoint_of(run)["run"]["next_generation"].value_or(0) >= 3)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(child->kill().signal, SIGKILL);
  const std::size_t checkpointed = generation_bests(run).size();
  ASSERT_GE(checkpointed, 3u);
  ASSERT_LT(checkpointed, setup.generations) << "killed before the end";

  const ProgramRun resumed = run_program({evolve_program(), "--resume", run.string(), "--workers", "2"}, dir.path(), 60);
  ASSERT_TRUE(resumed.exit.success()) << resumed.output;
  const std::vector<std::string> expected = generations_without_wall_time(dir.path() / "whole");
  const std::vector<std::string> actual = generations_without_wall_time(run);
  ASSERT_EQ(actual.size(), expected.size());
  if (resumes_exactly(GetParam())) {
    EXPECT_EQ(expected, actual);
    EXPECT_EQ(sorted_journal(dir.path() / "whole"), sorted_journal(run));
    EXPECT_EQ(search_state(dir.path() / "whole"), search_state(run));
    EXPECT_EQ(read_text(dir.path() / "whole" / "best.toml"), read_text(run / "best.toml"));
  } else {
    // The header and every generation the checkpoint held.
    EXPECT_EQ(std::vector(expected.begin(), expected.begin() + static_cast<std::ptrdiff_t>(checkpointed + 1)),
              std::vector(actual.begin(), actual.begin() + static_cast<std::ptrdiff_t>(checkpointed + 1)));
  }
}

INSTANTIATE_TEST_SUITE_P(algorithms, ga_pagmo, ::testing::Values("cmaes", "xnes", "pso", "de"),
                         [](const auto& test_param) { return test_param.param; });

}  // namespace
}  // namespace gaitforge::ga
