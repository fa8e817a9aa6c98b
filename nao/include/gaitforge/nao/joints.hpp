// The simulated NAO's hinge joints as rcssserver3d 0.7.3 builds them: names, ranges, speeds.
// The one table of these facts; sim, server, agent and tests all read it.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace gaitforge::nao {

// Robot types of nao_hetero.rsg.
inline constexpr int kRobotTypeCount = 5;
inline constexpr int kToeRobotType = 4;

enum class Side { centre, right, left };

// The hinge axis in the robot body frame (x right, y forward, z up) in the zero pose:
// x is a pitch axis, y a roll axis, z a yaw axis; the hip yaw-pitch axis is diagonal in the xz plane.
enum class Axis { x_right, y_forward, z_up, xz_diagonal };

enum class JointId {
  neck_yaw, head_pitch,
  l_shoulder_pitch, l_shoulder_roll, l_elbow_yaw, l_elbow_roll,
  r_shoulder_pitch, r_shoulder_roll, r_elbow_yaw, r_elbow_roll,
  l_hip_yaw_pitch, l_hip_roll, l_hip_pitch, l_knee, l_ankle_pitch, l_ankle_roll,
  r_hip_yaw_pitch, r_hip_roll, r_hip_pitch, r_knee, r_ankle_pitch, r_ankle_roll,
  l_toe, r_toe,  // robot type 4 only
};
inline constexpr int kJointCount = 24;
inline constexpr int kJointCountWithoutToes = 22;

struct JointSpec {
  JointId id;
  std::string_view perceptor;  // name in (HJ (n ...))
  std::string_view effector;   // command name, e.g. (lle4 -1.0)
  Side side;
  Axis axis;
  double low_deg;   // low stop
  double high_deg;  // high stop
};

// The clamp the scene files give every hinge: 351.77 deg/s, converted with their own pi
// (rsg/agent/nao/naoleg.rsg etc.: $PI * (351.77 / 180)) = 6.1395447 rad/s.
inline constexpr double kMaxSpeedRadS = 3.14159265 * (351.77 / 180.0);
// The ankle pitch and roll take the robot type table's value instead (naorobottypes.rb); type 2
// has its own (max_speed_rad_s).
inline constexpr double kAnkleMaxSpeedRadS = 6.1395;
// Motor torque limit (dParamFMax) of every hinge.
inline constexpr double kMotorMaxForceNm = 10.0;

// All 24 joints in effector order (the toes last). Limits are the same for every robot type.
std::span<const JointSpec> all_joints();

// The joints a robot of `robot_type` has: 22, or 24 for type 4.
std::span<const JointSpec> joints_of_type(int robot_type);

const JointSpec& joint(JointId id);
std::optional<JointId> joint_by_perceptor(std::string_view perceptor);
std::optional<JointId> joint_by_effector(std::string_view effector);

// Effector velocity clamp of `id` on a robot of `robot_type` (type 2 has other ankle speeds).
double max_speed_rad_s(JointId id, int robot_type);

inline constexpr int index(JointId id) { return static_cast<int>(id); }

}  // namespace gaitforge::nao
