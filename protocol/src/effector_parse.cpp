#include "gaitforge/protocol/effector.hpp"
#include "sexp_access.hpp"

namespace gaitforge::protocol {

namespace {

using detail::NodeRef;

bool is_digit_in(char c, char low, char high) { return c >= low && c <= high; }

// Parses one predicate; returns a warning reason when the real server would ignore it.
std::string_view parse_command(NodeRef list, NumberMode mode, std::vector<AgentCommand>& out) {
  const std::string_view name = list.head();
  const NodeRef first = list.child(1);
  if (is_hinge_effector(name)) {
    HingeCommand hinge;
    if (!first.valid()) return "hinge command without a velocity";
    if (!detail::read_double(first, mode, hinge.velocity_rad_s)) return "hinge velocity is not a number";
    hinge.effector.assign(name);
    out.emplace_back(std::move(hinge));
    return {};
  }
  if (name == "beam") {
    BeamCommand beam;
    std::array<double, 3> v{};
    if (list.size() < 4) return "beam needs x, y and rot";
    if (!detail::read_values<3>(list, mode, v)) return "beam parameter is not a number";
    beam = {v[0], v[1], v[2]};
    out.emplace_back(beam);
    return {};
  }
  if (name == "syn") {
    out.emplace_back(SynCommand{});
    return {};
  }
  if (name == "say") {
    if (!first.valid() || !first.is_atom()) return "say needs one message atom";
    SayCommand say;
    detail::assign_atom(first, say.message);
    out.emplace_back(std::move(say));
    return {};
  }
  if (name == "init") {
    InitCommand init;
    const NodeRef unum = detail::find_list(list, "unum");
    if (unum.valid()) {
      int value = 0;
      if (!detail::read_int_value(unum, mode, value)) return "init unum is not a number";
      init.unum = value;
    }
    const NodeRef team = detail::find_list(list, "teamname");
    if (team.valid() && !detail::read_atom_value(team, init.team_name.emplace())) return "init teamname is not an atom";
    out.emplace_back(std::move(init));
    return {};
  }
  if (name == "scene") {
    if (!first.valid() || !first.is_atom()) return "scene needs an rsg path";
    SceneCommand scene;
    detail::assign_atom(first, scene.rsg_path);
    const NodeRef type = first.next();
    if (type.valid()) {
      int value = 0;
      if (!detail::read_int(type, mode, value)) return "scene robot type is not a number";
      scene.robot_type = value;
    }
    out.emplace_back(std::move(scene));
    return {};
  }
  if (name == "pass") {
    out.emplace_back(PassCommand{});
    return {};
  }
  out.emplace_back(UnknownCommand{std::string(name), std::string(list.text())});
  return "unknown command";
}

}  // namespace

bool is_hinge_effector(std::string_view name) {
  if (name == "he1" || name == "he2") return true;
  if (name.size() != 4 || (name[0] != 'l' && name[0] != 'r') || name[2] != 'e') return false;
  if (name[1] == 'a') return is_digit_in(name[3], '1', '4');
  return name[1] == 'l' && is_digit_in(name[3], '1', '7');
}

void parse_agent_commands(std::string_view frame, AgentCommands& out, const CommandOptions& options) {
  out.commands.clear();
  out.warnings.clear();
  thread_local Document doc;
  out.error = parse_sexp(frame, doc, options.limits).maybe_error();
  for (NodeRef list : doc.roots()) {
    // Upstream skips top-level atoms and lists that do not start with an atom, silently.
    if (!list.is_list() || list.head().empty()) continue;
    const std::string_view warning = parse_command(list, options.numbers, out.commands);
    if (!warning.empty()) out.warnings.push_back({list.offset(), warning});
  }
}

AgentCommands parse_agent_commands(std::string_view frame, const CommandOptions& options) {
  AgentCommands out;
  parse_agent_commands(frame, out, options);
  return out;
}

}  // namespace gaitforge::protocol
