// Same seed and commands give bit-identical states (ARCHITECTURE.md "Determinism").
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "gaitforge/sim/sim.hpp"

namespace gaitforge::sim {
namespace {

void append(std::vector<unsigned char>& out, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  out.insert(out.end(), b, b + n);
}

// Two robots walking into each other with a sinusoidal gait, a rolling ball, vision with noise.
std::vector<unsigned char> run(std::uint64_t seed) {
  World world(WorldConfig{.seed = seed});
  const RobotId a = *add_robot(world, 0, {{0, 0, 0.4}, -90});
  const RobotId b = *add_robot(world, 4, {{0.5, 0.1, 0.4}, 90});
  set_ball(world, {0.2, 0.3, 0.042}, {0.5, -0.2, 0});
  std::mt19937_64 noise(seed);
  std::vector<unsigned char> bytes;
  std::vector<Transform> poses;
  const std::array<RobotId, 2> players{a, b};
  for (int k = 0; k < 150; ++k) {
    const double t = k * kStepS;
    for (const RobotId r : players)
      for (const auto& j : nao::joints_of_type(robot_type(world, r)))
        set_joint_velocity(world, r, j.id, 2.0 * std::sin(2 * 3.14159265358979 * t + nao::index(j.id)));
    step(world);
    for (const RobotId r : players) {
      body_transforms(world, r, poses);
      for (const auto& p : poses) {
        append(bytes, p.position_m.data(), sizeof(double) * 3);
        append(bytes, p.rotation.data(), sizeof(double) * 9);
      }
      const auto s = read_sensors(world, r);
      append(bytes, s.angle_deg.data(), sizeof(double) * s.angle_deg.size());
      append(bytes, s.acc_m_s2.data(), sizeof(double) * 3);
      for (const auto& f : s.frp) append(bytes, f.force_n.data(), sizeof(double) * 3);
    }
    if (k % 3 == 0) {
      const auto v = see(world, a, {players, false, true}, noise);
      for (const auto& l : v.lines) append(bytes, &l.from, sizeof(Polar));
      for (const auto& p : v.players)
        for (const auto& part : p.parts)
          if (part) append(bytes, &*part, sizeof(Polar));
    }
    const auto bs = ball(world);
    append(bytes, bs.position_m.data(), sizeof(double) * 3);
  }
  return bytes;
}

TEST(SimDeterminism, TwoRunsGiveIdenticalBytes) {
  const auto first = run(42);
  const auto second = run(42);
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size()), 0);
  EXPECT_NE(run(43), first);  // the seed reaches the calibration offsets and the noise
}

TEST(SimDeterminism, WorldsOnTwoThreadsAtOnceGiveTheSameBytes) {
  const auto alone = run(42);
  std::vector<unsigned char> a, b;
  std::thread first([&] { a = run(42); });
  std::thread second([&] { b = run(42); });
  first.join();
  second.join();
  EXPECT_EQ(a, alone);
  EXPECT_EQ(b, alone);
}

TEST(SimDeterminism, WorldsAreIndependentValues) {
  World one;
  World two = std::move(one);
  const RobotId r = *add_robot(two, 0);
  step(two);
  World three;
  three = std::move(two);
  step(three);
  EXPECT_EQ(cycles(three), 2);
  EXPECT_NEAR(time_s(three), 0.04, 1e-12);
  EXPECT_TRUE(has_robot(three, r));
}

}  // namespace
}  // namespace gaitforge::sim
