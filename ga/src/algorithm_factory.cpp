#include "gaitforge/ga/algorithm_factory.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "gaitforge/ga/pagmo_algorithm.hpp"
#include "gaitforge/ga/paper_ga.hpp"

namespace gaitforge::ga {
namespace {

Expected<std::unique_ptr<Algorithm>> make_paper_ga(const RunConfig& config) {
  return std::unique_ptr<Algorithm>(std::make_unique<PaperGa>(config.ga, config.genes, config.seed, config.initial));
}

Expected<std::unique_ptr<Algorithm>> make_pagmo(const RunConfig& config) {
  return make_pagmo_algorithm(config.algorithm, {config.ga.population, config.restart_stall_generations, config.sigma0, config.initial},
                              config.genes, config.seed);
}

struct Optimiser {
  std::string_view name;
  Expected<std::unique_ptr<Algorithm>> (*make)(const RunConfig&);
};

constexpr std::array kOptimisers{
    Optimiser{"paper-ga", make_paper_ga}, Optimiser{"cmaes", make_pagmo}, Optimiser{"xnes", make_pagmo},
    Optimiser{"pso", make_pagmo},         Optimiser{"de", make_pagmo},
};

constexpr std::array<std::string_view, kOptimisers.size()> kNames = [] {
  std::array<std::string_view, kOptimisers.size()> names{};
  for (std::size_t i = 0; i < kOptimisers.size(); ++i) names[i] = kOptimisers[i].name;
  return names;
}();

}  // namespace

std::span<const std::string_view> algorithm_names() { return kNames; }

std::string algorithm_name_list() { return fmt::format("{}", fmt::join(kNames, ", ")); }

Expected<std::unique_ptr<Algorithm>> make_algorithm(const RunConfig& config) {
  const auto found = std::find_if(kOptimisers.begin(), kOptimisers.end(), [&](const Optimiser& o) { return o.name == config.algorithm; });
  if (found == kOptimisers.end()) return Error{"unknown algorithm '" + config.algorithm + "' (known: " + algorithm_name_list() + ")"};
  return found->make(config);
}

}  // namespace gaitforge::ga
