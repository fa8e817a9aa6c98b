// gaitforge-trial on a worker's kept server: the same fitness bytes as on a server of its own,
// whatever ran before, and a dead or hung kept server replaced without failing the trial.
#include <signal.h>
#include <stdlib.h>

#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

class KeptServerTrials : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string bin = GAITFORGE_BIN_DIR;
    if (!std::filesystem::exists(bin + "/gaitforge-server") || !std::filesystem::exists(bin + "/gaitforge-agent")) {
      GTEST_SKIP() << "gaitforge-server and gaitforge-agent are not built";
    }
    // The kept servers' folders go below this test's own folder.
    ::setenv("XDG_RUNTIME_DIR", dir_.path().c_str(), 1);
    ::unsetenv("GAITFORGE_WORKER");
  }
  void TearDown() override {
    for (const pid_t pid : kept_pids()) ::kill(pid, SIGKILL);
    ::unsetenv("XDG_RUNTIME_DIR");
  }

  // The fitness file's bytes of one walking trial; `worker` empty: a server of its own.
  std::string trial(const std::string& gait, std::uint64_t seed, const std::string& worker, std::string* output = nullptr,
                    double startup_timeout_s = 20) {
    const auto fitness = dir_.path() / ("fitness-" + std::to_string(count_++) + ".toml");
    std::vector<std::string> argv{std::string(GAITFORGE_BIN_DIR) + "/gaitforge-trial", "--params",
                                  std::string(GAITFORGE_SOURCE_DIR) + "/configs/gaits/" + gait, "--fitness-out",
                                  fitness.string(), "--seed", std::to_string(seed), "--startup-timeout",
                                  std::to_string(startup_timeout_s)};
    if (worker.empty()) argv.emplace_back("--fresh-server");
    else argv.insert(argv.end(), {"--worker", worker});
    const ProgramRun run = run_program(argv, dir_.path(), 100);
    EXPECT_TRUE(run.exit.success()) << run.output;
    if (output != nullptr) *output = run.output;
    return read_text(fitness);
  }

  // The pids the kept servers' state files name.
  std::vector<pid_t> kept_pids() const {
    std::vector<pid_t> pids;
    const auto root = dir_.path() / "gaitforge-kept-servers";
    if (!std::filesystem::exists(root)) return pids;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().filename() != "state") continue;
      std::ifstream in(entry.path());
      pid_t pid = 0;
      if (in >> pid && pid > 0) pids.push_back(pid);
    }
    return pids;
  }

  TempDir dir_;
  int count_ = 0;
};

TEST_F(KeptServerTrials, GiveTheFitnessBytesOfAServerOfItsOwn) {
  const std::string walk = trial("paper-ga-walk.toml", 1, "");
  const std::string table1 = trial("paper-table1.toml", 3, "");
  ASSERT_NE(walk.find("fitness = "), std::string::npos);
  // A new kept server, then the same one after another gait and seed, and after the same gait.
  EXPECT_EQ(trial("paper-ga-walk.toml", 1, "w0"), walk);
  EXPECT_EQ(trial("paper-table1.toml", 3, "w0"), table1);
  EXPECT_EQ(trial("paper-ga-walk.toml", 1, "w0"), walk);
  EXPECT_EQ(trial("paper-ga-walk.toml", 1, "w0"), walk);
  EXPECT_EQ(kept_pids().size(), 1u) << "one kept server for the worker";
}

TEST_F(KeptServerTrials, ADeadOrHungKeptServerIsReplaced) {
  const std::string walk = trial("paper-ga-walk.toml", 1, "");
  EXPECT_EQ(trial("paper-ga-walk.toml", 1, "w1"), walk);
  ASSERT_EQ(kept_pids().size(), 1u);
  const pid_t first = kept_pids().front();
  ::kill(first, SIGKILL);
  ASSERT_TRUE(survivors({first}, 5).empty());
  EXPECT_EQ(trial("paper-ga-walk.toml", 1, "w1"), walk);
  ASSERT_EQ(kept_pids().size(), 1u);
  const pid_t second = kept_pids().front();
  EXPECT_NE(second, first);
  ::kill(second, SIGSTOP);
  std::string output;
  EXPECT_EQ(trial("paper-ga-walk.toml", 1, "w1", &output, 1), walk);
  EXPECT_NE(output.find("did not answer; it is replaced"), std::string::npos) << output;
  EXPECT_TRUE(survivors({second}, 5).empty()) << "the hung server was killed";
  EXPECT_EQ(trial("paper-ga-walk.toml", 1, "w1"), walk);
}

}  // namespace
}  // namespace gaitforge::ga
