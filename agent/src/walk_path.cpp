#include "gaitforge/agent/walk_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitforge::agent {

WalkPath::WalkPath(const Eigen::Vector3d& start_m, double start_heading_deg)
    : start_m_(start_m.x(), start_m.y()),
      direction_(std::cos(start_heading_deg * std::numbers::pi / 180.0), std::sin(start_heading_deg * std::numbers::pi / 180.0)),
      last_heading_deg_(start_heading_deg) {}

void WalkPath::add(const Eigen::Vector3d& torso_m, double heading_deg) {
  // Headings come as (-180, 180]; between two samples the torso turns far less than half a turn.
  drift_deg_ += std::remainder(heading_deg - last_heading_deg_, 360.0);
  last_heading_deg_ = heading_deg;
  drift_max_deg_ = std::max(drift_max_deg_, std::abs(drift_deg_));
  const Eigen::Vector2d moved = Eigen::Vector2d(torso_m.x(), torso_m.y()) - start_m_;
  forward_m_ = moved.dot(direction_);
  displacement_max_m_ = std::max(displacement_max_m_, moved.norm());
  lateral_max_m_ = std::max(lateral_max_m_, std::abs(direction_.x() * moved.y() - direction_.y() * moved.x()));
}

}  // namespace gaitforge::agent
