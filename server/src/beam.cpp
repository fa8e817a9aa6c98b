#include "gaitforge/server/beam.hpp"

#include <algorithm>
#include <cmath>

namespace gaitforge::server {

std::optional<BeamPlacement> beam_placement(TeamSide side, double x_m, double y_m, double rot_deg,
                                            const BeamNoise& noise, const FieldSettings& field,
                                            bool start_any_field_position) {
  if (side == TeamSide::none || !std::isfinite(x_m) || !std::isfinite(y_m)) return std::nullopt;
  if (!start_any_field_position) {
    x_m = std::clamp(x_m, -field.length_m / 2.0, 0.0);
    y_m = std::clamp(y_m, -field.width_m / 2.0, field.width_m / 2.0);
  }
  x_m += noise.dx_m;
  y_m += noise.dy_m;
  // rot 0 faces the opponent goal; the body's forward axis is its +y.
  double yaw_deg = rot_deg + noise.dangle_deg + (side == TeamSide::left ? -90.0 : 90.0);
  if (!std::isfinite(yaw_deg)) yaw_deg = side == TeamSide::left ? -90.0 : 90.0;
  const double flip = side == TeamSide::left ? 1.0 : -1.0;
  return BeamPlacement{{flip * x_m, flip * y_m, field.agent_radius_m}, yaw_deg};
}

}  // namespace gaitforge::server
