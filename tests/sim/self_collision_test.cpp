// The 0.7.3 referee's box test (WORLD.md §5.10).
#include <gtest/gtest.h>

#include "gaitforge/sim/sim.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

using B = nao::BodyId;

struct Posed {
  World world;
  RobotId id = *add_robot(world, 0, {{0, 0, 1}, 0});
  dBodyID body(B b) {
    for (auto& p : robot_ref(world.state(), id).parts)
      if (p.id == b) return p.body;
    return nullptr;
  }
  void put(B b, const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot) {
    dBodySetPosition(body(b), pos.x(), pos.y(), pos.z());
    set_rotation(body(b), rot);
  }
};

bool reported(const std::vector<SelfCollision>& v, B a, B b) {
  for (const auto& c : v)
    if ((c.a == a && c.b == b) || (c.a == b && c.b == a)) return true;
  return false;
}

Eigen::Matrix3d skew_rotation() {
  return (Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

TEST(SimSelfCollision, ZeroPoseHasNone) {
  Posed r;
  EXPECT_TRUE(self_collisions(r.world, r.id).empty());
}

TEST(SimSelfCollision, ForearmInsideTheTorsoIsReported) {
  Posed r;
  r.put(B::r_lower_arm, {0.0, 0.0, 1.0}, skew_rotation());
  const auto found = self_collisions(r.world, r.id);
  EXPECT_TRUE(reported(found, B::torso, B::r_lower_arm));
}

TEST(SimSelfCollision, ParallelEdgesHideEvenDeepOverlaps) {
  // The unnormalised cross-product axes of parallel edges are zero vectors, which the tolerance
  // always counts as separating (WORLD.md §5.10).
  Posed r;
  r.put(B::r_lower_arm, {0.0, 0.0, 1.0}, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(reported(self_collisions(r.world, r.id), B::torso, B::r_lower_arm));
}

TEST(SimSelfCollision, ShallowOverlapWithinTheToleranceIsIgnored) {
  Posed r;
  // The skewed forearm just grazing the torso's side: overlap below 4 cm.
  r.put(B::r_lower_arm, {0.08, 0.0, 1.0}, skew_rotation());
  EXPECT_FALSE(reported(self_collisions(r.world, r.id), B::torso, B::r_lower_arm));
  EXPECT_TRUE(reported(self_collisions(r.world, r.id, 0.0), B::torso, B::r_lower_arm));
}

TEST(SimSelfCollision, ExcludedPairsAreNeverReported) {
  Posed r;
  r.put(B::r_thigh, {0.0, 0.0, 1.0}, skew_rotation());
  r.put(B::r_shank, {0.0, 0.0, 1.0}, skew_rotation().transpose());
  const auto found = self_collisions(r.world, r.id);
  EXPECT_FALSE(reported(found, B::torso, B::r_thigh));
  EXPECT_FALSE(reported(found, B::r_thigh, B::r_shank));
  EXPECT_TRUE(reported(found, B::torso, B::r_shank));
}

}  // namespace
}  // namespace gaitforge::sim
