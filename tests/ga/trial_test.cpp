// gaitforge-trial against stand-ins for the server and agent that follow (or break) the contract.
#include <gtest/gtest.h>

#include <cstdlib>

#include "test_support.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

const std::string kFakes = std::string(GAITFORGE_SOURCE_DIR) + "/tests/ga/fake";

class ga_trial : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("FAKE_PIDS", (dir_.path() / "pids.txt").c_str(), 1);
    ::setenv("FAKE_SERVER_ARGS", (dir_.path() / "server-args.txt").c_str(), 1);
    ::setenv("FAKE_AGENT_ARGS", (dir_.path() / "agent-args.txt").c_str(), 1);
    modes("normal", "normal");
    write_text(dir_.path() / "params.toml", "[genes]\nA1 = 1.0\n");
  }
  void TearDown() override {
    EXPECT_TRUE(survivors(pids_below(dir_.path(), "pids.txt"), 2.0).empty()) << "no server or agent left running";
  }

  void modes(const char* server, const char* agent) {
    ::setenv("FAKE_SERVER_MODE", server, 1);
    ::setenv("FAKE_AGENT_MODE", agent, 1);
  }

  ProgramRun trial(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{std::string(GAITFORGE_BIN_DIR) + "/gaitforge-trial", "--params",
                                  (dir_.path() / "params.toml").string(), "--fitness-out", fitness().string(),
                                  "--seed", "7", "--server", kFakes + "/fake_server.sh", "--agent", kFakes + "/fake_agent.sh"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return run_program(argv, dir_.path(), 30);
  }

  std::filesystem::path fitness() const { return dir_.path() / "fitness.toml"; }
  std::string args_of(const char* who) const { return read_text(dir_.path() / (std::string(who) + "-args.txt")); }

  TempDir dir_;
};

TEST_F(ga_trial, RunsTheAgentAgainstTheServersPortsAndLeavesTheFitness) {
  const ProgramRun run = trial({"--trace-out", (dir_.path() / "trace.csv").string()});
  ASSERT_TRUE(run.exit.success()) << run.output;
  EXPECT_EQ(read_text(fitness()), "fitness = 1.25\n");
  EXPECT_EQ(args_of("server"), "--sync --agent-port 0 --server-port 0 --no-referee --seed 7 --quiet\n");
  EXPECT_EQ(args_of("agent"), "--port 3100 --monitor-port 3200 --params " + (dir_.path() / "params.toml").string() +
                                  " --fitness-out " + fitness().string() + " --trace-out " +
                                  (dir_.path() / "trace.csv").string() + " --seed 7\n");
}

// The default type 0 adds nothing (above); another is the agent's --type, and a type past 4 is refused.
TEST_F(ga_trial, ARobotTypeIsPassedToTheAgent) {
  const ProgramRun run = trial({"--robot-type", "4"});
  ASSERT_TRUE(run.exit.success()) << run.output;
  EXPECT_EQ(args_of("agent"), "--port 3100 --monitor-port 3200 --params " + (dir_.path() / "params.toml").string() +
                                  " --fitness-out " + fitness().string() + " --seed 7 --type 4\n");
  EXPECT_FALSE(trial({"--robot-type", "5"}).exit.success());
}

TEST_F(ga_trial, MonitorLogIsPassedToTheServer) {
  const std::string log = (dir_.path() / "trial.monitor.log").string();
  const ProgramRun run = trial({"--monitor-log", log});
  ASSERT_TRUE(run.exit.success()) << run.output;
  EXPECT_EQ(args_of("server"), "--sync --agent-port 0 --server-port 0 --no-referee --seed 7 --quiet --monitor-log " + log + "\n");
}

// A worker named by the local executor keeps only our own server: another --server is started
// per trial as before, with the same flags.
TEST_F(ga_trial, AnotherServerIsNotKeptForTheWorker) {
  ::setenv("GAITFORGE_WORKER", "w-other-server", 1);
  const ProgramRun run = trial();
  ::unsetenv("GAITFORGE_WORKER");
  ASSERT_TRUE(run.exit.success()) << run.output;
  EXPECT_EQ(args_of("server"), "--sync --agent-port 0 --server-port 0 --no-referee --seed 7 --quiet\n");
}

TEST_F(ga_trial, AServerIgnoringSigtermIsKilled) {
  modes("stubborn", "normal");
  const ProgramRun run = trial();
  EXPECT_TRUE(run.exit.success()) << run.output;
}

TEST_F(ga_trial, FailuresExitNonZeroWithAClearMessage) {
  struct Case {
    const char* server;
    const char* agent;
    std::string message;
  };
  const Case cases[] = {
      {"die", "normal", "the server exited before printing its ports (exit code 4)"},
      {"garbage", "normal", "the server's first line is not 'listening agent=<port> monitor=<port>': 'hello there'"},
      {"silent", "normal", "the server printed no ports within 0.3 s"},
      {"normal", "fail", "the agent failed: exit code 2"},
      {"normal", "hang", "the trial did not finish within 0.5 s"},
      {"normal", "nofile", "the agent exited 0 but left no fitness file"},
  };
  for (const Case& c : cases) {
    modes(c.server, c.agent);
    std::filesystem::remove(fitness());
    const ProgramRun run = trial({"--startup-timeout", "0.3", "--timeout", "0.5"});
    EXPECT_EQ(run.exit.code, 1) << c.server << "/" << c.agent;
    EXPECT_NE(run.output.find("gaitforge-trial: " + c.message), std::string::npos) << run.output;
  }
}

TEST_F(ga_trial, MissingProgramsAreNamed) {
  const ProgramRun run = run_program({std::string(GAITFORGE_BIN_DIR) + "/gaitforge-trial", "--params", "p", "--fitness-out", "f",
                                      "--server", "/nonexistent/gaitforge-server"},
                                     dir_.path(), 10);
  EXPECT_EQ(run.exit.code, 1);
  EXPECT_NE(run.output.find("server: cannot run '/nonexistent/gaitforge-server': No such file or directory"), std::string::npos)
      << run.output;
}

}  // namespace
}  // namespace gaitforge::ga
