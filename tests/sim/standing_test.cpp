// A type-0 NAO placed standing with zero commands (NAO_MODEL.md §3, PROTOCOL.md §6.5-§6.8).
#include <gtest/gtest.h>

#include "fixture.hpp"

namespace gaitforge::sim {
namespace {

struct Standing {
  World world;
  RobotId id;
  Standing() : id(*add_robot(world, 0)) {
    place_robot(world, id, {{-3, 0, 0.4}, -90});
    for (const auto& j : nao::joints_of_type(0)) set_joint_velocity(world, id, j.id, 0);
  }
};

TEST(SimStanding, StaysUpForTenSeconds) {
  Standing s;
  for (int k = 0; k < 500; ++k) {
    step(s.world);
    const auto t = robot_truth(s.world, s.id);
    ASSERT_GT(t.torso.rotation(2, 2), 0.999) << "tilted at step " << k;
    // Dropped 1.5 cm by the placement, it lands and settles within a second.
    if (k > 50) {
      ASSERT_NEAR(t.torso.position_m.z(), 0.3839, 5e-4) << "step " << k;
    }
  }
  const auto t = robot_truth(s.world, s.id);
  EXPECT_LT((t.torso.position_m.head<2>() - Eigen::Vector2d(-3, 0)).norm(), 1e-3);
  EXPECT_TRUE(t.asleep);  // ODE's auto-disable, as on the real server (GYR exactly 0)
}

TEST(SimStanding, RestReadingsMatchTheRecording) {
  Standing s;
  for (int k = 0; k < 300; ++k) step(s.world);
  const auto sensors = read_sensors(s.world, s.id);
  const auto rest = test::read_lines("rest.txt");
  const auto recorded = test::parse_percept(rest.back());

  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sensors.acc_m_s2[a], recorded.acc_m_s2[static_cast<std::size_t>(a)], 0.006);
    EXPECT_NEAR(sensors.gyro_deg_s[a], recorded.gyro_deg_s[static_cast<std::size_t>(a)], 0.006);
  }
  EXPECT_NEAR(sensors.acc_m_s2.z(), 9.81, 0.006);
  for (const auto& [perceptor, angle] : recorded.angle_deg)
    EXPECT_NEAR(sensors.angle_deg[static_cast<std::size_t>(nao::index(*nao::joint_by_perceptor(perceptor)))],
                angle, 0.006)
        << perceptor;

  const auto& r = sensors.frp[static_cast<std::size_t>(FrpSensor::r_foot)];
  const auto& l = sensors.frp[static_cast<std::size_t>(FrpSensor::l_foot)];
  ASSERT_TRUE(r.present);
  ASSERT_TRUE(l.present);
  EXPECT_FALSE(sensors.frp[static_cast<std::size_t>(FrpSensor::r_toe)].present);
  EXPECT_NEAR(r.force_n.z() + l.force_n.z(), 4.6071 * 9.81, 0.05);
  EXPECT_NEAR(r.force_n.z(), recorded.frp.at("rf").f[2], 0.006);
  EXPECT_NEAR(l.force_n.z(), recorded.frp.at("lf").f[2], 0.006);
  EXPECT_NEAR(r.point_m.z(), -0.01, 1e-3);  // on the sole, in the foot frame
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(l.point_m[a], recorded.frp.at("lf").c[static_cast<std::size_t>(a)], 0.006);
}

TEST(SimStanding, FreeFallReadsZeroAcceleration) {
  World world;
  const RobotId id = *add_robot(world, 0);
  step(world);
  step(world);
  EXPECT_LT(read_sensors(world, id).acc_m_s2.norm(), 1e-6);
  EXPECT_FALSE(read_sensors(world, id).frp[0].present);
}

}  // namespace
}  // namespace gaitforge::sim
