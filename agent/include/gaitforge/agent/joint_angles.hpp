// One value per hinge joint, indexed by nao::index(JointId).
#pragma once

#include <array>

#include "gaitforge/nao/joints.hpp"

namespace gaitforge::agent {

using JointAngles = std::array<double, nao::kJointCount>;      // degrees
using JointVelocities = std::array<double, nao::kJointCount>;  // rad/s

}  // namespace gaitforge::agent
