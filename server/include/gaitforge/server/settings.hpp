// Everything a user can change about one server run: network and timing (command line),
// and the world settings of WORLD.md §6 that a --config TOML file sets. Defaults are the
// rcssserver3d 0.7.3 values.
#pragma once

#include <cstdint>
#include <string>

namespace gaitforge::server {

struct NetworkSettings {
  std::string bind_address = "127.0.0.1";
  std::uint16_t agent_port = 3100;
  std::uint16_t monitor_port = 3200;
  // Limits against broken or hostile clients (rcssserver3d has none).
  std::uint32_t max_frame_bytes = 256 * 1024;
  double partial_frame_timeout_s = 10.0;  // half a frame, then silence
  double send_stall_timeout_s = 10.0;     // an agent that stopped reading (monitors are kept)
};

struct TimingSettings {
  bool sync = false;      // agent sync mode (PROTOCOL.md §4.4)
  bool realtime = true;   // 50 Hz pacing; --sync turns it off unless --realtime is given
  double sync_timeout_s = 10.0;  // a sync-mode agent silent this long is dropped
  double max_time_s = 0.0;       // exit when simulated time passes it; 0 = never
  int monitor_interval_cycles = 2;  // 25 Hz monitor frames
};

struct NoiseSettings {
  bool vision_noise = true;
  double beam_noise_xy_m = 0.05;
  double beam_noise_angle_deg = 10.0;
};

// The optional ground-truth senses of the vision perceptor (off upstream).
struct SenseSettings {
  bool my_pos = false;
  bool my_orien = false;
  bool ball_pos = false;
};

struct FieldSettings {
  double length_m = 30.0;
  double width_m = 20.0;
  double height_m = 40.0;
  double goal_width_m = 2.1;
  double goal_depth_m = 0.6;
  double goal_height_m = 0.8;
  double penalty_length_m = 1.8;
  double penalty_width_m = 3.9;
  double free_kick_distance_m = 2.0;
  double free_kick_move_dist_m = 2.5;
  double goal_kick_dist_m = 1.0;
  double border_size_m = 0.0;
  double agent_radius_m = 0.4;  // also the torso height of beam and init
  double ball_radius_m = 0.042;
  double ball_mass_kg = 0.026;
};

struct RuleSettings {
  // Off = no play-mode rules (kick-off, out, set pieces, goals), no fouls, no scoring
  // restrictions; the trial switch.
  bool referee = true;
  bool self_collision_freeze = true;  // stays on with the referee off (WORLD.md §5.10)
  double self_collision_frozen_s = 1.0;
  double self_collision_thaw_s = 2.0;
  double half_time_s = 300.0;
  bool single_half = false;
  double goal_pause_s = 3.0;
  double kick_in_pause_s = 1.0;
  double drop_ball_time_s = 15.0;
  double wait_before_kick_off_s = 30.0;
  bool automatic_kick_off = false;
  bool start_any_field_position = false;
  int max_robot_type_count = 7;
  int min_robot_types_count = 3;
  int max_sum_two_robot_types = 9;
  bool report_score = true;
  bool label_messages = true;
  double pass_mode_duration_s = 4.0;
  double pass_mode_min_opp_ball_dist_m = 1.0;
  double pass_mode_max_ball_dist_m = 0.5;
  double pass_mode_max_ball_speed_m_s = 0.05;
  double pass_mode_retry_wait_s = 3.0;
  double pass_mode_score_wait_s = 10.0;
  // Automatic referee (WORLD.md §5.7).
  bool use_charging = true;
  double charging_min_speed_m_s = 0.4;
  double charging_min_ball_speed_angle_deg = 30.0;
  double charging_min_delta_dist_m = 0.05;
  double charging_min_delta_angle_deg = 15.0;
  double charging_immunity_s = 1.0;
  double charging_collision_min_s = 0.2;
  double charging_max_ball_rules_dist_m = 1.0;
  double charging_min_coll_ball_dist_m = 0.1;
  double charging_min_collision_speed_m_s = 0.2;
  int max_touch_group_size = 2;
  bool touching_foul_beam_penalty = false;
  int max_players_inside_own_area = 3;
  bool illegal_defence_beam_penalty = false;
  double not_standing_max_s = 30.0;
  double goalie_not_standing_max_s = 60.0;
  double ground_max_s = 15.0;
  double goalie_ground_max_s = 30.0;
  double foul_hold_s = 0.5;
  int max_num_safe_reposition_attempts = 100;
};

struct LogSettings {
  bool quiet = false;
};

// A record of the monitor stream in rcssserver3d 0.7.3's log format (PROTOCOL.md §8.5): one
// frame per line every `step_cycles` (0.2 s), a full frame first, after every structural change
// and when `full_interval_s` of simulated time has passed; deltas relative to the log's own
// previous line.
struct MonitorLogSettings {
  std::string path;  // empty: no log
  bool every_frame = false;  // one line per monitor frame (every monitor_interval_cycles) instead
  int step_cycles = 10;
  double full_interval_s = 3.0;
};

// What live monitor frames carry (a monitor log always holds the full scene).
struct MonitorStreamSettings {
  // Only what a trial's ground truth reads: the game state, the ball and the robots, without the
  // static scene (lights, field, goals, walls, flags, lines). gaitforge-trial asks for it.
  bool ground_truth_only = false;
};

// --trials-on-stdin: a server that gaitforge-trial keeps for many trials, one after another.
struct KeptSettings {
  bool trials_on_stdin = false;
  double idle_exit_s = 60.0;  // exit after this long with no line on stdin and no agent
};

struct Settings {
  NetworkSettings network;
  TimingSettings timing;
  NoiseSettings noise;
  SenseSettings senses;
  FieldSettings field;
  RuleSettings rules;
  LogSettings log;
  MonitorLogSettings monitor_log;
  MonitorStreamSettings monitor_stream;
  KeptSettings kept;
  std::uint64_t seed = 0;
};

}  // namespace gaitforge::server
