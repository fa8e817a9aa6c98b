// Closed-loop heading control of a walk (a family's [heading_control]): the gyro's yaw rate (GYR z,
// counter-clockwise positive) integrated into a heading estimate since the gait began, a
// commanded heading that a behaviour sets each cycle (or a commanded yaw rate that turns it), and
// the steering their difference asks for, added to joint targets. Only the standard GYR percept,
// so it runs the same on any rcssserver3d.
#pragma once

#include <deque>
#include <vector>

#include "gaitforge/agent/joint_angles.hpp"

namespace gaitforge::agent {

// One steered joint: target += gain * heading error + rate gain * yaw rate error + feedforward *
// commanded yaw rate.
struct HeadingTerm {
  nao::JointId joint{};
  double gain_deg_per_deg = 0.0;           // times the heading error (commanded - estimate)
  double rate_gain_deg_per_deg_s = 0.0;    // times the yaw rate error (commanded - estimated rate): damping
  double feedforward_deg_per_deg_s = 0.0;  // times the commanded yaw rate
};

struct HeadingControlSettings {
  std::vector<HeadingTerm> terms;  // none: no steering, the open-loop gait exactly
  // The commanded heading is kept within this of the (averaged) estimate (no wind-up), so the
  // error, and with it the steering, is bounded.
  double error_limit_deg = 30.0;
  // The error is taken from the estimate's mean over this many seconds (a gait period removes the
  // torso's yaw swing within each stride); 0: the latest estimate.
  double average_window_s = 0.0;
};

class HeadingControl {
 public:
  HeadingControl() = default;
  explicit HeadingControl(HeadingControlSettings settings);

  // At the gait's start: the estimate, the commanded heading and yaw rate 0.
  void reset();
  // The behaviour's commands, in degrees relative to the heading at reset(), counter-clockwise
  // positive. A commanded yaw rate turns the commanded heading by rate * dt at each update(); a
  // straight walk is rate 0 and the heading it has.
  void command_heading_deg(double heading_deg);
  void command_yaw_rate_deg_s(double rate_deg_s);
  // One percept: the yaw rate (GYR z, deg/s) over the `dt_s` since the last one.
  void update(double yaw_rate_deg_s, double dt_s);
  // Adds every term's steering to `targets_deg`.
  void add_steering(JointAngles& targets_deg) const;

  bool steers() const { return !settings_.terms.empty(); }
  double heading_estimate_deg() const { return estimate_deg_; }
  double commanded_heading_deg() const { return commanded_deg_; }
  double commanded_yaw_rate_deg_s() const { return commanded_rate_deg_s_; }
  // The mean of the estimate over the averaging window (the latest estimate without one).
  double averaged_estimate_deg() const;
  double error_deg() const { return commanded_deg_ - averaged_estimate_deg(); }
  // The yaw rate over the averaging window (the latest rate without one).
  double averaged_yaw_rate_deg_s() const;
  const HeadingControlSettings& settings() const { return settings_; }

 private:
  void limit_command();

  HeadingControlSettings settings_;
  double estimate_deg_ = 0.0;
  double yaw_rate_deg_s_ = 0.0;  // the latest
  double clock_s_ = 0.0;                          // time since reset()
  std::deque<std::pair<double, double>> window_;  // (clock s, estimate deg) within the averaging window, oldest first
  double window_sum_deg_ = 0.0;
  double commanded_deg_ = 0.0;
  double commanded_rate_deg_s_ = 0.0;
};

}  // namespace gaitforge::agent
