#include "gaitforge/nao/joints.hpp"

#include <array>

namespace gaitforge::nao {
namespace {

using enum JointId;
using enum Side;
using enum Axis;

// NAO_MODEL.md §4.2: limits as the scene files compute them, mirrored ones included.
constexpr std::array<JointSpec, kJointCount> kJoints{{
    {neck_yaw, "hj1", "he1", centre, z_up, -120, 120},
    {head_pitch, "hj2", "he2", centre, x_right, -45, 45},
    {l_shoulder_pitch, "laj1", "lae1", left, x_right, -120, 120},
    {l_shoulder_roll, "laj2", "lae2", left, z_up, -1, 95},
    {l_elbow_yaw, "laj3", "lae3", left, y_forward, -120, 120},
    {l_elbow_roll, "laj4", "lae4", left, z_up, -90, 1},
    {r_shoulder_pitch, "raj1", "rae1", right, x_right, -120, 120},
    {r_shoulder_roll, "raj2", "rae2", right, z_up, -95, 1},
    {r_elbow_yaw, "raj3", "rae3", right, y_forward, -120, 120},
    {r_elbow_roll, "raj4", "rae4", right, z_up, -1, 90},
    {l_hip_yaw_pitch, "llj1", "lle1", left, xz_diagonal, -90, 1},
    {l_hip_roll, "llj2", "lle2", left, y_forward, -25, 45},
    {l_hip_pitch, "llj3", "lle3", left, x_right, -25, 100},
    {l_knee, "llj4", "lle4", left, x_right, -130, 1},
    {l_ankle_pitch, "llj5", "lle5", left, x_right, -45, 75},
    {l_ankle_roll, "llj6", "lle6", left, y_forward, -45, 25},
    {r_hip_yaw_pitch, "rlj1", "rle1", right, xz_diagonal, -90, 1},
    {r_hip_roll, "rlj2", "rle2", right, y_forward, -45, 25},
    {r_hip_pitch, "rlj3", "rle3", right, x_right, -25, 100},
    {r_knee, "rlj4", "rle4", right, x_right, -130, 1},
    {r_ankle_pitch, "rlj5", "rle5", right, x_right, -45, 75},
    {r_ankle_roll, "rlj6", "rle6", right, y_forward, -25, 45},
    {l_toe, "llj7", "lle7", left, x_right, -1, 70},
    {r_toe, "rlj7", "rle7", right, x_right, -1, 70},
}};

static_assert([] {
  for (int i = 0; i < kJointCount; ++i)
    if (index(kJoints[i].id) != i) return false;
  return true;
}());

}  // namespace

std::span<const JointSpec> all_joints() { return kJoints; }

std::span<const JointSpec> joints_of_type(int robot_type) {
  const auto n = robot_type == kToeRobotType ? kJointCount : kJointCountWithoutToes;
  return std::span<const JointSpec>(kJoints).first(static_cast<std::size_t>(n));
}

const JointSpec& joint(JointId id) { return kJoints[static_cast<std::size_t>(index(id))]; }

std::optional<JointId> joint_by_perceptor(std::string_view perceptor) {
  for (const auto& j : kJoints)
    if (j.perceptor == perceptor) return j.id;
  return std::nullopt;
}

std::optional<JointId> joint_by_effector(std::string_view effector) {
  for (const auto& j : kJoints)
    if (j.effector == effector) return j.id;
  return std::nullopt;
}

double max_speed_rad_s(JointId id, int robot_type) {
  // NAO_MODEL.md §6: type 2 trades ankle-roll speed for ankle-pitch speed.
  const bool ankle_pitch = id == l_ankle_pitch || id == r_ankle_pitch;
  const bool ankle_roll = id == l_ankle_roll || id == r_ankle_roll;
  if (robot_type == 2) {
    if (ankle_pitch) return 8.80667;
    if (ankle_roll) return 3.47234;
  }
  return ankle_pitch || ankle_roll ? kAnkleMaxSpeedRadS : kMaxSpeedRadS;
}

}  // namespace gaitforge::nao
