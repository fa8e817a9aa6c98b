// The layout of a run folder (ga/README.md).
#pragma once

#include <cstddef>
#include <filesystem>

namespace gaitforge::ga {

struct RunFolder {
  std::filesystem::path root;

  std::filesystem::path config() const { return root / "config.toml"; }
  std::filesystem::path overrides() const { return root / "overrides.toml"; }
  // The config's gait family as it was when the run began; every params file names this copy.
  std::filesystem::path family() const { return root / "family.toml"; }
  // A get-up run's lay-down motion ([fitness] lay_down) as it was when the run began; every params file names it.
  std::filesystem::path lay_down() const { return root / "lay-down.toml"; }
  std::filesystem::path checkpoint() const { return root / "checkpoint.toml"; }
  std::filesystem::path journal() const { return root / "evaluations.csv"; }
  std::filesystem::path generations() const { return root / "generations.csv"; }
  std::filesystem::path best_gait() const { return root / "best.toml"; }
  std::filesystem::path best_table() const { return root / "best.md"; }
  // The best gait that passed every validation trial; validation/ holds those trials.
  std::filesystem::path best_validated_gait() const { return root / "best-validated.toml"; }
  std::filesystem::path validation() const { return root / "validation"; }
  std::filesystem::path programs() const { return root / "bin"; }  // the run's copies of its programs
  std::filesystem::path generation_dir(std::size_t generation) const;
  std::filesystem::path individual_dir(std::size_t generation, std::size_t individual) const;
  // [results] keep_best_logs: the generation's best trial run again (gaitforge-view --run reads them).
  std::filesystem::path best_monitor_log(std::size_t generation) const { return generation_dir(generation) / "best.monitor.log"; }
  std::filesystem::path best_trace(std::size_t generation) const { return generation_dir(generation) / "best.trace.csv"; }
  std::filesystem::path best_fitness(std::size_t generation) const { return generation_dir(generation) / "best.fitness.toml"; }
};

}  // namespace gaitforge::ga
