// The player's head (neck yaw hj1, head pitch hj2): aimed at the ball while it is seen, else
// sweeping the neck's whole yaw range at a fixed pitch. With the camera's 120 deg field of view
// a sweep of -120..120 deg sees every direction. Targets move at most at a set speed.
#pragma once

#include <optional>

#include "gaitforge/agent/ball_sight.hpp"
#include "gaitforge/agent/player_file.hpp"

namespace gaitforge::agent {

class HeadAim {
 public:
  explicit HeadAim(HeadSettings settings) : settings_(settings) {}

  // Starts from the measured angles (the targets then move from there).
  void reset(double neck_yaw_deg, double head_pitch_deg);
  // One cycle of `dt_s`: toward the ball when given one, else one step of the sweep.
  void update(const std::optional<BallEstimate>& ball, double dt_s);

  double neck_yaw_deg() const { return yaw_deg_; }
  double head_pitch_deg() const { return pitch_deg_; }

 private:
  HeadSettings settings_;
  double yaw_deg_ = 0.0;
  double pitch_deg_ = 0.0;
  double sweep_direction_ = 1.0;  // +1 toward the left stop, -1 toward the right one
};

}  // namespace gaitforge::agent
