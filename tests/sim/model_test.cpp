// The NAO as built in ODE equals NAO_MODEL.md's tables (§3, §4.2, §6). The expected numbers are
// typed from the spec; the actual ones are read back from the ODE bodies, geoms and joints.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaitforge/nao/bodies.hpp"
#include "gaitforge/sim/sim.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

using B = nao::BodyId;
using J = nao::JointId;

constexpr double kTol = 1e-9;

// A robot built with its torso at the origin so world positions are torso-relative.
struct Built {
  World world;
  RobotId id;
  explicit Built(int type) : world(), id(*add_robot(world, type, {{0, 0, 0}, 0})) {}
  const Robot& robot() const { return robot_ref(world.state(), id); }
  const Part& part(B body) const {
    for (const auto& p : robot().parts)
      if (p.id == body) return p;
    throw std::logic_error("no such body");
  }
  Eigen::Vector3d position(B body) const { return to_eigen(dBodyGetPosition(part(body).body)); }
  double mass(B body) const {
    dMass m;
    dBodyGetMass(part(body).body, &m);
    return m.mass;
  }
  dJointID joint(J j) const { return robot().hinges[static_cast<std::size_t>(nao::index(j))].joint; }
  Eigen::Vector3d anchor(J j) const {
    dVector3 a;
    dJointGetHingeAnchor(joint(j), a);
    return to_eigen(a);
  }
  Eigen::Vector3d axis(J j) const {
    dVector3 a;
    dJointGetHingeAxis(joint(j), a);
    return to_eigen(a);
  }
};

struct BodyRow {
  B body;
  double mass;
  Eigen::Vector3d position;
  bool collider;
};

// NAO_MODEL.md §3 (right side; left mirrored in x).
const std::vector<BodyRow> kType0Bodies{
    {B::torso, 1.2171, {0, 0, 0}, true},
    {B::neck, 0.05, {0, 0, 0.09}, true},
    {B::head, 0.35, {0, 0, 0.155}, true},
    {B::r_shoulder, 0.07, {0.098, 0, 0.075}, false},
    {B::r_upper_arm, 0.15, {0.108, 0.02, 0.075}, true},
    {B::r_elbow, 0.035, {0.098, 0.09, 0.084}, false},
    {B::r_lower_arm, 0.2, {0.098, 0.14, 0.084}, true},
    {B::r_hip1, 0.09, {0.055, -0.01, -0.115}, false},
    {B::r_hip2, 0.125, {0.055, -0.01, -0.115}, false},
    {B::r_thigh, 0.275, {0.055, 0, -0.155}, true},
    {B::r_shank, 0.225, {0.055, 0.005, -0.28}, true},
    {B::r_ankle, 0.125, {0.055, -0.005, -0.335}, false},
    {B::r_foot, 0.2, {0.055, 0.025, -0.375}, true},
};

B mirror(B b) {
  const int i = nao::body_index(b);
  if (b >= B::r_shoulder && b <= B::r_lower_arm) return static_cast<B>(i + 4);
  if (b >= B::r_hip1 && b <= B::r_toe) return static_cast<B>(i + 7);
  return b;
}

TEST(SimModel, Type0BodiesAsInTheSpec) {
  const Built r(0);
  for (const auto& row : kType0Bodies) {
    for (const bool left : {false, true}) {
      const B b = left ? mirror(row.body) : row.body;
      if (left && b == row.body) continue;
      Eigen::Vector3d expected = row.position;
      if (left) expected.x() = -expected.x();
      EXPECT_NEAR(r.mass(b), row.mass, kTol) << nao::body_index(b);
      EXPECT_LT((r.position(b) - expected).norm(), kTol) << nao::body_index(b);
      EXPECT_EQ(r.part(b).geom != nullptr, row.collider) << nao::body_index(b);
    }
  }
}

TEST(SimModel, ShapesAndSizesAsInTheSpec) {
  const Built r(0);
  const auto box = [&](B b) {
    dVector3 l;
    dGeomBoxGetLengths(r.part(b).geom, l);
    return to_eigen(l);
  };
  EXPECT_LT((box(B::torso) - Eigen::Vector3d(0.1, 0.1, 0.18)).norm(), kTol);
  EXPECT_LT((box(B::r_upper_arm) - Eigen::Vector3d(0.07, 0.08, 0.06)).norm(), kTol);
  EXPECT_LT((box(B::l_lower_arm) - Eigen::Vector3d(0.05, 0.11, 0.05)).norm(), kTol);
  EXPECT_LT((box(B::r_thigh) - Eigen::Vector3d(0.07, 0.07, 0.14)).norm(), kTol);
  EXPECT_LT((box(B::l_shank) - Eigen::Vector3d(0.08, 0.07, 0.11)).norm(), kTol);
  EXPECT_LT((box(B::r_foot) - Eigen::Vector3d(0.08, 0.16, 0.02)).norm(), kTol);
  EXPECT_EQ(dGeomGetClass(r.part(B::head).geom), dSphereClass);
  EXPECT_NEAR(dGeomSphereGetRadius(r.part(B::head).geom), 0.065, kTol);
  dReal radius = 0, length = 0;
  dGeomCapsuleGetParams(r.part(B::neck).geom, &radius, &length);
  EXPECT_NEAR(radius, 0.015, kTol);
  EXPECT_NEAR(length, 0.08, kTol);
}

struct JointRow {
  J joint;
  B child;
  B parent;
  Eigen::Vector3d anchor;  // right side
  Eigen::Vector3d axis;
  double low_deg, high_deg;
};

// NAO_MODEL.md §4.2, right side and the centre joints.
const std::vector<JointRow> kType0Joints{
    {J::neck_yaw, B::neck, B::torso, {0, 0, 0.09}, {0, 0, 1}, -120, 120},
    {J::head_pitch, B::head, B::neck, {0, 0, 0.15}, {1, 0, 0}, -45, 45},
    {J::r_shoulder_pitch, B::r_shoulder, B::torso, {0.098, 0, 0.075}, {1, 0, 0}, -120, 120},
    {J::r_shoulder_roll, B::r_upper_arm, B::r_shoulder, {0.098, 0, 0.075}, {0, 0, 1}, -95, 1},
    {J::r_elbow_yaw, B::r_elbow, B::r_upper_arm, {0.098, 0.09, 0.084}, {0, 1, 0}, -120, 120},
    {J::r_elbow_roll, B::r_lower_arm, B::r_elbow, {0.098, 0.09, 0.084}, {0, 0, 1}, -1, 90},
    {J::r_hip_yaw_pitch, B::r_hip1, B::torso, {0.055, -0.01, -0.115},
     Eigen::Vector3d(-1, 0, 1).normalized(), -90, 1},
    {J::r_hip_roll, B::r_hip2, B::r_hip1, {0.055, -0.01, -0.115}, {0, 1, 0}, -45, 25},
    {J::r_hip_pitch, B::r_thigh, B::r_hip2, {0.055, -0.01, -0.115}, {1, 0, 0}, -25, 100},
    {J::r_knee, B::r_shank, B::r_thigh, {0.055, -0.005, -0.235}, {1, 0, 0}, -130, 1},
    {J::r_ankle_pitch, B::r_ankle, B::r_shank, {0.055, -0.005, -0.335}, {1, 0, 0}, -45, 75},
    {J::r_ankle_roll, B::r_foot, B::r_ankle, {0.055, -0.005, -0.34}, {0, 1, 0}, -25, 45},
};

TEST(SimModel, Type0HingesAsInTheSpec) {
  const Built r(0);
  for (const auto& row : kType0Joints) {
    const dJointID j = r.joint(row.joint);
    ASSERT_NE(j, nullptr);
    EXPECT_EQ(dJointGetBody(j, 0), r.part(row.child).body) << nao::joint(row.joint).perceptor;
    EXPECT_EQ(dJointGetBody(j, 1), r.part(row.parent).body) << nao::joint(row.joint).perceptor;
    EXPECT_LT((r.anchor(row.joint) - row.anchor).norm(), 1e-9) << nao::joint(row.joint).perceptor;
    EXPECT_LT((r.axis(row.joint) - row.axis).norm(), 1e-9) << nao::joint(row.joint).perceptor;
    EXPECT_NEAR(dJointGetHingeParam(j, dParamLoStop) * 180 / std::numbers::pi, row.low_deg, 1e-5);
    EXPECT_NEAR(dJointGetHingeParam(j, dParamHiStop) * 180 / std::numbers::pi, row.high_deg, 1e-5);
    EXPECT_DOUBLE_EQ(dJointGetHingeParam(j, dParamFMax), 10);
    EXPECT_DOUBLE_EQ(dJointGetHingeParam(j, dParamCFM), 1e-8);
    EXPECT_DOUBLE_EQ(dJointGetHingeParam(j, dParamStopCFM), 1e-8);
    EXPECT_DOUBLE_EQ(dJointGetHingeParam(j, dParamStopERP), 0.8);
    EXPECT_DOUBLE_EQ(dJointGetHingeParam(j, dParamBounce), 1);
    EXPECT_DOUBLE_EQ(dJointGetHingeParam(j, dParamFudgeFactor), 1e-5);
  }
  // Mirrored left side: the hip yaw-pitch axis and the asymmetric ranges.
  EXPECT_LT((r.axis(J::l_hip_yaw_pitch) - Eigen::Vector3d(-1, 0, -1).normalized()).norm(), 1e-9);
  EXPECT_LT((r.anchor(J::l_knee) - Eigen::Vector3d(-0.055, -0.005, -0.235)).norm(), 1e-9);
  EXPECT_NEAR(dJointGetHingeParam(r.joint(J::l_ankle_roll), dParamLoStop) * 180 / std::numbers::pi, -45, 1e-5);
  EXPECT_NEAR(dJointGetHingeParam(r.joint(J::l_shoulder_roll), dParamHiStop) * 180 / std::numbers::pi, 95, 1e-5);
  EXPECT_EQ(r.joint(J::l_toe), nullptr);
}

TEST(SimModel, EveryTypeWeighs46071Grams) {
  for (int type = 0; type < nao::kRobotTypeCount; ++type) {
    const Built r(type);
    double sum = 0;
    for (const auto& p : r.robot().parts) {
      dMass m;
      dBodyGetMass(p.body, &m);
      sum += m.mass;
    }
    EXPECT_NEAR(sum, 4.6071, 1e-9) << "type " << type;
    EXPECT_NEAR(nao::total_mass_kg(type), 4.6071, 1e-9) << "type " << type;
    EXPECT_EQ(r.robot().parts.size(), type == 4 ? 25u : 23u);
  }
}

TEST(SimModel, TypeLengthsAsInTheSpec) {
  // NAO_MODEL.md §6, derived z positions and arm y positions, right side.
  struct Row {
    int type;
    double thigh_z, knee_z, ankle_z, foot_z, hip_x, elbow_y, lower_arm_y;
  };
  for (const Row& row : {Row{1, -0.17332, -0.25332, -0.37164, -0.41164, 0.055, 0.12664, 0.17664},
                         Row{3, -0.182868, -0.262868, -0.390737, -0.430737, 0.072954, 0.145737, 0.195737},
                         Row{2, -0.155, -0.235, -0.335, -0.375, 0.055, 0.09, 0.14}}) {
    const Built r(row.type);
    EXPECT_NEAR(r.position(B::r_thigh).z(), row.thigh_z, 1e-6) << row.type;
    EXPECT_NEAR(r.anchor(J::r_knee).z(), row.knee_z, 1e-6) << row.type;
    EXPECT_NEAR(r.anchor(J::r_ankle_pitch).z(), row.ankle_z, 1e-6) << row.type;
    EXPECT_NEAR(r.position(B::r_foot).z(), row.foot_z, 1e-6) << row.type;
    EXPECT_NEAR(r.anchor(J::r_hip_pitch).x(), row.hip_x, 1e-6) << row.type;
    EXPECT_NEAR(r.anchor(J::r_hip_pitch).z(), -0.115, 1e-9) << row.type;
    EXPECT_NEAR(r.position(B::r_elbow).y(), row.elbow_y, 1e-6) << row.type;
    EXPECT_NEAR(r.position(B::l_lower_arm).y(), row.lower_arm_y, 1e-6) << row.type;
  }
}

TEST(SimModel, Type2AnkleSpeedsAndType4Toes) {
  const Built r2(2);
  const auto& h2 = r2.robot().hinges;
  EXPECT_FLOAT_EQ(h2[static_cast<std::size_t>(nao::index(J::l_ankle_pitch))].max_speed_rad_s, 8.80667f);
  EXPECT_FLOAT_EQ(h2[static_cast<std::size_t>(nao::index(J::r_ankle_roll))].max_speed_rad_s, 3.47234f);

  // NAO_MODEL.md §6, type 4 foot and toe.
  const Built r(4);
  dVector3 foot, toe;
  dGeomBoxGetLengths(r.part(B::r_foot).geom, foot);
  dGeomBoxGetLengths(r.part(B::l_toe).geom, toe);
  EXPECT_NEAR(foot[1], 0.124482, 1e-6);
  EXPECT_NEAR(toe[1], 0.035518, 1e-6);
  EXPECT_NEAR(toe[2], 0.01, 1e-12);
  // The spec prints six digits of 0.2 (1 - 0.5 ToeLength / 0.16) and its complement.
  EXPECT_NEAR(r.mass(B::r_foot), 0.1778, 1e-5);
  EXPECT_NEAR(r.mass(B::l_toe), 0.0222, 1e-5);
  EXPECT_LT((r.position(B::r_foot) - r.position(B::r_ankle) - Eigen::Vector3d(0, 0.012241, -0.04)).norm(), 1e-6);
  EXPECT_LT((r.position(B::r_toe) - r.position(B::r_foot) - Eigen::Vector3d(0, 0.08, -0.005)).norm(), 1e-9);
  EXPECT_LT((r.anchor(J::r_toe) - Eigen::Vector3d(0.055, 0.0695, -0.385)).norm(), 1e-4);
  EXPECT_LT((r.axis(J::l_toe) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-9);
  EXPECT_NEAR(dJointGetHingeParam(r.joint(J::r_toe), dParamHiStop) * 180 / std::numbers::pi, 70, 1e-5);
  // The ankle roll anchor stays 3 cm behind the (moved) foot centre: 1.78 cm behind the ankle.
  EXPECT_NEAR(r.anchor(J::r_ankle_roll).y() - r.anchor(J::r_ankle_pitch).y(), -0.017759, 1e-6);
}

TEST(SimModel, SpawnPoseAndGroundClearance) {
  World world;
  const RobotId id = *add_robot(world, 0);
  const auto truth = robot_truth(world, id);
  EXPECT_LT((truth.torso.position_m - Eigen::Vector3d(0, -1, 1.5)).norm(), 1e-12);
  EXPECT_TRUE(truth.torso.rotation.isIdentity(1e-12));
  // The sole is 0.385 m below the torso centre.
  EXPECT_NEAR(truth.r_foot_m.z() - 0.01, 1.5 - 0.385, 1e-9);
}

TEST(SimModel, SelfCollisionAndFreezeTables) {
  EXPECT_FALSE(nao::self_collision_pair_tested(B::torso, B::r_thigh));
  EXPECT_FALSE(nao::self_collision_pair_tested(B::l_shank, B::l_thigh));
  EXPECT_FALSE(nao::self_collision_pair_tested(B::r_foot, B::r_toe));
  EXPECT_FALSE(nao::self_collision_pair_tested(B::head, B::r_lower_arm));
  EXPECT_TRUE(nao::self_collision_pair_tested(B::r_upper_arm, B::r_lower_arm));
  EXPECT_TRUE(nao::self_collision_pair_tested(B::torso, B::l_lower_arm));
  EXPECT_TRUE(nao::self_collision_pair_tested(B::r_foot, B::l_foot));
  EXPECT_TRUE(nao::self_collision_pair_tested(B::r_thigh, B::l_thigh));
  EXPECT_EQ(nao::joints_frozen_by(B::torso, 0).size(), 0u);
  EXPECT_EQ(nao::joints_frozen_by(B::l_lower_arm, 0).size(), 4u);
  EXPECT_EQ(nao::joints_frozen_by(B::r_foot, 0).size(), 6u);
  EXPECT_EQ(nao::joints_frozen_by(B::r_toe, 4).size(), 7u);
  EXPECT_EQ(nao::joints_frozen_by(B::r_shank, 4).back(), J::r_toe);
  for (const auto& j : nao::joints_of_type(4))
    EXPECT_EQ(nao::body_of_type(4, nao::child_body(j.id))->hinge->joint, j.id);
}

TEST(SimModel, MonitorVisualsOfTheRecording) {
  // Names, scales and materials as fixtures/rcssserver3d-0.7.3/monitor.txt shows them (type 0).
  const auto* torso = nao::body_of_type(0, B::torso);
  EXPECT_EQ(torso->visual.model, "models/naobody0.obj");
  EXPECT_TRUE(torso->visual.mesh_rotated);
  EXPECT_EQ(torso->visual.materials[2], "matType0");
  EXPECT_EQ(nao::body_of_type(3, B::l_shank)->visual.model, "models/lshank3.obj");
  EXPECT_EQ(nao::body_of_type(0, B::neck)->visual.model_args, "0.015 0.08");
  EXPECT_EQ(nao::body_of_type(0, B::r_ankle)->visual.materials[0], "matRed");
  EXPECT_EQ(nao::body_of_type(0, B::r_thigh)->visual.materials[0], "matNum");
  EXPECT_EQ(nao::body_of_type(0, B::l_thigh)->visual.materials[0], "matTeam");
  EXPECT_DOUBLE_EQ(nao::body_of_type(0, B::r_foot)->visual.scale.y, 0.08);
  const auto bodies = nao::bodies_of_type(0);
  ASSERT_EQ(bodies.size(), 23u);
  EXPECT_EQ(bodies[4].name, "rupperarm");
  EXPECT_EQ(bodies[11].name, "rhip1");
  EXPECT_EQ(bodies[22].name, "lfoot");
  EXPECT_EQ(nao::bodies_of_type(4)[17].name, "rtoe");
  EXPECT_TRUE(nao::bodies_of_type(5).empty());
}

}  // namespace
}  // namespace gaitforge::sim
