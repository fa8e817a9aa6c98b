// Agent CPU time per cycle: parse a real percept, evaluate the gait, run the joint controller and
// compose the command frame; and the monitor-frame work of a trial (every second cycle).
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/ground_truth_tracker.hpp"
#include "gaitforge/agent/trial.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace {

using namespace gaitforge;

std::vector<std::string> fixture(const std::string& name) {
  std::ifstream in(std::string(GAITFORGE_FIXTURES_DIR) + "/" + name);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The recorded standing percepts, retimed to run on and switched to PlayOn so the agent walks.
std::vector<std::string> walking_percepts(int count) {
  const std::vector<std::string> recorded = fixture("rest.txt");
  std::vector<std::string> frames;
  for (int k = 0; k < count; ++k) {
    std::string frame = recorded[3 + k % (recorded.size() - 3)];
    const std::size_t end = frame.find("))");
    frame.replace(0, end, fmt::format("(time (now {:.2f}", 1.0 + 0.02 * k));
    const std::size_t pm = frame.find("(pm BeforeKickOff)");
    if (pm != std::string::npos) frame.replace(pm, 18, "(pm PlayOn)");
    frames.push_back(std::move(frame));
  }
  return frames;
}

void BM_AgentCycle(benchmark::State& state) {
  const std::vector<std::string> setup = fixture("rest.txt");
  const std::vector<std::string> frames = walking_percepts(5000);
  agent::AgentConfig config;
  Expected<agent::GaitFile> gait = agent::load_gait_file(std::string(GAITFORGE_SOURCE_DIR) + "/configs/gaits/paper-table1.toml");
  config.gait = *gait;
  auto fresh_trial = [&] {
    auto trial = std::make_unique<agent::Trial>(config);
    for (int k = 0; k < 3; ++k) (void)trial->on_percept(setup[k]);  // init, then (unum 1)(team left)
    return trial;
  };
  std::unique_ptr<agent::Trial> trial = fresh_trial();
  std::size_t k = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    Expected<agent::CycleOutput> out = trial->on_percept(frames[k]);
    bytes += out->agent_frame.size();
    benchmark::DoNotOptimize(out);
    if (++k == frames.size()) {
      state.PauseTiming();
      if (trial->phase() != agent::Phase::gait) state.SkipWithError("the agent is not walking");
      trial = fresh_trial();
      k = 0;
      state.ResumeTiming();
    }
  }
  if (k > 100 && trial->phase() != agent::Phase::gait) state.SkipWithError("the agent is not walking");
  state.counters["command_bytes"] = benchmark::Counter(static_cast<double>(bytes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_AgentCycle);

void BM_ParsePercept(benchmark::State& state) {
  const std::vector<std::string> frames = fixture("rest.txt");
  protocol::Percept percept;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(protocol::parse_percept(frames[k], percept, {protocol::NumberMode::lenient, {}}));
    k = (k + 1) % frames.size();
  }
}
BENCHMARK(BM_ParsePercept);

void BM_MonitorDeltaFrame(benchmark::State& state) {
  const std::vector<std::string> frames = fixture("monitor.txt");
  agent::GroundTruthTracker tracker(0);
  for (int k = 0; k < 3; ++k) (void)tracker.apply(frames[k]);
  std::size_t k = 3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.apply(frames[k]));
    benchmark::DoNotOptimize(tracker.read(protocol::FieldSide::left, 1));
    k = k + 1 == frames.size() ? 3 : k + 1;
  }
}
BENCHMARK(BM_MonitorDeltaFrame);

}  // namespace

BENCHMARK_MAIN();
