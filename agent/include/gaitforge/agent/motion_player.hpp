// Plays a KeyframeMotion from the pose the robot is in: each joint moves from its previous
// target to the keyframe's on a cosine ease (zero speed at every keyframe). A segment that would
// ask a joint for more than its datasheet speed (nao::max_speed_rad_s) is stretched until its
// peak speed is exactly that, so the targets are always ones the motors can follow. The targets
// are a pure function of the time since start(), so a caller may look ahead (the joint
// controller wants the targets of the next two cycles).
#pragma once

#include <vector>

#include "gaitforge/agent/joint_angles.hpp"
#include "gaitforge/agent/keyframe_motion.hpp"

namespace gaitforge::agent {

class MotionPlayer {
 public:
  explicit MotionPlayer(int robot_type = 0) : robot_type_(robot_type) {}

  // Begins `motion` at `now_s` (percept time) from `measured_deg`, the angles of that percept.
  void start(const KeyframeMotion& motion, double now_s, const JointAngles& measured_deg);
  // The targets at `now_s`; remembers the time for finished().
  const JointAngles& step(double now_s);
  // The targets at any `time_s` (before the start: the start pose; after the end: the last keyframe).
  void targets_deg(double time_s, JointAngles& out) const;
  // The last step() reached the end of the last keyframe. False before any start().
  bool finished() const { return started_ && last_step_s_ + 1e-9 >= start_s_ + duration_s_; }
  bool started() const { return started_; }
  // The motion's length after stretching for speed.
  double duration_s() const { return duration_s_; }

 private:
  struct Segment {
    double begins_s = 0.0;  // after start()
    double duration_s = 0.0;
    JointAngles from_deg{};
    JointAngles to_deg{};
  };

  int robot_type_;
  bool started_ = false;
  double start_s_ = 0.0;
  double last_step_s_ = 0.0;
  double duration_s_ = 0.0;
  JointAngles start_deg_{};
  std::vector<Segment> segments_;
  JointAngles current_{};
};

}  // namespace gaitforge::agent
