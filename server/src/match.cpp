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
constexpr std::size_t kQuotedCommandBytes = 60;  // of an ignored trainer command, in its warning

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

TeamSide side_of(protocol::TrainerTeam team) {
  switch (team) {
    case protocol::TrainerTeam::left: return TeamSide::left;
    case protocol::TrainerTeam::right: return TeamSide::right;
    default: return TeamSide::none;
  }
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

void Match::warn_once(Agent& agent, std::string_view key, std::string_view message) {
  if (agent.warned.insert(std::string(key)).second) {
    spdlog::warn("agent {}: {} (further ones not logged)", agent.id, message);
  }
}

FrameEffects Match::agent_frame(AgentId id, std::string_view frame) {
  FrameEffects effects;
  Agent* agent = find(id);
  if (agent == nullptr || agent->disconnected) return effects;
  const protocol::AgentCommands parsed = protocol::parse_agent_commands(frame);
  for (const auto& warning : parsed.warnings) {
    warn_once(*agent, warning.message(), fmt::format("{} at byte {}", warning.message(), *warning.offset()));
  }
  if (parsed.error) {
    warn_once(*agent, parsed.error->message(),
              fmt::format("{} at byte {}; the rest of that frame was ignored", parsed.error->message(),
                          *parsed.error->offset()));
  }
  for (const auto& command : parsed.commands) realise_command(*agent, command, effects);
  return effects;
}

void Match::realise_command(Agent& agent, const protocol::AgentCommand& command, FrameEffects& effects) {
  auto no_effector = [&](std::string_view name) {
    warn_once(agent, fmt::format("no effector {}", name),
              fmt::format("no effector registered for predicate {}", name));
  };
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, protocol::SceneCommand>) {
          if (agent.robot || agent.pending_scene_type) {
            warn_once(agent, "second scene", "a second scene is ignored");
            return;
          }
          const std::string_view path = c.rsg_path;
          int type = 0;
          if (path.ends_with("nao_hetero.rsg")) {
            type = c.robot_type.value_or(0);
          } else if (!path.ends_with("nao.rsg")) {
            warn_once(agent, "scene", fmt::format("unknown scene {}; this server builds NAOs only", path));
            return;
          }
          if (type < 0 || type >= nao::kRobotTypeCount) {
            warn_once(agent, "scene", fmt::format("no robot type {} (0-4)", type));
            return;
          }
          agent.pending_scene_type = type;
        } else if constexpr (std::is_same_v<T, protocol::InitCommand>) {
          if (!agent.robot) return no_effector("init");
          agent.pending_init = c;
        } else if constexpr (std::is_same_v<T, protocol::HingeCommand>) {
          const auto joint = nao::joint_by_effector(c.effector);
          const bool has_joint = joint && (agent.robot_type == nao::kToeRobotType ||
                                           (*joint != nao::JointId::l_toe && *joint != nao::JointId::r_toe));
          if (!agent.robot || !has_joint) return no_effector(c.effector);
          sim::set_joint_velocity(world_, *agent.robot, *joint, c.velocity_rad_s);
        } else if constexpr (std::is_same_v<T, protocol::BeamCommand>) {
          if (!agent.robot) return no_effector("beam");
          agent.pending_beam = c;
        } else if constexpr (std::is_same_v<T, protocol::SayCommand>) {
          if (!agent.robot) return no_effector("say");
          say(agent, c.message);
        } else if constexpr (std::is_same_v<T, protocol::SynCommand>) {
          effects.syn = true;
        } else if constexpr (std::is_same_v<T, protocol::PassCommand>) {
          if (!agent.robot) return no_effector("pass");
          agent.pending_pass = true;
        } else {
          no_effector(c.name);
        }
      },
      command);
}

void Match::say(Agent& speaker, const std::string& message) {
  if (message.size() > kMaxSayLength) return;  // dropped silently, as upstream
  if (!say_message_valid(message)) {
    spdlog::error("agent {}: say message with a forbidden character rejected", speaker.id);
    return;
  }
  if (speaker.side == TeamSide::none) {
    warn_once(speaker, "say before init", "say before a successful init is ignored");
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
    warn_once(agent, "beam", "beam to a non-finite position ignored");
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

void Match::trainer_frame(std::string_view frame, WarnedKinds* warned) {
  const protocol::TrainerCommands parsed = protocol::parse_trainer_commands(frame);
  for (const auto& warning : parsed.warnings) {
    const std::string_view command = frame.substr(std::min<std::size_t>(*warning.offset(), frame.size()));
    const std::string_view name = command.substr(0, command.find_first_of(" ()", 1));
    if (warned != nullptr && !warned->insert(fmt::format("{} {}", warning.message(), name)).second) continue;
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

void Match::apply_trainer(const protocol::TrainerCommand& command) {
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, protocol::SetPlayMode>) {
          if (const auto mode = play_mode_by_name(c.play_mode)) {
            game_.set_play_mode(*mode);
          } else {
            spdlog::warn("trainer: unknown play mode {}", c.play_mode);
          }
        } else if constexpr (std::is_same_v<T, protocol::KickOff>) {
          apply_orders(game_.kick_off(side_of(c.team), (random_() & 1U) != 0));
        } else if constexpr (std::is_same_v<T, protocol::DropBall>) {
          apply_orders(game_.drop_ball(field_view()));
        } else if constexpr (std::is_same_v<T, protocol::SetBall>) {
          const sim::BallState now = sim::ball(world_);
          const Eigen::Vector3d position = c.pos_m ? Eigen::Vector3d((*c.pos_m)[0], (*c.pos_m)[1], (*c.pos_m)[2]) : now.position_m;
          const Eigen::Vector3d velocity = c.vel_m_s ? Eigen::Vector3d((*c.vel_m_s)[0], (*c.vel_m_s)[1], (*c.vel_m_s)[2]) : now.velocity_m_s;
          if (position.allFinite() && velocity.allFinite()) sim::set_ball(world_, position, velocity);
        } else if constexpr (std::is_same_v<T, protocol::SetAgent>) {
          // As upstream: only a player named by both team and unum; anything less clears the selection.
          if (!c.player.team || !c.player.unum) {
            selected_.reset();
            return;
          }
          Agent* agent = agent_by_ref(c.player);
          if (agent == nullptr || !agent->robot) return;
          if (c.move) {
            const auto& m = *c.move;
            sim::place_robot(world_, *agent->robot, {{m[0], m[1], m[2]}, m[3]});
          } else if (c.pos_m) {
            // Rigidly, as the real trainer's pos: tilt, heading and joint angles kept.
            const auto& p = *c.pos_m;
            sim::move_robot(world_, *agent->robot, {p[0], p[1], p[2]});
          }
        } else if constexpr (std::is_same_v<T, protocol::SelectPlayer>) {
          if (c.player.unum && *c.player.unum < 0) {
            selected_.reset();
          } else if (c.player.team && c.player.unum) {
            selected_ = std::pair{side_of(*c.player.team), *c.player.unum};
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
        } else if constexpr (std::is_same_v<T, protocol::KillPlayer>) {
          if (Agent* agent = agent_by_ref(c.player)) {
            spdlog::info("trainer: agent {} killed", agent->id);
            remove_body(*agent);
          }
        } else if constexpr (std::is_same_v<T, protocol::ReposPlayer>) {
          if (Agent* agent = agent_by_ref(c.player)) apply_orders(game_.repos(field_view(), agent->side, agent->unum));
        } else if constexpr (std::is_same_v<T, protocol::SetGameTime>) {
          if (c.time_s >= 0.0 && std::isfinite(c.time_s)) game_.set_game_time(c.time_s);
        } else if constexpr (std::is_same_v<T, protocol::SetScore>) {
          if (c.left >= 0 && c.right >= 0) game_.set_score(c.left, c.right);
        } else if constexpr (std::is_same_v<T, protocol::RequestFullState>) {
          needs_full_frame_ = true;
        }
      },
      command);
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
  while (!trainer_queue_.empty()) {
    const protocol::TrainerCommand command = std::move(trainer_queue_.front());
    trainer_queue_.pop_front();
    apply_trainer(command);
  }
  for (auto& agent : agents_) {
    if (!agent.disconnected) realise_pending(agent);
  }

  sim::step(world_);
  ++cycle_;

  for (auto it = agents_.begin(); it != agents_.end();) {
    if (it->disconnected) {
      remove_body(*it);
      spdlog::info("agent {}: removed", it->id);
      it = agents_.erase(it);
    } else {
      ++it;
    }
  }
  // Without the referee the game only keeps the clock: the view would be built for nothing.
  apply_orders(game_.update(settings_.rules.referee ? field_view() : FieldView{}, sim::kStepS));
  if (settings_.rules.self_collision_freeze) {
    if (game_paused(game_.play_mode())) {
      lift_all_freezes();
    } else {
      update_self_collisions();
    }
  }
  for (auto& agent : agents_) {
    agent.team_hear_credit = std::min(kHearCreditMax, agent.team_hear_credit + 1);
    agent.opponent_hear_credit = std::min(kHearCreditMax, agent.opponent_hear_credit + 1);
    if (agent.robot) generate_percept(agent);
  }
}

}  // namespace gaitforge::server
