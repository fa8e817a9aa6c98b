// Child processes and the local executor: exit statuses, process groups killed whole, timeouts,
// retries with the same command.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "gaitforge/ga/local_executor.hpp"
#include "gaitforge/ga/process.hpp"
#include "test_support.hpp"

namespace gaitforge::ga {
namespace {

using test::pids_below;
using test::read_text;
using test::survivors;
using test::TempDir;

ExitStatus wait_for(ChildProcess& child) {
  for (;;) {
    if (auto exit = child.poll()) return *exit;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

ChildProcess spawn_shell(const std::string& script, bool own_group, const std::filesystem::path& output = {}) {
  auto child = ChildProcess::spawn({{"/bin/sh", "-c", script}, {}, output, false, own_group});
  EXPECT_TRUE(child.ok()) << child.error().message();
  return std::move(*child);
}

TEST(ga_process, ReportsExitCodesSignalsAndExecFailures) {
  ChildProcess three = spawn_shell("exit 3", true);
  EXPECT_EQ(wait_for(three).describe(), "exit code 3");
  ChildProcess killed = spawn_shell("kill -SEGV $$", true);
  const ExitStatus segv = wait_for(killed);
  EXPECT_EQ(segv.signal, SIGSEGV);
  EXPECT_FALSE(segv.success());
  auto missing = ChildProcess::spawn({{"/nonexistent/program"}, {}, {}, false, true});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(), "cannot run '/nonexistent/program': No such file or directory");
}

TEST(ga_process, OutputGoesToTheLogInTheWorkingFolder) {
  TempDir dir;
  auto child = ChildProcess::spawn({{"/bin/sh", "-c", "pwd; echo oops >&2"}, dir.path(), dir.path() / "log.txt", false, true});
  ASSERT_TRUE(child.ok());
  EXPECT_TRUE(wait_for(*child).success());
  EXPECT_EQ(read_text(dir.path() / "log.txt"), dir.path().string() + "\noops\n");
}

TEST(ga_process, KillingAGroupLeavesNothingBehind) {
  TempDir dir;
  const std::string pids = (dir.path() / "pids.txt").string();
  ChildProcess hanging = spawn_shell("sleep 600 & echo $! >> " + pids + "; echo $$ >> " + pids + "; wait", true);
  while (pids_below(dir.path(), "pids.txt").size() < 2) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  hanging.kill();
  EXPECT_TRUE(survivors(pids_below(dir.path(), "pids.txt"), 2.0).empty());
}

TEST(ga_process, ALeaderThatExitsTakesItsGroupAlong) {
  TempDir dir;
  const std::string pids = (dir.path() / "pids.txt").string();
  ChildProcess leader = spawn_shell("sleep 600 & echo $! >> " + pids + "; exit 0", true);
  EXPECT_TRUE(wait_for(leader).success());
  const auto started = pids_below(dir.path(), "pids.txt");
  ASSERT_EQ(started.size(), 1u);
  EXPECT_TRUE(survivors(started, 2.0).empty());
}

TEST(ga_process, StopEscalatesToSigkill) {
  ChildProcess stubborn = spawn_shell("trap '' TERM; while :; do sleep 0.05; done", false);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(stubborn.stop(std::chrono::milliseconds(200)).signal, SIGKILL);
}

std::vector<EvaluationTask> shell_tasks(const TempDir& dir, const std::vector<std::string>& scripts) {
  std::vector<EvaluationTask> tasks;
  for (std::size_t i = 0; i < scripts.size(); ++i) {
    const std::filesystem::path work = dir.path() / ("task-" + std::to_string(i));
    std::filesystem::create_directories(work);
    tasks.push_back({{"/bin/sh", "-c", scripts[i]}, work, work / "fitness.toml", work / "log.txt"});
  }
  return tasks;
}

TEST(ga_local_executor, RetriesOnceThenGivesTheReason) {
  TempDir dir;
  const auto tasks = shell_tasks(dir, {
      "echo 'fitness = 1.5' > fitness.toml",
      // Fails the first time only.
      "if [ -e tried ]; then echo 2.5 > fitness.toml; else touch tried; exit 1; fi",
      "echo 'broken' >&2; exit 7",
      "sleep 600",
  });
  LocalExecutor executor({2, 0.3, 1}, [] { return false; });
  std::vector<EvaluationOutcome> outcomes(tasks.size());
  ASSERT_TRUE(executor.run(tasks, [&](std::size_t task, const EvaluationOutcome& outcome) { outcomes[task] = outcome; }));
  EXPECT_EQ(outcomes[0].fitness, 1.5);
  EXPECT_EQ(outcomes[0].attempts, 1);
  EXPECT_EQ(outcomes[1].fitness, 2.5);
  EXPECT_EQ(outcomes[1].attempts, 2);
  EXPECT_FALSE(outcomes[2].fitness);
  EXPECT_EQ(outcomes[2].attempts, 2);
  EXPECT_EQ(outcomes[2].failure, "exit code 7: broken");
  EXPECT_FALSE(outcomes[3].fitness);
  EXPECT_EQ(outcomes[3].failure, "timed out after 0.3 s");
  EXPECT_NE(read_text(tasks[3].log_file).find("== attempt 2 failed: timed out"), std::string::npos);
}

TEST(ga_local_executor, AStopAbandonsRunningTasksWithoutStrays) {
  TempDir dir;
  const auto tasks = shell_tasks(dir, {"sleep 600 & echo $! > pids.txt; wait", "echo $$ > pids.txt; sleep 600"});
  // Stops once both tasks are under way.
  LocalExecutor executor({2, 60, 1}, [&] { return pids_below(dir.path(), "pids.txt").size() >= 2; });
  std::size_t reported = 0;
  EXPECT_FALSE(executor.run(tasks, [&](std::size_t, const EvaluationOutcome&) { ++reported; }));
  EXPECT_EQ(reported, 0u);
  EXPECT_TRUE(survivors(pids_below(dir.path(), "pids.txt"), 2.0).empty());
}

}  // namespace
}  // namespace gaitforge::ga
