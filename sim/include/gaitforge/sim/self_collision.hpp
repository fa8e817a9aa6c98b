// The 0.7.3 referee's geometric self-collision test (WORLD.md §5.10). Purely geometric: ODE has
// no self-collision; the server's referee decides what to freeze (nao::joints_frozen_by) and when.
#pragma once

#include <vector>

#include "gaitforge/nao/bodies.hpp"
#include "gaitforge/sim/robot.hpp"

namespace gaitforge::sim {

struct SelfCollision {
  nao::BodyId a;  // a before b in nao::bodies_of_type order
  nao::BodyId b;
};

// The tested box pairs of `robot` (nao::self_collision_pair_tested) that overlap by the spec's
// separating-axis test: 15 axes (3 + 3 face normals, 9 unnormalised edge cross products), a pair
// counts as separated on an axis if the projected gap exceeds -tolerance_m. In bodies order.
std::vector<SelfCollision> self_collisions(const World& world, RobotId robot,
                                           double tolerance_m = nao::kSelfCollisionToleranceM);

}  // namespace gaitforge::sim
