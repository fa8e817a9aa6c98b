// Speed of the protocol library on recorded rcssserver3d frames (read at run time).
//   build/bin/protocol_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include "gaitforge/protocol/effector.hpp"
#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::protocol {
namespace {

std::vector<std::string> lines_of(const std::string& name) {
  std::ifstream in(std::string(GAITFORGE_FIXTURES_DIR) + "/" + name, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The largest full NAO percept with vision, both FRPs and another player in view.
const std::string& vision_percept() {
  static const std::string frame = [] {
    std::string best;
    for (const std::string& line : lines_of("two_agents_a2.txt")) {
      if (line.find("(See ") != std::string::npos && line.find("(FRP (n lf)") != std::string::npos &&
          line.size() > best.size()) {
        best = line;
      }
    }
    return best;
  }();
  return frame;
}

void BM_DecodeParsePercept(benchmark::State& state) {
  std::string framed;
  append_frame(vision_percept(), framed);
  FrameDecoder decoder;
  Percept percept;
  for (auto _ : state) {
    decoder.feed(framed);
    const auto frame = decoder.next();
    const Status s = parse_percept(*frame, percept);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(percept.joints.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * framed.size()));
  state.SetLabel(std::to_string(vision_percept().size()) + " B percept with vision");
}
BENCHMARK(BM_DecodeParsePercept);

void BM_ReadSexpOnly(benchmark::State& state) {
  Document doc;
  for (auto _ : state) {
    const Status s = parse_sexp(vision_percept(), doc);
    benchmark::DoNotOptimize(s);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * vision_percept().size()));
}
BENCHMARK(BM_ReadSexpOnly);

void BM_DecodeParseWholeRecording(benchmark::State& state) {
  std::string stream;
  std::size_t frames = 0;
  for (const std::string& line : lines_of("two_agents_a2.txt")) {
    append_frame(line, stream);
    ++frames;
  }
  Percept percept;
  for (auto _ : state) {
    FrameDecoder decoder;
    decoder.feed(stream);
    while (const auto frame = decoder.next()) benchmark::DoNotOptimize(parse_percept(*frame, percept));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames));
}
BENCHMARK(BM_DecodeParseWholeRecording);

void BM_WritePercept(benchmark::State& state) {
  const Percept percept = *parse_percept(vision_percept());
  std::string out;
  for (auto _ : state) {
    out.clear();
    write_percept(percept, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * vision_percept().size()));
}
BENCHMARK(BM_WritePercept);

void BM_ParseMonitorFullFrame(benchmark::State& state) {
  const std::string frame = lines_of("monitor.txt").at(2);
  for (auto _ : state) benchmark::DoNotOptimize(parse_monitor_frame(frame));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.size()));
}
BENCHMARK(BM_ParseMonitorFullFrame);

void BM_ApplyMonitorDelta(benchmark::State& state) {
  const auto lines = lines_of("monitor.txt");
  MonitorScene scene;
  scene.apply(*parse_monitor_frame(lines.at(2)));
  const std::string& delta = lines.at(3);
  for (auto _ : state) {
    const Status s = scene.apply(*parse_monitor_frame(delta));
    benchmark::DoNotOptimize(s);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * delta.size()));
}
BENCHMARK(BM_ApplyMonitorDelta);

void BM_WriteMonitorFullFrame(benchmark::State& state) {
  const MonitorFrame frame = *parse_monitor_frame(lines_of("monitor.txt").at(2));
  std::string out;
  for (auto _ : state) {
    out.clear();
    write_monitor_frame(frame, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
}
BENCHMARK(BM_WriteMonitorFullFrame);

void BM_AgentCommandsParseAndWrite(benchmark::State& state) {
  const std::string line = "(he1 0.25)(he2 -0.5)(lae1 1.5)(lae2 0)(lae3 0)(lae4 0)(rae1 1.5)(rae2 0)(rae3 0)(rae4 0)"
                           "(lle1 0)(lle2 0.1)(lle3 -0.75)(lle4 1.25)(lle5 -0.5)(lle6 0.1)(rle1 0)(rle2 -0.1)"
                           "(rle3 -0.75)(rle4 1.25)(rle5 -0.5)(rle6 -0.1)(syn)";
  AgentCommands commands;
  std::string out;
  for (auto _ : state) {
    parse_agent_commands(line, commands);
    out.clear();
    write_agent_commands(commands.commands, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * line.size()));
}
BENCHMARK(BM_AgentCommandsParseAndWrite);

}  // namespace
}  // namespace gaitforge::protocol

BENCHMARK_MAIN();
