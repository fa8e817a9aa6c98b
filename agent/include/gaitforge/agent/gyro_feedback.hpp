// Closed-loop terms of a gait (a family's [[gyro_feedback]]): the gyro's pitch or roll rate
// times a gain added to a joint's target during the gait. Only the standard GYR percept, so a
// gait with feedback runs the same on any rcssserver3d.
#pragma once

#include <span>

#include <Eigen/Core>

#include "gaitforge/agent/joint_angles.hpp"

namespace gaitforge::agent {

// The gyro's rate about the torso's right axis (GYR x: pitch, positive leaning back) or its
// forward axis (GYR y: roll, positive when the right side goes up).
enum class GyroAxis { pitch, roll };

struct GyroFeedback {
  nao::JointId joint{};
  GyroAxis axis = GyroAxis::pitch;
  double gain_deg_per_deg_s = 0.0;  // never 0: a zero gain is no term (the open-loop gait exactly)
};

// targets_deg[joint] += gain * rate for every term.
void add_gyro_feedback(std::span<const GyroFeedback> terms, const Eigen::Vector3d& gyro_deg_s, JointAngles& targets_deg);

}  // namespace gaitforge::agent
