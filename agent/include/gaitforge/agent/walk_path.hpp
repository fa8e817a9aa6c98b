// How straight a walk went: progress along, and distance from, the line the torso faced at the
// gait's start, how far it got from the start at all (a turn on the spot should not get far),
// and the heading's drift from its start value (unwrapped, so a full turn is 360).
#pragma once

#include <Eigen/Core>

namespace gaitforge::agent {

class WalkPath {
 public:
  // The torso's horizontal position and heading (ground_truth.hpp heading_deg) at the gait's start.
  WalkPath(const Eigen::Vector3d& start_m, double start_heading_deg);

  void add(const Eigen::Vector3d& torso_m, double heading_deg);

  double forward_m() const { return forward_m_; }                      // at the last sample
  double heading_drift_deg() const { return drift_deg_; }              // at the last sample
  double heading_drift_max_deg() const { return drift_max_deg_; }      // largest |drift|
  double lateral_deviation_m() const { return lateral_max_m_; }        // largest |distance|
  double displacement_max_m() const { return displacement_max_m_; }    // largest distance from the start

 private:
  Eigen::Vector2d start_m_;
  Eigen::Vector2d direction_;
  double last_heading_deg_;
  double drift_deg_ = 0.0;
  double drift_max_deg_ = 0.0;
  double forward_m_ = 0.0;
  double lateral_max_m_ = 0.0;
  double displacement_max_m_ = 0.0;
};

}  // namespace gaitforge::agent
