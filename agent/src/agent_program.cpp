#include "gaitforge/agent/agent_program.hpp"

#include <optional>

#include <fmt/format.h>

#include "gaitforge/protocol/effector.hpp"

namespace gaitforge::agent {

std::string scene_frame(int robot_type) {
  protocol::SceneCommand scene{"rsg/agent/nao/nao.rsg", std::nullopt};
  if (robot_type != 0) scene = {"rsg/agent/nao/nao_hetero.rsg", robot_type};
  const protocol::AgentCommand commands[] = {scene, protocol::SynCommand{}};
  std::string out;
  protocol::write_agent_commands(commands, out);
  return out;
}

Error refused_init(int unum, std::string_view team_name) {
  return Error{fmt::format("the server refused init (unum {}, team {}): no (unum ...)(team ...) in {} percepts "
                           "(number taken, team full, a third team, or robot type rules)",
                           unum, team_name, kInitTimeoutCycles)};
}

}  // namespace gaitforge::agent
