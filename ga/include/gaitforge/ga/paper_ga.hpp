// The paper's GA: random initial population within bounds, elites, roulette over scaled
// fitness, scattered crossover for a fraction of the children, uniform mutation for the rest.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "gaitforge/ga/algorithm.hpp"
#include "gaitforge/ga/operators.hpp"
#include "gaitforge/ga/rng.hpp"

namespace gaitforge::ga {

struct PaperGaSettings {
  std::size_t population = 100;
  std::size_t elite_count = 10;
  double crossover_fraction = 0.8;
  double mutation_rate = 0.5;
  Scaling scaling = Scaling::rank;
};

class PaperGa final : public Algorithm {
 public:
  // `initial` genomes take the first places of the initial population; random ones fill the rest.
  PaperGa(PaperGaSettings settings, std::vector<GeneSpec> genes, std::uint64_t seed, std::vector<Genome> initial = {});

  std::string_view name() const override { return "paper-ga"; }
  std::vector<Genome> ask() override;
  void tell(std::span<const double> fitness) override;
  toml::table save_state() const override;
  Status restore_state(const toml::table& state) override;

  GenerationPlan plan() const;

 private:
  std::vector<Genome> next_generation(Rng& rng) const;

  PaperGaSettings settings_;
  std::vector<GeneSpec> genes_;
  std::vector<Genome> initial_;
  Rng rng_;
  // The last evaluated population; empty before the first tell().
  std::vector<Individual> population_;
  std::vector<Genome> asked_;
  std::optional<Rng> rng_after_ask_;
};

}  // namespace gaitforge::ga
