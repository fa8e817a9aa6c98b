// Teams, uniform numbers and robot types: what `init` asks for and what the server grants
// (PROTOCOL.md §3.1 step 4, WORLD.md §5.3, NAO_MODEL.md §6).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <variant>

#include <Eigen/Core>

#include "gaitforge/server/play_mode.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

inline constexpr int kTeamSize = 11;

struct Granted {
  TeamSide side = TeamSide::none;
  int unum = 0;
};

// Why an init failed; the robot then stays without a team.
struct Refused {
  std::string reason;
};

using InitOutcome = std::variant<Granted, Refused>;

class Roster {
 public:
  Roster(const RuleSettings& rules, const FieldSettings& field) : rules_(rules), field_(field) {}

  // The first team name seen becomes left, the second right; names stay reserved for good.
  // unum 0 = the lowest free number. The number is reserved before the robot-type check and
  // is not given back when that check fails, as upstream.
  InitOutcome init(std::string_view team_name, int unum, int robot_type);

  // A player left: its number and robot-type slot become free (the team name stays).
  void release(TeamSide side, int unum, int robot_type);

  // The team name of a side, or "" while unknown.
  const std::string& team_name(TeamSide side) const;
  bool unum_taken(TeamSide side, int unum) const;

  // The next line-up position of the team (torso centre x, y; global frame). The counter only
  // moves forward, even when players leave.
  Eigen::Vector2d next_line_up_position(TeamSide side);

 private:
  struct Team {
    std::string name;
    std::array<bool, kTeamSize + 1> taken{};  // by unum
    std::array<int, 5> type_count{};
    int line_up_count = 0;
  };
  Team& team(TeamSide side) { return side == TeamSide::left ? left_ : right_; }
  const Team& team(TeamSide side) const { return side == TeamSide::left ? left_ : right_; }
  bool type_allowed(const Team& team, int robot_type) const;

  RuleSettings rules_;
  FieldSettings field_;
  Team left_;
  Team right_;
};

}  // namespace gaitforge::server
