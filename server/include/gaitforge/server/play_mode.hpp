// The 21 play modes of rcssserver3d 0.7.3, in the order of their monitor index (PROTOCOL.md §6.4).
#pragma once

#include <optional>
#include <string_view>

namespace gaitforge::server {

enum class PlayMode {
  before_kick_off, kick_off_left, kick_off_right, play_on, kick_in_left, kick_in_right,
  corner_kick_left, corner_kick_right, goal_kick_left, goal_kick_right, offside_left,
  offside_right, game_over, goal_left, goal_right, free_kick_left, free_kick_right,
  direct_free_kick_left, direct_free_kick_right, pass_left, pass_right,
};
inline constexpr int kPlayModeCount = 21;

enum class TeamSide { none, left, right };

// Per-team arrays are indexed left = 0, right = 1.
inline int team_slot(TeamSide side) { return side == TeamSide::right ? 1 : 0; }

inline TeamSide opponent(TeamSide side) {
  return side == TeamSide::left ? TeamSide::right : side == TeamSide::right ? TeamSide::left : TeamSide::none;
}

// The `pm` string of GS percepts and trainer commands ("BeforeKickOff", "corner_kick_left").
std::string_view play_mode_name(PlayMode mode);
std::optional<PlayMode> play_mode_by_name(std::string_view name);
inline int play_mode_index(PlayMode mode) { return static_cast<int>(mode); }

// Beam has an effect only in these modes (PROTOCOL.md §5.5).
bool beam_allowed(PlayMode mode);
// Game time stands still in these modes.
bool clock_stopped(PlayMode mode);
// The referee's fouls and the self-collision check are suspended in these modes.
bool game_paused(PlayMode mode);

// For modes that belong to a team (kick-offs, set pieces, goals, pass modes): that team.
TeamSide team_of(PlayMode mode);

}  // namespace gaitforge::server
