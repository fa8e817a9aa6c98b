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

#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/family.hpp"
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

// [validation]: after the run, its best distinct gaits re-run over longer trials from perturbed
// starts (validation.hpp).
struct ValidationSettings {
  std::size_t gaits = 0;                     // how many of the best distinct gaits; 0: no validation
  std::vector<double> lengths_s{20.0, 30.0}; // trial lengths, each from every start
  std::size_t starts = 3;                    // perturbed starts per length
  double position_m = 0.1;                   // start x and y moved uniformly within +-
  double yaw_deg = 5.0;                      // start yaw turned uniformly within +-
  double max_drift_deg = 15.0;               // a gait passes when no trial falls and drifts more
};

struct RunConfig {
  std::string algorithm = "paper-ga";
  PaperGaSettings ga;
  StopSettings stop;
  std::uint64_t seed = 1;                 // the GA's seed and the simulator seed of every trial
  std::size_t restart_stall_generations = 0;  // pagmo algorithms: restart after this many without progress; 0: never
  double sigma0 = 0.3;                    // cmaes, xnes: initial step, share of each gene's range
  std::vector<Genome> initial;            // --initial: first members of the initial population
  std::vector<GeneSpec> genes;            // in file order: [genes], or the family's
  std::optional<Family> family;           // `family = "path"`: genes, bounds and coupled constraints
  std::filesystem::path family_file;      // absolute; written into every params file
  toml::table trial;                      // [trial] as written, passed to every params file
  toml::table fitness;                    // [fitness] as written (empty: the paper's), passed on too
  EvaluationSettings evaluation;
  std::vector<std::string> row_labels;    // [results] names of the rows of best.md
  // [results] keep_best_logs: after each generation its best trial is run again (trials are
  // deterministic) with `--monitor-log` (and `--trace-out` if the command has no {trace}) added
  // to the evaluation command, into gen-NNN/best.monitor.log, best.trace.csv, best.fitness.toml.
  bool keep_best_logs = false;
  SlurmSettings slurm;                    // [slurm]: used by --executor slurm
  ValidationSettings validation;          // [validation]
};

// Overrides from the command line, kept in the run folder so --resume applies them again.
struct RunOverrides {
  std::optional<std::size_t> population;
  std::optional<std::size_t> generations;
  std::optional<double> trial_length_s;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> algorithm;
  std::optional<double> sigma0;
  std::vector<Genome> initial;  // --initial FILE: the genes of params files, read when given
};

// A relative `family` path is read from `base_dir`; `family_file`, when given, is the family of
// the run whatever the config names (`family` or [genes]): --family, and a run folder's own copy.
Expected<RunConfig> parse_run_config(std::string_view text, std::string_view source_name,
                                     const std::filesystem::path& base_dir = ".",
                                     const std::optional<std::filesystem::path>& family_file = std::nullopt);
Expected<RunConfig> load_run_config(const std::filesystem::path& file,
                                    const std::optional<std::filesystem::path>& family_file = std::nullopt);

// Applies and validates the overrides; the messages name the flag.
Status apply_overrides(RunConfig& config, const RunOverrides& overrides);

std::string overrides_to_toml(const RunOverrides& overrides);
// The [genes] of a params or gait file as a genome of `genes` (every gene, within its bounds).
Expected<Genome> read_genome(const std::filesystem::path& file, std::span<const GeneSpec> genes);
Expected<RunOverrides> load_overrides(const std::filesystem::path& file);

// The evaluation command used when the config names none: gaitforge-trial beside this program.
std::vector<std::string> default_evaluation_command();

}  // namespace gaitforge::ga
