#include "gaitforge/agent/fourier_gait.hpp"

#include <cmath>
#include <numbers>

namespace gaitforge::agent {

double angle_deg(const JointOscillator& oscillator, double period_s, double time_s) {
  const double omega = 2.0 * std::numbers::pi / period_s;
  double angle = oscillator.offset_deg;
  for (std::size_t i = 0; i < oscillator.harmonics.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    const Harmonic& h = oscillator.harmonics[i];
    angle += h.amplitude_deg * std::sin(n * omega * time_s + h.phase_rad);
  }
  return angle;
}

double velocity_deg_s(const JointOscillator& oscillator, double period_s, double time_s) {
  const double omega = 2.0 * std::numbers::pi / period_s;
  double velocity = 0.0;
  for (std::size_t i = 0; i < oscillator.harmonics.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    const Harmonic& h = oscillator.harmonics[i];
    velocity += h.amplitude_deg * n * omega * std::cos(n * omega * time_s + h.phase_rad);
  }
  return velocity;
}

const JointOscillator* find_oscillator(const FourierGait& gait, nao::JointId joint) {
  for (const JointOscillator& oscillator : gait.joints) {
    if (oscillator.joint == joint) return &oscillator;
  }
  return nullptr;
}

}  // namespace gaitforge::agent
