// Same seed and commands give bit-identical states (ARCHITECTURE.md "Determinism"), and the
// same states as the commit that set kScenarioHash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "fnv1a.hpp"
#include "gaitforge/sim/sim.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

void append(std::vector<unsigned char>& out, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  out.insert(out.end(), b, b + n);
}

// Every body's linear and angular velocity (ODE's own, not in the public API).
void append_velocities(std::vector<unsigned char>& out, const World& world, RobotId robot) {
  static_assert(sizeof(dReal) == sizeof(double), "Debian's ODE is built in double precision");
  for (const auto& part : robot_ref(world.state(), robot).parts) {
    append(out, dBodyGetLinearVel(part.body), sizeof(dReal) * 3);
    append(out, dBodyGetAngularVel(part.body), sizeof(dReal) * 3);
  }
}

// Two robots walking into each other with a sinusoidal gait, a rolling ball, vision with noise:
// per step, every body's pose and velocities, the sensors, every third step a noisy vision
// percept, and the ball's state.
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
      append_velocities(bytes, world, r);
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
    append(bytes, bs.rotation.data(), sizeof(double) * 9);
    append(bytes, bs.velocity_m_s.data(), sizeof(double) * 3);
    append(bytes, bs.angular_velocity_rad_s.data(), sizeof(double) * 3);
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

// The fixed-value guard: the scenario's 150 steps hash to what they hashed when kScenarioHash was
// set. A commit that changes a trajectory on purpose sets the printed value here and says why in
// its message (tests/README.md). Floating point is reproducible for one machine type, compiler
// and ODE build: the value holds for x86-64 (SSE2, no FMA contraction), Debian 12's GCC and its
// double-precision libode8 0.16.2, at any optimisation level (the ASan build is -O0).
constexpr std::uint64_t kScenarioHash = 0xf0579c8aa7ea91beull;

TEST(SimDeterminism, TheScenarioHashesToTheFixedValue) {
  ASSERT_EQ(gaitforge::testing::fnv1a("a"), 0xaf63dc4c8601ec8cull);  // FNV-1a 64's published vector
  const auto bytes = run(42);
  const std::uint64_t hash = gaitforge::testing::fnv1a(bytes.data(), bytes.size());
  EXPECT_EQ(hash, kScenarioHash) << "the trajectory changed: its hash is now "
                                 << gaitforge::testing::hash_literal(hash);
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
