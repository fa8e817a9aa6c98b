// The agent's life on one server, as plain logic: percept and monitor bytes in, command bytes
// out (the socket code lives in agent_link.hpp). Lifecycle: scene, init after the first percept,
// optional beam; with a trainer (monitor) connection it places itself with the trainer's move,
// ramps into the gait, sets PlayOn, places the ball, runs the gait for the trial length and
// scores it (ARCHITECTURE.md "The trial"); without one it waits for PlayOn or a kick-off.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/agent/agent_program.hpp"
#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/getup_sequence.hpp"
#include "gaitforge/agent/heading_control.hpp"
#include "gaitforge/agent/ground_truth_tracker.hpp"
#include "gaitforge/agent/joint_controller.hpp"
#include "gaitforge/agent/motion_plan.hpp"
#include "gaitforge/error/expected.hpp"
#include "gaitforge/agent/trace_writer.hpp"
#include "gaitforge/agent/walk_path.hpp"
#include "gaitforge/agent/zmp_filter.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::agent {

struct AgentConfig {
  std::string team_name = "gaitforge";
  int unum = 1;  // 0: the lowest free number
  int robot_type = 0;
  std::optional<std::array<double, 3>> beam;  // x m, y m, rot deg (own team frame)
  GaitFile gait;                              // the motion and the trial settings
  bool use_trainer = false;  // a monitor connection: place robot and ball, PlayOn, ground truth
  // Without a trainer: seconds of gait after the ramp before the agent stops; nullopt = forever.
  std::optional<double> run_length_s;
};

// getup: a get-up trial's lay-down, settling and get-up (getup_sequence.hpp) instead of ramp and gait.
enum class Phase { awaiting_first_percept, awaiting_init, awaiting_body, placing, settling, awaiting_play_mode, ramp, gait, getup, done };
std::string_view to_string(Phase phase);

// Give up on the server after this many percepts without the awaited event (and kInitTimeoutCycles).
inline constexpr int kBodyTimeoutCycles = 250;
inline constexpr int kPlaceTimeoutCycles = 100;

// Where the trainer's move puts the robot's torso centre (the height beam and init use).
inline constexpr double kPlacementHeightM = 0.4;
inline constexpr double kBallRadiusM = 0.042;

class Trial : public AgentProgram {
 public:
  explicit Trial(AgentConfig config);

  std::string opening_frame() const override;

  // Errors: a percept that does not parse, a refused init, a robot the monitor never shows, a
  // move the server never carries out.
  Expected<CycleOutput> on_percept(std::string_view frame) override;
  Status on_monitor_frame(std::string_view frame) override;

  // Rows go to `trace` once their ZMP is known (kZmpHalfWindowSamples monitor frames later).
  void set_trace(TraceWriter* trace) { trace_ = trace; }
  // Writes the rows still waiting for their ZMP (without it) and closes the trace.
  Status close_trace();

  Phase phase() const { return phase_; }
  bool done() const override { return phase_ == Phase::done; }
  std::string_view phase_name() const override { return to_string(phase_); }
  // The result so far; final once done(). Needs ground truth (a trainer connection) for the
  // distances; without one d_ball_m comes from the last vision of the ball (mypos/ballpos when
  // the server sends them) and distance_m is NaN.
  TrialOutcome outcome() const;

  int percepts() const override { return percepts_; }
  std::optional<int> unum() const { return unum_; }
  std::optional<protocol::FieldSide> side() const { return side_; }
  const JointAngles& measured_deg() const { return measured_deg_; }
  const GroundTruth& ground_truth() const { return truth_; }
  // The gait's steering (heading_control.hpp): reset when the gait starts, to heading 0 and the
  // commanded yaw rate of [trial]; from then on a behaviour may command a heading or yaw rate
  // between percepts. Steers only a gait whose family has [heading_control] with non-zero gains.
  HeadingControl& heading_control() { return heading_; }
  const HeadingControl& heading_control() const { return heading_; }

 private:
  void read_percept();
  Status advance(CycleOutput& out);
  void start_motion();
  void start_gait(CycleOutput& out);
  void start_getup(CycleOutput& out);
  void set_play_on(CycleOutput& out) const;
  bool fallen() const;
  void finish();
  double trial_time_s() const;
  void compose(CycleOutput& out);
  void record_row();
  // Passes on the rows whose ZMP is now known or never will be, in order; `resolved` is the
  // sample the filter just completed, if any.
  void release_rows(const std::optional<ZmpSample>& resolved);
  void release_row(TraceRow& row, std::optional<Eigen::Vector2d> zmp_m);

  AgentConfig config_;
  JointController controller_;
  GroundTruthTracker tracker_;
  protocol::Percept percept_;
  Phase phase_ = Phase::awaiting_first_percept;
  int percepts_ = 0;
  int phase_started_at_ = 0;  // percept count when the phase began
  double now_s_ = 0.0;
  std::optional<int> unum_;
  std::optional<protocol::FieldSide> side_;
  std::string play_mode_;

  JointAngles measured_deg_{};
  JointAngles target_deg_{};
  JointVelocities velocity_rad_s_{};
  bool has_target_ = false;
  Eigen::Vector3d gyro_deg_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d smoothed_acc_ = Eigen::Vector3d(0, 0, 9.81);
  // Horizontal distance to the ball from the last vision: mypos/ballpos when the server sends
  // them, else the ball's polar reading.
  std::optional<double> ball_seen_m_;

  // Per side (left, right): an FRP of that side's foot or toe at kTouchdownForceN or more in this
  // percept, and whether it just touched down (loaded now, not in the percept before).
  std::array<bool, 2> foot_loaded_{};
  std::array<bool, 2> touched_down_{};
  double gait_clock_shift_s_ = 0.0;  // phase resetting's shift of the gait's clock
  HeadingControl heading_;
  double heading_updated_at_s_ = 0.0;  // sim time of the heading estimate's last update

  GroundTruth truth_;
  std::uint64_t truth_frame_ = 0;  // the monitor frame truth_ was read from (0: none)
  ZmpFilter zmp_filter_;
  std::deque<std::pair<std::uint64_t, TraceRow>> pending_rows_;  // by monitor frame, waiting for the ZMP
  // The smallest support margin of the gait's rows; NaN while no row had one.
  double support_margin_min_m_ = std::numeric_limits<double>::quiet_NaN();
  std::optional<MotionPlan> plan_;
  std::optional<GetupSequence> getup_;  // kind getup
  double placed_at_s_ = 0.0;       // sim time of the placement (trial time 0)
  double motion_started_at_s_ = 0.0;
  std::optional<Eigen::Vector3d> gait_start_torso_m_;
  std::optional<WalkPath> path_;
  double gait_time_s_ = 0.0;
  OscillationMeter oscillation_;
  bool fell_ = false;
  double fell_at_s_ = -1.0;
  double ended_at_s_ = 0.0;

  TraceWriter* trace_ = nullptr;
};

}  // namespace gaitforge::agent
