// The algorithm a config names (RunConfig::algorithm); the one place a new optimiser is added.
#pragma once

#include <memory>

#include "gaitforge/ga/algorithm.hpp"
#include "gaitforge/ga/config.hpp"

namespace gaitforge::ga {

Expected<std::unique_ptr<Algorithm>> make_algorithm(const RunConfig& config);

}  // namespace gaitforge::ga
