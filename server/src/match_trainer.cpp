// Trainer commands of a match (PROTOCOL.md §9): read when a monitor's frame arrives, applied at
// the start of the next step, one overload per command.
#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "match.hpp"

namespace gaitforge::server {
namespace {

constexpr std::size_t kQuotedCommandBytes = 60;  // of an ignored trainer command, in its warning

TeamSide side_of(protocol::TrainerTeam team) {
  switch (team) {
    case protocol::TrainerTeam::left: return TeamSide::left;
    case protocol::TrainerTeam::right: return TeamSide::right;
    default: return TeamSide::none;
  }
}

}  // namespace

void Match::trainer_frame(std::string_view frame, WarnedKinds* warned) {
  const protocol::TrainerCommands parsed = protocol::parse_trainer_commands(frame);
  for (const auto& warning : parsed.warnings) {
    const std::string_view command = frame.substr(std::min<std::size_t>(*warning.offset(), frame.size()));
    const std::string_view name = command.substr(0, command.find_first_of(" ()", 1));
    if (warned != nullptr && !warned->first(IgnoredInput::trainer_command, warning.message(), name)) continue;
    spdlog::warn("trainer command ignored: {} at byte {}: {}{}", warning.message(), *warning.offset(),
                 command.substr(0, kQuotedCommandBytes), warned != nullptr ? " (further ones not logged)" : "");
  }
  for (const auto& command : parsed.commands) {
    // killsim needs no cycle: an idle sync-mode server must obey it too.
    if (std::holds_alternative<protocol::KillSim>(command)) {
      spdlog::info("trainer: killsim");
      kill_requested_ = true;
    }
    trainer_queue_.push_back(command);
  }
}

Match::Agent* Match::agent_by_ref(const protocol::PlayerRef& ref) {
  std::optional<std::pair<TeamSide, int>> who = selected_;
  if (ref.team && ref.unum) who = std::pair{side_of(*ref.team), *ref.unum};
  if (!who) return nullptr;
  for (auto& agent : agents_) {
    if (agent.robot && agent.side == who->first && agent.unum == who->second) return &agent;
  }
  return nullptr;
}

void Match::apply_trainer(const protocol::SetPlayMode& command) {
  if (const auto mode = play_mode_by_name(command.play_mode)) {
    game_.set_play_mode(*mode);
  } else {
    spdlog::warn("trainer: unknown play mode {}", command.play_mode);
  }
}

void Match::apply_trainer(const protocol::KickOff& command) {
  apply_orders(game_.kick_off(side_of(command.team), (random_() & 1U) != 0));
}

void Match::apply_trainer(const protocol::DropBall&) { apply_orders(game_.drop_ball(field_view())); }

void Match::apply_trainer(const protocol::SetBall& command) {
  const sim::BallState now = sim::ball(world_);
  const auto vector = [](const std::array<double, 3>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
  const Eigen::Vector3d position = command.pos_m ? vector(*command.pos_m) : now.position_m;
  const Eigen::Vector3d velocity = command.vel_m_s ? vector(*command.vel_m_s) : now.velocity_m_s;
  if (position.allFinite() && velocity.allFinite()) sim::set_ball(world_, position, velocity);
}

void Match::apply_trainer(const protocol::SetAgent& command) {
  // As upstream: only a player named by both team and unum; anything less clears the selection.
  if (!command.player.team || !command.player.unum) {
    selected_.reset();
    return;
  }
  Agent* agent = agent_by_ref(command.player);
  if (agent == nullptr || !agent->robot) return;
  if (command.move) {
    const auto& m = *command.move;
    sim::place_robot(world_, *agent->robot, {{m[0], m[1], m[2]}, m[3]});
  } else if (command.pos_m) {
    // Rigidly, as the real trainer's pos: tilt, heading and joint angles kept.
    const auto& p = *command.pos_m;
    sim::move_robot(world_, *agent->robot, {p[0], p[1], p[2]});
  }
}

void Match::apply_trainer(const protocol::SelectPlayer& command) {
  if (command.player.unum && *command.player.unum < 0) {
    selected_.reset();
  } else if (command.player.team && command.player.unum) {
    selected_ = std::pair{side_of(*command.player.team), *command.player.unum};
  } else {
    // The next player with a team, after the selected one.
    std::vector<std::pair<TeamSide, int>> players;
    for (const auto& agent : agents_) {
      if (agent.robot && agent.side != TeamSide::none) players.emplace_back(agent.side, agent.unum);
    }
    if (players.empty()) return;
    auto it = selected_ ? std::find(players.begin(), players.end(), *selected_) : players.end();
    selected_ = (it == players.end() || std::next(it) == players.end()) ? players.front() : *std::next(it);
  }
}

void Match::apply_trainer(const protocol::KillPlayer& command) {
  if (Agent* agent = agent_by_ref(command.player)) {
    spdlog::info("trainer: agent {} killed", agent->id);
    remove_body(*agent);
  }
}

void Match::apply_trainer(const protocol::ReposPlayer& command) {
  if (Agent* agent = agent_by_ref(command.player)) apply_orders(game_.repos(field_view(), agent->side, agent->unum));
}

void Match::apply_trainer(const protocol::SetGameTime& command) {
  if (command.time_s >= 0.0 && std::isfinite(command.time_s)) game_.set_game_time(command.time_s);
}

void Match::apply_trainer(const protocol::SetScore& command) {
  if (command.left >= 0 && command.right >= 0) game_.set_score(command.left, command.right);
}

void Match::apply_trainer(const protocol::RequestFullState&) { needs_full_frame_ = true; }

// killsim took effect when its frame arrived.
void Match::apply_trainer(const protocol::KillSim&) {}

// Nothing to acknowledge: the monitor stream carries no replies.
void Match::apply_trainer(const protocol::GetAck&) {}

// rcssmonitor3d's greeting: nothing to do.
void Match::apply_trainer(const protocol::MonitorInit&) {}

// Warned about when its frame arrived.
void Match::apply_trainer(const protocol::UnknownTrainerCommand&) {}

}  // namespace gaitforge::server
