// The agent against the real gaitforge-server in sync mode (skipped until both programs are
// built into GAITFORGE_BIN_DIR).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "child_process.hpp"

namespace {

namespace fs = std::filesystem;
using gaitforge::testing::Child;

const fs::path kBin = GAITFORGE_BIN_DIR;
const fs::path kGaits = fs::path(GAITFORGE_SOURCE_DIR) / "configs" / "gaits";

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class AgentEndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kBin / "gaitforge-server") || !fs::exists(kBin / "gaitforge-agent")) {
      GTEST_SKIP() << "gaitforge-server or gaitforge-agent not built in " << kBin;
    }
    dir_ = fs::temp_directory_path() / fmt::format("gaitforge-agent-e2e-{}-{}", ::getpid(),
                                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    server_ = Child::spawn({(kBin / "gaitforge-server").string(), "--sync", "--agent-port", "0", "--server-port", "0",
                            "--no-referee", "--seed", "7"},
                           true, dir_ / "server.err");
    const std::string line = server_.read_line();
    ASSERT_EQ(std::sscanf(line.c_str(), "listening agent=%d monitor=%d", &agent_port_, &monitor_port_), 2) << line;
  }

  void TearDown() override {
    server_.stop();
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_);
  }

  // Runs the agent with a gait file; returns its exit code.
  int run_agent(const fs::path& gait, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {(kBin / "gaitforge-agent").string(), "--port", std::to_string(agent_port_),
                                     "--monitor-port", std::to_string(monitor_port_), "--gait", gait.string(),
                                     "--fitness-out", (dir_ / "fitness.toml").string(), "--trace-out",
                                     (dir_ / "trace.csv").string(), "--sync"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    agent_ = Child::spawn(argv, false, dir_ / "agent.err");
    return agent_.wait();
  }

  toml::table fitness() const { return toml::parse_file((dir_ / "fitness.toml").string()); }

  fs::path dir_;
  Child server_;
  Child agent_;
  int agent_port_ = 0;
  int monitor_port_ = 0;
};

TEST_F(AgentEndToEnd, StandStillStaysUpAndScoresTheInitialDistance) {
  ASSERT_EQ(run_agent(kGaits / "stand-still.toml"), 0) << slurp(dir_ / "agent.err");
  const toml::table f = fitness();
  EXPECT_EQ(f["fell"].value<bool>(), false);
  EXPECT_NEAR(*f["d_ball_m"].value<double>(), 15.0, 0.1);
  EXPECT_LT(*f["theta_rad_s"].value<double>(), 0.05);
  EXPECT_NEAR(*f["fitness"].value<double>(), *f["d_ball_m"].value<double>() + *f["theta_rad_s"].value<double>(), 1e-9);
  EXPECT_NEAR(*f["sim_time_s"].value<double>(), 11.0, 0.03);  // 1 s ramp + 10 s gait
  // The trace: placed at (-13, 0) facing +x, and a row per cycle.
  std::ifstream trace(dir_ / "trace.csv");
  std::string header, row;
  std::getline(trace, header);
  int rows = 0, gait_rows = 0;
  while (std::getline(trace, row)) {
    ++rows;
    if (row.find(",gait,") != std::string::npos) {
      ++gait_rows;
      std::vector<std::string> cells;
      std::stringstream s(row);
      for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
      EXPECT_NEAR(std::stod(cells[4]), -13.0, 0.05);  // torso_x_m
      EXPECT_NEAR(std::stod(cells[9]), 0.0, 2.0);     // torso_heading_deg
    }
  }
  EXPECT_EQ(gait_rows, 500);
  EXPECT_GT(rows, 550);
}

TEST_F(AgentEndToEnd, Table1GaitRunsItsTrialAndWritesTheFitnessFile) {
  ASSERT_EQ(run_agent(kGaits / "paper-table1.toml"), 0) << slurp(dir_ / "agent.err");
  const toml::table f = fitness();
  const bool fell = *f["fell"].value<bool>();
  const double sim_time_s = *f["sim_time_s"].value<double>();
  // Either to the end of its trial, or a fall that ends it early (and is penalised).
  if (fell) {
    EXPECT_LT(sim_time_s, 11.0);
    EXPECT_NEAR(*f["fell_at_s"].value<double>(), sim_time_s, 1e-9);
    EXPECT_NEAR(*f["fitness"].value<double>(), *f["d_ball_m"].value<double>() + *f["theta_rad_s"].value<double>() + 15.0, 1e-9);
  } else {
    EXPECT_NEAR(sim_time_s, 11.0, 0.03);
  }
  EXPECT_GT(*f["theta_rad_s"].value<double>(), 0.0);  // it moved
  // The plot script draws the paper's Fig. 4 and 5 from this trace.
  const fs::path script = fs::path(GAITFORGE_SOURCE_DIR) / "tools" / "plot_trace.py";
  if (fs::exists("/usr/bin/python3")) {
    Child plot = Child::spawn({"/usr/bin/python3", script.string(), (dir_ / "trace.csv").string(), "--out",
                               (dir_ / "plot").string()},
                              false, dir_ / "plot.err");
    EXPECT_EQ(plot.wait(), 0) << slurp(dir_ / "plot.err");
    EXPECT_GT(fs::file_size(dir_ / "plot-fig4.png"), 1000u);
    EXPECT_GT(fs::file_size(dir_ / "plot-fig5.png"), 1000u);
  }
  std::cout << "Table 1: fell=" << fell << " after " << sim_time_s << " s, distance "
            << *f["distance_m"].value<double>() << " m, d_ball " << *f["d_ball_m"].value<double>() << " m\n";
}

TEST_F(AgentEndToEnd, SameSeedSameTrial) {
  ASSERT_EQ(run_agent(kGaits / "crouch-sway.toml"), 0) << slurp(dir_ / "agent.err");
  const std::string first = slurp(dir_ / "fitness.toml");
  server_.stop();
  SetUp();
  ASSERT_EQ(run_agent(kGaits / "crouch-sway.toml"), 0) << slurp(dir_ / "agent.err");
  EXPECT_EQ(slurp(dir_ / "fitness.toml"), first);
}

TEST_F(AgentEndToEnd, ServerGoingAwayIsAnErrorNotAHang) {
  // A long trial; the server is stopped under it.
  std::vector<std::string> argv = {(kBin / "gaitforge-agent").string(), "--port", std::to_string(agent_port_),
                                   "--monitor-port", std::to_string(monitor_port_), "--gait",
                                   (kGaits / "stand-still.toml").string(), "--trial", "100000"};
  agent_ = Child::spawn(argv, false, dir_ / "agent.err");
  ::usleep(300 * 1000);
  server_.stop();
  EXPECT_EQ(agent_.wait(), 1);
  const std::string err = slurp(dir_ / "agent.err");
  EXPECT_NE(err.find("the server closed the"), std::string::npos) << err;
}

}  // namespace
