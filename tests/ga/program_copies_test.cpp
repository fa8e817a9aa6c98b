// gaitforge-evolve evaluates with copies of its programs taken when the run starts, so the
// originals may be rebuilt, replaced or deleted during the run (here in a copy of the build's
// bin/, never the build itself).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "test_support.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;
using Clock = std::chrono::steady_clock;

TEST(ga_program_copies, ProgramsGoneMidRunFailNoEvaluationAndResumeKeepsTheRunsCopies) {
  const std::filesystem::path build_bin = GAITFORGE_BIN_DIR;
  if (!std::filesystem::exists(build_bin / "gaitforge-server") || !std::filesystem::exists(build_bin / "gaitforge-agent")) {
    GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
  }
  TempDir dir;
  const auto bin = dir.path() / "bin";
  std::filesystem::create_directories(bin);
  for (const char* name : {"gaitforge-evolve", "gaitforge-trial", "gaitforge-server", "gaitforge-agent"}) {
    std::filesystem::copy_file(build_bin / name, bin / name);
  }
  const auto run = dir.path() / "run";
  const auto log = dir.path() / "evolve.log";
  auto evolve = ChildProcess::spawn({{(bin / "gaitforge-evolve").string(), "--config",
                                      std::string(GAITFORGE_SOURCE_DIR) + "/configs/ga/paper.toml", "--out", run.string(),
                                      "--population", "8", "--generations", "3", "--trial", "0.3", "--workers", "2"},
                                     {}, log, false, true});
  ASSERT_TRUE(evolve.ok()) << evolve.error().message();

  // Once the first evaluation is in, the originals go: the trial deleted, the server and agent
  // replaced by files that cannot run (what a linker leaves while it writes: "Permission denied").
  const auto journal = run / "evaluations.csv";
  for (const auto deadline = Clock::now() + std::chrono::seconds(60);
       read_lines(journal).size() < 2 && evolve->running() && Clock::now() < deadline;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const std::size_t before = read_lines(journal).size();
  ASSERT_GE(before, 2u) << read_text(log);
  std::filesystem::remove(bin / "gaitforge-trial");
  for (const char* name : {"gaitforge-server", "gaitforge-agent"}) {
    std::filesystem::remove(bin / name);
    write_text(bin / name, "not a program\n");
  }

  std::optional<ExitStatus> exit;
  for (const auto deadline = Clock::now() + std::chrono::seconds(120); !(exit = evolve->poll()) && Clock::now() < deadline;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(exit) << "gaitforge-evolve did not finish in 120 s";
  ASSERT_TRUE(exit->success()) << exit->describe() << "\n" << read_text(log);
  const auto lines = read_lines(journal);
  EXPECT_GT(lines.size(), before) << "no evaluation ran after the originals went";
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_NE(lines[i].find(",ok,"), std::string::npos) << lines[i];
  EXPECT_NE(read_text(log).find("copied from " + bin.string() + " to " + (run / "bin").string()), std::string::npos)
      << read_text(log);

  // A resumed run evaluates with the copies it took at its start, not with what bin/ holds now.
  const ProgramRun resumed = run_program({(bin / "gaitforge-evolve").string(), "--resume", run.string()}, dir.path(), 60);
  ASSERT_TRUE(resumed.exit.success()) << resumed.output;
  EXPECT_NE(resumed.output.find("programs: the run's own copies in " + (run / "bin").string()), std::string::npos)
      << resumed.output;
  EXPECT_TRUE(std::filesystem::exists(run / "bin" / "gaitforge-trial"));
}

}  // namespace
}  // namespace gaitforge::ga
