// gaitforge-evolve through the real file loop with the shifted-sphere evaluator.
#include <gtest/gtest.h>

#include <set>

#include <toml++/toml.h>

#include "gaitforge/ga/algorithm_factory.hpp"
#include "gaitforge/ga/number_text.hpp"
#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : read_lines(file)) {
    std::vector<std::string> fields;
    std::size_t at = 0;
    for (std::size_t comma; (comma = line.find(',', at)) != std::string::npos; at = comma + 1) fields.push_back(line.substr(at, comma - at));
    fields.push_back(line.substr(at));
    rows.push_back(fields);
  }
  return rows;
}

TEST(ga_file_loop, ConvergesOnAShiftedSphereAndLeavesTheRunFolder) {
  TempDir dir;
  SphereRun setup;
  setup.population = 20;
  setup.generations = 20;
  const auto config = write_sphere_config(dir.path(), setup);
  const auto run = dir.path() / "run";
  const ProgramRun result = run_program(evolve_command(config, run, 2), dir.path(), 60);
  ASSERT_TRUE(result.exit.success()) << result.output;

  const auto rows = csv_rows(run / "generations.csv");
  ASSERT_EQ(rows.size(), 21u) << "a header and one row per generation";
  EXPECT_EQ(rows[0], (std::vector<std::string>{"generation", "best", "mean", "worst", "best_genome", "evaluations", "failures", "wall_s"}));
  const double first_best = parse_double(rows[1][1]).value();
  const double last_best = parse_double(rows.back()[1]).value();
  double previous = first_best;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const double best = parse_double(rows[r][1]).value();
    EXPECT_LE(best, previous) << "elites keep the best, so it never gets worse";
    previous = best;
  }
  // Within 0.2 of the optimum is a ball of radius 0.45, 2e-5 of the box [-5, 5]^4: the run's ~350
  // evaluations would land there by chance with a probability under 1 %. The mean follows.
  EXPECT_LT(last_best, 0.2) << result.output;
  EXPECT_LT(last_best, first_best);
  EXPECT_LT(parse_double(rows.back()[2]).value(), 0.2 * parse_double(rows[1][2]).value()) << "the mean fitness falls";

  for (const char* file : {"config.toml", "overrides.toml", "checkpoint.toml", "evaluations.csv", "best.toml", "best.md"}) {
    EXPECT_TRUE(std::filesystem::exists(run / file)) << file;
  }
  for (const char* file : {"params.toml", "fitness.toml", "log.txt", "result.toml"}) {
    EXPECT_TRUE(std::filesystem::exists(run / "gen-000" / "ind-000" / file)) << file;
  }

  // Every genome evaluated once; the counts in generations.csv add up to the journal.
  const auto journal = csv_rows(run / "evaluations.csv");
  std::set<std::vector<std::string>> genomes;
  for (std::size_t r = 1; r < journal.size(); ++r) {
    genomes.insert(std::vector<std::string>(journal[r].begin() + 5, journal[r].begin() + 9));
  }
  EXPECT_EQ(genomes.size(), journal.size() - 1) << "no genome is evaluated twice";
  std::size_t counted = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) counted += std::stoul(rows[r][5]);
  EXPECT_EQ(counted, journal.size() - 1);
  EXPECT_EQ(rows[1][5], "20");
  for (std::size_t r = 2; r < rows.size(); ++r) EXPECT_LE(std::stoul(rows[r][5]), 18u) << "elites are not evaluated again";

  // The best individual as a gait file in the params format.
  const toml::table best = toml::parse_file((run / "best.toml").string());
  std::string genome;
  for (const char* gene : {"x1", "x2", "x3", "x4"}) {
    genome += (genome.empty() ? "" : " ") + format_double(best["genes"][gene].value<double>().value());
  }
  EXPECT_EQ(genome, rows.back()[4]);
  EXPECT_EQ(best["trial"]["seed"].value<std::int64_t>(), 3);
  EXPECT_NE(read_text(run / "best.md").find("| i | x_i |"), std::string::npos) << read_text(run / "best.md");
}

TEST(ga_file_loop, WorkerCountChangesNothingButTime) {
  TempDir dir;
  const auto config = write_sphere_config(dir.path(), SphereRun{});
  ASSERT_TRUE(run_program(evolve_command(config, dir.path() / "one", 1), dir.path(), 60).exit.success());
  ASSERT_TRUE(run_program(evolve_command(config, dir.path() / "three", 3), dir.path(), 60).exit.success());
  EXPECT_EQ(generations_without_wall_time(dir.path() / "one"), generations_without_wall_time(dir.path() / "three"));
  EXPECT_EQ(sorted_journal(dir.path() / "one"), sorted_journal(dir.path() / "three"));
  EXPECT_EQ(read_text(dir.path() / "one" / "best.toml"), read_text(dir.path() / "three" / "best.toml"));
}

TEST(ga_file_loop, OverridesAreKeptForTheRun) {
  TempDir dir;
  const auto config = write_sphere_config(dir.path(), SphereRun{});
  auto command = evolve_command(config, dir.path() / "run", 2);
  command.insert(command.end(), {"--population", "6", "--generations", "2", "--seed", "9", "--trial", "0.5"});
  const ProgramRun result = run_program(command, dir.path(), 60);
  ASSERT_TRUE(result.exit.success()) << result.output;
  EXPECT_EQ(read_lines(dir.path() / "run" / "generations.csv").size(), 3u);
  const toml::table params = toml::parse_file((dir.path() / "run" / "gen-000" / "ind-005" / "params.toml").string());
  EXPECT_EQ(params["trial"]["length_s"].value<double>(), 0.5);
  EXPECT_EQ(params["trial"]["seed"].value<std::int64_t>(), 9);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "run" / "gen-000" / "ind-006"));
}

TEST(ga_file_loop, StopsOnGoalStallAndWallClock) {
  struct Case {
    std::string stop_lines;
    std::string reason;
  };
  const Case cases[] = {
      {"fitness_goal = 4.0", "stopped: fitness goal reached after "},
      // Any improvement below 1e9 counts as a stall: generations 1 and 2 stall, then it stops.
      {"stall_generations = 2\nstall_tolerance = 1e9", "stopped: best fitness stalled after 3 generations"},
      {"max_wall_s = 0.001", "stopped: wall-clock limit reached after 1 generations"},
  };
  for (const Case& c : cases) {
    TempDir dir;
    SphereRun setup;
    setup.generations = 50;
    setup.stop_lines = c.stop_lines;
    const ProgramRun run = run_program(evolve_command(write_sphere_config(dir.path(), setup), dir.path() / "run", 2), dir.path(), 60);
    ASSERT_TRUE(run.exit.success()) << run.output;
    EXPECT_NE(run.output.find(c.reason), std::string::npos) << run.output;
    EXPECT_LT(read_lines(dir.path() / "run" / "generations.csv").size(), 50u);
  }
}

TEST(ga_file_loop, RefusesABadConfigAndAnExistingRun) {
  TempDir dir;
  write_text(dir.path() / "bad.toml", "[ga]\npopulation = 0\n");
  const ProgramRun bad = run_program(evolve_command(dir.path() / "bad.toml", dir.path() / "run", 1), dir.path(), 20);
  EXPECT_EQ(bad.exit.code, 1);
  EXPECT_NE(bad.output.find("bad.toml:2:14: key 'ga.population': must be within [2, 10000000], is 0"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "run"));

  SphereRun small;
  small.generations = 1;
  const auto config = write_sphere_config(dir.path(), small);
  ASSERT_TRUE(run_program(evolve_command(config, dir.path() / "run", 1), dir.path(), 20).exit.success());
  const ProgramRun again = run_program(evolve_command(config, dir.path() / "run", 1), dir.path(), 20);
  EXPECT_EQ(again.exit.code, 1);
  EXPECT_NE(again.output.find("already holds a run; continue it with --resume"), std::string::npos) << again.output;
}

TEST(ga_file_loop, AnUnknownAlgorithmFlagNamesTheKnownOnes) {
  TempDir dir;
  const auto config = write_sphere_config(dir.path(), SphereRun{});
  std::vector<std::string> command = evolve_command(config, dir.path() / "run", 1);
  command.insert(command.end(), {"--algorithm", "annealing"});
  const ProgramRun run = run_program(command, dir.path(), 20);
  EXPECT_NE(run.exit.code, 0);
  for (std::string_view name : algorithm_names()) EXPECT_NE(run.output.find(name), std::string::npos) << name << "\n" << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "run"));
}

}  // namespace
}  // namespace gaitforge::ga
