// A finite motion as data: keyframes, each a set of joint targets reached a given time after the
// previous keyframe (the first: after the motion starts). A joint a keyframe does not name keeps
// its previous target; one no keyframe names is held where it was when the motion started.
// Decoded from a keyframe family and its genes (gait_family.hpp) or a gait file's [[keyframe]]
// tables; played by MotionPlayer.
#pragma once

#include <vector>

#include "gaitforge/nao/joints.hpp"

namespace gaitforge::agent {

struct KeyframeTarget {
  nao::JointId joint{};
  double angle_deg = 0.0;
};

struct Keyframe {
  double duration_s = 0.0;  // > 0: time from the previous keyframe to this one, before any stretch for speed
  std::vector<KeyframeTarget> targets;
};

struct KeyframeMotion {
  std::vector<Keyframe> keyframes;  // at least one
};

}  // namespace gaitforge::agent
