// Agent -> server commands (PROTOCOL.md §5): scene, init, hinge velocities, beam, say, syn, pass.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {

// (scene rsg/agent/nao/nao.rsg) or (scene rsg/agent/nao/nao_hetero.rsg 3).
struct SceneCommand {
  std::string rsg_path;
  std::optional<int> robot_type;  // the template parameter of nao_hetero.rsg (integer read)
  friend bool operator==(const SceneCommand&, const SceneCommand&) = default;
};

// (init (unum 7)(teamname MyTeam)); sub-lists in any order.
struct InitCommand {
  std::optional<int> unum;              // 0 or absent: lowest free number
  std::optional<std::string> team_name;
  friend bool operator==(const InitCommand&, const InitCommand&) = default;
};

// (<effector> <velocity>), e.g. (lle4 -2.5).
struct HingeCommand {
  std::string effector;  // he1, lae3, rle6, lle7, ...
  double velocity_rad_s = 0.0;
  friend bool operator==(const HingeCommand&, const HingeCommand&) = default;
};

// (beam x y rot), own team frame.
struct BeamCommand {
  double x_m = 0.0;
  double y_m = 0.0;
  double rot_deg = 0.0;
  friend bool operator==(const BeamCommand&, const BeamCommand&) = default;
};

// (say message): the message atom as written.
struct SayCommand {
  std::string message;
  friend bool operator==(const SayCommand&, const SayCommand&) = default;
};

struct SynCommand {
  friend bool operator==(const SynCommand&, const SynCommand&) = default;
};

struct PassCommand {
  friend bool operator==(const PassCommand&, const PassCommand&) = default;
};

// A top-level list whose head atom names no NAO effector. Kept so the server can warn.
struct UnknownCommand {
  std::string name;
  std::string text;  // the whole list as written
  friend bool operator==(const UnknownCommand&, const UnknownCommand&) = default;
};

using AgentCommand = std::variant<SceneCommand, InitCommand, HingeCommand, BeamCommand, SayCommand,
                                  SynCommand, PassCommand, UnknownCommand>;

// True for the hinge effector names of §5.3: he1 he2, lae1-4 rae1-4, lle1-7 rle1-7.
bool is_hinge_effector(std::string_view name);

struct AgentCommands {
  std::vector<AgentCommand> commands;  // in frame order
  // Commands the real server would ignore with a log line: an unknown name (still listed above
  // as UnknownCommand), missing or non-atom parameters (command dropped), a non-numeric number in
  // strict mode (command dropped). Offset = that command's `(`.
  std::vector<Error> warnings;
  // Why parsing stopped early (reader error, §2.1); the commands before it are kept, as the real
  // server executes them.
  std::optional<Error> error;
};

struct CommandOptions {
  NumberMode numbers = NumberMode::lenient;  // the real server: (he1 abc) = velocity 0
  SexpLimits limits;
};

// Parses one agent frame with the real server's leniency (§2.1, §7). Top-level atoms and lists
// that start with a list are skipped silently, as upstream does. Extra parameters are ignored.
AgentCommands parse_agent_commands(std::string_view frame, const CommandOptions& options = {});
// Same, reusing `out`'s storage.
void parse_agent_commands(std::string_view frame, AgentCommands& out,
                          const CommandOptions& options = {});

// Appends the commands as real agents write them: concatenated, sub-lists without spaces
// "(init (unum 1)(teamname ref))", numbers in their shortest exact form ("(he1 0)",
// "(beam -3 0 0)", "(rle2 0.5)"). UnknownCommand is written as its text.
void write_agent_command(const AgentCommand& command, std::string& out);
void write_agent_commands(std::span<const AgentCommand> commands, std::string& out);

}  // namespace gaitforge::protocol
