// A stuck evaluation on a real one-node cluster that Slurm itself ends at the job's time limit:
// the node-side timeout_s is far away, so the array task is killed by slurmctld (state TIMEOUT,
// slurmstepd's "DUE TO TIME LIMIT" line), its lost evaluation is resubmitted once, killed at the
// limit again, and scored the penalty; the run ends as a local run in which it failed.
//
// Slurm counts time limits in whole minutes and slurmctld looks for jobs past theirs only every
// 30 s, so a task with --time=1 would end 60-90 s after it started. Once the stuck evaluation
// runs, the test brings that task's end forward to about now (`scontrol update EndTime=`, second
// resolution, root only); slurmctld still ends it on its own next check, the way it ends any job
// past its limit. Two kills are two of those checks apart: about a minute in all.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "slurm_cluster.hpp"
#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;
using Clock = std::chrono::steady_clock;

constexpr const char* kStuck = "gen-000/ind-003";  // the last of array task 0's four: only it is lost

SphereRun stuck_run(double timeout_s) {
  SphereRun setup;
  setup.population = 6;
  setup.generations = 2;
  setup.timeout_s = timeout_s;
  setup.fault = "hang";  // it also starts a child in its process group that never ends
  setup.fault_on = kStuck;
  return setup;
}

// The `== slurm task J_K` lines the coordinator logged for an evaluation, one per submission.
std::vector<std::string> slurm_tasks_of(const std::filesystem::path& log) {
  std::vector<std::string> tasks;
  const std::string marker = "== slurm task ";
  for (const std::string& line : read_lines(log)) {
    if (line.rfind(marker, 0) == 0) tasks.push_back(line.substr(marker.size(), line.find(' ', marker.size()) - marker.size()));
  }
  return tasks;
}

// evaluations.csv without the reason column: a Slurm loss and a local timeout say different things.
std::vector<std::string> journal_without_reasons(const std::filesystem::path& run) {
  std::vector<std::string> lines = sorted_journal(run);
  for (std::string& line : lines) line = line.substr(0, line.rfind(','));
  return lines;
}

TEST(ga_slurm_time_limit, AStuckTaskHitsItsSlurmTimeLimitIsResubmittedThenScored) {
  GA_REQUIRE_SLURM_CLUSTER();
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "local-config");
  const auto local_config = write_sphere_config(dir.path() / "local-config", stuck_run(0.5));
  ASSERT_TRUE(run_program(evolve_command(local_config, dir.path() / "local", 2), dir.path(), 60).exit.success());

  // timeout_s far beyond the job's one minute: only Slurm can end the stuck evaluation.
  const auto config = write_sphere_config(dir.path(), stuck_run(600));
  write_text(config, read_text(config) + "\n[slurm]\nevaluations_per_task = 4\ncpus_per_task = 1\ntime_limit_min = 1\npoll_s = 0.2\n");
  const auto run = dir.path() / "slurm";
  auto coordinator = ChildProcess::spawn(
      {{evolve_program(), "--config", config.string(), "--out", run.string(), "--executor", "slurm"}, {}, dir.path() / "slurm.log", false, false});
  ASSERT_TRUE(coordinator.ok()) << coordinator.error().message();

  const auto stuck = run / kStuck;
  for (std::size_t submission = 1; submission <= 2; ++submission) {
    // Its `submission`-th array task runs it, and it hangs (each attempt notes two pids).
    const auto deadline = Clock::now() + std::chrono::seconds(90);
    while (Clock::now() < deadline && (slurm_tasks_of(stuck / "log.txt").size() < submission ||
                                       read_lines(stuck / "pids.txt").size() < 2 * submission)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    const std::vector<std::string> tasks = slurm_tasks_of(stuck / "log.txt");
    ASSERT_EQ(tasks.size(), submission) << read_text(dir.path() / "slurm.log");
    ASSERT_GE(read_lines(stuck / "pids.txt").size(), 2 * submission) << "the stuck evaluation did not start within 90 s";
    // A few tries: slurmctld refuses an end already past, which "now+2" can be by the time it
    // arrives on a loaded machine.
    const auto shorten = [&] { return run_program({"scontrol", "update", "JobId=" + tasks.back(), "EndTime=now+2"}, dir.path(), 20); };
    ProgramRun said = shorten();
    for (int attempt = 1; attempt < 5 && !said.exit.success(); ++attempt) said = shorten();
    ASSERT_TRUE(said.exit.success()) << said.output;
  }

  const auto deadline = Clock::now() + std::chrono::seconds(150);
  std::optional<ExitStatus> exit;
  while (!(exit = coordinator->poll()) && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!exit) exit = coordinator->kill();
  const std::string output = read_text(dir.path() / "slurm.log");
  ASSERT_TRUE(exit->success()) << exit->describe() << "\n" << output;

  const std::vector<std::string> tasks = slurm_tasks_of(stuck / "log.txt");
  ASSERT_EQ(tasks.size(), 2u) << "submitted, then resubmitted once";
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NE(output.find("slurm task " + tasks[k] + " ended TIMEOUT (its time limit, 1 min) with 1 evaluation(s) unfinished"),
              std::string::npos)
        << output;
    const std::string task_log = read_text(run / "slurm" / ("submission-00" + std::to_string(k + 1) + "-0.log"));
    EXPECT_NE(task_log.find("DUE TO TIME LIMIT"), std::string::npos) << "slurmstepd ended it at its limit:\n" << task_log;
  }
  EXPECT_NE(output.find("resubmitting them"), std::string::npos) << output;
  EXPECT_NE(output.find("time_limit_min = 1 is shorter than an array task's worst case"), std::string::npos) << output;
  EXPECT_NE(output.find("gen 0 ind 003: failed 2 time(s)"), std::string::npos) << output;
  EXPECT_EQ(read_text(stuck / "log.txt").find("timed out after"), std::string::npos) << "the node-side timeout never fired";

  std::string line;
  for (const std::string& entry : read_lines(run / "evaluations.csv")) {
    if (entry.rfind("0,3,", 0) == 0) line = entry;
  }
  EXPECT_EQ(line.rfind("0,3,failed,2,1000.0,", 0), 0u) << line;
  EXPECT_NE(line.find("ended TIMEOUT"), std::string::npos) << line;
  EXPECT_EQ(generations_without_wall_time(dir.path() / "local"), generations_without_wall_time(run)) << "the run goes on as a local one";
  EXPECT_EQ(journal_without_reasons(dir.path() / "local"), journal_without_reasons(run));
  EXPECT_EQ(read_text(dir.path() / "local" / "best.toml"), read_text(run / "best.toml"));
  EXPECT_TRUE(survivors(pids_below(run, "pids.txt"), 2.0).empty()) << "both stuck evaluations and their children were killed";
  EXPECT_EQ(run_program({"squeue", "--noheader"}, dir.path(), 20).output, "") << "no job left queued or running";
}

}  // namespace
}  // namespace gaitforge::ga
