#include "gaitforge/agent/teammate_sight.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace gaitforge::agent {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Forward, left (m) in the torso's horizontal frame.
Eigen::Vector2d ground_point_m(double distance_m, double bearing_deg) {
  return distance_m * Eigen::Vector2d(std::cos(bearing_deg * kRadPerDeg), std::sin(bearing_deg * kRadPerDeg));
}

}  // namespace

void TeammateSight::see(const protocol::Vision& vision, std::string_view team, int own_unum, double neck_yaw_deg,
                        double head_pitch_deg, double now_s) {
  for (const protocol::SeenPlayer& player : vision.players) {
    if (!player.team || *player.team != team || !player.id || *player.id == own_unum || player.parts.empty()) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const protocol::SeenBodyPart& part : player.parts) sum += camera_to_torso_m(part.pol, neck_yaw_deg, head_pitch_deg);
    const Eigen::Vector3d mean = sum / static_cast<double>(player.parts.size());
    const SeenTeammate seen{*player.id, std::hypot(mean.x(), mean.y()), std::atan2(-mean.x(), mean.y()) * kDegPerRad, now_s};
    const auto earlier = std::find_if(seen_.begin(), seen_.end(), [&](const SeenTeammate& t) { return t.unum == seen.unum; });
    if (earlier == seen_.end()) {
      seen_.push_back(seen);
    } else {
      *earlier = seen;
    }
  }
}

void TeammateSight::turn(double yaw_rate_deg_s, double dt_s) {
  for (SeenTeammate& teammate : seen_) teammate.bearing_deg = std::remainder(teammate.bearing_deg - yaw_rate_deg_s * dt_s, 360.0);
}

int teammates_nearer_to_ball(const BallEstimate& ball, const std::vector<SeenTeammate>& teammates, double now_s,
                             const TeammateSettings& settings) {
  const Eigen::Vector2d ball_m = ground_point_m(ball.distance_m, ball.bearing_deg);
  return static_cast<int>(std::count_if(teammates.begin(), teammates.end(), [&](const SeenTeammate& teammate) {
    return now_s - teammate.seen_at_s <= settings.remember_s + 1e-9 &&
           (ball_m - ground_point_m(teammate.distance_m, teammate.bearing_deg)).norm() < ball.distance_m - settings.nearer_by_m;
  }));
}

double hold_distance_m(int nearer, const TeammateSettings& settings) {
  return settings.hold_distance_m + settings.hold_spacing_m * (nearer - 1);
}

}  // namespace gaitforge::agent
