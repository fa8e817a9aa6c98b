// What a robot's perceptors read after a step (NAO_MODEL.md §5, PROTOCOL.md §6.5-§6.8). Units are
// the wire units; the server only formats them.
#pragma once

#include <array>

#include <Eigen/Core>

#include "gaitforge/nao/joints.hpp"
#include "gaitforge/sim/robot.hpp"

namespace gaitforge::sim {

// Foot pressure of one foot or toe box, in that box's own frame (origin at its centre, axes of the
// body frame: x right, y forward, z up).
struct ForceResistance {
  // The box had contacts created by its own touch handler in the last step; FRP is sent only then.
  bool present = false;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // force-weighted mean contact point ("c")
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  // summed contact force ("f")
};

// Index of ForceResistance in RobotSensors::frp; the names are nao::BodySpec::frp_name.
enum class FrpSensor { r_foot, l_foot, r_toe, l_toe };
inline constexpr int kFrpSensorCount = 4;

struct RobotSensors {
  // GYR: torso angular velocity in the torso frame.
  Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero();
  // ACC: (v - v_prev)/dt - g in the torso frame, sampled in the pre-step of the last step (one
  // step stale); (0, 0, 9.81) at rest, (0, 0, 0) in free fall. A new robot's first step takes no
  // sample (it reads 0; the next compares with zero velocity), see also beam_robot.
  Eigen::Vector3d acc_m_s2 = Eigen::Vector3d::Zero();
  // HJ: hinge angle per joint, indexed by nao::index(JointId); 0 for joints the type lacks.
  std::array<double, nao::kJointCount> angle_deg{};
  // FRP, indexed by FrpSensor. A box whose contact forces were all zero in the last step (asleep)
  // repeats its previous point and force. Toes are never present below type 4.
  std::array<ForceResistance, kFrpSensorCount> frp{};
};

RobotSensors read_sensors(const World& world, RobotId robot);

}  // namespace gaitforge::sim
