// A get-up trial's course after the placement ([fitness] kind = "getup", agent/README.md
// "Getting up"): play the lay-down motion, wait until the robot lies still, play the get-up
// motion from there, and time it until the robot is upright and then stands still for 2 s. A fall
// ends nothing here. Fed ground truth every percept; gives the joint targets to drive.
#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/agent/ground_truth.hpp"
#include "gaitforge/agent/joint_angles.hpp"
#include "gaitforge/agent/keyframe_motion.hpp"
#include "gaitforge/agent/motion_player.hpp"
#include "gaitforge/agent/posture.hpp"

namespace gaitforge::agent {

// Lying still: over the last 0.5 s the torso centre moved less than 1 cm and its up axis turned
// less than 2 deg. Given up on (the get-up starts anyway) after 4 s.
inline constexpr double kLyingStillWindowS = 0.5;
inline constexpr double kLyingStillMoveM = 0.01;
inline constexpr double kLyingStillTurnDeg = 2.0;
inline constexpr double kSettleTimeoutS = 4.0;
// Standing still: upright at every reading for 2 s with the torso centre within 5 cm of where it
// was when that stretch began.
inline constexpr double kStandStillS = 2.0;
inline constexpr double kStandStillMoveM = 0.05;

// `motion`, every target moved by a uniform draw in [-max_deg, max_deg] from `seed` (clamped to
// the joint's stops): the varied lying poses of a get-up trial. max_deg 0 gives `motion`.
KeyframeMotion perturbed(const KeyframeMotion& motion, double max_deg, std::uint64_t seed);

enum class GetupStage { lay_down, settle, getup, done };

class GetupSequence {
 public:
  // `limit_s`: seconds the get-up may take, standing still included.
  GetupSequence(KeyframeMotion lay_down, KeyframeMotion getup, double limit_s, int robot_type);

  void start(double now_s, const JointAngles& measured_deg);
  // One percept: its time, the angles measured, the latest ground truth of the robot.
  void update(double now_s, const JointAngles& measured_deg, const RobotPose& truth);
  void targets_deg(double time_s, JointAngles& out) const;

  GetupStage stage() const { return stage_; }
  bool done() const { return stage_ == GetupStage::done; }
  const GetupOutcome& result() const { return result_; }

 private:
  struct Sample {
    double time_s;
    Eigen::Vector3d torso_m;
    Eigen::Vector3d up;
  };
  bool lying_still(double now_s) const;

  KeyframeMotion lay_down_;
  KeyframeMotion getup_;
  double limit_s_;
  MotionPlayer lay_down_player_;
  MotionPlayer getup_player_;
  GetupStage stage_ = GetupStage::lay_down;
  double started_s_ = 0.0;
  double stage_started_s_ = 0.0;
  std::vector<Sample> recent_;  // the settle stage's last kLyingStillWindowS
  std::optional<Sample> upright_since_;
  GetupOutcome result_;
};

}  // namespace gaitforge::agent
