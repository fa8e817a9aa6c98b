// One running match without sockets: the world, the game, the agents and what they are owed.
// The server feeds it frames and calls step() once per cycle; it hands back percept and monitor
// payloads. Everything here runs on the server's one thread.
#pragma once

#include <array>
#include <deque>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gaitforge/protocol/effector.hpp"
#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "gaitforge/protocol/trainer.hpp"
#include "gaitforge/server/game.hpp"
#include "gaitforge/server/roster.hpp"
#include "gaitforge/server/settings.hpp"
#include "gaitforge/sim/sim.hpp"
#include "monitor_scene.hpp"
#include "warned_kinds.hpp"

namespace gaitforge::server {

using AgentId = int;

// Who a monitor frame is for: the live monitors share one delta base, the monitor log has its
// own (PROTOCOL.md §8.5: a log's deltas are relative to its own previous line).
enum class MonitorChannel : std::uint8_t { live, log };
inline constexpr int kMonitorChannelCount = 2;

// What an agent frame contained that the caller must know.
struct FrameEffects {
  bool syn = false;
};

class Match {
 public:
  explicit Match(const Settings& settings);

  // A TCP connection on the agent port: an empty agent that understands only `scene`.
  AgentId connect_agent();
  // The socket is gone: a body-less agent goes at once, a robot at the next game-control
  // update (right after the next physics step).
  void disconnect_agent(AgentId id);

  // Parses one agent frame and realises it as rcssserver3d's StartCycle does: hinge velocities
  // and say at once; scene, init, beam and pass stored for the next step (the last of each kind
  // counts). Commands for effectors the agent does not have yet are dropped with a warning.
  FrameEffects agent_frame(AgentId id, std::string_view frame);

  // A trainer frame from a monitor: its commands run at the start of the next step, in order.
  // An ignored command is logged once per kind and client when `warned` is that client's
  // record (a tool that sends it every cycle fills no log), every time without one.
  void trainer_frame(std::string_view frame, WarnedKinds* warned = nullptr);

  // In sync mode the server runs no cycle while this is false: no agent has a body or a
  // pending scene (and no robot waits for removal).
  bool has_work() const;

  // One cycle, in stages: trainer commands, pending scene/init/beam/pass, the physics step,
  // removals, game control (clock, referee, self-collision freeze), the percept of every agent,
  // then the cycle's fouls and structural changes handed to the monitor channels. The monitor
  // frames themselves are the caller's (their interval and kind are per channel and client).
  void step();

  std::int64_t cycle() const { return cycle_; }
  double time_s() const;
  bool has_body(AgentId id) const;
  // The percept generated at the end of the last step, to be sent now; nullptr if none.
  const std::string* percept(AgentId id) const;

  // Monitor frames (PROTOCOL.md §8). A full frame resets the channel's delta base (for the live
  // channel: of every monitor). The log channel collects fouls only once it has been used.
  std::string full_monitor_frame(MonitorChannel channel = MonitorChannel::live);
  std::string delta_monitor_frame(MonitorChannel channel = MonitorChannel::live);
  // Something structural changed (agent, body, team colours, reqfullstate) since the channel's
  // last full frame.
  bool needs_full_frame(MonitorChannel channel = MonitorChannel::live) const;

  // A monitor asked (killsim) to shut the server down.
  bool kill_requested() const { return kill_requested_; }

  // Test and benchmark access.
  const Game& game() const { return game_; }
  const sim::World& world() const { return world_; }
  std::optional<sim::RobotId> robot_of(AgentId id) const;

 private:
  struct Agent {
    AgentId id = 0;
    std::optional<sim::RobotId> robot;
    int robot_type = 0;
    TeamSide side = TeamSide::none;
    int unum = 0;
    bool report_team = false;  // the next GS carries (unum)(team) once
    bool disconnected = false;
    std::int64_t percepts = 0;  // generated so far: See on every third
    std::optional<int> pending_scene_type;
    std::optional<protocol::InitCommand> pending_init;
    std::optional<protocol::BeamCommand> pending_beam;
    bool pending_pass = false;
    int team_hear_credit = 2;
    int opponent_hear_credit = 2;
    std::vector<protocol::Hear> heard;
    std::string percept;
    bool percept_ready = false;
    WarnedKinds warned;  // ignored input already logged for this agent
  };

  Agent* find(AgentId id);
  const Agent* find(AgentId id) const;
  // Logs the first warning of its kind (and detail) for the agent; formats nothing otherwise.
  template <class... Args>
  void warn_once(Agent& agent, IgnoredInput kind, fmt::format_string<Args...> format, Args&&... args);
  template <class... Args>
  void warn_once_about(Agent& agent, IgnoredInput kind, std::string_view detail, fmt::format_string<Args...> format,
                       Args&&... args);

  // The stages of step(), in order.
  void run_trainer_queue();
  void realise_pending_commands();
  void step_physics();
  void remove_disconnected_agents();
  void control_game();
  void generate_percepts();
  // Hands the structural changes and fouls since the last call to every channel in use: the
  // last stage, and before each monitor frame for the changes between cycles.
  void distribute_monitor_events();

  // One agent command, as it arrives.
  void realise_command(Agent& agent, const protocol::SceneCommand& command, FrameEffects& effects);
  void realise_command(Agent& agent, const protocol::InitCommand& command, FrameEffects& effects);
  void realise_command(Agent& agent, const protocol::HingeCommand& command, FrameEffects& effects);
  void realise_command(Agent& agent, const protocol::BeamCommand& command, FrameEffects& effects);
  void realise_command(Agent& agent, const protocol::SayCommand& command, FrameEffects& effects);
  void realise_command(Agent& agent, const protocol::SynCommand& command, FrameEffects& effects);
  void realise_command(Agent& agent, const protocol::PassCommand& command, FrameEffects& effects);
  void realise_command(Agent& agent, const protocol::UnknownCommand& command, FrameEffects& effects);
  void no_effector(Agent& agent, std::string_view predicate);
  void say(Agent& speaker, const std::string& message);
  void realise_pending(Agent& agent);
  void build_body(Agent& agent, int robot_type);
  void realise_init(Agent& agent, const protocol::InitCommand& init);
  void realise_beam(Agent& agent, const protocol::BeamCommand& beam);
  void remove_body(Agent& agent);
  // One trainer command, at the start of the step after it arrived.
  void apply_trainer(const protocol::SetPlayMode& command);
  void apply_trainer(const protocol::KickOff& command);
  void apply_trainer(const protocol::DropBall& command);
  void apply_trainer(const protocol::SetBall& command);
  void apply_trainer(const protocol::SetAgent& command);
  void apply_trainer(const protocol::SelectPlayer& command);
  void apply_trainer(const protocol::KillPlayer& command);
  void apply_trainer(const protocol::ReposPlayer& command);
  void apply_trainer(const protocol::SetGameTime& command);
  void apply_trainer(const protocol::SetScore& command);
  void apply_trainer(const protocol::RequestFullState& command);
  void apply_trainer(const protocol::KillSim& command);
  void apply_trainer(const protocol::GetAck& command);
  void apply_trainer(const protocol::MonitorInit& command);
  void apply_trainer(const protocol::UnknownTrainerCommand& command);
  Agent* agent_by_ref(const protocol::PlayerRef& ref);
  void apply_orders(const RefereeOrders& orders);
  FieldView field_view() const;
  void update_self_collisions();
  void lift_all_freezes();
  void generate_percept(Agent& agent);
  // The whole scene tree, rebuilt (full frames) or, while its shape holds, only its moving
  // transforms (the ball, the robots' bodies) brought up to date: false if the shape changed.
  void build_scene();
  bool move_scene();
  struct ChannelState;
  ChannelState& channel_state(MonitorChannel channel);
  // The first scene node a channel's frames carry: the ball's for a ground-truth-only stream.
  std::size_t scene_start(MonitorChannel channel) const;
  protocol::MonitorGameState monitor_state(ChannelState& channel, bool full);

  Settings settings_;
  sim::World world_;
  Game game_;
  Roster roster_;
  std::mt19937_64 random_;  // beam noise, coin tosses
  std::mt19937_64 vision_noise_;
  std::vector<Agent> agents_;  // in connection order: the monitor's top-level order
  AgentId next_agent_id_ = 1;
  std::deque<protocol::TrainerCommand> trainer_queue_;
  std::int64_t cycle_ = 0;
  bool kill_requested_ = false;
  bool needs_full_frame_ = true;  // a structural change not yet handed to the channels
  std::optional<std::pair<TeamSide, int>> selected_;

  // Self-collision freeze per robot slot and joint: game time until which it is frozen, and until
  // which it may not be frozen again.
  struct FreezeState {
    double frozen_until_s = -1.0;
    double thaw_until_s = -1.0;
  };
  std::map<std::pair<int, int>, FreezeState> freezes_;
  std::vector<protocol::Foul> new_fouls_;  // not yet handed to the channels
  int foul_count_ = 0;

  // Monitor bookkeeping per channel: items are sent when they change.
  std::vector<protocol::SceneNode> static_nodes_;
  std::vector<protocol::SceneNode> scene_;  // the scene as last written
  std::vector<sim::Transform> moved_bodies_;  // move_scene's scratch
  struct SentState {
    bool team_left = false;
    bool team_right = false;
    int half = -1;
    int score_left = -1;
    int score_right = -1;
    int play_mode = -1;
  };
  struct ChannelState {
    bool used = false;  // an unused channel collects no fouls
    bool needs_full = true;
    DeltaEncoder delta;
    std::vector<protocol::SceneNode> delta_nodes;  // the last delta's tree, reused by the next
    std::size_t frame_bytes = 0;                   // the last frame's size, reserved for the next
    SentState sent;
    std::vector<protocol::Foul> fouls;  // since the channel's last frame
  };
  std::array<ChannelState, kMonitorChannelCount> channels_;
};

}  // namespace gaitforge::server
