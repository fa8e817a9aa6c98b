#include "gaitforge/agent/phase_reset.hpp"

#include <cmath>

namespace gaitforge::agent {

double phase_reset_shift_s(const PhaseReset& reset, nao::Side foot, double gait_time_s, double period_s) {
  const double wanted = reset.left_touchdown_periods + (foot == nao::Side::right ? reset.right_shift_periods : 0.0);
  const double now = gait_time_s / period_s;
  const double error = (wanted - now) - std::round(wanted - now);  // in [-0.5, 0.5]
  return reset.gain * error * period_s;
}

}  // namespace gaitforge::agent
