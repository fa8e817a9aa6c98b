#include "gaitforge/agent/motion_player.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitforge::agent {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The cosine ease's peak speed is pi/2 times the mean speed of the segment.
constexpr double kEasePeakPerMean = std::numbers::pi / 2.0;

double ease(double u) { return 0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(u, 0.0, 1.0)); }

}  // namespace

void MotionPlayer::start(const KeyframeMotion& motion, double now_s, const JointAngles& measured_deg) {
  started_ = true;
  start_s_ = now_s;
  last_step_s_ = now_s;
  start_deg_ = measured_deg;
  segments_.clear();
  JointAngles pose = measured_deg;
  double begins_s = 0.0;
  for (const Keyframe& keyframe : motion.keyframes) {
    Segment segment{begins_s, keyframe.duration_s, pose, pose};
    for (const KeyframeTarget& target : keyframe.targets) {
      const int i = nao::index(target.joint);
      segment.to_deg[i] = target.angle_deg;
      const double max_deg_s = nao::max_speed_rad_s(target.joint, robot_type_) * kDegPerRad;
      const double needed_s = kEasePeakPerMean * std::abs(target.angle_deg - pose[i]) / max_deg_s;
      segment.duration_s = std::max(segment.duration_s, needed_s);
    }
    pose = segment.to_deg;
    begins_s += segment.duration_s;
    segments_.push_back(segment);
  }
  duration_s_ = begins_s;
  targets_deg(now_s, current_);
}

void MotionPlayer::targets_deg(double time_s, JointAngles& out) const {
  if (segments_.empty()) {
    out = start_deg_;
    return;
  }
  const double t = time_s - start_s_;
  // The segment under way: the last one that has begun (the first before the start).
  auto under_way = std::upper_bound(segments_.begin(), segments_.end(), t,
                                    [](double time, const Segment& segment) { return time < segment.begins_s; });
  const Segment& segment = under_way == segments_.begin() ? segments_.front() : *std::prev(under_way);
  const double s = segment.duration_s > 0.0 ? ease((t - segment.begins_s) / segment.duration_s) : 1.0;
  for (int i = 0; i < nao::kJointCount; ++i) out[i] = segment.from_deg[i] + s * (segment.to_deg[i] - segment.from_deg[i]);
}

const JointAngles& MotionPlayer::step(double now_s) {
  last_step_s_ = now_s;
  targets_deg(now_s, current_);
  return current_;
}

}  // namespace gaitforge::agent
