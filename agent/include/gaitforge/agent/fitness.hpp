// The trial's fitness: the paper's (Eq. 8, 9) dBall + theta, plus a penalty when the trial ends
// in a fall, plus the optional terms of the params file's [fitness] table.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "gaitforge/agent/keyframe_motion.hpp"
#include "gaitforge/agent/posture.hpp"
#include "gaitforge/error/expected.hpp"

namespace gaitforge::agent {

// Eq. 9 over the gait cycles: theta = sqrt(sum (x_i - mean x)^2 + ... y ... + ... z ...) / N, with
// the gyro readings in rad/s. Accumulated with Welford's update, so it is exact for long runs.
class OscillationMeter {
 public:
  void add_deg_s(const Eigen::Vector3d& gyro_deg_s);
  std::size_t cycles() const { return count_; }
  double theta_rad_s() const;  // 0 before the first reading

 private:
  std::size_t count_ = 0;
  Eigen::Vector3d mean_rad_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d squared_deviation_sum_ = Eigen::Vector3d::Zero();
};

// A fall: the torso's up axis more than 60 deg from vertical, or the torso centre below 0.2 m.
inline constexpr double kFallTiltDeg = 60.0;
inline constexpr double kFallHeightM = 0.2;
bool has_fallen(const Eigen::Vector3d& torso_up_axis, double torso_height_m);
// The tilt part alone, for when the torso height is unknown (no ground truth).
bool is_tilted_over(const Eigen::Vector3d& torso_up_axis);

// What a trial scores (the params file's [fitness] kind): walking (the paper's, with optional
// straightness terms), turning on the spot toward a commanded side, or getting up from lying.
enum class FitnessKind { walk, turn, getup };
std::optional<FitnessKind> fitness_kind_by_name(std::string_view name);
std::string fitness_kind_names();  // "walk, ..." for error messages

// Which way a turn is commanded; left is counter-clockwise seen from above (heading increasing).
enum class TurnDirection { left, right };

// [fitness]: the kind and its weights. Kind walk: all weights 0 is the paper's fitness. Kind turn:
// the direction and the position drift's weight. Kind getup: the lay-down motion (lay_down, a
// motion file) and how much its targets are perturbed, drawn from the trial's seed.
struct FitnessSettings {
  FitnessKind kind = FitnessKind::walk;
  double heading_drift_weight_per_rad = 0.0;    // times the largest |heading drift| during the gait
  double lateral_deviation_weight_per_m = 0.0;  // times the largest distance from the start heading's line
  double support_margin_weight_per_m = 0.0;     // times how far the ZMP left the support polygon at worst
  TurnDirection turn_direction = TurnDirection::left;
  double position_drift_weight_per_m = 1.0;     // turn: times the largest distance from the gait's start
  std::optional<KeyframeMotion> lay_down{};     // getup: played before the get-up (required)
  double lay_down_perturb_deg = 0.0;            // getup: uniform +- on every lay-down target
};

// A get-up trial's result (getup_sequence.hpp; definitions in posture.hpp).
struct GetupOutcome {
  bool got_up = false;
  double getup_time_s = -1.0;       // get-up start -> upright, the start of the 2 s of standing still; -1: never
  double limit_s = 0.0;             // seconds the get-up had (the trial's length_s)
  LyingSide lying = LyingSide::not_lying;  // when the get-up began
  bool lay_still = false;           // false: the get-up began at the settle timeout
  double getup_started_s = -1.0;    // seconds after the placement
  double uprightness_max = 0.0;     // during the get-up
  double uprightness_end = 0.0;
};

struct TrialOutcome {
  double fitness = 0.0;
  double d_ball_m = 0.0;     // horizontal torso centre -> ball centre at the end or the fall
  double theta_rad_s = 0.0;  // Eq. 9 over the gait cycles
  bool fell = false;
  double fell_at_s = -1.0;   // seconds after the trial start (placement) of the fall; -1: no fall
  double distance_m = 0.0;   // horizontal torso displacement over the gait phase
  double speed_m_s = 0.0;    // distance_m / gait seconds
  double sim_time_s = 0.0;   // simulated seconds from placement to the end (ramp + gait)
  // Along and across the torso's heading at the gait's start (walk_path.hpp).
  double forward_m = 0.0;              // progress along the start heading
  double forward_speed_m_s = 0.0;      // forward_m / gait seconds
  double heading_drift_deg = 0.0;      // final heading - start heading, unwrapped
  double heading_drift_max_deg = 0.0;  // the largest |heading - start heading| during the gait
  double lateral_deviation_m = 0.0;    // the largest distance from the start heading's line
  double position_drift_max_m = 0.0;   // the largest horizontal distance from the gait's start position
  double turn_rate_deg_s = 0.0;        // heading_drift_deg / gait seconds (positive: to the left)
  // The smallest signed distance of the ZMP to the support polygon over the gait (trial.hpp,
  // zmp_filter.hpp); negative when the ZMP left it. NaN when no gait row had both.
  double support_margin_min_m = std::numeric_limits<double>::quiet_NaN();
  std::optional<GetupOutcome> getup;  // kind getup only
};

double paper_fitness(double d_ball_m, double theta_rad_s, bool fell, double fall_penalty);
// The paper's fitness plus the weighted optional terms of `settings`.
double walk_fitness(const TrialOutcome& outcome, const FitnessSettings& settings, double fall_penalty);
// Lower is better: -(turn rate toward the commanded side, rad/s) + the position drift's weight x
// position_drift_max_m (+ fall_penalty if fell).
double turn_fitness(const TrialOutcome& outcome, const FitnessSettings& settings, double fall_penalty);
// Lower is better: getup_time_s when it got up; else limit_s + fall_penalty x (1 - the mean of
// uprightness_max and uprightness_end), so any success beats any failure and a failure that came
// further up beats one that did not.
double getup_fitness(const GetupOutcome& getup, double fall_penalty);
// The fitness of `settings.kind`.
double trial_fitness(const TrialOutcome& outcome, const FitnessSettings& settings, double fall_penalty);

// TOML, written to a temporary file beside `path` and renamed over it.
Status write_fitness_file(const std::filesystem::path& path, const TrialOutcome& outcome);

}  // namespace gaitforge::agent
