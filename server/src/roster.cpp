#include "gaitforge/server/roster.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace gaitforge::server {
namespace {

const std::string kNoName;

// WORLD.md §5.3: the first position is 0.8 m in from the corner on the +y side line, then
// 1.2 m steps towards -y, wrapping to the next column 0.8 m further along +x.
constexpr double kLineUpInsetM = 0.8;
constexpr double kLineUpStepM = 1.2;

}  // namespace

InitOutcome Roster::init(std::string_view team_name, int unum, int robot_type) {
  TeamSide side = TeamSide::none;
  if (!left_.name.empty() && left_.name == team_name) {
    side = TeamSide::left;
  } else if (!right_.name.empty() && right_.name == team_name) {
    side = TeamSide::right;
  } else if (left_.name.empty()) {
    left_.name = team_name;
    side = TeamSide::left;
  } else if (right_.name.empty()) {
    right_.name = team_name;
    side = TeamSide::right;
  } else {
    return Refused{fmt::format("team '{}' is a third team; '{}' and '{}' already play", team_name,
                               left_.name, right_.name)};
  }
  Team& t = team(side);
  if (unum < 0 || unum > kTeamSize) {
    return Refused{fmt::format("uniform number {} is not in 0..{}", unum, kTeamSize)};
  }
  if (unum == 0) {
    for (int n = 1; n <= kTeamSize; ++n) {
      if (!t.taken[static_cast<std::size_t>(n)]) {
        unum = n;
        break;
      }
    }
    if (unum == 0) return Refused{fmt::format("team '{}' has {} players already", t.name, kTeamSize)};
  } else if (t.taken[static_cast<std::size_t>(unum)]) {
    return Refused{fmt::format("uniform number {} of team '{}' is taken", unum, t.name)};
  }
  t.taken[static_cast<std::size_t>(unum)] = true;
  if (robot_type < 0 || robot_type >= static_cast<int>(t.type_count.size()) || !type_allowed(t, robot_type)) {
    return Refused{fmt::format("robot type {} breaks the hetero limits of team '{}'", robot_type, t.name)};
  }
  ++t.type_count[static_cast<std::size_t>(robot_type)];
  return Granted{side, unum};
}

bool Roster::type_allowed(const Team& t, int robot_type) const {
  std::array<int, 5> after = t.type_count;
  ++after[static_cast<std::size_t>(robot_type)];
  if (after[static_cast<std::size_t>(robot_type)] > rules_.max_robot_type_count) return false;
  for (std::size_t a = 0; a < after.size(); ++a) {
    for (std::size_t b = a + 1; b < after.size(); ++b) {
      if (after[a] + after[b] > rules_.max_sum_two_robot_types) return false;
    }
  }
  int players = 0;
  int types_used = 0;
  for (int count : after) {
    players += count;
    types_used += count > 0 ? 1 : 0;
  }
  const int types_missing = std::max(0, rules_.min_robot_types_count - types_used);
  return kTeamSize - players >= types_missing;
}

void Roster::release(TeamSide side, int unum, int robot_type) {
  if (side == TeamSide::none) return;
  Team& t = team(side);
  if (unum >= 1 && unum <= kTeamSize) t.taken[static_cast<std::size_t>(unum)] = false;
  if (robot_type >= 0 && robot_type < static_cast<int>(t.type_count.size()) &&
      t.type_count[static_cast<std::size_t>(robot_type)] > 0) {
    --t.type_count[static_cast<std::size_t>(robot_type)];
  }
}

const std::string& Roster::team_name(TeamSide side) const {
  return side == TeamSide::none ? kNoName : team(side).name;
}

bool Roster::unum_taken(TeamSide side, int unum) const {
  if (side == TeamSide::none || unum < 1 || unum > kTeamSize) return false;
  return team(side).taken[static_cast<std::size_t>(unum)];
}

Eigen::Vector2d Roster::next_line_up_position(TeamSide side) {
  Team& t = team(side);
  const FieldSettings& field = field_;
  const double first_y = field.width_m / 2.0 - kLineUpInsetM;
  // Places per column until y would drop below the -y side line.
  const int per_column = static_cast<int>((field.width_m - kLineUpInsetM) / kLineUpStepM + 1e-9) + 1;
  const int column = t.line_up_count / per_column;
  const int row = t.line_up_count % per_column;
  ++t.line_up_count;
  const double first_x = field.length_m / 2.0 - kLineUpInsetM;
  // Both teams step +x per column: towards the centre for the left team, onto and past the goal
  // line for the right team (a quirk of the upstream code, kept).
  const double x = (side == TeamSide::left ? -first_x : first_x) + kLineUpInsetM * column;
  return {x, first_y - kLineUpStepM * row};
}

}  // namespace gaitforge::server
