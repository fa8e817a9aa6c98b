// Agent-sync cycles per second with one NAO under a periodic gait: stepping the sim in-process,
// the match without sockets (protocol work added), and the server over TCP with a minimal
// client; plus start-up time and peak memory of the gaitforge-server program.
#include <fcntl.h>
#include <signal.h>
#include <time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>

#include "gaitforge/nao/joints.hpp"
#include "gaitforge/sim/sim.hpp"
#include "match.hpp"
#include "tcp_client.hpp"

namespace gaitforge::server {
namespace {

constexpr std::array<const char*, 6> kLegEffectors = {"lle2", "lle3", "lle4", "lle5", "rle3", "rle4"};

// CPU time of the whole process (every thread: the server's and the client's), in microseconds.
double process_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) / 1e3;
}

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
