#include "match.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <spdlog/spdlog.h>

#include "gaitforge/server/beam.hpp"

namespace gaitforge::server {
namespace {

constexpr double kHearRangeM = 50.0;
constexpr std::size_t kMaxSayLength = 20;
constexpr int kHearCreditMax = 2;
constexpr int kHearCost = 2;

sim::WorldConfig world_config(const Settings& settings) {
  sim::WorldConfig config;
  config.seed = settings.seed;
  config.field_length_m = settings.field.length_m;
  config.field_width_m = settings.field.width_m;
  config.goal_width_m = settings.field.goal_width_m;
  config.goal_depth_m = settings.field.goal_depth_m;
  config.goal_height_m = settings.field.goal_height_m;
  config.ball_radius_m = settings.field.ball_radius_m;
  config.ball_mass_kg = settings.field.ball_mass_kg;
  return config;
}

bool say_message_valid(std::string_view message) {
  return std::all_of(message.begin(), message.end(), [](char c) {
    return c > 0x20 && c <= 0x7e && c != '(' && c != ')';
  });
}

}  // namespace

Match::Match(const Settings& settings)
    : settings_(settings),
      world_(world_config(settings)),
      game_(settings.rules, settings.field, sim::kStepS),
      roster_(settings.rules, settings.field),
      random_(settings.seed),
      vision_noise_(settings.seed ^ 0x9e3779b97f4a7c15ULL),
      static_nodes_(static_scene_nodes(settings.field)) {}

Match::Agent* Match::find(AgentId id) {
  for (auto& agent : agents_) {
    if (agent.id == id) return &agent;
  }
  return nullptr;
}

const Match::Agent* Match::find(AgentId id) const { return const_cast<Match*>(this)->find(id); }

double Match::time_s() const { return sim::time_s(world_); }

bool Match::has_body(AgentId id) const {
  const Agent* agent = find(id);
  return agent != nullptr && agent->robot.has_value();
}

std::optional<sim::RobotId> Match::robot_of(AgentId id) const {
  const Agent* agent = find(id);
  return agent != nullptr ? agent->robot : std::nullopt;
}

const std::string* Match::percept(AgentId id) const {
  const Agent* agent = find(id);
  return agent != nullptr && agent->percept_ready && agent->robot ? &agent->percept : nullptr;
}

bool Match::has_work() const {
  return std::any_of(agents_.begin(), agents_.end(), [](const Agent& agent) {
    return agent.robot.has_value() || (agent.pending_scene_type.has_value() && !agent.disconnected);
  });
}

AgentId Match::connect_agent() {
  Agent agent;
  agent.id = next_agent_id_++;
  agents_.push_back(std::move(agent));
  needs_full_frame_ = true;
  return agents_.back().id;
}

void Match::disconnect_agent(AgentId id) {
  Agent* agent = find(id);
  if (agent == nullptr) return;
  agent->disconnected = true;
  if (!agent->robot) {
    agents_.erase(std::find_if(agents_.begin(), agents_.end(), [id](const Agent& a) { return a.id == id; }));
    needs_full_frame_ = true;
  }
}

template <class... Args>
void Match::warn_once(Agent& agent, IgnoredInput kind, fmt::format_string<Args...> format, Args&&... args) {
  if (agent.warned.first(kind)) {
    spdlog::warn("agent {}: {} (further ones not logged)", agent.id, fmt::format(format, std::forward<Args>(args)...));
  }
}

template <class... Args>
void Match::warn_once_about(Agent& agent, IgnoredInput kind, std::string_view detail, fmt::format_string<Args...> format,
                            Args&&... args) {
  if (agent.warned.first(kind, detail)) {
    spdlog::warn("agent {}: {} (further ones not logged)", agent.id, fmt::format(format, std::forward<Args>(args)...));
  }
}

FrameEffects Match::agent_frame(AgentId id, std::string_view frame) {
  FrameEffects effects;
  Agent* agent = find(id);
  if (agent == nullptr || agent->disconnected) return effects;
  const protocol::AgentCommands parsed = protocol::parse_agent_commands(frame);
  for (const auto& warning : parsed.warnings) {
    warn_once_about(*agent, IgnoredInput::frame_warning, warning.message(), "{} at byte {}", warning.message(),
                    *warning.offset());
  }
  if (parsed.error) {
    warn_once_about(*agent, IgnoredInput::frame_error, parsed.error->message(),
                    "{} at byte {}; the rest of that frame was ignored", parsed.error->message(),
                    *parsed.error->offset());
  }
  for (const auto& command : parsed.commands) {
    std::visit([&](const auto& c) { realise_command(*agent, c, effects); }, command);
  }
  return effects;
}

void Match::no_effector(Agent& agent, std::string_view predicate) {
  warn_once_about(agent, IgnoredInput::no_effector, predicate, "no effector registered for predicate {}", predicate);
}

void Match::realise_command(Agent& agent, const protocol::SceneCommand& command, FrameEffects&) {
  if (agent.robot || agent.pending_scene_type) {
    warn_once(agent, IgnoredInput::second_scene, "a second scene is ignored");
    return;
  }
  const std::string_view path = command.rsg_path;
  int type = 0;
  if (path.ends_with("nao_hetero.rsg")) {
    type = command.robot_type.value_or(0);
  } else if (!path.ends_with("nao.rsg")) {
    warn_once(agent, IgnoredInput::scene, "unknown scene {}; this server builds NAOs only", path);
    return;
  }
  if (type < 0 || type >= nao::kRobotTypeCount) {
    warn_once(agent, IgnoredInput::scene, "no robot type {} (0-4)", type);
    return;
  }
  agent.pending_scene_type = type;
}

void Match::realise_command(Agent& agent, const protocol::InitCommand& command, FrameEffects&) {
  if (!agent.robot) return no_effector(agent, "init");
  agent.pending_init = command;
}

void Match::realise_command(Agent& agent, const protocol::HingeCommand& command, FrameEffects&) {
  const auto joint = nao::joint_by_effector(command.effector);
  const bool has_joint = joint && (agent.robot_type == nao::kToeRobotType ||
                                   (*joint != nao::JointId::l_toe && *joint != nao::JointId::r_toe));
  if (!agent.robot || !has_joint) return no_effector(agent, command.effector);
  sim::set_joint_velocity(world_, *agent.robot, *joint, command.velocity_rad_s);
}

void Match::realise_command(Agent& agent, const protocol::BeamCommand& command, FrameEffects&) {
  if (!agent.robot) return no_effector(agent, "beam");
  agent.pending_beam = command;
}

void Match::realise_command(Agent& agent, const protocol::SayCommand& command, FrameEffects&) {
  if (!agent.robot) return no_effector(agent, "say");
  say(agent, command.message);
}

void Match::realise_command(Agent&, const protocol::SynCommand&, FrameEffects& effects) { effects.syn = true; }

void Match::realise_command(Agent& agent, const protocol::PassCommand&, FrameEffects&) {
  if (!agent.robot) return no_effector(agent, "pass");
  agent.pending_pass = true;
}

void Match::realise_command(Agent& agent, const protocol::UnknownCommand& command, FrameEffects&) {
  no_effector(agent, command.name);
}

void Match::say(Agent& speaker, const std::string& message) {
  if (message.size() > kMaxSayLength) return;  // dropped silently, as upstream
  if (!say_message_valid(message)) {
    spdlog::error("agent {}: say message with a forbidden character rejected", speaker.id);
    return;
  }
  if (speaker.side == TeamSide::none) {
    warn_once(speaker, IgnoredInput::say_before_init, "say before a successful init is ignored");
    return;
  }
  const Eigen::Vector3d from = sim::robot_truth(world_, *speaker.robot).torso.position_m;
  const std::optional<std::string> label =
      settings_.rules.label_messages ? std::optional<std::string>(roster_.team_name(speaker.side)) : std::nullopt;
  for (auto& listener : agents_) {
    if (!listener.robot || listener.side == TeamSide::none || listener.disconnected) continue;
    protocol::Hear hear{label, game_.game_time_s(), std::nullopt, message};
    if (&listener != &speaker) {
      const Eigen::Vector3d at = sim::robot_truth(world_, *listener.robot).torso.position_m;
      if ((from - at).norm() > kHearRangeM) continue;
      int& credit = listener.side == speaker.side ? listener.team_hear_credit : listener.opponent_hear_credit;
      if (credit < kHearCost) continue;
      credit -= kHearCost;
      const double flip = listener.side == TeamSide::right ? -1.0 : 1.0;
      hear.direction_deg = std::atan2(flip * (from.y() - at.y()), flip * (from.x() - at.x())) * 180.0 / std::numbers::pi;
    }
    listener.heard.push_back(std::move(hear));
  }
}

void Match::build_body(Agent& agent, int robot_type) {
  const auto robot = sim::add_robot(world_, robot_type);
  if (!robot) {
    spdlog::error("agent {}: no body built: {} robots exist already", agent.id, sim::kMaxRobots);
    return;
  }
  agent.robot = robot;
  agent.robot_type = robot_type;
  agent.percepts = -1;  // the real server sends no percept for the cycle that builds the robot
  needs_full_frame_ = true;
  spdlog::info("agent {}: body of robot type {} built", agent.id, robot_type);
}

void Match::realise_init(Agent& agent, const protocol::InitCommand& init) {
  if (agent.side != TeamSide::none) {
    spdlog::warn("agent {}: repeated init; moved to the next line-up place", agent.id);
    const Eigen::Vector2d place = roster_.next_line_up_position(agent.side);
    if (agent.robot) {
      sim::place_robot(world_, *agent.robot, {{place.x(), place.y(), settings_.field.agent_radius_m},
                                              agent.side == TeamSide::left ? -90.0 : 90.0});
    }
    return;
  }
  const std::string team = init.team_name.value_or("");
  InitOutcome outcome = team.empty() ? InitOutcome(Refused{"no team name"})
                                     : roster_.init(team, init.unum.value_or(0), agent.robot_type);
  if (const auto* refused = std::get_if<Refused>(&outcome)) {
    spdlog::error("agent {}: init failed: {}; the robot stays without a team", agent.id, refused->reason);
    sim::place_robot(world_, *agent.robot, {Eigen::Vector3d(0.0, 0.0, 10.0), 0.0});
    return;
  }
  const Granted granted = std::get<Granted>(outcome);
  agent.side = granted.side;
  agent.unum = granted.unum;
  agent.report_team = true;
  const Eigen::Vector2d place = roster_.next_line_up_position(agent.side);
  sim::place_robot(world_, *agent.robot,
                   {Eigen::Vector3d(place.x(), place.y(), settings_.field.agent_radius_m),
                    agent.side == TeamSide::left ? -90.0 : 90.0});
  needs_full_frame_ = true;
  spdlog::info("agent {}: team {} ({}), unum {}", agent.id, team, agent.side == TeamSide::left ? "left" : "right",
               agent.unum);
}

void Match::realise_beam(Agent& agent, const protocol::BeamCommand& beam) {
  if (agent.side == TeamSide::none || !beam_allowed(game_.play_mode())) return;
  const NoiseSettings& noise = settings_.noise;
  BeamNoise draw;
  draw.dx_m = sim::uniform_real(random_, -noise.beam_noise_xy_m, noise.beam_noise_xy_m);
  draw.dy_m = sim::uniform_real(random_, -noise.beam_noise_xy_m, noise.beam_noise_xy_m);
  draw.dangle_deg = sim::uniform_real(random_, -noise.beam_noise_angle_deg, noise.beam_noise_angle_deg);
  const auto placed = beam_placement(agent.side, beam.x_m, beam.y_m, beam.rot_deg, draw, settings_.field,
                                     settings_.rules.start_any_field_position);
  if (!placed) {
    warn_once(agent, IgnoredInput::beam, "beam to a non-finite position ignored");
    return;
  }
  sim::beam_robot(world_, *agent.robot, {placed->torso_m, placed->yaw_deg});
}

void Match::realise_pending(Agent& agent) {
  if (agent.pending_scene_type) build_body(agent, *agent.pending_scene_type);
  agent.pending_scene_type.reset();
  if (!agent.robot) return;
  if (agent.pending_init) realise_init(agent, *agent.pending_init);
  agent.pending_init.reset();
  if (agent.pending_beam) realise_beam(agent, *agent.pending_beam);
  agent.pending_beam.reset();
  if (agent.pending_pass && agent.side != TeamSide::none) {
    game_.request_pass(agent.side, sim::robot_truth(world_, *agent.robot).torso.position_m, field_view());
  }
  agent.pending_pass = false;
}

void Match::remove_body(Agent& agent) {
  if (!agent.robot) return;
  const int slot = agent.robot->slot;
  for (auto it = freezes_.begin(); it != freezes_.end();) {
    it = it->first.first == slot ? freezes_.erase(it) : std::next(it);
  }
  sim::remove_robot(world_, *agent.robot);
  roster_.release(agent.side, agent.unum, agent.robot_type);
  agent.robot.reset();
  agent.side = TeamSide::none;
  agent.unum = 0;
  agent.percept_ready = false;
  needs_full_frame_ = true;
}

void Match::apply_orders(const RefereeOrders& orders) {
  if (orders.ball_m) sim::set_ball(world_, *orders.ball_m);
  for (const auto& move : orders.moves) {
    for (auto& agent : agents_) {
      if (agent.robot && agent.side == move.side && agent.unum == move.unum) {
        const Eigen::Vector3d torso = sim::robot_truth(world_, *agent.robot).torso.position_m;
        // Rigidly, as the real referee moves agents: a fallen robot stays fallen where it lands.
        sim::move_robot(world_, *agent.robot, {move.xy_m.x(), move.xy_m.y(), move.z_m.value_or(torso.z())});
      }
    }
  }
  for (const auto& foul : orders.fouls) {
    new_fouls_.push_back({++foul_count_, static_cast<int>(foul.type), foul.side == TeamSide::left ? 1 : 2, foul.unum});
  }
}

FieldView Match::field_view() const {
  FieldView view;
  const sim::BallState ball = sim::ball(world_);
  view.ball_m = ball.position_m;
  view.ball_velocity_m_s = ball.velocity_m_s;
  std::vector<sim::Transform> bodies;
  for (const auto& agent : agents_) {
    if (agent.robot && !agent.disconnected) ++view.connected_agents;
    if (!agent.robot || agent.side == TeamSide::none) continue;
    const sim::RobotTruth truth = sim::robot_truth(world_, *agent.robot);
    PlayerOnField player{agent.side, agent.unum, truth.torso.position_m, truth.torso_velocity_m_s};
    sim::body_transforms(world_, *agent.robot, bodies);
    player.box_min_offset_m = player.box_max_offset_m = Eigen::Vector2d::Zero();
    for (const auto& body : bodies) {
      const Eigen::Vector2d offset = (body.position_m - truth.torso.position_m).head<2>();
      player.box_min_offset_m = player.box_min_offset_m.cwiseMin(offset);
      player.box_max_offset_m = player.box_max_offset_m.cwiseMax(offset);
    }
    // Body centres span less than the bodies themselves.
    constexpr double kBodyMarginM = 0.05;
    player.box_min_offset_m.array() -= kBodyMarginM;
    player.box_max_offset_m.array() += kBodyMarginM;
    view.players.push_back(player);
  }
  auto player_of = [&](sim::RobotId robot) -> std::optional<BallTouch> {
    for (const auto& agent : agents_) {
      if (agent.robot == robot && agent.side != TeamSide::none) return BallTouch{agent.side, agent.unum};
    }
    return std::nullopt;
  };
  std::vector<int> points_per_contact;
  for (const auto& contact : sim::last_contacts(world_)) {
    const auto who = player_of(contact.robot);
    if (!who) continue;
    if (contact.with_ball) {
      if (std::find(view.touches.begin(), view.touches.end(), *who) == view.touches.end()) view.touches.push_back(*who);
      continue;
    }
    const auto other = player_of(contact.other_robot);
    if (!other) continue;
    std::size_t i = 0;
    while (i < view.contacts.size() && !((view.contacts[i].a == *who && view.contacts[i].b == *other) ||
                                         (view.contacts[i].a == *other && view.contacts[i].b == *who))) {
      ++i;
    }
    if (i == view.contacts.size()) {
      view.contacts.push_back({*who, *other, Eigen::Vector3d::Zero()});
      points_per_contact.push_back(0);
    }
    // Running mean over every contact point of the two players (each geom pair weighs by its points).
    const int n = points_per_contact[i] += contact.point_count;
    view.contacts[i].mean_point_m += (contact.point_m - view.contacts[i].mean_point_m) * contact.point_count / n;
  }
  return view;
}

void Match::lift_all_freezes() {
  for (const auto& [key, state] : freezes_) {
    const sim::RobotId robot{key.first};
    if (state.frozen_until_s >= 0.0 && sim::has_robot(world_, robot)) {
      sim::set_joint_frozen(world_, robot, static_cast<nao::JointId>(key.second), false);
    }
  }
  freezes_.clear();
}

void Match::update_self_collisions() {
  const double now = game_.game_time_s();
  for (auto& [key, state] : freezes_) {
    if (state.frozen_until_s >= 0.0 && now >= state.frozen_until_s) {
      sim::set_joint_frozen(world_, sim::RobotId{key.first}, static_cast<nao::JointId>(key.second), false);
      state.frozen_until_s = -1.0;
    }
  }
  const RuleSettings& rules = settings_.rules;
  for (const auto& agent : agents_) {
    if (!agent.robot) continue;
    bool newly_frozen = false;
    for (const auto& collision : sim::self_collisions(world_, *agent.robot)) {
      spdlog::debug("agent {}: self-collision of bodies {} and {}", agent.id, nao::body_index(collision.a),
                    nao::body_index(collision.b));
      for (const nao::BodyId body : {collision.a, collision.b}) {
        for (const nao::JointId joint : nao::joints_frozen_by(body, agent.robot_type)) {
          FreezeState& state = freezes_[{agent.robot->slot, nao::index(joint)}];
          if (state.frozen_until_s >= 0.0 || now < state.thaw_until_s) continue;
          state.frozen_until_s = now + rules.self_collision_frozen_s;
          state.thaw_until_s = state.frozen_until_s + rules.self_collision_thaw_s;
          sim::set_joint_frozen(world_, *agent.robot, joint, true);
          newly_frozen = true;
        }
      }
    }
    if (newly_frozen && agent.side != TeamSide::none) {
      constexpr int kSelfCollisionFoul = 7;
      new_fouls_.push_back({++foul_count_, kSelfCollisionFoul, agent.side == TeamSide::left ? 1 : 2, agent.unum});
    }
  }
}

void Match::step() {
  run_trainer_queue();
  realise_pending_commands();
  step_physics();
  remove_disconnected_agents();
  control_game();
  generate_percepts();
  distribute_monitor_events();
}

void Match::run_trainer_queue() {
  while (!trainer_queue_.empty()) {
    const protocol::TrainerCommand command = std::move(trainer_queue_.front());
    trainer_queue_.pop_front();
    std::visit([&](const auto& c) { apply_trainer(c); }, command);
  }
}

void Match::realise_pending_commands() {
  for (auto& agent : agents_) {
    if (!agent.disconnected) realise_pending(agent);
  }
}

void Match::step_physics() {
  sim::step(world_);
  ++cycle_;
}

void Match::remove_disconnected_agents() {
  for (auto it = agents_.begin(); it != agents_.end();) {
    if (it->disconnected) {
      remove_body(*it);
      spdlog::info("agent {}: removed", it->id);
      it = agents_.erase(it);
    } else {
      ++it;
    }
  }
}

void Match::control_game() {
  // Without the referee the game only keeps the clock: the view would be built for nothing.
  apply_orders(game_.update(settings_.rules.referee ? field_view() : FieldView{}, sim::kStepS));
  if (settings_.rules.self_collision_freeze) {
    if (game_paused(game_.play_mode())) {
      lift_all_freezes();
    } else {
      update_self_collisions();
    }
  }
}

void Match::generate_percepts() {
  for (auto& agent : agents_) {
    agent.team_hear_credit = std::min(kHearCreditMax, agent.team_hear_credit + 1);
    agent.opponent_hear_credit = std::min(kHearCreditMax, agent.opponent_hear_credit + 1);
    if (agent.robot) generate_percept(agent);
  }
}

}  // namespace gaitforge::server
