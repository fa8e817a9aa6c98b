// The support polygon of a standing or walking robot: the convex hull, on the ground plane, of
// the soles of the feet (and toes) in contact, and the signed distance of a point to it.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

namespace gaitforge::agent {

// The convex hull of `points`, counter-clockwise seen from above, without repeated or collinear
// points (Andrew's monotone chain). Fewer than 3 distinct points give those points.
std::vector<Eigen::Vector2d> convex_hull(std::span<const Eigen::Vector2d> points);

// Signed distance of `point` to the convex polygon `hull` (counter-clockwise, as convex_hull
// gives it): positive inside (the distance to the nearest edge), negative outside (minus the
// distance to the polygon). A hull of 1 or 2 points is a point or a segment (never inside).
// NaN for an empty hull.
double signed_distance_m(const Eigen::Vector2d& point, std::span<const Eigen::Vector2d> hull);

// The four bottom corners of a box of full edge lengths `size_m` at `centre_m` with `rotation`
// (columns: the box's axes in the world), projected onto the ground plane (x, y).
void append_sole_corners(const Eigen::Vector3d& centre_m, const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& size_m, std::vector<Eigen::Vector2d>& out);

}  // namespace gaitforge::agent
