// Replaying the real server's recorded command streams: our NAO must move as the recorded one.
// The recordings print two decimals, so a value within 0.0051 of the recorded one is an exact match
// up to the print; the tolerances below allow a little more for ODE builds that round differently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixture.hpp"

namespace gaitforge::sim {
namespace {

using test::Replay;

// Every joint angle, every cycle (deg), and the IMU (deg/s, m/s^2) and foot forces (N, m), the
// latter plus 1 % of the value, for impacts (the fall in joints.txt).
constexpr double kAngleTolDeg = 0.02;
constexpr double kImuTol = 0.05;
constexpr double kFrpTol = 0.05;
constexpr double kRelativeTol = 0.01;

void expect_matches(const Replay& r, const std::string& name) {
  ASSERT_FALSE(r.recorded.empty());
  double worst_angle = 0, worst_imu = 0, worst_frp = 0;
  // Every percept, from the first one (the fall from the spawn pose) on.
  for (std::size_t k = 0; k < r.recorded.size(); ++k) {
    const auto& rec = r.recorded[k];
    const auto& sim = r.simulated[k];
    for (const auto& [perceptor, angle] : rec.angle_deg) {
      const auto j = nao::joint_by_perceptor(perceptor);
      ASSERT_TRUE(j.has_value()) << perceptor;
      const double err = std::abs(sim.angle_deg[static_cast<std::size_t>(nao::index(*j))] - angle);
      worst_angle = std::max(worst_angle, err);
      EXPECT_LE(err, kAngleTolDeg) << name << " step " << k << " " << perceptor;
    }
    for (int a = 0; a < 3; ++a) {
      const double e = std::max(std::abs(sim.gyro_deg_s[a] - rec.gyro_deg_s[static_cast<std::size_t>(a)]),
                                std::abs(sim.acc_m_s2[a] - rec.acc_m_s2[static_cast<std::size_t>(a)]));
      worst_imu = std::max(worst_imu, e);
      const double scale = std::max(std::abs(rec.gyro_deg_s[static_cast<std::size_t>(a)]),
                                    std::abs(rec.acc_m_s2[static_cast<std::size_t>(a)]));
      EXPECT_LE(e, kImuTol + kRelativeTol * scale) << name << " step " << k << " axis " << a;
    }
    for (std::size_t f = 0; f < kFrpSensorCount; ++f) {
      const std::string frp_name(f == 0 ? "rf" : f == 1 ? "lf" : f == 2 ? "rf1" : "lf1");
      const auto it = rec.frp.find(frp_name);
      EXPECT_EQ(sim.frp[f].present, it != rec.frp.end()) << name << " step " << k << " " << frp_name;
      if (it == rec.frp.end() || !sim.frp[f].present) continue;
      for (int a = 0; a < 3; ++a) {
        const double e = std::max(std::abs(sim.frp[f].force_n[a] - it->second.f[static_cast<std::size_t>(a)]),
                                  std::abs(sim.frp[f].point_m[a] - it->second.c[static_cast<std::size_t>(a)]));
        worst_frp = std::max(worst_frp, e);
        EXPECT_LE(e, kFrpTol + kRelativeTol * std::abs(it->second.f[static_cast<std::size_t>(a)]))
            << name << " step " << k << " " << frp_name << " axis " << a;
      }
    }
  }
  ::testing::Test::RecordProperty("worst_angle_deg", std::to_string(worst_angle));
  ::testing::Test::RecordProperty("worst_imu", std::to_string(worst_imu));
  ::testing::Test::RecordProperty("worst_frp", std::to_string(worst_frp));
}

// joints.txt: (lle4 -1), (lle3 1), (lae1 -2), (he1 3), (rle2 0.5), (lle4 8), 20 cycles each,
// including the robot falling over and the knee bouncing in its stop.
TEST(SimReplay, JointStepsMatchTheRecording) {
  const Replay r = test::replay_recording("joints", 0);
  ASSERT_EQ(r.recorded.size(), 421u);
  expect_matches(r, "joints");
}

// rest.txt's first percepts: the fall from the spawn pose, the stop at init, the fall from the
// line-up place, the beam and the landing, exact up to the printed two decimals.
TEST(SimReplay, SpawnInitAndBeamReadTheRecordedAccelerationEveryCycle) {
  const Replay r = test::replay_recording("rest", 0);
  ASSERT_GE(r.recorded.size(), 12u);
  double largest = 0;
  for (std::size_t k = 0; k < 12; ++k) {
    for (int a = 0; a < 3; ++a) {
      const auto axis = static_cast<std::size_t>(a);
      EXPECT_NEAR(r.simulated[k].acc_m_s2[a], r.recorded[k].acc_m_s2[axis], 0.0051) << "percept " << k + 1;
      EXPECT_NEAR(r.simulated[k].gyro_deg_s[a], r.recorded[k].gyro_deg_s[axis], 0.0051) << "percept " << k + 1;
      largest = std::max(largest, std::abs(r.recorded[k].acc_m_s2[axis]));
    }
  }
  EXPECT_GT(largest, 2 * kGravityM_s2);  // the stops and the landing are among them
}

TEST(SimReplay, RestMatchesTheRecording) { expect_matches(test::replay_recording("rest", 0), "rest"); }

TEST(SimReplay, VelocityStepMovesAsRecorded) {
  const Replay r = test::replay_recording("joints", 0);
  const auto knee = static_cast<std::size_t>(nao::index(nao::JointId::l_knee));
  // (lle4 -1) acts in steps 63..82: 1 rad/s = 1.146 deg per cycle.
  for (std::size_t k = 63; k < 83; ++k) {
    const double moved = r.simulated[k].angle_deg[knee] - r.simulated[k - 1].angle_deg[knee];
    EXPECT_NEAR(moved, -1.146, 0.01) << k;
  }
  // (lle4 8) is clamped to 6.13954 rad/s: 7.04 deg per cycle, never faster, until the stop at +1.
  double fastest = 0;
  for (std::size_t k = 362; k < r.simulated.size(); ++k)
    fastest = std::max(fastest, std::abs(r.simulated[k].angle_deg[knee] - r.simulated[k - 1].angle_deg[knee]));
  EXPECT_NEAR(r.simulated[363].angle_deg[knee] - r.simulated[362].angle_deg[knee], 7.035, 0.01);
  EXPECT_LE(fastest, nao::kMaxSpeedRadS * kStepS * 180 / 3.14159265358979 + 1e-3);
  EXPECT_GT(r.simulated[366].angle_deg[knee], 1.0);  // past the stop at +1 ...
  EXPECT_LT(r.simulated[367].angle_deg[knee], r.simulated[366].angle_deg[knee]);  // ... bounced back
}

class SimReplayTypes : public ::testing::TestWithParam<int> {};

TEST_P(SimReplayTypes, KneeStepMatchesTheRecording) {
  const int type = GetParam();
  const Replay r = test::replay_recording("hetero_type" + std::to_string(type), type);
  ASSERT_EQ(r.recorded.size(), 101u);
  if (type == 4) {
    EXPECT_EQ(r.recorded.back().angle_deg.count("llj7"), 1u);
    EXPECT_EQ(r.recorded.back().angle_deg.size(), 24u);
  }
  expect_matches(r, "hetero_type" + std::to_string(type));
}

INSTANTIATE_TEST_SUITE_P(AllTypes, SimReplayTypes, ::testing::Range(0, nao::kRobotTypeCount));

}  // namespace
}  // namespace gaitforge::sim
