// The percept of one agent after a step (PROTOCOL.md §6): values from the sim, bytes and order
// from protocol::write_percept.
#include <array>

#include "gaitforge/protocol/percept.hpp"
#include "match.hpp"

namespace gaitforge::server {
namespace {

constexpr int kVisionInterval = 3;  // See on every third percept, the first one included

// The order in which the real server's scene walk meets the landmarks: the left goal's posts,
// the right goal's (turned 180 deg, so -y first), then the corner flags.
constexpr std::array<sim::Landmark, sim::kLandmarkCount> kSceneOrder = {
    sim::Landmark::G1L, sim::Landmark::G2L, sim::Landmark::G2R, sim::Landmark::G1R,
    sim::Landmark::F1L, sim::Landmark::F2L, sim::Landmark::F1R, sim::Landmark::F2R};

constexpr std::array<std::string_view, sim::kFrpSensorCount> kFrpNames = {"rf", "lf", "rf1", "lf1"};

protocol::Polar polar(const sim::Polar& p) { return {p.distance_m, p.theta_deg, p.phi_deg}; }

protocol::Vec3 vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

void Match::generate_percept(Agent& agent) {
  if (agent.percepts < 0) {
    ++agent.percepts;
    return;
  }
  const sim::RobotId robot = *agent.robot;
  protocol::Percept p;
  p.time_s = time_s();

  protocol::GameState gs;
  if (agent.report_team) {
    gs.unum = agent.unum;
    gs.team = agent.side == TeamSide::left ? "left" : "right";
    agent.report_team = false;
  }
  if (settings_.rules.report_score) {
    gs.score_left = game_.score_left();
    gs.score_right = game_.score_right();
  }
  gs.game_time_s = game_.game_time_s();
  gs.play_mode = std::string(play_mode_name(game_.play_mode()));
  p.game_state = std::move(gs);
  p.hear = std::move(agent.heard);
  agent.heard.clear();

  const sim::RobotSensors sensors = sim::read_sensors(world_, robot);
  p.gyro = protocol::GyroRate{"torso", vec(sensors.gyro_deg_s)};
  p.acc = protocol::Accelerometer{"torso", vec(sensors.acc_m_s2)};
  for (const auto& spec : nao::joints_of_type(agent.robot_type)) {
    p.joints.push_back({std::string(spec.perceptor), sensors.angle_deg[static_cast<std::size_t>(nao::index(spec.id))]});
  }
  for (std::size_t i = 0; i < sensors.frp.size(); ++i) {
    if (!sensors.frp[i].present) continue;
    p.force_resistance.push_back({std::string(kFrpNames[i]), vec(sensors.frp[i].point_m), vec(sensors.frp[i].force_n)});
  }

  if (agent.percepts % kVisionInterval == 0) {
    std::vector<sim::RobotId> players;
    std::vector<const Agent*> player_agents;
    for (const auto& other : agents_) {
      if (other.robot && other.side != TeamSide::none) {
        players.push_back(*other.robot);
        player_agents.push_back(&other);
      }
    }
    sim::VisionRequest request;
    request.players = players;
    request.right_team = agent.side == TeamSide::right;
    request.add_noise = settings_.noise.vision_noise;
    const sim::VisionFrame seen = sim::see(world_, robot, request, vision_noise_);

    protocol::Vision vision;
    for (const sim::Landmark landmark : kSceneOrder) {
      for (const auto& l : seen.landmarks) {
        if (l.landmark == landmark) {
          vision.objects.push_back({std::string(sim::kLandmarks[static_cast<std::size_t>(landmark)].name), polar(l.polar)});
        }
      }
    }
    if (seen.ball) vision.objects.push_back({"B", polar(*seen.ball)});
    for (const auto& player : seen.players) {
      const auto index = static_cast<std::size_t>(std::find(players.begin(), players.end(), player.robot) - players.begin());
      if (index >= player_agents.size()) continue;
      protocol::SeenPlayer entry;
      entry.team = roster_.team_name(player_agents[index]->side);
      entry.id = player_agents[index]->unum;
      for (std::size_t part = 0; part < player.parts.size(); ++part) {
        if (player.parts[part]) entry.parts.push_back({std::string(sim::kPlayerPartNames[part]), polar(*player.parts[part])});
      }
      vision.players.push_back(std::move(entry));
    }
    if (settings_.senses.my_pos) vision.mypos_m = vec(seen.my_position_m);
    if (settings_.senses.my_orien) vision.myorien_deg = seen.my_orientation_deg;
    if (settings_.senses.ball_pos) vision.ballpos_m = vec(seen.ball_position_m);
    for (const auto& line : seen.lines) vision.lines.push_back({polar(line.from), polar(line.to)});
    p.vision = std::move(vision);
  }
  ++agent.percepts;

  agent.percept.clear();
  protocol::write_percept(p, agent.percept);
  agent.percept_ready = true;
}

}  // namespace gaitforge::server
