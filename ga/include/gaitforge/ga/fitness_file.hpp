// Reading the fitness file an evaluation leaves: `fitness = X` in TOML, or a bare number.
#pragma once

#include <filesystem>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

// The fitness, or why there is none (missing, unparsable, no `fitness` key, NaN or infinite).
Expected<double> read_fitness_file(const std::filesystem::path& file);

}  // namespace gaitforge::ga
