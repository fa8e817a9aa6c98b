// Where the ball is relative to the robot's body, from vision: the See's ball entry (polar,
// camera frame) turned into the torso's frame through the neck yaw and head pitch measured in
// the same percept, or the optional ground-truth senses mypos/myorien/ballpos when the server
// sends all three. Between sightings the gyro's yaw rate turns the estimate with the body.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::agent {

// A See reading (camera frame, polar) in the torso's frame through the neck yaw and head pitch
// of the same percept: x right, y forward, z up, metres from the camera.
Eigen::Vector3d camera_to_torso_m(const protocol::Polar& pol, double neck_yaw_deg, double head_pitch_deg);

// The ball in the torso's horizontal frame (the torso taken as upright).
struct BallEstimate {
  double distance_m = 0.0;    // horizontal, camera (above the torso centre) to ball centre
  double bearing_deg = 0.0;   // from the torso's forward axis, positive to the left
  double elevation_deg = 0.0; // below the camera's horizontal plane is negative
  double seen_at_s = 0.0;     // server time of the sighting this estimate comes from
};

class BallSight {
 public:
  // A vision percept at server time `now_s`, with the neck angles (hj1, hj2) of the same percept.
  void see(const protocol::Vision& vision, double neck_yaw_deg, double head_pitch_deg, double now_s);
  // The body turned at `yaw_rate_deg_s` (GYR z, positive counter-clockwise) for `dt_s`.
  void turn(double yaw_rate_deg_s, double dt_s);

  // Drops the estimate (the robot was moved, e.g. by a trainer before play).
  void forget() { latest_.reset(); }

  const std::optional<BallEstimate>& latest() const { return latest_; }
  // Seen no longer than `age_s` before `now_s`.
  bool seen_within(double now_s, double age_s) const;

 private:
  std::optional<BallEstimate> latest_;
};

}  // namespace gaitforge::agent
