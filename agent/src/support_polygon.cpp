#include "gaitforge/agent/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaitforge::agent {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double distance_to_segment_m(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t = length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::vector<Eigen::Vector2d> convex_hull(std::span<const Eigen::Vector2d> points) {
  std::vector<Eigen::Vector2d> sorted(points.begin(), points.end());
  auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(sorted.begin(), sorted.end(), less);
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if (sorted.size() < 3) return sorted;
  std::vector<Eigen::Vector2d> hull(2 * sorted.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : sorted) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (auto it = sorted.rbegin() + 1; it != sorted.rend(); ++it) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], *it) <= 0.0) --k;
    hull[k++] = *it;
  }
  hull.resize(k - 1);  // the last point is the first again
  return hull;
}

double signed_distance_m(const Eigen::Vector2d& point, std::span<const Eigen::Vector2d> hull) {
  if (hull.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (hull.size() == 1) return -(point - hull[0]).norm();
  double nearest_edge_m = std::numeric_limits<double>::infinity();
  bool inside = hull.size() >= 3;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if (cross(a, b, point) < 0.0) inside = false;
    nearest_edge_m = std::min(nearest_edge_m, distance_to_segment_m(point, a, b));
  }
  return inside ? nearest_edge_m : -nearest_edge_m;
}

void append_sole_corners(const Eigen::Vector3d& centre_m, const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& size_m, std::vector<Eigen::Vector2d>& out) {
  const Eigen::Vector3d half = size_m / 2.0;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d corner = centre_m + rotation * Eigen::Vector3d(sx * half.x(), sy * half.y(), -half.z());
      out.emplace_back(corner.x(), corner.y());
    }
  }
}

}  // namespace gaitforge::agent
