// pagmo2's single-objective optimisers (CMA-ES, xNES, generational PSO, DE) as an Algorithm over
// the same genes and bounds as the paper's GA. pagmo's evolve() calls the fitness itself, so each
// generation runs twice: once to learn which genomes it asks for (every unknown fitness answered
// with a placeholder), which ask() hands to the coordinator as one batch, and once more in tell()
// with the measured fitness, whose outcome becomes the new state. pagmo stays inside one source
// file; this header names no pagmo type.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "gaitforge/ga/algorithm.hpp"

namespace gaitforge::ga {

// "cmaes", "xnes", "pso" (pagmo::pso_gen) or "de"; population is pagmo's population size.
Expected<std::unique_ptr<Algorithm>> make_pagmo_algorithm(std::string_view name, std::size_t population,
                                                          std::vector<GeneSpec> genes, std::uint64_t seed);

}  // namespace gaitforge::ga
