#include "gaitforge/agent/getup_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

namespace gaitforge::agent {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// A uniform draw in [-1, 1] from the generator's top 53 bits (the same on every platform).
double symmetric_unit(std::mt19937_64& engine) { return std::ldexp(static_cast<double>(engine() >> 11), -52) - 1.0; }

double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDegPerRad;
}

}  // namespace

KeyframeMotion perturbed(const KeyframeMotion& motion, double max_deg, std::uint64_t seed) {
  KeyframeMotion out = motion;
  if (max_deg == 0.0) return out;
  std::mt19937_64 engine(seed);
  for (Keyframe& keyframe : out.keyframes) {
    for (KeyframeTarget& target : keyframe.targets) {
      const nao::JointSpec& spec = nao::joint(target.joint);
      target.angle_deg = std::clamp(target.angle_deg + max_deg * symmetric_unit(engine), spec.low_deg, spec.high_deg);
    }
  }
  return out;
}

GetupSequence::GetupSequence(KeyframeMotion lay_down, KeyframeMotion getup, double limit_s, int robot_type)
    : lay_down_(std::move(lay_down)),
      getup_(std::move(getup)),
      limit_s_(limit_s),
      lay_down_player_(robot_type),
      getup_player_(robot_type) {}

void GetupSequence::start(double now_s, const JointAngles& measured_deg) {
  result_ = GetupOutcome{};
  result_.limit_s = limit_s_;
  started_s_ = stage_started_s_ = now_s;
  stage_ = GetupStage::lay_down;
  lay_down_player_.start(lay_down_, now_s, measured_deg);
}

bool GetupSequence::lying_still(double now_s) const {
  if (recent_.empty() || now_s - recent_.front().time_s + 1e-9 < kLyingStillWindowS) return false;
  return std::all_of(recent_.begin(), recent_.end(), [&](const Sample& s) {
    return (s.torso_m - recent_.back().torso_m).norm() < kLyingStillMoveM && angle_between_deg(s.up, recent_.back().up) < kLyingStillTurnDeg;
  });
}

void GetupSequence::update(double now_s, const JointAngles& measured_deg, const RobotPose& truth) {
  const Eigen::Vector3d up = truth.torso_rotation.col(2);
  switch (stage_) {
    case GetupStage::lay_down:
      lay_down_player_.step(now_s);
      if (lay_down_player_.finished()) {
        stage_ = GetupStage::settle;
        stage_started_s_ = now_s;
      }
      return;
    case GetupStage::settle: {
      recent_.push_back({now_s, truth.torso_m, up});
      while (now_s - recent_.front().time_s > kLyingStillWindowS + 1e-9) recent_.erase(recent_.begin());
      result_.lay_still = lying_still(now_s);
      if (!result_.lay_still && now_s - stage_started_s_ < kSettleTimeoutS) return;
      result_.lying = lying_side(truth.torso_rotation);
      result_.getup_started_s = now_s - started_s_;
      stage_ = GetupStage::getup;
      stage_started_s_ = now_s;
      getup_player_.start(getup_, now_s, measured_deg);
      return;
    }
    case GetupStage::getup: {
      getup_player_.step(now_s);
      const double height_m = truth.torso_m.z();
      const double u = uprightness(truth.torso_rotation, height_m);
      result_.uprightness_max = std::max(result_.uprightness_max, u);
      result_.uprightness_end = u;
      const bool still_here = upright_since_ && (truth.torso_m - upright_since_->torso_m).norm() < kStandStillMoveM;
      if (!is_upright(truth.torso_rotation, height_m)) {
        upright_since_.reset();
      } else if (!still_here) {
        upright_since_ = Sample{now_s, truth.torso_m, up};
      }
      if (upright_since_ && now_s - upright_since_->time_s + 1e-9 >= kStandStillS) {
        result_.got_up = true;
        result_.getup_time_s = upright_since_->time_s - stage_started_s_;
        stage_ = GetupStage::done;
      } else if (now_s - stage_started_s_ + 1e-9 >= limit_s_) {
        stage_ = GetupStage::done;
      }
      return;
    }
    case GetupStage::done:
      return;
  }
}

void GetupSequence::targets_deg(double time_s, JointAngles& out) const {
  if (stage_ == GetupStage::lay_down || stage_ == GetupStage::settle) {
    lay_down_player_.targets_deg(time_s, out);
  } else {
    getup_player_.targets_deg(time_s, out);
  }
}

}  // namespace gaitforge::agent
