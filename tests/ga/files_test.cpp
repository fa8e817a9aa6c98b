// The files of the loop: params out, fitness in, the journal, numbers as text, the command template.
#include <gtest/gtest.h>

#include <fstream>

#include "gaitforge/ga/command_template.hpp"
#include "gaitforge/ga/fitness_file.hpp"
#include "gaitforge/ga/journal.hpp"
#include "gaitforge/ga/number_text.hpp"
#include "gaitforge/ga/params_file.hpp"
#include "gaitforge/ga/rng.hpp"
#include "test_support.hpp"

namespace gaitforge::ga {
namespace {

using test::read_text;
using test::TempDir;
using test::write_text;

Expected<double> fitness_of(const std::string& text) {
  TempDir dir;
  write_text(dir.path() / "fitness.toml", text);
  return read_fitness_file(dir.path() / "fitness.toml");
}

TEST(ga_fitness_file, ReadsTheContractTheShortFormAndABareNumber) {
  EXPECT_EQ(fitness_of("fitness = 3.25\nd_ball_m = 3.0\ntheta_rad_s = 0.25\nfell = false\n").value(), 3.25);
  EXPECT_EQ(fitness_of("fitness = 2").value(), 2.0);
  EXPECT_EQ(fitness_of("  0.20311\n").value(), 0.20311);
}

TEST(ga_fitness_file, MissingGarbageAndNanAreFailures) {
  TempDir dir;
  EXPECT_EQ(read_fitness_file(dir.path() / "none.toml").error().message(), "no fitness file none.toml");
  EXPECT_EQ(fitness_of("fitness = nan\n").error().message(), "fitness is nan");
  EXPECT_EQ(fitness_of("fitness = inf\n").error().message(), "fitness is inf");
  EXPECT_EQ(fitness_of("speed = 1.0\n").error().message(), "fitness file has no 'fitness' key");
  EXPECT_EQ(fitness_of("fitness = \"good\"\n").error().message(), "fitness file: 'fitness' is not a number");
  EXPECT_FALSE(fitness_of("").ok());
  EXPECT_NE(fitness_of("fitness = = banana").error().message().find("neither a number nor TOML"), std::string::npos);
}

TEST(ga_number_text, DoublesRoundTripExactlyAndReadAsTomlFloats) {
  Rng rng(9);
  for (int i = 0; i < 10000; ++i) {
    const double value = rng.uniform(-500, 500) * (i % 3 == 0 ? 1e-9 : 1.0);
    ASSERT_EQ(parse_double(format_double(value)).value(), value);
  }
  EXPECT_EQ(format_double(2.0), "2.0");
  EXPECT_EQ(format_double(-0.5), "-0.5");
  EXPECT_FALSE(parse_double("1.5x").has_value());
  EXPECT_FALSE(parse_double("").has_value());
}

TEST(ga_params_file, HoldsGenesInOrderAndTheTrialWithTheSeed) {
  RunConfig config;
  config.genes = {{"A1", 0, 30}, {"phi1", -3.2, 3.2}, {"T", 0.3, 1}};
  config.trial = toml::table{{"length_s", 10.0}, {"start", toml::array{-13.0, 0.0, 0.0}}};
  config.seed = 42;
  const Genome genome{12.345678901234567, -0.1, 0.5};
  const std::string text = params_text(config, genome);
  EXPECT_EQ(text.rfind("[genes]\nA1 = 12.345678901234567\nphi1 = -0.1\nT = 0.5\n", 0), 0u) << text;
  const toml::table parsed = toml::parse(text);
  EXPECT_EQ(parsed["genes"]["A1"].value<double>(), genome[0]);
  EXPECT_EQ(parsed["trial"]["seed"].value<std::int64_t>(), 42);
  EXPECT_EQ(parsed["trial"]["length_s"].value<double>(), 10.0);
  EXPECT_EQ(parsed["trial"]["start"][0].value<double>(), -13.0);
}

TEST(ga_params_file, AtomicWriteLeavesOnlyTheFile) {
  TempDir dir;
  ASSERT_TRUE(write_file_atomically(dir.path() / "a.toml", "x = 1\n").ok());
  EXPECT_EQ(read_text(dir.path() / "a.toml"), "x = 1\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
}

TEST(ga_journal, AppendsReopensAndDropsACutLine) {
  TempDir dir;
  const std::vector<GeneSpec> genes{{"x1", 0, 1}, {"x2", 0, 1}};
  const std::filesystem::path file = dir.path() / "evaluations.csv";
  {
    auto journal = Journal::open(file, genes);
    ASSERT_TRUE(journal.ok()) << journal.error().message();
    ASSERT_TRUE(journal->append({0, 3, {0.1, 0.7}, 1.5, 1, false, ""}).ok());
    ASSERT_TRUE(journal->append({1, 4, {0.2, 0.3}, 1000.0, 2, true, "timed out, after 1 s"}).ok());
  }
  std::ofstream(file, std::ios::app) << "2,5,ok,1,0.5,0.1";  // a kill mid-write
  auto journal = Journal::open(file, genes);
  ASSERT_TRUE(journal.ok()) << journal.error().message();
  ASSERT_EQ(journal->entries().size(), 2u);
  EXPECT_EQ(journal->entries()[0].genes, (Genome{0.1, 0.7}));
  EXPECT_EQ(journal->entries()[1].individual, 4u);
  EXPECT_TRUE(journal->entries()[1].failed);
  EXPECT_EQ(journal->entries()[1].reason, "timed out; after 1 s");
  ASSERT_TRUE(journal->append({2, 5, {0.5, 0.5}, 0.25, 1, false, ""}).ok());
  auto again = Journal::open(file, genes);
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(again->entries().size(), 3u);
}

TEST(ga_command_template, ExpandsEveryPlaceholder) {
  const CommandPlaceholders values{"/r/p.toml", "/r/f.toml", "/r/t.csv", "7", "/r", "/bin/x"};
  const std::vector<std::string> command{"{bindir}/trial", "--params={params}", "{fitness}", "{trace}", "{seed}", "{workdir}", "plain"};
  EXPECT_EQ(expand_command(command, values),
            (std::vector<std::string>{"/bin/x/trial", "--params=/r/p.toml", "/r/f.toml", "/r/t.csv", "7", "/r", "plain"}));
  EXPECT_FALSE(check_template_argument("{params").ok());
  EXPECT_FALSE(check_template_argument("{home}").ok());
  EXPECT_TRUE(check_template_argument("no placeholder").ok());
}

}  // namespace
}  // namespace gaitforge::ga
