#include "gaitforge/agent/trial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "gaitforge/agent/support_polygon.hpp"
#include "gaitforge/protocol/effector.hpp"
#include "gaitforge/protocol/trainer.hpp"

namespace gaitforge::agent {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// A trainer move counts as done when the torso is this close to where it was sent.
constexpr double kPlacedToleranceM = 0.05;
// Weight of a new accelerometer reading in the smoothed gravity direction (fall without ground truth).
constexpr double kAccSmoothing = 0.2;

bool may_move_in(std::string_view play_mode) {
  return play_mode == "PlayOn" || play_mode == "KickOff_Left" || play_mode == "KickOff_Right";
}

protocol::TrainerTeam trainer_team(protocol::FieldSide side) {
  return side == protocol::FieldSide::left ? protocol::TrainerTeam::left : protocol::TrainerTeam::right;
}

double horizontal_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

std::string trainer_frame(const protocol::TrainerCommand& command) {
  std::string out;
  protocol::write_trainer_command(command, out);
  return out;
}

}  // namespace

std::string_view to_string(Phase phase) {
  switch (phase) {
    case Phase::awaiting_first_percept: return "connect";
    case Phase::awaiting_init: return "init";
    case Phase::awaiting_body: return "await-body";
    case Phase::placing: return "place";
    case Phase::settling: return "settle";
    case Phase::awaiting_play_mode: return "await-play";
    case Phase::ramp: return "ramp";
    case Phase::gait: return "gait";
    case Phase::getup: return "getup";
    case Phase::done: return "done";
  }
  return "?";
}

Trial::Trial(AgentConfig config)
    : config_(std::move(config)),
      controller_(config_.robot_type, config_.gait.control),
      tracker_(config_.robot_type),
      heading_(config_.gait.heading) {}

std::string Trial::opening_frame() const { return scene_frame(config_.robot_type); }

Status Trial::on_monitor_frame(std::string_view frame) {
  Status applied = tracker_.apply(frame);
  if (!applied.ok()) return applied;
  if (!unum_ || !side_) return success();
  truth_ = tracker_.read(*side_, *unum_);
  truth_frame_ = static_cast<std::uint64_t>(tracker_.frames());
  if (truth_.robot && truth_.robot->centre_of_mass_m) {
    release_rows(zmp_filter_.add(truth_frame_, truth_.game_time_s, *truth_.robot->centre_of_mass_m));
  }
  return success();
}

Expected<CycleOutput> Trial::on_percept(std::string_view frame) {
  const Status status = protocol::parse_percept(frame, percept_, {protocol::NumberMode::lenient, {}});
  ++percepts_;
  if (!status.ok()) {
    return Error{fmt::format("percept {}: {} at byte {}", percepts_, status.error().message(), *status.error().offset())};
  }
  read_percept();
  CycleOutput out;
  if (phase_ == Phase::done) return out;
  Status advanced = advance(out);
  if (!advanced.ok()) return advanced.error();
  if (phase_ != Phase::done) compose(out);
  record_row();
  return out;
}

void Trial::read_percept() {
  if (percept_.time_s) now_s_ = *percept_.time_s;
  if (percept_.game_state) {
    play_mode_ = percept_.game_state->play_mode;
    if (percept_.game_state->unum) unum_ = *percept_.game_state->unum;
    if (percept_.game_state->team) {
      side_ = *percept_.game_state->team == "right" ? protocol::FieldSide::right : protocol::FieldSide::left;
    }
  }
  for (const protocol::JointAngle& joint : percept_.joints) {
    if (std::optional<nao::JointId> id = nao::joint_by_perceptor(joint.name)) measured_deg_[nao::index(*id)] = joint.angle_deg;
  }
  for (const bool left : {true, false}) {
    const bool loaded = std::any_of(percept_.force_resistance.begin(), percept_.force_resistance.end(),
                                    [&](const protocol::ForceResistance& frp) {
                                      const Eigen::Vector3d f(frp.f_n[0], frp.f_n[1], frp.f_n[2]);
                                      return frp.name.starts_with(left ? 'l' : 'r') && f.norm() >= kTouchdownForceN;
                                    });
    touched_down_[left ? 0 : 1] = loaded && !foot_loaded_[left ? 0 : 1];
    foot_loaded_[left ? 0 : 1] = loaded;
  }
  if (percept_.gyro) gyro_deg_s_ = {percept_.gyro->rate_deg_s[0], percept_.gyro->rate_deg_s[1], percept_.gyro->rate_deg_s[2]};
  if (percept_.acc) {
    const Eigen::Vector3d acc(percept_.acc->acc_m_s2[0], percept_.acc->acc_m_s2[1], percept_.acc->acc_m_s2[2]);
    smoothed_acc_ += kAccSmoothing * (acc - smoothed_acc_);
  }
  if (percept_.vision) {
    const protocol::Vision& vision = *percept_.vision;
    if (vision.mypos_m && vision.ballpos_m) {
      // The optional true-position senses (mypos is the camera, above the torso centre).
      ball_seen_m_ = std::hypot((*vision.ballpos_m)[0] - (*vision.mypos_m)[0], (*vision.ballpos_m)[1] - (*vision.mypos_m)[1]);
    } else {
      for (const protocol::SeenObject& object : vision.objects) {
        if (object.name == "B") ball_seen_m_ = object.pol.distance_m * std::cos(object.pol.vertical_deg * kRadPerDeg);
      }
    }
  }
}

Status Trial::advance(CycleOutput& out) {
  const int waited = percepts_ - phase_started_at_;
  auto enter = [&](Phase next) {
    phase_ = next;
    phase_started_at_ = percepts_;
  };
  switch (phase_) {
    case Phase::awaiting_first_percept: {
      const protocol::AgentCommand init = protocol::InitCommand{config_.unum, config_.team_name};
      protocol::write_agent_command(init, out.agent_frame);
      enter(Phase::awaiting_init);
      return success();
    }
    case Phase::awaiting_init:
      if (!unum_ || !side_) {
        if (waited > kInitTimeoutCycles) return refused_init(config_.unum, config_.team_name);
        return success();
      }
      if (config_.beam) {
        const protocol::AgentCommand beam = protocol::BeamCommand{(*config_.beam)[0], (*config_.beam)[1], (*config_.beam)[2]};
        protocol::write_agent_command(beam, out.agent_frame);
      }
      enter(config_.use_trainer ? Phase::awaiting_body : Phase::awaiting_play_mode);
      return success();
    case Phase::awaiting_body: {
      truth_ = tracker_.read(*side_, *unum_);
      truth_frame_ = static_cast<std::uint64_t>(tracker_.frames());
      if (!truth_.robot) {
        if (waited > kBodyTimeoutCycles) {
          return Error{fmt::format("the monitor stream never showed this robot ({} team, unum {}) in {} percepts ({} monitor frames)",
                                   *side_ == protocol::FieldSide::left ? "left" : "right", *unum_, kBodyTimeoutCycles,
                                   tracker_.frames())};
        }
        return success();
      }
      const TrialSettings& trial = config_.gait.trial;
      protocol::SetAgent move;
      move.player = {trainer_team(*side_), *unum_};
      // The trainer's yaw 0 faces +y (the body's forward axis); the params' 0 faces +x.
      move.move = std::array<double, 4>{trial.start_x_m, trial.start_y_m, kPlacementHeightM, trial.start_yaw_deg - 90.0};
      out.trainer_frames.push_back(trainer_frame(move));
      enter(Phase::placing);
      return success();
    }
    case Phase::placing: {
      const TrialSettings& trial = config_.gait.trial;
      const bool placed = truth_.robot && std::hypot(truth_.robot->torso_m.x() - trial.start_x_m,
                                                     truth_.robot->torso_m.y() - trial.start_y_m) < kPlacedToleranceM;
      if (!placed) {
        if (waited > kPlaceTimeoutCycles) {
          return Error{fmt::format("the server did not carry out the trainer move to ({}, {}) within {} percepts",
                                   trial.start_x_m, trial.start_y_m, kPlaceTimeoutCycles)};
        }
        return success();
      }
      placed_at_s_ = now_s_;
      enter(Phase::settling);
      [[fallthrough]];
    }
    case Phase::settling:
      if (now_s_ - placed_at_s_ + 1e-9 < config_.gait.trial.settle_s) return success();
      if (config_.gait.fitness.kind == FitnessKind::getup) {
        start_getup(out);
      } else {
        start_motion();
      }
      return success();
    case Phase::awaiting_play_mode:
      if (may_move_in(play_mode_)) {
        placed_at_s_ = now_s_;
        start_motion();
      }
      return success();
    case Phase::ramp:
      if (fallen()) {
        finish();
        return success();
      }
      if (now_s_ - motion_started_at_s_ + 1e-9 >= plan_->ramp_s()) start_gait(out);
      return success();
    case Phase::gait: {
      gait_time_s_ = now_s_ - motion_started_at_s_ - plan_->ramp_s();
      if (config_.gait.phase_reset) {
        for (const nao::Side side : {nao::Side::left, nao::Side::right}) {
          if (!touched_down_[side == nao::Side::left ? 0 : 1]) continue;
          gait_clock_shift_s_ += phase_reset_shift_s(*config_.gait.phase_reset, side, gait_time_s_ + gait_clock_shift_s_,
                                                     config_.gait.gait.period_s);
        }
      }
      heading_.update(gyro_deg_s_.z(), now_s_ - heading_updated_at_s_);
      heading_updated_at_s_ = now_s_;
      oscillation_.add_deg_s(gyro_deg_s_);
      if (path_ && truth_.robot) path_->add(truth_.robot->torso_m, heading_deg(truth_.robot->torso_rotation));
      const std::optional<double> length =
          config_.use_trainer ? std::optional<double>(config_.gait.trial.length_s) : config_.run_length_s;
      if (fallen() || (length && gait_time_s_ + 1e-9 >= *length)) finish();
      return success();
    }
    case Phase::getup:
      if (truth_.robot) getup_->update(now_s_, measured_deg_, *truth_.robot);
      if (getup_->done()) finish();
      return success();
    case Phase::done:
      return success();
  }
  return success();
}

void Trial::start_getup(CycleOutput& out) {
  const FitnessSettings& fitness = config_.gait.fitness;
  getup_.emplace(perturbed(*fitness.lay_down, fitness.lay_down_perturb_deg, config_.gait.trial.seed), *config_.gait.motion,
                 config_.gait.trial.length_s, config_.robot_type);
  getup_->start(now_s_, measured_deg_);
  phase_ = Phase::getup;
  phase_started_at_ = percepts_;
  set_play_on(out);
}

void Trial::set_play_on(CycleOutput& out) const {
  out.trainer_frames.push_back(trainer_frame(protocol::SetPlayMode{"PlayOn"}));
  protocol::SetBall ball;
  ball.pos_m = std::array<double, 3>{config_.gait.trial.ball_x_m, config_.gait.trial.ball_y_m, kBallRadiusM};
  out.trainer_frames.push_back(trainer_frame(ball));
}

void Trial::start_motion() {
  plan_.emplace(config_.gait.gait, config_.gait.trial.ramp_s, measured_deg_);
  motion_started_at_s_ = now_s_;
  phase_ = Phase::ramp;
  phase_started_at_ = percepts_;
}

void Trial::start_gait(CycleOutput& out) {
  phase_ = Phase::gait;
  phase_started_at_ = percepts_;
  gait_time_s_ = 0.0;
  heading_.reset();
  heading_.command_yaw_rate_deg_s(config_.gait.trial.commanded_yaw_rate_deg_s);
  heading_updated_at_s_ = now_s_;
  if (truth_.robot) {
    gait_start_torso_m_ = truth_.robot->torso_m;
    path_.emplace(truth_.robot->torso_m, heading_deg(truth_.robot->torso_rotation));
  }
  if (config_.use_trainer) set_play_on(out);
}

bool Trial::fallen() const {
  if (truth_.robot) return has_fallen(truth_.robot->torso_rotation.col(2), truth_.robot->torso_m.z());
  // Without ground truth: the smoothed accelerometer points along the body's up axis when upright.
  return is_tilted_over(smoothed_acc_);
}

void Trial::finish() {
  fell_ = fallen();
  if (fell_) fell_at_s_ = trial_time_s();
  ended_at_s_ = now_s_;
  phase_ = Phase::done;
  phase_started_at_ = percepts_;
}

double Trial::trial_time_s() const {
  const bool placed = phase_ == Phase::settling || phase_ == Phase::ramp || phase_ == Phase::gait || phase_ == Phase::getup || phase_ == Phase::done;
  return placed ? now_s_ - placed_at_s_ : -1.0;
}

TrialOutcome Trial::outcome() const {
  TrialOutcome result;
  result.theta_rad_s = oscillation_.theta_rad_s();
  result.fell = fell_;
  result.fell_at_s = fell_at_s_;
  result.sim_time_s = phase_ == Phase::done ? ended_at_s_ - placed_at_s_ : std::max(0.0, trial_time_s());
  if (truth_.robot) {
    const Eigen::Vector3d ball = truth_.ball_m.value_or(
        Eigen::Vector3d(config_.gait.trial.ball_x_m, config_.gait.trial.ball_y_m, kBallRadiusM));
    result.d_ball_m = horizontal_distance(truth_.robot->torso_m, ball);
    result.distance_m = gait_start_torso_m_ ? horizontal_distance(truth_.robot->torso_m, *gait_start_torso_m_) : 0.0;
  } else {
    result.d_ball_m = ball_seen_m_.value_or(kNaN);
    result.distance_m = kNaN;
  }
  result.speed_m_s = gait_time_s_ > 0.0 ? result.distance_m / gait_time_s_ : 0.0;
  if (path_) {
    result.forward_m = path_->forward_m();
    result.forward_speed_m_s = gait_time_s_ > 0.0 ? result.forward_m / gait_time_s_ : 0.0;
    result.heading_drift_deg = path_->heading_drift_deg();
    result.heading_drift_max_deg = path_->heading_drift_max_deg();
    result.lateral_deviation_m = path_->lateral_deviation_m();
    result.position_drift_max_m = path_->displacement_max_m();
    result.turn_rate_deg_s = gait_time_s_ > 0.0 ? result.heading_drift_deg / gait_time_s_ : 0.0;
  } else if (!truth_.robot) {
    result.forward_m = result.forward_speed_m_s = kNaN;
    result.heading_drift_deg = result.heading_drift_max_deg = result.lateral_deviation_m = kNaN;
    result.position_drift_max_m = result.turn_rate_deg_s = kNaN;
  }
  result.support_margin_min_m = support_margin_min_m_;
  if (getup_) result.getup = getup_->result();
  result.fitness = trial_fitness(result, config_.gait.fitness, config_.gait.trial.fall_penalty);
  return result;
}

void Trial::compose(CycleOutput& out) {
  has_target_ = (plan_.has_value() && (phase_ == Phase::ramp || phase_ == Phase::gait)) || phase_ == Phase::getup;
  if (has_target_) {
    JointAngles after{};
    if (phase_ == Phase::getup) {
      getup_->targets_deg(now_s_ + kCycleS, target_deg_);
      getup_->targets_deg(now_s_ + 2 * kCycleS, after);
    } else {
      const double t = now_s_ - motion_started_at_s_ + gait_clock_shift_s_;
      plan_->targets_deg(t + kCycleS, target_deg_);
      plan_->targets_deg(t + 2 * kCycleS, after);
    }
    if (phase_ == Phase::gait) {
      // The latest rates shift both targets alike: the trajectory's feed-forward stays, the P term follows.
      add_gyro_feedback(config_.gait.feedback, gyro_deg_s_, target_deg_);
      add_gyro_feedback(config_.gait.feedback, gyro_deg_s_, after);
      heading_.add_steering(target_deg_);
      heading_.add_steering(after);
    }
    controller_.command(measured_deg_, target_deg_, after, velocity_rad_s_);
    for (int i = 0; i < nao::kJointCount; ++i) target_deg_[i] = controller_.limited_target_deg(static_cast<nao::JointId>(i), target_deg_[i]);
  } else {
    velocity_rad_s_.fill(0.0);
    controller_.set_sent(velocity_rad_s_);
  }
  for (const nao::JointSpec& spec : nao::joints_of_type(config_.robot_type)) {
    const protocol::AgentCommand hinge = protocol::HingeCommand{std::string(spec.effector), velocity_rad_s_[nao::index(spec.id)]};
    protocol::write_agent_command(hinge, out.agent_frame);
  }
  protocol::write_agent_command(protocol::SynCommand{}, out.agent_frame);
}

void Trial::record_row() {
  TraceRow row;
  row.phase = to_string(phase_);
  row.has_truth = tracker_.frames() > 0;
  row.support = foot_support(config_.robot_type, truth_.robot, percept_.force_resistance);
  // The support margin needs only the phase and the support; the rest is for the trace.
  if (trace_ != nullptr) {
    row.sim_time_s = now_s_;
    row.trial_time_s = trial_time_s();
    if (row.has_truth) row.truth = truth_;
    row.gyro_deg_s = gyro_deg_s_;
    if (has_target_) row.target_deg = target_deg_;
    row.measured_deg = measured_deg_;
    row.velocity_rad_s = velocity_rad_s_;
  }
  pending_rows_.emplace_back(row.has_truth ? truth_frame_ : 0, std::move(row));
  release_rows(std::nullopt);
}

void Trial::release_rows(const std::optional<ZmpSample>& resolved) {
  while (!pending_rows_.empty()) {
    auto& [frame, row] = pending_rows_.front();
    if (resolved && frame == resolved->frame) {
      release_row(row, resolved->zmp_m);
    } else if (!zmp_filter_.awaits(frame)) {
      release_row(row, std::nullopt);
    } else {
      return;
    }
    pending_rows_.pop_front();
  }
}

void Trial::release_row(TraceRow& row, std::optional<Eigen::Vector2d> zmp_m) {
  row.zmp_m = zmp_m;
  if (zmp_m && !row.support.polygon_m.empty()) {
    row.support_margin_m = signed_distance_m(*zmp_m, row.support.polygon_m);
    if (row.phase == to_string(Phase::gait) && (std::isnan(support_margin_min_m_) || *row.support_margin_m < support_margin_min_m_)) {
      support_margin_min_m_ = *row.support_margin_m;
    }
  }
  if (trace_ != nullptr) trace_->write(row);
}

Status Trial::close_trace() {
  for (auto& [frame, row] : pending_rows_) release_row(row, std::nullopt);
  pending_rows_.clear();
  if (trace_ == nullptr) return success();
  return trace_->close();
}

}  // namespace gaitforge::agent
