// Evaluations that crash, hang, write garbage or nothing: retried once with the same command,
// then scored with the penalty and logged with the reason; the run goes on and no process is left.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

struct Fault {
  std::string mode;
  std::string reason;  // part of the logged reason
};

void PrintTo(const Fault& fault, std::ostream* out) { *out << fault.mode; }

// The failures field of a generations.csv row (the last but one).
std::string failures_column(const std::filesystem::path& run, std::size_t row) {
  const std::string line = read_lines(run / "generations.csv").at(row);
  const std::size_t last = line.rfind(',');
  const std::size_t before = line.rfind(',', last - 1);
  return line.substr(before + 1, last - before - 1);
}

class ga_faults : public ::testing::TestWithParam<Fault> {};

std::string journal_line_of(const std::filesystem::path& run, const std::string& prefix) {
  for (const std::string& line : read_lines(run / "evaluations.csv")) {
    if (line.rfind(prefix, 0) == 0) return line;
  }
  return {};
}

TEST_P(ga_faults, RetriedScoredLoggedAndTheRunGoesOn) {
  TempDir dir;
  SphereRun setup;
  setup.population = 6;
  setup.generations = 2;
  setup.timeout_s = 0.5;
  setup.fault = GetParam().mode;
  setup.fault_on = "gen-000/ind-002";
  const auto run = dir.path() / "run";
  const ProgramRun result = run_program(evolve_command(write_sphere_config(dir.path(), setup), run, 2), dir.path(), 60);
  ASSERT_TRUE(result.exit.success()) << result.output;
  EXPECT_EQ(read_lines(run / "generations.csv").size(), 3u) << "both generations ran";

  const std::string line = journal_line_of(run, "0,2,");
  EXPECT_EQ(line.rfind("0,2,failed,2,1000.0,", 0), 0u) << line;
  EXPECT_NE(line.find(GetParam().reason), std::string::npos) << line;
  const toml::table verdict = toml::parse_file((run / "gen-000" / "ind-002" / "result.toml").string());
  EXPECT_EQ(verdict["status"].value<std::string>(), "failed");
  EXPECT_EQ(verdict["attempts"].value<std::int64_t>(), 2);
  EXPECT_NE(verdict["reason"].value_or(std::string{}).find(GetParam().reason), std::string::npos);
  const std::string log = read_text(run / "gen-000" / "ind-002" / "log.txt");
  EXPECT_NE(log.find("== attempt 2 failed: "), std::string::npos) << log;
  EXPECT_NE(result.output.find("gen 0 ind 002: failed 2 time(s)"), std::string::npos) << result.output;
  EXPECT_EQ(failures_column(run, 1), "1") << "generations.csv counts the failure";

  const auto pids = pids_below(run, "pids.txt");
  EXPECT_GE(pids.size(), 6u + 1u);
  EXPECT_TRUE(survivors(pids, 2.0).empty()) << "no evaluation process outlives the run";
}

INSTANTIATE_TEST_SUITE_P(Modes, ga_faults,
                         ::testing::Values(Fault{"crash", "killed by signal 6"}, Fault{"hang", "timed out after 0.5 s"},
                                           Fault{"garbage", "neither a number nor TOML"},
                                           Fault{"nothing", "no fitness file fitness.toml"},
                                           Fault{"nonzero", "exit code 3: sphere evaluator: misbehaving"},
                                           Fault{"nan", "fitness is nan"}),
                         [](const auto& test_info) { return test_info.param.mode; });

TEST(ga_faults_once, ASecondAttemptThatWorksCounts) {
  TempDir dir;
  SphereRun setup;
  setup.population = 6;
  setup.generations = 1;
  setup.fault = "crash";
  setup.fault_on = "gen-000/ind-004";
  setup.fault_once = true;
  const auto run = dir.path() / "run";
  const ProgramRun result = run_program(evolve_command(write_sphere_config(dir.path(), setup), run, 2), dir.path(), 60);
  ASSERT_TRUE(result.exit.success()) << result.output;
  EXPECT_EQ(journal_line_of(run, "0,4,").rfind("0,4,ok,2,", 0), 0u) << journal_line_of(run, "0,4,");
  EXPECT_EQ(failures_column(run, 1), "0") << "a retry that works is no failure";
}

}  // namespace
}  // namespace gaitforge::ga
