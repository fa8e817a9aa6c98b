#include "gaitforge/agent/player.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/protocol/effector.hpp"

namespace gaitforge::agent {
namespace {

// Weight of a new accelerometer reading in the smoothed gravity direction.
constexpr double kAccSmoothing = 0.2;
// A fallen robot counts as up again after the accelerometer has shown it upright this long.
constexpr double kUprightAgainS = 1.0;
// The head aims at the last estimate this long after the ball left the field of view.
constexpr double kAimAtLostBallS = 0.5;
// Standing (searching, at the ball): the body stands this long after its ramp before it moves on.
constexpr double kSettleS = 0.3;
// Walking: the bearing may exceed turn_beyond_deg this long after the walk's start before the
// player stops to turn (its first steps sway the camera), unless it exceeds twice that.
constexpr double kWalkBeforeTurningS = 1.0;

// Where the rules let a player move: not before kick-off, after a goal or after the game.
bool motion_allowed(std::string_view play_mode) {
  return play_mode != "BeforeKickOff" && play_mode != "Goal_Left" && play_mode != "Goal_Right" && play_mode != "GameOver";
}

// Where a beam has an effect (PROTOCOL.md §5.5).
bool beam_allowed(std::string_view play_mode) {
  return play_mode == "BeforeKickOff" || play_mode == "Goal_Left" || play_mode == "Goal_Right";
}

}  // namespace

bool lies_still_enough(double lain_s, double still_s, const GetupTiming& timing) {
  if (lain_s + 1e-9 >= timing.lie_at_most_s) return true;
  return lain_s + 1e-9 >= timing.lie_at_least_s && std::min(still_s, lain_s) + 1e-9 >= timing.still_for_s;
}

bool plays_front_motion(bool on_front, int failed_getups, const GetupTiming& timing, const GetupMotions& getups) {
  const bool other_side = timing.alternate_after_failure && failed_getups % 2 == 1 && (on_front ? getups.back : getups.front);
  return on_front != other_side;
}

std::string_view to_string(PlayerState state) {
  switch (state) {
    case PlayerState::connecting: return "connect";
    case PlayerState::awaiting_init: return "init";
    case PlayerState::waiting: return "wait-for-play";
    case PlayerState::searching: return "search";
    case PlayerState::turning_left: return "turn-left";
    case PlayerState::turning_right: return "turn-right";
    case PlayerState::walking: return "walk";
    case PlayerState::at_ball: return "at-ball";
    case PlayerState::fallen: return "fallen";
    case PlayerState::getting_up: return "get-up";
    case PlayerState::done: return "done";
  }
  return "?";
}

Player::Player(PlayerConfig config)
    : config_(std::move(config)),
      controller_(config_.robot_type, config_.file.walk.control),
      head_(config_.file.head),
      getup_(config_.robot_type) {}

std::string Player::opening_frame() const { return scene_frame(config_.robot_type); }

Expected<CycleOutput> Player::on_percept(std::string_view frame) {
  const Status status = protocol::parse_percept(frame, percept_, {protocol::NumberMode::lenient, {}});
  ++percepts_;
  if (!status.ok()) {
    return Error{fmt::format("percept {}: {} at byte {}", percepts_, status.error().message(), *status.error().offset())};
  }
  CycleOutput out;
  read_percept(out);
  if (state_ == PlayerState::done) return out;
  Status advanced = advance(out);
  if (!advanced.ok()) return advanced.error();
  if (state_ != PlayerState::done) compose(out);
  return out;
}

void Player::read_percept(CycleOutput& out) {
  if (percept_.time_s) now_s_ = *percept_.time_s;
  const double dt_s = last_percept_s_ ? now_s_ - *last_percept_s_ : 0.0;
  last_percept_s_ = now_s_;
  if (percept_.game_state) {
    const std::string previous = std::exchange(play_mode_, percept_.game_state->play_mode);
    if (percept_.game_state->unum) unum_ = *percept_.game_state->unum;
    // Beamed back for a new kick-off after a goal (the first beam follows init).
    if (unum_ && config_.beam && play_mode_ != previous && beam_allowed(play_mode_) && !previous.empty()) {
      const protocol::AgentCommand beam = protocol::BeamCommand{(*config_.beam)[0], (*config_.beam)[1], (*config_.beam)[2]};
      protocol::write_agent_command(beam, out.agent_frame);
    }
  }
  for (const protocol::JointAngle& joint : percept_.joints) {
    if (std::optional<nao::JointId> id = nao::joint_by_perceptor(joint.name)) measured_deg_[nao::index(*id)] = joint.angle_deg;
  }
  if (percept_.gyro) gyro_deg_s_ = {percept_.gyro->rate_deg_s[0], percept_.gyro->rate_deg_s[1], percept_.gyro->rate_deg_s[2]};
  if (gyro_deg_s_.norm() >= config_.file.getup_timing.still_below_deg_s) still_since_s_ = now_s_;
  if (percept_.acc) {
    const Eigen::Vector3d acc(percept_.acc->acc_m_s2[0], percept_.acc->acc_m_s2[1], percept_.acc->acc_m_s2[2]);
    smoothed_acc_ += kAccSmoothing * (acc - smoothed_acc_);
  }
  ball_.turn(gyro_deg_s_.z(), dt_s);
  teammates_.turn(gyro_deg_s_.z(), dt_s);
  if (body_.started()) body_.update(gyro_deg_s_.z(), dt_s);
  if (percept_.vision) {
    ball_.see(*percept_.vision, measured_deg_[nao::index(nao::JointId::neck_yaw)],
              measured_deg_[nao::index(nao::JointId::head_pitch)], now_s_);
    teammates_.see(*percept_.vision, config_.team_name, unum_.value_or(config_.unum), measured_deg_[nao::index(nao::JointId::neck_yaw)],
                   measured_deg_[nao::index(nao::JointId::head_pitch)], now_s_);
  }
}

Status Player::advance(CycleOutput& out) {
  switch (state_) {
    case PlayerState::connecting: {
      const protocol::AgentCommand init = protocol::InitCommand{config_.unum, config_.team_name};
      protocol::write_agent_command(init, out.agent_frame);
      enter(PlayerState::awaiting_init);
      return success();
    }
    case PlayerState::awaiting_init:
      if (!unum_) {
        if (percepts_ - state_started_at_ > kInitTimeoutCycles) return refused_init(config_.unum, config_.team_name);
        return success();
      }
      if (config_.beam) {
        const protocol::AgentCommand beam = protocol::BeamCommand{(*config_.beam)[0], (*config_.beam)[1], (*config_.beam)[2]};
        protocol::write_agent_command(beam, out.agent_frame);
      }
      enter(PlayerState::waiting);
      return success();
    case PlayerState::done:
      return success();
    default:
      break;
  }
  if (play_mode_ == "GameOver") {
    enter(PlayerState::done);
    return success();
  }
  if (!motion_allowed(play_mode_)) {
    if (state_ != PlayerState::waiting) enter(PlayerState::waiting);
    return success();
  }
  play();
  return success();
}

void Player::recover() {
  if (state_ == PlayerState::getting_up) {
    getup_.step(now_s_);
    if (!getup_.finished()) return;
    spdlog::debug("{:.2f} s: get-up ended {} (accelerometer {:.1f} {:.1f} {:.1f} m/s^2)", now_s_, tilted_over() ? "tilted" : "upright",
                  smoothed_acc_.x(), smoothed_acc_.y(), smoothed_acc_.z());
    if (tilted_over()) {
      ++failed_getups_;
      enter(PlayerState::fallen);  // try again
    } else {
      failed_getups_ = 0;
      enter(PlayerState::searching);
    }
    return;
  }
  if (!tilted_over()) {
    if (!upright_since_s_) upright_since_s_ = now_s_;
    if (now_s_ - *upright_since_s_ >= kUprightAgainS) {
      failed_getups_ = 0;
      enter(PlayerState::searching);
    }
    return;
  }
  upright_since_s_.reset();
  // Lying on the front, the body's forward axis points down: the accelerometer's y reads -g. A
  // failed get-up mostly leaves the robot lying as before, where the same motion fails again.
  const GetupTiming& timing = config_.file.getup_timing;
  const GetupMotions& getups = config_.file.getup_of_type(config_.robot_type);
  const bool on_front = smoothed_acc_.y() < 0.0;
  const bool front_motion = plays_front_motion(on_front, failed_getups_, timing, getups);
  const std::optional<KeyframeMotion>& motion = front_motion ? getups.front : getups.back;
  if (motion && lies_still_enough(now_s_ - state_started_at_s_, now_s_ - still_since_s_, timing)) {
    spdlog::debug("{:.2f} s: get-up from the {} with the {} motion (accelerometer {:.1f} {:.1f} {:.1f} m/s^2, gyro {:.0f} deg/s)", now_s_,
                  on_front ? "front" : "back", front_motion ? "front" : "back", smoothed_acc_.x(), smoothed_acc_.y(), smoothed_acc_.z(),
                  gyro_deg_s_.norm());
    getup_.start(*motion, now_s_, measured_deg_);
    enter(PlayerState::getting_up);
  }
}

void Player::play() {
  if (state_ == PlayerState::fallen || state_ == PlayerState::getting_up) {
    recover();
    return;
  }
  if (tilted_over()) {
    enter(PlayerState::fallen);
    return;
  }
  if (state_ == PlayerState::waiting) {
    ball_.forget();  // a trainer or the referee may have moved robot or ball meanwhile
    teammates_.forget();
    head_.reset(measured_deg_[nao::index(nao::JointId::neck_yaw)], measured_deg_[nao::index(nao::JointId::head_pitch)]);
    enter(PlayerState::searching);
  }
  const ApproachSettings& a = config_.file.approach;
  const double cycle_s = kCycleS;
  head_.update(ball_.seen_within(now_s_, kAimAtLostBallS) ? ball_.latest() : std::nullopt, cycle_s);
  if (!ball_.seen_within(now_s_, a.lost_after_s)) {
    if (state_ != PlayerState::searching && state_ != PlayerState::turning_right) enter(PlayerState::searching);
    // Searched this long with the head alone: the ball may hide behind the robot; turn as well.
    if (state_ == PlayerState::searching && now_s_ - state_started_at_s_ >= config_.file.head.search_turn_after_s) {
      enter(PlayerState::turning_right);
    }
    return;
  }
  approach(*ball_.latest());
  // Walking: head for the ball. Its bearing plus the heading estimate is the ball's direction in
  // the estimate's frame; between sightings the gyro turns both alike, so the command holds
  // until a sighting re-aims it.
  if (state_ == PlayerState::walking) body_.heading().command_heading_deg(body_.heading().heading_estimate_deg() + ball_.latest()->bearing_deg);
}

void Player::approach(const BallEstimate& ball) {
  const ApproachSettings& a = config_.file.approach;
  const double bearing = ball.bearing_deg;
  const PlayerState toward = bearing >= 0.0 ? PlayerState::turning_left : PlayerState::turning_right;
  const double in_state_s = now_s_ - state_started_at_s_;
  const bool settled = in_state_s >= standing_after_s_ + kSettleS;
  // Teammates nearer to the ball: stand back at their hold distance (restarting as far beyond it).
  const int nearer = teammates_nearer_to_ball(ball, teammates_.seen(), now_s_, config_.file.teammates);
  if (nearer != teammates_nearer_) spdlog::debug("{:.2f} s: {} teammates nearer to the ball", now_s_, nearer);
  teammates_nearer_ = nearer;
  const double stop_m = nearer > 0 ? hold_distance_m(nearer, config_.file.teammates) : a.stop_distance_m;
  const double restart_m = stop_m + (a.restart_distance_m - a.stop_distance_m);
  switch (state_) {
    case PlayerState::at_ball:
      if (settled && ball.distance_m > restart_m) {
        enter(std::abs(bearing) > a.walk_within_deg ? toward : PlayerState::walking);
      }
      return;
    case PlayerState::walking:
      if (ball.distance_m <= stop_m) {
        enter(PlayerState::at_ball);
      } else if (std::abs(bearing) > 2.0 * a.turn_beyond_deg ||
                 (std::abs(bearing) > a.turn_beyond_deg && in_state_s >= kWalkBeforeTurningS)) {
        enter(PlayerState::searching);  // stand first: a turn started mid-stride falls
      }
      return;
    case PlayerState::turning_left:
    case PlayerState::turning_right:
      if (std::abs(bearing) <= a.walk_within_deg) {
        // Stand first: the walk ramped in from a turning pose falls.
        enter(ball.distance_m <= stop_m ? PlayerState::at_ball : PlayerState::searching);
      } else if (toward != state_ && std::abs(bearing) > 2.0 * a.walk_within_deg) {
        enter(toward);  // turned past it
      }
      return;
    default:  // searching
      if (!settled) return;
      if (ball.distance_m <= stop_m) {
        enter(PlayerState::at_ball);
      } else {
        enter(std::abs(bearing) > a.walk_within_deg ? toward : PlayerState::walking);
      }
      return;
  }
}

void Player::enter(PlayerState state) {
  if (const std::optional<BallEstimate>& ball = ball_.latest()) {
    spdlog::debug("{:.2f} s: {} -> {}; ball {:.2f} m at {:.1f} deg, seen {:.2f} s ago", now_s_, to_string(state_),
                  to_string(state), ball->distance_m, ball->bearing_deg, now_s_ - ball->seen_at_s);
  } else {
    spdlog::debug("{:.2f} s: {} -> {}; ball not seen", now_s_, to_string(state_), to_string(state));
  }
  const PlayerState previous = std::exchange(state_, state);
  state_started_at_ = percepts_;
  state_started_at_s_ = now_s_;
  const double ramp_s = config_.file.approach.switch_ramp_s;
  switch (state) {
    case PlayerState::searching:
    case PlayerState::at_ball:
      standing_after_s_ = ramp_s;
      if (previous == PlayerState::getting_up || previous == PlayerState::fallen) {
        body_.start(nullptr, now_s_, ramp_s, measured_deg_);
      } else if (body_.gait() != nullptr) {
        if (body_.gait() == &config_.file.walk) standing_after_s_ = config_.file.approach.walk_fade_s;
        body_.fade_out(now_s_, standing_after_s_);
      } else if (!body_.started()) {
        body_.start(nullptr, now_s_, ramp_s, measured_deg_);
      }
      break;
    // A gait is entered through its own [trial] ramp, the one it was evolved and validated with.
    case PlayerState::turning_left: body_.start(&config_.file.turn_left, now_s_, config_.file.turn_left.trial.ramp_s, measured_deg_); break;
    case PlayerState::turning_right: body_.start(&config_.file.turn_right, now_s_, config_.file.turn_right.trial.ramp_s, measured_deg_); break;
    case PlayerState::walking: body_.start(&config_.file.walk, now_s_, config_.file.walk.trial.ramp_s, measured_deg_); break;
    case PlayerState::fallen:
      upright_since_s_.reset();
      spdlog::debug("fell toward the {} (accelerometer {:.1f} {:.1f} {:.1f} m/s^2)", smoothed_acc_.y() < 0.0 ? "front" : "back",
                    smoothed_acc_.x(), smoothed_acc_.y(), smoothed_acc_.z());
      break;
    case PlayerState::getting_up: break;
    default: break;
  }
}

bool Player::tilted_over() const { return is_tilted_over(smoothed_acc_); }

void Player::compose(CycleOutput& out) {
  const bool moving = state_ != PlayerState::connecting && state_ != PlayerState::awaiting_init &&
                      state_ != PlayerState::waiting && state_ != PlayerState::fallen && body_.started();
  if (state_ == PlayerState::getting_up) {
    JointAngles next{}, after{};
    getup_.targets_deg(now_s_ + kCycleS, next);
    getup_.targets_deg(now_s_ + 2 * kCycleS, after);
    controller_.command(measured_deg_, next, after, velocity_rad_s_);
  } else if (moving) {
    JointAngles next{}, after{};
    body_.targets_deg(now_s_, kCycleS, gyro_deg_s_, next, after);
    for (JointAngles* targets : {&next, &after}) {
      (*targets)[nao::index(nao::JointId::neck_yaw)] = head_.neck_yaw_deg();
      (*targets)[nao::index(nao::JointId::head_pitch)] = head_.head_pitch_deg();
    }
    controller_.command(measured_deg_, next, after, velocity_rad_s_);
  } else {
    velocity_rad_s_.fill(0.0);  // holds every joint (and is no motion before play)
    controller_.set_sent(velocity_rad_s_);
  }
  for (const nao::JointSpec& spec : nao::joints_of_type(config_.robot_type)) {
    const protocol::AgentCommand hinge = protocol::HingeCommand{std::string(spec.effector), velocity_rad_s_[nao::index(spec.id)]};
    protocol::write_agent_command(hinge, out.agent_frame);
  }
  protocol::write_agent_command(protocol::SynCommand{}, out.agent_frame);
}

}  // namespace gaitforge::agent
