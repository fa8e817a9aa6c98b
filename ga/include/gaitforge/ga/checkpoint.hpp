// checkpoint.toml: the coordinator's state after a finished generation plus the algorithm's
// own state (its population and generator), written atomically.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>

#include <toml++/toml.h>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/ga/genome.hpp"

namespace gaitforge::ga {

struct CoordinatorState {
  std::size_t next_generation = 0;
  double wall_s = 0;                // wall time of all finished generations, across resumes
  std::size_t stall_generations = 0;
  std::optional<Individual> best;   // best ever
};

struct Checkpoint {
  CoordinatorState state;
  toml::table algorithm;
};

Status save_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
// Nothing when the file does not exist yet.
Expected<std::optional<Checkpoint>> load_checkpoint(const std::filesystem::path& file);

}  // namespace gaitforge::ga
