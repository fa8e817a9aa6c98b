// The paper's GA as a whole, in process: generation sizes, elites, determinism, checkpoints.
#include <gtest/gtest.h>

#include <algorithm>

#include "gaitforge/ga/paper_ga.hpp"

namespace gaitforge::ga {
namespace {

const std::vector<GeneSpec> kGenes{{"x1", -5.0, 5.0}, {"x2", -5.0, 5.0}, {"x3", 0.0, 1.0}};

std::vector<double> sphere(const std::vector<Genome>& genomes) {
  std::vector<double> fitness;
  for (const Genome& g : genomes) fitness.push_back(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  return fitness;
}

PaperGaSettings settings() {
  PaperGaSettings s;
  s.population = 20;
  s.elite_count = 3;
  return s;
}

TEST(ga_paper_ga, InitialPopulationIsRandomWithinBounds) {
  PaperGa ga(settings(), kGenes, 11);
  const std::vector<Genome> first = ga.ask();
  ASSERT_EQ(first.size(), 20u);
  for (const Genome& genome : first) EXPECT_TRUE(within_bounds(genome, kGenes));
  EXPECT_EQ(ga.ask(), first) << "asking again without telling gives the same genomes";
}

TEST(ga_paper_ga, ElitesSurviveUnchangedInRankOrder) {
  PaperGa ga(settings(), kGenes, 12);
  const std::vector<Genome> parents = ga.ask();
  const std::vector<double> fitness = sphere(parents);
  ga.tell(fitness);
  const std::vector<Genome> children = ga.ask();
  ASSERT_EQ(children.size(), 20u);
  const std::vector<std::size_t> order = rank_order(fitness);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(children[i], parents[order[i]]) << "elite " << i;
  for (const Genome& child : children) EXPECT_TRUE(within_bounds(child, kGenes));
}

TEST(ga_paper_ga, CrossoverChildrenComeFromParentsGenes) {
  PaperGa ga(settings(), kGenes, 13);
  const std::vector<Genome> parents = ga.ask();
  ga.tell(sphere(parents));
  const std::vector<Genome> children = ga.ask();
  const GenerationPlan plan = ga.plan();
  for (std::size_t c = plan.elites; c < plan.elites + plan.crossover; ++c) {
    for (std::size_t i = 0; i < kGenes.size(); ++i) {
      const bool from_a_parent = std::any_of(parents.begin(), parents.end(), [&](const Genome& p) { return p[i] == children[c][i]; });
      EXPECT_TRUE(from_a_parent) << "child " << c << " gene " << i;
    }
  }
}

TEST(ga_paper_ga, SameSeedSameRunAndRestoredStateContinuesIt) {
  PaperGa a(settings(), kGenes, 14);
  PaperGa b(settings(), kGenes, 14);
  for (int generation = 0; generation < 5; ++generation) {
    const auto genomes = a.ask();
    ASSERT_EQ(genomes, b.ask());
    a.tell(sphere(genomes));
    b.tell(sphere(genomes));
  }
  PaperGa restored(settings(), kGenes, 999);
  ASSERT_TRUE(restored.restore_state(a.save_state()).ok());
  EXPECT_EQ(restored.ask(), a.ask());
}

TEST(ga_paper_ga, ImprovesASphere) {
  PaperGa ga(settings(), kGenes, 15);
  double first_best = 0;
  double best = 0;
  for (int generation = 0; generation < 30; ++generation) {
    const auto genomes = ga.ask();
    const auto fitness = sphere(genomes);
    best = *std::min_element(fitness.begin(), fitness.end());
    if (generation == 0) first_best = best;
    ga.tell(fitness);
  }
  EXPECT_LT(best, first_best * 0.1);
}

TEST(ga_paper_ga, RejectsAForeignState) {
  PaperGa ga(settings(), kGenes, 16);
  EXPECT_FALSE(ga.restore_state(toml::table{{"name", "cmaes"}}).ok());
  toml::table bad = ga.save_state();
  bad.insert_or_assign("population", toml::array{toml::array{1.0}});
  bad.insert_or_assign("fitness", toml::array{1.0});
  EXPECT_FALSE(ga.restore_state(bad).ok());
}

}  // namespace
}  // namespace gaitforge::ga
