// The run configuration (configs/ga/*.toml): GA settings, gene bounds, the trial set-up handed
// to every evaluation, and how to evaluate. Errors name the file, line and key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/ga/expected.hpp"
#include "gaitforge/ga/genome.hpp"
#include "gaitforge/ga/paper_ga.hpp"
#include "gaitforge/ga/slurm_settings.hpp"

namespace gaitforge::ga {

struct StopSettings {
  std::size_t generations = 300;          // populations evaluated, the initial one included
  std::optional<double> fitness_goal;     // stop once the best fitness is at or below it
  std::size_t stall_generations = 0;      // 0: off
  double stall_tolerance = 1e-6;          // an improvement smaller than this is a stall
  double max_wall_s = 0;                  // 0: off; counts across resumes
};

struct EvaluationSettings {
  std::vector<std::string> command;       // argv template with {params} {fitness} ... placeholders
  double timeout_s = 180;
  int retries = 1;                        // extra attempts after a failure, same seed
  double penalty = 1000;                  // the fitness of an evaluation that failed every attempt
  std::size_t workers = 0;                // 0: one per core
};

struct RunConfig {
  std::string algorithm = "paper-ga";
  PaperGaSettings ga;
  StopSettings stop;
  std::uint64_t seed = 1;                 // the GA's seed and the simulator seed of every trial
  std::vector<GeneSpec> genes;            // in file order
  toml::table trial;                      // [trial] as written, passed to every params file
  EvaluationSettings evaluation;
  std::vector<std::string> row_labels;    // [results] names of the rows of best.md
  SlurmSettings slurm;                    // [slurm]: used by --executor slurm
};

// Overrides from the command line, kept in the run folder so --resume applies them again.
struct RunOverrides {
  std::optional<std::size_t> population;
  std::optional<std::size_t> generations;
  std::optional<double> trial_length_s;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> algorithm;
};

Expected<RunConfig> parse_run_config(std::string_view text, std::string_view source_name);
Expected<RunConfig> load_run_config(const std::filesystem::path& file);

// Applies and validates the overrides; the messages name the flag.
Status apply_overrides(RunConfig& config, const RunOverrides& overrides);

std::string overrides_to_toml(const RunOverrides& overrides);
Expected<RunOverrides> load_overrides(const std::filesystem::path& file);

// The evaluation command used when the config names none: gaitforge-trial beside this program.
std::vector<std::string> default_evaluation_command();

}  // namespace gaitforge::ga
