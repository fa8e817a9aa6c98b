// The GA operators with fixed seeds, against MATLAB's definitions (paper/TABLE1.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "gaitforge/ga/operators.hpp"
#include "gaitforge/ga/rng.hpp"

namespace gaitforge::ga {
namespace {

const std::vector<GeneSpec> kGenes{{"a", -1.0, 1.0}, {"b", 0.0, 10.0}, {"c", 5.0, 6.0}, {"d", -100.0, -50.0}};

TEST(ga_rng, SameSeedSameSequenceAndStateRoundTrips) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.uniform01(), b.uniform01());
  auto restored = Rng::from_state(a.state());
  ASSERT_TRUE(restored.ok());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.uniform01(), restored->uniform01());
  EXPECT_FALSE(Rng::from_state("not a state").ok());
}

TEST(ga_rng, DrawsAreFixedByTheStandard) {
  // The 10000th output of mt19937_64 seeded 5489 is 9981545732273789042 (C++ [rand.predef]);
  // uniform01 keeps its top 53 bits, one engine output per draw.
  Rng rng(5489);
  for (int i = 1; i < 10000; ++i) rng.uniform01();
  EXPECT_EQ(rng.uniform01(), static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53);
}

TEST(ga_rng, DrawsStayInRange) {
  Rng rng(7);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = rng.uniform(-3.0, 2.0);
    ASSERT_GE(v, -3.0);
    ASSERT_LE(v, 2.0);
    ASSERT_LT(rng.below(7), 7u);
  }
}

TEST(ga_operators, RouletteFrequenciesFollowTheWeights) {
  // 200000 draws: a frequency's standard deviation is at most 0.0011, so a tolerance of 0.006
  // is more than five of them, while a wrong wheel (off by one slot) misses by 0.1 or more.
  const std::vector<double> weights{1.0, 2.0, 3.0, 4.0, 0.0};
  Rng rng(1);
  const std::size_t draws = 200000;
  const std::vector<std::size_t> chosen = roulette(weights, draws, rng);
  ASSERT_EQ(chosen.size(), draws);
  std::vector<double> count(weights.size(), 0.0);
  for (std::size_t index : chosen) count[index] += 1;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    EXPECT_NEAR(count[i] / static_cast<double>(draws), weights[i] / 10.0, 0.006) << "slot " << i;
  }
  EXPECT_EQ(count[4], 0.0) << "a zero weight is never drawn";
}

TEST(ga_operators, RankScalingGivesOneOverSqrtRankForMinimisation) {
  const std::vector<double> fitness{3.0, 1.0, 2.0, 1.0};
  const std::vector<double> expectation = rank_scaling(fitness, 8.0);
  // Ranks: index 1 (first of the tied 1.0s) = 1, index 3 = 2, index 2 = 3, index 0 = 4.
  const double sum = 1.0 + 1.0 / std::sqrt(2.0) + 1.0 / std::sqrt(3.0) + 0.5;
  EXPECT_NEAR(expectation[1], 8.0 / sum, 1e-12);
  EXPECT_NEAR(expectation[3], 8.0 / std::sqrt(2.0) / sum, 1e-12);
  EXPECT_NEAR(expectation[2], 8.0 / std::sqrt(3.0) / sum, 1e-12);
  EXPECT_NEAR(expectation[0], 8.0 * 0.5 / sum, 1e-12);
  EXPECT_NEAR(std::accumulate(expectation.begin(), expectation.end(), 0.0), 8.0, 1e-12);
}

TEST(ga_operators, LinearScalingPutsTheBestAtTwiceTheMean) {
  const std::vector<double> fitness{4.0, 1.0, 2.0, 5.0};
  const std::vector<double> expectation = linear_scaling(fitness, 4.0);
  EXPECT_NEAR(std::accumulate(expectation.begin(), expectation.end(), 0.0), 4.0, 1e-12);
  const double mean = 1.0;  // 4 expectations summing to 4
  EXPECT_NEAR(expectation[1], 2.0 * mean, 1e-12);
  EXPECT_GT(expectation[2], expectation[0]);
  for (double e : expectation) EXPECT_GE(e, 0.0);
  const std::vector<double> equal = linear_scaling(std::vector<double>{3.0, 3.0}, 2.0);
  EXPECT_DOUBLE_EQ(equal[0], 1.0);
  EXPECT_DOUBLE_EQ(equal[1], 1.0);
}

TEST(ga_operators, ScatteredCrossoverTakesEveryGeneFromOneParent) {
  const Genome first{0.1, 1.1, 5.1, -60.0};
  const Genome second{0.9, 9.9, 5.9, -90.0};
  Rng rng(3);
  std::size_t from_first = 0;
  const int children = 5000;
  for (int c = 0; c < children; ++c) {
    const Genome child = scattered_crossover(first, second, rng);
    ASSERT_EQ(child.size(), first.size());
    for (std::size_t i = 0; i < child.size(); ++i) {
      ASSERT_TRUE(child[i] == first[i] || child[i] == second[i]) << "gene " << i;
      from_first += child[i] == first[i];
    }
  }
  // A fair mask: 20000 genes, standard deviation 0.0035 of the fraction; tolerance 0.02.
  EXPECT_NEAR(static_cast<double>(from_first) / (children * 4.0), 0.5, 0.02);
}

TEST(ga_operators, UniformMutationRedrawsAtTheRateWithinBounds) {
  const Genome parent{0.0, 5.0, 5.5, -75.0};
  Rng rng(4);
  std::size_t changed = 0;
  const int children = 5000;
  for (int c = 0; c < children; ++c) {
    const Genome child = uniform_mutation(parent, kGenes, 0.5, rng);
    ASSERT_TRUE(within_bounds(child, kGenes));
    for (std::size_t i = 0; i < child.size(); ++i) changed += child[i] != parent[i];
  }
  // Rate 0.5 over 20000 genes: standard deviation 0.0035; tolerance 0.02.
  EXPECT_NEAR(static_cast<double>(changed) / (children * 4.0), 0.5, 0.02);
  EXPECT_EQ(uniform_mutation(parent, kGenes, 0.0, rng), parent);
  const Genome all = uniform_mutation(parent, kGenes, 1.0, rng);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_NE(all[i], parent[i]);
}

TEST(ga_operators, RandomGenomesCoverTheBounds) {
  Rng rng(5);
  double low = 1e9;
  double high = -1e9;
  for (int i = 0; i < 2000; ++i) {
    const Genome genome = random_genome(kGenes, rng);
    ASSERT_TRUE(within_bounds(genome, kGenes));
    low = std::min(low, genome[1]);
    high = std::max(high, genome[1]);
  }
  EXPECT_LT(low, 0.1);
  EXPECT_GT(high, 9.9);
}

TEST(ga_operators, GenerationSizesAsMatlabCountsThem) {
  const GenerationPlan paper = plan_generation(100, 10, 0.8);
  EXPECT_EQ(paper.elites, 10u);
  EXPECT_EQ(paper.crossover, 72u);
  EXPECT_EQ(paper.mutation, 18u);
  EXPECT_EQ(paper.parents(), 162u);
  const GenerationPlan small = plan_generation(4, 10, 0.8);
  EXPECT_EQ(small.elites, 3u) << "elites = min(configured, population - 1)";
  EXPECT_EQ(small.crossover + small.mutation, 1u);
  const GenerationPlan all_mutation = plan_generation(20, 2, 0.0);
  EXPECT_EQ(all_mutation.crossover, 0u);
  EXPECT_EQ(all_mutation.mutation, 18u);
}

TEST(ga_operators, RankOrderIsStableOnTies) {
  const std::vector<double> fitness{2.0, 1.0, 2.0, 0.5};
  EXPECT_EQ(rank_order(fitness), (std::vector<std::size_t>{3, 1, 0, 2}));
}

}  // namespace
}  // namespace gaitforge::ga
