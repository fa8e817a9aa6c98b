// Agent-sync cycles per second with one NAO under a periodic gait: stepping the sim in-process,
// the match without sockets (protocol work added), and the server over TCP with a minimal
// client; what a cycle's bytes cost to pass between two processes, with no work on either
// side; plus start-up time and peak memory of the gaitforge-server program.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>

#include "gaitforge/nao/joints.hpp"
#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/sim/sim.hpp"
#include "match.hpp"
#include "tcp_client.hpp"

namespace gaitforge::server {
namespace {

constexpr std::array<const char*, 6> kLegEffectors = {"lle2", "lle3", "lle4", "lle5", "rle3", "rle4"};

double cpu_clock_us(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) / 1e3;
}

// CPU time of the whole process (every thread: the server's and the client's), in microseconds.
double process_cpu_us() { return cpu_clock_us(CLOCK_PROCESS_CPUTIME_ID); }

// Counters every cycle benchmark reports: the rate, and the CPU of all threads per cycle (on a
// loaded machine wall time says little; CPU time is the figure to compare).
void report(benchmark::State& state, double cpu_start_us) {
  const double cycles = static_cast<double>(state.iterations());
  state.counters["cycles/s"] = benchmark::Counter(cycles, benchmark::Counter::kIsRate);
  state.counters["all_threads_cpu_us/cycle"] = (process_cpu_us() - cpu_start_us) / cycles;
}

double gait_velocity(int cycle, int joint) {
  return 1.5 * std::sin(2.0 * M_PI * cycle / 25.0 + joint);
}

std::string gait_frame(int cycle) {
  std::string frame;
  for (std::size_t j = 0; j < kLegEffectors.size(); ++j) {
    frame += "(";
    frame += kLegEffectors[j];
    frame += " " + std::to_string(gait_velocity(cycle, static_cast<int>(j))) + ")";
  }
  return frame + "(syn)";
}

void BM_SimStepInProcess(benchmark::State& state) {
  sim::World world;
  const sim::RobotId robot = *sim::add_robot(world, 0, {Eigen::Vector3d(-13, 0, 0.4), -90});
  int cycle = 0;
  const double cpu_start = process_cpu_us();
  for (auto _ : state) {
    for (std::size_t j = 0; j < kLegEffectors.size(); ++j) {
      sim::set_joint_velocity(world, robot, *nao::joint_by_effector(kLegEffectors[j]), gait_velocity(cycle, static_cast<int>(j)));
    }
    sim::step(world);
    benchmark::DoNotOptimize(sim::read_sensors(world, robot));
    ++cycle;
  }
  report(state, cpu_start);
}
BENCHMARK(BM_SimStepInProcess)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();

void BM_MatchStepWithProtocol(benchmark::State& state) {
  Match match{Settings{}};
  const AgentId id = match.connect_agent();
  match.agent_frame(id, "(scene rsg/agent/nao/nao.rsg)");
  match.step();
  match.agent_frame(id, "(init (unum 1)(teamname bench))");
  match.step();
  int cycle = 0;
  const double cpu_start = process_cpu_us();
  for (auto _ : state) {
    match.agent_frame(id, gait_frame(cycle++));
    match.step();
    benchmark::DoNotOptimize(match.percept(id));
    if (cycle % 2 == 0) benchmark::DoNotOptimize(match.delta_monitor_frame());
  }
  report(state, cpu_start);
}
BENCHMARK(BM_MatchStepWithProtocol)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();

void BM_ServerSyncOverTcp(benchmark::State& state) {
  Settings settings = testing::test_settings(true);
  testing::RunningServer server(settings);
  testing::TcpClient agent(server.agent_port());
  agent.send_frame("(scene rsg/agent/nao/nao.rsg)");
  if (!agent.receive()) {
    state.SkipWithError("no first percept");
    return;
  }
  agent.send_frame("(init (unum 1)(teamname bench))(syn)");
  int cycle = 0;
  const double cpu_start = process_cpu_us();
  for (auto _ : state) {
    if (!agent.receive()) {
      state.SkipWithError("percept missing");
      break;
    }
    agent.send_frame(gait_frame(cycle++));
  }
  report(state, cpu_start);
}
BENCHMARK(BM_ServerSyncOverTcp)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();

// A connected pair of stream sockets: loopback TCP without Nagle, as between a trial's server
// and agent, or a Unix stream pair.
enum class Transport { loopback_tcp, unix_stream };

std::array<int, 2> connected_pair(Transport transport) {
  std::array<int, 2> fds{-1, -1};
  if (transport == Transport::unix_stream) {
    if (socketpair(AF_UNIX, SOCK_STREAM, 0, fds.data()) != 0) return {-1, -1};
    return fds;
  }
  const int listener = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(listener, 1) != 0 ||
      getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    close(listener);
    return {-1, -1};
  }
  fds[0] = socket(AF_INET, SOCK_STREAM, 0);
  if (connect(fds[0], reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) fds[1] = accept(listener, nullptr, nullptr);
  close(listener);
  const int one = 1;
  for (const int fd : fds) setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fds;
}

bool write_all(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads exactly `n` bytes, blocking; false once the peer has closed.
bool read_exact(int fd, std::size_t n, std::string& buffer) {
  buffer.resize(n);
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = read(fd, buffer.data() + got, n - got);
    if (r <= 0) return false;
    got += static_cast<std::size_t>(r);
  }
  return true;
}

double thread_cpu_us() { return cpu_clock_us(CLOCK_THREAD_CPUTIME_ID); }

double cpu_us(const rusage& usage) {
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e6 +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// The exchange of one sync-mode trial cycle, and nothing else: the "server" process sends a
// percept, works for the length of a simulation step (a spin, its CPU left out of the figure),
// reads the agent's frame, then, every second cycle, sends a monitor frame on a second socket;
// the "agent" process reads them in that order and answers each percept. The frames are a real
// cycle's (a NAO's percept and a two-cycle monitor delta under a gait, a gait frame), sent again
// every cycle, so the CPU of both processes per cycle is what two processes pay to take turns,
// whatever their own work. The step's length matters: a process that waits longer sleeps deeper.
void BM_TwoProcessCycleExchange(benchmark::State& state) {
  const auto transport = static_cast<Transport>(state.range(0));
  const double step_cpu_us = static_cast<double>(state.range(1));
  Match match{Settings{}};
  const AgentId id = match.connect_agent();
  match.agent_frame(id, "(scene rsg/agent/nao/nao.rsg)");
  match.step();
  match.agent_frame(id, "(init (unum 1)(teamname bench))");
  constexpr int kCycles = 50;
  for (int cycle = 0; cycle < kCycles; ++cycle) {
    match.agent_frame(id, gait_frame(cycle));
    match.step();
    if (cycle == kCycles - 3) match.delta_monitor_frame();
  }
  std::string percept;
  std::string monitor;
  std::string action;
  protocol::append_frame(*match.percept(id), percept);
  protocol::append_frame(match.delta_monitor_frame(), monitor);
  protocol::append_frame(gait_frame(kCycles), action);
  const std::array<int, 2> agent_link = connected_pair(transport);
  const std::array<int, 2> monitor_link = connected_pair(transport);
  if (agent_link[1] < 0 || monitor_link[1] < 0) {
    state.SkipWithError("no socket pair");
    return;
  }
  rusage children_before{};
  getrusage(RUSAGE_CHILDREN, &children_before);
  const pid_t agent = fork();
  if (agent == 0) {
    close(agent_link[0]);
    close(monitor_link[0]);
    std::string in;
    for (long cycle = 0; read_exact(agent_link[1], percept.size(), in); ++cycle) {
      if (!write_all(agent_link[1], action)) break;
      if (cycle % 2 == 1 && !read_exact(monitor_link[1], monitor.size(), in)) break;
    }
    _exit(0);
  }
  close(agent_link[1]);
  close(monitor_link[1]);
  rusage self_before{};
  getrusage(RUSAGE_SELF, &self_before);
  std::string in;
  long cycle = 0;
  double spun_us = 0;
  for (auto _ : state) {
    if (!write_all(agent_link[0], percept)) {
      state.SkipWithError("the agent process went away");
      break;
    }
    const double spin_start_us = thread_cpu_us();
    while (thread_cpu_us() - spin_start_us < step_cpu_us) {
    }
    spun_us += thread_cpu_us() - spin_start_us;
    if (!read_exact(agent_link[0], action.size(), in) ||
        (cycle % 2 == 1 && !write_all(monitor_link[0], monitor))) {
      state.SkipWithError("the agent process went away");
      break;
    }
    ++cycle;
  }
  rusage self_after{};
  getrusage(RUSAGE_SELF, &self_after);
  close(agent_link[0]);
  close(monitor_link[0]);
  int status = 0;
  waitpid(agent, &status, 0);
  rusage children_after{};
  getrusage(RUSAGE_CHILDREN, &children_after);
  const double cycles = static_cast<double>(state.iterations());
  state.counters["both_processes_cpu_us/cycle"] = (cpu_us(self_after) - cpu_us(self_before) - spun_us +
                                                   cpu_us(children_after) - cpu_us(children_before)) / cycles;
  state.counters["percept_bytes"] = static_cast<double>(percept.size());
  state.counters["monitor_bytes"] = static_cast<double>(monitor.size());
}
BENCHMARK(BM_TwoProcessCycleExchange)
    ->ArgNames({"unix", "step_us"})
    ->ArgsProduct({{static_cast<int>(Transport::loopback_tcp), static_cast<int>(Transport::unix_stream)}, {0, 230}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->UseRealTime();

long peak_rss_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// Start-up: fork/exec to the contract line on stdout. Peak RSS after 500 sync cycles with one
// robot under the gait.
double spawn_version_ms() {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    execl(GAITFORGE_BIN_DIR "/gaitforge-server", "gaitforge-server", "--version", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void BM_ProgramStartupAndPeakMemory(benchmark::State& state) {
  double startup_ms_total = 0.0;
  double version_ms_total = 0.0;
  long rss_kib = 0;
  for (auto _ : state) {
    version_ms_total += spawn_version_ms();
    int out[2];
    if (pipe(out) != 0) break;
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
      dup2(out[1], 1);
      execl(GAITFORGE_BIN_DIR "/gaitforge-server", "gaitforge-server", "--sync", "--agent-port", "0", "--server-port",
            "0", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    std::string line;
    char c = 0;
    while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
    startup_ms_total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    unsigned agent_port = 0;
    unsigned monitor_port = 0;
    if (std::sscanf(line.c_str(), "listening agent=%u monitor=%u", &agent_port, &monitor_port) == 2) {
      testing::TcpClient agent(static_cast<std::uint16_t>(agent_port));
      testing::TcpClient monitor(static_cast<std::uint16_t>(monitor_port));
      agent.send_frame("(scene rsg/agent/nao/nao.rsg)");
      for (int i = 0; i < 500 && agent.receive(); ++i) {
        agent.send_frame(i == 0 ? "(init (unum 1)(teamname bench))(syn)" : gait_frame(i));
        if (i % 2 == 0) monitor.receive(std::chrono::milliseconds(0));
      }
      rss_kib = std::max(rss_kib, peak_rss_kib(pid));
    }
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    close(out[0]);
  }
  state.counters["startup_ms"] = startup_ms_total / static_cast<double>(state.iterations());
  // The same exec and dynamic linking without serving: what start-up costs before our code runs.
  state.counters["exec_version_ms"] = version_ms_total / static_cast<double>(state.iterations());
  state.counters["peak_rss_MiB"] = static_cast<double>(rss_kib) / 1024.0;
}
BENCHMARK(BM_ProgramStartupAndPeakMemory)->Unit(benchmark::kMillisecond)->Iterations(10)->UseRealTime();

}  // namespace
}  // namespace gaitforge::server

BENCHMARK_MAIN();
