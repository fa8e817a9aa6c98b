// The per-cycle trace (--trace-out, CSV): time, torso pose, centre of mass, feet, gyro, what the
// feet carry (yaw, force, centre of pressure), the ZMP and its support margin, and the commanded
// and measured angle of every joint. Read by tools/plot_trace.py (the paper's Fig. 4, 5; ZMP).
#pragma once

#include <filesystem>
#include <optional>
#include <fstream>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "gaitforge/agent/foot_support.hpp"
#include "gaitforge/agent/ground_truth.hpp"
#include "gaitforge/agent/joint_angles.hpp"
#include "gaitforge/error/expected.hpp"

namespace gaitforge::agent {

struct TraceRow {
  double sim_time_s = 0.0;    // the percept's (time (now ...))
  double trial_time_s = -1.0; // seconds since placement; -1 before the trial started
  std::string_view phase;     // setup, ramp, gait, done
  bool has_truth = false;  // a monitor frame arrived; then `truth` is the latest
  GroundTruth truth;
  Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero();
  std::optional<JointAngles> target_deg;  // none: no target this cycle (empty cells)
  JointAngles measured_deg{};
  JointVelocities velocity_rad_s{};
  FootSupport support;
  std::optional<Eigen::Vector2d> zmp_m;     // of the row's monitor frame (zmp_filter.hpp)
  std::optional<double> support_margin_m;   // the ZMP's signed distance to support.polygon_m
};

class TraceWriter {
 public:
  static Expected<TraceWriter> open(const std::filesystem::path& path, int robot_type);
  TraceWriter(TraceWriter&&) = default;
  TraceWriter& operator=(TraceWriter&&) = default;

  void write(const TraceRow& row);
  // Flushes; an error names the file.
  Status close();

 private:
  TraceWriter(std::filesystem::path path, std::ofstream out, int robot_type);

  std::filesystem::path path_;
  std::ofstream out_;
  int robot_type_;
  std::string line_;
};

}  // namespace gaitforge::agent
