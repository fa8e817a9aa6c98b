#include "gaitforge/agent/body_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaitforge/agent/gyro_feedback.hpp"

namespace gaitforge::agent {

void BodyMotion::start(const GaitFile* gait, double now_s, double ramp_s, const JointAngles& measured_deg) {
  gait_ = gait;
  plan_.emplace(gait != nullptr ? gait->gait : FourierGait{1.0, {}}, ramp_s, measured_deg);
  started_at_s_ = now_s;
  fade_from_s_.reset();
  heading_ = HeadingControl(gait != nullptr ? gait->heading : HeadingControlSettings{});
  heading_.reset();
}

void BodyMotion::update(double yaw_rate_deg_s, double dt_s) { heading_.update(yaw_rate_deg_s, dt_s); }

void BodyMotion::fade_out(double now_s, double fade_s) {
  if (gait_ == nullptr || fade_from_s_) return;
  fade_from_s_ = now_s - started_at_s_;
  fade_s_ = fade_s;
}

void BodyMotion::targets_deg(double now_s, double cycle_s, const Eigen::Vector3d& gyro_deg_s, JointAngles& next_deg,
                             JointAngles& after_deg) const {
  const double t = now_s - started_at_s_;
  plan_->targets_deg(t + cycle_s, next_deg);
  plan_->targets_deg(t + 2 * cycle_s, after_deg);
  if (gait_ != nullptr && t >= plan_->ramp_s()) {
    add_gyro_feedback(gait_->feedback, gyro_deg_s, next_deg);
    add_gyro_feedback(gait_->feedback, gyro_deg_s, after_deg);
    heading_.add_steering(next_deg);
    heading_.add_steering(after_deg);
  }
  if (!fade_from_s_) return;
  auto fade = [&](double time_s, JointAngles& targets) {
    const double done = std::clamp((time_s - *fade_from_s_) / fade_s_, 0.0, 1.0);
    const double scale = (1.0 + std::cos(std::numbers::pi * done)) / 2.0;
    for (int i = 0; i < nao::kJointCount; ++i) {
      const JointOscillator* oscillator = find_oscillator(gait_->gait, static_cast<nao::JointId>(i));
      const double offset_deg = oscillator != nullptr ? oscillator->offset_deg : 0.0;
      targets[i] = offset_deg + scale * (targets[i] - offset_deg);
    }
  };
  fade(t + cycle_s, next_deg);
  fade(t + 2 * cycle_s, after_deg);
}

}  // namespace gaitforge::agent
