// Runs gaitforge-evolve on the shifted-sphere evaluator: the file loop tests' common set-up.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace gaitforge::ga::test {

struct SphereRun {
  std::size_t population = 10;
  std::size_t generations = 4;
  std::size_t workers = 2;
  std::uint64_t seed = 3;
  int sleep_ms = 0;
  double timeout_s = 10;
  std::string fault;     // see sphere_evaluator.cpp
  std::string fault_on;
  bool fault_once = false;
  std::string stop_lines;  // more [stop] settings, as TOML lines
  std::string ga_lines;    // more [ga] settings, as TOML lines
};

// Writes the run's config into `dir` and returns its path.
std::filesystem::path write_sphere_config(const std::filesystem::path& dir, const SphereRun& run);
std::vector<std::string> evolve_command(const std::filesystem::path& config, const std::filesystem::path& out,
                                        std::size_t workers);
std::string evolve_program();

// generations.csv without its wall-time column, which is all a repeated run may change.
std::vector<std::string> generations_without_wall_time(const std::filesystem::path& run);
// evaluations.csv lines, sorted (their order follows the finishing order of parallel work).
std::vector<std::string> sorted_journal(const std::filesystem::path& run);

}  // namespace gaitforge::ga::test
