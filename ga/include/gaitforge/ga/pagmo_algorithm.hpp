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

// "cmaes", "xnes", "pso" (pagmo::pso_gen) or "de"; population is pagmo's population size. With
// restart_stall_generations > 0, a search whose best has not improved for that many generations
// starts again from a new random population and a fresh algorithm (the run keeps its best).
// `initial` genomes take the first places of the first population; sigma0 is CMA-ES's and
// xNES's initial step, as a share of each gene's range.
struct PagmoSettings {
  std::size_t population = 20;
  std::size_t restart_stall_generations = 0;
  double sigma0 = 0.3;
  std::vector<Genome> initial;
};
Expected<std::unique_ptr<Algorithm>> make_pagmo_algorithm(std::string_view name, PagmoSettings settings,
                                                          std::vector<GeneSpec> genes, std::uint64_t seed);

}  // namespace gaitforge::ga
