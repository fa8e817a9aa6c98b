// gaitforge-evolve --executor slurm on a real one-node cluster: a small evolution equals the
// local run with the same seed; a task cancelled mid-run is resubmitted; a stuck evaluation hits
// its time limit on the node and scores the penalty; Ctrl-C cancels every job and leaves no
// process; the interrupted run resumes with the local executor to the same result.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <toml++/toml.h>

#include "slurm_cluster.hpp"
#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;
using Clock = std::chrono::steady_clock;

// The sphere run's config with a [slurm] table: 4 evaluations per array task, one at a time.
std::filesystem::path write_slurm_config(const std::filesystem::path& dir, const SphereRun& setup) {
  const std::filesystem::path file = write_sphere_config(dir, setup);
  std::ofstream(file, std::ios::app) << "\n[slurm]\nevaluations_per_task = 4\ncpus_per_task = 1\npoll_s = 0.2\n";
  return file;
}

std::vector<std::string> slurm_command(const std::filesystem::path& config, const std::filesystem::path& out) {
  std::vector<std::string> argv = evolve_command(config, out, 1);
  argv.insert(argv.end(), {"--executor", "slurm"});
  return argv;
}

std::string squeue(const std::filesystem::path& scratch, const std::string& format) {
  return run_program({"squeue", "--noheader", "--array", "--format=" + format}, scratch, 20).output;
}

// Processes whose command line names `path` (the run folder): workers, evaluations, job steps.
std::vector<pid_t> processes_naming(const std::filesystem::path& path) {
  std::vector<pid_t> found;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_text(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid != ::getpid() && cmdline.find(path.string()) != std::string::npos && process_alive(pid)) found.push_back(pid);
  }
  return found;
}

// The journal without its attempts column: a resubmitted evaluation counts one attempt more.
std::vector<std::string> journal_without_attempts(const std::filesystem::path& run) {
  std::vector<std::string> lines = sorted_journal(run);
  for (std::string& line : lines) {
    std::size_t comma = 0;
    for (int i = 0; i < 3; ++i) comma = line.find(',', comma) + 1;
    line.erase(comma, line.find(',', comma) - comma);
  }
  return lines;
}

void expect_same_results(const std::filesystem::path& expected, const std::filesystem::path& actual) {
  EXPECT_EQ(generations_without_wall_time(expected), generations_without_wall_time(actual));
  EXPECT_EQ(journal_without_attempts(expected), journal_without_attempts(actual));
  EXPECT_EQ(read_text(expected / "best.toml"), read_text(actual / "best.toml"));
}

ExitStatus wait_for(ChildProcess& child, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (auto status = child.poll()) return *status;
    if (Clock::now() > deadline) return child.kill();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(ga_slurm, ASmallEvolutionEqualsTheLocalRun) {
  GA_REQUIRE_SLURM_CLUSTER();
  TempDir dir;
  SphereRun setup;
  setup.population = 8;
  setup.generations = 3;
  const auto config = write_slurm_config(dir.path(), setup);
  const ProgramRun local = run_program(evolve_command(config, dir.path() / "local", 2), dir.path(), 60);
  ASSERT_TRUE(local.exit.success()) << local.output;
  const auto run = dir.path() / "slurm";
  const ProgramRun slurm = run_program(slurm_command(config, run), dir.path(), 60);
  ASSERT_TRUE(slurm.exit.success()) << slurm.output;
  EXPECT_NE(slurm.output.find("slurm, 4 evaluations per task"), std::string::npos) << slurm.output;

  EXPECT_EQ(generations_without_wall_time(dir.path() / "local"), generations_without_wall_time(run));
  EXPECT_EQ(sorted_journal(dir.path() / "local"), sorted_journal(run)) << "same evaluations, same fitness, same attempts";
  EXPECT_EQ(read_text(dir.path() / "local" / "best.toml"), read_text(run / "best.toml"));
  // One array job per generation: 8 new genomes in 2 tasks first.
  EXPECT_TRUE(std::filesystem::exists(run / "slurm" / "submission-001-0.log"));
  EXPECT_TRUE(std::filesystem::exists(run / "slurm" / "submission-001-1.log"));
  EXPECT_FALSE(std::filesystem::exists(run / "slurm" / "submission-001-2.log"));
  EXPECT_TRUE(std::filesystem::exists(run / "slurm" / "submission-003.toml"));
  EXPECT_FALSE(std::filesystem::exists(run / "slurm" / "submission-004.toml")) << "nothing resubmitted";
  EXPECT_EQ(read_lines(run / "slurm" / "jobs.txt").size(), 3u);
}

TEST(ga_slurm, ATaskCancelledMidRunIsResubmitted) {
  GA_REQUIRE_SLURM_CLUSTER();
  TempDir dir;
  SphereRun setup;
  setup.population = 8;
  setup.generations = 2;
  setup.sleep_ms = 750;  // 3 s per array task: time to cancel one while it runs
  const auto config = write_slurm_config(dir.path(), setup);
  ASSERT_TRUE(run_program(evolve_command(config, dir.path() / "local", 2), dir.path(), 60).exit.success());

  const auto run = dir.path() / "slurm";
  auto coordinator = ChildProcess::spawn({slurm_command(config, run), {}, dir.path() / "slurm.log", false, false});
  ASSERT_TRUE(coordinator.ok()) << coordinator.error().message();
  // The first task, once its batch step has opened its log: a task cancelled while slurmctld
  // still launches it can run to the end all the same.
  const auto first_task_log = run / "slurm" / "submission-001-0.log";
  std::string cancelled;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (cancelled.empty() && Clock::now() < deadline) {
    std::istringstream lines(squeue(dir.path(), "%i %T"));
    for (std::string id, state; lines >> id >> state;) {
      if (state == "RUNNING" && id.ends_with("_0") && std::filesystem::exists(first_task_log)) {
        cancelled = id;
        break;
      }
    }
    if (cancelled.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_FALSE(cancelled.empty()) << "the first array task did not start within 20 s";
  ASSERT_TRUE(run_program({"scancel", cancelled}, dir.path(), 20).exit.success());

  const ExitStatus exit = wait_for(*coordinator, 60);
  const std::string output = read_text(dir.path() / "slurm.log");
  ASSERT_TRUE(exit.success()) << exit.describe() << "\n" << output;
  EXPECT_NE(output.find("slurm task " + cancelled + " ended CANCELLED"), std::string::npos)
      << output << "\n" << first_task_log.filename().string() << ":\n" << read_text(first_task_log);
  EXPECT_NE(output.find("resubmitting them"), std::string::npos) << output;
  EXPECT_TRUE(std::filesystem::exists(run / "slurm" / "submission-002.toml")) << "the lost share went out again";
  expect_same_results(dir.path() / "local", run);
  std::size_t resubmitted = 0;
  for (const std::string& line : read_lines(run / "evaluations.csv")) resubmitted += line.find(",ok,2,") != std::string::npos;
  EXPECT_GE(resubmitted, 1u) << "the cancelled evaluations count a second attempt";
}

TEST(ga_slurm, AStuckEvaluationHitsItsTimeLimitAndIsScored) {
  GA_REQUIRE_SLURM_CLUSTER();
  TempDir dir;
  SphereRun setup;
  setup.population = 6;
  setup.generations = 2;
  setup.timeout_s = 0.5;
  setup.fault = "hang";  // it also starts a child in its process group that never ends
  setup.fault_on = "gen-000/ind-002";
  const auto run = dir.path() / "slurm";
  const ProgramRun result = run_program(slurm_command(write_slurm_config(dir.path(), setup), run), dir.path(), 60);
  ASSERT_TRUE(result.exit.success()) << result.output;
  EXPECT_EQ(read_lines(run / "generations.csv").size(), 3u) << "both generations ran";
  std::string line;
  for (const std::string& entry : read_lines(run / "evaluations.csv")) {
    if (entry.rfind("0,2,", 0) == 0) line = entry;
  }
  EXPECT_EQ(line.rfind("0,2,failed,2,1000.0,", 0), 0u) << line;
  EXPECT_NE(line.find("timed out after 0.5 s"), std::string::npos) << line;
  EXPECT_NE(result.output.find("gen 0 ind 002: failed 2 time(s)"), std::string::npos) << result.output;
  EXPECT_TRUE(survivors(pids_below(run, "pids.txt"), 2.0).empty()) << "the hung evaluation and its child were killed";
}

TEST(ga_slurm, CtrlCCancelsEveryJobLeavesNoProcessAndResumesLocally) {
  GA_REQUIRE_SLURM_CLUSTER();
  TempDir dir;
  SphereRun setup;
  setup.population = 8;
  setup.generations = 3;
  setup.sleep_ms = 300;
  const auto config = write_slurm_config(dir.path(), setup);
  ASSERT_TRUE(run_program(evolve_command(config, dir.path() / "local", 2), dir.path(), 60).exit.success());

  const auto run = dir.path() / "slurm";
  auto coordinator = ChildProcess::spawn({slurm_command(config, run), {}, dir.path() / "slurm.log", false, false});
  ASSERT_TRUE(coordinator.ok()) << coordinator.error().message();
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (read_lines(run / "evaluations.csv").size() < 2 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(read_lines(run / "evaluations.csv").size(), 2u) << "no evaluation finished within 30 s";
  ASSERT_FALSE(squeue(dir.path(), "%i").empty()) << "interrupted while its job is in the queue";
  coordinator->send(SIGINT);
  const ExitStatus exit = wait_for(*coordinator, 60);
  const std::string output = read_text(dir.path() / "slurm.log");
  EXPECT_EQ(exit.code, 128 + SIGINT) << exit.describe() << "\n" << output;
  EXPECT_NE(output.find("stopped: interrupted"), std::string::npos) << output;

  EXPECT_EQ(squeue(dir.path(), "%i %T"), "") << "no job left queued or running";
  EXPECT_TRUE(survivors(pids_below(run, "pids.txt"), 2.0).empty()) << "no evaluation left running";
  EXPECT_TRUE(processes_naming(run).empty()) << "no worker or job step left";

  const ProgramRun resumed = run_program({evolve_program(), "--resume", run.string(), "--workers", "2"}, dir.path(), 60);
  ASSERT_TRUE(resumed.exit.success()) << resumed.output;
  expect_same_results(dir.path() / "local", run);
}

}  // namespace
}  // namespace gaitforge::ga
