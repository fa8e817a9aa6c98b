// Target joint angles over a trial: a smooth ramp from the start pose into the gait's t = 0
// pose, then the gait itself. Joints the gait does not drive are held at 0 deg (the zero pose).
#pragma once

#include "gaitforge/agent/fourier_gait.hpp"
#include "gaitforge/agent/joint_angles.hpp"

namespace gaitforge::agent {

class MotionPlan {
 public:
  MotionPlan(FourierGait gait, double ramp_s, const JointAngles& start_deg);

  // Target of `joint` at `time_s` seconds after the ramp began; the gait's own clock is
  // time_s - ramp_s. Before 0 the start pose, so a plan can be asked about the past.
  double target_deg(nao::JointId joint, double time_s) const;
  void targets_deg(double time_s, JointAngles& out) const;

  double ramp_s() const { return ramp_s_; }
  const FourierGait& gait() const { return gait_; }

 private:
  double gait_deg(nao::JointId joint, double gait_time_s) const;

  FourierGait gait_;
  double ramp_s_;
  JointAngles start_deg_;
  std::array<const JointOscillator*, nao::kJointCount> oscillator_of_{};
};

}  // namespace gaitforge::agent
