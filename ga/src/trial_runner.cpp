#include "gaitforge/ga/trial_runner.hpp"

#include <poll.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <regex>
#include <string>

#include <fmt/format.h>

#include "gaitforge/ga/process.hpp"

namespace gaitforge::ga {
namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Reads what is there within `wait_ms`; false once the writer has closed the pipe.
bool read_some(int fd, std::string& into, int wait_ms) {
  pollfd watch{fd, POLLIN, 0};
  if (::poll(&watch, 1, wait_ms) <= 0) return true;
  char buffer[4096];
  const ssize_t got = ::read(fd, buffer, sizeof buffer);
  if (got <= 0) return false;
  into.append(buffer, static_cast<std::size_t>(got));
  return true;
}

// A descriptor that becomes readable when a child ends (pidfd, Linux 5.3), so that the end of a
// trial is seen as it happens rather than at the next poll tick. Invalid (-1) where the kernel
// has none: callers then fall back to polling.
class ExitWatch {
 public:
  explicit ExitWatch(pid_t pid) : fd_(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0))) {}
  ExitWatch(const ExitWatch&) = delete;
  ExitWatch& operator=(const ExitWatch&) = delete;
  ~ExitWatch() {
    if (fd_ >= 0) ::close(fd_);
  }
  int fd() const { return fd_; }

 private:
  int fd_;
};

// SIGTERM, then SIGKILL if it lingers past `grace`; reaped either way.
void stop_child(ChildProcess& child, const ExitWatch& watch, std::chrono::milliseconds grace) {
  child.send(SIGTERM);
  if (watch.fd() >= 0) {
    pollfd ended{watch.fd(), POLLIN, 0};
    ::poll(&ended, 1, static_cast<int>(grace.count()));
    (void)child.poll();
  }
  child.stop(grace);
}

struct Ports {
  int agent;
  int monitor;
};

Expected<Ports> await_ports(ChildProcess& server, double timeout_s, const std::function<bool()>& stop_requested) {
  static const std::regex kLine(R"(^listening agent=(\d+) monitor=(\d+)\s*$)");
  const auto deadline = after(timeout_s);
  std::string output;
  while (output.find('\n') == std::string::npos) {
    if (stop_requested()) return Error{"stopped by a signal"};
    if (Clock::now() >= deadline) return Error{fmt::format("the server printed no ports within {} s", timeout_s)};
    if (!read_some(server.stdout_fd(), output, 20)) {
      const ExitStatus exit = server.kill();
      return Error{"the server exited before printing its ports (" + exit.describe() + ")"};
    }
  }
  const std::string line = output.substr(0, output.find('\n'));
  std::smatch match;
  if (!std::regex_match(line, match, kLine)) return Error{"the server's first line is not 'listening agent=<port> monitor=<port>': '" + line + "'"};
  return Ports{std::stoi(match[1]), std::stoi(match[2])};
}

}  // namespace

Status run_trial(const TrialRequest& request, const std::function<bool()>& stop_requested) {
  std::vector<std::string> server_argv{request.server.string(), "--sync", "--agent-port", "0", "--server-port", "0",
                                       "--no-referee", "--seed", std::to_string(request.seed), "--quiet"};
  if (!request.monitor_log.empty()) server_argv.insert(server_argv.end(), {"--monitor-log", request.monitor_log.string()});
  auto server = ChildProcess::spawn({server_argv, {}, {}, true, false});
  if (!server) return Error{fmt::format("server: {}", server.error().message())};
  auto ports = await_ports(*server, request.startup_timeout_s, stop_requested);
  if (!ports) return ports.error();

  std::vector<std::string> agent_argv{request.agent.string(), "--port", std::to_string(ports->agent),
                                      "--monitor-port", std::to_string(ports->monitor), "--params", request.params.string(),
                                      "--fitness-out", request.fitness_out.string()};
  if (!request.trace_out.empty()) {
    agent_argv.insert(agent_argv.end(), {"--trace-out", request.trace_out.string()});
  }
  agent_argv.insert(agent_argv.end(), {"--seed", std::to_string(request.seed)});
  auto agent = ChildProcess::spawn({agent_argv, {}, {}, false, false});
  if (!agent) return Error{fmt::format("agent: {}", agent.error().message())};
  const ExitWatch agent_exit(agent->pid());
  const ExitWatch server_exit(server->pid());

  const auto deadline = after(request.timeout_s);
  std::optional<Error> failure;
  bool server_output_open = true;
  for (;;) {
    if (auto exit = agent->poll()) {
      if (!exit->success()) failure = Error{"the agent failed: " + exit->describe()};
      break;
    }
    if (auto exit = server->poll()) {
      failure = Error{"the server exited during the trial (" + exit->describe() + ")"};
      break;
    }
    if (stop_requested()) {
      failure = Error{"stopped by a signal"};
      break;
    }
    if (Clock::now() >= deadline) {
      failure = Error{fmt::format("the trial did not finish within {} s", request.timeout_s)};
      break;
    }
    // Sleep until the agent ends or the server writes; its stdout is drained so that it never
    // blocks on a full pipe, and passed on to our stderr. A signal ends the wait early.
    pollfd watch[2];
    nfds_t count = 0;
    if (server_output_open) watch[count++] = {server->stdout_fd(), POLLIN, 0};
    if (agent_exit.fd() >= 0) watch[count++] = {agent_exit.fd(), POLLIN, 0};
    ::poll(watch, count, agent_exit.fd() >= 0 ? 50 : 10);
    if (server_output_open && watch[0].revents != 0) {
      std::string output;
      server_output_open = read_some(server->stdout_fd(), output, 0);
      if (!output.empty()) std::fputs(output.c_str(), stderr);
    }
  }
  agent->kill();
  // Stopped by PID, never by killsim.
  stop_child(*server, server_exit, std::chrono::milliseconds(2000));
  if (failure) return *failure;
  if (!std::filesystem::exists(request.fitness_out)) {
    return Error{"the agent exited 0 but left no fitness file " + request.fitness_out.string()};
  }
  return success();
}

}  // namespace gaitforge::ga
