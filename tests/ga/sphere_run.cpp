#include "sphere_run.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace gaitforge::ga::test {

std::filesystem::path write_sphere_config(const std::filesystem::path& dir, const SphereRun& run) {
  std::string command = fmt::format("\"{}\", \"{{params}}\", \"{{fitness}}\", \"{{workdir}}\"", GA_SPHERE_EVALUATOR);
  if (run.sleep_ms > 0) command += fmt::format(", \"--sleep-ms\", \"{}\"", run.sleep_ms);
  if (!run.fault.empty()) command += fmt::format(", \"--fault\", \"{}\", \"--fault-on\", \"{}\"", run.fault, run.fault_on);
  if (run.fault_once) command += ", \"--fault-once\"";
  const std::string text = fmt::format(R"([ga]
seed = {}
population = {}
elite_count = 2
crossover_fraction = 0.8
mutation_rate = 0.5
{}

[stop]
generations = {}
{}

[genes]
x1 = [-5.0, 5.0]
x2 = [-5.0, 5.0]
x3 = [-5.0, 5.0]
x4 = [-5.0, 5.0]

[trial]
length_s = 1.0

[evaluation]
command = [{}]
timeout_s = {}
retries = 1
penalty = 1000.0
workers = {}
)",
                                       run.seed, run.population, run.ga_lines, run.generations, run.stop_lines, command, run.timeout_s, run.workers);
  const std::filesystem::path file = dir / "sphere.toml";
  write_text(file, text);
  return file;
}

std::string evolve_program() { return std::string(GAITFORGE_BIN_DIR) + "/gaitforge-evolve"; }

std::vector<std::string> evolve_command(const std::filesystem::path& config, const std::filesystem::path& out,
                                        std::size_t workers) {
  return {evolve_program(), "--config", config.string(), "--out", out.string(), "--workers", std::to_string(workers)};
}

std::vector<std::string> generations_without_wall_time(const std::filesystem::path& run) {
  std::vector<std::string> lines = read_lines(run / "generations.csv");
  for (std::string& line : lines) line = line.substr(0, line.rfind(','));
  return lines;
}

std::vector<std::string> sorted_journal(const std::filesystem::path& run) {
  std::vector<std::string> lines = read_lines(run / "evaluations.csv");
  std::sort(lines.begin(), lines.end());
  return lines;
}

}  // namespace gaitforge::ga::test
