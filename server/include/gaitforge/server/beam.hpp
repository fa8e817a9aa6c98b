// The beam effector's rules (PROTOCOL.md §5.5): own-half clamp, noise, team frame to global.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "gaitforge/server/play_mode.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

// Where a beam puts the torso: global position and the yaw for sim::Placement (0 = facing +y).
struct BeamPlacement {
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
  double yaw_deg = 0.0;
};

// The noise of one beam, drawn by the caller from the seeded generator: x and y in
// [-beam_noise_xy_m, +beam_noise_xy_m), angle in [-beam_noise_angle_deg, +...).
struct BeamNoise {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dangle_deg = 0.0;
};

// (beam x y rot) of a player of `side`, in its team frame. nullopt when the beam is dropped:
// a non-finite position, or no team.
std::optional<BeamPlacement> beam_placement(TeamSide side, double x_m, double y_m, double rot_deg,
                                            const BeamNoise& noise, const FieldSettings& field,
                                            bool start_any_field_position);

}  // namespace gaitforge::server
