#include "gaitforge/ga/operators.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gaitforge::ga {

bool within_bounds(const Genome& genome, std::span<const GeneSpec> genes) {
  if (genome.size() != genes.size()) return false;
  for (std::size_t i = 0; i < genes.size(); ++i) {
    if (!(genome[i] >= genes[i].low && genome[i] <= genes[i].high)) return false;
  }
  return true;
}

std::vector<std::size_t> rank_order(std::span<const double> fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] < fitness[b]; });
  return order;
}

namespace {

std::vector<double> normalised(std::vector<double> weights, double total) {
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  for (double& weight : weights) weight = sum > 0 ? weight * total / sum : total / static_cast<double>(weights.size());
  return weights;
}

}  // namespace

std::vector<double> rank_scaling(std::span<const double> fitness, double total) {
  const std::vector<std::size_t> order = rank_order(fitness);
  std::vector<double> weights(fitness.size());
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    weights[order[rank]] = 1.0 / std::sqrt(static_cast<double>(rank + 1));
  }
  return normalised(std::move(weights), total);
}

std::vector<double> linear_scaling(std::span<const double> fitness, double total) {
  // Linear in fitness with mean 1 and the best at 2; those past the zero crossing get nothing.
  constexpr double kBestOverMean = 2.0;
  const double mean = std::accumulate(fitness.begin(), fitness.end(), 0.0) / static_cast<double>(fitness.size());
  const double best = *std::min_element(fitness.begin(), fitness.end());
  std::vector<double> weights(fitness.size(), 1.0);
  if (mean - best > 0) {
    const double slope = (kBestOverMean - 1.0) / (mean - best);
    for (std::size_t i = 0; i < fitness.size(); ++i) weights[i] = std::max(0.0, 1.0 + slope * (mean - fitness[i]));
  }
  return normalised(std::move(weights), total);
}

std::vector<double> scale_fitness(Scaling scaling, std::span<const double> fitness, double total) {
  return scaling == Scaling::rank ? rank_scaling(fitness, total) : linear_scaling(fitness, total);
}

std::vector<std::size_t> roulette(std::span<const double> weights, std::size_t count, Rng& rng) {
  std::vector<double> wheel(weights.size());
  std::partial_sum(weights.begin(), weights.end(), wheel.begin());
  const double total = wheel.empty() ? 0.0 : wheel.back();
  std::vector<std::size_t> chosen;
  chosen.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double spin = rng.uniform01() * total;
    const auto slot = std::upper_bound(wheel.begin(), wheel.end(), spin);
    chosen.push_back(std::min<std::size_t>(static_cast<std::size_t>(slot - wheel.begin()), weights.size() - 1));
  }
  return chosen;
}

Genome scattered_crossover(const Genome& first, const Genome& second, Rng& rng) {
  Genome child(first.size());
  for (std::size_t i = 0; i < first.size(); ++i) child[i] = rng.bernoulli(0.5) ? first[i] : second[i];
  return child;
}

Genome uniform_mutation(const Genome& parent, std::span<const GeneSpec> genes, double rate, Rng& rng) {
  Genome child = parent;
  for (std::size_t i = 0; i < genes.size(); ++i) {
    if (rng.bernoulli(rate)) child[i] = rng.uniform(genes[i].low, genes[i].high);
  }
  return child;
}

Genome random_genome(std::span<const GeneSpec> genes, Rng& rng) {
  Genome genome(genes.size());
  for (std::size_t i = 0; i < genes.size(); ++i) genome[i] = rng.uniform(genes[i].low, genes[i].high);
  return genome;
}

GenerationPlan plan_generation(std::size_t population, std::size_t elite_count, double crossover_fraction) {
  GenerationPlan plan{};
  plan.elites = population == 0 ? 0 : std::min(elite_count, population - 1);
  const std::size_t rest = population - plan.elites;
  plan.crossover = static_cast<std::size_t>(std::lround(crossover_fraction * static_cast<double>(rest)));
  plan.crossover = std::min(plan.crossover, rest);
  plan.mutation = rest - plan.crossover;
  return plan;
}

}  // namespace gaitforge::ga
