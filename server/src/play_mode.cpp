#include "gaitforge/server/play_mode.hpp"

#include <array>

namespace gaitforge::server {
namespace {

constexpr std::array<std::string_view, kPlayModeCount> kNames = {
    "BeforeKickOff",    "KickOff_Left",      "KickOff_Right",         "PlayOn",
    "KickIn_Left",      "KickIn_Right",      "corner_kick_left",      "corner_kick_right",
    "goal_kick_left",   "goal_kick_right",   "offside_left",          "offside_right",
    "GameOver",         "Goal_Left",         "Goal_Right",            "free_kick_left",
    "free_kick_right",  "direct_free_kick_left", "direct_free_kick_right", "pass_left",
    "pass_right",
};

}  // namespace

std::string_view play_mode_name(PlayMode mode) { return kNames[static_cast<std::size_t>(mode)]; }

std::optional<PlayMode> play_mode_by_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<PlayMode>(i);
  }
  return std::nullopt;
}

bool beam_allowed(PlayMode mode) {
  return mode == PlayMode::before_kick_off || mode == PlayMode::goal_left || mode == PlayMode::goal_right;
}

bool clock_stopped(PlayMode mode) {
  return mode == PlayMode::before_kick_off || mode == PlayMode::game_over;
}

bool game_paused(PlayMode mode) {
  return mode == PlayMode::before_kick_off || mode == PlayMode::goal_left ||
         mode == PlayMode::goal_right || mode == PlayMode::game_over;
}

TeamSide team_of(PlayMode mode) {
  switch (mode) {
    case PlayMode::kick_off_left: case PlayMode::kick_in_left: case PlayMode::corner_kick_left:
    case PlayMode::goal_kick_left: case PlayMode::offside_left: case PlayMode::goal_left:
    case PlayMode::free_kick_left: case PlayMode::direct_free_kick_left: case PlayMode::pass_left:
      return TeamSide::left;
    case PlayMode::kick_off_right: case PlayMode::kick_in_right: case PlayMode::corner_kick_right:
    case PlayMode::goal_kick_right: case PlayMode::offside_right: case PlayMode::goal_right:
    case PlayMode::free_kick_right: case PlayMode::direct_free_kick_right: case PlayMode::pass_right:
      return TeamSide::right;
    default:
      return TeamSide::none;
  }
}

}  // namespace gaitforge::server
