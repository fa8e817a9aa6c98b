#include "gaitforge/agent/motion_plan.hpp"

#include <cmath>
#include <numbers>

namespace gaitforge::agent {
namespace {

// 0 -> 1 with zero slope at both ends, so the ramp starts without a jerk.
double smooth_blend(double fraction) {
  return 0.5 - 0.5 * std::cos(std::numbers::pi * fraction);
}

}  // namespace

MotionPlan::MotionPlan(FourierGait gait, double ramp_s, const JointAngles& start_deg)
    : gait_(std::move(gait)), ramp_s_(ramp_s), start_deg_(start_deg) {
  for (const JointOscillator& oscillator : gait_.joints) oscillator_of_[nao::index(oscillator.joint)] = &oscillator;
}

double MotionPlan::gait_deg(nao::JointId joint, double gait_time_s) const {
  const JointOscillator* oscillator = oscillator_of_[nao::index(joint)];
  return oscillator == nullptr ? 0.0 : angle_deg(*oscillator, gait_.period_s, gait_time_s);
}

double MotionPlan::target_deg(nao::JointId joint, double time_s) const {
  const double start = start_deg_[nao::index(joint)];
  if (time_s <= 0.0) return ramp_s_ > 0.0 ? start : gait_deg(joint, 0.0);
  if (time_s >= ramp_s_) return gait_deg(joint, time_s - ramp_s_);
  const double blend = smooth_blend(time_s / ramp_s_);
  return start + (gait_deg(joint, 0.0) - start) * blend;
}

void MotionPlan::targets_deg(double time_s, JointAngles& out) const {
  for (int i = 0; i < nao::kJointCount; ++i) out[i] = target_deg(static_cast<nao::JointId>(i), time_s);
}

}  // namespace gaitforge::agent
