#include "gaitforge/protocol/effector.hpp"
#include "gaitforge/protocol/number_format.hpp"

namespace gaitforge::protocol {

namespace {

struct CommandWriter {
  std::string& out;

  void operator()(const SceneCommand& c) const {
    out.append("(scene ").append(c.rsg_path);
    if (c.robot_type) {
      out.push_back(' ');
      append_int(out, *c.robot_type);
    }
    out.push_back(')');
  }
  void operator()(const InitCommand& c) const {
    out.append(c.unum || c.team_name ? "(init " : "(init");
    if (c.unum) {
      out.append("(unum ");
      append_int(out, *c.unum);
      out.push_back(')');
    }
    if (c.team_name) out.append("(teamname ").append(*c.team_name).push_back(')');
    out.push_back(')');
  }
  void operator()(const HingeCommand& c) const {
    out.append("(").append(c.effector).push_back(' ');
    append_shortest(out, c.velocity_rad_s);
    out.push_back(')');
  }
  void operator()(const BeamCommand& c) const {
    out.append("(beam ");
    append_shortest(out, c.x_m);
    out.push_back(' ');
    append_shortest(out, c.y_m);
    out.push_back(' ');
    append_shortest(out, c.rot_deg);
    out.push_back(')');
  }
  void operator()(const SayCommand& c) const { out.append("(say ").append(c.message).push_back(')'); }
  void operator()(const SynCommand&) const { out.append("(syn)"); }
  void operator()(const PassCommand&) const { out.append("(pass)"); }
  void operator()(const UnknownCommand& c) const { out.append(c.text); }
};

}  // namespace

void write_agent_command(const AgentCommand& command, std::string& out) {
  std::visit(CommandWriter{out}, command);
}

void write_agent_commands(std::span<const AgentCommand> commands, std::string& out) {
  for (const AgentCommand& c : commands) write_agent_command(c, out);
}

}  // namespace gaitforge::protocol
