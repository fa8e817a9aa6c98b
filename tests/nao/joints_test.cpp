#include "gaitforge/nao/joints.hpp"
#include "gaitforge/nao/paper_walk.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace nao = gaitforge::nao;

TEST(NaoJoints, TypesHaveTheirJointCounts) {
  for (int type = 0; type < nao::kRobotTypeCount; ++type)
    EXPECT_EQ(nao::joints_of_type(type).size(), type == 4 ? 24u : 22u) << "type " << type;
}

TEST(NaoJoints, NamesAreUniqueAndLookUpBothWays) {
  std::set<std::string> names;
  for (const auto& j : nao::all_joints()) {
    EXPECT_TRUE(names.insert(std::string(j.perceptor)).second) << j.perceptor;
    EXPECT_TRUE(names.insert(std::string(j.effector)).second) << j.effector;
    EXPECT_EQ(nao::joint_by_perceptor(j.perceptor), j.id);
    EXPECT_EQ(nao::joint_by_effector(j.effector), j.id);
  }
  EXPECT_FALSE(nao::joint_by_effector("lle8").has_value());
}

TEST(NaoJoints, ZeroPoseIsStrictlyInsideEveryRange) {
  // NAO_MODEL.md §4.4: every range contains 0 with at least 1 degree to spare.
  for (const auto& j : nao::all_joints()) {
    EXPECT_LE(j.low_deg, -1.0) << j.perceptor;
    EXPECT_GE(j.high_deg, 1.0) << j.perceptor;
  }
}

TEST(NaoJoints, MirroredRangesOfTheSpec) {
  EXPECT_DOUBLE_EQ(nao::joint(nao::JointId::l_hip_roll).low_deg, -25);
  EXPECT_DOUBLE_EQ(nao::joint(nao::JointId::l_hip_roll).high_deg, 45);
  EXPECT_DOUBLE_EQ(nao::joint(nao::JointId::r_hip_roll).low_deg, -45);
  EXPECT_DOUBLE_EQ(nao::joint(nao::JointId::l_ankle_roll).low_deg, -45);
  EXPECT_DOUBLE_EQ(nao::joint(nao::JointId::r_ankle_roll).high_deg, 45);
  EXPECT_DOUBLE_EQ(nao::joint(nao::JointId::l_knee).low_deg, -130);
}

TEST(NaoJoints, SpeedClampPerType) {
  // The scene files' 351.77 deg/s for all but the ankles, which take the type table's values.
  EXPECT_NEAR(nao::max_speed_rad_s(nao::JointId::l_knee, 0), 6.1395447, 1e-7);
  EXPECT_DOUBLE_EQ(nao::max_speed_rad_s(nao::JointId::neck_yaw, 2), nao::kMaxSpeedRadS);
  EXPECT_DOUBLE_EQ(nao::max_speed_rad_s(nao::JointId::l_toe, 4), nao::kMaxSpeedRadS);
  EXPECT_DOUBLE_EQ(nao::max_speed_rad_s(nao::JointId::l_ankle_pitch, 0), 6.1395);
  EXPECT_DOUBLE_EQ(nao::max_speed_rad_s(nao::JointId::l_ankle_pitch, 2), 8.80667);
  EXPECT_DOUBLE_EQ(nao::max_speed_rad_s(nao::JointId::r_ankle_roll, 2), 3.47234);
  EXPECT_DOUBLE_EQ(nao::max_speed_rad_s(nao::JointId::r_ankle_roll, 3), 6.1395);
}

TEST(NaoPaperWalk, SixLeftJointsWithPitchRule) {
  int pitch = 0;
  for (const auto& p : nao::kPaperJoints) {
    EXPECT_EQ(nao::joint(p.left).side, nao::Side::left);
    EXPECT_EQ(nao::joint(p.right).side, nao::Side::right);
    EXPECT_EQ(nao::joint(p.left).axis, nao::joint(p.right).axis);
    EXPECT_EQ(p.right_adds_pi, nao::joint(p.left).axis == nao::Axis::x_right) << p.paper_name;
    pitch += p.right_adds_pi;
  }
  EXPECT_EQ(pitch, 4);
  EXPECT_EQ(nao::kPaperGeneCount, 19);
}
