// gaitforge-agent: one NAO on an rcssserver3d-compatible server, walking a Fourier-series gait;
// with --monitor-port it runs one scored trial and writes the fitness file; with --behaviour
// player it plays: finds the ball, turns and walks to it.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "gaitforge/agent/agent_link.hpp"
#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/agent/gait_file.hpp"
#include "gaitforge/agent/player.hpp"
#include "gaitforge/agent/player_file.hpp"
#include "gaitforge/agent/stop_signal.hpp"
#include "gaitforge/agent/trace_writer.hpp"
#include "gaitforge/agent/trial.hpp"
#include "gaitforge/paths/installed_files.hpp"

namespace {

using namespace gaitforge::agent;
using gaitforge::Expected;
using gaitforge::Status;

int fail(std::string_view message) {
  spdlog::error("{}", message);
  return 1;
}

// The shell's convention for a process ended by a signal, kept for a clean stop.
int stopped(int signal) {
  spdlog::warn("signal {}: stopped, no fitness file written", signal);
  return 128 + signal;
}

// --behaviour player: the player file's gaits (the walk replaced by --gait), until the game is over.
int play(const ServerAddress& address, PlayerConfig config, const std::string& player_path, const std::string& gait_path,
         StopSignal& stop) {
  Expected<PlayerFile> file = load_player_file(gaitforge::paths::find_data_file(player_path));
  if (!file.ok()) return fail(file.error().message());
  config.file = std::move(*file);
  if (!gait_path.empty()) {
    Expected<GaitFile> walk = load_gait_file(gaitforge::paths::find_data_file(gait_path));
    if (!walk.ok()) return fail(walk.error().message());
    if (walk->phase_reset) return fail(fmt::format("{}: the player does not run [phase_reset] gaits", gait_path));
    config.file.walk = std::move(*walk);
  }
  Player player(std::move(config));
  Status ran = run_agent(player, address, {}, &stop);
  if (stop.check() != 0) return 128 + stop.received();
  if (!ran.ok()) return fail(ran.error().message());
  spdlog::info("game over after {} percepts", player.percepts());
  return EXIT_SUCCESS;
}

}  // namespace

int main(int argc, char** argv) {
  StopSignal stop;  // first: a signal from here on ends the run cleanly
  CLI::App app{"gaitforge-agent: a NAO agent that walks partial Fourier series gaits on an rcssserver3d-compatible server"};
  ServerAddress address;
  AgentConfig config;
  std::optional<int> monitor_port;
  std::string gait_path;
  std::string params_path;
  std::optional<double> trial_s;
  std::string fitness_out;
  std::string trace_out;
  std::vector<double> beam;
  bool sync = false;
  std::uint64_t seed = 0;
  bool verbose = false;
  std::string behaviour = "walk";
  std::string player_path = "configs/player/default.toml";
  app.add_option("--host", address.host, "server host")->capture_default_str();
  app.add_option("--port", address.agent_port, "agent port")->capture_default_str()->check(CLI::Range(1, 65535));
  app.add_option("--monitor-port", monitor_port,
                 "monitor port: run a trial (trainer placement, PlayOn, ball) with ground truth from the monitor stream")
      ->check(CLI::Range(1, 65535));
  app.add_option("--team", config.team_name, "team name")->capture_default_str();
  app.add_option("--unum", config.unum, "uniform number (0: the lowest free one)")->capture_default_str()->check(CLI::Range(0, 11));
  app.add_option("--type", config.robot_type, "heterogeneous robot type 0-4")->capture_default_str()->check(CLI::Range(0, 4));
  app.add_option("--beam", beam, "beam to X Y ROT (m, m, deg; own team frame) before kick-off")->expected(3);
  app.add_flag("--sync", sync, "the server runs in agent sync mode (the agent always ends its commands with (syn))");
  auto* gait_option = app.add_option("--gait", gait_path, "gait file (configs/gaits/*.toml)");
  app.add_option("--params", params_path, "params file written by the optimiser (same format)")->excludes(gait_option);
  app.add_option("--trial", trial_s, "seconds of gait after the ramp (overrides [trial] length_s)")->check(CLI::PositiveNumber);
  app.add_option("--fitness-out", fitness_out, "write the trial's fitness file (TOML, atomic) here");
  app.add_option("--trace-out", trace_out, "write the per-cycle trace (CSV) here");
  app.add_option("--seed", seed, "run seed (the agent draws no random numbers; kept for the evaluation template)");
  app.add_option("--behaviour", behaviour,
                 "walk: the gait (a trial with --monitor-port); player: find the ball, turn and walk to it (no --monitor-port)")
      ->capture_default_str()
      ->check(CLI::IsMember({"walk", "player"}));
  app.add_option("--player", player_path, "player file of --behaviour player (configs/player/*.toml)")->capture_default_str();
  app.add_flag("-v,--verbose", verbose, "log every phase change");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_st("gaitforge-agent"));  // stdout stays free for callers
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  (void)sync;
  (void)seed;

  if (beam.size() == 3) config.beam = std::array<double, 3>{beam[0], beam[1], beam[2]};
  if (behaviour == "player") {
    if (monitor_port || !params_path.empty() || trial_s || !fitness_out.empty() || !trace_out.empty()) {
      return fail("--behaviour player plays without a trainer: it takes none of --monitor-port, --params, --trial, "
                  "--fitness-out, --trace-out");
    }
    PlayerConfig player{config.team_name, config.unum, config.robot_type, config.beam, {}};
    return play(address, std::move(player), player_path, gait_path, stop);
  }

  // A gait named as in a checkout (configs/gaits/X.toml) is also found in the installation.
  const std::string gait_file = gaitforge::paths::find_data_file(!params_path.empty() ? params_path : gait_path).string();
  if (!gait_file.empty()) {
    Expected<GaitFile> loaded = load_gait_file(gait_file);
    if (!loaded.ok()) return fail(loaded.error().message());
    config.gait = std::move(*loaded);
  } else {
    config.gait.gait = FourierGait{1.0, {}};  // no gait: hold the zero pose
  }
  address.monitor_port = monitor_port;
  config.use_trainer = monitor_port.has_value();
  if (trial_s) {
    config.gait.trial.length_s = *trial_s;
    config.run_length_s = *trial_s;
  }
  if (config.gait.fitness.kind == FitnessKind::getup && !config.use_trainer) {
    return fail("[fitness] kind = \"getup\" is a scored trial: it needs --monitor-port (placement and ground truth)");
  }
  if (!fitness_out.empty() && !config.use_trainer && !config.run_length_s) {
    return fail("--fitness-out needs a trial end: give --monitor-port (a scored trial) or --trial SECONDS");
  }

  Trial trial(config);
  std::optional<TraceWriter> trace;
  if (!trace_out.empty()) {
    Expected<TraceWriter> opened = TraceWriter::open(trace_out, config.robot_type);
    if (!opened.ok()) return fail(opened.error().message());
    trace.emplace(std::move(*opened));
    trial.set_trace(&*trace);
  }

  Status ran = run_agent(trial, address, {}, &stop);
  if (trace) {
    Status closed = trial.close_trace();
    if (!closed.ok()) return fail(closed.error().message());
  }
  if (stop.check() != 0) return stopped(stop.received());
  if (!ran.ok()) return fail(ran.error().message());

  const TrialOutcome outcome = trial.outcome();
  const std::string fell = outcome.fell ? fmt::format(", fell at {:.2f} s", outcome.fell_at_s) : std::string();
  if (const std::optional<GetupOutcome>& getup = outcome.getup) {
    spdlog::info("trial done: fitness {:.4f}; lying on the {} ({}), {} (uprightness {:.2f} at most, {:.2f} at the end)",
                 outcome.fitness, to_string(getup->lying), getup->lay_still ? "still" : "still moving at the settle timeout",
                 getup->got_up ? fmt::format("got up in {:.2f} s", getup->getup_time_s)
                               : fmt::format("did not get up within {:.1f} s", getup->limit_s),
                 getup->uprightness_max, getup->uprightness_end);
  } else if (config.gait.fitness.kind == FitnessKind::turn) {
    spdlog::info("trial done: fitness {:.4f}; turned {:.1f} deg at {:.2f} deg/s (positive: left), {:.3f} m from the start at most{}",
                 outcome.fitness, outcome.heading_drift_deg, outcome.turn_rate_deg_s, outcome.position_drift_max_m, fell);
  } else {
    spdlog::info("trial done: fitness {:.4f} = d_ball {:.3f} m + theta {:.4f} rad/s{}; walked {:.3f} m at {:.3f} m/s{}",
                 outcome.fitness, outcome.d_ball_m, outcome.theta_rad_s, outcome.fell ? " + fall penalty" : "",
                 outcome.distance_m, outcome.speed_m_s, fell);
  }
  if (!fitness_out.empty()) {
    Status written = write_fitness_file(fitness_out, outcome);
    if (!written.ok()) return fail(written.error().message());
  }
  return EXIT_SUCCESS;
}
