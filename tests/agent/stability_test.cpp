// ZMP, centre of pressure and support polygon with known inputs.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/agent/foot_support.hpp"
#include "gaitforge/agent/support_polygon.hpp"
#include "gaitforge/agent/zmp_filter.hpp"
#include "gaitforge/nao/bodies.hpp"

namespace gaitforge::agent {
namespace {

std::vector<Eigen::Vector2d> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(AgentSupportPolygon, SignedDistanceIsPositiveInsideARectangleAndNegativeOutside) {
  const std::vector<Eigen::Vector2d> hull = convex_hull(rectangle(0.0, 0.0, 0.16, 0.08));
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(signed_distance_m({0.08, 0.04}, hull), 0.04, 1e-12);   // the centre: half the width
  EXPECT_NEAR(signed_distance_m({0.15, 0.04}, hull), 0.01, 1e-12);   // near the front edge
  EXPECT_NEAR(signed_distance_m({0.20, 0.04}, hull), -0.04, 1e-12);  // ahead of it
  EXPECT_NEAR(signed_distance_m({0.19, 0.12}, hull), -0.05, 1e-12);  // off a corner: 3-4-5
  EXPECT_NEAR(signed_distance_m({0.16, 0.02}, hull), 0.0, 1e-12);    // on the edge
  EXPECT_TRUE(std::isnan(signed_distance_m({0.0, 0.0}, std::vector<Eigen::Vector2d>{})));
  // A degenerate hull is a segment: never inside.
  const std::vector<Eigen::Vector2d> segment = convex_hull(std::vector<Eigen::Vector2d>{{0, 0}, {1, 0}, {0.5, 0}});
  ASSERT_EQ(segment.size(), 2u);
  EXPECT_NEAR(signed_distance_m({0.5, 0.0}, segment), 0.0, 1e-12);
  EXPECT_NEAR(signed_distance_m({0.5, 0.3}, segment), -0.3, 1e-12);
}

TEST(AgentSupportPolygon, TwoFeetMakeOneHullAndThePointBetweenThemIsInside) {
  // Two soles 0.08 wide and 0.16 long, 0.03 apart (the NAO standing), facing +x.
  std::vector<Eigen::Vector2d> corners;
  const Eigen::Vector3d size(0.16, 0.08, 0.02);
  append_sole_corners({0.0, 0.055, 0.01}, Eigen::Matrix3d::Identity(), size, corners);
  append_sole_corners({0.0, -0.055, 0.01}, Eigen::Matrix3d::Identity(), size, corners);
  const std::vector<Eigen::Vector2d> hull = convex_hull(corners);
  ASSERT_EQ(hull.size(), 4u);  // the inner corners are not on the hull
  EXPECT_NEAR(signed_distance_m({0.0, 0.0}, hull), 0.08, 1e-12);  // between the feet: half the length
  EXPECT_NEAR(signed_distance_m({0.0, 0.09}, hull), 0.005, 1e-12);
  EXPECT_NEAR(signed_distance_m({0.0, 0.12}, hull), -0.025, 1e-12);
  // One foot turned 90 deg about z: its sole now spans 0.08 in x and 0.16 in y.
  corners.clear();
  const Eigen::Matrix3d yaw90 = Eigen::Matrix3d{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
  append_sole_corners({1.0, 2.0, 0.01}, yaw90, size, corners);
  const std::vector<Eigen::Vector2d> turned = convex_hull(corners);
  EXPECT_NEAR(signed_distance_m({1.0, 2.07}, turned), 0.01, 1e-12);
  EXPECT_NEAR(signed_distance_m({1.05, 2.0}, turned), -0.01, 1e-12);
}

TEST(AgentZmpFilter, CartTableZmpOfAParabolaIsExactAtUnevenSpacing) {
  // com_x = 0.5 t^2 (acceleration 1 m/s^2), com_y = -0.2 t^2 + t, height 0.3 m.
  ZmpFilter filter(2);
  const double times[] = {0.0, 0.04, 0.06, 0.12, 0.16, 0.20};
  std::vector<ZmpSample> out;
  for (std::size_t i = 0; i < std::size(times); ++i) {
    const double t = times[i];
    if (auto zmp = filter.add(i + 1, t, {0.5 * t * t, -0.2 * t * t + t, 0.3})) out.push_back(*zmp);
  }
  ASSERT_EQ(out.size(), 2u);  // the 3rd and 4th samples have two either side
  EXPECT_EQ(out[0].frame, 3u);
  EXPECT_EQ(out[1].frame, 4u);
  for (const ZmpSample& zmp : out) {
    EXPECT_NEAR(zmp.com_acceleration_m_s2.x(), 1.0, 1e-9);
    EXPECT_NEAR(zmp.com_acceleration_m_s2.y(), -0.4, 1e-9);
    const double t = zmp.time_s;
    EXPECT_NEAR(zmp.zmp_m.x(), 0.5 * t * t - 0.3 / kGravityM_s2 * 1.0, 1e-9);
    EXPECT_NEAR(zmp.zmp_m.y(), -0.2 * t * t + t + 0.3 / kGravityM_s2 * 0.4, 1e-9);
  }
  // Still open: the last two samples; the first two never get a ZMP.
  EXPECT_FALSE(filter.awaits(2));
  EXPECT_FALSE(filter.awaits(4));
  EXPECT_TRUE(filter.awaits(5));
  EXPECT_TRUE(filter.awaits(6));
}

TEST(AgentZmpFilter, AStandingClockReplacesTheSampleAndABackwardsOneStartsAfresh) {
  ZmpFilter filter(1);
  EXPECT_FALSE(filter.add(1, 0.0, {5.0, 0.0, 0.3}));
  EXPECT_FALSE(filter.add(2, 0.0, {0.0, 0.0, 0.3}));  // the clock stands: frame 2 replaces frame 1
  EXPECT_FALSE(filter.add(3, 0.02, {0.0, 0.0, 0.3}));
  EXPECT_FALSE(filter.awaits(2));  // the first sample has no past
  EXPECT_TRUE(filter.awaits(3));
  const std::optional<ZmpSample> zmp = filter.add(4, 0.04, {0.0, 0.0, 0.3});
  ASSERT_TRUE(zmp);
  EXPECT_EQ(zmp->frame, 3u);
  EXPECT_EQ(zmp->zmp_m, Eigen::Vector2d(0.0, 0.0));  // frame 1's 5 m is gone
  EXPECT_FALSE(filter.add(5, 0.0, {0.0, 0.0, 0.3}));  // a new trial's clock
  EXPECT_FALSE(filter.awaits(4));
}

// A robot standing in the zero pose at the origin, facing +x, both soles flat on the ground.
RobotPose standing_robot() {
  RobotPose robot;
  // Body frame: x right, y forward. Facing +x: the body's forward axis is world +x, its right -y.
  const Eigen::Matrix3d facing_x = Eigen::Matrix3d{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
  for (const nao::BodySpec& spec : nao::bodies_of_type(0)) {
    const Eigen::Vector3d local(spec.position_m.x, spec.position_m.y, spec.position_m.z + 0.385);
    robot.bodies.push_back({facing_x * local, facing_x});
  }
  return robot;
}

TEST(AgentFootSupport, TwoLoadedFeetGiveTheWeightTheCentreOfPressureAndTheirHull) {
  const std::vector<protocol::ForceResistance> pressures = {
      {"rf", {0.0, 0.01, -0.01}, {0.0, 0.0, 20.0}},
      {"lf", {0.0, -0.01, -0.01}, {0.0, 0.0, 30.0}},
  };
  const FootSupport support = foot_support(0, standing_robot(), pressures);
  ASSERT_TRUE(support.l_foot_force_n && support.r_foot_force_n);
  EXPECT_NEAR(*support.l_foot_force_n, 30.0, 1e-12);
  EXPECT_NEAR(*support.r_foot_force_n, 20.0, 1e-12);
  EXPECT_NEAR(*support.l_foot_yaw_deg, 0.0, 1e-12);
  // Feet centres at x = 0.025 (ahead), y = +-0.055 (left +y); the points 1 cm ahead / behind.
  ASSERT_TRUE(support.centre_of_pressure_m);
  EXPECT_NEAR(support.centre_of_pressure_m->x(), 0.025 + (20.0 * 0.01 - 30.0 * 0.01) / 50.0, 1e-12);
  EXPECT_NEAR(support.centre_of_pressure_m->y(), (30.0 * 0.055 - 20.0 * 0.055) / 50.0, 1e-12);
  ASSERT_EQ(support.polygon_m.size(), 4u);
  EXPECT_NEAR(signed_distance_m({0.025, 0.0}, support.polygon_m), 0.08, 1e-12);
  // Only the left foot loaded: its sole alone; the right foot's FRP below the support force.
  const FootSupport left = foot_support(0, standing_robot(), std::vector<protocol::ForceResistance>{
                                                                 {"lf", {0, 0, -0.01}, {0, 0, 45.0}},
                                                                 {"rf", {0, 0, -0.01}, {0, 0, 0.5}}});
  EXPECT_NEAR(*left.r_foot_force_n, 0.5, 1e-12);
  EXPECT_NEAR(signed_distance_m({0.025, 0.055}, left.polygon_m), 0.04, 1e-12);
  EXPECT_NEAR(signed_distance_m({0.025, 0.0}, left.polygon_m), -0.015, 1e-12);
  // In the air: forces 0, no centre of pressure, no polygon; without ground truth nothing.
  const FootSupport air = foot_support(0, standing_robot(), {});
  EXPECT_EQ(air.l_foot_force_n, 0.0);
  EXPECT_FALSE(air.centre_of_pressure_m);
  EXPECT_TRUE(air.polygon_m.empty());
  EXPECT_FALSE(foot_support(0, std::nullopt, pressures).l_foot_force_n);
}

TEST(AgentWalkFitness, TheSupportMarginWeightCountsOnlyHowFarTheZmpLeft) {
  TrialOutcome outcome;
  outcome.d_ball_m = 10.0;
  FitnessSettings settings;
  outcome.support_margin_min_m = -0.05;
  EXPECT_EQ(walk_fitness(outcome, settings, 15.0), 10.0);  // weight 0: the paper's fitness
  settings.support_margin_weight_per_m = 10.0;
  EXPECT_NEAR(walk_fitness(outcome, settings, 15.0), 10.5, 1e-12);
  outcome.support_margin_min_m = 0.02;  // always inside: no term
  EXPECT_EQ(walk_fitness(outcome, settings, 15.0), 10.0);
  outcome.support_margin_min_m = std::numeric_limits<double>::quiet_NaN();  // never known
  EXPECT_EQ(walk_fitness(outcome, settings, 15.0), 10.0);
}

}  // namespace
}  // namespace gaitforge::agent
