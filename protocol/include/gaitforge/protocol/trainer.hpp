// Trainer commands a monitor sends on port 3200 (PROTOCOL.md §8.4).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {

// Team literals of trainer commands (not team names).
enum class TrainerTeam { left, right, none };  // "Left", "Right", "None"

std::string_view to_string(TrainerTeam team);
std::optional<TrainerTeam> trainer_team_from_string(std::string_view text);

// (team Left)(unum 3) as used by agent, select, kill, repos. Both optional.
struct PlayerRef {
  std::optional<TrainerTeam> team;
  std::optional<int> unum;
  friend bool operator==(const PlayerRef&, const PlayerRef&) = default;
};

// (playMode PlayOn): the pm string of §6.4.
struct SetPlayMode {
  std::string play_mode;
  friend bool operator==(const SetPlayMode&, const SetPlayMode&) = default;
};

// (kickOff Left|Right|None).
struct KickOff {
  TrainerTeam team = TrainerTeam::none;
  friend bool operator==(const KickOff&, const KickOff&) = default;
};

struct DropBall {
  friend bool operator==(const DropBall&, const DropBall&) = default;
};

// (ball (pos x y z)(vel vx vy vz)), either or both; global field frame.
struct SetBall {
  std::optional<std::array<double, 3>> pos_m;
  std::optional<std::array<double, 3>> vel_m_s;
  friend bool operator==(const SetBall&, const SetBall&) = default;
};

// (agent (team Left)(unum 3)(pos x y z)) / (... (move x y z yaw_deg)) / battery / temperature.
// (agent) alone clears the selection.
struct SetAgent {
  PlayerRef player;
  std::optional<std::array<double, 3>> pos_m;   // torso centre, orientation kept
  std::optional<std::array<double, 4>> move;    // x_m, y_m, z_m, yaw_deg (yaw 0 faces +y)
  std::optional<double> battery;
  std::optional<double> temperature;
  friend bool operator==(const SetAgent&, const SetAgent&) = default;
};

// (select (team Left)(unum 3)); (select) = next; (select (unum -1)) = clear.
struct SelectPlayer {
  PlayerRef player;
  friend bool operator==(const SelectPlayer&, const SelectPlayer&) = default;
};

// (kill (team Left)(unum 3)) or (kill) = the selected player.
struct KillPlayer {
  PlayerRef player;
  friend bool operator==(const KillPlayer&, const KillPlayer&) = default;
};

// (repos (team Left)(unum 3)) or (repos).
struct ReposPlayer {
  PlayerRef player;
  friend bool operator==(const ReposPlayer&, const ReposPlayer&) = default;
};

// (time t): game time.
struct SetGameTime {
  double time_s = 0.0;
  friend bool operator==(const SetGameTime&, const SetGameTime&) = default;
};

// (score (left L)(right R)); both required.
struct SetScore {
  int left = 0;
  int right = 0;
  friend bool operator==(const SetScore&, const SetScore&) = default;
};

struct RequestFullState {
  friend bool operator==(const RequestFullState&, const RequestFullState&) = default;
};
struct KillSim {
  friend bool operator==(const KillSim&, const KillSim&) = default;
};
struct GetAck {
  friend bool operator==(const GetAck&, const GetAck&) = default;
};
// (init): the first message of rcssmonitor3d's monitor client. rcssserver3d knows no such
// command and ignores it; here it is known, so that it is ignored without a warning.
struct MonitorInit {
  friend bool operator==(const MonitorInit&, const MonitorInit&) = default;
};

struct UnknownTrainerCommand {
  std::string name;
  std::string text;  // the whole list as written
  friend bool operator==(const UnknownTrainerCommand&, const UnknownTrainerCommand&) = default;
};

using TrainerCommand =
    std::variant<SetPlayMode, KickOff, DropBall, SetBall, SetAgent, SelectPlayer, KillPlayer,
                 ReposPlayer, SetGameTime, SetScore, RequestFullState, KillSim, GetAck,
                 MonitorInit, UnknownTrainerCommand>;

struct TrainerCommands {
  std::vector<TrainerCommand> commands;  // in frame order
  // Ignored commands: unknown name (still listed as UnknownTrainerCommand), missing parameters,
  // a bad team literal (command dropped). Offset = the command's `(`.
  std::vector<Error> warnings;
  std::optional<Error> error;  // reader error; earlier commands kept
};

struct TrainerOptions {
  NumberMode numbers = NumberMode::lenient;
  SexpLimits limits;
};

TrainerCommands parse_trainer_commands(std::string_view frame, const TrainerOptions& options = {});

// Appends commands as "(agent (team Left)(unum 3)(move -13 0 0.4 -90))": sub-lists without
// spaces, numbers in shortest exact form (RoboViz writes %.2f; exact values keep trials exact).
void write_trainer_command(const TrainerCommand& command, std::string& out);
void write_trainer_commands(std::span<const TrainerCommand> commands, std::string& out);

}  // namespace gaitforge::protocol
