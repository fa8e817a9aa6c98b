// The gaitforge-server program: the contract line, signals, flags and config errors.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tcp_client.hpp"

namespace gaitforge::server::testing {
namespace {

struct Child {
  pid_t pid = -1;
  int out = -1;  // stdout
  int err = -1;  // stderr
};

Child spawn(std::vector<std::string> args) {
  args.insert(args.begin(), GAITFORGE_BIN_DIR "/gaitforge-server");
  int out[2];
  int err[2];
  EXPECT_EQ(pipe(out), 0);
  EXPECT_EQ(pipe(err), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], 1);
    dup2(err[1], 2);
    close(out[0]);
    close(err[0]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out[1]);
  close(err[1]);
  return {pid, out[0], err[0]};
}

std::string read_line(int fd) {
  std::string line;
  char c = 0;
  while (read(fd, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = read(fd, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(ServerProgram, PrintsItsPortsFirstEvenWhenQuietAndEndsCleanlyOnSigterm) {
  Child child = spawn({"--sync", "--agent-port", "0", "--server-port", "0", "--quiet"});
  const std::string line = read_line(child.out);
  unsigned agent_port = 0;
  unsigned monitor_port = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "listening agent=%u monitor=%u", &agent_port, &monitor_port), 2) << line;
  {
    TcpClient agent(static_cast<std::uint16_t>(agent_port));
    agent.send_frame("(scene rsg/agent/nao/nao.rsg)");
    EXPECT_TRUE(agent.receive().has_value());
    TcpClient monitor(static_cast<std::uint16_t>(monitor_port));
    EXPECT_TRUE(monitor.receive().has_value());
  }
  kill(child.pid, SIGTERM);
  EXPECT_EQ(wait_exit(child.pid), 0);
  EXPECT_EQ(read_all(child.out), "");  // nothing but the contract line on stdout
}

TEST(ServerProgram, MaxTimeEndsTheRun) {
  Child child = spawn({"--no-realtime", "--agent-port", "0", "--server-port", "0", "--max-time", "1"});
  ASSERT_EQ(read_line(child.out).rfind("listening agent=", 0), 0u);
  EXPECT_EQ(wait_exit(child.pid), 0);
}

TEST(ServerProgram, AConfigErrorNamesFileLineAndKey) {
  const std::string path = ::testing::TempDir() + "bad-server.toml";
  std::ofstream(path) << "[rules]\nreferee = true\nhalf_time = 300\n";
  Child child = spawn({"--config", path, "--agent-port", "0", "--server-port", "0"});
  const std::string err = read_all(child.err);
  EXPECT_EQ(wait_exit(child.pid), 2);
  EXPECT_NE(err.find(path + ":3: [rules] half_time: unknown key"), std::string::npos) << err;
}

TEST(ServerProgram, VersionAndATakenPort) {
  Child version = spawn({"--version"});
  EXPECT_EQ(read_all(version.out).rfind("gaitforge-server ", 0), 0u);
  EXPECT_EQ(wait_exit(version.pid), 0);

  Child first = spawn({"--sync", "--agent-port", "0", "--server-port", "0"});
  unsigned agent_port = 0;
  unsigned monitor_port = 0;
  ASSERT_EQ(std::sscanf(read_line(first.out).c_str(), "listening agent=%u monitor=%u", &agent_port, &monitor_port), 2);
  Child second = spawn({"--sync", "--agent-port", std::to_string(agent_port), "--server-port", "0"});
  const std::string err = read_all(second.err);
  EXPECT_EQ(wait_exit(second.pid), 1);
  EXPECT_NE(err.find("agent port " + std::to_string(agent_port)), std::string::npos) << err;
  kill(first.pid, SIGINT);
  EXPECT_EQ(wait_exit(first.pid), 0);
}

}  // namespace
}  // namespace gaitforge::server::testing
