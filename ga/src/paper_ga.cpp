#include "gaitforge/ga/paper_ga.hpp"

#include <string>

namespace gaitforge::ga {

PaperGa::PaperGa(PaperGaSettings settings, std::vector<GeneSpec> genes, std::uint64_t seed, std::vector<Genome> initial)
    : settings_(settings), genes_(std::move(genes)), initial_(std::move(initial)), rng_(seed) {}

GenerationPlan PaperGa::plan() const {
  return plan_generation(settings_.population, settings_.elite_count, settings_.crossover_fraction);
}

std::vector<Genome> PaperGa::ask() {
  Rng rng = rng_;
  if (population_.empty()) {
    asked_.clear();
    for (std::size_t i = 0; i < settings_.population; ++i) {
      Genome random = random_genome(genes_, rng);  // drawn either way: the rest stay as without `initial`
      asked_.push_back(i < initial_.size() ? initial_[i] : std::move(random));
    }
  } else {
    asked_ = next_generation(rng);
  }
  rng_after_ask_ = rng;
  return asked_;
}

std::vector<Genome> PaperGa::next_generation(Rng& rng) const {
  std::vector<double> fitness;
  for (const Individual& individual : population_) fitness.push_back(individual.fitness);
  const GenerationPlan plan = this->plan();
  const std::vector<std::size_t> order = rank_order(fitness);

  std::vector<Genome> children;
  for (std::size_t i = 0; i < plan.elites; ++i) children.push_back(population_[order[i]].genes);

  // One selection for all parents of the generation: two per crossover child, one per mutation child.
  const std::vector<double> expectation = scale_fitness(settings_.scaling, fitness, static_cast<double>(plan.parents()));
  const std::vector<std::size_t> parents = roulette(expectation, plan.parents(), rng);
  std::size_t next = 0;
  for (std::size_t i = 0; i < plan.crossover; ++i, next += 2) {
    children.push_back(scattered_crossover(population_[parents[next]].genes, population_[parents[next + 1]].genes, rng));
  }
  for (std::size_t i = 0; i < plan.mutation; ++i, ++next) {
    children.push_back(uniform_mutation(population_[parents[next]].genes, genes_, settings_.mutation_rate, rng));
  }
  return children;
}

void PaperGa::tell(std::span<const double> fitness) {
  population_.clear();
  for (std::size_t i = 0; i < asked_.size() && i < fitness.size(); ++i) population_.push_back({asked_[i], fitness[i]});
  if (rng_after_ask_) rng_ = *rng_after_ask_;
  rng_after_ask_.reset();
  asked_.clear();
}

toml::table PaperGa::save_state() const {
  toml::array genomes;
  toml::array fitness;
  for (const Individual& individual : population_) {
    toml::array genes;
    for (double gene : individual.genes) genes.push_back(gene);
    genomes.push_back(std::move(genes));
    fitness.push_back(individual.fitness);
  }
  return toml::table{{"name", std::string(name())}, {"rng", rng_.state()}, {"population", std::move(genomes)},
                     {"fitness", std::move(fitness)}};
}

Status PaperGa::restore_state(const toml::table& state) {
  if (state["name"].value_or(std::string{}) != name()) return Error{"the checkpoint is not of paper-ga"};
  const auto rng_text = state["rng"].value<std::string>();
  if (!rng_text) return Error{"checkpoint: algorithm.rng missing"};
  auto rng = Rng::from_state(*rng_text);
  if (!rng) return Error{"checkpoint: algorithm.rng: " + std::string(rng.error().message())};
  const toml::array* genomes = state["population"].as_array();
  const toml::array* fitness = state["fitness"].as_array();
  if (!genomes || !fitness || genomes->size() != fitness->size()) {
    return Error{"checkpoint: algorithm.population and algorithm.fitness must be arrays of one length"};
  }
  std::vector<Individual> population;
  for (std::size_t i = 0; i < genomes->size(); ++i) {
    const toml::array* genes = genomes->get(i)->as_array();
    const auto value = fitness->get(i)->value<double>();
    if (!genes || genes->size() != genes_.size() || !value) {
      return Error{"checkpoint: algorithm.population[" + std::to_string(i) + "] does not match the genes"};
    }
    Individual individual{{}, *value};
    for (const toml::node& gene : *genes) individual.genes.push_back(gene.value<double>().value_or(0.0));
    population.push_back(std::move(individual));
  }
  rng_ = *rng;
  population_ = std::move(population);
  asked_.clear();
  rng_after_ask_.reset();
  return success();
}

}  // namespace gaitforge::ga
