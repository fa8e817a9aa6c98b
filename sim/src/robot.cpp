#include "gaitforge/sim/robot.hpp"

#include <cmath>
#include <numbers>

#include "gaitforge/sim/random.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

// hingejoint.rsg, every joint (NAO_MODEL.md §4.1).
constexpr double kJointCfm = 1e-8;
constexpr double kStopCfm = 1e-8;
constexpr double kStopErp = 0.8;
constexpr double kFudgeFactor = 1e-5;
constexpr double kStopBounce = 1;
// The vision calibration error bound (PROTOCOL.md §6.9).
constexpr double kCalibrationErrorM = 0.005;

Eigen::Vector3d vec(const nao::Vec3& v) { return {v.x, v.y, v.z}; }

Eigen::Matrix3d yaw_rotation(double yaw_deg) {
  return Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ())
      .toRotationMatrix();
}

// setLowStopDeg/setHighStopDeg convert in single precision.
float stop_rad(double deg) {
  return static_cast<float>(deg) * static_cast<float>(std::numbers::pi) / 180.0f;
}

int frp_index(nao::BodyId id) {
  switch (id) {
    case nao::BodyId::r_foot: return static_cast<int>(FrpSensor::r_foot);
    case nao::BodyId::l_foot: return static_cast<int>(FrpSensor::l_foot);
    case nao::BodyId::r_toe: return static_cast<int>(FrpSensor::r_toe);
    case nao::BodyId::l_toe: return static_cast<int>(FrpSensor::l_toe);
    default: return -1;
  }
}

void set_mass(dBodyID body, const nao::BodySpec& spec) {
  dMass m;
  switch (spec.shape) {
    case nao::Shape::box:
      dMassSetBoxTotal(&m, spec.mass_kg, spec.size_m.x, spec.size_m.y, spec.size_m.z);
      break;
    case nao::Shape::sphere: dMassSetSphereTotal(&m, spec.mass_kg, spec.size_m.x); break;
    case nao::Shape::capsule:
      dMassSetCapsuleTotal(&m, spec.mass_kg, 3, spec.size_m.x, spec.size_m.y);
      break;
  }
  dBodySetMass(body, &m);
}

dGeomID make_geom(dSpaceID space, const nao::BodySpec& spec) {
  switch (spec.shape) {
    case nao::Shape::box: return dCreateBox(space, spec.size_m.x, spec.size_m.y, spec.size_m.z);
    case nao::Shape::sphere: return dCreateSphere(space, spec.size_m.x);
    case nao::Shape::capsule: return dCreateCapsule(space, spec.size_m.x, spec.size_m.y);
  }
  return nullptr;
}

int part_index(const Robot& r, nao::BodyId id) {
  for (std::size_t i = 0; i < r.parts.size(); ++i)
    if (r.parts[i].id == id) return static_cast<int>(i);
  return -1;
}

std::unique_ptr<Robot> build_robot(World::State& s, int slot, int type, const Placement& where) {
  auto robot = std::make_unique<Robot>();
  Robot& r = *robot;
  r.type = type;
  r.space = dHashSpaceCreate(s.space);
  const Eigen::Matrix3d rot = yaw_rotation(where.yaw_deg);
  const auto specs = nao::bodies_of_type(type);
  r.parts.reserve(specs.size());
  for (const auto& spec : specs) {
    Part p;
    p.id = spec.id;
    p.body = dBodyCreate(s.world);
    set_mass(p.body, spec);
    const Eigen::Vector3d pos = where.torso_position_m + rot * vec(spec.position_m);
    dBodySetPosition(p.body, pos.x(), pos.y(), pos.z());
    set_rotation(p.body, rot);
    if (spec.shape == nao::Shape::box) p.half_extents_m = vec(spec.size_m) / 2;
    if (spec.collider) {
      p.geom = make_geom(r.space, spec);
      dGeomSetBody(p.geom, p.body);
      p.tag = std::make_unique<GeomTag>(GeomTag{GeomKind::robot_part, &kRobotSurface, slot,
                                                static_cast<int>(r.parts.size()),
                                                frp_index(spec.id)});
      dGeomSetData(p.geom, p.tag.get());
      if (p.tag->frp >= 0) r.frp_part[static_cast<std::size_t>(p.tag->frp)] = p.tag->part;
    }
    r.parts.push_back(std::move(p));
  }
  for (const auto& spec : specs) {
    if (!spec.hinge) continue;
    const auto& h = *spec.hinge;
    Hinge& hinge = r.hinges[static_cast<std::size_t>(nao::index(h.joint))];
    hinge.child_part = part_index(r, spec.id);
    const int parent = part_index(r, h.parent);
    hinge.joint = dJointCreateHinge(s.world, nullptr);
    dJointAttach(hinge.joint, r.parts[static_cast<std::size_t>(hinge.child_part)].body,
                 r.parts[static_cast<std::size_t>(parent)].body);
    const Eigen::Vector3d anchor = where.torso_position_m + rot * vec(h.anchor_m);
    const Eigen::Vector3d axis = rot * vec(h.axis);
    dJointSetHingeAnchor(hinge.joint, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(hinge.joint, axis.x(), axis.y(), axis.z());
    dJointSetHingeParam(hinge.joint, dParamFMax, nao::kMotorMaxForceNm);
    dJointSetHingeParam(hinge.joint, dParamCFM, kJointCfm);
    dJointSetHingeParam(hinge.joint, dParamStopCFM, kStopCfm);
    dJointSetHingeParam(hinge.joint, dParamStopERP, kStopErp);
    dJointSetHingeParam(hinge.joint, dParamFudgeFactor, kFudgeFactor);
    dJointSetHingeParam(hinge.joint, dParamBounce, kStopBounce);
    const auto& js = nao::joint(h.joint);
    hinge.low_stop_rad = stop_rad(js.low_deg);
    hinge.high_stop_rad = stop_rad(js.high_deg);
    dJointSetHingeParam(hinge.joint, dParamLoStop, hinge.low_stop_rad);
    dJointSetHingeParam(hinge.joint, dParamHiStop, hinge.high_stop_rad);
    hinge.max_speed_rad_s = static_cast<float>(nao::max_speed_rad_s(h.joint, type));
  }
  for (int axis = 0; axis < 3; ++axis)
    r.calibration_m[axis] = uniform_real(s.rng, -kCalibrationErrorM, kCalibrationErrorM);
  return robot;
}

// ODE aborts on non-finite geometry inside collision detection.
bool finite(const Placement& where) {
  return where.torso_position_m.allFinite() && std::isfinite(where.yaw_deg);
}

void stop(dBodyID body) {
  dBodySetLinearVel(body, 0, 0, 0);
  dBodySetAngularVel(body, 0, 0, 0);
}

const Hinge* hinge_of(const World& world, RobotId robot, nao::JointId joint) {
  const Hinge& h = robot_ref(world.state(), robot).hinges[static_cast<std::size_t>(nao::index(joint))];
  return h.joint ? &h : nullptr;
}

}  // namespace

void destroy_robot(Robot& robot) {
  for (auto& h : robot.hinges)
    if (h.joint) dJointDestroy(h.joint);
  for (auto& p : robot.parts) {
    if (p.geom) dGeomDestroy(p.geom);
    dBodyDestroy(p.body);
  }
  dSpaceDestroy(robot.space);
  robot.parts.clear();
  robot.hinges = {};
}

std::optional<RobotId> add_robot(World& world, int robot_type, const Placement& where) {
  if (robot_type < 0 || robot_type >= nao::kRobotTypeCount || !finite(where)) return std::nullopt;
  auto& s = world.state();
  for (int slot = 0; slot < kMaxRobots; ++slot) {
    auto& entry = s.robots[static_cast<std::size_t>(slot)];
    if (entry) continue;
    entry = build_robot(s, slot, robot_type, where);
    return RobotId{slot};
  }
  return std::nullopt;
}

void remove_robot(World& world, RobotId robot) {
  if (!has_robot(world, robot)) return;
  auto& entry = world.state().robots[static_cast<std::size_t>(robot.slot)];
  destroy_robot(*entry);
  entry.reset();
}

bool has_robot(const World& world, RobotId robot) {
  return robot.slot >= 0 && robot.slot < kMaxRobots &&
         world.state().robots[static_cast<std::size_t>(robot.slot)] != nullptr;
}

std::vector<RobotId> robots(const World& world) {
  std::vector<RobotId> out;
  for (int slot = 0; slot < kMaxRobots; ++slot)
    if (world.state().robots[static_cast<std::size_t>(slot)]) out.push_back(RobotId{slot});
  return out;
}

int robot_type(const World& world, RobotId robot) { return robot_ref(world.state(), robot).type; }

bool place_robot(World& world, RobotId robot, const Placement& where) {
  if (!finite(where)) return false;
  Robot& r = robot_ref(world.state(), robot);
  const dBodyID torso = r.parts.front().body;
  const Eigen::Vector3d torso_pos = to_eigen(dBodyGetPosition(torso));
  // SoccerBase::MoveAndRotateAgent: one rotation takes the torso to the pure yaw, and every
  // body along with it about the torso centre.
  const Eigen::Matrix3d turn = yaw_rotation(where.yaw_deg) * rotation_of(torso).transpose();
  for (auto& p : r.parts) {
    const Eigen::Vector3d pos = where.torso_position_m + turn * (to_eigen(dBodyGetPosition(p.body)) - torso_pos);
    const Eigen::Matrix3d rot = turn * rotation_of(p.body);
    dBodySetPosition(p.body, pos.x(), pos.y(), pos.z());
    set_rotation(p.body, rot);
    stop(p.body);
  }
  return true;
}

bool beam_robot(World& world, RobotId robot, const Placement& where) {
  if (!finite(where)) return false;
  Robot& r = robot_ref(world.state(), robot);
  if (!r.acc_sample_taken) {
    sample_accelerometer(r);
    r.acc_sample_taken = true;
  }
  return place_robot(world, robot, where);
}

bool move_robot(World& world, RobotId robot, const Eigen::Vector3d& torso_position_m) {
  if (!torso_position_m.allFinite()) return false;
  Robot& r = robot_ref(world.state(), robot);
  const Eigen::Vector3d torso_pos = to_eigen(dBodyGetPosition(r.parts.front().body));
  // SoccerBase::MoveAgent: positions only. The rotations are not rewritten, since ODE's setter
  // re-orthogonalises the matrix and recomputes the quaternion the integrator steps with.
  for (auto& p : r.parts) {
    const Eigen::Vector3d pos = torso_position_m + (to_eigen(dBodyGetPosition(p.body)) - torso_pos);
    dBodySetPosition(p.body, pos.x(), pos.y(), pos.z());
    stop(p.body);
  }
  return true;
}

void set_joint_velocity(World& world, RobotId robot, nao::JointId joint, double velocity_rad_s) {
  Robot& r = robot_ref(world.state(), robot);
  Hinge& h = r.hinges[static_cast<std::size_t>(nao::index(joint))];
  if (!h.joint) return;
  // HingeEffector::Realize, in its single precision: NaN fails `> 0` and then `> -max`, so it
  // ends as -max; +-inf clamp to +-max.
  const auto sent = static_cast<float>(velocity_rad_s);
  float v = sent > 0 ? (sent < h.max_speed_rad_s ? sent : h.max_speed_rad_s)
                     : (sent > -h.max_speed_rad_s ? sent : -h.max_speed_rad_s);
  if (h.frozen) v = 0;
  const auto angle_deg = static_cast<float>(dJointGetHingeAngle(h.joint) * 180.0 / std::numbers::pi);
  const double high_deg = h.high_stop_rad * 180.0 / std::numbers::pi;
  const double low_deg = h.low_stop_rad * 180.0 / std::numbers::pi;
  if (angle_deg < high_deg && angle_deg > low_deg) dJointSetHingeParam(h.joint, dParamVel, v);
  if (sent != 0) {
    dBodyID child = r.parts[static_cast<std::size_t>(h.child_part)].body;
    if (!dBodyIsEnabled(child)) dBodyEnable(child);
  }
}

void set_joint_frozen(World& world, RobotId robot, nao::JointId joint, bool frozen) {
  robot_ref(world.state(), robot).hinges[static_cast<std::size_t>(nao::index(joint))].frozen = frozen;
}

bool joint_frozen(const World& world, RobotId robot, nao::JointId joint) {
  const Hinge* h = hinge_of(world, robot, joint);
  return h && h->frozen;
}

double motor_velocity_rad_s(const World& world, RobotId robot, nao::JointId joint) {
  const Hinge* h = hinge_of(world, robot, joint);
  return h ? dJointGetHingeParam(h->joint, dParamVel) : 0.0;
}

}  // namespace gaitforge::sim
