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
  std::vector<sim::Transform> bodies;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    bodies.clear();
    if (agents_[i].robot) sim::body_transforms(world_, *agents_[i].robot, bodies);
    if (!move_agent_node(scene_[static_nodes_.size() + 1 + i], bodies)) return false;
  }
  return true;
}

protocol::MonitorGameState Match::monitor_state(bool full) {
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
    sent_ = SentState{};
  }
  state.time_s = game_.game_time_s();
  if (!sent_.team_left && !roster_.team_name(TeamSide::left).empty()) {
    state.team_left = roster_.team_name(TeamSide::left);
    sent_.team_left = true;
  }
  if (!sent_.team_right && !roster_.team_name(TeamSide::right).empty()) {
    state.team_right = roster_.team_name(TeamSide::right);
    sent_.team_right = true;
  }
  auto changed = [](int& sent, int now, std::optional<int>& item) {
    if (sent != now) item = now;
    sent = now;
  };
  changed(sent_.half, game_.half(), state.half);
  changed(sent_.score_left, game_.score_left(), state.score_left);
  changed(sent_.score_right, game_.score_right(), state.score_right);
  changed(sent_.play_mode, play_mode_index(game_.play_mode()), state.play_mode);
  state.fouls = std::move(new_fouls_);
  new_fouls_.clear();
  state.pass_mode_score_wait_left_s = game_.pass_mode_score_wait_s(TeamSide::left);
  state.pass_mode_score_wait_right_s = game_.pass_mode_score_wait_s(TeamSide::right);
  return state;
}

std::string Match::full_monitor_frame() {
  protocol::MonitorFrame frame;
  frame.state = monitor_state(true);
  frame.kind = protocol::MonitorFrameKind::full;
  build_scene();
  frame.nodes = scene_;
  delta_.reset(frame.nodes);
  needs_full_frame_ = false;
  std::string out;
  protocol::write_monitor_frame(frame, out);
  return out;
}

std::string Match::delta_monitor_frame() {
  protocol::MonitorFrame frame;
  frame.state = monitor_state(false);
  frame.kind = protocol::MonitorFrameKind::delta;
  // Between full frames only transforms move (anything else sets needs_full_frame_).
  if (!move_scene()) build_scene();
  frame.nodes = delta_.delta(scene_);
  std::string out;
  protocol::write_monitor_frame(frame, out);
  return out;
}

}  // namespace gaitforge::server
