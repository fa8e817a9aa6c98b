#include "world_state.hpp"

namespace gaitforge::sim {

Eigen::Vector3d to_eigen(const dReal* v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d rotation_of(dBodyID body) {
  // ODE stores rotations row-major with a stride of 4.
  const dReal* r = dBodyGetRotation(body);
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

void set_rotation(dBodyID body, const Eigen::Matrix3d& r) {
  dMatrix3 m = {r(0, 0), r(0, 1), r(0, 2), 0, r(1, 0), r(1, 1), r(1, 2), 0,
                r(2, 0), r(2, 1), r(2, 2), 0};
  dBodySetRotation(body, m);
}

Robot& robot_ref(World::State& s, RobotId id) { return *s.robots[static_cast<std::size_t>(id.slot)]; }
const Robot& robot_ref(const World::State& s, RobotId id) {
  return *s.robots[static_cast<std::size_t>(id.slot)];
}

}  // namespace gaitforge::sim
