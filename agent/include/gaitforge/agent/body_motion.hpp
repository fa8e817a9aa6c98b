// What the player's body does: one gait at a time, or standing in the zero pose, entered by a
// smooth ramp from the pose measured when it starts (motion_plan.hpp), with the gait's gyro
// feedback and heading control once the ramp is over. A gait stops by fading: its clock runs on while its
// amplitudes shrink to zero, and the body then stands in the gait's offsets (a walk stopped by
// ramping straight to a pose falls).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/heading_control.hpp"
#include "gaitforge/agent/joint_angles.hpp"
#include "gaitforge/agent/motion_plan.hpp"

namespace gaitforge::agent {

class BodyMotion {
 public:
  // `gait` (nullptr: stand) must outlive the motion.
  void start(const GaitFile* gait, double now_s, double ramp_s, const JointAngles& measured_deg);

  // The running gait's amplitudes to 0 (a cosine) over `fade_s` from `now_s`, then its offsets
  // held; standing already, nothing changes.
  void fade_out(double now_s, double fade_s);

  // One percept: the gyro's yaw rate over the `dt_s` since the last, into the gait's heading
  // estimate (integrated from start(), ramp included).
  void update(double yaw_rate_deg_s, double dt_s);
  // The running gait's heading control ([heading_control]; no terms: no steering), reset by
  // start(): a behaviour commands the heading it should walk.
  HeadingControl& heading() { return heading_; }
  const HeadingControl& heading() const { return heading_; }

  bool started() const { return plan_.has_value(); }
  bool fading() const { return fade_from_s_.has_value(); }
  const GaitFile* gait() const { return gait_; }  // nullptr while standing

  // The targets one and two cycles after `now_s` (the joint controller's k+1 and k+2).
  void targets_deg(double now_s, double cycle_s, const Eigen::Vector3d& gyro_deg_s, JointAngles& next_deg,
                   JointAngles& after_deg) const;

 private:
  const GaitFile* gait_ = nullptr;
  std::optional<MotionPlan> plan_;
  double started_at_s_ = 0.0;
  HeadingControl heading_;
  std::optional<double> fade_from_s_;  // motion time the fade began
  double fade_s_ = 0.0;
};

}  // namespace gaitforge::agent
