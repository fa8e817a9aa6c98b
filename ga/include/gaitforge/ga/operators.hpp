// The paper's GA operators as MATLAB's GA toolbox defines them (paper/TABLE1.md), each a small
// function of its inputs and a generator passed in. Fitness is minimised.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "gaitforge/ga/genome.hpp"
#include "gaitforge/ga/rng.hpp"

namespace gaitforge::ga {

enum class Scaling {
  rank,    // expectation of the n-th best proportional to 1/sqrt(n) (fitscalingrank)
  linear,  // expectation linear in fitness, the best at twice the mean (fitscalingshiftlinear)
};

// Indices ordered best (lowest fitness) first; ties keep their index order.
std::vector<std::size_t> rank_order(std::span<const double> fitness);

// Expectations summing to `total` (the number of parents to draw).
std::vector<double> rank_scaling(std::span<const double> fitness, double total);
std::vector<double> linear_scaling(std::span<const double> fitness, double total);
std::vector<double> scale_fitness(Scaling scaling, std::span<const double> fitness, double total);

// `count` indices, each drawn with probability proportional to its weight (one wheel spin each).
std::vector<std::size_t> roulette(std::span<const double> weights, std::size_t count, Rng& rng);

// Every gene from the first parent where a fair coin says so, else from the second.
Genome scattered_crossover(const Genome& first, const Genome& second, Rng& rng);

// Each gene, with probability `rate`, redrawn uniformly within its bounds.
Genome uniform_mutation(const Genome& parent, std::span<const GeneSpec> genes, double rate, Rng& rng);

Genome random_genome(std::span<const GeneSpec> genes, Rng& rng);

struct GenerationPlan {
  std::size_t elites;
  std::size_t crossover;
  std::size_t mutation;
  std::size_t parents() const { return 2 * crossover + mutation; }
};

// Elites min(elite_count, population - 1); of the rest round(fraction * rest) by crossover.
GenerationPlan plan_generation(std::size_t population, std::size_t elite_count, double crossover_fraction);

}  // namespace gaitforge::ga
