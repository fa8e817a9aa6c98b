#include "gaitforge/protocol/trainer.hpp"
#include "sexp_access.hpp"

namespace gaitforge::protocol {

namespace {

using detail::NodeRef;

struct TrainerReader {
  NumberMode mode;

  // (team Left)(unum 3), both optional. Returns a warning reason or "".
  std::string_view player(NodeRef list, PlayerRef& out) const {
    const NodeRef team = detail::find_list(list, "team");
    if (team.valid()) {
      const NodeRef literal = team.child(1);
      const auto side = literal.valid() && literal.is_atom() ? trainer_team_from_string(literal.text()) : std::nullopt;
      if (!side) return "team must be Left, Right or None";
      out.team = side;
    }
    const NodeRef unum = detail::find_list(list, "unum");
    if (unum.valid()) {
      int value = 0;
      if (!detail::read_int_value(unum, mode, value)) return "unum is not a number";
      out.unum = value;
    }
    return {};
  }

  template <std::size_t N>
  std::string_view optional_values(NodeRef list, std::string_view name, std::optional<std::array<double, N>>& out) const {
    const NodeRef sub = detail::find_list(list, name);
    if (!sub.valid()) return {};
    std::array<double, N> v{};
    if (!detail::read_values<N>(sub, mode, v)) return "missing or non-numeric coordinate";
    out = v;
    return {};
  }

  std::string_view optional_value(NodeRef list, std::string_view name, std::optional<double>& out) const {
    const NodeRef sub = detail::find_list(list, name);
    if (!sub.valid()) return {};
    double v = 0.0;
    if (!detail::read_value(sub, mode, v)) return "missing or non-numeric value";
    out = v;
    return {};
  }

  std::string_view command(NodeRef list, std::vector<TrainerCommand>& out) const {
    const std::string_view name = list.head();
    const NodeRef first = list.child(1);
    std::string_view warning;
    if (name == "playMode") {
      if (!first.valid() || !first.is_atom()) return "playMode needs a play mode";
      SetPlayMode c;
      detail::assign_atom(first, c.play_mode);
      out.emplace_back(std::move(c));
    } else if (name == "kickOff") {
      const auto team = first.valid() && first.is_atom() ? trainer_team_from_string(first.text()) : std::nullopt;
      if (!team) return "kickOff needs Left, Right or None";
      out.emplace_back(KickOff{*team});
    } else if (name == "dropBall") {
      out.emplace_back(DropBall{});
    } else if (name == "ball") {
      SetBall c;
      if (!(warning = optional_values(list, "pos", c.pos_m)).empty()) return warning;
      if (!(warning = optional_values(list, "vel", c.vel_m_s)).empty()) return warning;
      if (!c.pos_m && !c.vel_m_s) return "ball needs pos or vel";
      out.emplace_back(c);
    } else if (name == "agent") {
      SetAgent c;
      if (!(warning = player(list, c.player)).empty()) return warning;
      if (!(warning = optional_values(list, "pos", c.pos_m)).empty()) return warning;
      if (!(warning = optional_values(list, "move", c.move)).empty()) return warning;
      if (!(warning = optional_value(list, "battery", c.battery)).empty()) return warning;
      if (!(warning = optional_value(list, "temperature", c.temperature)).empty()) return warning;
      out.emplace_back(c);
    } else if (name == "select" || name == "kill" || name == "repos") {
      PlayerRef who;
      if (!(warning = player(list, who)).empty()) return warning;
      if (name == "select") out.emplace_back(SelectPlayer{who});
      else if (name == "kill") out.emplace_back(KillPlayer{who});
      else out.emplace_back(ReposPlayer{who});
    } else if (name == "time") {
      SetGameTime c;
      if (!detail::read_double(first, mode, c.time_s)) return "time needs a number";
      out.emplace_back(c);
    } else if (name == "score") {
      SetScore c;
      if (!detail::read_int_value(detail::find_list(list, "left"), mode, c.left) ||
          !detail::read_int_value(detail::find_list(list, "right"), mode, c.right)) {
        return "score needs (left L)(right R)";
      }
      out.emplace_back(c);
    } else if (name == "reqfullstate") {
      out.emplace_back(RequestFullState{});
    } else if (name == "killsim") {
      out.emplace_back(KillSim{});
    } else if (name == "getAck") {
      out.emplace_back(GetAck{});
    } else if (name == "init") {
      out.emplace_back(MonitorInit{});
    } else {
      out.emplace_back(UnknownTrainerCommand{std::string(name), std::string(list.text())});
      return "unknown command";
    }
    return {};
  }
};

}  // namespace

std::string_view to_string(TrainerTeam team) {
  switch (team) {
    case TrainerTeam::left: return "Left";
    case TrainerTeam::right: return "Right";
    case TrainerTeam::none: return "None";
  }
  return "None";
}

std::optional<TrainerTeam> trainer_team_from_string(std::string_view text) {
  if (text == "Left") return TrainerTeam::left;
  if (text == "Right") return TrainerTeam::right;
  if (text == "None") return TrainerTeam::none;
  return std::nullopt;
}

TrainerCommands parse_trainer_commands(std::string_view frame, const TrainerOptions& options) {
  TrainerCommands out;
  Document doc;
  out.error = parse_sexp(frame, doc, options.limits).maybe_error();
  const TrainerReader read{options.numbers};
  for (NodeRef list : doc.roots()) {
    if (!list.is_list() || list.head().empty()) continue;
    const std::string_view warning = read.command(list, out.commands);
    if (!warning.empty()) out.warnings.push_back({list.offset(), warning});
  }
  return out;
}

}  // namespace gaitforge::protocol
