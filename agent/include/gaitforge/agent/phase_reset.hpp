// Foot-pressure phase resetting (a family's [phase_reset]): when a foot touches down, the gait's
// clock moves by `gain` times the way from its phase to the phase at which the template puts
// that touch-down, so the oscillator follows the steps the ground allows. Reads only the FRP
// percepts, so it runs the same on any rcssserver3d.
#pragma once

#include "gaitforge/nao/joints.hpp"

namespace gaitforge::agent {

// A foot touches down when its FRP force reaches this after a percept below it (or without one).
inline constexpr double kTouchdownForceN = 1.0;

struct PhaseReset {
  double gain = 0.0;                    // share of the phase error removed at a touch-down, (0, 1]; 0 is off
  double left_touchdown_periods = 0.0;  // the left foot's touch-down phase in the template, in periods
  double right_shift_periods = 0.5;     // the right foot's comes this much later
};

// The shift of the gait clock (seconds, added to it) that the touch-down of `foot` at
// `gait_time_s` asks for: gain times the phase error wrapped to half a period either way.
double phase_reset_shift_s(const PhaseReset& reset, nao::Side foot, double gait_time_s, double period_s);

}  // namespace gaitforge::agent
