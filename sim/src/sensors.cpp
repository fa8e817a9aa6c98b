#include "gaitforge/sim/sensors.hpp"

#include <numbers>

#include "world_state.hpp"

namespace gaitforge::sim {

RobotSensors read_sensors(const World& world, RobotId robot) {
  const Robot& r = robot_ref(world.state(), robot);
  RobotSensors out;
  const dBodyID torso = r.parts.front().body;
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  out.gyro_deg_s = rotation_of(torso).transpose() * to_eigen(dBodyGetAngularVel(torso)) * kDegPerRad;
  out.acc_m_s2 = r.acc_m_s2;
  for (std::size_t j = 0; j < r.hinges.size(); ++j)
    if (r.hinges[j].joint) out.angle_deg[j] = dJointGetHingeAngle(r.hinges[j].joint) * kDegPerRad;
  out.frp = r.frp;
  return out;
}

}  // namespace gaitforge::sim
