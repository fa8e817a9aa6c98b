// What the page draws over a replayed trial: the agent's trace (centre-of-mass path, foot
// placements, and the ZMP and CoP once the trace has them), the fitness file's terms, and the
// generations of a GA run folder. Read once at start (or when a tab opens a generation), sent to
// every tab as one "overlay" message; the page aligns a trace row with the scene on gt_time_s.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::view {

// One trace row that has ground truth. Values a trace does not have (a column missing, a cell
// empty) are NaN.
struct TraceSample {
  double time_s = 0;  // gt_time_s: the game time of the monitor frame the row's truth is from
  std::array<double, 3> com_m{};
  std::array<double, 3> lfoot_m{};
  std::array<double, 3> rfoot_m{};
  double heading_deg = 0;
  std::array<double, 2> cop_m{};
  std::array<double, 2> zmp_m{};
  double support_margin_m = 0;
  double lfoot_yaw_deg = 0;
  double rfoot_yaw_deg = 0;
  double lfoot_force_n = 0;
  double rfoot_force_n = 0;
};

struct TrialTrace {
  std::string path;
  bool has_cop = false;     // cop_x_m, cop_y_m
  bool has_zmp = false;     // zmp_x_m, zmp_y_m
  bool has_support_margin = false;
  bool has_foot_yaw = false;    // lfoot_yaw_deg, rfoot_yaw_deg
  bool has_foot_force = false;  // lfoot_force_n, rfoot_force_n
  std::vector<TraceSample> samples;  // in file order; rows without ground truth left out
};

// Reads an agent trace (--trace-out). It needs gt_time_s, torso_heading_deg and the com_, lfoot_
// and rfoot_ x/y/z columns; the others are optional. Rows before the first of phase "ramp" or
// "gait" are left out (the robot is not at its start yet). An error names the file, line and
// column.
Expected<TrialTrace> read_trial_trace(const std::filesystem::path& path);

// A foot on the ground: a run of rows in contact (force above kContactForceN where the trace
// has forces, else within kContactHeightM of that foot's lowest height in the trace), at the
// run's mean place and yaw (the foot's, else the torso's heading).
struct FootPlacement {
  bool left = true;
  double start_s = 0;
  double end_s = 0;
  double x_m = 0;
  double y_m = 0;
  double yaw_deg = 0;
};
inline constexpr double kContactForceN = 5.0;
inline constexpr double kContactHeightM = 0.01;
std::vector<FootPlacement> foot_placements(const TrialTrace& trace);

// A fitness file's keys in file order (numbers, and booleans as 0 or 1); a file of one bare
// number, as the paper's, is the term "fitness". An error names the file and line.
struct FitnessTerm {
  std::string name;
  double value = 0;
  bool boolean = false;
};
Expected<std::vector<FitnessTerm>> read_fitness_terms(const std::filesystem::path& path);

// A gaitforge-evolve run folder: its gen-NNN folders and which kept their best trial
// (best.monitor.log, with best.trace.csv and best.fitness.toml beside it).
struct RunGeneration {
  std::size_t generation = 0;
  std::optional<double> best_fitness;  // generations.csv's best
  bool kept_log = false;
};
struct RunListing {
  std::filesystem::path dir;
  std::vector<RunGeneration> generations;  // by number
};
Expected<RunListing> list_run(const std::filesystem::path& dir);
std::filesystem::path generation_dir(const std::filesystem::path& run_dir, std::size_t generation);
inline constexpr const char* kBestLogName = "best.monitor.log";
inline constexpr const char* kBestTraceName = "best.trace.csv";
inline constexpr const char* kBestFitnessName = "best.fitness.toml";

}  // namespace gaitforge::view
