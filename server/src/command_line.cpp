#include "gaitforge/server/command_line.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "gaitforge/paths/installed_files.hpp"
#include "gaitforge/server/config_file.hpp"

#ifndef GAITFORGE_VERSION
#define GAITFORGE_VERSION "unknown"
#endif

namespace gaitforge::server {

std::variant<Settings, EarlyExit> parse_command_line(int argc, const char* const* argv) {
  Settings settings;
  CLI::App app{"gaitforge-server: a SimSpark/rcssserver3d 0.7.3 compatible soccer server for the NAO",
               "gaitforge-server"};
  app.get_formatter()->column_width(32);
  app.add_option("--agent-port", settings.network.agent_port, "agent port, 0 = any free port")
      ->capture_default_str();
  app.add_option("--server-port", settings.network.monitor_port,
                 "monitor (and trainer) port, 0 = any free port")
      ->capture_default_str();
  app.add_option("--bind", settings.network.bind_address, "address to listen on (0.0.0.0 exposes it)")
      ->capture_default_str();
  app.add_flag("--sync", settings.timing.sync,
               "agent sync mode: a cycle runs once every agent has sent (syn); implies --no-realtime");
  bool realtime = true;
  auto* realtime_flag =
      app.add_flag("--realtime,!--no-realtime", realtime, "pace cycles at 50 Hz of wall-clock time");
  app.add_option("--seed", settings.seed, "seed of every random draw (beam and vision noise)")
      ->capture_default_str();
  app.add_option("--max-time", settings.timing.max_time_s, "exit once simulated time passes SECONDS")
      ->check(CLI::NonNegativeNumber);
  std::string config_path;
  app.add_option("--config", config_path,
                 "TOML file: noise, senses, rules, field, limits (configs/server/X.toml is also found in the installation)")
      ->transform([](std::string path) { return paths::find_data_file(path).string(); })
      ->check(CLI::ExistingFile);
  bool no_referee = false;
  app.add_flag("--no-referee", no_referee,
               "no play-mode rules (kick-off, out, goals); the self-collision freeze stays on");
  app.add_option("--monitor-log", settings.monitor_log.path,
                 "record the monitor stream to FILE as rcssserver3d's logger does (a line every 0.2 s)");
  app.add_flag("--monitor-log-every-frame", settings.monitor_log.every_frame,
               "log every monitor frame (0.04 s) instead of every 0.2 s");
  app.add_flag("--ground-truth-monitor", settings.monitor_stream.ground_truth_only,
               "live monitor frames carry only the game state, the ball and the robots (a trial's ground "
               "truth; gaitforge-trial), not the static scene; a --monitor-log keeps the full scene");
  auto* kept_flag = app.add_flag(
      "--trials-on-stdin", settings.kept.trials_on_stdin,
      "kept for many trials (gaitforge-trial): each line 'trial <n> <seed>' on stdin drops every client and "
      "starts a fresh match with that seed, answered by 'ready <n>' on stdout");
  app.add_option("--idle-exit", settings.kept.idle_exit_s,
                 "with --trials-on-stdin: exit after SECONDS with no line on stdin and no agent")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  kept_flag->excludes("--monitor-log");
  app.add_flag("--quiet", settings.log.quiet, "log warnings and errors only (the default with --sync)");
  bool verbose = false;
  app.add_flag("--verbose", verbose, "log every event, also with --sync");
  app.set_version_flag("--version", std::string("gaitforge-server ") + GAITFORGE_VERSION);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostringstream out;
    std::ostringstream err;
    const int code = app.exit(e, out, err);
    return EarlyExit{code, code == 0 ? out.str() : err.str() + out.str()};
  }
  if (!config_path.empty()) {
    if (const Status applied = apply_config_file(config_path, settings); !applied) {
      return EarlyExit{2, "gaitforge-server: " + std::string(applied.error().message()) + "\n"};
    }
  }
  if (no_referee) settings.rules.referee = false;
  settings.timing.realtime = realtime_flag->count() > 0 ? realtime : !settings.timing.sync;
  // Sync mode is quiet by default: an evolution starts hundreds of servers.
  if (settings.timing.sync && !verbose) settings.log.quiet = true;
  return settings;
}

}  // namespace gaitforge::server
