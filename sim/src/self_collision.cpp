#include "gaitforge/sim/self_collision.hpp"

#include <cmath>

#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

struct Box {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;  // columns: the box's x, y, z in the world
  Eigen::Vector3d half;
};

// BoxCollider::CheckSeparatingPlane: `axis` separates when the centre distance projected on it,
// plus the tolerance, exceeds the boxes' projected half sizes. `axis` is not normalised.
bool separates(const Eigen::Vector3d& axis, const Eigen::Vector3d& between, const Box& a,
               const Box& b, double tolerance_m) {
  double reach = 0;
  for (int k = 0; k < 3; ++k)
    reach += std::abs((a.axes.col(k) * a.half[k]).dot(axis)) +
             std::abs((b.axes.col(k) * b.half[k]).dot(axis));
  return std::abs(between.dot(axis)) + tolerance_m > reach;
}

bool overlap(const Box& a, const Box& b, double tolerance_m) {
  const Eigen::Vector3d between = b.centre - a.centre;
  for (int k = 0; k < 3; ++k)
    if (separates(a.axes.col(k), between, a, b, tolerance_m)) return false;
  for (int k = 0; k < 3; ++k)
    if (separates(b.axes.col(k), between, a, b, tolerance_m)) return false;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      if (separates(a.axes.col(i).cross(b.axes.col(k)), between, a, b, tolerance_m)) return false;
  return true;
}

}  // namespace

std::vector<SelfCollision> self_collisions(const World& world, RobotId robot, double tolerance_m) {
  const Robot& r = robot_ref(world.state(), robot);
  std::vector<Box> boxes(r.parts.size());
  for (std::size_t i = 0; i < r.parts.size(); ++i)
    boxes[i] = {to_eigen(dBodyGetPosition(r.parts[i].body)), rotation_of(r.parts[i].body),
                r.parts[i].half_extents_m};
  std::vector<SelfCollision> out;
  for (std::size_t i = 0; i < r.parts.size(); ++i)
    for (std::size_t k = i + 1; k < r.parts.size(); ++k)
      if (nao::self_collision_pair_tested(r.parts[i].id, r.parts[k].id) &&
          overlap(boxes[i], boxes[k], tolerance_m))
        out.push_back({r.parts[i].id, r.parts[k].id});
  return out;
}

}  // namespace gaitforge::sim
