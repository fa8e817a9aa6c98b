#include "gaitforge/sim/ground_truth.hpp"

#include "world_state.hpp"

namespace gaitforge::sim {
namespace {
Transform transform_of(dBodyID body) { return {to_eigen(dBodyGetPosition(body)), rotation_of(body)}; }
}  // namespace

RobotTruth robot_truth(const World& world, RobotId robot) {
  const Robot& r = robot_ref(world.state(), robot);
  RobotTruth t;
  const dBodyID torso = r.parts.front().body;
  t.torso = transform_of(torso);
  t.torso_velocity_m_s = to_eigen(dBodyGetLinearVel(torso));
  t.asleep = !dBodyIsEnabled(torso);
  double mass = 0;
  for (const auto& p : r.parts) {
    dMass m;
    dBodyGetMass(p.body, &m);
    const Eigen::Vector3d pos = to_eigen(dBodyGetPosition(p.body));
    t.centre_of_mass_m += m.mass * pos;
    mass += m.mass;
    if (p.id == nao::BodyId::r_foot) t.r_foot_m = pos;
    if (p.id == nao::BodyId::l_foot) t.l_foot_m = pos;
  }
  t.centre_of_mass_m /= mass;
  return t;
}

void body_transforms(const World& world, RobotId robot, std::vector<Transform>& out) {
  const Robot& r = robot_ref(world.state(), robot);
  out.resize(r.parts.size());
  for (std::size_t i = 0; i < r.parts.size(); ++i) out[i] = transform_of(r.parts[i].body);
}

std::span<const ContactRecord> last_contacts(const World& world) {
  return world.state().contact_records;
}

}  // namespace gaitforge::sim
