#include "gaitforge/ga/trial_runner.hpp"

#include <poll.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <regex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gaitforge/ga/kept_server.hpp"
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

// What the agent runs against: the server's ports and how to see it end.
struct ServerSide {
  Ports ports;
  int exit_fd = -1;                                     // readable once the server ended, or -1
  std::function<std::optional<std::string>()> ended;    // how it ended, once it has
  ChildProcess* output = nullptr;                       // a server of ours whose stdout we drain
};

// Runs the agent against `server` until it exits; a failure names what went wrong.
Status run_agent(const TrialRequest& request, const ServerSide& server, const std::function<bool()>& stop_requested) {
  std::vector<std::string> agent_argv{request.agent.string(), "--port", std::to_string(server.ports.agent),
                                      "--monitor-port", std::to_string(server.ports.monitor), "--params", request.params.string(),
                                      "--fitness-out", request.fitness_out.string()};
  if (!request.trace_out.empty()) {
    agent_argv.insert(agent_argv.end(), {"--trace-out", request.trace_out.string()});
  }
  agent_argv.insert(agent_argv.end(), {"--seed", std::to_string(request.seed)});
  if (request.robot_type != 0) agent_argv.insert(agent_argv.end(), {"--type", std::to_string(request.robot_type)});
  auto agent = ChildProcess::spawn({agent_argv, {}, {}, false, false});
  if (!agent) return Error{fmt::format("agent: {}", agent.error().message())};
  const ExitWatch agent_exit(agent->pid());

  const auto deadline = after(request.timeout_s);
  std::optional<Error> failure;
  bool server_output_open = server.output != nullptr;
  for (;;) {
    if (auto exit = agent->poll()) {
      if (!exit->success()) failure = Error{"the agent failed: " + exit->describe()};
      break;
    }
    if (auto how = server.ended()) {
      failure = Error{"the server exited during the trial (" + *how + ")"};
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
    // Sleep until the agent ends or the server writes or ends; a server of ours has its stdout
    // drained so that it never blocks on a full pipe, and passed on to our stderr. A signal
    // ends the wait early.
    pollfd watch[3];
    nfds_t count = 0;
    if (server_output_open) watch[count++] = {server.output->stdout_fd(), POLLIN, 0};
    if (agent_exit.fd() >= 0) watch[count++] = {agent_exit.fd(), POLLIN, 0};
    if (server.exit_fd >= 0) watch[count++] = {server.exit_fd, POLLIN, 0};
    ::poll(watch, count, agent_exit.fd() >= 0 ? 50 : 10);
    if (server_output_open && watch[0].revents != 0) {
      std::string output;
      server_output_open = read_some(server.output->stdout_fd(), output, 0);
      if (!output.empty()) std::fputs(output.c_str(), stderr);
    }
  }
  agent->kill();
  if (failure) return *failure;
  if (!std::filesystem::exists(request.fitness_out)) {
    return Error{"the agent exited 0 but left no fitness file " + request.fitness_out.string()};
  }
  return success();
}

std::vector<std::string> server_argv(const TrialRequest& request) {
  std::vector<std::string> argv{request.server.string(), "--sync", "--agent-port", "0", "--server-port", "0", "--no-referee"};
  if (request.ground_truth_monitor) argv.emplace_back("--ground-truth-monitor");
  return argv;
}

Status run_on_fresh_server(const TrialRequest& request, const std::function<bool()>& stop_requested) {
  std::vector<std::string> argv = server_argv(request);
  argv.insert(argv.end(), {"--seed", std::to_string(request.seed), "--quiet"});
  if (!request.monitor_log.empty()) argv.insert(argv.end(), {"--monitor-log", request.monitor_log.string()});
  auto server = ChildProcess::spawn({argv, {}, {}, true, false});
  if (!server) return Error{fmt::format("server: {}", server.error().message())};
  auto ports = await_ports(*server, request.startup_timeout_s, stop_requested);
  if (!ports) return ports.error();
  const ExitWatch server_exit(server->pid());
  ChildProcess& child = *server;
  const ServerSide side{*ports, server_exit.fd(),
                        [&child]() -> std::optional<std::string> {
                          if (auto exit = child.poll()) return exit->describe();
                          return std::nullopt;
                        },
                        &child};
  const Status result = run_agent(request, side, stop_requested);
  // Stopped by PID, never by killsim.
  stop_child(*server, server_exit, std::chrono::milliseconds(2000));
  return result;
}

}  // namespace

Status run_trial(const TrialRequest& request, const std::function<bool()>& stop_requested) {
  // A monitor log belongs to one trial's server: such trials get a fresh one.
  if (request.worker_key.empty() || !request.monitor_log.empty()) return run_on_fresh_server(request, stop_requested);
  std::vector<std::string> argv = server_argv(request);
  argv.emplace_back("--quiet");
  auto kept = KeptServer::claim({request.worker_key, argv, request.seed, request.startup_timeout_s});
  if (!kept) {
    std::fprintf(stderr, "gaitforge-trial: no kept server (%s); a fresh one for this trial\n",
                 std::string(kept.error().message()).c_str());
    return run_on_fresh_server(request, stop_requested);
  }
  const KeptServer& server = *kept;
  const ServerSide side{{server.agent_port(), server.monitor_port()}, server.exit_fd(),
                        [&server]() -> std::optional<std::string> {
                          if (server.ended()) return std::string("the kept server ended");
                          return std::nullopt;
                        },
                        nullptr};
  const Status result = run_agent(request, side, stop_requested);
  if (result || stop_requested()) return result;
  // Whatever broke, the next trial gets a new server, and this one runs again on a fresh one.
  kept->discard();
  std::fprintf(stderr, "gaitforge-trial: on the kept server: %s; once more on a fresh server\n",
               std::string(result.error().message()).c_str());
  std::error_code ignored;
  std::filesystem::remove(request.fitness_out, ignored);
  return run_on_fresh_server(request, stop_requested);
}

}  // namespace gaitforge::ga
