// Simulated cycles per second on one core (docs/PERFORMANCE.md, sim section).
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>

#include "gaitforge/sim/sim.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

// A periodic gait: sinusoidal velocities on every joint so the robot never falls asleep.
void drive(World& world, RobotId robot, std::int64_t cycle) {
  const double t = static_cast<double>(cycle) * kStepS;
  for (const auto& j : nao::joints_of_type(robot_type(world, robot)))
    set_joint_velocity(world, robot, j.id, 1.5 * std::sin(2 * 3.14159265358979 * t / 0.6 + nao::index(j.id)));
}

void report(benchmark::State& state) {
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["x_real_time"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kStepS, benchmark::Counter::kIsRate);
}

void BM_OneNaoStanding(benchmark::State& state) {
  World world;
  const RobotId r = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  for (auto _ : state) step(world);
  benchmark::DoNotOptimize(robot_truth(world, r));
  report(state);
}
BENCHMARK(BM_OneNaoStanding);

void BM_OneNaoGait(benchmark::State& state) {
  World world;
  const RobotId r = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  std::int64_t k = 0;
  for (auto _ : state) {
    drive(world, r, k++);
    step(world);
  }
  report(state);
}
BENCHMARK(BM_OneNaoGait);

// The same world and gait, but only ODE's dWorldStep is timed (the rest runs untimed), by this
// thread's CPU clock, so that other processes on the machine do not count.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

void BM_OneNaoGaitWorldStepOnly(benchmark::State& state) {
  World world;
  const RobotId r = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  auto& s = world.state();
  std::int64_t k = 0;
  for (auto _ : state) {
    drive(world, r, k++);
    collide(s);
    const double start = thread_cpu_s();
    dWorldStep(s.world, kStepS);
    state.SetIterationTime(thread_cpu_s() - start);
    dJointGroupEmpty(s.contacts);
  }
  report(state);
}
BENCHMARK(BM_OneNaoGaitWorldStepOnly)->UseManualTime();

// Everything but the solver: pre-step, collisions, FRP, bookkeeping, and a vision percept every
// third cycle, for the one walking NAO.
void BM_OneNaoGaitWithSensors(benchmark::State& state) {
  World world;
  const RobotId r = *add_robot(world, 0, {{0, 0, 0.386}, 0});
  std::mt19937_64 noise(1);
  const std::array<RobotId, 1> players{r};
  std::int64_t k = 0;
  for (auto _ : state) {
    drive(world, r, k);
    step(world);
    benchmark::DoNotOptimize(read_sensors(world, r));
    if (k % 3 == 0) benchmark::DoNotOptimize(see(world, r, {players, false, true}, noise));
    ++k;
  }
  report(state);
}
BENCHMARK(BM_OneNaoGaitWithSensors);

void BM_22NaosAndBall(benchmark::State& state) {
  World world;
  std::vector<RobotId> team;
  for (int i = 0; i < kMaxRobots; ++i)
    team.push_back(*add_robot(world, i % nao::kRobotTypeCount, {{-10.0 + (i % 11) * 2.0, i < 11 ? -3.0 : 3.0, 0.4}, 0}));
  set_ball(world, {0, 0, 0.042}, {1, 0.5, 0});
  std::int64_t k = 0;
  for (auto _ : state) {
    for (const RobotId r : team) drive(world, r, k);
    step(world);
    ++k;
  }
  report(state);
}
BENCHMARK(BM_22NaosAndBall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gaitforge::sim

BENCHMARK_MAIN();
