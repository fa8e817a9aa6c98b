#include "gaitforge/agent/head_aim.hpp"

#include <algorithm>

#include "gaitforge/nao/joints.hpp"

namespace gaitforge::agent {
namespace {

double step_toward(double from, double to, double max_step) { return from + std::clamp(to - from, -max_step, max_step); }

}  // namespace

void HeadAim::reset(double neck_yaw_deg, double head_pitch_deg) {
  yaw_deg_ = neck_yaw_deg;
  pitch_deg_ = head_pitch_deg;
}

void HeadAim::update(const std::optional<BallEstimate>& ball, double dt_s) {
  const nao::JointSpec& yaw = nao::joint(nao::JointId::neck_yaw);
  const nao::JointSpec& pitch = nao::joint(nao::JointId::head_pitch);
  if (ball) {
    const double max_step = settings_.track_speed_deg_s * dt_s;
    yaw_deg_ = step_toward(yaw_deg_, std::clamp(ball->bearing_deg, yaw.low_deg, yaw.high_deg), max_step);
    pitch_deg_ = step_toward(pitch_deg_, std::clamp(ball->elevation_deg, pitch.low_deg, pitch.high_deg), max_step);
    sweep_direction_ = ball->bearing_deg >= 0.0 ? 1.0 : -1.0;  // lost: look on where it went
    return;
  }
  const double max_step = settings_.scan_speed_deg_s * dt_s;
  if (yaw_deg_ >= yaw.high_deg - 1e-9) sweep_direction_ = -1.0;
  if (yaw_deg_ <= yaw.low_deg + 1e-9) sweep_direction_ = 1.0;
  yaw_deg_ = std::clamp(yaw_deg_ + sweep_direction_ * max_step, yaw.low_deg, yaw.high_deg);
  pitch_deg_ = step_toward(pitch_deg_, settings_.scan_pitch_deg, max_step);
}

}  // namespace gaitforge::agent
