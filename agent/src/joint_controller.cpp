#include "gaitforge/agent/joint_controller.hpp"

#include <algorithm>
#include <numbers>

namespace gaitforge::agent {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

JointController::JointController(int robot_type, ControlSettings settings, double cycle_s)
    : robot_type_(robot_type), settings_(settings), cycle_s_(cycle_s) {}

double JointController::limited_target_deg(nao::JointId joint, double target_deg) const {
  const nao::JointSpec& spec = nao::joint(joint);
  return std::clamp(target_deg, spec.low_deg + settings_.limit_margin_deg, spec.high_deg - settings_.limit_margin_deg);
}

void JointController::command(const JointAngles& measured_deg, const JointAngles& target_next_deg,
                              const JointAngles& target_after_deg, JointVelocities& out_rad_s) {
  out_rad_s.fill(0.0);
  for (const nao::JointSpec& spec : nao::joints_of_type(robot_type_)) {
    const int i = nao::index(spec.id);
    const double max_rad_s = nao::max_speed_rad_s(spec.id, robot_type_);
    // The velocity sent last cycle acts until percept k+1.
    const double predicted_next_deg = measured_deg[i] + sent_rad_s_[i] * kDegPerRad * cycle_s_;
    const double next = limited_target_deg(spec.id, target_next_deg[i]);
    const double after = limited_target_deg(spec.id, target_after_deg[i]);
    const double step_deg = (after - next) + settings_.gain_per_cycle * (next - predicted_next_deg);
    double velocity = step_deg / cycle_s_ / kDegPerRad;
    // Never aim past the stops: a joint at its stop ignores commands (range rule).
    const double half_margin = 0.5 * settings_.limit_margin_deg;
    const double low = (spec.low_deg + half_margin - predicted_next_deg) / cycle_s_ / kDegPerRad;
    const double high = (spec.high_deg - half_margin - predicted_next_deg) / cycle_s_ / kDegPerRad;
    velocity = std::clamp(velocity, low, std::max(low, high));
    out_rad_s[i] = std::clamp(velocity, -max_rad_s, max_rad_s);
  }
  sent_rad_s_ = out_rad_s;
}

}  // namespace gaitforge::agent
