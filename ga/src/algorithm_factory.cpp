#include "gaitforge/ga/algorithm_factory.hpp"

#include "gaitforge/ga/paper_ga.hpp"

namespace gaitforge::ga {

Expected<std::unique_ptr<Algorithm>> make_algorithm(const RunConfig& config) {
  if (config.algorithm == "paper-ga") {
    return std::unique_ptr<Algorithm>(std::make_unique<PaperGa>(config.ga, config.genes, config.seed));
  }
  return Error{"unknown algorithm '" + config.algorithm + "' (known: paper-ga)"};
}

}  // namespace gaitforge::ga
