// The partial Fourier series gait of the paper (Eq. 1): per joint an offset plus N harmonics,
// all sharing one period, f(t) = C + sum_n A_n sin(2 pi n t / T + phi_n).
#pragma once

#include <vector>

#include "gaitforge/nao/joints.hpp"

namespace gaitforge::agent {

struct Harmonic {
  double amplitude_deg = 0.0;  // A_n
  double phase_rad = 0.0;      // phi_n
};

struct JointOscillator {
  nao::JointId joint{};
  double offset_deg = 0.0;          // C
  std::vector<Harmonic> harmonics;  // harmonics[n-1] oscillates at n / T
};

struct FourierGait {
  double period_s = 1.0;  // T
  std::vector<JointOscillator> joints;
};

// f(t) of one oscillator, degrees.
double angle_deg(const JointOscillator& oscillator, double period_s, double time_s);
// df/dt of one oscillator, degrees per second.
double velocity_deg_s(const JointOscillator& oscillator, double period_s, double time_s);

// The oscillator that drives `joint`, or nullptr when the gait leaves it alone.
const JointOscillator* find_oscillator(const FourierGait& gait, nao::JointId joint);

}  // namespace gaitforge::agent
