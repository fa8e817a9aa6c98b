// The trial overlays' inputs: an agent trace (with and without the ZMP, CoP, foot yaw and force
// columns), the foot placements found in it, a fitness file's terms, a run folder's generations,
// and the overlay message the page reads; bad files are errors naming the line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "gaitforge/view/page_messages.hpp"
#include "gaitforge/view/trial_overlay.hpp"

namespace gaitforge::view {
namespace {

namespace fs = std::filesystem;

class ViewTrialOverlay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("gaitforge-view-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  fs::path dir_;
};

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The agent's columns (a few joints left out) and the fast-walk work's, in the writer's order.
const std::string kHeader =
    "sim_time_s,trial_time_s,phase,gt_time_s,torso_x_m,torso_y_m,torso_z_m,torso_roll_deg,torso_pitch_deg,"
    "torso_heading_deg,com_x_m,com_y_m,com_z_m,lfoot_x_m,lfoot_y_m,lfoot_z_m,rfoot_x_m,rfoot_y_m,rfoot_z_m,"
    "ball_x_m,ball_y_m,ball_z_m,gyro_x_deg_s,gyro_y_deg_s,gyro_z_deg_s,target_hj1_deg,measured_hj1_deg,"
    "velocity_he1_rad_s";
const std::string kFastWalkColumns =
    ",cop_x_m,cop_y_m,zmp_x_m,zmp_y_m,support_margin_m,lfoot_yaw_deg,rfoot_yaw_deg,lfoot_force_n,rfoot_force_n";

// One row at game time t: the CoM at x = -13 + t, the left foot at (-13, 0.05, lfoot_z), the
// right at (-12.9, -0.05, rfoot_z), heading 10 deg.
std::string base_row(const std::string& phase, double t, double lfoot_z, double rfoot_z) {
  return fmt::format("{0:.2f},{0:.2f},{1},{0},{2},0,0.35,0,0,10,{2},0.01,0.3,-13,0.05,{3},-12.9,-0.05,{4},2,0,0.04,0,0,0,1,1,0",
                     t, phase, -13 + t, lfoot_z, rfoot_z);
}

// With the fast-walk columns: the left foot down (30 N) until 0.08 s, the right from 0.06 s; the
// left foot's yaw 179 deg, then -179 (averaged on the circle); the ZMP and CoP beside
// the CoM, the support margin 3 cm.
std::string fast_walk_trace() {
  std::string text = kHeader + kFastWalkColumns + "\n";
  text += "0.00,-1.00,init,,,,,,,,,,,,,,,,,,,,0,0,0,,,,,,,,,,,,\n";
  text += "0.02,-1.00,place,0,5,9,0.3,0,0,0,5,9,0.3,5,9,0.02,5,9,0.02,2,0,0.04,0,0,0,,,,,,,,,,,,\n";
  for (int k = 0; k <= 9; ++k) {
    const double t = 0.02 * k;
    const bool left_down = t < 0.09, right_down = t > 0.05;
    text += base_row(k == 0 ? "ramp" : "gait", t, 0.02, 0.02) +
            fmt::format(",{0},0.02,{0},0.01,0.03,{1},3,{2},{3}\n", -13 + t, t < 0.05 ? 179 : -179, left_down ? 30 : 0,
                        right_down ? 30 : 0);
  }
  return text;
}

TEST_F(ViewTrialOverlay, ATraceWithTheFastWalkColumnsGivesZmpCopAndPlacementsByForce) {
  auto trace = read_trial_trace(write("trace.csv", fast_walk_trace()));
  ASSERT_TRUE(trace.ok()) << trace.error().message();
  EXPECT_TRUE(trace->has_cop && trace->has_zmp && trace->has_support_margin && trace->has_foot_yaw &&
              trace->has_foot_force);
  ASSERT_EQ(trace->samples.size(), 10u);  // the init and place rows are left out
  EXPECT_DOUBLE_EQ(trace->samples.front().com_m[0], -13.0);
  EXPECT_DOUBLE_EQ(trace->samples[3].time_s, 0.06);
  EXPECT_DOUBLE_EQ(trace->samples[3].zmp_m[1], 0.01);
  EXPECT_DOUBLE_EQ(trace->samples[3].cop_m[1], 0.02);
  EXPECT_DOUBLE_EQ(trace->samples[3].support_margin_m, 0.03);

  const auto placements = foot_placements(*trace);
  ASSERT_EQ(placements.size(), 2u);
  EXPECT_TRUE(placements[0].left);
  EXPECT_DOUBLE_EQ(placements[0].start_s, 0.0);
  EXPECT_DOUBLE_EQ(placements[0].end_s, 0.08);
  EXPECT_NEAR(placements[0].yaw_deg, 179.8, 1e-4);  // three rows at 179, two at -179 (181); not 71.6
  EXPECT_DOUBLE_EQ(placements[0].x_m, -13.0);
  EXPECT_FALSE(placements[1].left);
  EXPECT_DOUBLE_EQ(placements[1].start_s, 0.06);
  EXPECT_DOUBLE_EQ(placements[1].end_s, 0.18);
  EXPECT_NEAR(placements[1].yaw_deg, 3.0, 1e-9);
  EXPECT_NEAR(placements[1].y_m, -0.05, 1e-12);

  Overlay overlay;
  overlay.trace = *trace;
  const std::string message = overlay_message(overlay);
  EXPECT_TRUE(has(message, "{\"type\":\"overlay\",\"trace\":{\"file\":")) << message;
  EXPECT_TRUE(has(message, "\"time\":[0,0.02,0.04,")) << message;
  EXPECT_TRUE(has(message, "\"com\":[-13,0.01,0.3,-12.98,0.01,0.3,")) << message;
  EXPECT_TRUE(has(message, "\"zmp\":[-13,0.01,-12.98,0.01,")) << message;
  EXPECT_TRUE(has(message, "\"cop\":[-13,0.02,")) << message;
  EXPECT_TRUE(has(message, "\"supportMargin\":[0.03,")) << message;
  EXPECT_TRUE(has(message, "\"placements\":[[1,0,0.08,-13,0.05,")) << message;
  EXPECT_TRUE(has(message, "\"fitness\":null,\"run\":null}")) << message;
}

TEST_F(ViewTrialOverlay, ATraceWithoutThemGivesPlacementsByFootHeightAndTheTorsoHeading) {
  std::string text = kHeader + "\n";
  for (int k = 0; k <= 9; ++k) {
    const double t = 0.02 * k;
    text += base_row("gait", t, t < 0.09 ? 0.02 : 0.06, t > 0.05 ? 0.021 : 0.05) + "\n";
  }
  auto trace = read_trial_trace(write("trace.csv", text));
  ASSERT_TRUE(trace.ok()) << trace.error().message();
  EXPECT_FALSE(trace->has_cop || trace->has_zmp || trace->has_support_margin || trace->has_foot_force);
  EXPECT_TRUE(std::isnan(trace->samples[0].zmp_m[0]));
  const auto placements = foot_placements(*trace);
  ASSERT_EQ(placements.size(), 2u);
  EXPECT_DOUBLE_EQ(placements[0].end_s, 0.08);
  EXPECT_DOUBLE_EQ(placements[1].start_s, 0.06);
  EXPECT_NEAR(placements[1].yaw_deg, 10.0, 1e-9);  // the torso's heading
  Overlay overlay;
  overlay.trace = *trace;
  const std::string message = overlay_message(overlay);
  EXPECT_TRUE(has(message, "\"cop\":null,\"zmp\":null,\"supportMargin\":null")) << message;
}

TEST_F(ViewTrialOverlay, ABadTraceIsAnErrorNamingTheLineAndColumn) {
  auto missing = read_trial_trace(write("a.csv", "sim_time_s,gt_time_s,com_x_m\n0,0,0\n"));
  ASSERT_FALSE(missing.ok());
  EXPECT_TRUE(has(std::string(missing.error().message()), "a.csv: line 1: no column torso_heading_deg"))
      << missing.error().message();

  const std::string good = kHeader + "\n" + base_row("gait", 0, 0.02, 0.02) + "\n" + base_row("gait", 0.02, 0.02, 0.02) + "\n";
  const std::string bad_number = good + "0.04,0.04,gait,0.04,-12.96,0,0.35,0,0,10,abc,0.01,0.3,-13,0.05,0.02,-12.9,-0.05,0.02,2,0,0.04,0,0,0,1,1,0\n";
  auto number = read_trial_trace(write("b.csv", bad_number));
  ASSERT_FALSE(number.ok());
  EXPECT_TRUE(has(std::string(number.error().message()), "b.csv: line 4: column com_x_m: 'abc' is not a number"))
      << number.error().message();

  const std::string cut = good + base_row("gait", 0.04, 0.02, 0.02).substr(0, 30);
  auto short_row = read_trial_trace(write("c.csv", cut));
  ASSERT_FALSE(short_row.ok());
  EXPECT_TRUE(has(std::string(short_row.error().message()), "c.csv: line 4: ")) << short_row.error().message();
  EXPECT_TRUE(has(std::string(short_row.error().message()), "cut last line")) << short_row.error().message();

  EXPECT_FALSE(read_trial_trace(dir_ / "none.csv").ok());
  EXPECT_FALSE(read_trial_trace(write("empty.csv", "")).ok());
}

TEST_F(ViewTrialOverlay, FitnessTermsKeepTheFilesOrder) {
  auto terms = read_fitness_terms(write("fitness.toml",
                                        "# comment\nfitness = 13.78\nd_ball_m = 12.8\nfell = false\nfell_at_s = -1\n"));
  ASSERT_TRUE(terms.ok()) << terms.error().message();
  ASSERT_EQ(terms->size(), 4u);
  EXPECT_EQ((*terms)[0].name, "fitness");
  EXPECT_DOUBLE_EQ((*terms)[0].value, 13.78);
  EXPECT_EQ((*terms)[1].name, "d_ball_m");
  EXPECT_EQ((*terms)[2].name, "fell");
  EXPECT_TRUE((*terms)[2].boolean);
  EXPECT_EQ((*terms)[3].value, -1);

  auto bare = read_fitness_terms(write("paper.txt", " 4.25\n"));
  ASSERT_TRUE(bare.ok());
  ASSERT_EQ(bare->size(), 1u);
  EXPECT_EQ((*bare)[0].name, "fitness");
  EXPECT_DOUBLE_EQ((*bare)[0].value, 4.25);

  auto broken = read_fitness_terms(write("broken.toml", "fitness = 1\nd_ball_m = = 2\n"));
  ASSERT_FALSE(broken.ok());
  EXPECT_TRUE(has(std::string(broken.error().message()), "broken.toml: line 2:")) << broken.error().message();
  auto text_value = read_fitness_terms(write("text.toml", "fitness = 1\nnote = \"x\"\n"));
  ASSERT_FALSE(text_value.ok());
  EXPECT_TRUE(has(std::string(text_value.error().message()), "line 2: note is not a number")) << text_value.error().message();

  Overlay overlay;
  overlay.fitness = *terms;
  overlay.fitness_path = "fitness.toml";
  EXPECT_TRUE(has(overlay_message(overlay),
                  "\"fitness\":{\"file\":\"fitness.toml\",\"terms\":[[\"fitness\",13.78,false],[\"d_ball_m\",12.8,false],"
                  "[\"fell\",0,true],[\"fell_at_s\",-1,false]]}"));
}

TEST_F(ViewTrialOverlay, ARunFolderListsItsGenerationsAndWhichKeptTheirBestTrial) {
  write("run/generations.csv", "generation,best,mean,worst,best_genome,evaluations,failures,wall_s\n"
                               "0,14.5,15,16,1 2,4,0,1.0\n1,13.25,14,15,1 2,4,0,1.0\n2,13");
  write("run/gen-000/ind-000/params.toml", "");
  write("run/gen-001/best.monitor.log", "");
  write("run/gen-002/ind-000/params.toml", "");
  write("run/gen-notanumber/x", "");
  write("run/gen-003", "a file, not a generation");
  auto run = list_run(dir_ / "run");
  ASSERT_TRUE(run.ok()) << run.error().message();
  ASSERT_EQ(run->generations.size(), 3u);
  EXPECT_EQ(run->generations[1].generation, 1u);
  EXPECT_TRUE(run->generations[1].kept_log);
  EXPECT_FALSE(run->generations[0].kept_log);
  EXPECT_EQ(run->generations[1].best_fitness, 13.25);
  EXPECT_FALSE(run->generations[2].best_fitness.has_value());  // its row was cut
  Overlay overlay;
  overlay.run = *run;
  overlay.open_generation = 1;
  EXPECT_TRUE(has(overlay_message(overlay), "\"open\":1,\"generations\":[[0,14.5,false],[1,13.25,true],[2,null,false]]}"));

  EXPECT_FALSE(list_run(dir_ / "missing").ok());
  write("empty/x", "");
  auto empty = list_run(dir_ / "empty");
  ASSERT_FALSE(empty.ok());
  EXPECT_TRUE(has(std::string(empty.error().message()), "not a gaitforge-evolve run"));
}

}  // namespace
}  // namespace gaitforge::view
