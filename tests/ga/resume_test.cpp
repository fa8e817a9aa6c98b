// A coordinator killed with -9 or stopped with Ctrl-C mid-generation, then --resume: no finished
// evaluation is redone or lost, and the run ends exactly as an uninterrupted one.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include <toml++/toml.h>

#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

SphereRun slow_enough_to_interrupt() {
  SphereRun setup;
  setup.population = 10;
  setup.generations = 5;
  setup.sleep_ms = 50;
  return setup;
}

std::size_t journal_entries_of(const std::filesystem::path& run, std::size_t generation) {
  std::size_t count = 0;
  const std::string prefix = std::to_string(generation) + ",";
  for (const std::string& line : read_lines(run / "evaluations.csv")) count += line.rfind(prefix, 0) == 0;
  return count;
}

// Starts a run and returns once it is part-way through generation 2.
ChildProcess start_and_wait_mid_generation(const std::filesystem::path& config, const std::filesystem::path& run,
                                           const std::filesystem::path& log) {
  auto child = ChildProcess::spawn({evolve_command(config, run, 2), {}, log, false, false});
  EXPECT_TRUE(child.ok());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (journal_entries_of(run, 2) < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_LT(journal_entries_of(run, 2), 8u) << "still inside generation 2";
  return std::move(*child);
}

toml::table algorithm_state(const std::filesystem::path& run) {
  return *toml::parse_file((run / "checkpoint.toml").string())["algorithm"].as_table();
}

void expect_same_run(const std::filesystem::path& expected, const std::filesystem::path& actual) {
  EXPECT_EQ(generations_without_wall_time(expected), generations_without_wall_time(actual));
  // Equal sorted journals: every evaluation exactly once, none redone, none lost.
  EXPECT_EQ(sorted_journal(expected), sorted_journal(actual));
  EXPECT_EQ(algorithm_state(expected), algorithm_state(actual)) << "same final population and generator";
  EXPECT_EQ(read_text(expected / "best.toml"), read_text(actual / "best.toml"));
}

TEST(ga_resume, AfterKill9TheRunEndsAsIfNeverStopped) {
  TempDir dir;
  const auto config = write_sphere_config(dir.path(), slow_enough_to_interrupt());
  const ProgramRun whole = run_program(evolve_command(config, dir.path() / "whole", 2), dir.path(), 60);
  ASSERT_TRUE(whole.exit.success()) << whole.output;

  const auto run = dir.path() / "killed";
  ChildProcess coordinator = start_and_wait_mid_generation(config, run, dir.path() / "killed.log");
  EXPECT_EQ(coordinator.kill().signal, SIGKILL);
  EXPECT_TRUE(survivors(pids_below(run, "pids.txt"), 2.0).empty()) << "evaluations die with their coordinator";

  const ProgramRun resumed = run_program({evolve_program(), "--resume", run.string(), "--workers", "2"}, dir.path(), 60);
  ASSERT_TRUE(resumed.exit.success()) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming"), std::string::npos);
  expect_same_run(dir.path() / "whole", run);
}

TEST(ga_resume, CtrlCStopsCleanlyAndResumes) {
  TempDir dir;
  const auto config = write_sphere_config(dir.path(), slow_enough_to_interrupt());
  ASSERT_TRUE(run_program(evolve_command(config, dir.path() / "whole", 2), dir.path(), 60).exit.success());

  const auto run = dir.path() / "interrupted";
  ChildProcess coordinator = start_and_wait_mid_generation(config, run, dir.path() / "interrupted.log");
  coordinator.send(SIGINT);
  ExitStatus exit;
  for (;;) {
    if (auto status = coordinator.poll()) {
      exit = *status;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(exit.code, 128 + SIGINT);
  const std::string output = read_text(dir.path() / "interrupted.log");
  EXPECT_NE(output.find("stopped: interrupted after 2 generations"), std::string::npos) << output;
  EXPECT_NE(output.find("continue with: gaitforge-evolve --resume"), std::string::npos) << output;
  EXPECT_TRUE(survivors(pids_below(run, "pids.txt"), 2.0).empty());

  const ProgramRun resumed = run_program({evolve_program(), "--resume", run.string()}, dir.path(), 60);
  ASSERT_TRUE(resumed.exit.success()) << resumed.output;
  expect_same_run(dir.path() / "whole", run);
}

TEST(ga_resume, AFinishedRunResumesToTheSameResult) {
  TempDir dir;
  SphereRun setup;
  setup.generations = 2;
  const auto config = write_sphere_config(dir.path(), setup);
  const auto run = dir.path() / "run";
  ASSERT_TRUE(run_program(evolve_command(config, run, 2), dir.path(), 60).exit.success());
  const auto before = sorted_journal(run);
  const ProgramRun again = run_program({evolve_program(), "--resume", run.string()}, dir.path(), 60);
  ASSERT_TRUE(again.exit.success()) << again.output;
  EXPECT_NE(again.output.find("stopped: generation count reached after 2 generations"), std::string::npos) << again.output;
  EXPECT_EQ(sorted_journal(run), before) << "nothing evaluated again";
}

}  // namespace
}  // namespace gaitforge::ga
