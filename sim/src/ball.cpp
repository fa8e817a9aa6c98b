#include "gaitforge/sim/ball.hpp"

#include "world_state.hpp"

namespace gaitforge::sim {

BallState ball(const World& world) {
  const dBodyID b = world.state().ball_body;
  return {to_eigen(dBodyGetPosition(b)), rotation_of(b), to_eigen(dBodyGetLinearVel(b)),
          to_eigen(dBodyGetAngularVel(b))};
}

bool set_ball(World& world, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s) {
  // ODE aborts on non-finite geometry inside collision detection.
  if (!position_m.allFinite() || !velocity_m_s.allFinite()) return false;
  const dBodyID b = world.state().ball_body;
  dBodySetPosition(b, position_m.x(), position_m.y(), position_m.z());
  dBodySetLinearVel(b, velocity_m_s.x(), velocity_m_s.y(), velocity_m_s.z());
  dBodySetAngularVel(b, 0, 0, 0);
  dBodyEnable(b);
  return true;
}

}  // namespace gaitforge::sim
