#include "gaitforge/sim/vision.hpp"

#include <cmath>
#include <numbers>

#include "gaitforge/sim/random.hpp"
#include "world_state.hpp"

namespace gaitforge::sim {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// RestrictedVisionPerceptor settings of the NAO (NAO_MODEL.md §5, PROTOCOL.md §6.9).
constexpr double kHalfViewDeg = 60.0;
constexpr double kTooCloseM = 0.1;
constexpr double kFocalLengthM = 0.1;
constexpr double kSigmaDistancePercent = 0.0965;
constexpr double kSigmaThetaDeg = 0.1480;
constexpr double kSigmaPhiDeg = 0.1225;
// Upstream penalty area and centre circle (WORLD.md §3.1).
constexpr double kPenaltyLengthM = 1.8;
constexpr double kPenaltyWidthM = 3.9;
constexpr double kCentreCircleRadiusM = 2.0;
constexpr int kCentreCircleSides = 10;

// Into (-180, 180].
double normalize_deg(double a) {
  while (a > 180) a -= 360;
  while (a <= -180) a += 360;
  return a;
}

// The polar angles of a head-frame point (x right, y forward, z up).
Polar polar_of(const Eigen::Vector3d& p) {
  return {p.norm(), normalize_deg(std::atan2(p.y(), p.x()) * kDegPerRad - 90.0),
          std::atan2(p.z(), std::hypot(p.x(), p.y())) * kDegPerRad};
}

bool in_view(const Polar& p) {
  return std::abs(p.theta_deg) <= kHalfViewDeg && std::abs(p.phi_deg) <= kHalfViewDeg;
}

struct Camera {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  Eigen::Vector3d error;  // zero without noise
};

void add_noise(Polar& p, std::mt19937_64& rng) {
  p.distance_m += standard_normal(rng) * kSigmaDistancePercent * p.distance_m / 100.0;
  p.theta_deg += standard_normal(rng) * kSigmaThetaDeg;
  p.phi_deg += standard_normal(rng) * kSigmaPhiDeg;
}

// An object point: dropped when truly closer than 0.1 m or outside the view pyramid (tested
// with the calibration error, before the noise).
std::optional<Polar> observe(const Camera& cam, const Eigen::Vector3d& world_point, bool noise,
                             std::mt19937_64& rng) {
  const Eigen::Vector3d rel = world_point - cam.position;
  if (rel.norm() <= kTooCloseM) return std::nullopt;
  Polar p = polar_of(cam.rotation.transpose() * rel + cam.error);
  if (!in_view(p)) return std::nullopt;
  if (noise) add_noise(p, rng);
  return p;
}

// A line end point: like observe(), but the 0.1 m test uses the shifted point.
bool visible_end(const Eigen::Vector3d& head_point) {
  return head_point.norm() > kTooCloseM && in_view(polar_of(head_point));
}

// Where the 2-D segments p0-p1 and q0-q1 cross, if they do.
std::optional<Eigen::Vector2d> crossing(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                        const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  const Eigen::Vector2d d = p1 - p0;
  const Eigen::Vector2d e = q1 - q0;
  const double denom = d.x() * e.y() - d.y() * e.x();
  if (denom == 0) return std::nullopt;
  const Eigen::Vector2d w = q0 - p0;
  const double s = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double t = (w.x() * d.y() - w.y() * d.x()) / denom;
  if (s < 0 || s > 1 || t < 0 || t > 1) return std::nullopt;
  return p0 + s * d;
}

// The point of the 3-D segment from `end` towards `begin` whose image-plane projection is `image`.
Eigen::Vector3d lift(const Eigen::Vector3d& begin, const Eigen::Vector3d& end,
                     const Eigen::Vector2d& image) {
  const Eigen::Vector3d dir = begin - end;
  // image = (x, z) * f / y along the segment; solve with the better-conditioned coordinate.
  const double den_x = kFocalLengthM * dir.x() - image.x() * dir.y();
  const double den_z = kFocalLengthM * dir.z() - image.y() * dir.y();
  const double s = std::abs(den_x) >= std::abs(den_z)
                       ? (image.x() * end.y() - kFocalLengthM * end.x()) / den_x
                       : (image.y() * end.y() - kFocalLengthM * end.z()) / den_z;
  return end + dir * s;
}

// RestrictedVisionPerceptor::SenseLine: an end point outside the view is replaced by where the
// segment's projection crosses the border of the view window on the focal plane (top, bottom,
// left, right in that order; with two crossings both ends are replaced).
bool clip_line(Eigen::Vector3d& begin, Eigen::Vector3d& end) {
  bool see_begin = visible_end(begin);
  bool see_end = visible_end(end);
  if (see_begin && see_end) return true;
  Eigen::Vector3d b = begin;
  Eigen::Vector3d e = end;
  const double f = kFocalLengthM;
  if (b.y() < f && e.y() >= f) b = e + (b - e) * ((f - e.y()) / (b.y() - e.y()));
  else if (e.y() < f && b.y() >= f) e = b + (e - b) * ((f - b.y()) / (e.y() - b.y()));
  if (!(b.y() > 0 && e.y() > 0)) return false;
  const double r = std::tan(kHalfViewDeg / kDegPerRad) * f;
  const Eigen::Vector2d lu(-r, r), ru(r, r), lb(-r, -r), rb(r, -r);
  const std::array<std::array<Eigen::Vector2d, 2>, 4> window{{{lu, ru}, {lb, rb}, {lu, lb}, {ru, rb}}};
  const Eigen::Vector2d bp(b.x() * f / b.y(), b.z() * f / b.y());
  const Eigen::Vector2d ep(e.x() * f / e.y(), e.z() * f / e.y());
  std::array<Eigen::Vector3d, 2> cut;
  int cuts = 0;
  for (const auto& edge : window) {
    if (cuts == 2) break;
    if (const auto ip = crossing(bp, ep, edge[0], edge[1])) cut[static_cast<std::size_t>(cuts++)] = lift(b, e, *ip);
  }
  if (cuts == 2) {
    begin = cut[0];
    end = cut[1];
    return true;
  }
  if (cuts == 1) {
    if (!see_begin) {
      begin = cut[0];
      see_begin = true;
    } else {
      end = cut[0];
      see_end = true;
    }
  }
  return see_begin && see_end;
}

Eigen::Vector3d team_frame(const Eigen::Vector3d& p, bool right_team) {
  return right_team ? Eigen::Vector3d(-p.x(), -p.y(), p.z()) : p;
}

}  // namespace

Eigen::Vector3d landmark_position_m(const World& world, Landmark landmark) {
  const auto& c = config(world);
  const double x = c.field_length_m / 2;
  const double fy = c.field_width_m / 2;
  const double gy = c.goal_width_m / 2;
  const double gz = c.goal_height_m;
  switch (landmark) {
    case Landmark::F1L: return {-x, fy, 0};
    case Landmark::F2L: return {-x, -fy, 0};
    case Landmark::F1R: return {x, fy, 0};
    case Landmark::F2R: return {x, -fy, 0};
    case Landmark::G1L: return {-x, gy, gz};
    case Landmark::G2L: return {-x, -gy, gz};
    case Landmark::G1R: return {x, gy, gz};
    case Landmark::G2R: return {x, -gy, gz};
  }
  return Eigen::Vector3d::Zero();
}

std::array<FieldLine, kFieldLineCount> field_lines(const World& world) {
  const auto& c = config(world);
  const double x = c.field_length_m / 2;
  const double y = c.field_width_m / 2;
  const double px = x - kPenaltyLengthM;
  const double py = (kPenaltyWidthM + c.goal_width_m) / 2;
  const auto seg = [](double x0, double y0, double x1, double y1) {
    return FieldLine{{x0, y0, 0}, {x1, y1, 0}};
  };
  std::array<FieldLine, kFieldLineCount> lines{
      seg(0, -y, 0, y),      seg(x, -y, x, y),     seg(-x, -y, -x, y),   seg(x, y, -x, y),
      seg(x, -y, -x, -y),    seg(px, py, px, -py), seg(px, py, x, py),   seg(px, -py, x, -py),
      seg(-px, py, -px, -py), seg(-px, py, -x, py), seg(-px, -py, -x, -py)};
  for (int k = 0; k < kCentreCircleSides; ++k) {
    const double a0 = 2 * std::numbers::pi * k / kCentreCircleSides;
    const double a1 = 2 * std::numbers::pi * (k + 1) / kCentreCircleSides;
    lines[static_cast<std::size_t>(11 + k)] =
        seg(kCentreCircleRadiusM * std::cos(a0), kCentreCircleRadiusM * std::sin(a0),
            kCentreCircleRadiusM * std::cos(a1), kCentreCircleRadiusM * std::sin(a1));
  }
  return lines;
}

Eigen::Vector3d vision_calibration_offset_m(const World& world, RobotId robot) {
  return robot_ref(world.state(), robot).calibration_m;
}

VisionFrame see(const World& world, RobotId observer, const VisionRequest& request,
                std::mt19937_64& noise) {
  const auto& s = world.state();
  const Robot& me = robot_ref(s, observer);
  const nao::BodySpec* head_spec = nao::body_of_type(me.type, nao::BodyId::head);
  const dBodyID head = me.parts[static_cast<std::size_t>(head_spec - nao::bodies_of_type(me.type).data())].body;
  const Camera cam{to_eigen(dBodyGetPosition(head)), rotation_of(head),
                   request.add_noise ? me.calibration_m : Eigen::Vector3d::Zero()};
  const bool n = request.add_noise;
  VisionFrame out;

  for (const auto& l : kLandmarks)
    if (auto p = observe(cam, landmark_position_m(world, l.id), n, noise))
      out.landmarks.push_back({l.id, *p});
  const Eigen::Vector3d ball_pos = to_eigen(dBodyGetPosition(s.ball_body));
  out.ball = observe(cam, ball_pos, n, noise);

  constexpr std::array<nao::BodyId, kPlayerPartCount> kParts{
      nao::BodyId::head, nao::BodyId::r_lower_arm, nao::BodyId::l_lower_arm, nao::BodyId::r_foot,
      nao::BodyId::l_foot};
  for (const RobotId other : request.players) {
    if (!has_robot(world, other)) continue;
    const Robot& r = robot_ref(s, other);
    PlayerSeen seen{other, {}};
    bool any = false;
    for (std::size_t k = 0; k < kParts.size(); ++k) {
      for (const auto& p : r.parts) {
        if (p.id != kParts[k]) continue;
        seen.parts[k] = observe(cam, to_eigen(dBodyGetPosition(p.body)), n, noise);
        any = any || seen.parts[k].has_value();
      }
    }
    if (any) out.players.push_back(seen);
  }

  const auto lines = field_lines(world);
  for (int i = 0; i < kFieldLineCount; ++i) {
    const auto& line = lines[static_cast<std::size_t>(i)];
    Eigen::Vector3d begin = cam.rotation.transpose() * (line.from_m - cam.position) + cam.error;
    Eigen::Vector3d end = cam.rotation.transpose() * (line.to_m - cam.position) + cam.error;
    if (!clip_line(begin, end)) continue;
    LineSeen seen{i, polar_of(begin), polar_of(end)};
    if (n) {
      add_noise(seen.from, noise);
      add_noise(seen.to, noise);
    }
    out.lines.push_back(seen);
  }

  out.my_position_m = team_frame(cam.position, request.right_team);
  const Eigen::Vector3d forward = team_frame(cam.rotation.col(1), request.right_team);
  out.my_orientation_deg = std::atan2(forward.y(), forward.x()) * kDegPerRad;
  out.ball_position_m = team_frame(ball_pos, request.right_team);
  return out;
}

}  // namespace gaitforge::sim
