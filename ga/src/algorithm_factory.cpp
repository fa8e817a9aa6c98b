#include "gaitforge/ga/algorithm_factory.hpp"

#include "gaitforge/ga/pagmo_algorithm.hpp"
#include "gaitforge/ga/paper_ga.hpp"

namespace gaitforge::ga {

Expected<std::unique_ptr<Algorithm>> make_algorithm(const RunConfig& config) {
  if (config.algorithm == "paper-ga") {
    return std::unique_ptr<Algorithm>(std::make_unique<PaperGa>(config.ga, config.genes, config.seed));
  }
  if (config.algorithm == "cmaes" || config.algorithm == "xnes" || config.algorithm == "pso" || config.algorithm == "de") {
    return make_pagmo_algorithm(config.algorithm, config.ga.population, config.genes, config.seed);
  }
  return Error{"unknown algorithm '" + config.algorithm + "' (known: paper-ga, cmaes, xnes, pso, de)"};
}

}  // namespace gaitforge::ga
