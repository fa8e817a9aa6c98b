// The agent against the real gaitforge-server in sync mode (skipped until both programs are
// built into GAITFORGE_BIN_DIR).
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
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

  // A fresh server, so that the next trial starts as the first did.
  void restart_server() {
    server_.stop();
    SetUp();
  }

  // paper-19-sym-straight.toml's genes in `family` (plus `extra_genes` lines), its trial for
  // `length_s` from its start moved by (dx, dy, dyaw) and commanding `yaw_rate_deg_s`; the
  // fitness file's text.
  std::string run_straight_gait(const std::string& family, const std::string& extra_genes, double length_s,
                                std::array<double, 3> moved = {}, double yaw_rate_deg_s = 0.0) {
    std::string gait = slurp(kGaits / "paper-19-sym-straight.toml");
    auto replace = [&](const std::string& from, const std::string& to) {
      const std::size_t at = gait.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) gait.replace(at, from.size(), to);
    };
    replace("\"../families/paper-19-sym.toml\"", fmt::format("\"{}\"", (kGaits.parent_path() / "families" / family).string()));
    replace("[genes]\n", "[genes]\n" + extra_genes);
    replace("length_s = 20.0", fmt::format("length_s = {}\ncommanded_yaw_rate_deg_s = {}", length_s, yaw_rate_deg_s));
    replace("start = [-14.0, 0.0, 0.0]", fmt::format("start = [{}, {}, {}]", -14.0 + moved[0], moved[1], moved[2]));
    const fs::path params = dir_ / "params.toml";
    std::ofstream(params) << gait;
    EXPECT_EQ(run_agent(params), 0) << slurp(dir_ / "agent.err");
    return slurp(dir_ / "fitness.toml");
  }

  // A get-up trial after configs/motions/lay-down-<side>.toml whose get-up motion only holds the
  // arms: the robot must lie still on that side and stay down.
  void expect_lying_still_after(const std::string& side) {
    const fs::path lay_down = fs::path(GAITFORGE_SOURCE_DIR) / "configs" / "motions" / ("lay-down-" + side + ".toml");
    std::ofstream(dir_ / "hold.toml") << "[[keyframe]]\nduration_s = 0.2\njoints = { lae1 = -90, rae1 = -90 }\n"
                                      << "[trial]\nlength_s = 1.0\nstart = [0.0, 0.0, 0.0]\nball = [5.0, 5.0]\n"
                                      << "[fitness]\nkind = \"getup\"\nlay_down = \"" << lay_down.string() << "\"\n";
    ASSERT_EQ(run_agent(dir_ / "hold.toml"), 0) << slurp(dir_ / "agent.err");
    const toml::table f = fitness();
    EXPECT_EQ(f["lying_side"].value<std::string>(), side);
    EXPECT_EQ(f["lay_still"].value<bool>(), true);
    EXPECT_EQ(f["got_up"].value<bool>(), false);
    EXPECT_LT(*f["uprightness_max"].value<double>(), 0.3);
    EXPECT_LT(*f["getup_started_at_s"].value<double>(), 3.0);  // lay-down 1.2 s, then 0.5 s lying still
  }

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

TEST_F(AgentEndToEnd, StandingStillTheZmpAndCentreOfPressureStayInsideTheFeet) {
  ASSERT_EQ(run_agent(kGaits / "stand-still.toml"), 0) << slurp(dir_ / "agent.err");
  const double margin_min_m = *fitness()["support_margin_min_m"].value<double>();
  EXPECT_GT(margin_min_m, 0.03);  // the CoM 7 cm ahead of the heels, 9.5 cm from the outer edges
  std::ifstream trace(dir_ / "trace.csv");
  std::string line;
  std::getline(trace, line);
  std::map<std::string, std::size_t> at;
  {
    std::stringstream s(line);
    std::size_t i = 0;
    for (std::string name; std::getline(s, name, ',');) at[name] = i++;
  }
  for (const char* name : {"lfoot_yaw_deg", "rfoot_yaw_deg", "lfoot_force_n", "rfoot_force_n", "cop_x_m", "cop_y_m",
                           "zmp_x_m", "zmp_y_m", "support_margin_m"}) {
    ASSERT_TRUE(at.contains(name)) << name;
  }
  const double weight_n = 4.6071 * 9.81;
  int rows_with_zmp = 0;
  double smallest_margin_m = 1.0;
  while (std::getline(trace, line)) {
    if (line.find(",gait,") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    auto value = [&](const char* name) { return std::stod(cells.at(at[name])); };
    EXPECT_NEAR(value("lfoot_force_n") + value("rfoot_force_n"), weight_n, 0.05 * weight_n) << line;
    EXPECT_NEAR(value("lfoot_force_n"), value("rfoot_force_n"), 0.1 * weight_n);
    EXPECT_NEAR(value("lfoot_yaw_deg"), 0.0, 2.0);
    // The feet face +x: their soles (0.16 m along x, 0.08 m across) bound the centre of pressure.
    const double feet_x_m = (value("lfoot_x_m") + value("rfoot_x_m")) / 2;
    EXPECT_LT(std::abs(value("cop_x_m") - feet_x_m), 0.08);
    EXPECT_LT(value("cop_y_m"), value("lfoot_y_m") + 0.04);
    EXPECT_GT(value("cop_y_m"), value("rfoot_y_m") - 0.04);
    if (cells.at(at["zmp_x_m"]).empty()) continue;
    ++rows_with_zmp;
    EXPECT_NEAR(value("zmp_x_m"), value("com_x_m"), 0.005);  // standing: no acceleration to speak of
    EXPECT_NEAR(value("zmp_y_m"), value("com_y_m"), 0.005);
    EXPECT_GT(value("support_margin_m"), 0.0);
    smallest_margin_m = std::min(smallest_margin_m, value("support_margin_m"));
  }
  EXPECT_GT(rows_with_zmp, 480);  // all but the first and last few cycles of the 500
  EXPECT_NEAR(smallest_margin_m, margin_min_m, 1e-5) << "the fitness file's margin is the trace's smallest";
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
    EXPECT_GT(fs::file_size(dir_ / "plot-zmp.png"), 1000u);
  }
  std::cout << "Table 1: fell=" << fell << " after " << sim_time_s << " s, distance "
            << *f["distance_m"].value<double>() << " m, d_ball " << *f["d_ball_m"].value<double>() << " m\n";
}

TEST_F(AgentEndToEnd, ATurnTrialScoresItsTurnRateDriftAndFall) {
  // The evolved left turn: 140.1 deg/s, 0.14 m from its start at most (its file's comment).
  ASSERT_EQ(run_agent(kGaits / "turn-left-best.toml"), 0) << slurp(dir_ / "agent.err");
  const toml::table f = fitness();
  const double rate_deg_s = *f["turn_rate_deg_s"].value<double>();
  const double drift_m = *f["position_drift_max_m"].value<double>();
  EXPECT_EQ(f["fell"].value<bool>(), false);
  EXPECT_NEAR(rate_deg_s, *f["heading_drift_deg"].value<double>() / 10.0, 1e-9);  // over the 10 s of gait
  EXPECT_GT(rate_deg_s, 30.0);  // to the left
  EXPECT_LT(drift_m, 0.5);
  EXPECT_GE(drift_m, *f["distance_m"].value<double>());
  EXPECT_NEAR(*f["fitness"].value<double>(), -rate_deg_s * 3.141592653589793 / 180.0 + 1.0 * drift_m, 1e-9);
}

// The shipped get-up motions, each from its nominal lying pose (tools/bench-getup.py varies it).
TEST_F(AgentEndToEnd, TheShippedGetupMotionGetsUpFromTheBack) {
  ASSERT_EQ(run_agent(fs::path(GAITFORGE_SOURCE_DIR) / "configs" / "motions" / "getup-back.toml"), 0) << slurp(dir_ / "agent.err");
  const toml::table f = fitness();
  EXPECT_EQ(f["lying_side"].value<std::string>(), "back");
  EXPECT_EQ(f["got_up"].value<bool>(), true);
  EXPECT_LT(*f["getup_time_s"].value<double>(), 5.0);  // 3.36 s when it was shipped
  EXPECT_GT(*f["uprightness_end"].value<double>(), 0.95);
}

TEST_F(AgentEndToEnd, TheShippedGetupMotionGetsUpFromTheFront) {
  ASSERT_EQ(run_agent(fs::path(GAITFORGE_SOURCE_DIR) / "configs" / "motions" / "getup-front.toml"), 0) << slurp(dir_ / "agent.err");
  const toml::table f = fitness();
  EXPECT_EQ(f["lying_side"].value<std::string>(), "front");
  EXPECT_EQ(f["got_up"].value<bool>(), true);
  EXPECT_LT(*f["getup_time_s"].value<double>(), 5.0);  // 3.00 s when it was shipped
  EXPECT_GT(*f["uprightness_end"].value<double>(), 0.95);
}

// A robot type's own get-ups (configs/player/default.toml [motions.typeN]), each run as its type.
TEST_F(AgentEndToEnd, TheShippedGetupsOfOtherRobotTypesGetUp) {
  const std::vector<std::pair<std::string, std::string>> motions{
      {"getup-front-type1.toml", "1"}, {"getup-front-type1.toml", "3"}, {"getup-front-type1.toml", "4"},
      {"getup-back-type1.toml", "1"}, {"getup-back-type3.toml", "3"}, {"getup-back-type4.toml", "4"}};
  for (const auto& [motion, type] : motions) {
    if (&motion != &motions.front().first) restart_server();
    ASSERT_EQ(run_agent(fs::path(GAITFORGE_SOURCE_DIR) / "configs" / "motions" / motion, {"--type", type}), 0)
        << motion << " as type " << type << ": " << slurp(dir_ / "agent.err");
    const toml::table f = fitness();
    EXPECT_EQ(f["got_up"].value<bool>(), true) << motion << " as type " << type;
    EXPECT_LT(*f["getup_time_s"].value<double>(), 5.0) << motion << " as type " << type;  // the get-up target's limit
    EXPECT_GT(*f["uprightness_end"].value<double>(), 0.95) << motion << " as type " << type;
  }
}

TEST_F(AgentEndToEnd, TheFrontLayDownMotionLaysTheRobotStillOnItsFront) { expect_lying_still_after("front"); }
TEST_F(AgentEndToEnd, TheBackLayDownMotionLaysTheRobotStillOnItsBack) { expect_lying_still_after("back"); }

TEST_F(AgentEndToEnd, SameSeedSameTrial) {
  ASSERT_EQ(run_agent(kGaits / "crouch-sway.toml"), 0) << slurp(dir_ / "agent.err");
  const std::string first = slurp(dir_ / "fitness.toml");
  server_.stop();
  SetUp();
  ASSERT_EQ(run_agent(kGaits / "crouch-sway.toml"), 0) << slurp(dir_ / "agent.err");
  EXPECT_EQ(slurp(dir_ / "fitness.toml"), first);
}

// Heading control (heading_control.hpp) on the straight 19-gene walk: the hip rolls steer by
// 0.1 deg per degree of heading error.
const std::string kHipRollSteering =
    "K_heading_hip_roll = 0.1\nK_heading_rate_hip_roll = 0.0\nK_heading_lhyp = 0.0\nK_heading_rhyp = 0.0\nP_heading_average = 0.0\n";

TEST_F(AgentEndToEnd, HeadingControlWithAllGainsZeroIsTheOpenLoopTrial) {
  const std::string open = run_straight_gait("paper-19-sym.toml", "", 5.0);
  restart_server();
  const std::string zero = run_straight_gait(
      "paper-19-sym-heading.toml", "K_heading_hip_roll = 0.0\nK_heading_rate_hip_roll = 0.0\nK_heading_lhyp = 0.0\nK_heading_rhyp = 0.0\n"
      "P_heading_average = 1.0\n",
      5.0, {}, 5.0);
  EXPECT_EQ(open, zero);
}

TEST_F(AgentEndToEnd, ACommandedYawRateTurnsTheWalkTheCommandedWay) {
  // Over 10 s commanding 5 deg/s either way (without: -0.3 deg/s over 20 s).
  for (const double rate_deg_s : {5.0, -5.0}) {
    const toml::table f = toml::parse(run_straight_gait("paper-19-sym-heading.toml", kHipRollSteering, 10.0, {}, rate_deg_s));
    EXPECT_EQ(f["fell"].value<bool>(), false) << rate_deg_s;
    EXPECT_GT(*f["turn_rate_deg_s"].value<double>() * rate_deg_s, 0.6 * rate_deg_s * rate_deg_s) << rate_deg_s;
    EXPECT_GT(*f["forward_speed_m_s"].value<double>(), 0.5) << rate_deg_s;
    restart_server();
  }
}

TEST_F(AgentEndToEnd, FromAPerturbedStartTheHeadingFeedbackEndsStraighter) {
  // From 0.1 m and 5 deg off its start the open-loop walk turns by about 50 deg in 20 s.
  const std::array<double, 3> moved = {0.1, 0.1, 5.0};
  const toml::table open = toml::parse(run_straight_gait("paper-19-sym.toml", "", 20.0, moved));
  restart_server();
  const toml::table closed = toml::parse(run_straight_gait("paper-19-sym-heading.toml", kHipRollSteering, 20.0, moved));
  const double open_deg = *open["heading_drift_deg"].value<double>();
  const double closed_deg = *closed["heading_drift_deg"].value<double>();
  std::cout << "final heading drift from (0.1 m, 0.1 m, 5 deg) off: open loop " << open_deg << " deg, with heading control "
            << closed_deg << " deg\n";
  EXPECT_GT(std::abs(open_deg), 30.0);
  EXPECT_LT(std::abs(closed_deg), 15.0);
  EXPECT_LT(std::abs(*closed["heading_drift_max_deg"].value<double>()), std::abs(*open["heading_drift_max_deg"].value<double>()));
  EXPECT_EQ(closed["fell"].value<bool>(), false);
  EXPECT_GT(*closed["forward_speed_m_s"].value<double>(), 0.7);
}

TEST_F(AgentEndToEnd, TheShippedCurvesTurnTheirWayAfterStandingStillForTheirSettleTime) {
  for (const auto& [name, sign] : {std::pair{"curve-left.toml", 1.0}, std::pair{"curve-right.toml", -1.0}}) {
    ASSERT_EQ(run_agent(kGaits / name, {"--trial", "10"}), 0) << slurp(dir_ / "agent.err");
    const toml::table f = fitness();
    EXPECT_EQ(f["fell"].value<bool>(), false) << name;
    EXPECT_GT(sign * *f["turn_rate_deg_s"].value<double>(), 4.0) << name;  // commanding 5 deg/s: 4.7 and 5.6
    EXPECT_NEAR(*f["sim_time_s"].value<double>(), 12.0, 0.03) << name;     // 1 s settle + 1 s ramp + 10 s gait
    // 50 percepts standing still after the placement, then the ramp.
    std::ifstream trace(dir_ / "trace.csv");
    int settle_rows = 0;
    for (std::string row; std::getline(trace, row);) settle_rows += row.find(",settle,") != std::string::npos ? 1 : 0;
    EXPECT_EQ(settle_rows, 50) << name;
    restart_server();
  }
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
