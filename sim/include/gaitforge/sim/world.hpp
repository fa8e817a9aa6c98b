// The simulated world: field, goals, walls, ball and robots in one ODE world, advanced one
// 0.02 s cycle at a time exactly as rcssserver3d 0.7.3 does it (WORLD.md §1-§4).
#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Core>

namespace gaitforge::sim {

// One physics step per cycle (WORLD.md §1).
inline constexpr double kStepS = 0.02;
inline constexpr double kGravityM_s2 = 9.81;
// 11 per team.
inline constexpr int kMaxRobots = 22;

// The solver behind step(). SimSpark uses the exact dWorldStep; dWorldQuickStep is kept
// selectable so a measured alternative can be tried, but it cannot hold this model (its
// mass-only spheres have inertias ~1e-5 kg m^2 against the torso's ~4e-3) and nothing relies on it.
enum class Solver { world_step, quick_step };

struct WorldConfig {
  // Seeds the world's own generator (vision calibration offsets, drawn once per robot).
  std::uint64_t seed = 0;
  // WORLD.md §3.1, §4 (upstream values).
  double field_length_m = 30.0;
  double field_width_m = 20.0;
  double goal_width_m = 2.1;
  double goal_depth_m = 0.6;
  double goal_height_m = 0.8;
  double ball_radius_m = 0.042;
  double ball_mass_kg = 0.026;
  bool goals = true;         // the two rectangular goals as colliders (0.7.3)
  bool border_walls = true;  // the four invisible walls around the field
  Solver solver = Solver::world_step;
  int quick_step_iterations = 20;  // only for Solver::quick_step
};

// A world value: owns the ODE world, its collision spaces, the ball and the robots. Move-only.
// ODE's process-wide initialisation is reference-counted, so worlds may be created and destroyed
// in any order and on any thread (one thread per world at a time).
// The contents are opaque; use the free functions of this library on it.
class World {
 public:
  explicit World(const WorldConfig& config = {});
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  struct State;  // defined in sim/src; not part of the API
  State& state() { return *state_; }
  const State& state() const { return *state_; }

 private:
  std::unique_ptr<State> state_;
};

const WorldConfig& config(const World& world);

// Advances the world by one cycle (kStepS), in SimSpark's order: the pending robot placements
// are already realised (place_robot acts at once); pre-step drag forces on every robot body and
// the ball; accelerometer sampling (skipped for a robot in its first step and after beam_robot);
// collision detection (at most 4 contacts per geom pair, surface mixing of WORLD.md §2); one
// solver step of kStepS; foot-pressure (FRP) accumulation from that step's contact forces; contact
// joints emptied. Motor velocities set by set_joint_velocity persist across steps.
void step(World& world);

// Steps taken since the world was created.
std::int64_t cycles(const World& world);
double time_s(const World& world);

}  // namespace gaitforge::sim
