#include "gaitforge/server/beam.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gaitforge::server {
namespace {

TEST(ServerBeam, LeftTeamFrameIsGlobalAndRotZeroFacesPlusX) {
  const auto placed = beam_placement(TeamSide::left, -3.0, 0.0, 0.0, {}, FieldSettings{}, false);
  ASSERT_TRUE(placed.has_value());
  EXPECT_EQ(placed->torso_m, Eigen::Vector3d(-3.0, 0.0, 0.4));
  EXPECT_DOUBLE_EQ(placed->yaw_deg, -90.0);
}

TEST(ServerBeam, RightTeamIsMirroredAndClampedToItsOwnHalf) {
  const auto placed = beam_placement(TeamSide::right, 5.0, 30.0, 10.0, {}, FieldSettings{}, false);
  ASSERT_TRUE(placed.has_value());
  EXPECT_EQ(placed->torso_m, Eigen::Vector3d(-0.0, -10.0, 0.4));
  EXPECT_DOUBLE_EQ(placed->yaw_deg, 100.0);
}

TEST(ServerBeam, NoiseIsAddedAndNonFiniteIsDropped) {
  const auto placed =
      beam_placement(TeamSide::left, -3.0, 0.0, 0.0, {0.01, 0.03, -7.5}, FieldSettings{}, false);
  EXPECT_TRUE(placed->torso_m.isApprox(Eigen::Vector3d(-2.99, 0.03, 0.4)));
  EXPECT_DOUBLE_EQ(placed->yaw_deg, -97.5);
  EXPECT_FALSE(beam_placement(TeamSide::left, NAN, 0.0, 0.0, {}, FieldSettings{}, false));
  EXPECT_FALSE(beam_placement(TeamSide::none, -1.0, 0.0, 0.0, {}, FieldSettings{}, false));
}

TEST(ServerBeam, AnyFieldPositionSkipsTheClamp) {
  const auto placed = beam_placement(TeamSide::left, 5.0, 0.0, 0.0, {}, FieldSettings{}, true);
  EXPECT_DOUBLE_EQ(placed->torso_m.x(), 5.0);
}

}  // namespace
}  // namespace gaitforge::server
