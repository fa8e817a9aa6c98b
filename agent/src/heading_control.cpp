#include "gaitforge/agent/heading_control.hpp"

#include <algorithm>
#include <utility>

namespace gaitforge::agent {

HeadingControl::HeadingControl(HeadingControlSettings settings) : settings_(std::move(settings)) {}

void HeadingControl::reset() {
  estimate_deg_ = 0.0;
  yaw_rate_deg_s_ = 0.0;
  clock_s_ = 0.0;
  window_.clear();
  window_sum_deg_ = 0.0;
  commanded_deg_ = 0.0;
  commanded_rate_deg_s_ = 0.0;
}

void HeadingControl::command_heading_deg(double heading_deg) {
  commanded_deg_ = heading_deg;
  limit_command();
}

void HeadingControl::command_yaw_rate_deg_s(double rate_deg_s) { commanded_rate_deg_s_ = rate_deg_s; }

void HeadingControl::update(double yaw_rate_deg_s, double dt_s) {
  estimate_deg_ += yaw_rate_deg_s * dt_s;
  yaw_rate_deg_s_ = yaw_rate_deg_s;
  clock_s_ += dt_s;
  if (settings_.average_window_s > 0.0) {
    window_.emplace_back(clock_s_, estimate_deg_);
    window_sum_deg_ += estimate_deg_;
    // Samples a window old or older leave; a small tolerance keeps exactly one period's cycles.
    while (window_.front().first <= clock_s_ - settings_.average_window_s + 1e-9) {
      window_sum_deg_ -= window_.front().second;
      window_.pop_front();
    }
  }
  commanded_deg_ += commanded_rate_deg_s_ * dt_s;
  limit_command();
}

double HeadingControl::averaged_estimate_deg() const {
  return window_.empty() ? estimate_deg_ : window_sum_deg_ / static_cast<double>(window_.size());
}

double HeadingControl::averaged_yaw_rate_deg_s() const {
  if (window_.size() < 2) return yaw_rate_deg_s_;
  return (window_.back().second - window_.front().second) / (window_.back().first - window_.front().first);
}

void HeadingControl::add_steering(JointAngles& targets_deg) const {
  const double error = error_deg();
  const double rate_error = commanded_rate_deg_s_ - averaged_yaw_rate_deg_s();
  for (const HeadingTerm& term : settings_.terms) {
    targets_deg[nao::index(term.joint)] += term.gain_deg_per_deg * error + term.rate_gain_deg_per_deg_s * rate_error +
                                          term.feedforward_deg_per_deg_s * commanded_rate_deg_s_;
  }
}

void HeadingControl::limit_command() {
  const double estimate = averaged_estimate_deg();
  commanded_deg_ = std::clamp(commanded_deg_, estimate - settings_.error_limit_deg, estimate + settings_.error_limit_deg);
}

}  // namespace gaitforge::agent
