// Target angles -> hinge motor velocities. A command sent in reply to percept k first moves
// the joint between percepts k+1 and k+2, so the law predicts the angle at k+1 from the
// velocity already on its way and aims at the target of k+2 (agent/README.md states the law).
#pragma once

#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/joint_angles.hpp"

namespace gaitforge::agent {

inline constexpr double kCycleS = 0.02;  // rcssserver3d's physics step, one percept per step

class JointController {
 public:
  JointController(int robot_type, ControlSettings settings, double cycle_s = kCycleS);

  // The target kept inside the joint's stops by the configured margin.
  double limited_target_deg(nao::JointId joint, double target_deg) const;

  // measured_deg: the angles of percept k; target_next_deg / target_after_deg: the targets at
  // k+1 and k+2. Fills the velocity to send now for every joint of the robot type.
  void command(const JointAngles& measured_deg, const JointAngles& target_next_deg,
               const JointAngles& target_after_deg, JointVelocities& out_rad_s);

  // Velocities already sent (the law's memory); a hold command of zeros resets it.
  void set_sent(const JointVelocities& sent_rad_s) { sent_rad_s_ = sent_rad_s; }

 private:
  int robot_type_;
  ControlSettings settings_;
  double cycle_s_;
  JointVelocities sent_rad_s_{};
};

}  // namespace gaitforge::agent
