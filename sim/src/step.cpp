#include "gaitforge/sim/world.hpp"

#include "ode_runtime.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

void add_drag(dBodyID body, double linear, double angular) {
  const dReal* v = dBodyGetLinearVel(body);
  const dReal* w = dBodyGetAngularVel(body);
  dBodyAddForce(body, -linear * v[0], -linear * v[1], -linear * v[2]);
  dBodyAddTorque(body, -angular * w[0], -angular * w[1], -angular * w[2]);
}

void pre_step(World::State& s) {
  for (auto& r : s.robots) {
    if (!r) continue;
    for (auto& p : r->parts) add_drag(p.body, kRobotLinearDrag, kRobotAngularDrag);
    if (r->acc_sample_taken) {
      r->acc_sample_taken = false;
    } else {
      sample_accelerometer(*r);
    }
  }
  add_drag(s.ball_body, kBallLinearDrag, kBallAngularDrag);
}

// ForceResistancePerceptor: force-weighted mean contact point and summed force of the step, in
// the box's frame after the step; all-zero forces (a sleeping box) keep the previous values.
void update_frp(World::State& s) {
  struct Sum {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double weight = 0;
    bool any = false;
  };
  std::array<std::array<Sum, kFrpSensorCount>, kMaxRobots> sums{};
  for (const auto& c : s.frp_contacts) {
    Sum& sum = sums[static_cast<std::size_t>(c.robot_slot)][static_cast<std::size_t>(c.frp)];
    const Eigen::Vector3d f = to_eigen(c.feedback.f1);
    sum.force += f;
    sum.centre += c.position_m * f.norm();
    sum.weight += f.norm();
    sum.any = true;
  }
  for (std::size_t slot = 0; slot < s.robots.size(); ++slot) {
    Robot* r = s.robots[slot].get();
    if (!r) continue;
    for (std::size_t k = 0; k < kFrpSensorCount; ++k) {
      const Sum& sum = sums[slot][k];
      ForceResistance& out = r->frp[k];
      if (!sum.any) {
        out = ForceResistance{};
        continue;
      }
      out.present = true;
      if (sum.weight == 0) continue;
      const dBodyID box = r->parts[static_cast<std::size_t>(r->frp_part[k])].body;
      const Eigen::Matrix3d rot = rotation_of(box);
      out.point_m = rot.transpose() * (sum.centre / sum.weight - to_eigen(dBodyGetPosition(box)));
      out.force_n = rot.transpose() * sum.force;
    }
  }
}

}  // namespace

// The finite difference of the torso velocity since the last sample, minus gravity, in the torso
// frame.
void sample_accelerometer(Robot& r) {
  const dBodyID torso = r.parts.front().body;
  const Eigen::Vector3d v = to_eigen(dBodyGetLinearVel(torso));
  Eigen::Vector3d acc = (v - r.last_torso_velocity_m_s) / kStepS;
  r.last_torso_velocity_m_s = v;
  acc.z() += kGravityM_s2;
  r.acc_m_s2 = rotation_of(torso).transpose() * acc;
}

void advance_solver(World::State& s) {
  switch (s.config.solver) {
    case Solver::world_step: dWorldStep(s.world, kStepS); break;
    case Solver::quick_step:
      dWorldSetQuickStepNumIterations(s.world, s.config.quick_step_iterations);
      dWorldQuickStep(s.world, kStepS);
      break;
  }
}

void step(World& world) {
  ode_prepare_thread();
  auto& s = world.state();
  pre_step(s);
  collide(s);
  advance_solver(s);
  update_frp(s);
  dJointGroupEmpty(s.contacts);
  ++s.cycles;
}

}  // namespace gaitforge::sim
