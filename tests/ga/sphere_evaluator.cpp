// A stand-in for a trial in the file loop tests: reads a params file, writes the shifted sphere
// sum over genes x<i> of (x_i - shift_i)^2 with shift_i = 1.5 - 0.5 i as the fitness file. On request it
// misbehaves the ways a real evaluation can, to test how the coordinator copes.
//   ga_sphere_evaluator PARAMS FITNESS WORKDIR [--sleep-ms N] [--fault MODE --fault-on SUFFIX [--fault-once]]
// MODE: crash, hang, garbage, nothing, nonzero, nan. SUFFIX selects the evaluation by the end of
// WORKDIR (e.g. gen-000/ind-002). Every process writes its pid into WORKDIR/pids.txt.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <stdexcept>
#include <thread>

#include <toml++/toml.h>

namespace {

void note_pid(const std::string& workdir) {
  std::ofstream(workdir + "/pids.txt", std::ios::app) << ::getpid() << "\n";
}

[[noreturn]] void hang(const std::string& workdir) {
  // A child in the same process group, as a server started by a trial would be.
  if (::fork() == 0) {
    note_pid(workdir);
    for (;;) ::pause();
  }
  for (;;) ::pause();
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s PARAMS FITNESS WORKDIR [options]\n", argv[0]);
    return 2;
  }
  const std::string params = argv[1];
  const std::string fitness_file = argv[2];
  std::string workdir = argv[3];
  while (!workdir.empty() && workdir.back() == '/') workdir.pop_back();
  std::string fault;
  std::string fault_on;
  bool fault_once = false;
  long sleep_ms = 0;
  for (int i = 4; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--fault" && i + 1 < argc) fault = argv[++i];
    else if (flag == "--fault-on" && i + 1 < argc) fault_on = argv[++i];
    else if (flag == "--fault-once") fault_once = true;
    else if (flag == "--sleep-ms" && i + 1 < argc) sleep_ms = std::atol(argv[++i]);
  }
  note_pid(workdir);
  if (sleep_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));

  bool misbehave = !fault.empty() && ends_with(workdir, fault_on);
  if (misbehave && fault_once) {
    const std::string marker = workdir + "/faulted-once";
    misbehave = !std::ifstream(marker).good();
    std::ofstream(marker) << "1\n";
  }
  if (misbehave) {
    std::fprintf(stderr, "sphere evaluator: misbehaving as asked (%s)\n", fault.c_str());
    if (fault == "crash") std::abort();
    if (fault == "hang") hang(workdir);
    if (fault == "nothing") return 0;
    if (fault == "nonzero") return 3;
    if (fault == "garbage") {
      std::ofstream(fitness_file) << "fitness = = [ \x01\x02 banana\n";
      return 0;
    }
    if (fault == "nan") {
      std::ofstream(fitness_file) << "fitness = nan\n";
      return 0;
    }
  }

  double sum = 0;
  try {
    const toml::table table = toml::parse_file(params);
    const toml::table* genes = table["genes"].as_table();
    if (!genes) throw std::runtime_error("no [genes]");
    for (const auto& [key, node] : *genes) {
      const int index = std::stoi(std::string(key.str().substr(1)));
      const double shift = 1.5 - 0.5 * index;
      const double x = node.value<double>().value();
      sum += (x - shift) * (x - shift);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "sphere evaluator: %s: %s\n", params.c_str(), error.what());
    return 1;
  }
  const std::string temporary = fitness_file + ".tmp";
  {
    std::ofstream out(temporary);
    out.precision(17);
    out << "fitness = " << sum << "\nd_ball_m = " << sum << "\n";
  }
  std::rename(temporary.c_str(), fitness_file.c_str());
  return 0;
}
