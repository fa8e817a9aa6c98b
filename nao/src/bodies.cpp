#include "gaitforge/nao/bodies.hpp"

#include <array>
#include <cmath>

namespace gaitforge::nao {
namespace {

using enum BodyId;

// naorobottypes.rb: the per-type offsets (NAO_MODEL.md §6).
struct TypeOffsets {
  double hip1_x;            // hip1 x offset from the torso (times the side factor)
  double thigh_z;           // thigh centre relative to hip2
  double ankle_z;           // ankle centre relative to the shank
  double elbow_y;           // elbow relative to the upper arm
  double toe_length;        // 0: no toes
};
constexpr std::array<TypeOffsets, kRobotTypeCount> kTypeOffsets{{
    {0.055, -0.04, -0.055, 0.07, 0},
    {0.055, -0.05832, -0.07332, 0.10664, 0},
    {0.055, -0.04, -0.055, 0.07, 0},
    {0.072954143, -0.067868424, -0.082868424, 0.125736848, 0},
    {0.055, -0.04, -0.055, 0.07, 0.035517656},
}};

constexpr double kFootLength = 0.16;
constexpr double kFootMass = 0.2;
constexpr double kAxisDiag = 0.7071;  // as written in naoleg.rsg; normalised below

constexpr std::array<std::string_view, kRobotTypeCount> kBodyMeshes{
    "models/naobody0.obj", "models/naobody1.obj", "models/naobody2.obj", "models/naobody3.obj",
    "models/naobody4.obj"};
constexpr std::array<std::string_view, kRobotTypeCount> kRUpperArmMeshes{
    "models/rupperarm0.obj", "models/rupperarm1.obj", "models/rupperarm2.obj",
    "models/rupperarm3.obj", "models/rupperarm4.obj"};
constexpr std::array<std::string_view, kRobotTypeCount> kLUpperArmMeshes{
    "models/lupperarm0.obj", "models/lupperarm1.obj", "models/lupperarm2.obj",
    "models/lupperarm3.obj", "models/lupperarm4.obj"};
constexpr std::array<std::string_view, kRobotTypeCount> kRShankMeshes{
    "models/rshank0.obj", "models/rshank1.obj", "models/rshank2.obj", "models/rshank3.obj",
    "models/rshank4.obj"};
constexpr std::array<std::string_view, kRobotTypeCount> kLShankMeshes{
    "models/lshank0.obj", "models/lshank1.obj", "models/lshank2.obj", "models/lshank3.obj",
    "models/lshank4.obj"};
constexpr std::array<std::string_view, kRobotTypeCount> kTypeMaterials{
    "matType0", "matType1", "matType2", "matType3", "matType4"};

Vec3 add(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// ODE normalises hinge axes; the table stores them normalised so readers need not.
Vec3 unit(Vec3 v) {
  const double s = 1.0 / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x * s, v.y * s, v.z * s};
}

Visual mesh(std::string_view model, double scale, std::array<std::string_view, 4> materials,
            bool rotated = false) {
  return {Visual::Kind::static_mesh, model, "", {scale, scale, scale}, rotated, materials};
}

Visual small_sphere(std::string_view material) {
  return {Visual::Kind::primitive, "StdUnitSphere", "", {0.01, 0.01, 0.01}, false, {material}};
}

BodySpec sphere(BodyId id, std::string_view name, Side side, double mass, Vec3 pos,
                std::string_view material) {
  return {id, name, side, Shape::sphere, {0.01, 0, 0}, mass, pos, false, std::nullopt, "", "",
          small_sphere(material)};
}

BodySpec box(BodyId id, std::string_view name, Side side, Vec3 size, double mass, Vec3 pos,
             Visual visual) {
  return {id, name, side, Shape::box, size, mass, pos, true, std::nullopt, "", "", visual};
}

void add_arm(std::array<BodySpec, kBodyCount>& out, int& n, int type, Side side) {
  const bool right = side == Side::right;
  const double lr = right ? 1.0 : -1.0;
  const auto& t = kTypeOffsets[static_cast<std::size_t>(type)];
  const Vec3 shoulder{lr * 0.098, 0, 0.075};
  const Vec3 upper = add(shoulder, {lr * 0.01, 0.02, 0});
  const Vec3 elbow = add(upper, {-lr * 0.01, t.elbow_y, 0.009});
  const Vec3 lower = add(elbow, {0, 0.05, 0});
  const auto ty = static_cast<std::size_t>(type);

  BodySpec s = sphere(right ? r_shoulder : l_shoulder, right ? "rshoulder" : "lshoulder", side,
                      0.07, shoulder, "matYellow");
  s.hinge = HingeSpec{right ? JointId::r_shoulder_pitch : JointId::l_shoulder_pitch, torso,
                      shoulder, {1, 0, 0}};
  out[static_cast<std::size_t>(n++)] = s;

  BodySpec u = box(right ? r_upper_arm : l_upper_arm, right ? "rupperarm" : "lupperarm", side,
                   {0.07, 0.08, 0.06}, 0.15, upper,
                   mesh(right ? kRUpperArmMeshes[ty] : kLUpperArmMeshes[ty], 0.07,
                        {"matTeam", kTypeMaterials[ty], "naowhite"}));
  u.hinge = HingeSpec{right ? JointId::r_shoulder_roll : JointId::l_shoulder_roll,
                      right ? r_shoulder : l_shoulder, shoulder, {0, 0, 1}};
  out[static_cast<std::size_t>(n++)] = u;

  BodySpec e = sphere(right ? r_elbow : l_elbow, right ? "relbow" : "lelbow", side, 0.035, elbow,
                      "matYellow");
  e.hinge = HingeSpec{right ? JointId::r_elbow_yaw : JointId::l_elbow_yaw,
                      right ? r_upper_arm : l_upper_arm, elbow, {0, 1, 0}};
  out[static_cast<std::size_t>(n++)] = e;

  BodySpec l = box(right ? r_lower_arm : l_lower_arm, right ? "rlowerarm" : "llowerarm", side,
                   {0.05, 0.11, 0.05}, 0.2, lower,
                   mesh(right ? "models/rlowerarm.obj" : "models/llowerarm.obj", 0.05,
                        {"matTeam", "naowhite"}));
  l.hinge = HingeSpec{right ? JointId::r_elbow_roll : JointId::l_elbow_roll,
                      right ? r_elbow : l_elbow, elbow, {0, 0, 1}};
  l.vision_part = right ? "rlowerarm" : "llowerarm";
  out[static_cast<std::size_t>(n++)] = l;
}

void add_leg(std::array<BodySpec, kBodyCount>& out, int& n, int type, Side side) {
  const bool right = side == Side::right;
  const double lr = right ? 1.0 : -1.0;
  const auto& t = kTypeOffsets[static_cast<std::size_t>(type)];
  const auto ty = static_cast<std::size_t>(type);
  const bool toes = t.toe_length > 0;
  const Vec3 hip{lr * t.hip1_x, -0.01, -0.115};
  const Vec3 thigh = add(hip, {0, 0.01, t.thigh_z});
  const Vec3 shank = add(thigh, {0, 0.005, -0.125});
  const Vec3 ankle = add(shank, {0, -0.01, t.ankle_z});
  // naolegtoe.rsg shortens the foot by the toe and moves its centre, not the ankle roll anchor.
  const double foot_length = kFootLength - t.toe_length;
  const Vec3 foot = add(ankle, {0, toes ? 0.012241 : 0.03, -0.04});
  const double toe_mass_ratio = 0.5 * t.toe_length / kFootLength;

  BodySpec h1 = sphere(right ? r_hip1 : l_hip1, right ? "rhip1" : "lhip1", side, 0.09, hip,
                       "matYellow");
  h1.hinge = HingeSpec{right ? JointId::r_hip_yaw_pitch : JointId::l_hip_yaw_pitch, torso, hip,
                       unit({-kAxisDiag, 0, lr * kAxisDiag})};
  out[static_cast<std::size_t>(n++)] = h1;

  BodySpec h2 = sphere(right ? r_hip2 : l_hip2, right ? "rhip2" : "lhip2", side, 0.125, hip,
                       "matYellow");
  h2.hinge = HingeSpec{right ? JointId::r_hip_roll : JointId::l_hip_roll, right ? r_hip1 : l_hip1,
                       hip, {0, 1, 0}};
  out[static_cast<std::size_t>(n++)] = h2;

  BodySpec th = box(right ? r_thigh : l_thigh, right ? "rthigh" : "lthigh", side,
                    {0.07, 0.07, 0.14}, 0.275, thigh,
                    right ? mesh("models/rthigh.obj", 0.07, {"matNum", "matTeam", "naowhite"})
                          : mesh("models/lthigh.obj", 0.07, {"matTeam", "naowhite"}));
  th.hinge = HingeSpec{right ? JointId::r_hip_pitch : JointId::l_hip_pitch,
                       right ? r_hip2 : l_hip2, hip, {1, 0, 0}};
  out[static_cast<std::size_t>(n++)] = th;

  BodySpec sh = box(right ? r_shank : l_shank, right ? "rshank" : "lshank", side,
                    {0.08, 0.07, 0.11}, 0.225, shank,
                    mesh(right ? kRShankMeshes[ty] : kLShankMeshes[ty], 0.08,
                         {"matTeam", kTypeMaterials[ty], "naowhite"}));
  sh.hinge = HingeSpec{right ? JointId::r_knee : JointId::l_knee, right ? r_thigh : l_thigh,
                       add(shank, {0, -0.01, 0.045}), {1, 0, 0}};
  out[static_cast<std::size_t>(n++)] = sh;

  BodySpec an = sphere(right ? r_ankle : l_ankle, right ? "rankle" : "lankle", side, 0.125, ankle,
                       "matRed");
  an.hinge = HingeSpec{right ? JointId::r_ankle_pitch : JointId::l_ankle_pitch,
                       right ? r_shank : l_shank, ankle, {1, 0, 0}};
  out[static_cast<std::size_t>(n++)] = an;

  const std::string_view foot_mesh = right ? "models/rfoot.obj" : "models/lfoot.obj";
  Visual foot_visual = mesh(foot_mesh, 0.08, {"matTeam", "naowhite"});
  foot_visual.scale.y = 0.08 * foot_length / kFootLength;
  BodySpec ft = box(right ? r_foot : l_foot, right ? "rfoot" : "lfoot", side,
                    {0.08, foot_length, 0.02}, (1 - toe_mass_ratio) * kFootMass, foot,
                    foot_visual);
  ft.hinge = HingeSpec{right ? JointId::r_ankle_roll : JointId::l_ankle_roll,
                       right ? r_ankle : l_ankle, add(foot, {0, -0.03, 0.035}), {0, 1, 0}};
  ft.frp_name = right ? "rf" : "lf";
  ft.vision_part = right ? "rfoot" : "lfoot";
  out[static_cast<std::size_t>(n++)] = ft;

  if (!toes) return;
  const Vec3 toe = add(foot, {0, 0.5 * kFootLength, -0.005});
  // The toe reuses the foot mesh, scaled as naolegtoe.rsg writes it.
  Visual toe_visual = mesh(foot_mesh, 0.08, {"matTeam", "naowhite"});
  toe_visual.scale.y = 0.08 * t.toe_length / foot_length;
  toe_visual.scale.z = 0.08 * 0.01 / 0.02;
  BodySpec to = box(right ? r_toe : l_toe, right ? "rtoe" : "ltoe", side,
                    {0.08, t.toe_length, 0.01}, toe_mass_ratio * kFootMass, toe, toe_visual);
  to.hinge = HingeSpec{right ? JointId::r_toe : JointId::l_toe, right ? r_foot : l_foot,
                       add(toe, {0, -0.5 * t.toe_length, -0.005}), {1, 0, 0}};
  to.frp_name = right ? "rf1" : "lf1";
  out[static_cast<std::size_t>(n++)] = to;
}

struct TypeTable {
  std::array<BodySpec, kBodyCount> bodies{};
  int count = 0;
};

TypeTable build(int type) {
  TypeTable t;
  int& n = t.count;
  t.bodies[static_cast<std::size_t>(n++)] = box(
      torso, "torso", Side::centre, {0.1, 0.1, 0.18}, 1.2171, {0, 0, 0},
      mesh(kBodyMeshes[static_cast<std::size_t>(type)], 0.1,
           {"matNum", "matTeam", kTypeMaterials[static_cast<std::size_t>(type)], "naowhite"}, true));

  BodySpec neck_body{neck, "neck", Side::centre, Shape::capsule, {0.015, 0.08, 0}, 0.05,
                     {0, 0, 0.09}, true, HingeSpec{JointId::neck_yaw, torso, {0, 0, 0.09}, {0, 0, 1}},
                     "", "",
                     Visual{Visual::Kind::primitive, "StdCapsule", "0.015 0.08", {1, 1, 1}, false,
                            {"matDarkGrey"}}};
  t.bodies[static_cast<std::size_t>(n++)] = neck_body;

  BodySpec head_body{head, "head", Side::centre, Shape::sphere, {0.065, 0, 0}, 0.35,
                     {0, 0, 0.155}, true,
                     HingeSpec{JointId::head_pitch, neck, {0, 0, 0.15}, {1, 0, 0}}, "", "head",
                     mesh("models/naohead.obj", 0.1, {"matTeam", "naoblack", "naogrey", "naowhite"},
                          true)};
  t.bodies[static_cast<std::size_t>(n++)] = head_body;

  add_arm(t.bodies, n, type, Side::right);
  add_arm(t.bodies, n, type, Side::left);
  add_leg(t.bodies, n, type, Side::right);
  add_leg(t.bodies, n, type, Side::left);
  return t;
}

const std::array<TypeTable, kRobotTypeCount>& tables() {
  static const std::array<TypeTable, kRobotTypeCount> all{build(0), build(1), build(2), build(3),
                                                          build(4)};
  return all;
}

bool valid_type(int type) { return type >= 0 && type < kRobotTypeCount; }

enum class Limb { none, r_arm, l_arm, r_leg, l_leg };

Limb limb_of(BodyId id) {
  switch (id) {
    case r_upper_arm: case r_lower_arm: return Limb::r_arm;
    case l_upper_arm: case l_lower_arm: return Limb::l_arm;
    case r_thigh: case r_shank: case r_foot: case r_toe: return Limb::r_leg;
    case l_thigh: case l_shank: case l_foot: case l_toe: return Limb::l_leg;
    default: return Limb::none;
  }
}

using J = JointId;
constexpr std::array<J, 4> kRArm{J::r_shoulder_pitch, J::r_shoulder_roll, J::r_elbow_yaw,
                                 J::r_elbow_roll};
constexpr std::array<J, 4> kLArm{J::l_shoulder_pitch, J::l_shoulder_roll, J::l_elbow_yaw,
                                 J::l_elbow_roll};
constexpr std::array<J, 7> kRLeg{J::r_hip_yaw_pitch, J::r_hip_roll, J::r_hip_pitch, J::r_knee,
                                 J::r_ankle_pitch, J::r_ankle_roll, J::r_toe};
constexpr std::array<J, 7> kLLeg{J::l_hip_yaw_pitch, J::l_hip_roll, J::l_hip_pitch, J::l_knee,
                                 J::l_ankle_pitch, J::l_ankle_roll, J::l_toe};

}  // namespace

std::span<const BodySpec> bodies_of_type(int robot_type) {
  if (!valid_type(robot_type)) return {};
  const auto& t = tables()[static_cast<std::size_t>(robot_type)];
  return std::span<const BodySpec>(t.bodies).first(static_cast<std::size_t>(t.count));
}

const BodySpec* body_of_type(int robot_type, BodyId id) {
  for (const auto& b : bodies_of_type(robot_type))
    if (b.id == id) return &b;
  return nullptr;
}

BodyId child_body(JointId joint) {
  for (const auto& b : bodies_of_type(kToeRobotType))
    if (b.hinge && b.hinge->joint == joint) return b.id;
  return torso;  // unreachable: every joint moves a body of type 4
}

double total_mass_kg(int robot_type) {
  double sum = 0;
  for (const auto& b : bodies_of_type(robot_type)) sum += b.mass_kg;
  return sum;
}

bool is_self_collision_box(BodyId id) { return id == torso || limb_of(id) != Limb::none; }

bool self_collision_pair_tested(BodyId a, BodyId b) {
  if (a == b || !is_self_collision_box(a) || !is_self_collision_box(b)) return false;
  const auto excluded = [](BodyId x, BodyId y) {
    return (x == torso && (y == r_thigh || y == l_thigh)) ||
           (x == r_thigh && y == r_shank) || (x == l_thigh && y == l_shank) ||
           (x == r_shank && y == r_foot) || (x == l_shank && y == l_foot) ||
           (x == r_foot && y == r_toe) || (x == l_foot && y == l_toe);
  };
  return !excluded(a, b) && !excluded(b, a);
}

std::span<const JointId> joints_frozen_by(BodyId id, int robot_type) {
  const std::size_t leg = robot_type == kToeRobotType ? 7 : 6;
  switch (limb_of(id)) {
    case Limb::r_arm: return kRArm;
    case Limb::l_arm: return kLArm;
    case Limb::r_leg: return std::span<const JointId>(kRLeg).first(leg);
    case Limb::l_leg: return std::span<const JointId>(kLLeg).first(leg);
    case Limb::none: break;
  }
  return {};
}

}  // namespace gaitforge::nao
