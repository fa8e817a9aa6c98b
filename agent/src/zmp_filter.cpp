#include "gaitforge/agent/zmp_filter.hpp"

#include <algorithm>

namespace gaitforge::agent {

Eigen::Vector2d cart_table_zmp(const Eigen::Vector3d& com_m, const Eigen::Vector2d& com_acceleration_m_s2) {
  return com_m.head<2>() - (com_m.z() / kGravityM_s2) * com_acceleration_m_s2;
}

Eigen::Vector2d central_second_difference(double t_before, const Eigen::Vector2d& before, double t0,
                                          const Eigen::Vector2d& at, double t_after, const Eigen::Vector2d& after) {
  const Eigen::Vector2d slope_after = (after - at) / (t_after - t0);
  const Eigen::Vector2d slope_before = (at - before) / (t0 - t_before);
  return 2.0 * (slope_after - slope_before) / (t_after - t_before);
}

ZmpFilter::ZmpFilter(int half_window_samples) : half_window_(std::max(1, half_window_samples)) {}

std::optional<ZmpSample> ZmpFilter::add(std::uint64_t frame, double time_s, const Eigen::Vector3d& com_m) {
  if (!samples_.empty() && time_s == samples_.back().time_s) {
    samples_.back() = {frame, time_s, com_m};
    return std::nullopt;
  }
  if (!samples_.empty() && time_s < samples_.back().time_s) samples_.clear();
  samples_.push_back({frame, time_s, com_m});
  const std::size_t window = 2 * static_cast<std::size_t>(half_window_) + 1;
  if (samples_.size() > window) samples_.pop_front();
  if (samples_.size() < window) return std::nullopt;
  const Sample& before = samples_.front();
  const Sample& centre = samples_[half_window_];
  const Sample& after = samples_.back();
  ZmpSample out;
  out.frame = centre.frame;
  out.time_s = centre.time_s;
  out.com_acceleration_m_s2 = central_second_difference(before.time_s, before.com_m.head<2>(), centre.time_s,
                                                        centre.com_m.head<2>(), after.time_s, after.com_m.head<2>());
  out.zmp_m = cart_table_zmp(centre.com_m, out.com_acceleration_m_s2);
  return out;
}

bool ZmpFilter::awaits(std::uint64_t frame) const {
  // Samples past the centre of a full window, or from the centre on in one still filling.
  const std::size_t window = 2 * static_cast<std::size_t>(half_window_) + 1;
  const std::size_t first_open = samples_.size() == window ? half_window_ + 1 : half_window_;
  for (std::size_t i = first_open; i < samples_.size(); ++i) {
    if (samples_[i].frame == frame) return true;
  }
  return false;
}

}  // namespace gaitforge::agent
