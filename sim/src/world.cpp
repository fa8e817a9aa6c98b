#include "gaitforge/sim/world.hpp"

#include "ode_runtime.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

// WORLD.md §1 and spark.rb.
constexpr double kWorldCfm = 1e-5;
constexpr double kContactSurfaceLayerM = 0.001;

void add_static_box(World::State& s, dSpaceID space, const Eigen::Vector3d& centre,
                    const Eigen::Vector3d& size) {
  dGeomID g = dCreateBox(space, size.x(), size.y(), size.z());
  dGeomSetPosition(g, centre.x(), centre.y(), centre.z());
  auto tag = std::make_unique<GeomTag>(GeomTag{GeomKind::wall, &kDefaultSurface});
  dGeomSetData(g, tag.get());
  s.static_tags.push_back(std::move(tag));
  s.static_geoms.push_back(g);
}

// WORLD.md §3.3: the 0.7.3 rectangular goal, open only at the goal line. `side` is -1 for the
// left goal (at -x) and +1 for the right one.
void add_goal(World::State& s, double side) {
  const auto& c = s.config;
  dSpaceID space = dHashSpaceCreate(s.space);
  s.goal_spaces.push_back(space);
  const double centre_x = side * (c.field_length_m + c.goal_depth_m) / 2;
  const double z = c.goal_height_m / 2;
  constexpr double kWall = 0.04;
  const double post_y = c.goal_width_m / 2 + kWall / 2;
  for (double y : {-post_y, post_y})
    add_static_box(s, space, {centre_x, y, z}, {c.goal_depth_m, kWall, c.goal_height_m});
  add_static_box(s, space, {centre_x + side * (c.goal_depth_m / 2 - kWall / 2), 0, z},
                 {kWall, c.goal_width_m, c.goal_height_m});
  add_static_box(s, space, {centre_x, 0, c.goal_height_m + kWall / 2},
                 {c.goal_depth_m, c.goal_width_m + 2 * kWall, kWall});
}

// WORLD.md §3.2: 1 m thick walls centred at z = 0, 0.333 L and 0.75 W beyond the lines.
void add_border_walls(World::State& s) {
  const double length = s.config.field_length_m;
  const double width = s.config.field_width_m;
  const double x = length / 2 + 0.333 * length;
  const double y = width / 2 + 0.75 * width;
  for (double sx : {-x, x}) add_static_box(s, s.space, {sx, 0, 0}, {1, 2 * y + 1, 1});
  for (double sy : {-y, y}) add_static_box(s, s.space, {0, sy, 0}, {2 * x + 1, 1, 1});
}

void add_ball(World::State& s) {
  const double r = s.config.ball_radius_m;
  s.ball_body = dBodyCreate(s.world);
  dMass m;
  dMassSetSphereTotal(&m, s.config.ball_mass_kg, r);
  dBodySetMass(s.ball_body, &m);
  dBodySetPosition(s.ball_body, 0, 0, r);
  s.ball_geom = dCreateSphere(s.space, r);
  dGeomSetBody(s.ball_geom, s.ball_body);
  s.ball_tag = std::make_unique<GeomTag>(GeomTag{GeomKind::ball, &kBallSurface});
  dGeomSetData(s.ball_geom, s.ball_tag.get());
}

}  // namespace

World::State::~State() {
  for (auto& r : robots)
    if (r) destroy_robot(*r);
  if (contacts) dJointGroupDestroy(contacts);
  if (ball_geom) dGeomDestroy(ball_geom);
  for (dGeomID g : static_geoms) dGeomDestroy(g);
  for (dSpaceID g : goal_spaces) dSpaceDestroy(g);
  if (space) dSpaceDestroy(space);
  if (world) dWorldDestroy(world);  // destroys the remaining bodies and joints
  if (threading) dThreadingFreeImplementation(threading);
}

World::World(const WorldConfig& config) {
  ode_acquire();
  state_ = std::make_unique<State>();
  State& s = *state_;
  s.config = config;
  s.rng.seed(config.seed);
  s.world = dWorldCreate();
  // Without one of its own a world steps on ODE's process-wide job list, which two worlds
  // stepping on two threads at once corrupt.
  s.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(s.world, dThreadingImplementationGetFunctions(s.threading), s.threading);
  dWorldSetGravity(s.world, 0, 0, -kGravityM_s2);
  dWorldSetCFM(s.world, kWorldCfm);
  dWorldSetAutoDisableFlag(s.world, 1);  // ODE's default thresholds
  dWorldSetContactSurfaceLayer(s.world, kContactSurfaceLayerM);
  s.space = dHashSpaceCreate(nullptr);
  s.contacts = dJointGroupCreate(0);

  dGeomID ground = dCreatePlane(s.space, 0, 0, 1, 0);
  auto tag = std::make_unique<GeomTag>(GeomTag{GeomKind::ground, &kGroundSurface});
  dGeomSetData(ground, tag.get());
  s.static_tags.push_back(std::move(tag));
  s.static_geoms.push_back(ground);
  if (config.goals) {
    add_goal(s, -1);
    add_goal(s, +1);
  }
  if (config.border_walls) add_border_walls(s);
  add_ball(s);
}

World::World(World&&) noexcept = default;
World& World::operator=(World&& other) noexcept {
  if (this != &other) {
    if (state_) {
      state_.reset();
      ode_release();
    }
    state_ = std::move(other.state_);
  }
  return *this;
}

World::~World() {
  if (!state_) return;  // moved from
  state_.reset();
  ode_release();
}

const WorldConfig& config(const World& world) { return world.state().config; }
std::int64_t cycles(const World& world) { return world.state().cycles; }
double time_s(const World& world) { return static_cast<double>(world.state().cycles) * kStepS; }

}  // namespace gaitforge::sim
