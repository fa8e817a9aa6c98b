#include "gaitforge/agent/ball_sight.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace gaitforge::agent {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double wrap_deg(double angle_deg) { return std::remainder(angle_deg, 360.0); }

}  // namespace

Eigen::Vector3d camera_to_torso_m(const protocol::Polar& pol, double neck_yaw_deg, double head_pitch_deg) {
  // Head frame: x right, y forward (the camera's axis), z up; theta positive to the left.
  const double theta = pol.horizontal_deg * kRadPerDeg;
  const double phi = pol.vertical_deg * kRadPerDeg;
  const Eigen::Vector3d in_head = pol.distance_m * Eigen::Vector3d(-std::cos(phi) * std::sin(theta), std::cos(phi) * std::cos(theta), std::sin(phi));
  // Head pitch turns about the right axis (positive looks up), neck yaw about up (positive left).
  return Eigen::AngleAxisd(neck_yaw_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(head_pitch_deg * kRadPerDeg, Eigen::Vector3d::UnitX()) * in_head;
}

void BallSight::see(const protocol::Vision& vision, double neck_yaw_deg, double head_pitch_deg, double now_s) {
  if (vision.mypos_m && vision.myorien_deg && vision.ballpos_m) {
    const double dx = (*vision.ballpos_m)[0] - (*vision.mypos_m)[0];
    const double dy = (*vision.ballpos_m)[1] - (*vision.mypos_m)[1];
    const double dz = (*vision.ballpos_m)[2] - (*vision.mypos_m)[2];
    const double distance_m = std::hypot(dx, dy);
    latest_ = BallEstimate{distance_m, wrap_deg(std::atan2(dy, dx) * kDegPerRad - *vision.myorien_deg),
                           std::atan2(dz, distance_m) * kDegPerRad, now_s};
    return;
  }
  for (const protocol::SeenObject& object : vision.objects) {
    if (object.name != "B") continue;
    const Eigen::Vector3d in_torso = camera_to_torso_m(object.pol, neck_yaw_deg, head_pitch_deg);
    const double distance_m = std::hypot(in_torso.x(), in_torso.y());
    latest_ = BallEstimate{distance_m, std::atan2(-in_torso.x(), in_torso.y()) * kDegPerRad,
                           std::atan2(in_torso.z(), distance_m) * kDegPerRad, now_s};
    return;
  }
}

void BallSight::turn(double yaw_rate_deg_s, double dt_s) {
  if (latest_) latest_->bearing_deg = wrap_deg(latest_->bearing_deg - yaw_rate_deg_s * dt_s);
}

bool BallSight::seen_within(double now_s, double age_s) const {
  return latest_ && now_s - latest_->seen_at_s <= age_s + 1e-9;
}

}  // namespace gaitforge::agent
