// Monitor frames of a match (PROTOCOL.md §8.2): the game-state items and the scene.
#include "gaitforge/protocol/monitor.hpp"
#include "match.hpp"

namespace gaitforge::server {

void Match::build_scene() {
  scene_ = static_nodes_;
  scene_.push_back(ball_node(sim::ball(world_), settings_.field));
  std::vector<sim::Transform> bodies;
  for (const auto& agent : agents_) {
    AgentScene scene;
    if (agent.robot) {
      sim::body_transforms(world_, *agent.robot, bodies);
      scene.bodies = bodies;
      scene.robot_type = agent.robot_type;
      scene.unum = agent.side == TeamSide::none ? 0 : agent.unum;
      scene.right_team = agent.side == TeamSide::right;
    }
    scene_.push_back(agent_node(scene));
  }
}

bool Match::move_scene() {
  if (scene_.size() != static_nodes_.size() + 1 + agents_.size()) return false;
  move_ball_node(scene_[static_nodes_.size()], sim::ball(world_));
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    moved_bodies_.clear();
    if (agents_[i].robot) sim::body_transforms(world_, *agents_[i].robot, moved_bodies_);
    if (!move_agent_node(scene_[static_nodes_.size() + 1 + i], moved_bodies_)) return false;
  }
  return true;
}

std::size_t Match::scene_start(MonitorChannel channel) const {
  const bool ground_truth_only = channel == MonitorChannel::live && settings_.monitor_stream.ground_truth_only;
  return ground_truth_only ? static_nodes_.size() : 0;
}

Match::ChannelState& Match::channel_state(MonitorChannel channel) {
  ChannelState& state = channels_[static_cast<std::size_t>(channel)];
  state.used = true;
  return state;
}

void Match::distribute_monitor_events() {
  // The log records from the first cycle; live monitors from the first frame sent to one.
  channels_[static_cast<std::size_t>(MonitorChannel::log)].used |= !settings_.monitor_log.path.empty();
  for (ChannelState& channel : channels_) {
    if (!channel.used) continue;
    if (needs_full_frame_) channel.needs_full = true;
    channel.fouls.insert(channel.fouls.end(), new_fouls_.begin(), new_fouls_.end());
  }
  needs_full_frame_ = false;
  new_fouls_.clear();
}

bool Match::needs_full_frame(MonitorChannel channel) const {
  return needs_full_frame_ || channels_[static_cast<std::size_t>(channel)].needs_full;
}

protocol::MonitorGameState Match::monitor_state(ChannelState& channel, bool full) {
  SentState& sent = channel.sent;
  protocol::MonitorGameState state;
  if (full) {
    const FieldSettings& f = settings_.field;
    const RuleSettings& r = settings_.rules;
    state.parameters = {{"FieldLength", f.length_m},
                        {"FieldWidth", f.width_m},
                        {"FieldHeight", f.height_m},
                        {"GoalWidth", f.goal_width_m},
                        {"GoalDepth", f.goal_depth_m},
                        {"GoalHeight", f.goal_height_m},
                        {"BorderSize", f.border_size_m},
                        {"FreeKickDistance", f.free_kick_distance_m},
                        {"WaitBeforeKickOff", r.wait_before_kick_off_s},
                        {"AgentRadius", f.agent_radius_m},
                        {"BallRadius", f.ball_radius_m},
                        {"BallMass", f.ball_mass_kg},
                        {"RuleGoalPauseTime", r.goal_pause_s},
                        {"RuleKickInPauseTime", r.kick_in_pause_s},
                        {"RuleHalfTime", r.half_time_s},
                        {"PassModeMinOppBallDist", r.pass_mode_min_opp_ball_dist_m},
                        {"PassModeDuration", r.pass_mode_duration_s}};
    for (int i = 0; i < kPlayModeCount; ++i) state.play_modes.emplace_back(play_mode_name(static_cast<PlayMode>(i)));
    sent = SentState{};
  }
  state.time_s = game_.game_time_s();
  if (!sent.team_left && !roster_.team_name(TeamSide::left).empty()) {
    state.team_left = roster_.team_name(TeamSide::left);
    sent.team_left = true;
  }
  if (!sent.team_right && !roster_.team_name(TeamSide::right).empty()) {
    state.team_right = roster_.team_name(TeamSide::right);
    sent.team_right = true;
  }
  auto changed = [](int& last, int now, std::optional<int>& item) {
    if (last != now) item = now;
    last = now;
  };
  changed(sent.half, game_.half(), state.half);
  changed(sent.score_left, game_.score_left(), state.score_left);
  changed(sent.score_right, game_.score_right(), state.score_right);
  changed(sent.play_mode, play_mode_index(game_.play_mode()), state.play_mode);
  state.fouls = std::move(channel.fouls);
  channel.fouls.clear();
  state.pass_mode_score_wait_left_s = game_.pass_mode_score_wait_s(TeamSide::left);
  state.pass_mode_score_wait_right_s = game_.pass_mode_score_wait_s(TeamSide::right);
  return state;
}

std::string Match::full_monitor_frame(MonitorChannel which) {
  ChannelState& channel = channel_state(which);
  distribute_monitor_events();
  protocol::MonitorFrame frame;
  frame.state = monitor_state(channel, true);
  frame.kind = protocol::MonitorFrameKind::full;
  build_scene();
  frame.nodes.assign(scene_.begin() + static_cast<std::ptrdiff_t>(scene_start(which)), scene_.end());
  channel.delta.reset(frame.nodes);
  channel.needs_full = false;
  std::string out;
  out.reserve(channel.frame_bytes);
  protocol::write_monitor_frame(frame, out);
  channel.frame_bytes = out.size();
  return out;
}

std::string Match::delta_monitor_frame(MonitorChannel which) {
  ChannelState& channel = channel_state(which);
  distribute_monitor_events();
  protocol::MonitorFrame frame;
  frame.state = monitor_state(channel, false);
  frame.kind = protocol::MonitorFrameKind::delta;
  // Between full frames only transforms move (anything else sets needs_full_frame_).
  if (!move_scene()) build_scene();
  channel.delta.delta(std::span(scene_).subspan(scene_start(which)), channel.delta_nodes);
  frame.nodes.swap(channel.delta_nodes);
  std::string out;
  out.reserve(channel.frame_bytes);
  protocol::write_monitor_frame(frame, out);
  frame.nodes.swap(channel.delta_nodes);
  channel.frame_bytes = out.size();
  return out;
}

}  // namespace gaitforge::server
