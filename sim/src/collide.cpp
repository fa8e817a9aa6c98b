// Contact generation as SimSpark's spaces and contact handlers do it (WORLD.md §1-§2).
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

constexpr int kMaxContactsPerPair = 4;

// ContactJointHandler's mixing of one mode: both sides on: the average; one side on: its value.
bool mix(bool on1, float v1, bool on2, float v2, dReal& out) {
  if (on1 && on2) out = (v1 + v2) / 2.0f;
  else if (on1) out = v1;
  else if (on2) out = v2;
  return on1 || on2;
}

dSurfaceParameters mixed_surface(const Surface& a, const Surface& b) {
  dSurfaceParameters p{};
  p.mode = 0;
  p.mu = dInfinity;  // every handler keeps mu = inf, and so does their average
  if (mix(a.soft_cfm, a.cfm, b.soft_cfm, b.cfm, p.soft_cfm)) p.mode |= dContactSoftCFM;
  if (mix(a.soft_erp, a.erp, b.soft_erp, b.erp, p.soft_erp)) p.mode |= dContactSoftERP;
  if (mix(a.bounce, a.bounce_value, b.bounce, b.bounce_value, p.bounce)) {
    mix(a.bounce, a.bounce_min_velocity, b.bounce, b.bounce_min_velocity, p.bounce_vel);
    p.mode |= dContactBounce;
  }
  if (mix(a.slip, a.slip_value, b.slip, b.slip_value, p.slip1)) {
    p.slip2 = p.slip1;
    p.mode |= dContactSlip1 | dContactSlip2;
  }
  return p;
}

void record_touch(World::State& s, const GeomTag& a, const GeomTag& b, const dContact* c, int n) {
  // Robot-robot and robot-ball pairs, for the referee. Which side comes first is ODE's choice;
  // the record always puts a robot first.
  const GeomTag* robot = a.kind == GeomKind::robot_part ? &a : &b;
  const GeomTag* other = robot == &a ? &b : &a;
  if (robot->kind != GeomKind::robot_part) return;
  if (other->kind != GeomKind::robot_part && other->kind != GeomKind::ball) return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) mean += to_eigen(c[i].geom.pos);
  mean /= n;
  const Robot& r = *s.robots[static_cast<std::size_t>(robot->robot_slot)];
  ContactRecord rec{RobotId{robot->robot_slot}, r.parts[static_cast<std::size_t>(robot->part)].id,
                    other->kind == GeomKind::ball, RobotId{}, nao::BodyId::torso, mean, n};
  if (!rec.with_ball) {
    const Robot& o = *s.robots[static_cast<std::size_t>(other->robot_slot)];
    rec.other_robot = RobotId{other->robot_slot};
    rec.other_body = o.parts[static_cast<std::size_t>(other->part)].id;
  }
  s.contact_records.push_back(rec);
}

void collide_geoms(World::State& s, dGeomID g1, dGeomID g2) {
  dBodyID b1 = dGeomGetBody(g1);
  dBodyID b2 = dGeomGetBody(g2);
  if (!b1 && !b2) return;
  if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
  const auto* t1 = static_cast<const GeomTag*>(dGeomGetData(g1));
  const auto* t2 = static_cast<const GeomTag*>(dGeomGetData(g2));
  dContact contact[kMaxContactsPerPair];
  const int n = dCollide(g1, g2, kMaxContactsPerPair, &contact[0].geom, sizeof(dContact));
  if (n == 0) return;
  // Only the first geom's handler creates the joints; a foot's touch handler also keeps them
  // for its FRP (PROTOCOL.md §6.8).
  const dSurfaceParameters surface = mixed_surface(*t1->surface, *t2->surface);
  for (int i = 0; i < n; ++i) {
    contact[i].surface = surface;
    dJointID j = dJointCreateContact(s.world, s.contacts, &contact[i]);
    dJointAttach(j, b1, b2);
    if (t1->frp >= 0) {
      FrpContact& fc = s.frp_contacts.emplace_back(
          FrpContact{t1->robot_slot, t1->frp, to_eigen(contact[i].geom.pos), dJointFeedback{}});
      dJointSetFeedback(j, &fc.feedback);
    }
  }
  record_touch(s, *t1, *t2, contact, n);
}

void near_callback(void* data, dGeomID g1, dGeomID g2) {
  auto& s = *static_cast<World::State*>(data);
  // Sub-spaces (robots, goals) are collided against the other object only: their inner
  // collisions are disabled (robots) or between static boxes (goals).
  if (dGeomIsSpace(g1) || dGeomIsSpace(g2)) {
    dSpaceCollide2(g1, g2, data, &near_callback);
    return;
  }
  collide_geoms(s, g1, g2);
}

}  // namespace

void collide(World::State& s) {
  s.frp_contacts.clear();
  s.contact_records.clear();
  dSpaceCollide(s.space, &s, &near_callback);
}

}  // namespace gaitforge::sim
